//! The language rules checked after instantiation (E0440-E0455, src/instantiate/rules/):
//! for each rule an invalid model refused with its code as the first error, and a valid
//! twin, as close to it as the rule allows, that `hydrosim check` accepts. The rendered
//! errors are snapshotted by tests/error_codes.rs (the catalogue's examples).

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::LibraryOptions;

#[path = "common/twins.rs"]
mod twins;
use twins::{check, scratch, twins};

#[test]
fn integer_bound_to_a_division() {
    twins(
        "E0440",
        "model A\n  Integer k = 3 / 2;\n  Integer m = 2 ^ 2;\nend A;\n",
        "model A\n  Integer k = div(3, 2);\n  Real r = 3 / 2;\n  Integer m = 2 * 2;\nend A;\n",
    );
}

#[test]
fn integer_bound_to_a_real_parameter() {
    twins(
        "E0440",
        "model A\n  parameter Real x = 2.5;\n  parameter Integer n = x;\nend A;\n",
        "model A\n  parameter Real x = 2.5;\n  parameter Integer n = integer(x);\nend A;\n",
    );
}

#[test]
fn constant_arguments_outside_the_domain() {
    let cases = [
        ("sqrt(-1)", "sqrt(1)"),
        ("log(0)", "log(1)"),
        ("log10(-2)", "log10(2)"),
        ("acos(2)", "acos(1)"),
        ("asin(-1.5)", "asin(-1)"),
    ];
    for (bad, good) in cases {
        twins(
            "E0441",
            &format!("model A\n  parameter Real p = {bad};\nend A;\n"),
            &format!("model A\n  parameter Real p = {good};\nend A;\n"),
        );
    }
}

#[test]
fn constant_arguments_through_constants_and_equations() {
    twins(
        "E0441",
        "model A\n  constant Real c = -4;\n  Real x;\nequation\n  x = time + sqrt(c * 1);\nend A;\n",
        "model A\n  constant Real c = 4;\n  Real x;\nequation\n  x = time + sqrt(c * 1);\nend A;\n",
    );
}

#[test]
fn sign_of_a_boolean() {
    twins(
        "E0442",
        "model A\n  Boolean b = time > 1;\n  Real x = sign(b);\nend A;\n",
        "model A\n  Boolean b = time > 1;\n  Real x = if b then 1 else 0;\n  Real y = sign(time - 1);\nend A;\n",
    );
}

#[test]
fn assert_of_a_number() {
    twins(
        "E0443",
        "model A\n  Real x = time;\nequation\n  assert(x, \"x is zero\");\nend A;\n",
        "model A\n  Real x = time;\nequation\n  assert(x >= 0, \"x is negative\");\nend A;\n",
    );
}

#[test]
fn constant_bound_to_a_parameter() {
    twins(
        "E0444",
        "model A\n  parameter Real p = 2;\n  constant Real c = p;\nend A;\n",
        "model A\n  constant Real c = 2;\n  parameter Real p = c;\nend A;\n",
    );
}

#[test]
fn constant_bound_to_time() {
    twins(
        "E0444",
        "model A\n  constant Real c = 2 * time;\nend A;\n",
        "model A\n  constant Real c = 2;\n  Real x = c * time;\nend A;\n",
    );
}

#[test]
fn flow_on_an_integer() {
    let port = |ty: &str| {
        format!(
            "model A\n  connector Port\n    Real p;\n    flow {ty} n;\n  end Port;\n  model Sink\n    \
             Port port;\n  equation\n    port.p = 1;\n  end Sink;\n  Sink s;\nend A;\n"
        )
    };
    twins("E0445", &port("Integer"), &port("Real"));
}

#[test]
fn record_with_an_equation() {
    twins(
        "E0446",
        "model A\n  record R\n    Real a;\n  equation\n    a = 1;\n  end R;\n  R r;\nend A;\n",
        "model A\n  record R\n    Real a = 1;\n  end R;\n  R r;\nend A;\n",
    );
}

