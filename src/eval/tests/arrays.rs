//! Array constructors, concatenation, subscripts with `end` and slices, ranges,
//! comprehensions and reductions.

use super::*;

#[test]
fn array_constructors_unify_types_and_check_sizes() {
    assert_eq!(val("{1, 2.5}"), reals(&[1.0, 2.5]));
    assert_eq!(val("{{1, 2}, {3, 4}}"), matrix(2, &[1, 2, 3, 4]));
    assert_eq!(val("array(1, 2, 3)"), ints(&[1, 2, 3]));
    assert_eq!(
        err("{1, true}"),
        EvalErrorKind::MixedTypes {
            first: "Integer".into(),
            other: "Boolean".into()
        }
    );
    assert_eq!(
        err("{{1, 2}, {3}}"),
        EvalErrorKind::ShapeMismatch {
            op: "{...}".into(),
            lhs: vec![2],
            rhs: vec![1]
        }
    );
    assert!(matches!(err("{E.a, 1}"), EvalErrorKind::MixedTypes { .. }));
}

#[test]
fn matrix_constructors_concatenate_promoted_operands() {
    assert_eq!(val("[1, 2; 3, 4]"), matrix(2, &[1, 2, 3, 4]));
    assert_eq!(val("[1, 2, 3]"), matrix(1, &[1, 2, 3]));
    assert_eq!(val("[1; 2; 3]"), matrix(3, &[1, 2, 3]));
    assert_eq!(val("[5]"), matrix(1, &[5]));
    assert_eq!(val("[{1, 2}, {3, 4}]"), matrix(2, &[1, 3, 2, 4]));
    assert_eq!(val("[{1, 2}; {3, 4}]"), matrix(4, &[1, 2, 3, 4]));
    assert_eq!(val("[[1, 2], 3]"), matrix(1, &[1, 2, 3]));
    assert_eq!(val("[M, M]"), matrix(2, &[1, 2, 1, 2, 3, 4, 3, 4]));
    assert_eq!(val("[1, 2.5]"), real_matrix(1, &[1.0, 2.5]));
    assert_eq!(
        err("[1, 2; 3]"),
        EvalErrorKind::ShapeMismatch {
            op: "cat".into(),
            lhs: vec![1, 2],
            rhs: vec![1, 1]
        }
    );
}

#[test]
fn subscripts_select_elements_rows_columns_and_slices() {
    assert_eq!(val("x[2]"), real(2.0));
    assert_eq!(val("x[end]"), real(3.0));
    assert_eq!(val("x[end - 1]"), real(2.0));
    assert_eq!(val("x[2:end]"), reals(&[2.0, 3.0]));
    assert_eq!(val("x[{3, 1}]"), reals(&[3.0, 1.0]));
    assert_eq!(val("x[:]"), reals(&[1.0, 2.0, 3.0]));
    assert_eq!(val("M[2, 1]"), int(3));
    assert_eq!(val("M[:, 1]"), ints(&[1, 3]));
    assert_eq!(val("M[2]"), ints(&[3, 4]));
    assert_eq!(val("M[1:1, :]"), matrix(1, &[1, 2]));
    assert_eq!(val("M[end, end]"), int(4));
    assert_eq!(val("M[{2, 1}, 2]"), ints(&[4, 2]));
    assert_eq!(val("(x * 2)[3]"), real(6.0));
    assert_eq!(
        val("x[3:2]"),
        Value::Array(Array::new(vec![0], vec![]).unwrap())
    );
}

#[test]
fn end_refers_to_the_innermost_subscripted_array() {
    // v = {3, 1, 2}: v[end] is v[3] = 2, then the outer `end` is the size of M's dimension.
    assert_eq!(val("M[v[end], end]"), int(4));
    assert_eq!(val("x[v[end] + end - 3]"), real(2.0));
    assert_eq!(err("end"), EvalErrorKind::EndOutsideSubscript);
}

#[test]
fn subscript_errors_name_the_index_and_the_size() {
    assert_eq!(
        err("x[4]"),
        EvalErrorKind::IndexOutOfRange {
            index: 4,
            size: 3,
            dim: 1
        }
    );
    assert_eq!(
        err("x[0]"),
        EvalErrorKind::IndexOutOfRange {
            index: 0,
            size: 3,
            dim: 1
        }
    );
    assert_eq!(
        err("M[1, 3]"),
        EvalErrorKind::IndexOutOfRange {
            index: 3,
            size: 2,
            dim: 2
        }
    );
    assert_eq!(
        err("x[1, 1]"),
        EvalErrorKind::TooManySubscripts { given: 2, ndims: 1 }
    );
    assert_eq!(
        err("n[1]"),
        EvalErrorKind::TooManySubscripts { given: 1, ndims: 0 }
    );
    assert!(matches!(err("x[1.5]"), EvalErrorKind::WrongType { .. }));
    assert!(matches!(
        err("x[{4, 1}]"),
        EvalErrorKind::IndexOutOfRange { index: 4, .. }
    ));
}

