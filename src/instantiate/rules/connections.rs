//! Rules on connections (spec 8.3.5, 9.3): no `connect` inside a when-equation, no two
//! outputs of components in one connection set, nor an input of the class itself with
//! another source; causal variables joined only to causal ones, parameters only to
//! parameters and constants only to constants.
//!
//! Reads the equations of the instance tree (as written) and the connection sets built by
//! `connect`; adds errors.

use std::collections::BTreeMap;

use super::Rule;
use crate::flat::{VarId, Variability};
use crate::instantiate::Instantiator;
use crate::instantiate::tree::{InstanceId, InstanceKind};
use crate::syntax::ast::{Causality, Equation, EquationKind, Span};

impl<'a> Instantiator<'a> {
    pub(super) fn connection_rules(&mut self) {
        let mut spans = Vec::new();
        for instance in &self.tree.instances {
            for source in &instance.equations {
                connects_in_when(source.equations, false, &mut spans);
            }
        }
        for span in spans {
            let message = "`connect` inside a when-equation".to_string();
            self.broken(Rule::ConnectInWhen, message, span);
        }
        self.outputs_connected();
        self.matched_pairs();
    }

    /// The pairs a `connect` matches: the same causality (some or none) and, for parameters
    /// and constants, the same variability (spec 9.3). One error per `connect`.
    fn matched_pairs(&mut self) {
        let instance_of = self.instance_of_vars();
        let mut found: Vec<(Rule, String, Span)> = Vec::new();
        for join in self.wiring.sets.joins() {
            if found.last().is_some_and(|(_, _, at)| *at == join.span) {
                continue;
            }
            let (a, b) = (join.a.0, join.b.0);
            let (Some(&ia), Some(&ib)) = (instance_of.get(&a), instance_of.get(&b)) else {
                continue;
            };
            // The elements of an expandable connector take the causality of what they
            // are connected to (spec 9.1.3).
            if self.in_expandable(ia) || self.in_expandable(ib) {
                continue;
            }
            let name = |v: VarId| self.flat.model.variable(v).name.clone();
            if self.causality(ia).is_some() != self.causality(ib).is_some() {
                let (causal, plain) = if self.causality(ia).is_some() {
                    (a, b)
                } else {
                    (b, a)
                };
                let message = format!(
                    "`connect` joins the causal variable `{}` to `{}`, which is neither input \
                     nor output",
                    name(causal),
                    name(plain)
                );
                found.push((Rule::ConnectCausality, message, join.span));
                continue;
            }
            let (va, vb) = (
                self.flat.model.variable(a).variability,
                self.flat.model.variable(b).variability,
            );
            let fixed = |v| matches!(v, Variability::Parameter | Variability::Constant);
            if va != vb && (fixed(va) || fixed(vb)) {
                let message = format!(
                    "`connect` joins `{}` ({}) to `{}` ({})",
                    name(a),
                    variability_name(va),
                    name(b),
                    variability_name(vb)
                );
                found.push((Rule::ConnectVariability, message, join.span));
            }
        }
        for (rule, message, span) in found {
            self.broken(rule, message, span);
        }
    }

    fn instance_of_vars(&self) -> BTreeMap<VarId, InstanceId> {
        self.tree
            .var_of
            .iter()
            .enumerate()
            .filter_map(|(k, v)| v.map(|v| (v, InstanceId(k as u32))))
            .collect()
    }

    /// `input` or `output` of an instance or of a connector holding it.
    fn causality(&self, mut id: InstanceId) -> Option<Causality> {
        loop {
            let instance = self.instance(id);
            if let Some(c) = instance.prefix.causality {
                return Some(c);
            }
            match instance.parent {
                Some(p) if self.within_connector(p) => id = p,
                _ => return None,
            }
        }
    }

