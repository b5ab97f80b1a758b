//! Rules on connections (spec 8.3.5, 9.3): no `connect` inside a when-equation, no two
//! outputs of components in one connection set.
//!
//! Reads the equations of the instance tree (as written) and the connection sets built by
//! `connect`; adds errors.

use std::collections::BTreeMap;

use super::Rule;
use crate::flat::VarId;
use crate::instantiate::Instantiator;
use crate::instantiate::tree::InstanceId;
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
    }

    /// Sets with two or more outputs of components that are not themselves connected from
    /// inside (an output connector of a model, fed by one of its parts, only passes a value on).
    fn outputs_connected(&mut self) {
        let instance_of: BTreeMap<VarId, InstanceId> = self
            .tree
            .var_of
            .iter()
            .enumerate()
            .filter_map(|(k, v)| v.map(|v| (v, InstanceId(k as u32))))
            .collect();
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
            if let [a, b, ..] = sources.as_slice() {
                let message = format!(
                    "the outputs `{}` and `{}` are connected together",
                    self.flat.model.variable(*a).name,
                    self.flat.model.variable(*b).name
                );
                found.push((message, set.first_join.span));
            }
        }
        for (message, span) in found {
            self.broken(Rule::OutputsConnected, message, span);
        }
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
            crate::instantiate::tree::InstanceKind::Composite {
                connector: true,
                ..
            }
        )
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
