//! Modifiers: what a declaration, an extends clause or a short class definition changes in an
//! element, as a tree merged outer-over-inner (Modelica spec 7.2.4).
//!
//! Reads class modifications of the AST; produces [`Modifier`] trees whose values remember
//! the scope they were written in, because `o(Qn = Qtotal/2)` is evaluated where `o` is
//! declared, not inside `o`.

use crate::syntax::ast::{self, Argument, ClassModification, Expr, ModificationValue, Span};

use super::tree::InstanceId;
use crate::library::ClassId;

/// Where an expression was written: the instance whose components its names refer to
/// (none for a package constant), and the class whose text it is (for classes, functions and
/// constants of enclosing packages).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scope {
    pub instance: Option<InstanceId>,
    pub class: ClassId,
}

/// A value set by a modifier, with the scope its names are resolved in.
#[derive(Clone, Debug)]
pub struct ModValue<'a> {
    pub expr: &'a Expr,
    pub scope: Scope,
    /// For one element of an array given a whole array expression (`Real y[3] = 2 * x`):
    /// the element's index in it, and the declared dimensions the index runs over. Empty
    /// for a value that is the element's own.
    pub pick: Vec<usize>,
    pub dims: Vec<usize>,
    /// For a field of a record given a whole record component (`R r = r0`): the field's
    /// path in it. Empty otherwise.
    pub field: Vec<String>,
}

impl<'a> ModValue<'a> {
    pub fn new(expr: &'a Expr, scope: Scope) -> ModValue<'a> {
        ModValue {
            expr,
            scope,
            pick: Vec::new(),
            dims: Vec::new(),
            field: Vec::new(),
        }
    }
}

/// A component redeclaration and the scope it was written in (its type and modifiers are
/// looked up there).
#[derive(Clone, Debug)]
pub struct Redeclared<'a> {
    pub name: String,
    pub clause: &'a ast::ComponentClause,
    pub scope: Scope,
    /// `redeclare final`: no redeclaration further out may replace it.
    pub is_final: bool,
    /// `redeclare replaceable`: a redeclaration further out may replace it.
    pub replaceable: bool,
    pub span: Span,
}

/// What a class redeclaration puts in place of the replaceable class.
#[derive(Clone, Debug)]
pub enum ClassTarget<'a> {
    /// `redeclare model M = N(k = 2)` in a modification: `N`, looked up in the scope, and
    /// the modification applied to every component of type `M`.
    Named {
        base: &'a ast::Name,
        modification: Option<&'a ClassModification>,
    },
    /// `redeclare model M ... end M;` as an element of a class: that class itself.
    Class(ClassId),
}

/// A class redeclaration `redeclare model M = N` and the scope `N` is looked up in.
#[derive(Clone, Debug)]
pub struct RedeclaredClass<'a> {
    pub name: String,
    pub target: ClassTarget<'a>,
    pub scope: Scope,
    pub is_final: bool,
    pub replaceable: bool,
    pub span: Span,
}

