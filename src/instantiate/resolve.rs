//! Component references -> instances (Modelica spec 5.3.1-5.3.2): the first identifier is a
//! component of the instance whose class the text belongs to; failing that, a constant of an
//! enclosing package, `time`, or a literal of a predefined enumeration. Subscripts select
//! array elements, `:` keeps a dimension.
//!
//! Reads the instance tree; produces instances or flat expressions.

use crate::flat::{FlatExpr, Literal};
use crate::library::ClassId;
use crate::syntax::ast::{ComponentRef, ElementKind, Expr, ExprKind, Span, Subscript};

use super::Instantiator;
use super::error::{InstErrorKind, suggestions};
use super::expr::{Locals, Shaped};
use super::lookup::elements;
use super::modifier::Scope;
use super::tree::{InstanceId, InstanceKind};

/// Instances selected by a reference: one, or an array of them with its dimensions.
#[derive(Clone, Debug)]
pub struct Selection {
    pub dims: Vec<usize>,
    pub ids: Vec<InstanceId>,
}

impl Selection {
    /// Whether the name selects something: instances, or an array of size 0.
    pub(crate) fn exists(&self) -> bool {
        !self.ids.is_empty() || !self.dims.is_empty()
    }
}

impl<'a> Instantiator<'a> {
    /// A reference in an expression.
    pub(crate) fn reference(
        &mut self,
        r: &'a ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Shaped> {
        let first = &r.parts[0];
        if r.parts.len() == 1 && first.subscripts.is_empty() {
            if let Some(i) = locals.get(&first.ident.name) {
                return Some(Shaped::scalar(FlatExpr::Literal(Literal::Integer(i))));
            }
            if first.ident.name == "time" && self.find_child(scope, "time").is_none() {
                return Some(Shaped::scalar(FlatExpr::Time));
            }
        }
        if let Some(instance) = scope
            .instance
            .filter(|&i| self.has_child(i, &first.ident.name))
        {
            if let Some(indexed) = self.variable_subscript(instance, r, scope, locals) {
                return Some(indexed);
            }
            let selection = self.select(instance, r, scope, locals)?;
            return self.variables_of(selection, r.span);
        }
        if let Some(literal) = super::constants::enumeration_literal(r) {
            return Some(Shaped::scalar(literal));
        }
        if let Some(value) = self.package_constant(r, scope, locals) {
            return value;
        }
        let broken = scope.instance.is_some_and(|i| {
            self.tree
                .broken
                .iter()
                .any(|(b, n)| *b == i && *n == first.ident.name)
        });
        match scope.instance {
            Some(i) if self.is_disabled(i, &first.ident.name) => {
                self.disabled_used(i, &first.ident.name, first.ident.span)
            }
            _ if !broken => self.unknown_reference(r, scope),
            _ => {}
        }
        None
    }

    /// The instances a reference selects, starting among the children of `start`.
    pub(crate) fn select(
        &mut self,
        start: InstanceId,
        r: &'a ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Selection> {
        let mut current = Selection {
            dims: Vec::new(),
            ids: vec![start],
        };
        for part in &r.parts {
            let mut next = Selection {
                dims: Vec::new(),
                ids: Vec::new(),
            };
            for &id in &current.ids {
                let elements = self.children_named(id, &part.ident.name);
                if !elements.exists() {
                    self.unknown_member(id, &part.ident.name, part.ident.span);
                    return None;
                }
                let picked =
                    self.subscript(elements, &part.subscripts, scope, locals, part.ident.span)?;
                next.dims = picked.dims;
                next.ids.extend(picked.ids);
            }
            current = Selection {
                dims: [current.dims, next.dims].concat(),
                ids: next.ids,
            };
        }
        Some(current)
    }

    /// The children of `id` called `name`: the scalar or all elements of the array `name`,
    /// with the array's dimensions.
    pub(crate) fn children_named(&self, id: InstanceId, name: &str) -> Selection {
        // The `outer` first: of an `inner outer` element, names reach the outer (spec 5.4).
        let outer = self.resolve_outer(id, name);
        let Some(ids) = outer.or_else(|| self.instance(id).by_name.get(name)) else {
            // An array of size 0: its dimensions, no elements.
            let empty = self.tree.empty_arrays.get(&(id, name.to_string()));
            return Selection {
                dims: empty.cloned().unwrap_or_default(),
                ids: Vec::new(),
            };
        };
        let last = &self.instance(*ids.last().unwrap()).name;
        let dims = match last
            .strip_prefix(name)
            .and_then(|rest| rest.strip_prefix('['))
        {
            Some(index) => index
                .trim_end_matches(']')
                .split(',')
                .filter_map(|i| i.parse().ok())
                .collect(),
            None => Vec::new(),
        };
        // A name declared twice (E0451, reported by the rules) has the instances of both
        // declarations: the first one's are the name's, so no knock-on misfit follows.
        let count: usize = dims.iter().product();
        let ids = ids.iter().take(count.max(1)).copied().collect();
        Selection { dims, ids }
    }

    fn has_child(&self, id: InstanceId, name: &str) -> bool {
        self.children_named(id, name).exists()
    }