#[test]
fn integer_and_boolean_ranges() {
    assert_eq!(val("1:5"), ints(&[1, 2, 3, 4, 5]));
    assert_eq!(
        val("5:1"),
        Value::Array(Array::new(vec![0], vec![]).unwrap())
    );
    assert_eq!(val("1:2:6"), ints(&[1, 3, 5]));
    assert_eq!(val("6:-2:1"), ints(&[6, 4, 2]));
    assert_eq!(val("3:3"), ints(&[3]));
    assert_eq!(
        val("1:-1:2"),
        Value::Array(Array::new(vec![0], vec![]).unwrap())
    );
    assert_eq!(err("1:0:5"), EvalErrorKind::ZeroStep);
    let bools =
        Value::Array(Array::vector(vec![Value::Boolean(false), Value::Boolean(true)]).unwrap());
    assert_eq!(val("false:true"), bools);
    assert_eq!(
        err("1:100000000"),
        EvalErrorKind::ArrayTooLarge {
            size: 100_000_000,
            limit: MAX_ARRAY_ELEMENTS
        }
    );
}

#[test]
fn real_ranges_have_floor_plus_one_elements_with_tolerance() {
    let Value::Array(a) = val("0:0.1:1") else {
        panic!("not an array")
    };
    assert_eq!(a.dims(), &[11]);
    for (i, e) in a.elements().iter().enumerate() {
        assert_eq!(*e, real(i as f64 * 0.1), "element {i}");
    }
    // 0.3 / 0.1 = 2.9999999999999996 in binary floating point: the tolerance keeps 0.3.
    assert_eq!(val("size(0:0.1:0.3, 1)"), int(4));
    assert_eq!(val("1.0:3"), reals(&[1.0, 2.0, 3.0]));
    assert_eq!(val("1.5:3"), reals(&[1.5, 2.5]));
    assert_eq!(val("1:0.5:2"), reals(&[1.0, 1.5, 2.0]));
    assert_eq!(val("2:-0.5:1"), reals(&[2.0, 1.5, 1.0]));
    assert_eq!(val("size(1.0:0.5:0.9, 1)"), int(0));
    assert_eq!(err("0:0.0:1"), EvalErrorKind::ZeroStep);
}

#[test]
fn enumeration_ranges() {
    let literals = |v: &[u32]| {
        Value::Array(Array::vector(v.iter().map(|i| enum_value(*i)).collect()).unwrap())
    };
    assert_eq!(val("E.a:E.c"), literals(&[1, 2, 3]));
    assert_eq!(val("E.b:E.c"), literals(&[2, 3]));
    assert_eq!(
        val("E.c:E.a"),
        Value::Array(Array::new(vec![0], vec![]).unwrap())
    );
    assert_eq!(val("{e for e in E}"), literals(&[1, 2, 3]));
    assert_eq!(val("sum(Integer(e) for e in E)"), int(6));
}

#[test]
fn comprehensions_with_one_and_several_iterators() {
    assert_eq!(val("{i ^ 2 for i in 1:3}"), reals(&[1.0, 4.0, 9.0]));
    assert_eq!(val("{i for i in {3, 1}}"), ints(&[3, 1]));
    assert_eq!(
        val("{2 * i for i in 1:0}"),
        Value::Array(Array::new(vec![0], vec![]).unwrap())
    );
    // {e for i in r, j in s} is {{e for i in r} for j in s}: j indexes the rows.
    assert_eq!(
        val("{10 * i + j for i in 1:2, j in 1:3}"),
        matrix(3, &[11, 21, 12, 22, 13, 23])
    );
    assert_eq!(val("{{i, -i} for i in 1:2}"), matrix(2, &[1, -1, 2, -2]));
    assert_eq!(val("{b for b in Boolean}"), val("{false, true}"));
    assert_eq!(val("array(i for i in 1:3)"), ints(&[1, 2, 3]));
    assert_eq!(val("{x[i] * i for i in 1:n}"), reals(&[1.0, 4.0, 9.0]));
}

#[test]
fn reductions() {
    assert_eq!(val("sum(i for i in 1:10)"), int(55));
    assert_eq!(val("sum(i ^ 2 for i in {1, 3, 7, 6})"), real(95.0));
    assert_eq!(
        val("{product(j for j in 1:i) for i in 0:4}"),
        ints(&[1, 1, 2, 6, 24])
    );
    assert_eq!(val("max(i ^ 2 for i in {3, 7, 6})"), real(49.0));
    assert_eq!(val("min(i for i in {4, -2, 9})"), int(-2));
    assert_eq!(val("sum(i * j for i in 1:3, j in 1:2)"), int(18));
    assert_eq!(val("sum({i, 1} for i in 1:3)"), ints(&[6, 3]));
    assert_eq!(val("sum(i for i in 1:0)"), int(0));
    assert_eq!(val("product(i for i in 1:0)"), int(1));
    assert_eq!(
        err("min(i for i in 1:0)"),
        EvalErrorKind::EmptyReduction {
            function: "min".into()
        }
    );
    assert_eq!(
        err("sum(i for i in 1:200000000)"),
        EvalErrorKind::LoopLimit {
            function: None,
            limit: MAX_LOOP_ITERATIONS
        }
    );
    assert!(matches!(
        err("sum(true for i in 1:2)"),
        EvalErrorKind::WrongType { .. }
    ));
    assert!(matches!(
        err("abs(i for i in 1:2)"),
        EvalErrorKind::Unsupported { .. }
    ));
}
