//! Equations whose right side is a call of a function with several outputs or with an
//! array output (spec 8.3.1, 12.4.3): `(cr, c0, c1) = f(order)`, or `cr = f(order)` where
//! `f` declares `output Real cr[order]`. The run time calls a function for one Real, so
//! each scalar of an output gets a flat function of its own, `f:cr[2]`: a copy of `f` whose
//! outputs are protected variables and whose one output is set to that scalar after the
//! algorithm has run. The equation becomes one scalar equation per element, and so does
//! the declaration of an array bound to such a call (`phi[m] = symmetricOrientation(m)`).
//!
//! Reads the flat model's functions; adds the copies to them and returns the equations.

use crate::flat::{FlatExpr, FlatFunction};
use crate::syntax::ast::{
    self, CallTarget, Causality, ClassBody, ClassDef, ComponentRef, Element, ElementKind, Expr,
    ExprKind, FunctionArgs, Section, Span, Statement, StatementKind,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::{Locals, Shaped};
use super::modifier::Scope;
use super::tree::{indices, subscript_text};

/// The name of the one output of a copy made by [`selecting`].
const SELECTED: &str = "hydrosim_selected_output";

/// Pairs of flat expressions, one scalar equation each.
type Pairs = Vec<(FlatExpr, FlatExpr)>;

impl<'a> Instantiator<'a> {
    /// `(a, , b) = f(x)`: output `k` of `f` to the `k`-th target, element by element.
    pub(crate) fn tuple_equation(
        &mut self,
        targets: &'a [Option<Expr>],
        rhs: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Pairs> {
        let (full, args) = self.plain_call(rhs, scope, locals)?;
        self.targets_of(targets, &full, &args, rhs.span, scope, locals)
    }

    /// Output `k` of flat function `full` called with `args` to the `k`-th target.
    fn targets_of(
        &mut self,
        targets: &'a [Option<Expr>],
        full: &str,
        args: &[FlatExpr],
        span: Span,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Pairs> {
        let outputs = self.output_ranks(full);
        if targets.len() > outputs.len() {
            let kind = InstErrorKind::ShapeMismatch {
                what: format!("the outputs of `{full}`"),
                left: format!("{} target(s)", targets.len()),
                right: format!("{} output(s)", outputs.len()),
            };
            self.error(kind, span);
            return None;
        }
        let mut pairs = Vec::new();
        for (target, output) in targets.iter().zip(&outputs) {
            let Some(target) = target else { continue };
            let shaped = self.translate(target, scope, locals)?;
            pairs.extend(self.output_pairs(full, output, shaped, args, target.span)?);
        }
        Some(pairs)
    }

    /// `(a, , b) := f(x)` in an algorithm: the call given by its parts.
    pub(crate) fn tuple_call(
        &mut self,
        targets: &'a [Option<Expr>],
        function: &'a ComponentRef,
        args: &'a FunctionArgs,
        span: Span,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Pairs> {
        let arguments = self.arguments(args, scope, locals, span)?;
        let name = function.as_name(function.parts.len()).dotted();
        let target = CallTarget::Ref(function.clone());
        let call = self.user_call(&target, &name, arguments, scope, span, false)?;
        let Some(FlatExpr::Call(full, args)) = call.into_scalar() else {
            let what = "several outputs of a call that is not one call of a user function";
            self.unsupported(what, span);
            return None;
        };
        self.targets_of(targets, &full, &args, span, scope, locals)
    }

    /// `x = f(u)` where the first output of `f` is an array: `None` when `rhs` is no such
    /// call (the equation's misfit is then reported as usual).
    pub(crate) fn array_output_equation(
        &mut self,
        lhs: Shaped,
        rhs: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Pairs> {
        if !matches!(rhs.kind, ExprKind::Call { .. }) || lhs.dims.is_empty() {
            return None;
        }
        let (full, args) = self.plain_call(rhs, scope, locals)?;
        let first = self.output_ranks(&full).into_iter().next()?;
        if first.1 == 0 {
            return None;
        }
        self.output_pairs(&full, &first, lhs, &args, rhs.span)
    }

    /// Element `index` of `call`, a call `f(args)` whose first output is an array of rank
    /// `index.len()`: the call of the copy of `f` that yields that element (the binding
    /// `parameter Real phi[m] = symmetricOrientation(m)` of each `phi[k]`); `None` for any
    /// other expression.
    pub(crate) fn array_output_element(
        &mut self,
        call: &FlatExpr,
        index: &[usize],
        span: Span,
    ) -> Option<FlatExpr> {
        let FlatExpr::Call(full, args) = call else {
            return None;
        };
        let (output, rank) = self.output_ranks(full).into_iter().next()?;
        if rank == 0 || rank != index.len() {
            return None;
        }
        let name = self.selected_function(full, &output, index, span)?;
        Some(FlatExpr::Call(name, args.clone()))
    }

    /// The call `rhs` translated: one call of a user function, by its flat name.
    fn plain_call(
        &mut self,
        rhs: &'a Expr,
        scope: Scope,
        locals: &Locals,
    ) -> Option<(String, Vec<FlatExpr>)> {
        if !matches!(rhs.kind, ExprKind::Call { .. }) {
            let what = "a tuple equation whose right side is not a function call";
            self.unsupported(what, rhs.span);
            return None;
        }
        match self.translate(rhs, scope, locals)?.into_scalar() {
            Some(FlatExpr::Call(full, args)) => Some((full, args)),
            _ => {
                let what = "several outputs of a call that is not one call of a user function";
                self.unsupported(what, rhs.span);
                None
            }
        }
    }

    /// The outputs of flat function `full` in declaration order, each with its rank.
    fn output_ranks(&self, full: &str) -> Vec<(String, usize)> {
        let Some(f) = self.flat.model.functions.iter().find(|f| f.name == full) else {
            return Vec::new();
        };
        outputs(&f.definition)
    }

    /// One equation per element of `target`, each with the copy of `full` that yields it.
    fn output_pairs(
        &mut self,
        full: &str,
        (output, rank): &(String, usize),
        target: Shaped,
        args: &[FlatExpr],
        span: Span,
    ) -> Option<Pairs> {
        if target.dims.len() != *rank {
            let kind = InstErrorKind::ShapeMismatch {
                what: format!("output `{output}` of `{full}` and its target"),
                left: format!("{rank} dimension(s)"),
                right: target.shape_text(),
            };
            self.error(kind, span);
            return None;
        }
        let mut pairs = Vec::new();
        for (element, index) in target.elements.into_iter().zip(indices(&target.dims)) {
            let name = self.selected_function(full, output, &index, span)?;
            pairs.push((element, FlatExpr::Call(name, args.to_vec())));
        }
        Some(pairs)
    }

    /// The flat function `full:output[index]`, added on first use.
    fn selected_function(
        &mut self,
        full: &str,
        output: &str,
        index: &[usize],
        span: Span,
    ) -> Option<String> {
        let name = format!("{full}:{output}{}", subscript_text(index));
        if self.flat.model.functions.iter().any(|f| f.name == name) {
            return Some(name);
        }
        let plain = self.flat.model.functions.iter().find(|f| f.name == full)?;
        let Some(definition) = selecting(&plain.definition, full, output, index) else {
            let what = format!(
                "an output other than the first of `{full}`, a function with `return` or no algorithm"
            );
            self.unsupported(&what, span);
            return None;
        };
        self.flat.model.functions.push(FlatFunction {
            name: name.clone(),
            definition,
            output_field: Vec::new(),
        });
        Some(name)
    }
}

/// The public components of a long class definition, with their clauses.
fn public_elements(c: &mut ast::Composition) -> impl Iterator<Item = &mut Element> {
    let sections = c.sections.iter_mut().filter_map(|s| match s {
        Section::Public(list) => Some(list),
        _ => None,
    });
    c.elements.iter_mut().chain(sections.flatten())
}

/// The outputs of a function in declaration order, with their ranks.
fn outputs(def: &ClassDef) -> Vec<(String, usize)> {
    let mut def = def.clone();
    let ClassBody::Long { composition, .. } = &mut def.body else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for element in public_elements(composition) {
        let ElementKind::Component { clause, .. } = &element.kind else {
            continue;
        };
        if clause.prefix.causality == Some(Causality::Output) {
            for d in &clause.components {
                let rank = clause.subscripts.len() + d.subscripts.len();
                out.push((d.name.name.to_string(), rank));
            }
        }
    }
    out
}

/// A copy of function `def` whose one output is element `index` of its output `output`:
/// the other outputs become local variables, the annotations (a derivative of the whole
/// function) are dropped. `None` when the copy would not compute it: a `return` would skip
/// the final assignment, or there is neither an algorithm nor an external clause.
fn selecting(def: &ClassDef, full: &str, output: &str, index: &[usize]) -> Option<ClassDef> {
    let itself = super::external_outputs::call_of_itself(def, full);
    let mut def = def.clone();
    let template = selection_template(output, index)?;
    let ClassBody::Long { composition, .. } = &mut def.body else {
        return None;
    };
    let algorithms = composition
        .sections
        .iter()
        .filter_map(|s| match s {
            Section::Algorithm { statements, .. } => Some(statements),
            _ => None,
        })
        .collect::<Vec<_>>();
    if algorithms.iter().any(|s| returns(s)) {
        return None;
    }
    if algorithms.is_empty() {
        // An external function: the copy calls the function itself (`external_outputs`).
        composition.external = None;
        composition.sections.push(Section::Algorithm {
            initial: false,
            statements: vec![itself?],
        });
    }
    for element in public_elements(composition) {
        if let ElementKind::Component { clause, .. } = &mut element.kind
            && clause.prefix.causality == Some(Causality::Output)
        {
            clause.prefix.causality = None;
        }
    }
    let (declaration, assignment) = template;
    composition.elements.insert(0, declaration);
    composition.sections.push(Section::Algorithm {
        initial: false,
        statements: vec![assignment],
    });
    composition.annotation = None;
    Some(def)
}

/// `output Real SELECTED;` and `SELECTED := output[index];`, parsed.
fn selection_template(output: &str, index: &[usize]) -> Option<(Element, Statement)> {
    let text = format!(
        "function F\n  output Real {SELECTED};\nalgorithm\n  {SELECTED} := {output}{};\nend F;\n",
        subscript_text(index)
    );
    let file = crate::syntax::parser::parse(&text, 0).ok()?;
    let class = file.classes.into_iter().next()?.class;
    let ClassBody::Long { composition, .. } = class.body else {
        return None;
    };
    let declaration = composition.elements.into_iter().next()?;
    let statement = composition.sections.into_iter().find_map(|s| match s {
        Section::Algorithm { statements, .. } => statements.into_iter().next(),
        _ => None,
    })?;
    Some((declaration, statement))
}

/// Whether a `return` is among the statements, at any depth.
fn returns(statements: &[Statement]) -> bool {
    statements.iter().any(|s| match &s.kind {
        StatementKind::Return => true,
        StatementKind::If {
            branches,
            otherwise,
        } => {
            branches.iter().any(|(_, body)| returns(body))
                || otherwise.as_deref().is_some_and(returns)
        }
        StatementKind::When { branches } => branches.iter().any(|(_, body)| returns(body)),
        StatementKind::For { body, .. } | StatementKind::While { body, .. } => returns(body),
        _ => false,
    })
}
