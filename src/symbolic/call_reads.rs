//! Which scalar arguments a user function can read: a conservative scan of its
//! definition (declarations, bindings, modifications and algorithm statements) for the
//! references to its inputs. An input named with Integer literal subscripts (`u[1]`) is
//! read in that element only; named otherwise (`u`, `u[i]`, `size(u, 1)`) it is read
//! whole. What the scan cannot see through (an external function, equations) reads
//! everything.
//!
//! The structural analysis uses this so that an argument the function never reads (the
//! adaptors' `dummy`, or `u[2]` of `s := u[1]`) is not an incidence of the call: solving the
//! call "for" it would be singular. Reads a function definition; changes nothing.

use crate::eval::function_annotation::{Declared, declared};
use crate::syntax::ast::{
    Argument, Causality, ClassDef, ClassModification, ComponentRef, ElementKind, Expr, ExprKind,
    FunctionArg, FunctionArgs, ModificationValue, Section, Statement, StatementKind, Subscript,
};

/// Per scalar argument of a call of `def`, whether the function can read it; `None` if
/// it may read every argument (or the inputs' sizes are not literals).
pub(super) fn reads(def: &ClassDef) -> Option<Vec<bool>> {
    let c = def.composition()?;
    if c.external.is_some() {
        return None;
    }
    let inputs = declared(def, Causality::Input);
    let mut scan = Scan {
        inputs: &inputs,
        offsets: Vec::new(),
        read: Vec::new(),
    };
    let mut total = 0;
    for i in &inputs {
        scan.offsets.push(total);
        total += i.scalars()?;
    }
    scan.read = vec![false; total];
    for section in &c.sections {
        match section {
            Section::Public(list) | Section::Protected(list) => scan.elements(list)?,
            Section::Algorithm { statements, .. } => scan.statements(statements),
            Section::Equations { .. } => return None,
        }
    }
    scan.elements(&c.elements)?;
    Some(scan.read)
}

struct Scan<'a> {
    inputs: &'a [Declared],
    /// The first scalar argument of each input.
    offsets: Vec<usize>,
    read: Vec<bool>,
}

