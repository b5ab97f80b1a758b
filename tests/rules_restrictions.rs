//! `break` only in loops (E0468), the restrictions on blocks' connectors and enumeration
//! literals (E0498, E0499, checked
//! when instantiating) and the variability and state-selection rules the structural
//! analysis checks (E0511, E0512, at `simulate`): for each an invalid model refused with its
//! code as the first error, and a valid twin as close to it as the rule allows that is
//! accepted. The rendered errors are snapshotted by tests/error_codes.rs (the catalogue's
//! examples).

#[path = "common/twins.rs"]
mod twins;
use twins::{scratch, twins};

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

#[test]
fn every_variable_of_a_blocks_public_connector_has_a_direction() {
    let block = |connector: &str, use_it: &str| {
        format!(
            "block B\n  connector C\n{connector}  end C;\n  {use_it}\nequation\n  c.x = 1;\nend B;\n"
        )
    };
    twins(
        "E0498",
        &block("    Real x;\n", "C c;"),
        &block("    output Real x;\n", "C c;"),
    );
    // the direction may come from the component, or the class of the variable
    twins(
        "E0498",
        &block(
            "    output Real x;\n    Real y;\n",
            "C c;\nequation\n  c.y = 2;",
        ),
        &block(
            "    Real x;\n    Real y;\n",
            "output C c;\nequation\n  c.y = 2;",
        ),
    );
    let short = "block B\n  connector Out = output Real;\n  connector C\n    Out x;\n    Real w;\n  \
                 end C;\n  C c;\nequation\n  c.x = 1;\n  c.w = 2;\nend B;\n";
    twins(
        "E0498",
        short,
        &short
            .replace("    Real w;\n", "    parameter Real w = 2;\n")
            .replace("  c.w = 2;\n", ""),
    );
    // a protected connector of a block, and any connector of a model, are free
    twins(
        "E0498",
        &block("    Real x;\n", "C c;"),
        &block("    Real x;\n", "protected C c;"),
    );
    let model = block("    Real x;\n", "C c;").replace("block B", "model B");
    assert_eq!(twins::check("E0498-model", &model), "");
}

#[test]
fn a_blocks_connector_inside_a_model_is_checked_too() {
    let text = |prefix: &str| {
        format!(
            "block B\n  connector C\n    {prefix}Real x;\n  end C;\n  C c;\nend B;\nmodel M\n  B b;\n\
             equation\n  b.c.x = 1;\nend M;\n"
        )
    };
    twins("E0498", &text(""), &text("input "));
}

#[test]
fn break_is_only_inside_a_loop() {
    let model = |body: &str| format!("model A\n  Real x;\nalgorithm\n  x := 0;\n{body}end A;\n");
    let inside = "  for i in 1:3 loop\n    if time > 0.5 then\n      break;\n    end if;\n    \
                  x := x + 1;\n  end for;\n";
    let outside = "  if time > 0.5 then\n    break;\n  end if;\n  x := x + 1;\n";
    twins("E0468", &model(outside), &model(inside));
    // in a function the model calls, where it would end the function like `return`
    let function = |statement: &str| {
        format!(
            "model A\n  function f\n    input Real u;\n    output Real y;\n  algorithm\n    \
             y := u;\n    {statement}\n    y := 2 * u;\n  end f;\n  Real x = f(time);\nend A;\n"
        )
    };
    twins("E0468", &function("break;"), &function("return;"));
}

#[test]
fn enumeration_literals_are_not_named_like_attributes() {
    for name in ["quantity", "min", "max", "start", "fixed"] {
        let model = |literal: &str| {
            format!("model A\n  type E = enumeration(a, {literal}, b);\n  E e = E.a;\nend A;\n")
        };
        twins("E0499", &model(name), &model(&format!("{name}Value")));
    }
}

/// `hydrosim simulate` of `text` for 0.1 s: its error codes (empty when it runs).
fn simulate_codes(name: &str, text: &str) -> Vec<String> {
    let dir = scratch(name);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("model.mo");
    std::fs::write(&path, text).unwrap();
    let out = dir.join("out.csv");
    let run = hydrosim(&[
        "simulate",
        path.to_str().unwrap(),
        "--stop",
        "0.1",
        "--out",
        out.to_str().unwrap(),
    ]);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(
        run.ok,
        error_codes(&run.stderr).is_empty(),
        "{}",
        run.stderr
    );
    error_codes(&run.stderr)
}

fn simulate_twins(code: &str, invalid: &str, valid: &str) {
    let refused = simulate_codes(&format!("{code}-invalid"), invalid);
    assert_eq!(
        refused.first().map(String::as_str),
        Some(code),
        "{code}: {refused:?}"
    );
    let accepted = simulate_codes(&format!("{code}-valid"), valid);
    assert!(
        accepted.is_empty(),
        "{code}: the valid twin is refused: {accepted:?}"
    );
}

#[test]
fn a_discrete_real_is_assigned_in_a_when_clause() {
    let model = |equation: &str| {
        format!(
            "model A\n  discrete Real d(start = 0, fixed = true);\nequation\n  {equation}\nend A;\n"
        )
    };
    simulate_twins(
        "E0511",
        &model("d = time;"),
        &model("when sample(0, 0.01) then\n    d = time;\n  end when;"),
    );
    // assigned by a when-statement of an algorithm
    simulate_twins(
        "E0511",
        &model("d = 2;"),
        &model("algorithm\n  when sample(0, 0.01) then\n    d := time;\n  end when;"),
    );
}

#[test]
fn state_select_always_is_on_a_variable_that_can_be_a_state() {
    let model = |equation: &str| {
        format!(
            "model A\n  Real x(start = 1, fixed = true);\n  Real y(stateSelect = StateSelect.always);\n\
             equation\n  der(x) = -x;\n  {equation}\nend A;\n"
        )
    };
    // y = time depends on no state; y = 2 * x does (a state could be chosen as y)
    simulate_twins("E0512", &model("y = time;"), &model("y = 2 * x;"));
    let discrete = "model A\n  discrete Real y(stateSelect = StateSelect.always, start = 0, fixed = true);\n\
                    equation\n  when sample(0, 0.01) then\n    y = time;\n  end when;\nend A;\n";
    simulate_twins(
        "E0512",
        discrete,
        &discrete.replace("stateSelect = StateSelect.always, ", ""),
    );
}
