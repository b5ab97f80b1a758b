//! Names that are not components: constants of enclosing packages (also through imports
//! and redeclared packages, and inherited), literals of enumeration types and of the
//! predefined enumerations. Each is replaced by its value.
//!
//! Reads the library's class definitions; changes nothing.

use crate::flat::{FlatExpr, Literal};
use crate::library::ClassId;
use crate::syntax::ast::{ComponentRef, ElementKind, Expr, Name, Variability};

use super::Instantiator;
use super::expr::{Locals, Shaped};
use super::lookup::{TypeRef, elements};
use super::modifier::Scope;

impl<'a> Instantiator<'a> {
    /// `P.c` or `c`: a constant declared in an enclosing package, replaced by its value;
    /// `P.c[i, j]` its elements. `None` when `r` names no package constant, `Some(None)`
    /// when it does and its value or subscripts gave an error.
    pub(crate) fn package_constant(
        &mut self,
        r: &'a ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Shaped>> {
        let (last, packages) = r.parts.split_last()?;
        if packages.iter().any(|p| !p.subscripts.is_empty()) {
            return None;
        }
        let value = self.unsubscripted_constant(r, scope, locals)?;
        if last.subscripts.is_empty() {
            return Some(value);
        }
        Some(self.subscript_value(value?, &last.subscripts, scope, locals, r.span))
    }

    /// The value of the package constant `r` names, its subscripts left out.
    fn unsubscripted_constant(
        &mut self,
        r: &'a ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Shaped>> {
        let names: Vec<&str> = r.parts.iter().map(|p| p.ident.name.as_str()).collect();
        let (last, packages) = names.split_last()?;
        let class = if packages.is_empty() {
            self.context_constant_owner(scope.instance, scope.class, last)
                .or_else(|| self.constant_owner(scope.class, last))?
        } else {
            let name = r.as_name(packages.len());
            match self.class_in_scope(scope.instance, scope.class, &name)? {
                TypeRef::Class(c) => c,
                TypeRef::Builtin(_) => return None,
            }
        };
        if let Some(literal) = self.enumeration_member(class, last) {
            return Some(Some(Shaped::scalar(literal)));
        }
        let (owner, binding) = self.inherited_constant(class, last, 0)?;
        Some(self.translate(
            binding,
            Scope {
                instance: None,
                class: owner,
            },
            locals,
        ))
    }

    /// `getInstanceName()` written in `instance` (spec 3.7.4): the simple name of the class
    /// simulated, then the path of the instance (`Vehicle.engine.controller`).
    pub(crate) fn instance_name(&self, instance: Option<super::tree::InstanceId>) -> FlatExpr {
        let root = match self.tree.instances.first().map(|r| &r.kind) {
            Some(super::tree::InstanceKind::Composite { class, .. }) => {
                self.library.full_name(*class)
            }
            _ => String::new(),
        };
        let simple = root.rsplit('.').next().unwrap_or_default();
        let path = instance
            .map(|i| self.instance(i).path.as_str())
            .unwrap_or("");
        let name = match path {
            "" => simple.to_string(),
            path => format!("{simple}.{path}"),
        };
        FlatExpr::Literal(Literal::String(name))
    }

    /// The binding of the package constant `r` (`c`, `P.c`) written in `class` (for
    /// `instance`), with the class declaring it; for the evaluator.
    pub(crate) fn package_constant_binding(
        &self,
        instance: Option<super::tree::InstanceId>,
        class: ClassId,
        r: &ComponentRef,
    ) -> Option<(ClassId, &'a Expr)> {
        if r.parts.iter().any(|p| !p.subscripts.is_empty()) {
            return None;
        }
        let (last, packages) = r.parts.split_last()?;
        let owner = if packages.is_empty() {
            let name = &last.ident.name;
            self.context_constant_owner(instance, class, name)
                .or_else(|| self.constant_owner(class, name))?
        } else {
            match self.class_in_scope(instance, class, &r.as_name(packages.len()))? {
                TypeRef::Class(c) => c,
                TypeRef::Builtin(_) => return None,
            }
        };
        self.inherited_constant(owner, &last.ident.name, 0)
    }

