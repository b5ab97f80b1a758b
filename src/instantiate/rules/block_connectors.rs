//! The restriction of blocks on their connectors (spec 4.7): every variable of a public
//! connector component of a block is an `input` or an `output` (written on the variable,
//! on the connector component or through its class, `connector RealInput = input Real`), so
//! blocks connect only by block-diagram semantics. Parameters and constants carry no
//! signal and pass. Expandable connectors are exempt: their elements take the causality of
//! what they are connected to (spec 9.1.3). Protected connectors of a block are free.
//!
//! Reads the instance tree (every instance of a block, the model itself too) and the class
//! definitions; adds errors.

use super::Rule;
use crate::instantiate::Instantiator;
use crate::instantiate::tree::{InstanceId, InstanceKind};
use crate::syntax::ast::{ClassKind, Variability};

impl<'a> Instantiator<'a> {
    /// One error per public connector component of a block that holds a variable with
    /// neither `input` nor `output` (for an array of connectors, at its first element).
    pub(super) fn block_connector_rules(&mut self) {
        let mut found = Vec::new();
        for (index, instance) in self.tree.instances.iter().enumerate() {
            if !self.is_block(InstanceId(index as u32)) {
                continue;
            }
            let mut named = std::collections::BTreeSet::new();
            for &child in &instance.children {
                let name = self
                    .instance(child)
                    .name
                    .split('[')
                    .next()
                    .unwrap_or_default();
                if !self.is_public_connector(child) || !named.insert(name.to_string()) {
                    continue;
                }
                if let Some(variable) = self.variable_without_direction(child) {
                    found.push((instance.path.clone(), child, variable));
                }
            }
        }
        for (block, connector, variable) in found {
            let (c, v) = (self.instance(connector), self.instance(variable));
            let owner = match block.as_str() {
                "" => "the block".to_string(),
                path => format!("the block `{path}`"),
            };
            let message = format!(
                "`{}` of the connector `{}` of {owner} is neither `input` nor `output`",
                v.path, c.name
            );
            self.broken(Rule::BlockConnectorDirection, message, c.span);
        }
    }

    fn is_block(&self, id: InstanceId) -> bool {
        let InstanceKind::Composite {
            class,
            connector: false,
        } = self.instance(id).kind
        else {
            return false;
        };
        self.library
            .def(class)
            .is_some_and(|d| d.kind == ClassKind::Block)
    }

    /// A connector component (not expandable) declared public in its class.
    fn is_public_connector(&self, id: InstanceId) -> bool {
        let instance = self.instance(id);
        let InstanceKind::Composite {
            class,
            connector: true,
        } = instance.kind
        else {
            return false;
        };
        if self
            .library
            .def(class)
            .is_some_and(|d| d.kind == ClassKind::ExpandableConnector)
        {
            return false;
        }
        let name = instance.name.split('[').next().unwrap_or_default();
        instance
            .declared_in
            .and_then(|c| self.declared_element(c, name, 0))
            .is_none_or(|(_, protected)| !protected)
    }

    /// The first scalar of the connector `id` that is a signal without a direction.
    fn variable_without_direction(&self, id: InstanceId) -> Option<InstanceId> {
        let instance = self.instance(id);
        if instance.prefix.causality.is_some() {
            return None;
        }
        let fixed = matches!(
            instance.prefix.variability,
            Some(Variability::Parameter | Variability::Constant)
        );
        match instance.kind {
            _ if fixed => None,
            InstanceKind::Scalar(_) => Some(id),
            InstanceKind::Composite { class, .. } => {
                let def = self.library.def(class);
                if def.is_some_and(|d| d.kind == ClassKind::ExpandableConnector) {
                    return None;
                }
                let children = instance.children.iter();
                children
                    .copied()
                    .find_map(|c| self.variable_without_direction(c))
            }
        }
    }
}