impl Scan<'_> {
    fn elements(&mut self, list: &[crate::syntax::ast::Element]) -> Option<()> {
        for element in list {
            match &element.kind {
                ElementKind::Component { clause, .. } => {
                    self.subscripts(&clause.subscripts);
                    for decl in &clause.components {
                        self.subscripts(&decl.subscripts);
                        if let Some(m) = &decl.modification {
                            self.modification(m)?;
                        }
                    }
                }
                ElementKind::Extends(_) | ElementKind::Class { .. } => return None,
                ElementKind::Import(_) => {}
            }
        }
        Some(())
    }

    fn modification(&mut self, m: &crate::syntax::ast::Modification) -> Option<()> {
        if let Some(ModificationValue::Expr(e)) = m.binding.as_ref().map(|b| &b.value) {
            self.expr(e);
        }
        m.arguments
            .as_ref()
            .map_or(Some(()), |a| self.class_modification(a))
    }

    fn class_modification(&mut self, a: &ClassModification) -> Option<()> {
        for argument in &a.arguments {
            let Argument::Modify(m) = argument else {
                return None;
            };
            if let Some(m) = &m.modification {
                self.modification(m)?;
            }
        }
        Some(())
    }

    fn statements(&mut self, statements: &[Statement]) {
        for s in statements {
            match &s.kind {
                StatementKind::Assign { target, value } => {
                    self.reference(target);
                    self.expr(value);
                }
                StatementKind::Call { function, args }
                | StatementKind::MultiAssign { function, args, .. } => {
                    self.reference(function);
                    self.args(args);
                    if let StatementKind::MultiAssign { targets, .. } = &s.kind {
                        targets.iter().flatten().for_each(|t| self.expr(t));
                    }
                }
                StatementKind::If {
                    branches,
                    otherwise,
                } => {
                    self.branches(branches);
                    self.statements(otherwise.as_deref().unwrap_or(&[]));
                }
                StatementKind::When { branches } => self.branches(branches),
                StatementKind::For { indices, body } => {
                    indices
                        .iter()
                        .filter_map(|i| i.range.as_ref())
                        .for_each(|e| self.expr(e));
                    self.statements(body);
                }
                StatementKind::While { condition, body } => {
                    self.expr(condition);
                    self.statements(body);
                }
                StatementKind::Break | StatementKind::Return => {}
            }
        }
    }

    fn branches(&mut self, branches: &[(Expr, Vec<Statement>)]) {
        for (c, body) in branches {
            self.expr(c);
            self.statements(body);
        }
    }

    fn args(&mut self, args: &FunctionArgs) {
        for a in &args.positional {
            match a {
                FunctionArg::Expr(e) => self.expr(e),
                FunctionArg::Partial { args, .. } => args.iter().for_each(|n| self.arg(&n.value)),
            }
        }
        args.named.iter().for_each(|n| self.arg(&n.value));
        for i in args.comprehension.iter().flatten() {
            if let Some(e) = &i.range {
                self.expr(e);
            }
        }
    }

    fn arg(&mut self, a: &FunctionArg) {
        match a {
            FunctionArg::Expr(e) => self.expr(e),
            FunctionArg::Partial { args, .. } => args.iter().for_each(|n| self.arg(&n.value)),
        }
    }

    fn subscripts(&mut self, subscripts: &[Subscript]) {
        for s in subscripts {
            if let Subscript::Expr(e) = s {
                self.expr(e);
            }
        }
    }

    fn exprs<'e>(&mut self, items: impl IntoIterator<Item = &'e Expr>) {
        items.into_iter().for_each(|e| self.expr(e));
    }

    fn expr(&mut self, e: &Expr) {
        match &e.kind {
            ExprKind::Ref(r) => self.reference(r),
            ExprKind::Call { function, args } => {
                if let crate::syntax::ast::CallTarget::Ref(r) = function {
                    self.reference(r);
                }
                self.args(args);
            }
            ExprKind::Unary { operand, .. } => self.expr(operand),
            ExprKind::Binary { lhs, rhs, .. } => self.exprs([&**lhs, &**rhs]),
            ExprKind::Range { start, step, stop } => {
                self.exprs([&**start, &**stop].into_iter().chain(step.as_deref()))
            }
            ExprKind::If {
                branches,
                otherwise,
            } => {
                let values = branches.iter().flat_map(|(c, v)| [c, v]);
                self.exprs(values.chain([&**otherwise]))
            }
            ExprKind::Tuple(items) => self.exprs(items.iter().flatten()),
            ExprKind::Index { base, subscripts } => {
                self.expr(base);
                self.subscripts(subscripts);
            }
            ExprKind::Array(items) => self.exprs(items),
            ExprKind::Matrix(rows) => self.exprs(rows.iter().flatten()),
            ExprKind::ArrayComprehension { body, indices } => {
                self.expr(body);
                self.exprs(indices.iter().filter_map(|i| i.range.as_ref()));
            }
            ExprKind::Integer(_)
            | ExprKind::Real(_)
            | ExprKind::String(_)
            | ExprKind::Bool(_)
            | ExprKind::End => {}
        }
    }

    /// Marks what `r` reads if it names an input; scans its subscripts in any case.
    fn reference(&mut self, r: &ComponentRef) {
        for p in &r.parts {
            self.subscripts(&p.subscripts);
        }
        let Some(first) = r.parts.first() else { return };
        let Some(k) = self.inputs.iter().position(|i| i.name == first.ident.name) else {
            return;
        };
        let (start, count) = (self.offsets[k], self.inputs[k].scalars().unwrap_or(0));
        let element = match (r.parts.len(), &self.inputs[k].dims) {
            (1, Some(dims)) => element_offset(&first.subscripts, dims),
            _ => None,
        };
        match element {
            Some(i) => self.read[start + i] = true,
            None => self.read[start..start + count]
                .iter_mut()
                .for_each(|x| *x = true),
        }
    }
}

/// The row-major offset of `x[i, j, ...]` given as Integer literals (1-based), within `dims`.
fn element_offset(subscripts: &[Subscript], dims: &[usize]) -> Option<usize> {
    if subscripts.len() != dims.len() || dims.is_empty() {
        return None;
    }
    let mut offset = 0;
    for (s, &n) in subscripts.iter().zip(dims) {
        let Subscript::Expr(Expr {
            kind: ExprKind::Integer(t),
            ..
        }) = s
        else {
            return None;
        };
        let i: usize = t.parse().ok()?;
        if i == 0 || i > n {
            return None;
        }
        offset = offset * n + (i - 1);
    }
    Some(offset)
}
