//! Operators: checked Integer arithmetic, Real exceptions, relations, logic, strings, and
//! the array rules of specification section 10.6.

use super::*;

#[test]
fn integer_overflow_is_an_error_not_a_wrap() {
    let overflow = |text: &str, operation: &str| {
        assert_eq!(
            err(text),
            EvalErrorKind::IntegerOverflow {
                operation: operation.into()
            },
            "{text}"
        );
    };
    overflow("9223372036854775807 + 1", "9223372036854775807 + 1");
    overflow("-9223372036854775807 - 2", "-9223372036854775807 - 2");
    overflow("4000000000 * 3000000000", "4000000000 * 3000000000");
    overflow("-(-9223372036854775807 - 1)", "-(-9223372036854775808)");
    assert_eq!(val("-9223372036854775807 - 1"), int(i64::MIN));
    assert_eq!(
        err("9223372036854775808"),
        EvalErrorKind::BadLiteral {
            text: "9223372036854775808".into()
        }
    );
}

#[test]
fn real_exceptions_are_errors() {
    let division = |operation: &str| EvalErrorKind::DivisionByZero {
        operation: operation.into(),
    };
    assert_eq!(err("1 / 0"), division("1 / 0"));
    assert_eq!(err("1.0 / 0.0"), division("1.0 / 0.0"));
    assert_eq!(err("0 ^ (-1)"), division("0 ^ -1"));
    assert_eq!(
        err("(-8) ^ 0.5"),
        EvalErrorKind::Domain {
            function: "^".into(),
            argument: "-8 ^ 0.5".into()
        }
    );
    assert_eq!(
        err("1e308 * 10"),
        EvalErrorKind::RealOverflow {
            operation: "1e308 * 10".into()
        }
    );
    assert_eq!(val("(-2) ^ 3"), real(-8.0));
    assert_eq!(val("0 ^ 0"), real(1.0));
    assert_eq!(val("4 ^ 0.5"), real(2.0));
    assert!(matches!(err("1e999"), EvalErrorKind::BadLiteral { .. }));
}

#[test]
fn type_mismatches_name_both_types() {
    assert_eq!(
        err("true + 1"),
        EvalErrorKind::BinaryTypes {
            op: "+".into(),
            lhs: "Boolean".into(),
            rhs: "Integer".into()
        }
    );
    assert_eq!(
        err("-true"),
        EvalErrorKind::UnaryType {
            op: "-".into(),
            operand: "Boolean".into()
        }
    );
    assert!(matches!(err("not 1"), EvalErrorKind::UnaryType { .. }));
    assert!(matches!(
        err("1 and true"),
        EvalErrorKind::BinaryTypes { .. }
    ));
    assert!(matches!(
        err("\"a\" * 2"),
        EvalErrorKind::BinaryTypes { .. }
    ));
    assert!(matches!(err("E.a < 1"), EvalErrorKind::BinaryTypes { .. }));
    assert!(matches!(
        err("if 1 then 2 else 3"),
        EvalErrorKind::WrongType { .. }
    ));
}

#[test]
fn relations_on_numbers_booleans_strings_and_enumerations() {
    let t = Value::Boolean(true);
    let f = Value::Boolean(false);
    assert_eq!(val("1 == 1.0"), t);
    assert_eq!(val("2 <> 2"), f);
    assert_eq!(val("2.5 >= 2"), t);
    assert_eq!(val("3 <= 2"), f);
    assert_eq!(val("false < true"), t);
    assert_eq!(val("\"abc\" < \"abd\""), t);
    assert_eq!(val("\"b\" > \"abc\""), t);
    assert_eq!(val("\"ab\" == \"ab\""), t);
    assert_eq!(val("E.a < E.c"), t);
    assert_eq!(val("E.b == E.b"), t);
    assert_eq!(val("E.c <= E.b"), f);
    assert_eq!(
        err("{1, 2} < {3, 4}"),
        EvalErrorKind::BinaryTypes {
            op: "<".into(),
            lhs: "Integer[2]".into(),
            rhs: "Integer[2]".into()
        }
    );
}

#[test]
fn strings_concatenate() {
    assert_eq!(
        val("\"flow \" + \"rate\""),
        Value::String("flow rate".into())
    );
    let pair = Value::Array(
        Array::vector(vec![Value::String("ax".into()), Value::String("by".into())]).unwrap(),
    );
    assert_eq!(val("{\"a\", \"b\"} + {\"x\", \"y\"}"), pair);
}

