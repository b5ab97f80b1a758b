//! Unit tests of the evaluator: expressions parsed with `parse_expression` and evaluated
//! against a small environment of constants. Expected values are worked out by hand (or by
//! an independent formula), not taken from the evaluator.

mod arrays;
mod builtins;
mod errors;
mod ops;

use super::*;
use crate::syntax::ast::{ClassDef, ComponentRef, Name, StoredDefinition};
use crate::syntax::{parse, parse_expression, printer::print_component_ref};

/// Constants by name, an enumeration type `E = enumeration(a, b, c)`, and a variable
/// `state` of 4 elements that is not constant.
struct TestEnv {
    values: Vec<(&'static str, Value)>,
    types: StoredDefinition,
}

impl Env for TestEnv {
    fn variable(&self, _: ScopeId, name: &ComponentRef) -> Result<Option<Value>, EvalError> {
        let text = print_component_ref(name);
        if text == "state" {
            let kind = EvalErrorKind::NotConstant { what: text };
            return Err(EvalError::new(kind, Default::default()));
        }
        if let Some(literal) = text.strip_prefix("E.") {
            let index = ["a", "b", "c"].iter().position(|l| *l == literal);
            return Ok(index.map(|i| enum_value(i as u32 + 1)));
        }
        Ok(self
            .values
            .iter()
            .find(|(n, _)| *n == text)
            .map(|(_, v)| v.clone()))
    }

    fn function(&self, _: ScopeId, _: &ComponentRef) -> Option<(&ClassDef, ScopeId)> {
        None
    }

    fn dims(&self, _: ScopeId, name: &ComponentRef) -> Option<Vec<usize>> {
        (print_component_ref(name) == "state").then(|| vec![4])
    }

