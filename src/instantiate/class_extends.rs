//! Class extends (spec 7.3.1): `redeclare model extends M(k = 2) ... end M;` (and
//! `function`, `package`, `record`, `block`, `connector`) inside a class that extends a
//! base holding a replaceable class `M`. The new `M` extends the `M` the base classes hold
//! (its *extended class*, [`Lookup::extended_class`]) with the added elements, sections and
//! modifiers, and replaces it for every component of the class that declares it, as
//! `redeclare model M = ...` would. Without `redeclare` (deprecated since Modelica 3.4) it
//! means the same.
//!
//! The extended class is a base of the new class for every walk of bases (`Lookup::bases`),
//! so its elements count for the redeclaration's check, for name lookup and for modifiers;
//! instances are filled with the extended class first, then the new elements
//! ([`Instantiator::fill_class_extension`]); a function is written out with the extended
//! function's declarations and sections before its own ([`Instantiator::write_out_extension`]).
//!
//! Refused, with the class named: a class extends of a name no base class holds (E0470),
//! of a class not declared `replaceable` (E0471); a call of a partial function, such as a
//! medium's `density` never redeclared (E0472, spec 12.1).
//!
//! Reads the library's class definitions through `Lookup`; changes the instance tree (the
//! elements filled), copies of function definitions, and records errors.

use crate::library::ClassId;
use crate::syntax::ast::{
    ClassBody, ClassDef, Composition, ElementKind, EnumLiterals, Section, Span,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::lookup::{Lookup, elements};
use super::modifier::{Modifier, Scope};
use super::tree::InstanceId;

/// What is wrong with a class extends or with a call of the function it would complete.
#[derive(Clone, Debug, PartialEq)]
pub enum ClassExtensionFault {
    /// `redeclare model extends M` where no base class of the enclosing class holds `M`.
    NoBase { name: String, enclosing: String },
    /// `redeclare model extends M` where the base's `M` is not replaceable.
    NotReplaceable { name: String, declared: String },
    /// A call of a function declared `partial`.
    PartialFunction { name: String },
}

impl ClassExtensionFault {
    pub fn code(&self) -> &'static str {
        match self {
            ClassExtensionFault::NoBase { .. } => "E0470",
            ClassExtensionFault::NotReplaceable { .. } => "E0471",
            ClassExtensionFault::PartialFunction { .. } => "E0472",
        }
    }

    /// The message, the label of the place and the rule with its section.
    pub fn words(&self) -> (String, &'static str, &'static str) {
        match self {
            ClassExtensionFault::NoBase { name, enclosing } => (
                format!(
                    "a class extends of `{name}` needs a class `{name}` in the base classes of `{enclosing}`, and none of them holds one"
                ),
                "this class extends",
                "a class extends `redeclare model extends M` extends the replaceable class `M` inherited from a base class of the enclosing class (spec 7.3.1)",
            ),
            ClassExtensionFault::NotReplaceable { name, declared } => (
                format!(
                    "`{name}` cannot be extended and redeclared here: `{declared}` is not declared `replaceable`"
                ),
                "this class extends",
                "a class extends redeclares the class it extends, which must be replaceable (spec 7.3.1, 7.3)",
            ),
            ClassExtensionFault::PartialFunction { name } => (
                format!(
                    "`{name}` is a partial function: it cannot be called until a redeclaration completes it"
                ),
                "this call",
                "a partial class cannot be instantiated, and a partial function cannot be called (spec 4.7, 12.1); redeclare the package or class that holds it",
            ),
        }
    }
}

/// Whether a class definition is a class extends.
pub(crate) fn is_class_extension(def: &ClassDef) -> bool {
    matches!(def.body, ClassBody::Extends { .. })
}

impl Lookup<'_> {
    /// The class a class extends `class` extends: the member of its name in the base
    /// classes of the class that holds it (spec 7.3.1).
    pub fn extended_class(&self, class: ClassId) -> Option<ClassId> {
        let def = self.library.def(class)?;
        if !is_class_extension(def) {
            return None;
        }
        let info = self.library.class(class);
        let enclosing = info.parent?;
        let enclosing_def = self.library.def(enclosing)?;
        self.bases(enclosing, enclosing_def)
            .into_iter()
            .filter(|&b| b != enclosing)
            .find_map(|b| self.member(b, &info.name))
            .filter(|&found| found != class)
    }
}

impl<'a> Instantiator<'a> {
    /// Fills instance `id` with class extends `class`: its extended class under the class
    /// extends' modification (and `modifier`), then its own elements and sections.
    pub(crate) fn fill_class_extension(
        &mut self,
        id: InstanceId,
        class: ClassId,
        def: &'a ClassDef,
        modifier: &mut Modifier<'a>,
        chain: &mut Vec<ClassId>,
    ) {
        let ClassBody::Extends { modification, .. } = &def.body else {
            return;
        };
        let Some(base) = self.lookup.extended_class(class) else {
            self.no_extended_class(class, def.span);
            return;
        };
        let scope = Scope {
            instance: Some(id),
            class,
        };
        let own = modification
            .as_ref()
            .map(|m| Modifier::from_arguments(m, scope))
            .unwrap_or_default();
        let mut merged = std::mem::take(modifier).merged_over(own);
        self.element_redeclarations(id, class, def, &mut merged);
        self.apply_class_redeclarations(id, class, &mut merged);
        chain.push(class);
        self.fill_inherited(id, base, &mut merged, chain);
        self.fill_own_elements(id, class, def, &mut merged, chain);
        chain.pop();
        self.collect_equations(id, class, def);
        *modifier = merged;
    }

