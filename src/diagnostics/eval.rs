//! Words for evaluation errors.
//!
//! Reads an [`EvalError`] (plain data from `eval`); produces a codespan diagnostic located
//! at the expression or statement at fault, with a secondary label for each function call
//! the error happened in, and a note on what to do where there is one.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use crate::eval::{EvalError, EvalErrorKind, NotAssignableReason, dims_text};
use crate::syntax::ast::FileId;

pub fn eval_diagnostic(e: &EvalError) -> Diagnostic<FileId> {
    let (message, label, notes) = words(&e.kind);
    let mut labels = vec![Label::primary(e.span.file, e.span.range()).with_message(label)];
    for call in &e.calls {
        labels.push(
            Label::secondary(call.span.file, call.span.range())
                .with_message(format!("in this call of `{}`", call.function)),
        );
    }
    Diagnostic::error()
        .with_code(e.code())
        .with_message(message)
        .with_labels(labels)
        .with_notes(notes)
}

/// The message, the label at the primary span and the notes.
fn words(kind: &EvalErrorKind) -> (String, String, Vec<String>) {
    use EvalErrorKind::*;
    let none = Vec::new;
    match kind {
        UnknownName { name } => (format!("unknown name `{name}`"), "not found".into(), none()),
        UnknownFunction { name } => (
            format!("unknown function `{name}`"),
            "no built-in or function of this name".into(),
            none(),
        ),
        NotConstant { what } => (
            format!("`{what}` has no value at compile time"),
            "not a constant".into(),
            vec![
                "only literals, constants, parameters and functions of them can be evaluated here"
                    .into(),
            ],
        ),
        BinaryTypes { op, lhs, rhs } => (
            format!("`{op}` cannot be applied to {lhs} and {rhs}"),
            format!("{lhs} {op} {rhs}"),
            none(),
        ),
        UnaryType { op, operand } => (
            format!("`{op}` cannot be applied to {operand}"),
            format!("{op} {operand}"),
            none(),
        ),
        WrongType {
            what,
            expected,
            found,
        } => (
            format!("{what} must be {expected}, found {found}"),
            format!("this is {found}"),
            none(),
        ),
        MixedTypes { first, other } => (
            format!("the elements of an array must have one type, found {first} and {other}"),
            "elements of different types".into(),
            none(),
        ),
        ShapeMismatch { op, lhs, rhs } => shape_mismatch(op, lhs, rhs),
        IndexOutOfRange { index, size, dim } => (
            format!("subscript {index} is out of range: dimension {dim} has size {size}"),
            format!("valid subscripts are 1 to {size}"),
            none(),
        ),
        TooManySubscripts { given, ndims } => (
            format!("{given} subscripts for a value of {ndims} dimensions"),
            "too many subscripts".into(),
            none(),
        ),
        EndOutsideSubscript => (
            "`end` outside array subscripts".into(),
            "`end` stands for a size only inside `[...]`".into(),
            none(),
        ),
        DivisionByZero { operation } => (
            format!("division by zero in `{operation}`"),
            "the divisor is zero".into(),
            none(),
        ),
        Domain { function, argument } => domain(function, argument),
        IntegerOverflow { operation } => (
            format!("Integer overflow in `{operation}`"),
            "the result does not fit in 64 bits".into(),
            vec!["write one operand as a Real (e.g. `2.0`) to compute in floating point".into()],
        ),
        RealOverflow { operation } => (
            format!("`{operation}` is too large for a Real"),
            "the result is not finite".into(),
            none(),
        ),
        BadLiteral { text } => (
            format!("the number `{text}` is too large"),
            "out of range".into(),
            vec!["Integers are 64-bit; Reals go up to about 1.8e308".into()],
        ),
        ZeroStep => (
            "the step of a range is zero".into(),
            "a range needs a step other than 0".into(),
            none(),
        ),
        _ => words_of_calls(kind),
    }
}

/// Words for errors of calls, limits and functions.
fn words_of_calls(kind: &EvalErrorKind) -> (String, String, Vec<String>) {
    use EvalErrorKind::*;
    let none = Vec::new;
    match kind {
        ArgumentCount {
            function,
            given,
            expected,
        } => (
            format!("`{function}` takes {expected} arguments, {given} given"),
            "wrong number of arguments".into(),
            none(),
        ),
        UnknownArgument { function, name } => (
            format!("`{function}` has no input `{name}`"),
            "unknown argument name".into(),
            none(),
        ),
        DuplicateArgument { function, name } => (
            format!("the input `{name}` of `{function}` is given twice"),
            "given twice".into(),
            none(),
        ),
        MissingArgument { function, name } => (
            format!("the call of `{function}` gives no value for the input `{name}`"),
            format!("`{name}` is missing"),
            vec![format!(
                "`{name}` has no default value, so the call must give one"
            )],
        ),
        BadSize { function, value } => (
            format!("`{function}` cannot make a size of {value}"),
            "sizes are 0 or more".into(),
            none(),
        ),
        BadDimension {
            function,
            dim,
            ndims,
        } => (
            format!("`{function}` refers to dimension {dim} of a value with {ndims} dimensions"),
            "no such dimension".into(),
            none(),
        ),
        ArrayTooLarge { size, limit } => (
            format!("an array of {size} elements is larger than the limit of {limit}"),
            "too large to evaluate".into(),
            none(),
        ),
        StringTooLong { limit } => (
            format!("a string longer than {limit} bytes"),
            "too long".into(),
            none(),
        ),
        LoopLimit { function, limit } => loop_limit(function.as_deref(), *limit),
        RecursionTooDeep { function, depth } => (
            format!("calls of `{function}` nest deeper than {depth}"),
            "recursion too deep".into(),
            vec!["a recursive function needs a case that ends the recursion".into()],
        ),
        ExternalFunction { name } => (
            format!("`{name}` is an external function"),
            "hydrosim does not execute external code".into(),
            vec![
                "its value cannot be computed at compile time; give the parameter a value instead"
                    .into(),
            ],
        ),
        NotAFunction { name, kind } => (
            format!("`{name}` is a {kind}, not a function"),
            "called here".into(),
            none(),
        ),
        NoOutput { function } => (
            format!("`{function}` has no output, so it has no value in an expression"),
            "called here".into(),
            none(),
        ),
        OutputCount {
            function,
            targets,
            outputs,
        } => (
            format!("{targets} targets for `{function}`, which has {outputs} outputs"),
            "too many targets".into(),
            none(),
        ),
        AssertionFailed { message } => (
            format!("assertion failed: {message}"),
            "this assertion".into(),
            none(),
        ),
        _ => words_of_variables(kind),
    }
}

