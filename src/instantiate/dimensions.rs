//! The array dimensions of one component declaration, known when compiling (spec 10.1):
//! each subscript a non-negative Integer; a `:` takes the size of the binding in that
//! dimension, from its value or, when the value is not known yet (`reset[:] = {a.y, b.y}`
//! with variables `a.y`, `b.y`), from the shape of the expression; and a size may name the
//! declaration itself (`parameter Real A[:, size(A, 1)] = [1, 0; 0, 1]`), read from its
//! binding (a declaration with a `:` only).
//!
//! Reads the instance tree and the binding; records errors. While the sizes are evaluated,
//! the instance tree's `declaring` holds the declaration and its binding's sizes, for the
//! evaluator's `size`.

use crate::eval::Value;
use crate::library::ClassId;
use crate::syntax::ast::{
    ClassBody, ComponentClause, ComponentRef, ElementKind, Expr, ExprKind, Name, Span, Subscript,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::Locals;
use super::lookup::{TypeRef, elements};
use super::modifier::{ModValue, Scope};
use super::tree::{InstanceId, MAX_DEPTH};

/// A declaration whose sizes are being evaluated: where it is declared, its name and the
/// sizes of its binding (when known).
#[derive(Clone, Debug)]
pub(crate) struct Declaring {
    pub(crate) parent: InstanceId,
    pub(crate) name: String,
    pub(crate) binding_dims: Vec<usize>,
}

impl<'a> Instantiator<'a> {
    /// The dimensions given by the declaration subscripts of `name` (declared under `parent`).
    pub(crate) fn dimensions(
        &mut self,
        (parent, name): (InstanceId, &str),
        subscripts: &[&'a Subscript],
        binding: Option<&ModValue<'a>>,
        scope: Scope,
        span: Span,
    ) -> Option<Vec<usize>> {
        if subscripts.is_empty() {
            return Some(Vec::new());
        }
        // Only a declaration with a `:` needs its binding's sizes (and may read its own).
        let binding_dims = subscripts
            .iter()
            .any(|s| matches!(s, Subscript::All(_)))
            .then(|| self.binding_dims(binding))
            .flatten();
        let saved = self.tree.declaring.take();
        self.tree.declaring = binding_dims.clone().map(|binding_dims| Declaring {
            parent,
            name: name.to_string(),
            binding_dims,
        });
        let bound = binding.is_some();
        let dims = self.subscript_sizes(subscripts, (binding_dims.as_deref(), bound), scope, span);
        self.tree.declaring = saved;
        let dims = dims?;
        self.within_size_limit(&dims, "this array declaration", span)?;
        Some(dims)
    }

    pub(crate) fn subscript_sizes(
        &mut self,
        subscripts: &[&'a Subscript],
        (binding_dims, bound): (Option<&[usize]>, bool),
        scope: Scope,
        span: Span,
    ) -> Option<Vec<usize>> {
        let mut dims = Vec::new();
        for (k, s) in subscripts.iter().enumerate() {
            let Subscript::Expr(e) = s else {
                let Some(&size) = binding_dims.and_then(|d| d.get(k)) else {
                    self.colon_without_size(bound, span);
                    return None;
                };
                dims.push(size);
                continue;
            };
            if let Some(n) = self.type_as_size(e, scope) {
                dims.push(n);
                continue;
            }
            let n = self.structural_integer(e, scope, &Locals::default(), "an array size")?;
            if n < 0 {
                let reason = format!("it is {n}");
                let what = "an array size".into();
                self.error(InstErrorKind::NotStructural { what, reason }, e.span);
                return None;
            }
            dims.push(n as usize);
        }
        Some(dims)
    }

    /// A dimension written as a type (spec 10.1): `Boolean` has 2 values, an enumeration
    /// one per literal. A component of that name is a size as usual.
    pub(crate) fn type_as_size(&self, e: &Expr, scope: Scope) -> Option<usize> {
        let ExprKind::Ref(r) = &e.kind else {
            return None;
        };
        let first = &r.parts[0].ident.name;
        let component = scope
            .instance
            .is_some_and(|i| self.children_named(i, first).exists());
        if component || r.parts.iter().any(|p| !p.subscripts.is_empty()) {
            return None;
        }
        match self.class_in_scope(scope.instance, scope.class, &r.as_name(r.parts.len()))? {
            TypeRef::Builtin(crate::flat::ScalarType::Boolean) => Some(2),
            TypeRef::Builtin(_) => None,
            TypeRef::Class(c) => self.enumeration_size(c),
        }
    }

    /// The number of literals of an enumeration type, through short type definitions.
    fn enumeration_size(&self, class: ClassId) -> Option<usize> {
        use crate::syntax::ast::EnumLiterals;
        let mut at = class;
        for _ in 0..MAX_DEPTH {
            match &self.library.def(at)?.body {
                ClassBody::Enumeration {
                    literals: EnumLiterals::List(list),
                    ..
                } => return Some(list.len()),
                ClassBody::Short { base, .. } => {
                    match self.lookup.class(self.library.class(at).parent, base)? {
                        TypeRef::Class(next) => at = next,
                        TypeRef::Builtin(_) => return None,
                    }
                }
                _ => return None,
            }
        }
        None
    }

    /// A `:` dimension whose size nothing gives: with no binding at all the model is not
    /// valid Modelica (E0431); a binding whose sizes hydrosim cannot find is E0405.
    fn colon_without_size(&mut self, bound: bool, span: Span) {
        if bound {
            self.unsupported(
                "array dimensions `:` without a binding known when compiling",
                span,
            );
        } else {
            let message = "this array dimension `:` has no binding to take its size from".into();
            self.broken(super::rules::Rule::ColonWithoutBinding, message, span);
        }
    }

    /// The sizes of a declaration's binding: of its value evaluated now, else of the shape
    /// of its expression.
    fn binding_dims(&self, binding: Option<&ModValue<'a>>) -> Option<Vec<usize>> {
        let binding = binding.filter(|b| b.pick.is_empty() && b.field.is_empty())?;
        match self.evaluate_quietly(binding.expr, binding.scope, &Locals::default()) {
            Ok(Value::Array(a)) => Some(a.dims().to_vec()),
            Ok(_) => Some(Vec::new()),
            Err(_) => self.expression_shape(binding.expr, binding.scope),
        }
    }

    /// The sizes of an expression whose value is not known when compiling: array
    /// constructors and matrices of scalars or of names, and names of arrays.
    fn expression_shape(&self, e: &Expr, scope: Scope) -> Option<Vec<usize>> {
        match &e.kind {
            ExprKind::Array(items) => {
                let Some(first) = items.first() else {
                    return Some(vec![0]);
                };
                let inner = self.expression_shape(first, scope)?;
                Some([vec![items.len()], inner].concat())
            }
            ExprKind::Matrix(rows) => {
                let first = rows.first()?;
                let scalars = rows.iter().flatten().all(|x| {
                    self.expression_shape(x, scope)
                        .is_some_and(|d| d.is_empty())
                });
                let square = rows.iter().all(|r| r.len() == first.len());
                (scalars && square).then(|| vec![rows.len(), first.len()])
            }
            ExprKind::Ref(r) if r.parts.iter().all(|p| p.subscripts.is_empty()) => {
                let found = scope
                    .instance
                    .and_then(|at| self.find_value_instances(at, r));
                match found {
                    Some((dims, _)) => Some(dims),
                    None => self.declared_scalar(scope.class, r),
                }
            }
            ExprKind::Integer(_) | ExprKind::Real(_) | ExprKind::Bool(_) => Some(Vec::new()),
            _ => None,
        }
    }

    /// The sizes of the declaration being sized, when `name` (looked up from `at`) names it:
    /// `size(A, 1)` in `A[:, size(A, 1)]`.
    pub(crate) fn own_dims(&self, at: InstanceId, name: &str) -> Option<Vec<usize>> {
        let d = self.tree.declaring.as_ref()?;
        (d.parent == at && d.name == name).then(|| d.binding_dims.clone())
    }
}
impl<'a> Instantiator<'a> {
    /// `Some([])` when `r` names a scalar by its declarations alone (a component not
    /// instantiated yet: `reset = {stop.on}` while `start` comes before `stop`): every
    /// part declared without subscripts, the last of a predefined type.
    fn declared_scalar(&self, class: ClassId, r: &ComponentRef) -> Option<Vec<usize>> {
        let mut at = class;
        for (k, part) in r.parts.iter().enumerate() {
            let (clause, owner) = self.declared_clause(at, &part.ident.name, 0)?;
            let decl = clause
                .components
                .iter()
                .find(|d| d.name.name == part.ident.name)?;
            if !clause.subscripts.is_empty() || !decl.subscripts.is_empty() {
                return None;
            }
            match self.scalar_or_class(owner, &clause.type_name)? {
                TypeRef::Builtin(_) => return (k + 1 == r.parts.len()).then(Vec::new),
                TypeRef::Class(c) => at = c,
            }
        }
        None
    }

    /// The clause declaring component `name` in `class` or its bases, with the class it
    /// is written in.
    fn declared_clause(
        &self,
        class: ClassId,
        name: &str,
        depth: usize,
    ) -> Option<(&'a ComponentClause, ClassId)> {
        let def = self.library.def(class)?;
        for (element, _) in elements(def) {
            if let ElementKind::Component { clause, .. } = &element.kind
                && clause.components.iter().any(|d| d.name.name == name)
            {
                return Some((clause, class));
            }
        }
        if depth > MAX_DEPTH {
            return None;
        }
        let bases = self.lookup.bases(class, def);
        bases
            .into_iter()
            .filter(|&b| b != class)
            .find_map(|b| self.declared_clause(b, name, depth + 1))
    }

    /// A type name looked up from `class`, short classes without subscripts followed to
    /// what they stand for (`connector BooleanOutput = output Boolean`).
    fn scalar_or_class(&self, class: ClassId, name: &Name) -> Option<TypeRef> {
        let mut found = self.lookup.class(Some(class), name)?;
        for _ in 0..MAX_DEPTH {
            let TypeRef::Class(c) = found else {
                return Some(found);
            };
            match &self.library.def(c)?.body {
                ClassBody::Short {
                    base, subscripts, ..
                } if subscripts.is_empty() => found = self.lookup.class(Some(c), base)?,
                ClassBody::Short { .. } => return None,
                _ => return Some(found),
            }
        }
        None
    }
}