    fn class(&self, _: ScopeId, name: &Name) -> Option<(&ClassDef, ScopeId)> {
        let package = &self.types.classes[0].class;
        let wanted = name.parts.last()?.name.as_str();
        let composition = package.composition()?;
        composition.elements.iter().find_map(|e| match &e.kind {
            crate::syntax::ast::ElementKind::Class { class, .. } if class.name.name == wanted => {
                Some((&**class, ScopeId(0)))
            }
            _ => None,
        })
    }
}

fn test_env() -> TestEnv {
    let types = parse("package T type E = enumeration(a, b, c); end T;", 0).expect("parses");
    let record = |x: f64, y: Vec<i64>| Value::Record {
        type_name: "R".into(),
        fields: vec![("x".into(), real(x)), ("y".into(), ints(&y))],
    };
    let values = vec![
        ("n", int(3)),
        ("x", reals(&[1.0, 2.0, 3.0])),
        ("v", ints(&[3, 1, 2])),
        ("M", matrix(2, &[1, 2, 3, 4])),
        ("b", Value::Boolean(true)),
        ("r", record(1.0, vec![1, 2])),
        (
            "rs",
            Value::Array(Array::vector(vec![record(1.0, vec![1]), record(3.0, vec![2])]).unwrap()),
        ),
    ];
    TestEnv { values, types }
}

pub(super) fn ev(text: &str) -> Result<Value, EvalError> {
    let e = parse_expression(text, 0).unwrap_or_else(|e| panic!("{text} does not parse: {e:?}"));
    eval(&e, ScopeId(0), &test_env())
}

/// The value of `text`, which must evaluate.
pub(super) fn val(text: &str) -> Value {
    ev(text).unwrap_or_else(|e| panic!("{text}: {e:?}"))
}

/// The error kind of `text`, which must fail.
pub(super) fn err(text: &str) -> EvalErrorKind {
    match ev(text) {
        Ok(v) => panic!("{text} gave {v}, expected an error"),
        Err(e) => e.kind,
    }
}

pub(super) fn int(i: i64) -> Value {
    Value::Integer(i)
}

pub(super) fn real(x: f64) -> Value {
    Value::Real(x)
}

pub(super) fn ints(v: &[i64]) -> Value {
    Value::Array(Array::vector(v.iter().map(|i| int(*i)).collect()).unwrap())
}

pub(super) fn reals(v: &[f64]) -> Value {
    Value::Array(Array::vector(v.iter().map(|x| real(*x)).collect()).unwrap())
}

pub(super) fn matrix(rows: usize, v: &[i64]) -> Value {
    let cols = v.len() / rows;
    Value::Array(Array::new(vec![rows, cols], v.iter().map(|i| int(*i)).collect()).unwrap())
}

pub(super) fn real_matrix(rows: usize, v: &[f64]) -> Value {
    let cols = v.len() / rows;
    Value::Array(Array::new(vec![rows, cols], v.iter().map(|x| real(*x)).collect()).unwrap())
}

pub(super) fn enum_value(index: u32) -> Value {
    Value::Enum {
        type_name: "E".into(),
        index,
        literal: ["a", "b", "c"][index as usize - 1].into(),
    }
}

/// Asserts that `text` is a Real within 1e-12 relative of `expected`.
pub(super) fn close(text: &str, expected: f64) {
    match val(text) {
        Value::Real(x) => assert!(
            (x - expected).abs() <= 1e-12 * expected.abs().max(1e-300),
            "{text} = {x}, expected {expected}"
        ),
        other => panic!("{text} = {other}, expected a Real"),
    }
}

#[test]
fn literals() {
    assert_eq!(val("42"), int(42));
    assert_eq!(val("1.5e-3"), real(0.0015));
    assert_eq!(val(".5"), real(0.5));
    assert_eq!(val("2."), real(2.0));
    assert_eq!(val("1E2"), real(100.0));
    assert_eq!(val("true"), Value::Boolean(true));
    assert_eq!(val(r#""a\"b\n""#), Value::String("a\"b\n".into()));
}

#[test]
fn precedence_follows_the_specification() {
    assert_eq!(val("1 + 2 * 3"), int(7));
    assert_eq!(val("(1 + 2) * 3"), int(9));
    assert_eq!(val("10 - 4 - 3"), int(3));
    assert_eq!(val("12 / 4 / 3"), real(1.0));
    assert_eq!(val("2 * 3 ^ 2"), real(18.0));
    assert_eq!(val("-2 ^ 2"), real(-4.0));
    assert_eq!(val("-3 + 5"), int(2));
    assert_eq!(val("not true or true"), Value::Boolean(true));
    assert_eq!(val("not true and false"), Value::Boolean(false));
    assert_eq!(val("1 < 2 and 2 < 1 or 3 == 3"), Value::Boolean(true));
    assert_eq!(val("1 + 2 < 4"), Value::Boolean(true));
    assert_eq!(val("({1, 2, 3})[2] + 1"), int(3));
}

#[test]
fn integer_arithmetic_stays_integer_except_division_and_power() {
    assert_eq!(val("7 * 2 - 3"), int(11));
    assert_eq!(val("5 / 2"), real(2.5));
    assert_eq!(val("4 / 2"), real(2.0));
    assert_eq!(val("2 ^ 10"), real(1024.0));
    assert_eq!(val("1 + 0.5"), real(1.5));
    assert_eq!(
        val("3000000000 * 3000000000"),
        int(9_000_000_000_000_000_000)
    );
}

#[test]
fn if_expressions_evaluate_only_the_taken_branch() {
    assert_eq!(val("if n > 2 then 1 else 2"), int(1));
    assert_eq!(val("if false then 1 elseif n == 3 then 2 else 3"), int(2));
    assert_eq!(val("if true then 1 else 1 / 0"), int(1));
    assert_eq!(val("if false then unknownName else 5"), int(5));
    assert_eq!(val("false and 1 / 0 > 0"), Value::Boolean(false));
    assert_eq!(val("true or unknownName"), Value::Boolean(true));
}

#[test]
fn names_come_from_the_environment() {
    assert_eq!(val("n * 2"), int(6));
    assert_eq!(val("E.b"), enum_value(2));
    assert_eq!(val("r.x"), real(1.0));
    assert_eq!(val("r.y[2]"), int(2));
    assert_eq!(val("rs.x"), reals(&[1.0, 3.0]));
    assert_eq!(val("rs[2].x"), real(3.0));
    assert_eq!(val("rs.y"), matrix(2, &[1, 2]));
}