#[test]
fn addition_needs_equal_sizes_and_dotted_forms_broadcast() {
    assert_eq!(val("{1, 2} + {3, 4}"), ints(&[4, 6]));
    assert_eq!(val("{1, 2} - {3, 5.5}"), reals(&[-2.0, -3.5]));
    assert_eq!(
        err("{1, 2} + {1, 2, 3}"),
        EvalErrorKind::ShapeMismatch {
            op: "+".into(),
            lhs: vec![2],
            rhs: vec![3]
        }
    );
    assert_eq!(
        err("1 + {1, 2}"),
        EvalErrorKind::ShapeMismatch {
            op: "+".into(),
            lhs: vec![],
            rhs: vec![2]
        }
    );
    assert_eq!(val("1 .+ {1, 2}"), ints(&[2, 3]));
    assert_eq!(val("{5, 7} .- 1"), ints(&[4, 6]));
    assert_eq!(val("{1, 2} .* {3, 4}"), ints(&[3, 8]));
    assert_eq!(val("{2, 3} .^ 2"), reals(&[4.0, 9.0]));
    assert_eq!(val("2 ./ {1, 4}"), reals(&[2.0, 0.5]));
    assert_eq!(val("-{1, -2}"), ints(&[-1, 2]));
    assert_eq!(
        val("[1, 2; 3, 4] + [10, 20; 30, 40]"),
        matrix(2, &[11, 22, 33, 44])
    );
}

#[test]
fn multiplication_scales_and_forms_products() {
    assert_eq!(val("2 * {1, 2}"), ints(&[2, 4]));
    assert_eq!(val("{1, 2} * 2.0"), reals(&[2.0, 4.0]));
    assert_eq!(val("{1, 2, 3} * {4, 5, 6}"), int(32));
    assert_eq!(val("[1, 2; 3, 4] * {1, 1}"), ints(&[3, 7]));
    assert_eq!(val("{1, 1} * [1, 2; 3, 4]"), ints(&[4, 6]));
    assert_eq!(
        val("[1, 2; 3, 4] * [5, 6; 7, 8]"),
        matrix(2, &[19, 22, 43, 50])
    );
    assert_eq!(val("[1, 2, 3] * [1; 2; 3]"), matrix(1, &[14]));
    assert_eq!(
        err("{1, 2} * {1, 2, 3}"),
        EvalErrorKind::ShapeMismatch {
            op: "*".into(),
            lhs: vec![2],
            rhs: vec![3]
        }
    );
    assert_eq!(val("zeros(2, 0) * zeros(0, 2)"), real_matrix(2, &[0.0; 4]));
}

#[test]
fn division_is_by_scalars_only() {
    assert_eq!(val("{2, 4} / 2"), reals(&[1.0, 2.0]));
    assert_eq!(
        err("2 / {1, 2}"),
        EvalErrorKind::ShapeMismatch {
            op: "/".into(),
            lhs: vec![],
            rhs: vec![2]
        }
    );
    assert!(matches!(
        err("{1, 2} / {1, 2}"),
        EvalErrorKind::ShapeMismatch { .. }
    ));
    assert!(matches!(
        err("{1, 2} / 0"),
        EvalErrorKind::DivisionByZero { .. }
    ));
}

#[test]
fn powers_of_square_matrices() {
    assert_eq!(val("[1, 1; 0, 1] ^ 3"), matrix(2, &[1, 3, 0, 1]));
    assert_eq!(val("[2, 0; 0, 3] ^ 1"), matrix(2, &[2, 0, 0, 3]));
    assert_eq!(val("[1.5, 2; 3, 4] ^ 0"), matrix(2, &[1, 0, 0, 1]));
    assert!(matches!(
        err("[1, 2] ^ 2"),
        EvalErrorKind::ShapeMismatch { .. }
    ));
    assert!(matches!(
        err("[1, 2; 3, 4] ^ 0.5"),
        EvalErrorKind::ShapeMismatch { .. }
    ));
    assert!(matches!(
        err("[1, 2; 3, 4] ^ (-1)"),
        EvalErrorKind::Domain { .. }
    ));
    assert!(matches!(
        err("{1, 2} ^ 2"),
        EvalErrorKind::ShapeMismatch { .. }
    ));
}

#[test]
fn logic_is_element_wise_on_arrays() {
    let bools = |v: &[bool]| {
        Value::Array(Array::vector(v.iter().map(|b| Value::Boolean(*b)).collect()).unwrap())
    };
    assert_eq!(val("not {true, false}"), bools(&[false, true]));
    assert_eq!(val("{true, false} and {true, true}"), bools(&[true, false]));
    assert_eq!(
        val("{true, false} or {false, false}"),
        bools(&[true, false])
    );
    assert!(matches!(
        err("{true} and true"),
        EvalErrorKind::ShapeMismatch { .. }
    ));
}
