//! Units of declarations for the documentation: the `unit` (and `displayUnit`) a component
//! modification gives, or else the one of its type, following short type definitions such
//! as `type Pressure = Real(final unit = "Pa")`. Also the name lookup the documentation
//! uses (a name in the scope of a class and its enclosing packages). Reads the library only.

use crate::library::{ClassId, Library};
use crate::syntax::ast::{ClassBody, ExprKind, Modification, Name};
use crate::syntax::printer::print_name;

use super::model::{binding_expr, find_modification, text_of};

/// How many short type definitions are followed before giving up (a cycle).
const MAX_TYPE_DEPTH: usize = 16;

/// The unit of a declaration.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Unit {
    /// `unit` and, when given, `displayUnit`.
    Given {
        unit: String,
        display: Option<String>,
    },
    /// A `Real` without a unit.
    Missing,
    /// Not a real number (Integer, Boolean, String, a record, an enumeration, a connector).
    NotApplicable,
}

/// The class `name` as seen from the class `scope`: looked up in `scope`, then in each
/// enclosing class, then from the top level.
pub fn resolve(library: &Library, scope: ClassId, name: &str) -> Option<ClassId> {
    let name = name.trim_start_matches('.');
    let mut at = Some(scope);
    while let Some(class) = at {
        let full = format!("{}.{name}", library.full_name(class));
        if let Some(found) = library.find_id(&full) {
            return Some(found);
        }
        at = library.class(class).parent;
    }
    library.find_id(name)
}

/// The unit of a component of type `type_name` declared in `scope` with `modification`.
pub fn unit_of(
    library: &Library,
    scope: ClassId,
    type_name: &Name,
    modification: Option<&Modification>,
) -> Unit {
    let mut display = modification.and_then(|m| string_argument(m, "displayUnit"));
    if let Some(unit) = modification.and_then(|m| string_argument(m, "unit")) {
        return Unit::Given { unit, display };
    }
    let (mut scope, mut name) = (scope, print_name(type_name));
    for _ in 0..MAX_TYPE_DEPTH {
        match name.as_str() {
            "Real" => return Unit::Missing,
            "Integer" | "Boolean" | "String" => return Unit::NotApplicable,
            _ => {}
        }
        let Some(class) = resolve(library, scope, &name) else {
            return Unit::NotApplicable;
        };
        let Some(ClassBody::Short {
            base,
            modification: m,
            ..
        }) = library.def(class).map(|d| &d.body)
        else {
            return Unit::NotApplicable;
        };
        let m = m.as_ref().map(|args| Modification {
            arguments: Some(args.clone()),
            binding: None,
        });
        if display.is_none() {
            display = m.as_ref().and_then(|m| string_argument(m, "displayUnit"));
        }
        if let Some(unit) = m.as_ref().and_then(|m| string_argument(m, "unit")) {
            return Unit::Given { unit, display };
        }
        scope = library.class(class).parent.unwrap_or(class);
        name = print_name(base);
    }
    Unit::NotApplicable
}

/// The string bound to the argument `name` of a modification: `(unit = "Pa")`.
fn string_argument(m: &Modification, name: &str) -> Option<String> {
    let argument = find_modification(m.arguments.as_ref()?, name)?;
    match &binding_expr(argument)?.kind {
        ExprKind::String(s) => text_of(std::slice::from_ref(s)),
        _ => None,
    }
}
