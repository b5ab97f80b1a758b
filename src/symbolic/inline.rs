//! Inlining user functions into the expression graph. Reads a flat model's function
//! definitions (their syntax trees) and the lowered arguments of one call; writes the
//! function's result as plain graph nodes (or nothing: the graph is left as it was).
//!
//! A function is lowered when its body is what the graph can express: scalar Real, Integer
//! or Boolean inputs, outputs and protected variables (the first output is the result),
//! one algorithm section of assignments, `if`/`elseif` statements (merged as
//! if-expressions: static single assignment), `for` loops over ranges known when compiling
//! (unrolled), calls of built-in functions and of other such functions (inlined in turn;
//! a recursive call is not). Relations inside a function never generate events (spec
//! 8.5), so every comparison is built as `noEvent`. Anything else (`while`, `return`,
//! `assert`, arrays, records, `extends`, imports, a variable read before it is assigned, a
//! callee that cannot be lowered, more than [`MAX_NODES`] new nodes) keeps the call: the
//! caller then builds a `Node::Call`, which the tape and the JIT run through the
//! compile-time evaluator.

use super::expr_graph::ExprGraph;
use super::node::ExprId;
use crate::flat::FlatFunction;
use crate::syntax::ast::{
    Causality, ClassBody, ClassDef, ClassKind, ComponentDecl, Element, ElementKind, Expr, ExprKind,
    ModificationValue, Section, Statement, StatementKind,
};

/// The most nodes one inlined call may add to the graph; above it the call is kept. Measured
/// (docs/performance.md section 6): inlined code beats the evaluator at every size tried,
/// its compile time included, after some 60 right-hand sides; the budget only bounds the
/// memory and the native compile time (~0.1 ms a node) of a pathological unrolled loop.
pub const MAX_NODES: usize = 100_000;

/// Why a body cannot be inlined; the call is kept. No words: it never reaches a user.
#[derive(Debug)]
pub(super) struct NotLowerable;

pub(super) type Lowering<T> = Result<T, NotLowerable>;

/// One variable of the function body: its current value, `None` while unassigned (or
/// assigned on some paths only).
pub(super) type Slot = Option<ExprId>;

/// The function body's variables by name, in declaration order (a loop index last).
#[derive(Clone, Debug, Default)]
pub(super) struct Scope {
    names: Vec<String>,
    slots: Vec<Slot>,
}

impl Scope {
    pub(super) fn index_of(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// The value of `name`: `None` if there is no such variable, `Some(None)` if unassigned.
    pub(super) fn get(&self, name: &str) -> Option<Slot> {
        self.index_of(name).map(|i| self.slots[i])
    }

    /// Declares `name`; false if it was declared already.
    fn declare(&mut self, name: &str, slot: Slot) -> bool {
        if self.index_of(name).is_some() {
            return false;
        }
        self.names.push(name.to_string());
        self.slots.push(slot);
        true
    }

    fn pop(&mut self) {
        self.names.pop();
        self.slots.pop();
    }
}

/// Inlines the call of function `f` (an index into `defs`) with the lowered `args`.
/// `None` if the function cannot be lowered: the graph is unchanged but for the rules of
/// the function's derivative annotations, registered for the call the caller then builds.
pub fn inline_call(
    g: &mut ExprGraph,
    defs: &[FlatFunction],
    f: u32,
    args: &[ExprId],
) -> Option<ExprId> {
    let inlined = try_inline(g, defs, f, args);
    if inlined.is_none() {
        super::call_derivative::register(g, defs, f, args.len());
    }
    inlined
}

fn try_inline(g: &mut ExprGraph, defs: &[FlatFunction], f: u32, args: &[ExprId]) -> Option<ExprId> {
    let budget = budget();
    let def = &defs.get(f as usize)?.definition;
    if budget == 0 || !crate::eval::function_inverse::inverse_annotations(def).is_empty() {
        return None; // a function with an inverse (spec 12.8) stays a call the solver can invert
    }
    let before = g.len();
    let mut inliner = Inliner {
        graph: g,
        defs,
        active: Vec::new(),
        start: before,
        budget,
    };
    match inliner.call(f as usize, args) {
        Ok(e) if inliner.graph.len() - before <= budget => Some(e),
        _ => {
            g.rollback(before);
            None
        }
    }
}

/// The node budget of one inlined call: [`MAX_NODES`], unless the environment sets
/// `HYDROSIM_INLINE=n` (`0`: every call stays a call, the evaluator's path), to measure the
/// two paths against each other in one binary (docs/performance.md section 6).
fn budget() -> usize {
    static BUDGET: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *BUDGET.get_or_init(|| {
        let set = std::env::var("HYDROSIM_INLINE").ok();
        set.and_then(|v| v.parse().ok()).unwrap_or(MAX_NODES)
    })
}

pub(super) struct Inliner<'g, 'f> {
    pub(super) graph: &'g mut ExprGraph,
    pub(super) defs: &'f [FlatFunction],
    /// The functions being inlined, outermost first: a recursive call stays a call.
    active: Vec<usize>,
    /// The graph's length when the outermost call began, and how many nodes it may add.
    start: usize,
    budget: usize,
}

/// The declared variables of a function, by role.
struct Declared<'a> {
    inputs: Vec<&'a ComponentDecl>,
    outputs: Vec<&'a ComponentDecl>,
    protected: Vec<&'a ComponentDecl>,
    algorithm: &'a [Statement],
}

