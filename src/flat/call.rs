//! Calling the flat model's user functions with numbers, for parameter bindings (the
//! structural analysis) and simulated equations (the runtime): reads the function
//! definitions and evaluates a call with the compile-time evaluator (`eval`), exactly as
//! instantiation does for constant arguments: algorithm sections, loops, recursion, the
//! evaluator's limits. Changes nothing but its record of the first failure.
//!
//! A call's result is its first output as a Real. A call that fails (a function outside
//! its domain, a name the function's body cannot find) gives NaN, and the evaluator's
//! message is kept for the report. The tapes differentiate calls by central differences.

use std::cell::RefCell;

use super::FlatFunction;
use crate::eval::{self, Env, EvalError, ScopeId, Value};
use crate::syntax::ast::{ClassDef, ComponentRef};

/// A call that failed: the function's full name and the evaluator's error (or `None` if
/// the result was not a number).
#[derive(Clone, Debug, PartialEq)]
pub struct CallFailure {
    pub function: String,
    pub error: Option<EvalError>,
}

/// The functions of one model, by the index `Node::Call` uses.
#[derive(Clone, Debug, Default)]
pub struct Functions {
    defs: Vec<FlatFunction>,
    failure: RefCell<Option<CallFailure>>,
}

impl Functions {
    pub fn new(defs: Vec<FlatFunction>) -> Functions {
        Functions {
            defs,
            failure: RefCell::new(None),
        }
    }

    /// Calls function `f` with Real arguments; NaN (and the message kept) if it fails.
    pub fn call(&self, f: u32, args: &[f64]) -> f64 {
        let Some(def) = self.defs.get(f as usize) else {
            return f64::NAN;
        };
        let values = eval::inputs_from_numbers(&def.definition, args, argument);
        let outcome = eval::call_function(&def.definition, ScopeId(f), values, Vec::new(), self);
        let first = |outputs: Vec<Value>| outputs.into_iter().next();
        match outcome.map(|o| first(o).and_then(|v| v.field_path(&def.output_field))) {
            Ok(Some(Value::Real(x))) => x,
            Ok(Some(Value::Integer(i))) => i as f64,
            Ok(Some(Value::Boolean(b))) => f64::from(u8::from(b)),
            Ok(_) => {
                self.remember(&def.name, None);
                f64::NAN
            }
            Err(e) => {
                self.remember(&def.name, Some(e));
                f64::NAN
            }
        }
    }

    /// The first call that failed.
    pub fn failure(&self) -> Option<CallFailure> {
        self.failure.borrow().clone()
    }

    pub fn clear_failure(&self) {
        self.failure.borrow_mut().take();
    }

    fn remember(&self, name: &str, error: Option<EvalError>) {
        self.failure
            .borrow_mut()
            .get_or_insert_with(|| CallFailure {
                function: name.to_string(),
                error,
            });
    }
}

/// The function `name` as seen from inside function `from` (an index into `defs`):
/// Modelica looks a name up through the function's own imports, then in the enclosing
/// classes, innermost first, then at the top;
/// a `global` name (`.f`) only at the top.
pub fn resolve_function(
    defs: &[FlatFunction],
    from: usize,
    name: &str,
    global: bool,
) -> Option<usize> {
    if global {
        return defs.iter().position(|d| d.name == name);
    }
    let caller = defs.get(from)?;
    let imported = super::call_imports::through_imports(&caller.definition, name);
    if let Some(i) = (imported.iter()).find_map(|f| defs.iter().position(|d| &d.name == f)) {
        return Some(i);
    }
    let mut scope: Vec<&str> = caller.name.split('.').collect();
    loop {
        let full = if scope.is_empty() {
            name.to_string()
        } else {
            format!("{}.{name}", scope.join("."))
        };
        if let Some(i) = defs.iter().position(|d| d.name == full) {
            return Some(i);
        }
        scope.pop()?;
    }
}

/// A number of the flat model (every value is a Real there) as the value an input of type
/// `ty` takes: an Integer or Boolean input gets an Integer or Boolean (spec 12.4.1 allows no
/// Real there), so `f(3)` and `f(n)` call a function with `input Integer n` as written.
fn argument(x: f64, ty: &str) -> Value {
    match ty {
        "Integer" if x.fract() == 0.0 && x.abs() < 9.0e15 => Value::Integer(x as i64),
        "Boolean" => Value::Boolean(x != 0.0),
        _ => Value::Real(x),
    }
}

impl Env for Functions {
    /// Function bodies read only their own variables: a constant of an enclosing package
    /// is not available at run time yet (it fails the call, with the name).
    fn variable(&self, _: ScopeId, _: &ComponentRef) -> Result<Option<Value>, EvalError> {
        Ok(None)
    }

    /// Classes are the flat model's functions and records (a record type of a function's
    /// variable), looked up like functions.
    fn class(
        &self,
        scope: ScopeId,
        name: &crate::syntax::ast::Name,
    ) -> Option<(&ClassDef, ScopeId)> {
        let dotted: Vec<&str> = name.parts.iter().map(|p| p.name.as_str()).collect();
        let dotted = dotted.join(".");
        let i = resolve_function(&self.defs, scope.0 as usize, &dotted, name.global)?;
        Some((&self.defs[i].definition, ScopeId(i as u32)))
    }

    fn function(&self, scope: ScopeId, name: &ComponentRef) -> Option<(&ClassDef, ScopeId)> {
        let dotted: Vec<&str> = name.parts.iter().map(|p| p.ident.name.as_str()).collect();
        let dotted = dotted.join(".");
        // `.asin(u)` (spec 5.3.3) skips the enclosing classes: a top-level function or a
        // built-in one, never `Modelica.Math.asin` calling itself.
        let i = resolve_function(&self.defs, scope.0 as usize, &dotted, name.global)?;
        Some((&self.defs[i].definition, ScopeId(i as u32)))
    }
}