#[test]
fn connector_with_an_equation() {
    twins(
        "E0446",
        "model A\n  connector C\n    Real v;\n  equation\n    v = 1;\n  end C;\n  C c;\nend A;\n",
        "model A\n  connector C\n    Real v;\n  end C;\n  C c;\nequation\n  c.v = 1;\nend A;\n",
    );
}

#[test]
fn record_with_a_protected_element() {
    twins(
        "E0447",
        "model A\n  record R\n    Real a = 1;\n  protected\n    Real b = 2;\n  end R;\n  R r;\nend A;\n",
        "model A\n  record R\n    Real a = 1;\n    Real b = 2;\n  end R;\n  R r;\nend A;\n",
    );
}

#[test]
fn model_extending_a_package() {
    twins(
        "E0448",
        "model A\n  package P\n    constant Real k = 2;\n  end P;\n  extends P;\n  Real x = k;\nend A;\n",
        "model A\n  package P\n    constant Real k = 2;\n  end P;\n  Real x = P.k;\nend A;\n",
    );
}

#[test]
fn record_extending_a_model() {
    twins(
        "E0448",
        "model A\n  model M\n    Real a = 1;\n  end M;\n  record R\n    extends M;\n  end R;\n  R r;\nend A;\n",
        "model A\n  record M\n    Real a = 1;\n  end M;\n  record R\n    extends M;\n  end R;\n  R r;\nend A;\n",
    );
}

#[test]
fn partial_class_instantiated() {
    twins(
        "E0449",
        "model A\n  partial model Base\n    Real x;\n  end Base;\n  Base b;\nend A;\n",
        "model A\n  partial model Base\n    Real x;\n  end Base;\n  model Full\n    extends Base;\n  \
         equation\n    x = 1;\n  end Full;\n  Full b;\nend A;\n",
    );
}

/// The output of `hydrosim flatten FILE --model A` on `text` (empty when it flattens).
fn flatten_a(name: &str, text: &str) -> String {
    let dir = scratch(name);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("model.mo");
    std::fs::write(&path, text).unwrap();
    let mut report = Report::new();
    let flat = report.flatten(
        path.to_str().unwrap(),
        Some("A"),
        &LibraryOptions::default(),
    );
    let _ = std::fs::remove_dir_all(&dir);
    if flat.is_some() {
        String::new()
    } else {
        report.render()
    }
}

#[test]
fn partial_component_redeclared_is_valid() {
    // `Holder` alone has an instance of the partial `Base` (so `check` of the file refuses
    // it); `A` redeclares it with a complete class and flattens.
    let holder = "model A\n  partial model Base\n    Real x;\n  end Base;\n  model Full\n    \
                  extends Base;\n  equation\n    x = 1;\n  end Full;\n  model Holder\n    \
                  replaceable Base b;\n  end Holder;\n  Holder h";
    assert_eq!(
        flatten_a(
            "E0449-redeclared",
            &format!("{holder}(redeclare Full b);\nend A;\n")
        ),
        ""
    );
    let refused = flatten_a("E0449-kept", &format!("{holder};\nend A;\n"));
    assert!(
        refused.starts_with("error[E0449]: `h.b` is an instance of the partial class `A.Base`"),
        "{refused}"
    );
}

#[test]
fn partial_model_simulated() {
    let refused = flatten_a("E0449-top", "partial model A\n  Real x = 1;\nend A;\n");
    assert!(
        refused.starts_with("error[E0449]: `A` is partial"),
        "{refused}"
    );
    assert_eq!(
        flatten_a("E0449-top-valid", "model A\n  Real x = 1;\nend A;\n"),
        ""
    );
}

#[test]
fn reserved_names() {
    twins(
        "E0450",
        "model A\n  Real Integer = 1;\nend A;\n",
        "model A\n  Real integer_ = 1;\nend A;\n",
    );
    twins(
        "E0450",
        "model A\n  model Real\n    Real x = 1;\n  end Real;\nend A;\n",
        "model A\n  model RealPart\n    Real x = 1;\n  end RealPart;\n  RealPart p;\nend A;\n",
    );
}