impl Inliner<'_, '_> {
    /// The first output of function `f` called with `args`, as graph nodes.
    pub(super) fn call(&mut self, f: usize, args: &[ExprId]) -> Lowering<ExprId> {
        let def = &self.defs.get(f).ok_or(NotLowerable)?.definition;
        if self.active.contains(&f) {
            return Err(NotLowerable);
        }
        let declared = declarations(def)?;
        if args.len() > declared.inputs.len() || declared.outputs.is_empty() {
            return Err(NotLowerable);
        }
        self.active.push(f);
        let result = self.run_body(f, &declared, args);
        self.active.pop();
        result
    }

    fn run_body(&mut self, f: usize, declared: &Declared, args: &[ExprId]) -> Lowering<ExprId> {
        let mut scope = Scope::default();
        for (i, input) in declared.inputs.iter().enumerate() {
            let value = match args.get(i) {
                Some(a) => *a,
                None => self.binding(f, input, &scope)?.ok_or(NotLowerable)?,
            };
            if !scope.declare(&input.name.name, Some(value)) {
                return Err(NotLowerable); // a name declared twice
            }
        }
        for decl in declared.outputs.iter().chain(&declared.protected) {
            let value = self.binding(f, decl, &scope)?;
            if !scope.declare(&decl.name.name, value) {
                return Err(NotLowerable); // a name declared twice
            }
        }
        let inputs = declared.inputs.len();
        self.statements(f, declared.algorithm, &mut scope, inputs)?;
        let first = &declared.outputs[0].name.name;
        scope.get(first).flatten().ok_or(NotLowerable)
    }

    /// A declaration's binding (`Real x = 2 * u;`) as nodes; `None` if it has none.
    fn binding(&mut self, f: usize, decl: &ComponentDecl, scope: &Scope) -> Lowering<Slot> {
        let Some(binding) = decl.modification.as_ref().and_then(|m| m.binding.as_ref()) else {
            return Ok(None);
        };
        match &binding.value {
            ModificationValue::Expr(e) => Ok(Some(self.expr(f, e, scope)?)),
            ModificationValue::Break(_) => Err(NotLowerable),
        }
    }

    /// Runs `body` on `scope`; the first `inputs` variables of the scope are read-only.
    fn statements(
        &mut self,
        f: usize,
        body: &[Statement],
        scope: &mut Scope,
        inputs: usize,
    ) -> Lowering<()> {
        for statement in body {
            self.statement(f, statement, scope, inputs)?;
            if self.graph.len() - self.start > self.budget {
                return Err(NotLowerable);
            }
        }
        Ok(())
    }

    fn statement(
        &mut self,
        f: usize,
        statement: &Statement,
        scope: &mut Scope,
        inputs: usize,
    ) -> Lowering<()> {
        match &statement.kind {
            StatementKind::Assign { target, value } => {
                let [part] = target.parts.as_slice() else {
                    return Err(NotLowerable);
                };
                let index = scope.index_of(&part.ident.name).ok_or(NotLowerable)?;
                if target.global || !part.subscripts.is_empty() || index < inputs {
                    return Err(NotLowerable);
                }
                let value = self.expr(f, value, scope)?;
                scope.slots[index] = Some(value);
                Ok(())
            }
            StatementKind::If {
                branches,
                otherwise,
            } => self.if_statement(f, branches, otherwise.as_deref(), scope, inputs),
            StatementKind::For { indices, body } => self.for_loop(f, indices, body, scope, inputs),
            _ => Err(NotLowerable),
        }
    }

