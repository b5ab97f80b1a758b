//! The instance tree: one node per component instance (array elements separately), built by
//! walking classes, their `extends` and their component declarations with the modifiers
//! merged outer-over-inner.
//!
//! Reads the library's classes through [`Lookup`]; produces [`Instance`]s in an arena and
//! the equation sections each instance brings, still as AST (translated in `equations`).

use std::collections::BTreeMap;

use crate::flat::ScalarType;
use crate::library::ClassId;
use crate::syntax::ast::{
    ClassBody, ClassDef, ClassKind, ComponentClause, ComponentDecl, Element, ElementKind, Equation,
    Section, Span, TypePrefix, Variability,
};

use super::Instantiator;
use super::error::{InstError, InstErrorKind, suggestions};
use super::lookup::{TypeRef, elements};
use super::modifier::{Modifier, Scope};

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct InstanceId(pub u32);

#[derive(Clone, Debug)]
pub enum InstanceKind {
    /// A scalar of a predefined type.
    Scalar(ScalarType),
    /// An instance of a class: its components are the children.
    Composite { class: ClassId, connector: bool },
}

/// Equations written in one class, to be translated in the scope of one instance.
#[derive(Clone, Debug)]
pub struct EquationSource<'a> {
    pub equations: &'a [Equation],
    /// The statements of an algorithm section (then `equations` is empty).
    pub statements: &'a [crate::syntax::ast::Statement],
    pub initial: bool,
    /// The class they are written in (for name lookup of classes and constants).
    pub class: ClassId,
}

#[derive(Clone, Debug)]
pub struct Instance<'a> {
    /// The local name, `port` or `v[2]`.
    pub name: String,
    /// The flat name, `vol.port` or `v[2].p`.
    pub path: String,
    pub parent: Option<InstanceId>,
    pub kind: InstanceKind,
    /// Effective prefixes: the declaration's, with variability and connection inherited
    /// from the enclosing component (`parameter Record r` makes its fields parameters).
    pub prefix: TypePrefix,
    /// What is left of the modifiers for a scalar: its value and attributes.
    pub modifier: Modifier<'a>,
    pub children: Vec<InstanceId>,
    /// Children by name without subscripts (`v` for `v[1]`, `v[2]`), for lookup.
    pub by_name: BTreeMap<String, Vec<InstanceId>>,
    pub equations: Vec<EquationSource<'a>>,
    /// Replaceable classes redeclared for this instance, outermost first.
    pub class_overrides: Vec<ClassOverride<'a>>,
    pub description: String,
    /// The declaration (for errors and origins).
    pub span: Span,
    /// The class whose declaration created this instance (None for the top level).
    pub declared_in: Option<ClassId>,
    /// The package its class was found in (`Medium.BaseProperties` with `Medium = Water`:
    /// `Water`), whose members names written in the class's package mean
    /// (`package_context`).
    pub package: Option<ClassId>,
}

/// A replaceable class redeclared for an instance: the class used instead, and the
/// modification of `redeclare model M = N(k = 2)` that components of type `M` get.
#[derive(Clone, Debug)]
pub struct ClassOverride<'a> {
    pub name: String,
    pub class: ClassId,
    pub modifier: Modifier<'a>,
    /// The redeclaration (for errors).
    pub span: Span,
}

/// Deepest instance nesting accepted: a component whose class contains itself would
/// otherwise recurse for ever.
pub(crate) const MAX_DEPTH: usize = 64;

/// Instances (components and variables, array elements counted) one model may have.
pub(crate) const MAX_INSTANCES: usize = 5_000_000;

impl<'a> Instantiator<'a> {
    pub(crate) fn add_instance(&mut self, instance: Instance<'a>) -> InstanceId {
        let id = InstanceId(self.tree.instances.len() as u32);
        if let Some(parent) = instance.parent {
            let base = without_subscripts(&instance.name).to_string();
            let parent = &mut self.tree.instances[parent.0 as usize];
            parent.children.push(id);
            parent.by_name.entry(base).or_default().push(id);
        }
        self.tree.instances.push(instance);
        id
    }

