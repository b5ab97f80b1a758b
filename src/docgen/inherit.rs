//! Inherited members for the documentation: the parameters and connectors a class gets
//! through its `extends` clauses (recursively), with the defaults those clauses modify
//! (`extends PartialX(p_start = 2e5)`). Reads the library; changes only the [`ClassDoc`].

use crate::library::{ClassId, Library};
use crate::syntax::ast::{Argument, ElementKind, Extends};
use crate::syntax::printer::{print_expr, print_name};

use super::model::{ClassDoc, Member, binding_expr, class_doc, composition, elements};
use super::units::resolve;

/// How deep extends chains are followed (a cycle is an error found elsewhere).
const MAX_DEPTH: usize = 8;

/// Adds the inherited parameters and connectors to `doc`, after its own.
pub fn add_inherited(library: &Library, doc: &mut ClassDoc) {
    let (parameters, connectors) = inherited(library, doc.id, MAX_DEPTH);
    doc.parameters.extend(parameters);
    doc.connectors.extend(connectors);
}

fn inherited(library: &Library, id: ClassId, depth: usize) -> (Vec<Member>, Vec<Member>) {
    let (mut parameters, mut connectors) = (Vec::new(), Vec::new());
    if depth == 0 {
        return (parameters, connectors);
    }
    for clause in extends_clauses(library, id) {
        let Some(base) = resolve(library, id, &print_name(&clause.base)) else {
            continue;
        };
        let Some(mut base_doc) = class_doc(library, base) else {
            continue;
        };
        let (p, c) = inherited(library, base, depth - 1);
        base_doc.parameters.extend(p);
        base_doc.connectors.extend(c);
        for m in base_doc
            .parameters
            .iter_mut()
            .chain(&mut base_doc.connectors)
        {
            if m.inherited_from.is_none() {
                m.inherited_from = Some(base_doc.full_name.clone());
            }
        }
        apply_modification(&clause, &mut base_doc.parameters);
        parameters.extend(base_doc.parameters);
        connectors.extend(base_doc.connectors);
    }
    (parameters, connectors)
}

fn extends_clauses(library: &Library, id: ClassId) -> Vec<Extends> {
    let Some(c) = library.def(id).and_then(composition) else {
        return Vec::new();
    };
    elements(c)
        .into_iter()
        .filter_map(|(e, _)| match &e.kind {
            ElementKind::Extends(x) => Some(x.clone()),
            _ => None,
        })
        .collect()
}

/// `extends Base(x = value)`: the default of the inherited parameter x becomes value.
fn apply_modification(clause: &Extends, parameters: &mut [Member]) {
    let Some(m) = &clause.modification else {
        return;
    };
    for argument in &m.arguments {
        let Argument::Modify(e) = argument else {
            continue;
        };
        let (Some(value), [name]) = (
            e.modification.as_ref().and_then(binding_expr),
            e.name.parts.as_slice(),
        ) else {
            continue;
        };
        if let Some(p) = parameters.iter_mut().find(|p| p.name == name.name) {
            p.default = Some(print_expr(value));
        }
    }
}
