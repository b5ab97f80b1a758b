//! Built-in functions of chapter 3 that need no external code: mathematical functions,
//! `div/mod/rem`, `min/max/sum/product`, conversions, `noEvent/smooth/homotopy`,
//! `semiLinear`; array functions are in `array_builtins`, `String` in `format`.
//!
//! Reads a call's name and arguments; produces the value, or an error naming the function
//! and the argument (a domain error is never NaN). Operators that have no compile-time
//! value (`pre`, `sample`, `delay`, ...) give [`EvalErrorKind::NotConstant`].

use super::array_builtins;
use super::error::{EvalErrorKind, KindResult, unsupported, wrong_type};
use super::iterate::{empty_reduction, extremum, reduce};
use super::machine::Machine;
use super::ops::{self, Num, finite};
use super::{EvalError, Value, format};
use crate::syntax::ast::{Expr, ExprKind, FunctionArg, FunctionArgs, Span};

/// Operators whose value depends on time or events.
const NOT_CONSTANT: &[&str] = &[
    "pre",
    "edge",
    "change",
    "sample",
    "terminal",
    "delay",
    "reinit",
    "cardinality",
    "inStream",
    "actualStream",
    "spatialDistribution",
    "hold",
    "previous",
    "subSample",
    "superSample",
    "shiftSample",
    "backSample",
    "noClock",
    "interval",
    "firstTick",
    "Clock",
    "transition",
    "activeState",
    "ticksInState",
    "timeInState",
    "initialState",
];

/// Functions of one Real argument, applied element-wise to arrays.
const MATH: &[&str] = &[
    "abs", "sign", "sqrt", "ceil", "floor", "integer", "sin", "cos", "tan", "asin", "acos", "atan",
    "sinh", "cosh", "tanh", "exp", "log", "log10",
];

const OTHERS: &[&str] = &[
    "div",
    "mod",
    "rem",
    "atan2",
    "min",
    "max",
    "sum",
    "product",
    "semiLinear",
    "Integer",
    "String",
    "noEvent",
    "smooth",
    "homotopy",
];

/// Names that take `(e for i in r)`.
const REDUCTIONS: &[&str] = &["sum", "product", "min", "max", "array"];

/// Whether `name` is a built-in function evaluated here.
pub(crate) fn is_builtin(name: &str) -> bool {
    MATH.contains(&name) || OTHERS.contains(&name) || array_builtins::NAMES.contains(&name)
}

