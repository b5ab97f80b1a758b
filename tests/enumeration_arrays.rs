//! Boolean and enumeration dimensions and subscripts (spec 10.1, 10.5), package constants
//! read with subscripts, and ranges of enumeration literals (spec 3.7.3): the small models of
//! `tests/enumeration_arrays/EnumArrays.mo`, run through the `hydrosim` binary, each value
//! checked against what the declarations say. Before, each of these was refused: a type as a
//! dimension with E0301 "unknown name", a subscripted package constant with E0402.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::hydrosim;

const FILE: &str = "tests/enumeration_arrays/EnumArrays.mo";

/// The results of `model` simulated to 1.2 s (exit 0, no error).
fn simulate(model: &str) -> Results {
    let class = format!("EnumArrays.{model}");
    let run = hydrosim(&["simulate", FILE, "--model", &class, "--stop", "1.2"]);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// The value of `name` at every row, with the row's time.
fn rows(r: &Results, name: &str) -> Vec<(f64, f64)> {
    r.time().into_iter().zip(r.column(name)).collect()
}

#[test]
fn a_type_as_a_dimension_gives_one_element_per_value() {
    let r = simulate("TypeDimensions");
    assert_eq!(r.last("n"), 5.0, "3 levels + 2 Booleans");
    // x[Level.Mid] is x[2] = 2, b[true] is b[2] = 6.
    assert_eq!(r.last("y"), 8.0);
}

#[test]
fn package_constants_take_subscripts_known_when_compiling() {
    let r = simulate("ConstantSubscripts");
    assert_eq!(r.last("a"), 2.0);
    assert_eq!(r.last("b"), 3.0);
    assert_eq!((r.last("e[1]"), r.last("e[2]")), (1.0, 2.0), "m[1, :]");
    assert_eq!((r.last("f[1]"), r.last("f[2]")), (1.0, 3.0), "c[{{1, 3}}]");
}

#[test]
fn a_variable_subscript_reads_the_element_it_names_at_each_instant() {
    let r = simulate("VariableSubscripts");
    let c = [1.0, 2.0, 3.0];
    let mm2 = [20.0, 40.0];
    for ((t, i), (d, rr)) in rows(&r, "i")
        .into_iter()
        .zip(r.column("d").into_iter().zip(r.column("r")))
    {
        let k = i as usize;
        assert!((1..=3).contains(&k), "i = {i} at t = {t}");
        assert_eq!(d, c[k - 1], "c[{k}] at t = {t}");
        assert_eq!(rr, mm2[k.min(2) - 1], "mm[min(i, 2), 2] at t = {t}");
    }
    assert_eq!(r.last("i"), 3.0, "samples at 0, 0.5 and 1");
}

#[test]
fn a_table_indexed_by_enumeration_variables_gives_its_element() {
    let r = simulate("EnumerationTable");
    // worse[u, v] with v = Mid (2) is max(u, 2) for this table.
    for ((t, u), (w, k)) in rows(&r, "u")
        .into_iter()
        .zip(r.column("w").into_iter().zip(r.column("k")))
    {
        assert_eq!(w, u.max(2.0), "worse[{u}, Mid] at t = {t}");
        assert_eq!(k, w, "Integer() of the element at t = {t}");
    }
    assert_eq!(r.last("u"), 3.0, "Low -> Mid at 0 -> High at 0.5");
}

#[test]
fn a_range_of_enumeration_literals_holds_each_literal_in_order() {
    let r = simulate("EnumerationRange");
    for ((t, i), z) in rows(&r, "i").into_iter().zip(r.column("z")) {
        assert_eq!(z, i, "all[{i}] is the literal of ordinal {i} at t = {t}");
    }
}

#[test]
fn a_boolean_subscript_picks_false_then_true() {
    let r = simulate("BooleanSubscript");
    for ((t, on), q) in rows(&r, "on").into_iter().zip(r.column("q")) {
        let expected = if on == 1.0 { 20.0 } else { 10.0 };
        assert_eq!(q, expected, "w[on] at t = {t}");
        assert_eq!(
            on == 1.0,
            t > 0.5 || (t == 0.5 && on == 1.0),
            "on at t = {t}"
        );
    }
}

#[test]
fn a_constant_subscript_outside_a_package_constant_is_refused() {
    let run = hydrosim(&["flatten", FILE, "--model", "EnumArrays.OutsideTheTable"]);
    assert!(!run.ok, "accepted:\n{}", run.stdout);
    assert_eq!(binary::error_codes(&run.stderr), vec!["E0407".to_string()]);
}

#[test]
fn a_for_equation_over_a_type_is_named_as_not_supported() {
    let run = hydrosim(&["flatten", FILE, "--model", "EnumArrays.ForOverAType"]);
    assert!(!run.ok, "accepted:\n{}", run.stdout);
    assert_eq!(binary::error_codes(&run.stderr), vec!["E0405".to_string()]);
    assert!(
        run.stderr.contains("a for-range that is a type"),
        "{}",
        run.stderr
    );
}