/// Words for errors about variables, records and the environment.
fn words_of_variables(kind: &EvalErrorKind) -> (String, String, Vec<String>) {
    use EvalErrorKind::*;
    let none = Vec::new;
    match kind {
        Unassigned { name } => (
            format!("`{name}` is used before it has a value"),
            "no value yet".into(),
            none(),
        ),
        OutputNotAssigned { function, name } => (
            format!("`{function}` returns without a value for its output `{name}`"),
            "never assigned".into(),
            vec![format!(
                "assign `{name}` in the algorithm, or give it a default in its declaration"
            )],
        ),
        NotAssignable { name, reason } => {
            let why = match reason {
                NotAssignableReason::Input => "an input of the function",
                NotAssignableReason::Iterator => "the variable of a `for` loop",
                NotAssignableReason::NotLocal => "not a variable of the function",
            };
            (
                format!("cannot assign to `{name}`: it is {why}"),
                "not assignable".into(),
                none(),
            )
        }
        DeclaredSize {
            name,
            declared,
            found,
        } => {
            let declared: Vec<String> = declared
                .iter()
                .map(|d| d.map_or(":".into(), |n| n.to_string()))
                .collect();
            let found = if found.is_empty() {
                "a scalar".into()
            } else {
                dims_text(found)
            };
            (
                format!(
                    "`{name}` is declared [{}], but its value is {found}",
                    declared.join(", ")
                ),
                "size does not match the declaration".into(),
                none(),
            )
        }
        NoSuchField { record, field } => (
            format!("{record} has no field `{field}`"),
            "no such field".into(),
            none(),
        ),
        EmptyReduction { function } => (
            format!("`{function}` of no elements has no value"),
            "nothing to reduce".into(),
            none(),
        ),
        Cycle { name } => (
            format!("the value of `{name}` depends on itself"),
            "cyclic definition".into(),
            none(),
        ),
        Unsupported { what } => (
            format!("hydrosim does not evaluate {what} yet"),
            "not supported".into(),
            none(),
        ),
        _ => (format!("{kind:?}"), String::new(), none()),
    }
}

fn shape_text(dims: &[usize]) -> String {
    if dims.is_empty() {
        "a scalar".into()
    } else {
        format!("size {}", dims_text(dims))
    }
}

fn shape_mismatch(op: &str, lhs: &[usize], rhs: &[usize]) -> (String, String, Vec<String>) {
    let message = match op {
        ":=" => format!("cannot assign {} to {}", shape_text(rhs), shape_text(lhs)),
        "cat" | "{...}" | "{... for ...}" | "." => {
            format!(
                "`{op}` needs parts of one size, found {} and {}",
                shape_text(lhs),
                shape_text(rhs)
            )
        }
        _ => format!(
            "`{op}` cannot combine {} and {}",
            shape_text(lhs),
            shape_text(rhs)
        ),
    };
    let scalar = lhs.is_empty() || rhs.is_empty();
    let note = match op {
        "+" | "-" if scalar => Some(format!("to apply `{op}` to every element, write `.{op}`")),
        "/" => Some("only division by a scalar is defined; divide element-wise with `./`".into()),
        "^" => Some("`^` raises a scalar, or a square matrix to an Integer power >= 0; use `.^` element-wise".into()),
        "*" => Some("`*` of arrays is the vector/matrix product; multiply element-wise with `.*`".into()),
        _ => None,
    };
    (
        message,
        "sizes do not fit".into(),
        note.into_iter().collect(),
    )
}

fn domain(function: &str, argument: &str) -> (String, String, Vec<String>) {
    let requirement = match function {
        "sqrt" => Some("`sqrt` needs an argument >= 0"),
        "log" | "log10" => Some("the logarithm needs an argument > 0"),
        "asin" | "acos" => Some("the argument must lie in -1..1"),
        "^" => Some("a negative base needs an Integer exponent"),
        "linspace" => Some("`linspace` needs n >= 2"),
        _ => None,
    };
    let message = match function {
        "^" | "String" | "linspace" => format!("`{function}` is not defined for {argument}"),
        _ => format!("`{function}({argument})` is not defined"),
    };
    (
        message,
        "outside the domain".into(),
        requirement.map(String::from).into_iter().collect(),
    )
}

fn loop_limit(function: Option<&str>, limit: usize) -> (String, String, Vec<String>) {
    let place = function.map_or(String::new(), |f| format!(" in `{f}`"));
    (
        format!("a loop{place} runs more than {limit} times"),
        "stopped here".into(),
        vec!["a `while` loop whose condition never becomes false runs for ever".into()],
    )
}