    /// The package that an `import P.name;` (or `import P.*;`) of class `c` itself brings
    /// constant `name` from.
    fn imported_constant_in(&self, c: ClassId, name: &str) -> Option<ClassId> {
        use crate::syntax::ast::ImportKind;
        let imports: Vec<&crate::syntax::ast::Import> = self
            .library
            .def(c)
            .map(elements)
            .unwrap_or_default()
            .into_iter()
            .filter_map(|(e, _)| match &e.kind {
                ElementKind::Import(import) => Some(import),
                _ => None,
            })
            .collect();
        // Qualified imports name `name` itself and come first; unqualified ones after.
        let qualified = imports.iter().filter_map(|import| match &import.kind {
            ImportKind::Qualified(n) if n.parts.last().is_some_and(|p| p.name == name) => {
                Some(Name {
                    global: n.global,
                    parts: n.parts[..n.parts.len() - 1].to_vec(),
                    span: n.span,
                })
            }
            ImportKind::Multiple { name: n, idents } if idents.iter().any(|i| i.name == name) => {
                Some(n.clone())
            }
            _ => None,
        });
        let unqualified = imports.iter().filter_map(|import| match &import.kind {
            ImportKind::Unqualified(n) => Some(n.clone()),
            _ => None,
        });
        let holding = |package: &Name| match self.lookup.class(Some(c), package) {
            Some(TypeRef::Class(p)) if self.inherited_constant(p, name, 0).is_some() => Some(p),
            _ => None,
        };
        let qualified: Vec<Name> = qualified.collect();
        if let Some(p) = qualified
            .iter()
            .filter(|n| !n.parts.is_empty())
            .find_map(holding)
        {
            return Some(p);
        }
        // Only public elements come through unqualified imports, and two unqualified
        // imports providing the name is an error (spec 5.3.1).
        let public = |p: &ClassId| {
            !self
                .declared_element(*p, name, 0)
                .is_some_and(|(_, hidden)| hidden)
        };
        let mut found =
            unqualified.filter_map(|n| holding(&n).filter(public).map(|p| (n.dotted(), p)));
        let (package, first) = found.next()?;
        if let Some((other, _)) = found.next() {
            self.lookup.note_import_conflict(c, name, package, other);
        }
        Some(first)
    }

    /// The class whose constant `name` a simple name written in `from` denotes (spec 5.3.1):
    /// in each class from `from` outwards, its own constant, then its imports (spec 13.2.1:
    /// an import of an inner class hides a constant of an enclosing one).
    fn constant_owner(&self, from: ClassId, name: &str) -> Option<ClassId> {
        let mut at = Some(from);
        while let Some(c) = at {
            // Declared or inherited (spec 5.3.1: the enclosing classes' elements include
            // their bases'; `Water.f` reads `R` that `Water` inherits and its extends sets).
            if self.inherited_constant(c, name, 0).is_some() {
                return Some(c);
            }
            if let Some(p) = self.imported_constant_in(c, name) {
                return Some(p);
            }
            if self.library.def(c).is_some_and(|d| d.encapsulated) {
                return None; // the lookup stops at an encapsulated class (spec 5.3.1)
            }
            at = self.library.class(c).parent;
        }
        None
    }

    /// Constant `name` of `class` or of a class it extends (a short class `P = Q` included),
    /// with the class that declares it.
    fn inherited_constant(
        &self,
        class: ClassId,
        name: &str,
        depth: usize,
    ) -> Option<(ClassId, &'a Expr)> {
        let def = self.library.def(class)?;
        if let Some(binding) = constant_binding(def, name) {
            return Some((class, binding));
        }
        // `extends PartialMedium(final singleState = true)`: a modifier of an extends
        // clause (or of a short class) gives the inherited constant its value here.
        if let Some(binding) = inherited_modifier_binding(def, name) {
            return Some((class, binding));
        }
        if depth > 32 {
            return None;
        }
        self.lookup
            .bases(class, def)
            .into_iter()
            .find_map(|b| self.inherited_constant(b, name, depth + 1))
    }

    /// `E.literal` as a value for the evaluator: a literal of an enumeration type visible
    /// from `class` (for `instance`), or of a predefined enumeration.
    pub(crate) fn enumeration_value(
        &self,
        instance: Option<super::tree::InstanceId>,
        class: ClassId,
        r: &ComponentRef,
    ) -> Option<crate::eval::Value> {
        let (last, packages) = r.parts.split_last()?;
        if packages.is_empty() || r.parts.iter().any(|p| !p.subscripts.is_empty()) {
            return None;
        }
        let literal = match enumeration_literal(r) {
            Some(l) => l,
            None => match self.class_in_scope(instance, class, &r.as_name(packages.len()))? {
                TypeRef::Class(c) => self.enumeration_member(c, &last.ident.name)?,
                TypeRef::Builtin(_) => return None,
            },
        };
        match literal {
            FlatExpr::Literal(Literal::Enum {
                type_name,
                literal,
                index,
            }) => Some(crate::eval::Value::Enum {
                type_name,
                index,
                literal,
            }),
            _ => None,
        }
    }

