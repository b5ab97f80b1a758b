//! Each built-in function: values, result types and domain errors.

use super::*;
use std::f64::consts::{E, FRAC_PI_2, FRAC_PI_4, PI};

#[test]
fn abs_and_sign() {
    assert_eq!(val("abs(-3)"), int(3));
    assert_eq!(val("abs(-2.5)"), real(2.5));
    assert_eq!(val("abs({-1, 2})"), ints(&[1, 2]));
    assert!(matches!(
        err("abs(-9223372036854775807 - 1)"),
        EvalErrorKind::IntegerOverflow { .. }
    ));
    assert_eq!(val("sign(-2.5)"), int(-1));
    assert_eq!(val("sign(0)"), int(0));
    assert_eq!(val("sign(3)"), int(1));
}

#[test]
fn sqrt_exp_log_and_their_domains() {
    assert_eq!(val("sqrt(16)"), real(4.0));
    assert_eq!(val("sqrt({4, 9})"), reals(&[2.0, 3.0]));
    let domain = |function: &str, argument: &str| EvalErrorKind::Domain {
        function: function.into(),
        argument: argument.into(),
    };
    assert_eq!(err("sqrt(-1)"), domain("sqrt", "-1"));
    assert_eq!(err("sqrt(-0.5)"), domain("sqrt", "-0.5"));
    assert_eq!(err("log(0)"), domain("log", "0"));
    assert_eq!(err("log10(-2.0)"), domain("log10", "-2.0"));
    assert_eq!(err("asin(2)"), domain("asin", "2"));
    assert_eq!(err("acos(-1.5)"), domain("acos", "-1.5"));
    assert_eq!(val("exp(0)"), real(1.0));
    close("exp(1)", E);
    close("log(exp(2))", 2.0);
    close("log10(1000)", 3.0);
    assert_eq!(
        err("exp(1000)"),
        EvalErrorKind::RealOverflow {
            operation: "exp(1000)".into()
        }
    );
    assert!(matches!(err("sqrt(true)"), EvalErrorKind::WrongType { .. }));
    assert!(matches!(
        err("sqrt(1, 2)"),
        EvalErrorKind::ArgumentCount { given: 2, .. }
    ));
}

#[test]
fn trigonometric_and_hyperbolic_functions() {
    assert_eq!(val("sin(0)"), real(0.0));
    assert_eq!(val("cos(0)"), real(1.0));
    assert_eq!(val("tan(0)"), real(0.0));
    close("asin(1)", FRAC_PI_2);
    assert_eq!(val("acos(1)"), real(0.0));
    close("atan(1)", FRAC_PI_4);
    close("atan2(1, 1)", FRAC_PI_4);
    close("atan2(0, -1)", PI);
    close("sin(0.5) ^ 2 + cos(0.5) ^ 2", 1.0);
    assert_eq!(val("sinh(0)"), real(0.0));
    assert_eq!(val("cosh(0)"), real(1.0));
    assert_eq!(val("tanh(0)"), real(0.0));
    close("cosh(1) - sinh(1)", 1.0 / E);
}

#[test]
fn div_mod_rem_follow_their_definitions() {
    assert_eq!(val("div(7, 2)"), int(3));
    assert_eq!(val("div(-7, 2)"), int(-3));
    assert_eq!(val("div(7.5, 2)"), real(3.0));
    assert_eq!(val("mod(7, 3)"), int(1));
    assert_eq!(val("mod(-7, 3)"), int(2));
    assert_eq!(val("mod(7, -3)"), int(-2));
    assert_eq!(val("mod(5.5, 2)"), real(1.5));
    assert_eq!(val("mod(-1.5, 1)"), real(0.5));
    assert_eq!(val("rem(7, 3)"), int(1));
    assert_eq!(val("rem(-7, 3)"), int(-1));
    assert_eq!(val("rem(-7.5, 2)"), real(-1.5));
    let zero = |operation: &str| EvalErrorKind::DivisionByZero {
        operation: operation.into(),
    };
    assert_eq!(err("div(1, 0)"), zero("div(1, 0)"));
    assert_eq!(err("mod(1, 0.0)"), zero("mod(1, 0.0)"));
    assert_eq!(err("rem(2.5, 0)"), zero("rem(2.5, 0)"));
    assert!(matches!(
        err("div(-9223372036854775807 - 1, -1)"),
        EvalErrorKind::IntegerOverflow { .. }
    ));
    assert_eq!(val("mod(-9223372036854775807 - 1, -1)"), int(0));
}