impl Machine<'_> {
    /// Calls the built-in `name`; `None` if there is no such built-in.
    pub(crate) fn builtin(
        &mut self,
        name: &str,
        args: &FunctionArgs,
        span: Span,
    ) -> Option<Result<Value, EvalError>> {
        if name == "cardinality"
            && let Some(found) = self.cardinality(args)
        {
            return Some(found);
        }
        if NOT_CONSTANT.contains(&name) {
            let what = name.to_string();
            return Some(Err(EvalError::new(
                EvalErrorKind::NotConstant { what },
                span,
            )));
        }
        is_builtin(name).then(|| self.builtin_call(name, args, span))
    }

    /// `cardinality(c)` as the environment counts it, `c`'s subscripts evaluated.
    fn cardinality(&mut self, args: &FunctionArgs) -> Option<Result<Value, EvalError>> {
        let [FunctionArg::Expr(arg)] = args.positional.as_slice() else {
            return None;
        };
        let ExprKind::Ref(r) = &arg.kind else {
            return None;
        };
        let mut r = r.clone();
        for sub in r.parts.iter_mut().flat_map(|p| p.subscripts.iter_mut()) {
            if let crate::syntax::ast::Subscript::Expr(e) = sub {
                match self.eval(e) {
                    Ok(Value::Integer(i)) if i >= 0 => e.kind = ExprKind::Integer(i.to_string()),
                    Ok(_) => return None,
                    Err(error) => return Some(Err(error)),
                }
            }
        }
        self.env.cardinality(self.scope, &r)
    }

    fn builtin_call(
        &mut self,
        name: &str,
        args: &FunctionArgs,
        span: Span,
    ) -> Result<Value, EvalError> {
        let at = |kind| EvalError::new(kind, span);
        if let Some(indices) = &args.comprehension {
            return match args.positional.as_slice() {
                [FunctionArg::Expr(body)] if REDUCTIONS.contains(&name) => {
                    self.reduction(name, body, indices, span)
                }
                _ => Err(at(unsupported(format!(
                    "`{name}(... for ...)`: only sum, product, min, max and array take iterators"
                )))),
            };
        }
        match name {
            "noEvent" => self.only_argument(name, args, 0, 1, span),
            "smooth" => self.only_argument(name, args, 1, 2, span),
            "homotopy" => self.homotopy(args, span),
            "size" | "ndims" => self.size_call(name, args, span),
            _ => {
                let (positional, named) = self.call_arguments(args)?;
                apply(name, positional, named).map_err(at)
            }
        }
    }

    /// Evaluates only the `which`-th of exactly `count` positional arguments.
    fn only_argument(
        &mut self,
        name: &str,
        args: &FunctionArgs,
        which: usize,
        count: usize,
        span: Span,
    ) -> Result<Value, EvalError> {
        let given = args.positional.len() + args.named.len();
        match args.positional.get(which) {
            Some(FunctionArg::Expr(e)) if given == count && args.named.is_empty() => self.eval(e),
            _ => Err(EvalError::new(arity(name, given, &count.to_string()), span)),
        }
    }

    /// `size(A, k)`, `size(A)`, `ndims(A)`. Sizes are constant even when the elements are
    /// not: for a variable without a value the sizes come from
    /// [`Env::dims`](super::Env::dims).
    fn size_call(
        &mut self,
        name: &str,
        args: &FunctionArgs,
        span: Span,
    ) -> Result<Value, EvalError> {
        let at = |kind| EvalError::new(kind, span);
        let given = args.positional.len() + args.named.len();
        let most = if name == "size" { 2 } else { 1 };
        let (Some(FunctionArg::Expr(first)), true) = (
            args.positional.first(),
            given <= most && args.named.is_empty(),
        ) else {
            return Err(at(arity(
                name,
                given,
                if name == "size" { "1 or 2" } else { "1" },
            )));
        };
        let dims = match self.eval(first) {
            Ok(v) => v.dims().to_vec(),
            Err(e) => self.dims_of_variable(first).ok_or(e)?,
        };
        if name == "ndims" {
            return Ok(Value::Integer(dims.len() as i64));
        }
        let k = match args.positional.get(1) {
            Some(FunctionArg::Expr(e)) => Some(self.eval(e)?),
            _ => None,
        };
        array_builtins::size_of(&dims, k).map_err(at)
    }

    /// The sizes the environment gives for a variable named by `e`, if `e` is such a name.
    fn dims_of_variable(&self, e: &Expr) -> Option<Vec<usize>> {
        let ExprKind::Ref(r) = &e.kind else {
            return None;
        };
        let plain = r.parts.iter().all(|p| p.subscripts.is_empty());
        (plain && self.local_of(r).is_none()).then(|| self.env.dims(self.scope, r))?
    }

    /// `homotopy(actual, simplified)`: the value of `actual`, the only one evaluated.
    fn homotopy(&mut self, args: &FunctionArgs, span: Span) -> Result<Value, EvalError> {
        let given = args.positional.len() + args.named.len();
        if let Some(bad) = args
            .named
            .iter()
            .find(|a| !["actual", "simplified"].contains(&a.name.name.as_str()))
        {
            let (function, name) = ("homotopy".to_string(), bad.name.name.clone());
            return Err(EvalError::new(
                EvalErrorKind::UnknownArgument {
                    function,
                    name: name.to_string(),
                },
                span,
            ));
        }
        let actual = args.positional.first().or_else(|| {
            args.named
                .iter()
                .find(|a| a.name.name == "actual")
                .map(|a| &a.value)
        });
        match actual {
            Some(FunctionArg::Expr(e)) if given == 2 => self.eval(e),
            _ => Err(EvalError::new(arity("homotopy", given, "2"), span)),
        }
    }
}

