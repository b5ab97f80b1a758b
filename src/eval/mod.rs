//! Compile-time evaluation: expressions and Modelica functions -> [`Value`]s, exactly.
//!
//! Reads expressions and function classes of the syntax tree, and the values of parameters,
//! constants and the function definitions an [`Env`] provides (the instantiation stage
//! implements it). Produces values, or an [`EvalError`] that tells a dynamic expression
//! ([`EvalErrorKind::NotConstant`]) from a wrong one (everything else).
//!
//! Semantics follow the Modelica 3.6 specification, chapters 3 (operators and built-in
//! functions), 10 (arrays) and 12 (functions): Integer arithmetic stays Integer and is checked
//! for overflow, `/` and `^` give Reals, domain errors are errors (never NaN or infinity),
//! only the taken branch of an `if` is evaluated. Resources are bounded: arrays, loops and
//! recursion have limits ([`MAX_ARRAY_ELEMENTS`], [`MAX_LOOP_ITERATIONS`],
//! [`MAX_CALL_DEPTH`]) that give errors, and deep recursion runs on a growing stack.
//!
//! The work is split by what is evaluated: `machine` (expressions, names, subscripts),
//! `ops` (operators), `arrays` (array construction and indexing), `iterate` (ranges,
//! iterators, reductions), `builtins` and `array_builtins` (built-in functions), `format`
//! (`String(...)`), `class` (a function's or record's variables and algorithms, through
//! `extends`), `function` (calls of user functions), `statements` (algorithm sections) and
//! `types` (declared types of function variables).

mod array_builtins;
mod arrays;
mod builtins;
mod class;
mod error;
mod format;
mod function;
pub mod function_annotation;
pub mod function_inverse;
mod iterate;
mod machine;
mod ops;
pub mod random;
mod records;
mod statements;
mod strings;
mod strings_call;
mod strings_streams;
pub(crate) mod tables;
mod types;
mod value;

#[cfg(test)]
mod tests;

pub use error::{CallFrame, EvalError, EvalErrorKind, NotAssignableReason};
pub use function::inputs_from_numbers;
pub(crate) use value::unescape;
pub use value::{Array, Value, dims_text};

use crate::syntax::ast::{ClassDef, ComponentRef, Expr, Name};
use machine::Machine;

/// The most elements an array may have (about 0.5 GB of values).
pub const MAX_ARRAY_ELEMENTS: usize = 10_000_000;
/// The most iterations one loop or reduction may run (an endless `while` loop stops after
/// a few seconds).
pub const MAX_LOOP_ITERATIONS: usize = 10_000_000;
/// The deepest nesting of function calls.
pub const MAX_CALL_DEPTH: usize = 1000;
/// The longest string (in bytes) `+` and `String(...)` build.
pub const MAX_STRING_BYTES: usize = 100_000_000;

/// Opaque id of a lookup scope, chosen by the environment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ScopeId(pub u32);

/// What the evaluator asks of the surrounding compiler: values of named variables and the
/// definitions of named classes, looked up from a scope.
pub trait Env {
    /// The value of a (parameter/constant) variable visible from `scope`; `Ok(None)` if the
    /// name is unknown; `Err` for a known but non-constant variable (e.g. a continuous state)
    /// or a cycle the env detects. Errors may carry `Span::default()`: the evaluator then
    /// puts the span of the reference there.
    ///
    /// Subscripts of all but the last part of `name` arrive evaluated, as literals; the last
    /// part arrives without subscripts (the evaluator applies them to the value).
    fn variable(&self, scope: ScopeId, name: &ComponentRef) -> Result<Option<Value>, EvalError>;

    /// A function (or record constructor — optional) visible from `scope`: its class
    /// definition and the scope its body's names are looked up in.
    fn function(&self, scope: ScopeId, name: &ComponentRef) -> Option<(&ClassDef, ScopeId)>;

    /// The sizes of a variable that has no value at compile time (a state, an input...):
    /// `size(x, 1)` is a constant all the same. Default: unknown.
    fn dims(&self, scope: ScopeId, name: &ComponentRef) -> Option<Vec<usize>> {
        let _ = (scope, name);
        None
    }

    /// Any class visible from `scope` (a type, record or enumeration), for the declared types
    /// of function variables, enumeration ranges and `extends` in functions. Without it only
    /// the built-in types are known: Integers are then converted to Real only for variables
    /// declared `Real`, and `extends` is looked up with [`Env::function`].
    fn class(&self, scope: ScopeId, name: &Name) -> Option<(&ClassDef, ScopeId)> {
        let _ = (scope, name);
        None
    }

    /// `cardinality(c)` written in `scope` (spec 3.7.4.3), `c`'s subscripts given as
    /// literals: how many connect equations name connector `c`. Default: unknown.
    fn cardinality(
        &self,
        scope: ScopeId,
        connector: &ComponentRef,
    ) -> Option<Result<Value, EvalError>> {
        let _ = (scope, connector);
        None
    }
}

/// Evaluates `expr`, its names looked up from `scope`.
pub fn eval(expr: &Expr, scope: ScopeId, env: &dyn Env) -> Result<Value, EvalError> {
    Machine::new(env, scope).eval(expr)
}

/// Calls the function `def` (whose body's names are looked up from `scope`) with positional
/// then named arguments. Returns its outputs in declaration order; a record class is called
/// as its record constructor and returns the record.
pub fn call_function(
    def: &ClassDef,
    scope: ScopeId,
    args: Vec<Value>,
    named: Vec<(String, Value)>,
    env: &dyn Env,
) -> Result<Vec<Value>, EvalError> {
    let call = function::Call {
        def,
        scope,
        args,
        named,
        span: def.name.span,
    };
    Machine::new(env, scope).call_user(call)
}