    /// E0470 for class extends `class`, whose name no base of its enclosing class holds.
    fn no_extended_class(&mut self, class: ClassId, span: Span) {
        let info = self.library.class(class);
        let fault = ClassExtensionFault::NoBase {
            name: info.name.clone(),
            enclosing: info
                .parent
                .map_or_else(String::new, |p| self.library.full_name(p)),
        };
        self.error(InstErrorKind::ClassExtension { fault }, span);
    }

    /// The fault of class extends `target`, if any: no base of its enclosing class holds
    /// its name (E0470), or the class it extends is not replaceable (E0471).
    pub(crate) fn class_extension_fault(&self, target: ClassId) -> Option<ClassExtensionFault> {
        let info = self.library.class(target);
        let name = info.name.clone();
        let Some(extended) = self.lookup.extended_class(target) else {
            let enclosing = info
                .parent
                .map_or_else(String::new, |p| self.library.full_name(p));
            return Some(ClassExtensionFault::NoBase { name, enclosing });
        };
        let declared = self.library.full_name(extended);
        (!self.declared_replaceable(extended))
            .then_some(ClassExtensionFault::NotReplaceable { name, declared })
    }

    /// Whether class `class` is declared `replaceable` in the class that holds it.
    fn declared_replaceable(&self, class: ClassId) -> bool {
        let info = self.library.class(class);
        let Some(owner) = info.parent.and_then(|p| self.library.def(p)) else {
            return false;
        };
        elements(owner).into_iter().any(|(e, _)| {
            matches!(&e.kind, ElementKind::Class { prefixes, class: c, .. }
                if c.name.name == info.name && prefixes.replaceable)
        })
    }

    /// Whether function `class` may be called as `name`: not partial, and, if a class
    /// extends, one of a replaceable function of a base (else the error is recorded).
    pub(crate) fn check_callable(&mut self, class: ClassId, name: &str, span: Span) -> bool {
        let Some(def) = self.library.def(class) else {
            return true;
        };
        let fault = if def.partial {
            Some(ClassExtensionFault::PartialFunction {
                name: name.to_string(),
            })
        } else if is_class_extension(def) {
            self.class_extension_fault(class)
        } else {
            None
        };
        match fault {
            Some(fault) => {
                self.error(InstErrorKind::ClassExtension { fault }, span);
                false
            }
            None => true,
        }
    }

    /// A function defined by class extends, written out as a long class: the extended
    /// function's (self-contained) public elements before its own, the extended function's
    /// other sections before its own, its external clause if it has none. A class extends
    /// with a modification, or whose extended class is not found, is left as it is.
    pub(crate) fn write_out_extension(&self, class: ClassId, def: &mut ClassDef, depth: usize) {
        if !matches!(
            &def.body,
            ClassBody::Extends {
                modification: None,
                ..
            }
        ) {
            return;
        }
        let Some(base) = self.lookup.extended_class(class) else {
            return;
        };
        let Some(inherited) = self
            .self_contained_at(base, depth + 1)
            .and_then(|d| into_composition(d.body))
        else {
            return;
        };
        let placeholder = ClassBody::Enumeration {
            literals: EnumLiterals::Open,
            description: Default::default(),
        };
        if let ClassBody::Extends {
            description,
            composition,
            end_name,
            ..
        } = std::mem::replace(&mut def.body, placeholder)
        {
            def.body = ClassBody::Long {
                description,
                composition: joined(inherited, composition),
                end_name,
            };
        }
    }
}

/// The composition of a class written out in full, or of a class extends.
fn into_composition(body: ClassBody) -> Option<Composition> {
    match body {
        ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. } => {
            Some(composition)
        }
        _ => None,
    }
}

/// `own` after the extended class's parts: its public elements first, its other sections
/// before the own ones, its external clause when `own` has none.
fn joined(inherited: Composition, mut own: Composition) -> Composition {
    let mut public = inherited.elements;
    let mut sections = Vec::new();
    for section in inherited.sections {
        match section {
            Section::Public(mut list) => public.append(&mut list),
            other => sections.push(other),
        }
    }
    public.append(&mut own.elements);
    sections.append(&mut own.sections);
    Composition {
        elements: public,
        sections,
        external: own.external.or(inherited.external),
        annotation: own.annotation,
    }
}

impl Instantiator<'_> {
    /// Whether `target` is a class extends written in `class` itself.
    pub(crate) fn is_own_extension(&self, class: ClassId, target: ClassId) -> bool {
        self.library.class(target).parent == Some(class)
            && self.library.def(target).is_some_and(is_class_extension)
    }
}