    /// Each branch runs on its own copy of the scope; afterwards every variable is
    /// `if c1 then v1 elseif c2 then v2 else v3`, and unassigned if some branch left it so.
    fn if_statement(
        &mut self,
        f: usize,
        branches: &[(Expr, Vec<Statement>)],
        otherwise: Option<&[Statement]>,
        scope: &mut Scope,
        inputs: usize,
    ) -> Lowering<()> {
        let mut taken = Vec::new();
        for (condition, body) in branches {
            let c = self.expr(f, condition, scope)?;
            let mut branch = scope.clone();
            self.statements(f, body, &mut branch, inputs)?;
            taken.push((c, branch));
        }
        let mut merged = scope.clone();
        self.statements(f, otherwise.unwrap_or(&[]), &mut merged, inputs)?;
        for (c, branch) in taken.into_iter().rev() {
            for (slot, value) in merged.slots.iter_mut().zip(branch.slots) {
                *slot = match (value, *slot) {
                    (Some(a), Some(b)) => Some(self.graph.if_(c, a, b)),
                    _ => None,
                };
            }
        }
        *scope = merged;
        Ok(())
    }

    /// `for i in a:b loop ... end for` (also `a:step:b`, and nested indices) with bounds
    /// that are constants once the arguments are in: the body once per value, unrolled.
    fn for_loop(
        &mut self,
        f: usize,
        indices: &[crate::syntax::ast::ForIndex],
        body: &[Statement],
        scope: &mut Scope,
        inputs: usize,
    ) -> Lowering<()> {
        let Some((index, rest)) = indices.split_first() else {
            return self.statements(f, body, scope, inputs);
        };
        let range = index.range.as_ref().ok_or(NotLowerable)?;
        let values = self.range_values(f, range, scope)?;
        let name = &index.name.name;
        for value in values {
            let k = self.graph.constant(value);
            if !scope.declare(name, Some(k)) {
                return Err(NotLowerable); // a loop index hiding a variable
            }
            let result = self.for_loop(f, rest, body, scope, inputs);
            scope.pop();
            result?;
        }
        Ok(())
    }

    /// The values of a range `a:b` or `a:step:b` whose bounds fold to constants.
    fn range_values(&mut self, f: usize, range: &Expr, scope: &Scope) -> Lowering<Vec<f64>> {
        let ExprKind::Range { start, step, stop } = &range.kind else {
            return Err(NotLowerable);
        };
        let mut constant = |e: &Expr| {
            let id = self.expr(f, e, scope)?;
            self.graph.as_const(id).ok_or(NotLowerable)
        };
        let first = constant(start)?;
        let step = match step {
            Some(s) => constant(s)?,
            None => 1.0,
        };
        let last = constant(stop)?;
        let count = ((last - first) / step).floor() + 1.0;
        if !count.is_finite() || step == 0.0 || count > self.budget as f64 {
            return Err(NotLowerable);
        }
        let count = count.max(0.0) as usize;
        Ok((0..count).map(|k| first + k as f64 * step).collect())
    }
}

/// The inputs, outputs, protected variables and the one algorithm section of a function
/// whose every variable is a scalar of a numeric type; anything else cannot be lowered.
fn declarations(def: &ClassDef) -> Lowering<Declared<'_>> {
    let ClassBody::Long { composition, .. } = &def.body else {
        return Err(NotLowerable);
    };
    if !matches!(def.kind, ClassKind::Function { .. }) || composition.external.is_some() {
        return Err(NotLowerable);
    }
    let mut declared = Declared {
        inputs: Vec::new(),
        outputs: Vec::new(),
        protected: Vec::new(),
        algorithm: &[],
    };
    let mut algorithms = 0;
    declare(&composition.elements, false, &mut declared)?;
    for section in &composition.sections {
        match section {
            Section::Public(elements) => declare(elements, false, &mut declared)?,
            Section::Protected(elements) => declare(elements, true, &mut declared)?,
            Section::Algorithm {
                initial: false,
                statements,
            } => {
                algorithms += 1;
                declared.algorithm = statements;
            }
            _ => return Err(NotLowerable),
        }
    }
    if algorithms > 1 {
        return Err(NotLowerable);
    }
    Ok(declared)
}

fn declare<'a>(elements: &'a [Element], protected: bool, out: &mut Declared<'a>) -> Lowering<()> {
    for element in elements {
        let ElementKind::Component { clause, .. } = &element.kind else {
            return Err(NotLowerable); // an import, an extends, a local class
        };
        let ty = clause.type_name.parts.last().map(|p| p.name.as_str());
        if !clause.subscripts.is_empty() || ty == Some("String") || ty.is_none() {
            return Err(NotLowerable);
        }
        for decl in &clause.components {
            if !decl.subscripts.is_empty() || decl.condition.is_some() {
                return Err(NotLowerable);
            }
            match (clause.prefix.causality, protected) {
                (Some(Causality::Input), false) => out.inputs.push(decl),
                (Some(Causality::Output), false) => out.outputs.push(decl),
                (None, true) => out.protected.push(decl),
                _ => return Err(NotLowerable),
            }
        }
    }
    Ok(())
}
