//! The rules on connections checked after instantiation (src/instantiate/rules/
//! connections.rs, chapter 9, spec 9.3): a causal variable joined to a non-causal one
//! (E0486), a parameter or constant joined to a variable of another variability (E0487), an
//! input of the class connected to another signal source (E0488). For each an invalid model
//! refused with its code as the first error and a valid twin that `hydrosim check` accepts;
//! the valid connections of parameters are simulated too (no connection equation for them).

#[path = "common/twins.rs"]
mod twins;
use twins::twins;

/// A model of two connector classes `C1` and `C2` holding `x1` and `x2` declared as given,
/// with a potential `e` and its flow `f`: a part holding a `C1` and one holding a `C2`, each
/// a resistor to its own voltage (balanced alone), connected.
fn pair(x1: &str, x2: &str) -> String {
    format!(
        "model A\n  connector C1\n    {x1};\n    Real e;\n    flow Real f;\n  end C1;\n  \
         connector C2\n    {x2};\n    Real e;\n    flow Real f;\n  end C2;\n  model M1\n    \
         C1 c;\n  equation\n    c.f = c.e - 1;\n  end M1;\n  model M2\n    C2 c;\n  equation\n    \
         c.f = c.e - 2;\n  end M2;\n  M1 a;\n  M2 b;\nequation\n  connect(a.c, b.c);\nend A;\n"
    )
}

mod chapter_9_connections {
    use super::*;

    #[test]
    fn an_input_connected_to_a_variable_without_causality() {
        twins(
            "E0486",
            &pair("input Real x", "Real x"),
            &pair("parameter Real x = 1", "parameter Real x = 1"),
        );
    }

    #[test]
    fn a_parameter_connected_to_a_variable() {
        twins(
            "E0487",
            &pair("parameter Real x = 1", "Real x"),
            &pair("parameter Real x = 1", "parameter Real x = 2"),
        );
    }

    #[test]
    fn a_constant_connected_to_a_parameter() {
        twins(
            "E0487",
            &pair("constant Real x = 1", "parameter Real x = 1"),
            &pair("constant Real x = 1", "constant Real x = 1"),
        );
    }

    const BLOCKS: &str = "connector RealInput = input Real;\nconnector RealOutput = output Real;\n\
                          block Source\n  RealOutput y = time;\nend Source;\nblock Sink\n  \
                          RealInput u;\n  Real z = 2 * u;\nend Sink;\n";

    #[test]
    fn an_input_of_the_class_connected_to_an_output_inside() {
        twins(
            "E0488",
            &format!(
                "{BLOCKS}model A\n  RealInput u;\n  Source s;\n  Sink k;\nequation\n  \
                 connect(u, k.u);\n  connect(s.y, k.u);\nend A;\n"
            ),
            // The input feeds two parts; the source is outside, in B.
            &format!(
                "{BLOCKS}model A\n  RealInput u;\n  Sink k1;\n  Sink k2;\nequation\n  \
                 connect(u, k1.u);\n  connect(u, k2.u);\nend A;\nmodel B\n  Source s;\n  \
                 A a;\nequation\n  connect(s.y, a.u);\nend B;\n"
            ),
        );
    }

    #[test]
    fn two_inputs_of_the_class_connected() {
        twins(
            "E0488",
            &format!(
                "{BLOCKS}model A\n  RealInput u1;\n  RealInput u2;\n  Sink k;\nequation\n  \
                 connect(u1, u2);\n  connect(u1, k.u);\nend A;\n"
            ),
            &format!(
                "{BLOCKS}model A\n  RealInput u1;\n  RealInput u2;\n  Sink k1;\n  Sink k2;\n\
                 equation\n  connect(u1, k1.u);\n  connect(u2, k2.u);\nend A;\n"
            ),
        );
    }
}