    /// `E.literal` for an enumeration type `E`.
    fn enumeration_member(&self, class: ClassId, literal: &str) -> Option<FlatExpr> {
        use crate::syntax::ast::{ClassBody, EnumLiterals};
        let def = self.library.def(class)?;
        let ClassBody::Enumeration {
            literals: EnumLiterals::List(list),
            ..
        } = &def.body
        else {
            return None;
        };
        let index = list.iter().position(|l| l.name.name == literal)?;
        let type_name = self.library.full_name(class);
        let literal = literal.to_string();
        Some(FlatExpr::Literal(Literal::Enum {
            type_name,
            literal,
            index: index as u32 + 1,
        }))
    }
}

/// The binding of constant (or parameter) `name` declared in a class.
fn constant_binding<'d>(def: &'d crate::syntax::ast::ClassDef, name: &str) -> Option<&'d Expr> {
    for (element, _) in elements(def) {
        let ElementKind::Component { clause, .. } = &element.kind else {
            continue;
        };
        if clause.prefix.variability != Some(Variability::Constant) {
            continue;
        }
        for decl in clause.components.iter().filter(|d| d.name.name == name) {
            let binding = decl.modification.as_ref()?.binding.as_ref()?;
            if let crate::syntax::ast::ModificationValue::Expr(e) = &binding.value {
                return Some(e);
            }
        }
    }
    None
}

/// The value `name = e` that a modifier of one of the class's extends clauses, of its
/// short definition `P = Q(name = e)` or of its class extends gives an inherited element.
fn inherited_modifier_binding<'d>(
    def: &'d crate::syntax::ast::ClassDef,
    name: &str,
) -> Option<&'d Expr> {
    use crate::syntax::ast::ClassBody;
    let own = match &def.body {
        ClassBody::Short { modification, .. } | ClassBody::Extends { modification, .. } => {
            modification.as_ref()
        }
        _ => None,
    };
    let clauses = elements(def)
        .into_iter()
        .filter_map(|(e, _)| match &e.kind {
            ElementKind::Extends(x) => x.modification.as_ref(),
            _ => None,
        });
    own.into_iter()
        .chain(clauses)
        .find_map(|m| modifier_binding(m, name))
}

/// The binding of `name = e` among a class modification's arguments.
fn modifier_binding<'d>(
    m: &'d crate::syntax::ast::ClassModification,
    name: &str,
) -> Option<&'d Expr> {
    use crate::syntax::ast::{Argument, ModificationValue};
    m.arguments.iter().find_map(|a| match a {
        Argument::Modify(x) if x.name.parts.len() == 1 && x.name.parts[0].name == name => {
            match &x.modification.as_ref()?.binding.as_ref()?.value {
                ModificationValue::Expr(e) => Some(e),
                _ => None,
            }
        }
        _ => None,
    })
}

/// The predefined enumeration types (spec 4.9.7 `StateSelect`, 8.3.7 `AssertionLevel`)
/// with their literals in order.
pub(crate) const PREDEFINED_ENUMERATIONS: &[(&str, &[&str])] = &[
    (
        "StateSelect",
        &["never", "avoid", "default", "prefer", "always"],
    ),
    ("AssertionLevel", &["error", "warning"]),
];

/// `StateSelect.prefer`, `AssertionLevel.warning`: literals of predefined enumerations.
pub(crate) fn enumeration_literal(r: &ComponentRef) -> Option<FlatExpr> {
    let [ty, literal] = r.parts.as_slice() else {
        return None;
    };
    let (type_name, literals) = PREDEFINED_ENUMERATIONS
        .iter()
        .find(|(name, _)| *name == ty.ident.name)?;
    let index = literals.iter().position(|l| *l == literal.ident.name)?;
    Some(FlatExpr::Literal(Literal::Enum {
        type_name: type_name.to_string(),
        literal: literal.ident.name.to_string(),
        index: index as u32 + 1,
    }))
}