#[test]
fn rounding_functions() {
    assert_eq!(val("ceil(1.2)"), real(2.0));
    assert_eq!(val("ceil(-1.2)"), real(-1.0));
    assert_eq!(val("floor(-1.2)"), real(-2.0));
    assert_eq!(val("floor(3)"), real(3.0));
    assert_eq!(val("integer(-1.5)"), int(-2));
    assert_eq!(val("integer(2.9)"), int(2));
    assert!(matches!(
        err("integer(1e30)"),
        EvalErrorKind::IntegerOverflow { .. }
    ));
}

#[test]
fn min_max_of_two_scalars_or_one_array() {
    assert_eq!(val("min(1, 2.5)"), real(1.0));
    assert_eq!(val("max(3, 7)"), int(7));
    assert_eq!(val("min({4, 2, 8})"), int(2));
    assert_eq!(val("max([1, 5; 3, 2])"), int(5));
    assert_eq!(val("min(E.b, E.a)"), enum_value(1));
    assert_eq!(val("max(true, false)"), Value::Boolean(true));
    assert!(matches!(
        err("min({1, 2}, 3)"),
        EvalErrorKind::WrongType { .. }
    ));
    assert!(matches!(
        err("max(1, 2, 3)"),
        EvalErrorKind::ArgumentCount { given: 3, .. }
    ));
    assert_eq!(
        err("min(zeros(0))"),
        EvalErrorKind::EmptyReduction {
            function: "min".into()
        }
    );
    assert!(matches!(
        err("max(\"a\", \"b\")"),
        EvalErrorKind::WrongType { .. } | EvalErrorKind::BinaryTypes { .. }
    ));
}

#[test]
fn sum_product_size_ndims() {
    assert_eq!(val("sum({1, 2, 3})"), int(6));
    assert_eq!(val("sum([1, 2; 3, 4.5])"), real(10.5));
    assert_eq!(val("product({2, 3, 4})"), int(24));
    assert!(matches!(err("sum(5)"), EvalErrorKind::WrongType { .. }));
    assert_eq!(val("size(M)"), ints(&[2, 2]));
    assert_eq!(val("size(x, 1)"), int(3));
    assert_eq!(
        val("size(5)"),
        Value::Array(Array::new(vec![0], vec![]).unwrap())
    );
    assert_eq!(
        err("size(M, 3)"),
        EvalErrorKind::BadDimension {
            function: "size".into(),
            dim: 3,
            ndims: 2
        }
    );
    assert_eq!(val("ndims(M)"), int(2));
    assert_eq!(val("ndims(5)"), int(0));
    // Sizes of a variable without a value come from the environment.
    assert_eq!(val("size(state, 1)"), int(4));
    assert_eq!(val("size(state)"), ints(&[4]));
    assert_eq!(val("ndims(state)"), int(1));
    assert_eq!(
        err("size(state + 1, 1)"),
        EvalErrorKind::NotConstant {
            what: "state".into()
        }
    );
    assert!(matches!(
        err("size(M, 1, 2)"),
        EvalErrorKind::ArgumentCount { given: 3, .. }
    ));
    assert!(matches!(
        err("ndims()"),
        EvalErrorKind::ArgumentCount { given: 0, .. }
    ));
}

