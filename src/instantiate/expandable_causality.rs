//! The causality of the elements of expandable connectors (spec 9.1.3). An element of a bus
//! with no `input` or `output` of its own takes it from the `connect`s written in the
//! component whose connector the bus is: an output when one connects it there to an output
//! of a part (or to an element of a part's bus that is one), else an input when one connects
//! it to an input (the buses of the model simulated keep none). Deduced from the deepest components up, so the bus of a part is known
//! before the bus it is joined to. An element of a part's bus that no `connect` of the part
//! reaches is given from outside it: an input. The balance counts an input element as given
//! from outside, and two outputs met in one set are two sources (E0454).
//!
//! Reads the `connect`s as written, after augmentation; sets the causality of bus elements
//! in the instance tree.

use std::collections::BTreeSet;

use crate::syntax::ast::Causality;

use super::Instantiator;
use super::expandable_augment::{Side, WrittenConnect};
use super::tree::{InstanceId, InstanceKind};

impl<'a> Instantiator<'a> {
    pub(super) fn deduce_bus_causalities(&mut self, connects: &[WrittenConnect]) {
        let mut order: Vec<&WrittenConnect> = connects.iter().collect();
        order.sort_by_key(|c| std::cmp::Reverse(self.depth(c.scope)));
        let mut deduced = BTreeSet::new();
        // The model simulated gives its own buses no causality: nothing outside feeds them.
        order.retain(|c| self.instance(c.scope).parent.is_some());
        for c in order {
            let (Side::Present(a), Side::Present(b)) = (&c.a, &c.b) else {
                continue;
            };
            let mut pairs = Vec::new();
            for (&x, &y) in a.ids.iter().zip(&b.ids) {
                pairs.extend(self.paired_scalars(x, y));
            }
            for (x, y) in pairs {
                for (own, other) in [(x, y), (y, x)] {
                    if self.own_bus_element(own, c.scope) && !self.own_bus_element(other, c.scope) {
                        self.deduce(own, self.signal_causality(other), &mut deduced);
                    }
                }
            }
        }
        for k in 0..self.tree.instances.len() {
            let id = InstanceId(k as u32);
            let scalar = matches!(self.instance(id).kind, InstanceKind::Scalar(_));
            if scalar && self.part_bus_element(id) {
                let prefix = &mut self.tree.instances[k].prefix;
                prefix.causality = prefix.causality.or(Some(Causality::Input));
            }
        }
    }

    /// Whether `id` is an element of a bus (directly) that is, or is a sub-bus of, a
    /// connector of a component other than the model itself.
    fn part_bus_element(&self, id: InstanceId) -> bool {
        let owner = self.bus_owner(id);
        owner.is_some_and(|o| self.instance(o).parent.is_some())
    }

    /// The component whose connector is the bus (or the bus holding the sub-bus) that `id`
    /// is directly an element of.
    fn bus_owner(&self, id: InstanceId) -> Option<InstanceId> {
        let mut bus = self.instance(id).parent.filter(|&p| self.is_bus(p))?;
        while let Some(p) = self.instance(bus).parent.filter(|&p| self.is_bus(p)) {
            bus = p;
        }
        self.instance(bus).parent
    }

    /// Gives `own` the causality `found` unless it has one of its own; an output found
    /// wins over an input.
    fn deduce(
        &mut self,
        own: InstanceId,
        found: Option<Causality>,
        deduced: &mut BTreeSet<InstanceId>,
    ) {
        let Some(found) = found else { return };
        let prefix = &mut self.tree.instances[own.0 as usize].prefix;
        if prefix.causality.is_none() {
            deduced.insert(own);
            prefix.causality = Some(found);
        } else if deduced.contains(&own) && found == Causality::Output {
            prefix.causality = Some(found);
        }
    }

    /// The scalars two connected instances pair, by their names inside them.
    fn paired_scalars(&self, a: InstanceId, b: InstanceId) -> Vec<(InstanceId, InstanceId)> {
        let (mut la, mut lb) = (self.scalar_leaves(a, ""), self.scalar_leaves(b, ""));
        la.sort();
        lb.sort();
        let names =
            |l: &[(String, InstanceId)]| l.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
        if names(&la) != names(&lb) {
            return Vec::new();
        }
        la.into_iter()
            .zip(lb)
            .map(|((_, x), (_, y))| (x, y))
            .collect()
    }

    fn scalar_leaves(&self, id: InstanceId, prefix: &str) -> Vec<(String, InstanceId)> {
        let instance = self.instance(id);
        if let InstanceKind::Scalar(_) = instance.kind {
            return vec![(prefix.to_string(), id)];
        }
        let mut out = Vec::new();
        for &c in &instance.children {
            let name = format!("{prefix}.{}", self.instance(c).name);
            out.extend(self.scalar_leaves(c, &name));
        }
        out
    }

    /// Whether `id` is an element of a bus (directly) that is, or is a sub-bus of, a
    /// connector of the component `scope`.
    fn own_bus_element(&self, id: InstanceId, scope: InstanceId) -> bool {
        self.bus_owner(id) == Some(scope)
    }

    /// `input` or `output` of an instance, or of a connector holding it.
    fn signal_causality(&self, mut id: InstanceId) -> Option<Causality> {
        loop {
            let instance = self.instance(id);
            if let Some(c) = instance.prefix.causality {
                return Some(c);
            }
            let parent = instance.parent?;
            match self.instance(parent).kind {
                InstanceKind::Composite {
                    connector: true, ..
                } => id = parent,
                _ => return None,
            }
        }
    }
}