pub(crate) fn arity(function: &str, given: usize, expected: &str) -> EvalErrorKind {
    EvalErrorKind::ArgumentCount {
        function: function.to_string(),
        given,
        expected: expected.to_string(),
    }
}

/// Exactly `N` arguments.
pub(crate) fn exactly<const N: usize>(function: &str, args: Vec<Value>) -> KindResult<[Value; N]> {
    args.try_into()
        .map_err(|args: Vec<Value>| arity(function, args.len(), &N.to_string()))
}

/// Applies the built-in `name` to evaluated arguments.
pub(crate) fn apply(
    name: &str,
    args: Vec<Value>,
    named: Vec<(String, Value)>,
) -> KindResult<Value> {
    if name == "String" {
        return format::string(args, named);
    }
    if let Some((arg, _)) = named.into_iter().next() {
        let function = name.to_string();
        return Err(EvalErrorKind::UnknownArgument {
            function,
            name: arg,
        });
    }
    match name {
        _ if MATH.contains(&name) => {
            let [x] = exactly(name, args)?;
            match x {
                Value::Array(a) => ops::map(a, |e| math(name, e)),
                scalar => math(name, scalar),
            }
        }
        "div" | "mod" | "rem" | "atan2" => {
            let [x, y] = exactly(name, args)?;
            two_numbers(name, &x, &y)
        }
        "min" | "max" => min_max(name, args),
        "sum" | "product" => {
            let [a] = exactly(name, args)?;
            fold(name, a)
        }
        _ => apply_other(name, args),
    }
}

/// `semiLinear`, `Integer`, the operators that pass a value through, and array functions.
fn apply_other(name: &str, args: Vec<Value>) -> KindResult<Value> {
    match name {
        "semiLinear" => {
            let [x, k_pos, k_neg] = exactly(name, args)?;
            semi_linear(&x, &k_pos, &k_neg)
        }
        "Integer" => match exactly(name, args)? {
            [Value::Enum { index, .. }] => Ok(Value::Integer(i64::from(index))),
            [other] => Err(wrong_type(
                "the argument of `Integer`",
                "an enumeration literal",
                other.type_text(),
            )),
        },
        "noEvent" => exactly::<1>(name, args).map(|[x]| x),
        "smooth" => exactly::<2>(name, args).map(|[_, x]| x),
        "homotopy" => exactly::<2>(name, args).map(|[x, _]| x),
        _ => array_builtins::apply(name, args),
    }
}

fn number(function: &str, v: &Value) -> KindResult<Num> {
    Num::of(v).ok_or_else(|| {
        wrong_type(
            format!("the argument of `{function}`"),
            "Integer or Real",
            v.type_text(),
        )
    })
}

/// A function of one scalar number.
fn math(name: &str, v: Value) -> KindResult<Value> {
    match (name, number(name, &v)?) {
        ("abs", Num::Int(i)) => {
            i.checked_abs()
                .map(Value::Integer)
                .ok_or_else(|| EvalErrorKind::IntegerOverflow {
                    operation: format!("abs({i})"),
                })
        }
        ("abs", Num::Real(x)) => Ok(Value::Real(x.abs())),
        ("sign", n) => Ok(Value::Integer(match n.real() {
            x if x > 0.0 => 1,
            x if x < 0.0 => -1,
            _ => 0,
        })),
        ("ceil", n) => Ok(Value::Real(n.real().ceil())),
        ("floor", n) => Ok(Value::Real(n.real().floor())),
        ("integer", Num::Int(i)) => Ok(Value::Integer(i)),
        ("integer", Num::Real(x)) => {
            let f = x.floor();
            if (i64::MIN as f64..-(i64::MIN as f64)).contains(&f) {
                Ok(Value::Integer(f as i64))
            } else {
                let operation = format!("integer({v})");
                Err(EvalErrorKind::IntegerOverflow { operation })
            }
        }
        (_, n) => real_function(name, n.real(), &v),
    }
}

