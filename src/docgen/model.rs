//! What the documentation says about one class, read from its AST: kind, description
//! string, `Documentation(info = ...)`, extends clauses, parameters (type, unit, default,
//! description) and connectors, own and inherited. Reads the [`Library`]; changes nothing.

use crate::library::{ClassId, Library};
use crate::syntax::ast::{
    Argument, Causality, ClassBody, ClassDef, ClassKind, ClassModification, ComponentClause,
    ComponentDecl, Composition, Element, ElementKind, EnumLiterals, Expr, ExprKind, Modification,
    ModificationValue, Section, StringLit, Subscript, Variability,
};
use crate::syntax::printer::{print_expr, print_name};

use super::units::{Unit, unit_of};

/// One documented class.
#[derive(Clone, Debug)]
pub struct ClassDoc {
    pub id: ClassId,
    pub full_name: String,
    /// `model`, `block`, `connector`, `partial model`, ...
    pub kind: String,
    pub class_kind: ClassKind,
    pub partial: bool,
    /// A short class (`type T = Real(...)`, `connector C = D`): its right-hand side.
    pub short: Option<String>,
    pub description: Option<String>,
    /// The raw HTML of `Documentation(info = ...)`.
    pub info: Option<String>,
    /// Its own equation and algorithm sections as Modelica text.
    pub equations: Option<String>,
    /// Base classes as written.
    pub extends: Vec<String>,
    pub parameters: Vec<Member>,
    pub connectors: Vec<Member>,
}

/// A parameter or connector of a class.
#[derive(Clone, Debug)]
pub struct Member {
    pub name: String,
    /// The type with array dimensions: `Units.Pressure`, `Real[n, 2]`.
    pub type_name: String,
    pub unit: Unit,
    pub default: Option<String>,
    pub description: Option<String>,
    pub is_final: bool,
    pub protected: bool,
    /// The base class it comes from, when inherited.
    pub inherited_from: Option<String>,
    /// `input`, `output` or empty.
    pub direction: &'static str,
}

/// The string a literal stands for, with its escapes resolved.
pub(super) fn text_of(strings: &[StringLit]) -> Option<String> {
    let text: String = strings
        .iter()
        .map(|s| crate::eval::unescape(&s.raw))
        .collect();
    (!text.trim().is_empty()).then_some(text)
}

/// Reads the class `id`; `None` when it has no definition (a file that did not parse).
pub fn class_doc(library: &Library, id: ClassId) -> Option<ClassDoc> {
    let def = library.def(id)?;
    let mut doc = ClassDoc {
        id,
        full_name: library.full_name(id),
        kind: kind_word(def),
        class_kind: def.kind,
        partial: def.partial,
        short: short_text(def),
        description: text_of(class_description(def)),
        info: composition(def).and_then(|c| info_of(c.annotation.as_ref())),
        equations: super::equations::equations_text(def),
        extends: Vec::new(),
        parameters: Vec::new(),
        connectors: Vec::new(),
    };
    if let ClassBody::Short { description, .. } = &def.body {
        doc.info = info_of(description.annotation.as_ref());
    }
    if let Some(c) = composition(def) {
        read_elements(library, id, c, &mut doc);
    }
    Some(doc)
}

fn kind_word(def: &ClassDef) -> String {
    let kind = match def.kind {
        ClassKind::Class => "class",
        ClassKind::Model => "model",
        ClassKind::Record | ClassKind::OperatorRecord => "record",
        ClassKind::Block => "block",
        ClassKind::Connector | ClassKind::ExpandableConnector => "connector",
        ClassKind::Type => "type",
        ClassKind::Package => "package",
        ClassKind::Function { .. } => "function",
        ClassKind::Operator => "operator",
    };
    match def.partial {
        true => format!("partial {kind}"),
        false => kind.to_string(),
    }
}

fn class_description(def: &ClassDef) -> &[StringLit] {
    match &def.body {
        ClassBody::Long { description, .. } | ClassBody::Extends { description, .. } => description,
        ClassBody::Short { description, .. }
        | ClassBody::Enumeration { description, .. }
        | ClassBody::Der { description, .. } => &description.strings,
    }
}

pub(super) fn composition(def: &ClassDef) -> Option<&Composition> {
    match &def.body {
        ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. } => {
            Some(composition)
        }
        _ => None,
    }
}