    fn find_child(&self, scope: Scope, name: &str) -> Option<InstanceId> {
        scope
            .instance
            .and_then(|i| self.children_named(i, name).ids.first().copied())
    }

    /// Applies subscripts to an array selection: integers pick, `:` keeps the dimension.
    pub(crate) fn subscript(
        &mut self,
        array: Selection,
        subscripts: &'a [Subscript],
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Selection> {
        if subscripts.is_empty() {
            return Some(array);
        }
        self.one_subscript_per_dimension(subscripts.len(), array.dims.len(), span)?;
        let mut choices: Vec<Vec<usize>> = Vec::new();
        // The sizes of the dimensions kept: `:` and vectors of indices (spec 10.5).
        let mut kept = Vec::new();
        for (k, s) in subscripts.iter().enumerate() {
            let size = array.dims[k];
            match s {
                Subscript::All(_) => {
                    choices.push((1..=size).collect());
                    kept.push(size);
                }
                Subscript::Expr(e) => {
                    let (picks, vector) = self.index_values(e, size, scope, locals)?;
                    if vector {
                        kept.push(picks.len());
                    }
                    choices.push(picks);
                }
            }
        }
        let ids = combinations(&choices)
            .into_iter()
            .map(|index| array.ids[row_major(&index, &array.dims)])
            .collect();
        Some(Selection { dims: kept, ids })
    }

    /// `Some` when there are as many subscripts as dimensions, else an error (E0407).
    pub(crate) fn one_subscript_per_dimension(
        &mut self,
        subscripts: usize,
        dims: usize,
        span: Span,
    ) -> Option<()> {
        if subscripts == dims {
            return Some(());
        }
        let kind = InstErrorKind::ShapeMismatch {
            what: "the subscripts".into(),
            left: format!("{subscripts} subscript(s)"),
            right: format!("{dims} dimension(s)"),
        };
        self.error(kind, span);
        None
    }

    /// One subscript's indices, each checked against the dimension: an Integer, or a
    /// vector of Integers (`x[{1, 3}]`, `x[2:end]`), which keeps the dimension (`true`).
    pub(crate) fn index_values(
        &mut self,
        e: &'a Expr,
        size: usize,
        scope: Scope,
        locals: &Locals,
    ) -> Option<(Vec<usize>, bool)> {
        let (values, vector) = self.indices_with_end(e, size, scope, locals)?;
        let mut picks = Vec::with_capacity(values.len());
        for value in values {
            if value < 1 || value as usize > size {
                let kind = InstErrorKind::ShapeMismatch {
                    what: "the subscript".into(),
                    left: format!("index {value}"),
                    right: format!("a dimension of size {size}"),
                };
                self.error(kind, e.span);
                return None;
            }
            picks.push(value as usize);
        }
        Some((picks, vector))
    }

    /// The flat variables of a selection of scalar instances.
    pub(crate) fn variables_of(&mut self, selection: Selection, span: Span) -> Option<Shaped> {
        let mut elements = Vec::new();
        for id in selection.ids {
            match (
                self.tree.var_of.get(id.0 as usize).copied().flatten(),
                &self.instance(id).kind,
            ) {
                (Some(v), _) => elements.push(FlatExpr::Var(v)),
                (None, InstanceKind::Composite { .. }) => {
                    let what = format!(
                        "`{}` (a record or connector) in an expression",
                        self.instance(id).path
                    );
                    self.unsupported(&what, span);
                    return None;
                }
                (None, InstanceKind::Scalar(_)) => {
                    // Referred to before its variable exists: a binding during tree building.
                    let what = format!(
                        "`{}` used before the model's variables exist",
                        self.instance(id).path
                    );
                    self.unsupported(&what, span);
                    return None;
                }
            }
        }
        Some(Shaped {
            dims: selection.dims,
            elements,
        })
    }

    fn unknown_reference(&mut self, r: &ComponentRef, scope: Scope) {
        let name: Vec<&str> = r.parts.iter().map(|p| p.ident.name.as_str()).collect();
        let mut visible: Vec<String> = scope
            .instance
            .map(|i| {
                self.instance(i)
                    .children
                    .iter()
                    .map(|&c| base_name(&self.instance(c).name).to_string())
                    .collect()
            })
            .unwrap_or_default();
        visible.push("time".into());
        let suggestions = suggestions(name[0], visible.iter().map(String::as_str));
        self.error(
            InstErrorKind::UnknownName {
                name: name.join("."),
                suggestions,
            },
            r.span,
        );
    }

    fn unknown_member(&mut self, id: InstanceId, name: &str, span: Span) {
        if self.is_disabled(id, name) {
            self.disabled_used(id, name, span);
            return;
        }
        let children: Vec<String> = self
            .instance(id)
            .children
            .iter()
            .map(|&c| base_name(&self.instance(c).name).to_string())
            .collect();
        let suggestions = suggestions(name, children.iter().map(String::as_str));
        let owner = self.instance(id).path.clone();
        let full = if owner.is_empty() {
            name.to_string()
        } else {
            format!("{owner}.{name}")
        };
        if self.is_bus(id) {
            // spec 9.1.3: only a `connect` adds an element to an expandable connector.
            let fault = super::stream::ConnectorFault::NotInExpandable { name: full };
            return self.error(InstErrorKind::Connector { fault }, span);
        }
        self.error(
            InstErrorKind::UnknownName {
                name: full,
                suggestions,
            },
            span,
        );
    }

    /// The element names of a class and its bases, for modifier checks (cached per class).
    pub(crate) fn element_names(&self, class: ClassId) -> Vec<String> {
        if let Some(known) = self.element_names.borrow().get(&class) {
            return known.clone();
        }
        // A class met again while its names are being collected is on a cycle of
        // `extends` (reported as E0409): it contributes nothing the second time.
        self.element_names.borrow_mut().insert(class, Vec::new());
        let names = self.find_element_names(class);
        self.element_names.borrow_mut().insert(class, names.clone());
        names
    }

    fn find_element_names(&self, class: ClassId) -> Vec<String> {
        let mut names = Vec::new();
        let Some(def) = self.library.def(class) else {
            return names;
        };
        for (element, _) in elements(def) {
            match &element.kind {
                ElementKind::Component { clause, .. } => {
                    names.extend(clause.components.iter().map(|d| d.name.name.to_string()))
                }
                ElementKind::Class { class, .. } => names.push(class.name.name.to_string()),
                _ => {}
            }
        }
        for base in self.lookup.bases(class, def) {
            if base != class {
                names.extend(self.element_names(base));
            }
        }
        let predefined = self.lookup.predefined_base(class).is_some();
        if matches!(def.body, crate::syntax::ast::ClassBody::Short { .. })
            || names.is_empty()
            || predefined
        {
            names.extend(ATTRIBUTES.iter().map(|a| a.to_string()));
        }
        names
    }
}

impl<'a> Instantiator<'a> {
    /// The class of a composite instance.
    pub(crate) fn class_of(&self, id: InstanceId) -> Option<ClassId> {
        match self.instance(id).kind {
            InstanceKind::Composite { class, .. } => Some(class),
            InstanceKind::Scalar(_) => self.instance(id).declared_in,
        }
    }