/// A Real function with its domain checked; `arg` is the argument as given, for messages.
fn real_function(name: &str, x: f64, arg: &Value) -> KindResult<Value> {
    let (y, in_domain) = match name {
        "sqrt" => (x.sqrt(), x >= 0.0),
        "sin" => (x.sin(), true),
        "cos" => (x.cos(), true),
        "tan" => (x.tan(), true),
        "asin" => (x.asin(), (-1.0..=1.0).contains(&x)),
        "acos" => (x.acos(), (-1.0..=1.0).contains(&x)),
        "atan" => (x.atan(), true),
        "sinh" => (x.sinh(), true),
        "cosh" => (x.cosh(), true),
        "tanh" => (x.tanh(), true),
        "exp" => (x.exp(), true),
        "log" => (x.ln(), x > 0.0),
        _ => (x.log10(), x > 0.0),
    };
    if !in_domain {
        let (function, argument) = (name.to_string(), arg.to_string());
        return Err(EvalErrorKind::Domain { function, argument });
    }
    finite(y, || format!("{name}({arg})"))
}

/// `div`, `mod`, `rem` (Integer for Integers, else Real) and `atan2`.
fn two_numbers(name: &str, x: &Value, y: &Value) -> KindResult<Value> {
    let text = || format!("{name}({x}, {y})");
    match (number(name, x)?, number(name, y)?) {
        (a, b) if name == "atan2" => finite(a.real().atan2(b.real()), text),
        (_, Num::Int(0)) => Err(EvalErrorKind::DivisionByZero { operation: text() }),
        (_, Num::Real(0.0)) => Err(EvalErrorKind::DivisionByZero { operation: text() }),
        (Num::Int(a), Num::Int(b)) => {
            let r = match name {
                "div" => a.checked_div(b),
                "rem" => Some(a.wrapping_rem(b)),
                _ => Some(floor_mod(a, b)),
            };
            r.map(Value::Integer)
                .ok_or_else(|| EvalErrorKind::IntegerOverflow { operation: text() })
        }
        (a, b) => {
            let (a, b) = (a.real(), b.real());
            let r = match name {
                "div" => (a / b).trunc(),
                "rem" => a - (a / b).trunc() * b,
                _ => a - (a / b).floor() * b,
            };
            finite(r, text)
        }
    }
}

/// `mod` of Integers: `a - floor(a / b) * b`, with the sign of `b`.
fn floor_mod(a: i64, b: i64) -> i64 {
    let r = a.wrapping_rem(b);
    if r != 0 && ((r < 0) != (b < 0)) {
        r + b
    } else {
        r
    }
}

/// `min(a, b)`, `max(a, b)`, or of all elements of one array.
fn min_max(name: &str, args: Vec<Value>) -> KindResult<Value> {
    let is_min = name == "min";
    match args.len() {
        1 => {
            let [a] = exactly(name, args)?;
            fold(name, a)
        }
        2 => {
            let [a, b] = exactly(name, args)?;
            if !a.dims().is_empty() || !b.dims().is_empty() {
                let what = format!("the arguments of `{name}(a, b)`");
                let found = format!("{} and {}", a.type_text(), b.type_text());
                return Err(wrong_type(what, "two scalars", found));
            }
            extremum(is_min, a, b)
        }
        n => Err(arity(name, n, "1 or 2")),
    }
}

/// `sum/product/min/max(A)` over all elements of an array.
fn fold(name: &str, a: Value) -> KindResult<Value> {
    let Value::Array(a) = a else {
        return Err(wrong_type(
            format!("the argument of `{name}`"),
            "an array",
            a.type_text(),
        ));
    };
    let mut acc = None;
    for e in a.into_elements() {
        acc = Some(reduce(name, acc, e)?);
    }
    acc.map_or_else(|| empty_reduction(name), Ok)
}

/// `semiLinear(x, k_pos, k_neg)`: `k_pos * x` for `x >= 0`, else `k_neg * x`.
fn semi_linear(x: &Value, k_pos: &Value, k_neg: &Value) -> KindResult<Value> {
    let (xv, p, n) = (
        number("semiLinear", x)?,
        number("semiLinear", k_pos)?,
        number("semiLinear", k_neg)?,
    );
    let slope = if xv.real() >= 0.0 { p } else { n };
    finite(slope.real() * xv.real(), || {
        format!("semiLinear({x}, {k_pos}, {k_neg})")
    })
}