fn short_text(def: &ClassDef) -> Option<String> {
    if let ClassBody::Enumeration { literals, .. } = &def.body {
        let names = match literals {
            EnumLiterals::Open => vec![":".to_string()],
            EnumLiterals::List(l) => l.iter().map(|l| l.name.name.to_string()).collect(),
        };
        return Some(format!("enumeration({})", names.join(", ")));
    }
    let ClassBody::Short {
        causality,
        base,
        modification,
        ..
    } = &def.body
    else {
        return None;
    };
    let prefix = match causality {
        Some(Causality::Input) => "input ",
        Some(Causality::Output) => "output ",
        None => "",
    };
    let modification = modification
        .as_ref()
        .map(crate::syntax::printer::print_class_modification)
        .unwrap_or_default();
    Some(format!("{prefix}{}{modification}", print_name(base)))
}

/// The `info` string of a `Documentation(...)` annotation.
fn info_of(annotation: Option<&ClassModification>) -> Option<String> {
    let documentation = find_modification(annotation?, "Documentation")?;
    let info = find_modification(documentation.arguments.as_ref()?, "info")?;
    match binding_expr(info)? {
        Expr {
            kind: ExprKind::String(s),
            ..
        } => text_of(std::slice::from_ref(s)),
        _ => None,
    }
}

/// The modification of the argument `name` (one identifier) of a class modification.
pub(super) fn find_modification<'a>(
    m: &'a ClassModification,
    name: &str,
) -> Option<&'a Modification> {
    m.arguments.iter().find_map(|a| match a {
        Argument::Modify(e) if e.name.parts.len() == 1 && e.name.parts[0].name == name => {
            e.modification.as_ref()
        }
        _ => None,
    })
}

pub(super) fn binding_expr(m: &Modification) -> Option<&Expr> {
    match &m.binding.as_ref()?.value {
        ModificationValue::Expr(e) => Some(e),
        ModificationValue::Break(_) => None,
    }
}

/// The elements of a composition with whether each is protected.
pub(super) fn elements(c: &Composition) -> Vec<(&Element, bool)> {
    let mut out: Vec<(&Element, bool)> = c.elements.iter().map(|e| (e, false)).collect();
    for section in &c.sections {
        match section {
            Section::Public(es) => out.extend(es.iter().map(|e| (e, false))),
            Section::Protected(es) => out.extend(es.iter().map(|e| (e, true))),
            _ => {}
        }
    }
    out
}

fn read_elements(library: &Library, id: ClassId, c: &Composition, doc: &mut ClassDoc) {
    let is_function = matches!(doc.class_kind, ClassKind::Function { .. });
    for (element, protected) in elements(c) {
        match &element.kind {
            ElementKind::Extends(e) => doc.extends.push(print_name(&e.base)),
            ElementKind::Component {
                prefixes, clause, ..
            } => {
                for decl in &clause.components {
                    let m = member(library, id, clause, decl, prefixes.is_final, protected);
                    let parameter = matches!(
                        clause.prefix.variability,
                        Some(Variability::Parameter | Variability::Constant)
                    );
                    if parameter && !is_function {
                        doc.parameters.push(m);
                    } else if !protected && is_connector(library, id, clause) {
                        doc.connectors.push(m);
                    }
                }
            }
            _ => {}
        }
    }
}

fn member(
    library: &Library,
    scope: ClassId,
    clause: &ComponentClause,
    decl: &ComponentDecl,
    is_final: bool,
    protected: bool,
) -> Member {
    let mut dims: Vec<String> = clause.subscripts.iter().map(subscript).collect();
    dims.extend(decl.subscripts.iter().map(subscript));
    let mut type_name = print_name(&clause.type_name);
    if !dims.is_empty() {
        type_name = format!("{type_name}[{}]", dims.join(", "));
    }
    Member {
        name: decl.name.name.to_string(),
        type_name,
        unit: unit_of(
            library,
            scope,
            &clause.type_name,
            decl.modification.as_ref(),
        ),
        default: decl
            .modification
            .as_ref()
            .and_then(binding_expr)
            .map(print_expr),
        description: text_of(&decl.description.strings),
        is_final,
        protected,
        inherited_from: None,
        direction: match clause.prefix.causality {
            Some(Causality::Input) => "input",
            Some(Causality::Output) => "output",
            None => "",
        },
    }
}

fn subscript(s: &Subscript) -> String {
    match s {
        Subscript::All(_) => ":".to_string(),
        Subscript::Expr(e) => print_expr(e),
    }
}

/// A signal (declared `input`/`output`) or a component whose type is a connector.
fn is_connector(library: &Library, scope: ClassId, clause: &ComponentClause) -> bool {
    if clause.prefix.causality.is_some() {
        return true;
    }
    let name = print_name(&clause.type_name);
    super::units::resolve(library, scope, &name)
        .and_then(|c| library.def(c))
        .is_some_and(|d| {
            matches!(
                d.kind,
                ClassKind::Connector | ClassKind::ExpandableConnector
            )
        })
}