    /// The scalar instances a reference names for the evaluator: all parts but the last with
    /// literal subscripts, the last without (a whole array, with its dimensions).
    pub(crate) fn find_value_instances(
        &self,
        start: InstanceId,
        r: &ComponentRef,
    ) -> Option<(Vec<usize>, Vec<InstanceId>)> {
        let (last, init) = r.parts.split_last()?;
        let mut at = start;
        if !init.is_empty() {
            let prefix = ComponentRef {
                global: r.global,
                parts: init.to_vec(),
                span: r.span,
            };
            at = self.find_scalar(start, &prefix)?;
        }
        let selection = self.children_named(at, &last.ident.name);
        if !selection.exists() {
            None
        } else {
            Some((selection.dims, selection.ids))
        }
    }

    /// The instance a reference with literal (or no) subscripts names, looked up among the
    /// children of `start`: for the evaluator, which must not record errors.
    pub(crate) fn find_scalar(&self, start: InstanceId, r: &ComponentRef) -> Option<InstanceId> {
        let mut at = start;
        for part in &r.parts {
            let mut name = part.ident.name.clone();
            if !part.subscripts.is_empty() {
                let index: Option<Vec<String>> = part
                    .subscripts
                    .iter()
                    .map(|s| match s {
                        Subscript::Expr(Expr {
                            kind: ExprKind::Integer(i),
                            ..
                        }) => Some(i.clone()),
                        _ => None,
                    })
                    .collect();
                name = format!("{name}[{}]", index?.join(",")).into();
            }
            // The `outer` first, as `children_named` does.
            let outer = (part.subscripts.is_empty())
                .then(|| self.resolve_outer(at, &name).and_then(|ids| ids.first()))
                .flatten();
            let own = || {
                (self.instance(at).children.iter().copied())
                    .find(|&c| self.instance(c).name == name)
            };
            at = outer.copied().or_else(own)?;
        }
        Some(at)
    }
}

/// The attributes of the predefined types (spec 4.9), which modifiers may set.
pub const ATTRIBUTES: &[&str] = &[
    "quantity",
    "unit",
    "displayUnit",
    "min",
    "max",
    "start",
    "fixed",
    "nominal",
    "stateSelect",
    "unbounded",
];

fn base_name(name: &str) -> &str {
    super::tree::without_subscripts(name)
}

/// Every index tuple picking one value from each choice list, row-major.
fn combinations(choices: &[Vec<usize>]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for choice in choices {
        out = out
            .into_iter()
            .flat_map(|prefix| {
                choice
                    .iter()
                    .map(move |c| [prefix.clone(), vec![*c]].concat())
            })
            .collect();
    }
    out
}

/// Row-major position of a 1-based index tuple.
fn row_major(index: &[usize], dims: &[usize]) -> usize {
    index
        .iter()
        .zip(dims)
        .fold(0, |acc, (i, d)| acc * d + (i - 1))
}
