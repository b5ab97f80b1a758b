//! Errors: where they point, their codes, and that odd inputs give errors, never panics.

use super::*;

/// The text an error's span covers in `source`.
fn at(source: &str) -> String {
    let e = ev(source).expect_err(source);
    source[e.span.range()].to_string()
}

#[test]
fn errors_point_at_the_expression_at_fault() {
    assert_eq!(at("1 + sqrt(-1)"), "sqrt(-1)");
    assert_eq!(at("x[1] + x[n + 1]"), "n + 1");
    assert_eq!(at("2 * (true + 1)"), "true + 1");
    assert_eq!(at("{1, 2} * unknown"), "unknown");
    assert_eq!(at("1 + state"), "state");
    assert_eq!(at("if 3 then 1 else 2"), "3");
}

#[test]
fn unknown_names_and_functions() {
    assert_eq!(
        err("y + 1"),
        EvalErrorKind::UnknownName { name: "y".into() }
    );
    assert_eq!(
        err("a.b.c"),
        EvalErrorKind::UnknownName {
            name: "a.b.c".into()
        }
    );
    assert_eq!(
        err("foo(1)"),
        EvalErrorKind::UnknownFunction { name: "foo".into() }
    );
    assert_eq!(
        err("r.z"),
        EvalErrorKind::NoSuchField {
            record: "R".into(),
            field: "z".into()
        }
    );
}

#[test]
fn codes_are_stable_and_distinct() {
    let kinds = [
        EvalErrorKind::UnknownName {
            name: String::new(),
        },
        EvalErrorKind::NotConstant {
            what: String::new(),
        },
        EvalErrorKind::ZeroStep,
        EvalErrorKind::Unsupported {
            what: String::new(),
        },
    ];
    let codes: Vec<&str> = kinds.iter().map(|k| k.code()).collect();
    assert_eq!(codes, ["E0301", "E0303", "E0317", "E0340"]);
}

#[test]
fn errors_stay_small() {
    // Results carrying an EvalError are returned everywhere; keep it below clippy's
    // `result_large_err` threshold.
    assert!(std::mem::size_of::<EvalError>() < 128);
}

/// Odd inputs: each must give a value or an error, and return promptly.
#[test]
fn odd_inputs_never_panic() {
    let inputs = [
        "x[end:1]",
        "(fill(1, 0))[1]",
        "zeros(0, 3) * zeros(3, 0)",
        "[zeros(0, 2); zeros(0, 2)]",
        "size(zeros(0))",
        "cat(1, zeros(0), zeros(0))",
        "transpose(zeros(0, 3))",
        "transpose(fill(1, 2, 0, 3))",
        "9223372036854775807:9223372036854775807",
        "(-9223372036854775807 - 1):9223372036854775807",
        "(-9223372036854775807 - 1):(-1):9223372036854775807",
        "1:9223372036854775807:2",
        "sum(i for i in (-9223372036854775807 - 1):(-9223372036854775807 + 2))",
        "integer(-9.3e18)",
        "1e308 + 1e308",
        "1e-308 / 1e308",
        "String(1e308, significantDigits = 1000)",
        "String(1e308, significantDigits = 100000)",
        "String(1.0, format = \"1000.1000f\")",
        "String(1.0, format = \"99999999999999999999f\")",
        "String(1, minimumLength = 9223372036854775807)",
        "linspace(0, 1, 10000001)",
        "outerProduct(ones(100000), ones(100000))",
        "[1, 2; 3, 4] ^ 1000000000",
        "[1, 2; 3, 4] ^ 99999999",
        "fill(1, 100000, 100000, 100000, 100000)",
        "fill(fill(1, 10000), 10000)",
        "{{i for i in 1:10000} for j in 1:10000}",
        "ones(0, 9223372036854775807)",
        "x[{}]",
        "M[:, :, :]",
        "r[1]",
        "rs.x.y",
        "v[v[v[v[1]]]]",
        "E.a:E.b:E.c",
        "E.a + 1",
        "({1, 2})[1:0]",
        "(1, 2)",
        "pure(1)",
        "String()",
        "homotopy()",
        "smooth(1)",
        "scalar(zeros(0))",
        "vector(zeros(0, 0))",
        "diagonal(zeros(0))",
        "identity(0)",
        "skew({1, 2, true})",
        "min(true for i in 1:3)",
        "max(E.a for i in 1:3)",
        "product({1, 2} for i in 1:2)",
        "sum(zeros(0, 2))",
    ];
    for input in inputs {
        let _ = ev(input);
    }
}

mod random {
    use super::*;
    use proptest::prelude::*;

    const LEAVES: &[&str] = &[
        "0", "1", "2", "3", "-1", "2.5", "1e308", "true", "false", "\"s\"", "x", "M", "v", "n",
        "E.a", "r", "rs", "state", "end", "time",
    ];
    const OPERATORS: &[&str] = &[
        "+", "-", "*", "/", "^", ".+", ".*", "./", ".^", "<", "==", "<>", "and", "or",
    ];
    const UNARY: &[&str] = &[
        "-",
        "not ",
        "abs",
        "sqrt",
        "sum",
        "max",
        "size",
        "transpose",
        "vector",
        "matrix",
        "scalar",
        "String",
        "integer",
        "Integer",
        "der",
        "log",
        "exp",
        "diagonal",
        "skew",
    ];
    const BINARY: &[&str] = &[
        "div",
        "mod",
        "max",
        "size",
        "cat",
        "cross",
        "outerProduct",
        "atan2",
        "semiLinear",
    ];

    /// Small random expressions: sizes stay small, so every case runs fast.
    fn expression() -> impl Strategy<Value = String> {
        let leaf = prop::sample::select(LEAVES).prop_map(String::from);
        leaf.prop_recursive(3, 24, 3, |inner| {
            prop_oneof![
                (
                    inner.clone(),
                    prop::sample::select(OPERATORS),
                    inner.clone()
                )
                    .prop_map(|(a, op, b)| format!("({a} {op} {b})")),
                (prop::sample::select(UNARY), inner.clone()).prop_map(|(f, a)| format!("{f}({a})")),
                (prop::sample::select(BINARY), inner.clone(), inner.clone())
                    .prop_map(|(f, a, b)| format!("{f}({a}, {b})")),
                prop::collection::vec(inner.clone(), 1..4)
                    .prop_map(|v| format!("{{{}}}", v.join(", "))),
                prop::collection::vec(inner.clone(), 1..3).prop_map(|v| format!(
                    "[{}; {}]",
                    v.join(", "),
                    v.join(", ")
                )),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a})[{b}]")),
                (inner.clone(), inner.clone(), inner.clone())
                    .prop_map(|(c, a, b)| format!("if {c} then {a} else {b}")),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("{{{a} for i in {b}}}")),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("sum({a} for i in {b})")),
                (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a}):({b})")),
            ]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(1500))]

        #[test]
        fn random_expressions_evaluate_or_fail_without_panic(text in expression()) {
            if let Ok(e) = parse_expression(&text, 0) {
                let _ = eval(&e, ScopeId(0), &test_env());
            }
        }
    }
}