#[test]
fn fill_zeros_ones_identity_diagonal_linspace() {
    assert_eq!(val("fill(7, 2, 3)"), matrix(2, &[7; 6]));
    assert_eq!(val("fill({1, 2}, 2)"), matrix(2, &[1, 2, 1, 2]));
    assert_eq!(
        val("fill(0.0, 0, 3)"),
        Value::Array(Array::new(vec![0, 3], vec![]).unwrap())
    );
    assert_eq!(
        err("fill(1, -1)"),
        EvalErrorKind::BadSize {
            function: "fill".into(),
            value: -1
        }
    );
    assert_eq!(
        err("fill(0, 1000000000)"),
        EvalErrorKind::ArrayTooLarge {
            size: 1_000_000_000,
            limit: MAX_ARRAY_ELEMENTS
        }
    );
    assert_eq!(
        err("fill(1)"),
        EvalErrorKind::ArgumentCount {
            function: "fill".into(),
            given: 1,
            expected: "at least 2".into()
        }
    );
    assert_eq!(val("zeros(2)"), ints(&[0, 0]));
    assert_eq!(val("ones(2, 2)"), matrix(2, &[1, 1, 1, 1]));
    assert!(matches!(
        err("zeros()"),
        EvalErrorKind::ArgumentCount { given: 0, .. }
    ));
    assert_eq!(val("identity(3)"), matrix(3, &[1, 0, 0, 0, 1, 0, 0, 0, 1]));
    assert_eq!(val("diagonal({1, 2})"), matrix(2, &[1, 0, 0, 2]));
    assert_eq!(
        val("diagonal({1.5, 2})"),
        real_matrix(2, &[1.5, 0.0, 0.0, 2.0])
    );
    assert_eq!(
        val("linspace(0, 1, 5)"),
        reals(&[0.0, 0.25, 0.5, 0.75, 1.0])
    );
    assert_eq!(val("linspace(2, -2, 3)"), reals(&[2.0, 0.0, -2.0]));
    assert!(matches!(
        err("linspace(1, 2, 1)"),
        EvalErrorKind::Domain { .. }
    ));
    assert!(matches!(
        err("identity(100000)"),
        EvalErrorKind::ArrayTooLarge { .. }
    ));
}

#[test]
fn cat_and_transpose() {
    assert_eq!(val("cat(1, {1, 2}, {3})"), ints(&[1, 2, 3]));
    assert_eq!(val("cat(2, [1; 2], [3; 4])"), matrix(2, &[1, 3, 2, 4]));
    assert_eq!(
        val("cat(1, [1, 2], [3, 4.0])"),
        real_matrix(2, &[1.0, 2.0, 3.0, 4.0])
    );
    assert_eq!(
        err("cat(3, {1}, {2})"),
        EvalErrorKind::BadDimension {
            function: "cat".into(),
            dim: 3,
            ndims: 1
        }
    );
    assert_eq!(
        err("cat(1, {1, 2}, [3, 4])"),
        EvalErrorKind::ShapeMismatch {
            op: "cat".into(),
            lhs: vec![2],
            rhs: vec![1, 2]
        }
    );
    assert_eq!(
        val("transpose([1, 2, 3; 4, 5, 6])"),
        matrix(3, &[1, 4, 2, 5, 3, 6])
    );
    assert!(matches!(
        err("transpose({1, 2})"),
        EvalErrorKind::WrongType { .. }
    ));
    assert_eq!(val("symmetric([1, 2; 3, 4])"), matrix(2, &[1, 2, 2, 4]));
}

#[test]
fn vector_algebra() {
    assert_eq!(
        val("outerProduct({1, 2}, {3, 4, 5})"),
        real_matrix(2, &[3.0, 4.0, 5.0, 6.0, 8.0, 10.0])
    );
    assert_eq!(val("cross({1, 0, 0}, {0, 1, 0})"), reals(&[0.0, 0.0, 1.0]));
    // cross({1, 2, 3}, {4, 5, 6}) = {2*6 - 3*5, 3*4 - 1*6, 1*5 - 2*4}
    assert_eq!(
        val("cross({1, 2, 3}, {4, 5, 6})"),
        reals(&[-3.0, 6.0, -3.0])
    );
    assert_eq!(
        val("skew({1, 2, 3}) * {4, 5, 6}"),
        reals(&[-3.0, 6.0, -3.0])
    );
    assert_eq!(
        val("skew({1, 2, 3})"),
        real_matrix(3, &[0.0, -3.0, 2.0, 3.0, 0.0, -1.0, -2.0, 1.0, 0.0])
    );
    assert!(matches!(
        err("cross({1, 2}, {3, 4})"),
        EvalErrorKind::WrongType { .. }
    ));
}

