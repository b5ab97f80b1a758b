//! Expandable connectors (spec 9.1.3): what hydrosim checks of them. Their elements (the
//! declared ones and those `connect`s add, `expandable_augment`) connect like those of any
//! connector. An expandable connector declares no flow variable of its own (E0467); a
//! connector inside it may have flows.
//!
//! Reads the instance tree and the flat variables; adds errors.

use std::collections::BTreeSet;

use crate::flat::{Connection, VarId};
use crate::syntax::ast::ClassKind;

use super::Instantiator;
use super::error::InstErrorKind;
use super::stream::ConnectorFault;
use super::tree::InstanceKind;

impl<'a> Instantiator<'a> {
    /// E0467 once per expandable connector class that declares a flow variable.
    pub(crate) fn check_expandable_connectors(&mut self) {
        let mut seen = BTreeSet::new();
        for k in 0..self.flat.model.variables.len() {
            let v = VarId(k as u32);
            if self.flat.model.variable(v).connection != Connection::Flow {
                continue;
            }
            let Some(connector) = self.connector_of(v) else {
                continue;
            };
            let InstanceKind::Composite { class, .. } = self.instance(connector).kind else {
                continue;
            };
            let expandable = self
                .library
                .def(class)
                .is_some_and(|d| d.kind == ClassKind::ExpandableConnector);
            if !expandable || !seen.insert(class) {
                continue;
            }
            let path = &self.instance(connector).path;
            let name = &self.flat.model.variable(v).name;
            let flow = name.strip_prefix(&format!("{path}.")).unwrap_or(name);
            let fault = ConnectorFault::FlowInExpandable {
                connector: self.library.full_name(class),
                flow: flow.to_string(),
            };
            let span = self.flat.model.variable(v).origin.span;
            self.error(InstErrorKind::Connector { fault }, span);
        }
    }
}