    /// Sets with two or more outputs of components that are not themselves connected from
    /// inside (an output connector of a model, fed by one of its parts, only passes a value on),
    /// and sets where a public input connector of the class itself, not fed from outside it,
    /// meets another source.
    fn outputs_connected(&mut self) {
        let instance_of = self.instance_of_vars();
        let mut found = Vec::new();
        for set in self.wiring.sets.sets() {
            let relays: Vec<VarId> = set
                .elements
                .iter()
                .filter(|(_, inside)| !inside)
                .map(|(v, _)| *v)
                .collect();
            let mut sources: Vec<VarId> = set
                .elements
                .iter()
                .filter(|(v, inside)| *inside && !relays.contains(v))
                .map(|(v, _)| *v)
                .filter(|v| instance_of.get(v).is_some_and(|&i| self.is_output(i)))
                .collect();
            sources.dedup();
            let fed: Vec<VarId> = set
                .elements
                .iter()
                .filter(|(_, i)| *i)
                .map(|(v, _)| *v)
                .collect();
            let mut inputs: Vec<VarId> = relays
                .iter()
                .copied()
                .filter(|v| !fed.contains(v))
                .filter(|v| instance_of.get(v).is_some_and(|&i| self.is_public_input(i)))
                .collect();
            inputs.dedup();
            let name = |v: &VarId| self.flat.model.variable(*v).name.clone();
            if let [a, b, ..] = sources.as_slice() {
                let message = format!(
                    "the outputs `{}` and `{}` are connected together",
                    name(a),
                    name(b)
                );
                found.push((Rule::OutputsConnected, message, set.first_join.span));
            } else if !set
                .elements
                .iter()
                .any(|(v, _)| instance_of.get(v).is_some_and(|&i| self.in_expandable(i)))
            {
                let others: Vec<&VarId> = sources.iter().chain(inputs.iter().skip(1)).collect();
                if let (Some(input), Some(other)) = (inputs.first(), others.first()) {
                    let message = format!(
                        "the input `{}`, not fed from outside, is connected to another \
                         signal source, `{}`",
                        name(input),
                        name(other)
                    );
                    found.push((Rule::SignalSources, message, set.first_join.span));
                }
            }
        }
        for (rule, message, span) in found {
            self.broken(rule, message, span);
        }
    }

    /// Whether an instance is an input (itself or through its connector) of a connector
    /// declared public.
    fn is_public_input(&self, mut id: InstanceId) -> bool {
        if self.causality(id) != Some(Causality::Input) {
            return false;
        }
        while let Some(p) = self
            .instance(id)
            .parent
            .filter(|&p| self.within_connector(p))
        {
            id = p;
        }
        let instance = self.instance(id);
        let name = instance.name.split('[').next().unwrap_or_default();
        instance
            .declared_in
            .and_then(|c| self.declared_element(c, name, 0))
            .is_none_or(|(_, protected)| !protected)
    }

    /// Whether an instance, or a connector holding it, is declared `output`.
    fn is_output(&self, mut id: InstanceId) -> bool {
        loop {
            let instance = self.instance(id);
            if instance.prefix.causality == Some(Causality::Output) {
                return true;
            }
            match instance.parent {
                Some(p) if self.within_connector(p) => id = p,
                _ => return false,
            }
        }
    }

    fn within_connector(&self, id: InstanceId) -> bool {
        matches!(
            self.instance(id).kind,
            InstanceKind::Composite {
                connector: true,
                ..
            }
        )
    }
}

fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "a constant",
        Variability::Parameter => "a parameter",
        Variability::Discrete => "a discrete variable",
        Variability::Continuous => "a variable",
    }
}

/// The `connect` equations written inside a when-equation (`in_when`), nested ones included.
fn connects_in_when(equations: &[Equation], in_when: bool, out: &mut Vec<Span>) {
    for equation in equations {
        match &equation.kind {
            EquationKind::Connect { .. } if in_when => out.push(equation.span),
            EquationKind::When { branches } => {
                for (_, body) in branches {
                    connects_in_when(body, true, out);
                }
            }
            EquationKind::If {
                branches,
                otherwise,
            } => {
                for (_, body) in branches {
                    connects_in_when(body, in_when, out);
                }
                connects_in_when(otherwise.as_deref().unwrap_or_default(), in_when, out);
            }
            EquationKind::For { body, .. } => connects_in_when(body, in_when, out),
            _ => {}
        }
    }
}