/// A modification of one element: its value (`= e`), the modifications of its own elements
/// (`(start = 1, port(p = 2))`), and the `each`/`final` flags.
#[derive(Clone, Debug, Default)]
pub struct Modifier<'a> {
    pub value: Option<ModValue<'a>>,
    /// `= break`: the inherited value is removed.
    pub broken: bool,
    pub each: bool,
    pub is_final: bool,
    /// In written order; a name appears once (merging keeps the outermost).
    pub children: Vec<(String, Modifier<'a>, Span)>,
    /// `redeclare Type name(...)`: components replaced, outermost first.
    pub redeclared: Vec<Redeclared<'a>>,
    /// `redeclare package Medium = Oil`: classes replaced, outermost first.
    pub redeclared_classes: Vec<RedeclaredClass<'a>>,
    /// Elements declared `final` that an outer modifier tried to change, with its span.
    pub final_violations: Vec<(String, Span)>,
    /// Arguments instantiation does not apply yet (redeclarations, `break`), reported where
    /// the modifier is used rather than dropped.
    pub unsupported: Vec<(&'static str, Span)>,
}

impl<'a> Modifier<'a> {
    /// The modifier of a declaration: `(arguments) = value`.
    pub fn from_modification(m: &'a ast::Modification, scope: Scope) -> Modifier<'a> {
        let mut modifier = m
            .arguments
            .as_ref()
            .map(|a| Modifier::from_arguments(a, scope))
            .unwrap_or_default();
        match m.binding.as_ref().map(|b| &b.value) {
            Some(ModificationValue::Expr(expr)) => {
                modifier.value = Some(ModValue::new(expr, scope))
            }
            Some(ModificationValue::Break(_)) => modifier.broken = true,
            None => {}
        }
        modifier
    }

    /// The modifier of a class modification `(a = 1, b(c = 2))`; redeclarations and `break`
    /// arguments are recorded as unsupported.
    pub fn from_arguments(arguments: &'a ClassModification, scope: Scope) -> Modifier<'a> {
        let mut modifier = Modifier::default();
        for argument in &arguments.arguments {
            let m = match argument {
                Argument::Modify(m) => m,
                Argument::Redeclare(r) => {
                    modifier.redeclaration(r, scope);
                    continue;
                }
                Argument::Break(_) => {
                    modifier
                        .unsupported
                        .push(("`break` in an extends clause", arguments.span));
                    continue;
                }
            };
            let mut inner = m
                .modification
                .as_ref()
                .map(|x| Modifier::from_modification(x, scope))
                .unwrap_or_default();
            inner.each = m.each;
            inner.is_final = m.is_final;
            // `a.b.c = 1` is `a(b(c = 1))`.
            let names: Vec<&str> = m.name.parts.iter().map(|p| p.name.as_str()).collect();
            for name in names[1..].iter().rev() {
                inner = Modifier {
                    children: vec![(name.to_string(), inner, m.span)],
                    ..Modifier::default()
                };
            }
            modifier.insert(names[0], inner, m.span);
        }
        modifier
    }

    /// `redeclare ...` in a modification, recorded for the element it replaces.
    fn redeclaration(&mut self, r: &'a ast::ElementRedeclaration, scope: Scope) {
        if !r.redeclare {
            self.unsupported.push((
                "`replaceable` without `redeclare` in a modification",
                r.span,
            ));
            return;
        }
        match &r.element {
            ast::RedeclaredElement::Component(clause) => {
                let name = clause.components[0].name.name.clone();
                self.redeclared.push(Redeclared {
                    name: name.to_string(),
                    clause,
                    scope,
                    is_final: r.is_final,
                    replaceable: r.replaceable,
                    span: r.span,
                });
            }
            ast::RedeclaredElement::Class(def) => match &def.body {
                ast::ClassBody::Short {
                    base,
                    modification,
                    subscripts,
                    ..
                } if subscripts.is_empty() => {
                    self.redeclared_classes.push(RedeclaredClass {
                        name: def.name.name.to_string(),
                        target: ClassTarget::Named {
                            base,
                            modification: modification.as_ref(),
                        },
                        scope,
                        is_final: r.is_final,
                        replaceable: r.replaceable,
                        span: r.span,
                    });
                }
                _ => self.unsupported.push((
                    "redeclaring a class other than `= Name(...)` (an enumeration, array dimensions)",
                    r.span,
                )),
            },
        }
    }

    /// Adds a child modifier, merging with one already there for the same name (the one
    /// already there is outer and wins).
    pub(crate) fn insert(&mut self, name: &str, child: Modifier<'a>, span: Span) {
        match self.children.iter_mut().find(|(n, _, _)| n == name) {
            Some((_, existing, _)) => *existing = std::mem::take(existing).merged_over(child),
            None => self.children.push((name.to_string(), child, span)),
        }
    }

    /// `self` (outer) merged over `inner`: outer values win, children merge by name.
    pub fn merged_over(mut self, inner: Modifier<'a>) -> Modifier<'a> {
        // A value for an entire non-simple component overrides the value modifiers of all
        // its components (spec 7.2.3: `extends C3(x5 = x3)` over `C1 x5(a = 5)` gives
        // `x5.a = x3.a`); attributes of the components (`start`, ...) stay.
        let whole_value = self.value.is_some();
        if self.value.is_none() && !self.broken {
            self.value = inner.value;
            self.broken = inner.broken;
        }
        self.is_final |= inner.is_final;
        self.unsupported.extend(inner.unsupported);
        self.redeclared.extend(inner.redeclared);
        self.redeclared_classes.extend(inner.redeclared_classes);
        for (name, child, span) in inner.children {
            let child = if whole_value && !is_attribute(&name) {
                child.without_values()
            } else {
                child
            };
            match self.children.iter_mut().find(|(n, _, _)| *n == name) {
                Some((_, outer, outer_span)) => {
                    if child.is_final && outer.value.is_some() {
                        self.final_violations.push((name.clone(), *outer_span));
                    }
                    let merged = std::mem::take(outer).merged_over(child);
                    *outer = merged;
                }
                None => self.children.push((name, child, span)),
            }
        }
        let nested: Vec<(String, Span)> = self
            .children
            .iter_mut()
            .flat_map(|(_, c, _)| std::mem::take(&mut c.final_violations))
            .collect();
        self.final_violations.extend(nested);
        self
    }

    /// The modifier with its value and the values of its components removed, their
    /// attributes kept: what is left of an inner modifier under an outer whole value.
    fn without_values(mut self) -> Modifier<'a> {
        self.value = None;
        self.broken = false;
        for (name, child, _) in &mut self.children {
            if !is_attribute(name) {
                *child = std::mem::take(child).without_values();
            }
        }
        self
    }

    /// Whether the modifier changes anything (a value or an element).
    pub fn changes_something(&self) -> bool {
        self.value.is_some() || self.broken || !self.children.is_empty()
    }

    /// The redeclarations of component `name`, outermost first (all are taken out).
    pub fn take_redeclarations(&mut self, name: &str) -> Vec<Redeclared<'a>> {
        let (found, rest) = std::mem::take(&mut self.redeclared)
            .into_iter()
            .partition(|r| r.name == name);
        self.redeclared = rest;
        found
    }

    /// The modifier of element `name`, if any (taken out of the tree).
    pub fn take(&mut self, name: &str) -> Option<Modifier<'a>> {
        let at = self.children.iter().position(|(n, _, _)| n == name)?;
        Some(self.children.remove(at).1)
    }
}

/// Whether `name` is an attribute of a predefined type (a modifier of a scalar's `start`,
/// not of a record's field).
fn is_attribute(name: &str) -> bool {
    super::resolve::ATTRIBUTES.contains(&name)
}