#[test]
fn duplicate_declarations() {
    twins(
        "E0451",
        "model A\n  Real x = 1;\n  Real x = 2;\nend A;\n",
        "model A\n  Real x = 1;\n  Real y = 2;\nend A;\n",
    );
    twins(
        "E0451",
        "model A\n  Real x = 1, x = 2;\nend A;\n",
        "model A\n  Real x = 1, y = 2;\nend A;\n",
    );
}

#[test]
fn identical_inherited_elements_are_one() {
    let valid = "model A\n  model B\n    parameter Real k = 1;\n  end B;\n  model C\n    extends B;\n    \
                 parameter Real k = 1;\n  end C;\n  C c;\nend A;\n";
    assert_eq!(check("E0451-inherited", valid), "");
}

#[test]
fn repeated_enumeration_literal() {
    twins(
        "E0452",
        "model A\n  type Mode = enumeration(off, on, off);\n  Mode m = Mode.on;\nend A;\n",
        "model A\n  type Mode = enumeration(off, on, standby);\n  Mode m = Mode.on;\nend A;\n",
    );
}

const GROUNDS: &str = "  connector Pin\n    Real v;\n    flow Real i;\n  end Pin;\n  model Ground\n    \
                       Pin p;\n  equation\n    p.v = 0;\n  end Ground;\n  model Load\n    Pin p;\n  \
                       equation\n    p.i = 1;\n  end Load;\n  Ground g;\n  Load l;\n";

#[test]
fn connect_inside_when() {
    twins(
        "E0453",
        &format!(
            "model A\n{GROUNDS}equation\n  when time > 1 then\n    connect(g.p, l.p);\n  end when;\nend A;\n"
        ),
        &format!("model A\n{GROUNDS}equation\n  connect(g.p, l.p);\nend A;\n"),
    );
}

const SIGNALS: &str = "  connector RealOutput = output Real;\n  connector RealInput = input Real;\n  \
                       block Constant\n    parameter Real k = 1;\n    RealOutput y;\n  equation\n    \
                       y = k;\n  end Constant;\n  block Gain\n    RealInput u;\n    RealOutput y;\n  \
                       equation\n    y = 2 * u;\n  end Gain;\n  block Pass\n    RealOutput y;\n    \
                       Constant c;\n  equation\n    connect(c.y, y);\n  end Pass;\n";

#[test]
fn two_outputs_connected() {
    twins(
        "E0454",
        &format!(
            "model A\n{SIGNALS}  Constant c1;\n  Constant c2(k = 2);\nequation\n  connect(c1.y, c2.y);\nend A;\n"
        ),
        &format!(
            "model A\n{SIGNALS}  Constant c1;\n  Gain g;\nequation\n  connect(c1.y, g.u);\nend A;\n"
        ),
    );
}

#[test]
fn outputs_connected_through_a_model_output() {
    // `p.y` is an output of `p` fed inside by `p.c.y`: connected to `c1.y`, two sources.
    twins(
        "E0454",
        &format!(
            "model A\n{SIGNALS}  Pass p;\n  Constant c1;\nequation\n  connect(p.y, c1.y);\nend A;\n"
        ),
        &format!(
            "model A\n{SIGNALS}  Pass p;\n  Gain g;\nequation\n  connect(p.y, g.u);\nend A;\n"
        ),
    );
}

#[test]
fn scalar_for_range() {
    let model = |range: &str| {
        format!(
            "model A\n  parameter Integer n = 3;\n  Real x[n];\n  Real s = sum(x[i] for i in {range});\n\
             equation\n  for i in {range} loop\n    x[i] = i;\n  end for;\nend A;\n"
        )
    };
    twins("E0455", &model("n"), &model("1:n"));
}

#[test]
fn colon_dimension_without_binding() {
    // The size of a `:` comes from the binding, here given by the modifier of the component
    // (spec 10.1); without any binding the component has no size.
    twins(
        "E0431",
        "model A\n  parameter Real table[:, 2];\n  Real y = 1;\nend A;\n",
        "model A\n  record R\n    parameter Real table[:, 2];\n  end R;\n  \
         R r(table = [0, 1; 1, 2]);\n  Real y = r.table[2, 2];\nend A;\n",
    );
}