    pub(crate) fn instance(&self, id: InstanceId) -> &Instance<'a> {
        &self.tree.instances[id.0 as usize]
    }

    pub(crate) fn depth(&self, mut id: InstanceId) -> usize {
        let mut depth = 0;
        while let Some(p) = self.instance(id).parent {
            depth += 1;
            id = p;
        }
        depth
    }

    /// Fills composite instance `id` with the elements of `class` under `modifier`.
    pub(crate) fn fill(
        &mut self,
        id: InstanceId,
        class: ClassId,
        mut modifier: Modifier<'a>,
        chain: &mut Vec<ClassId>,
    ) {
        if chain.contains(&class) {
            let name = self.library.full_name(class);
            self.error(
                InstErrorKind::CyclicExtends { class: name },
                self.instance(id).span,
            );
            return;
        }
        let Some(def) = self.library.def(class) else {
            return;
        };
        self.apply_class_redeclarations(id, class, &mut modifier);
        if let ClassBody::Short {
            base, modification, ..
        } = &def.body
        {
            let scope = self.short_class_scope(id, class);
            let own = modification
                .as_ref()
                .map(|m| Modifier::from_arguments(m, scope))
                .unwrap_or_default();
            let from = self.library.class(class).parent;
            match self.lookup.class(from, base) {
                Some(TypeRef::Class(b)) => {
                    chain.push(class);
                    self.fill(id, b, modifier.merged_over(own), chain);
                    chain.pop();
                }
                _ => self.unknown_name(&base.dotted(), from, base.span),
            }
            return;
        }
        if matches!(def.body, ClassBody::Extends { .. }) {
            self.fill_class_extension(id, class, def, &mut modifier, chain);
            self.report_unused(class, &modifier);
            return;
        }
        chain.push(class);
        self.fill_elements(id, class, def, &mut modifier, chain);
        chain.pop();
        self.collect_equations(id, class, def);
        self.report_unused(class, &modifier);
    }

    /// Where the modifiers of a short class definition `model D = B(p = q)` are looked up
    /// (spec 4.5.1: it opens no scope of its own): the class around `D`, and, when that is
    /// not a package, the instance holding the component of type `D`.
    fn short_class_scope(&self, id: InstanceId, class: ClassId) -> Scope {
        let Some(enclosing) = self.library.class(class).parent else {
            return Scope {
                instance: None,
                class,
            };
        };
        let package = self
            .library
            .def(enclosing)
            .is_some_and(|d| d.kind == ClassKind::Package);
        let instance = if package {
            None
        } else {
            self.instance(id).parent
        };
        Scope {
            instance,
            class: enclosing,
        }
    }

    fn fill_elements(
        &mut self,
        id: InstanceId,
        class: ClassId,
        def: &'a ClassDef,
        modifier: &mut Modifier<'a>,
        chain: &mut Vec<ClassId>,
    ) {
        self.element_redeclarations(id, class, def, modifier);
        self.apply_class_redeclarations(id, class, modifier);
        self.fill_own_elements(id, class, def, modifier, chain);
    }

    /// The elements of `def` (its `extends` among them) added to instance `id`, once its
    /// redeclarations have joined `modifier`.
    pub(crate) fn fill_own_elements(
        &mut self,
        id: InstanceId,
        class: ClassId,
        def: &'a ClassDef,
        modifier: &mut Modifier<'a>,
        chain: &mut Vec<ClassId>,
    ) {
        // `inner` components first: the components whose `outer` refers to them may need
        // their values to be built (an array size `env.n`).
        // An `inner outer` is an `inner` for the components below it (spec 5.4).
        let inner_first = |e: &&Element| matches!(&e.kind, ElementKind::Component { prefixes, .. } if prefixes.inner);
        let all = elements(def);
        let (inner, rest): (Vec<_>, Vec<_>) = all.into_iter().partition(|(e, _)| inner_first(e));
        let inner = self.order_inners(class, inner);
        let rest = self.order_by_structure(class, rest);
        for (element, _protected) in inner.into_iter().chain(rest) {
            match &element.kind {
                ElementKind::Extends(e) => {
                    let scope = Scope {
                        instance: Some(id),
                        class,
                    };
                    let own = e
                        .modification
                        .as_ref()
                        .map(|m| Modifier::from_arguments(m, scope))
                        .unwrap_or_default();
                    let from = Some(class);
                    match self.lookup.base_class(class, &e.base) {
                        Some(TypeRef::Class(base)) => {
                            // The instance's own modifier applies to inherited elements too.
                            let merged = std::mem::take(modifier).merged_over(own);
                            let mut rest = merged;
                            self.fill_inherited(id, base, &mut rest, chain);
                            *modifier = rest;
                        }
                        _ if self.is_predefined_external_object(class, &e.base) => {}
                        _ => self.unknown_name(&e.base.dotted(), from, e.base.span),
                    }
                }
                ElementKind::Component {
                    clause, prefixes, ..
                } => {
                    if prefixes.inner && prefixes.outer {
                        self.declare_inner_outer(id, class, element, clause, modifier);
                        continue;
                    }
                    if prefixes.outer {
                        self.declare_outer(id, class, clause, modifier);
                        continue;
                    }
                    if prefixes.inner {
                        for decl in &clause.components {
                            self.tree.inners.insert((id, decl.name.name.to_string()));
                        }
                    }
                    if prefixes.redeclare {
                        // Joined to the modifier by `element_redeclarations`.
                        continue;
                    }
                    self.component_clause(id, class, element, clause, modifier);
                }
                ElementKind::Import(_) | ElementKind::Class { .. } => {}
            }
        }
    }

    /// The elements and equations of a base class, added to instance `id`.
    pub(crate) fn fill_inherited(
        &mut self,
        id: InstanceId,
        base: ClassId,
        modifier: &mut Modifier<'a>,
        chain: &mut Vec<ClassId>,
    ) {
        if chain.contains(&base) {
            let name = self.library.full_name(base);
            self.error(
                InstErrorKind::CyclicExtends { class: name },
                self.instance(id).span,
            );
            return;
        }
        let Some(def) = self.library.def(base) else {
            return;
        };
        if matches!(def.body, ClassBody::Extends { .. }) {
            return self.fill_class_extension(id, base, def, modifier, chain);
        }
        if !matches!(def.body, ClassBody::Long { .. }) {
            self.unsupported("extending a short class or an enumeration", def.span);
            return;
        }
        chain.push(base);
        self.fill_elements(id, base, def, modifier, chain);
        chain.pop();
        self.collect_equations(id, base, def);
    }

    pub(crate) fn collect_equations(&mut self, id: InstanceId, class: ClassId, def: &'a ClassDef) {
        let Some(c) = def.composition() else { return };
        for section in &c.sections {
            match section {
                Section::Equations { initial, equations } => {
                    let source = EquationSource {
                        equations,
                        statements: &[],
                        initial: *initial,
                        class,
                    };
                    self.tree.instances[id.0 as usize].equations.push(source);
                }
                Section::Algorithm {
                    initial,
                    statements,
                } if !matches!(def.kind, ClassKind::Function { .. }) => {
                    let source = EquationSource {
                        equations: &[],
                        statements,
                        initial: *initial,
                        class,
                    };
                    self.tree.instances[id.0 as usize].equations.push(source);
                }
                _ => {}
            }
        }
    }

    pub(super) fn component_clause(
        &mut self,
        id: InstanceId,
        class: ClassId,
        element: &'a Element,
        clause: &'a ComponentClause,
        modifier: &mut Modifier<'a>,
    ) {
        let is_final =
            matches!(&element.kind, ElementKind::Component { prefixes, .. } if prefixes.is_final);
        for decl in &clause.components {
            let redeclared = modifier.take_redeclarations(&decl.name.name);
            if !redeclared.is_empty() {
                self.redeclared_component(id, class, element, decl, redeclared, modifier);
                continue;
            }
            let outer = modifier.take(&decl.name.name).unwrap_or_default();
            // The field of a whole record value (`r = r0`) is r0's: no modification of it.
            let record_field = outer.value.as_ref().is_some_and(|v| !v.field.is_empty());
            if is_final && !record_field && outer.changes_something() {
                let span = outer.value.as_ref().map_or(decl.name.span, |v| v.expr.span);
                self.error(
                    InstErrorKind::FinalModified {
                        name: decl.name.name.to_string(),
                    },
                    span,
                );
            }
            let scope = Scope {
                instance: Some(id),
                class,
            };
            let own = decl
                .modification
                .as_ref()
                .map(|m| Modifier::from_modification(m, scope))
                .unwrap_or_default();
            let merged = outer.merged_over(own);
            if let Some(condition) = &decl.condition
                && !self.conditional_present(id, decl, condition, scope)
            {
                continue;
            }
            if self.inherited_again(id, clause, decl) {
                continue;
            }
            self.component(id, class, clause, decl, merged);
        }
    }

    /// Whether `decl` repeats, word for word, a component `id` already has from another
    /// class of its extends tree (TwoPin and its base both declaring `omega`): one component.
    fn inherited_again(
        &mut self,
        id: InstanceId,
        clause: &'a ComponentClause,
        decl: &'a ComponentDecl,
    ) -> bool {
        let key = (id, decl.name.name.to_string());
        if let Some((c, d)) = self.tree.declared.get(&key) {
            return c.type_name == clause.type_name
                && c.prefix == clause.prefix
                && c.subscripts == clause.subscripts
                && *d == decl;
        }
        self.tree.declared.insert(key, (clause, decl));
        false
    }

    /// A component replaced by `redeclare Type name(...)`: the new type and modifiers, looked
    /// up where the redeclaration was written, over the constraining modifiers (spec 7.3.2:
    /// those of `constrainedby C(...)`, or without one those of the original declaration,
    /// whose type is then the constraining type: `replaceable SignalSource signalSource(final
    /// startTime = startTime)` of the library's sources); the outer ones still apply.
    fn redeclared_component(
        &mut self,
        id: InstanceId,
        declaring: ClassId,
        element: &'a Element,
        original: &'a ComponentDecl,
        all: Vec<super::modifier::Redeclared<'a>>,
        modifier: &mut Modifier<'a>,
    ) {
        let redeclared = all[0].clone();
        let scope = redeclared.scope;
        let new_type =
            match self.class_in_scope(scope.instance, scope.class, &redeclared.clause.type_name) {
                Some(super::lookup::TypeRef::Class(c)) => Some(c),
                _ => None,
            };
        self.check_replaceable_component(declaring, element, &all, new_type);
        let outer = modifier.take(&original.name.name).unwrap_or_default();
        let decl = &redeclared.clause.components[0];
        let own = decl
            .modification
            .as_ref()
            .map(|m| Modifier::from_modification(m, redeclared.scope))
            .unwrap_or_default();
        let constraining = Scope {
            instance: Some(id),
            class: declaring,
        };
        let constraint = match &element.kind {
            ElementKind::Component { constraint, .. } => constraint.as_ref(),
            _ => None,
        };
        let inherited = match constraint {
            Some(c) => {
                (c.clause.modification.as_ref()).map(|m| Modifier::from_arguments(m, constraining))
            }
            None => (original.modification.as_ref())
                .map(|m| Modifier::from_modification(m, constraining)),
        };
        let own = own.merged_over(inherited.unwrap_or_default());
        let class = redeclared.scope.class;
        self.component(id, class, redeclared.clause, decl, outer.merged_over(own));
    }

    pub(crate) fn effective_prefix(&self, parent: InstanceId, own: TypePrefix) -> TypePrefix {
        let outer = self.instance(parent).prefix;
        TypePrefix {
            connection: own.connection.or(outer.connection),
            variability: match (own.variability, outer.variability) {
                (Some(Variability::Constant), _) | (_, Some(Variability::Constant)) => {
                    Some(Variability::Constant)
                }
                (Some(Variability::Parameter), _) | (_, Some(Variability::Parameter)) => {
                    Some(Variability::Parameter)
                }
                (a, b) => a.or(b),
            },
            causality: own.causality,
        }
    }

    pub(crate) fn child_path(&self, parent: InstanceId, name: &str) -> String {
        let p = &self.instance(parent).path;
        if p.is_empty() {
            name.to_string()
        } else {
            format!("{p}.{name}")
        }
    }

    /// Modifiers left over after instantiating a class name elements it does not have.
    pub(crate) fn report_unused(&mut self, class: ClassId, modifier: &Modifier<'a>) {
        for (name, span) in &modifier.final_violations {
            self.error(InstErrorKind::FinalModified { name: name.clone() }, *span);
        }
        for (construct, span) in &modifier.unsupported {
            self.unsupported(construct, *span);
        }
        let known = self.element_names(class);
        for r in &modifier.redeclared {
            let kind = InstErrorKind::UnknownModifier {
                name: r.name.clone(),
                class: self.library.full_name(class),
                suggestions: suggestions(&r.name, known.iter().map(String::as_str)),
            };
            self.error(kind, r.span);
        }
        for (name, _, span) in &modifier.children {
            if !known.contains(name) {
                let class_name = self.library.full_name(class);
                let suggestions = suggestions(name, known.iter().map(String::as_str));
                self.error(
                    InstErrorKind::UnknownModifier {
                        name: name.clone(),
                        class: class_name,
                        suggestions,
                    },
                    *span,
                );
            }
        }
    }

    pub(crate) fn unsupported(&mut self, construct: &str, span: Span) {
        self.error(
            InstErrorKind::Unsupported {
                construct: construct.to_string(),
            },
            span,
        );
    }

    pub(crate) fn unknown_name(&mut self, name: &str, from: Option<ClassId>, span: Span) {
        if let Some((name, class)) = self.lookup.protected_on_path(from, name) {
            self.error(InstErrorKind::ProtectedAccess { name, class }, span);
            return;
        }
        let visible = self.lookup.visible_names(from);
        let suggestions = suggestions(name, visible.iter().map(String::as_str));
        // `import A.B; ... B.C`: named by the import's full name, the class that is missing.
        let name = self
            .lookup
            .through_import(from, name)
            .unwrap_or(name.to_string());
        self.errors.push(InstError::new(
            InstErrorKind::UnknownName { name, suggestions },
            span,
        ));
    }
}

/// All index tuples of an array with `dims`, row-major; one empty tuple for a scalar.
pub fn indices(dims: &[usize]) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    for &d in dims {
        out = out
            .into_iter()
            .flat_map(|prefix| (1..=d).map(move |i| [prefix.clone(), vec![i]].concat()))
            .collect();
    }
    out
}

/// `[2,3]` for index `(2, 3)`; empty for a scalar.
pub fn subscript_text(index: &[usize]) -> String {
    if index.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = index.iter().map(usize::to_string).collect();
    format!("[{}]", parts.join(","))
}

/// An instance's name without its subscripts (`x[2]` -> `x`); a quoted name keeps the
/// brackets inside its quotes (`'p[3]'`, a name of flat Modelica).
pub(crate) fn without_subscripts(name: &str) -> &str {
    let quoted_end = name
        .strip_prefix('\'')
        .and_then(|rest| rest.find('\''))
        .map_or(0, |k| k + 2);
    match name[quoted_end..].find('[') {
        Some(k) => &name[..quoted_end + k],
        None => name,
    }
}
