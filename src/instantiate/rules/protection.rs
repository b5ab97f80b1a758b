//! Rules on protected elements and the one namespace of a class (spec 4.1, 5.3.2, 7.3.3):
//! a protected element is modified only in an `extends` clause (not inside a component) or
//! on its own declaration and never redeclared from outside, a redeclaration keeps the
//! element public or protected, and a component does not take the name of the first part of
//! a type name its class uses (`P.Q P;`, spec 5.3.2).
//!
//! Reads the declarations of the classes the instance tree was built from, the classes
//! their modifiers reach and their base classes; adds errors.

use super::Rule;
use super::imports::element_names;
use crate::instantiate::Instantiator;
use crate::instantiate::lookup::{TypeRef, elements};
use crate::library::ClassId;
use crate::syntax::ast::{
    Argument, ClassBody, ClassDef, ClassModification, Element, ElementKind, RedeclaredElement, Span,
};

impl<'a> Instantiator<'a> {
    /// The protection and namespace rules of one class.
    pub(super) fn protection_rules(&mut self, class: ClassId, def: &'a ClassDef) {
        for (element, protected) in elements(def) {
            match &element.kind {
                ElementKind::Component {
                    prefixes, clause, ..
                } => {
                    if prefixes.redeclare {
                        self.redeclared_visibility(class, element, protected);
                    }
                    self.hidden_type(class, &clause.type_name, element.span);
                    let Some(TypeRef::Class(ty)) =
                        self.lookup.class(Some(class), &clause.type_name)
                    else {
                        continue;
                    };
                    for decl in &clause.components {
                        if let Some(args) = decl
                            .modification
                            .as_ref()
                            .and_then(|m| m.arguments.as_ref())
                        {
                            self.outside_modifiers(ty, args, true);
                        }
                    }
                }
                ElementKind::Class { prefixes, .. } if prefixes.redeclare => {
                    self.redeclared_visibility(class, element, protected);
                }
                ElementKind::Extends(e) => {
                    if let (Some(TypeRef::Class(base)), Some(args)) =
                        (self.lookup.base_class(class, &e.base), &e.modification)
                    {
                        self.outside_modifiers(base, args, false);
                    }
                }
                _ => {}
            }
        }
        if let ClassBody::Short {
            base,
            modification: Some(args),
            ..
        } = &def.body
            && let Some(TypeRef::Class(b)) =
                self.lookup.class(self.library.class(class).parent, base)
        {
            self.outside_modifiers(b, args, false);
        }
    }

    /// The modifiers `args` of a component of class `ty` (`strict`) or of a base class: in
    /// a base class's own arguments protected elements may be modified, but not inside them.
    fn outside_modifiers(&mut self, ty: ClassId, args: &'a ClassModification, strict: bool) {
        for arg in &args.arguments {
            match arg {
                Argument::Modify(m) => {
                    let mut at = Some(ty);
                    for (k, part) in m.name.parts.iter().enumerate() {
                        let Some(class) = at else { break };
                        at = self.modified_element(class, &part.name, strict || k > 0, m.span);
                    }
                    if let (Some(inner), Some(nested)) = (
                        at,
                        m.modification.as_ref().and_then(|x| x.arguments.as_ref()),
                    ) {
                        self.outside_modifiers(inner, nested, true);
                    }
                }
                Argument::Redeclare(r) if strict => {
                    let name = match &r.element {
                        RedeclaredElement::Class(c) => c.name.name.as_str(),
                        RedeclaredElement::Component(c) => {
                            c.components.first().map_or("", |d| d.name.name.as_str())
                        }
                    };
                    self.modified_element(ty, name, true, r.span);
                }
                _ => {}
            }
        }
    }

    /// Element `name` of `class` as a modifier reaches it: an error if it is protected and
    /// `strict`; the class of the component, for the modifiers nested in it.
    fn modified_element(
        &mut self,
        class: ClassId,
        name: &str,
        strict: bool,
        at: Span,
    ) -> Option<ClassId> {
        let (element, protected) = self.declared_element(class, name, 0)?;
        if strict && protected {
            let message = format!(
                "`{name}` is a protected element of `{}` and is modified or redeclared from \
                 outside",
                self.library.full_name(class)
            );
            self.broken(Rule::ProtectedModified, message, at);
            return None;
        }
        match &element.kind {
            ElementKind::Component { clause, .. } => {
                let owner = self.element_owner(class, element)?;
                match self.lookup.class(Some(owner), &clause.type_name)? {
                    TypeRef::Class(c) => Some(c),
                    TypeRef::Builtin(_) => None,
                }
            }
            _ => None,
        }
    }

    /// The class among `class` and its bases whose text holds `element`.
    fn element_owner(&self, class: ClassId, element: &Element) -> Option<ClassId> {
        let library = self.library;
        let def = library.def(class)?;
        if elements(def).iter().any(|(e, _)| std::ptr::eq(*e, element)) {
            return Some(class);
        }
        self.lookup
            .bases(class, def)
            .into_iter()
            .filter(|&b| b != class)
            .find_map(|b| self.element_owner(b, element))
    }

    /// A redeclaration in `class` of an inherited element that is protected there while
    /// the redeclaration is public, or the other way round (spec 7.3.3).
    fn redeclared_visibility(&mut self, class: ClassId, element: &'a Element, protected: bool) {
        let library = self.library;
        let Some(def) = library.def(class) else {
            return;
        };
        for name in element_names(element) {
            let inherited = self
                .lookup
                .bases(class, def)
                .into_iter()
                .find_map(|b| self.declared_element(b, name, 0));
            if let Some((_, base_protected)) = inherited
                && base_protected != protected
            {
                let (was, now) = if base_protected {
                    ("protected", "public")
                } else {
                    ("public", "protected")
                };
                let message = format!("`{name}` is {was} in the base class and redeclared {now}");
                self.broken(Rule::ProtectedModified, message, element.span);
            }
        }
    }

    /// A component type name whose first part is a component of `class` (spec 5.3.2: `M M;`
    /// `P.Q P;`): the lookup of the type would find the component.
    fn hidden_type(&mut self, class: ClassId, type_name: &crate::syntax::ast::Name, at: Span) {
        if type_name.global {
            return;
        }
        let Some(first) = type_name.parts.first() else {
            return;
        };
        if let Some((element, _)) = self.declared_element(class, &first.name, 0)
            && matches!(element.kind, ElementKind::Component { .. })
        {
            let message = format!(
                "the type name `{}` starts with `{}`, which is a component of `{}`",
                type_name.dotted(),
                first.name,
                self.library.full_name(class)
            );
            self.broken(Rule::ComponentHidesType, message, at);
        }
    }
}
