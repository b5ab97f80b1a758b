//! The rules on when-clauses, records and the bounds of `delay` and `sample` (E0436-E0439,
//! src/instantiate/when_equations.rs and src/instantiate/rules/): for each an invalid model
//! refused with its code as the first error, and a valid twin as close to it as the rule
//! allows that `hydrosim check` accepts. The rendered errors are snapshotted by
//! tests/error_codes.rs (the catalogue's examples).

#[path = "common/twins.rs"]
mod twins;
use twins::twins;

#[test]
fn if_equation_in_a_when_clause_assigns_the_same_variables() {
    let model = |branch: &str| {
        format!(
            "model A\n  discrete Real y(start = 0, fixed = true);\n  discrete Real z(start = 0, \
             fixed = true);\nequation\n  when sample(0, 0.1) then\n    if time > 0.5 then\n      \
             y = 1;\n      z = pre(z);\n    else\n      {branch}\n    end if;\n  end when;\nend A;\n"
        )
    };
    // the else-branch assigns z twice and y never; the twin assigns each once
    twins(
        "E0436",
        &model("z = 2;\n      z = 3;"),
        &model("z = 2;\n      y = pre(y);"),
    );
    // an if without else inside a when-clause assigns nothing when its condition is false
    let no_else = "model A\n  discrete Real y(start = 0, fixed = true);\nequation\n  when \
                   sample(0, 0.1) then\n    if time > 0.5 then\n      y = 1;\n    end if;\n  end \
                   when;\nend A;\n";
    let with_else = no_else.replace("y = 1;\n", "y = 1;\n    else\n      y = pre(y);\n");
    twins("E0436", no_else, &with_else);
}

#[test]
fn elements_of_a_record_are_neither_inner_nor_outer() {
    twins(
        "E0437",
        "record R\n  inner Real g = 1;\nend R;\nmodel A\n  R r;\nend A;\n",
        "record R\n  Real g = 1;\nend R;\nmodel A\n  R r;\nend A;\n",
    );
    // an outer element of a record, with its inner in the model
    twins(
        "E0437",
        "record R\n  outer Real g;\nend R;\nmodel A\n  inner Real g = 9.81;\n  R r;\nend A;\n",
        "record R\n  Real g;\nend R;\nmodel A\n  parameter Real g = 9.81;\n  R r(g = g);\nend A;\n",
    );
}

#[test]
fn records_and_connectors_do_not_read_time() {
    twins(
        "E0438",
        "record R\n  Real t = time;\nend R;\nmodel A\n  R r;\nend A;\n",
        "record R\n  Real t;\nend R;\nmodel A\n  R r(t = time);\nend A;\n",
    );
    // in a modifier of an element, and in a connector
    twins(
        "E0438",
        "connector C\n  Real v(start = 2 * time);\n  flow Real i;\nend C;\nmodel A\n  C c;\n\
         equation\n  c.v = 1;\nend A;\n",
        "connector C\n  Real v(start = 2);\n  flow Real i;\nend C;\nmodel A\n  C c;\n\
         equation\n  c.v = 1;\nend A;\n",
    );
}

#[test]
fn a_delay_bound_is_a_parameter_expression() {
    let model = |call: &str| {
        format!(
            "model A\n  parameter Real dMax = 0.2;\n  Real x = sin(time);\n  Real d = 0.1 + \
             0.05 * x;\n  Real y = {call};\nend A;\n"
        )
    };
    twins("E0439", &model("delay(x, d)"), &model("delay(x, d, dMax)"));
    twins(
        "E0439",
        &model("delay(x, d, 2 * d)"),
        &model("delay(x, d, 2 * dMax)"),
    );
}

#[test]
fn sample_start_and_interval_are_parameter_expressions() {
    let model = |call: &str| {
        format!(
            "model A\n  parameter Real T = 0.1;\n  Real x = 1 + time;\n  discrete Real y(start = \
             0, fixed = true);\nequation\n  when {call} then\n    y = pre(y) + 1;\n  end \
             when;\nend A;\n"
        )
    };
    twins("E0439", &model("sample(0, x / 10)"), &model("sample(0, T)"));
    twins(
        "E0439",
        &model("sample(time, T)"),
        &model("sample(T, 2 * T)"),
    );
}

#[test]
fn impure_calls_are_not_attribute_modifiers() {
    let model = |declarations: &str| {
        format!(
            "model A\n  impure function guess\n    output Real y;\n  algorithm\n    y := 1;\n  \
             end guess;\n{declarations}\nequation\n  der(x) = -x;\nend A;\n"
        )
    };
    twins(
        "E0495",
        &model("  Real x(start = guess(), fixed = true);"),
        &model("  parameter Real x0 = guess();\n  Real x(start = x0, fixed = true);"),
    );
    twins(
        "E0495",
        &model("  Real x(start = 1, nominal = 1 + guess(), fixed = true);"),
        &model("  Real x(start = 1, nominal = 1, fixed = true);"),
    );
}