#[test]
fn dimension_conversions() {
    assert_eq!(val("scalar({{5}})"), int(5));
    assert!(matches!(
        err("scalar({1, 2})"),
        EvalErrorKind::WrongType { .. }
    ));
    assert_eq!(val("vector([1; 2; 3])"), ints(&[1, 2, 3]));
    assert_eq!(val("vector(4)"), ints(&[4]));
    assert!(matches!(
        err("vector([1, 2; 3, 4])"),
        EvalErrorKind::WrongType { .. }
    ));
    assert_eq!(val("matrix({1, 2})"), matrix(2, &[1, 2]));
    assert_eq!(val("matrix(3)"), matrix(1, &[3]));
    assert_eq!(val("matrix(fill(1, 2, 2, 1))"), matrix(2, &[1, 1, 1, 1]));
}

#[test]
fn string_conversion() {
    let s = |t: &str| Value::String(t.into());
    assert_eq!(val("String(1.0)"), s("1"));
    assert_eq!(val("String(0.1)"), s("0.1"));
    assert_eq!(val("String(2 / 3)"), s("0.666667"));
    assert_eq!(val("String(123456789.0)"), s("1.23457e+08"));
    assert_eq!(val("String(3.14159, significantDigits = 3)"), s("3.14"));
    assert_eq!(val("String(42)"), s("42"));
    assert_eq!(
        val("String(42, minimumLength = 5, leftJustified = false)"),
        s("   42")
    );
    assert_eq!(val("String(42, 4)"), s("42  "));
    assert_eq!(val("String(true)"), s("true"));
    assert_eq!(val("String(E.b)"), s("b"));
    assert_eq!(val("String(1.5, format = \"8.3f\")"), s("   1.500"));
    assert_eq!(val("String(7, format = \"04d\")"), s("0007"));
    assert!(matches!(
        err("String(\"a\")"),
        EvalErrorKind::WrongType { .. }
    ));
    assert!(matches!(
        err("String(1, foo = 2)"),
        EvalErrorKind::UnknownArgument { .. }
    ));
    assert!(matches!(
        err("String(true, format = \"d\")"),
        EvalErrorKind::UnknownArgument { .. }
    ));
}

#[test]
fn conversions_and_event_operators() {
    assert_eq!(val("Integer(E.c)"), int(3));
    assert!(matches!(err("Integer(2)"), EvalErrorKind::WrongType { .. }));
    assert_eq!(val("noEvent(x[1])"), real(1.0));
    assert_eq!(val("smooth(1, 2.5)"), real(2.5));
    assert_eq!(val("homotopy(actual = 1.5, simplified = 0)"), real(1.5));
    assert_eq!(val("homotopy(2, 3)"), int(2));
    // The simplified model is not evaluated: `state` has no value at compile time.
    assert_eq!(val("homotopy(actual = 1, simplified = state)"), int(1));
    assert_eq!(val("semiLinear(2, 3, 5)"), real(6.0));
    assert_eq!(val("semiLinear(-2, 3, 5)"), real(-10.0));
}

#[test]
fn dynamic_operators_are_not_constant() {
    let not_constant = |what: &str| EvalErrorKind::NotConstant { what: what.into() };
    assert_eq!(err("der(n)"), not_constant("der"));
    assert_eq!(err("pre(n)"), not_constant("pre"));
    assert_eq!(err("edge(b)"), not_constant("edge"));
    assert_eq!(err("change(b)"), not_constant("change"));
    assert_eq!(err("sample(0, 1)"), not_constant("sample"));
    assert_eq!(err("delay(n, 1)"), not_constant("delay"));
    assert_eq!(err("initial()"), not_constant("initial()"));
    assert_eq!(err("terminal()"), not_constant("terminal"));
    assert_eq!(err("2 * time"), not_constant("time"));
    assert_eq!(err("1 + state"), not_constant("state"));
}
