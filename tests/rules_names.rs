//! The rules on names checked after instantiation (src/instantiate/rules/imports.rs and
//! protection.rs), grouped by the chapter of the specification: imports (chapter 13, spec
//! 5.3.1 and 13.2: E0482-E0485), protected elements modified or redeclared (chapter 7, spec
//! 4.1 and 7.3.3: E0489), a component named like its type and lookup stopping at
//! `encapsulated` (chapter 5, spec 5.3: E0490, E0402). For each an invalid model refused
//! with its code as the first error and a valid twin, as close to it as the rule allows,
//! that `hydrosim check` accepts. The rendered errors are snapshotted by
//! tests/error_codes.rs (the catalogue's examples).

#[path = "common/twins.rs"]
mod twins;
use twins::{check, twins};

/// Two packages with the same constant `x` and class `M`, and one with `z` only.
const PACKAGES: &str = "package P\n  constant Real x = 1;\n  model M\n    Real v = 1;\n  end M;\n\
                        end P;\npackage Q\n  constant Real x = 2;\n  constant Real z = 3;\n  \
                        model M\n    Real v = 2;\n  end M;\nend Q;\n";

mod chapter_13_imports {
    use super::*;

    #[test]
    fn a_constant_found_through_two_unqualified_imports() {
        twins(
            "E0482",
            &format!("{PACKAGES}model A\n  import P.*;\n  import Q.*;\n  Real y = x;\nend A;\n"),
            &format!("{PACKAGES}model A\n  import P.*;\n  import Q.*;\n  Real y = z;\nend A;\n"),
        );
    }

    #[test]
    fn a_class_found_through_two_unqualified_imports() {
        twins(
            "E0482",
            &format!("{PACKAGES}model A\n  import P.*;\n  import Q.*;\n  M m;\nend A;\n"),
            // A qualified import comes before the unqualified ones (spec 5.3.1).
            &format!(
                "{PACKAGES}model A\n  import P.*;\n  import Q.*;\n  import Q.M;\n  M m;\n  \
                 Real y = m.v + z;\nend A;\n"
            ),
        );
    }

    #[test]
    fn the_qualified_import_is_chosen_over_the_unqualified_ones() {
        // Q.M has v = 2: the qualified import wins whatever the order of the clauses.
        let text = format!(
            "{PACKAGES}model A\n  import Q.M;\n  import P.*;\n  M m;\n  \
             parameter Real w = m.v;\nequation\n  assert(w > 1.5, \"P.M chosen\");\nend A;\n"
        );
        assert_eq!(check("E0482-qualified-first", &text), "");
    }

    #[test]
    fn two_qualified_imports_with_one_name() {
        twins(
            "E0483",
            &format!("{PACKAGES}model A\n  import P;\n  import P = Q;\n  Real y = P.x;\nend A;\n"),
            &format!(
                "{PACKAGES}model A\n  import P;\n  import Q2 = Q;\n  Real y = P.x + Q2.x;\nend A;\n"
            ),
        );
    }

    #[test]
    fn a_qualified_import_named_like_a_local_element() {
        twins(
            "E0483",
            &format!(
                "{PACKAGES}model A\n  import P.M;\n  model M\n    Real v = 3;\n  end M;\n  M m;\nend A;\n"
            ),
            &format!(
                "{PACKAGES}model A\n  import PM = P.M;\n  model M\n    Real v = 3;\n  end M;\n  M m;\n  PM n;\nend A;\n"
            ),
        );
    }

    #[test]
    fn imports_from_a_model() {
        let outer = |kind: &str| {
            format!("{kind} Outer\n  model B\n    Real x = 1;\n  end B;\nend Outer;\n")
        };
        for import in [
            "import Outer.B;",
            "import B = Outer.B;",
            "import Outer.*;",
            "import Outer.{B};",
        ] {
            twins(
                "E0484",
                &format!("{}model A\n  {import}\n  B b;\nend A;\n", outer("model")),
                &format!("{}model A\n  {import}\n  B b;\nend A;\n", outer("package")),
            );
        }
    }

    #[test]
    fn an_import_of_a_protected_constant() {
        let package =
            "package P\n  constant Real x = 2;\nprotected\n  constant Real y = 3;\nend P;\n";
        twins(
            "E0485",
            &format!("{package}model A\n  import P.y;\n  Real z = y;\nend A;\n"),
            &format!("{package}model A\n  import P.x;\n  Real z = x;\nend A;\n"),
        );
    }

    #[test]
    fn a_protected_constant_is_not_brought_by_an_unqualified_import() {
        let package =
            "package P\n  constant Real x = 2;\nprotected\n  constant Real y = 3;\nend P;\n";
        let refused = check(
            "E0402-unqualified-protected",
            &format!("{package}model A\n  import P.*;\n  Real z = y;\nend A;\n"),
        );
        assert!(refused.starts_with("error[E0402]"), "{refused}");
        let twin = format!("{package}model A\n  import P.*;\n  Real z = x;\nend A;\n");
        assert_eq!(check("E0402-unqualified-public", &twin), "");
    }
}

mod chapter_7_protected {
    use super::*;

    const B: &str = "model B\n  Real y = x + k;\n  parameter Real k = 1;\nprotected\n  \
                     parameter Real x(start = 1) = 1;\nend B;\n";

    #[test]
    fn a_protected_parameter_modified_in_a_component() {
        for modifier in ["x = 2", "x(start = 2)", "x.start = 2"] {
            twins(
                "E0489",
                &format!("{B}model A\n  B b({modifier});\nend A;\n"),
                &format!("{B}model A\n  B b(k = 2);\nend A;\n"),
            );
        }
    }

    #[test]
    fn a_protected_parameter_modified_in_an_extends_clause() {
        // Allowed in the base class's own arguments (spec 4.1), not inside a component.
        let c = "model C\n  B b;\nend C;\n";
        twins(
            "E0489",
            &format!("{B}{c}model A\n  extends C(b(x = 2));\nend A;\n"),
            &format!("{B}{c}model A\n  extends B(x = 2);\n  C c(b(k = 3));\nend A;\n"),
        );
    }

    #[test]
    fn a_parameter_inherited_through_a_protected_extends() {
        let base = "model Base\n  parameter Real x = 1;\n  Real y = x;\nend Base;\n";
        twins(
            "E0489",
            &format!(
                "{base}model B2\nprotected\n  extends Base;\nend B2;\nmodel A\n  B2 b(x = 2);\nend A;\n"
            ),
            &format!("{base}model B2\n  extends Base;\nend B2;\nmodel A\n  B2 b(x = 2);\nend A;\n"),
        );
    }

    #[test]
    fn a_protected_class_redeclared_from_outside() {
        let b = |section: &str| {
            format!(
                "model B\n  M m;\n{section}\n  replaceable model M\n    Real v = 1;\n  end M;\n\
                 end B;\nmodel M2\n  Real v = 2;\nend M2;\n"
            )
        };
        twins(
            "E0489",
            &format!(
                "{}model A\n  B b(redeclare model M = M2);\nend A;\n",
                b("protected")
            ),
            &format!(
                "{}model A\n  B b(redeclare model M = M2);\nend A;\n",
                b("public")
            ),
        );
    }

    #[test]
    fn a_protected_component_redeclared_public() {
        let base = "model Base\n  Real y = x;\nprotected\n  replaceable parameter Real x = 2;\nend Base;\n";
        twins(
            "E0489",
            &format!("{base}model A\n  extends Base;\n  redeclare parameter Real x = 3;\nend A;\n"),
            &format!(
                "{base}model A\n  extends Base;\nprotected\n  redeclare parameter Real x = 3;\nend A;\n"
            ),
        );
    }
}

mod chapter_5_lookup {
    use super::*;

    #[test]
    fn a_component_named_like_the_package_of_its_type() {
        let p = "package P\n  model Q\n    Real v = 1;\n  end Q;\nend P;\n";
        twins(
            "E0490",
            &format!("{p}model A\n  P.Q P;\nend A;\n"),
            // Global lookup (spec 5.3.3) and a component named like the last part are fine.
            &format!("{p}model A\n  .P.Q P;\nend A;\nmodel A2\n  P.Q Q;\nend A2;\n"),
        );
    }

    #[test]
    fn a_component_inherited_with_the_name_of_a_type() {
        let y = "model Y\n  Real v = 1;\nend Y;\n";
        twins(
            "E0490",
            &format!(
                "{y}model Base\n  Real Y = 1;\nend Base;\nmodel A\n  extends Base;\n  Y a;\nend A;\n"
            ),
            &format!(
                "{y}model Base\n  Real y = 1;\nend Base;\nmodel A\n  extends Base;\n  Y a;\nend A;\n"
            ),
        );
    }

    /// `text` is refused with E0402 (the name is unknown where it is written) and its
    /// twin, which imports the name or writes it from the top level, is accepted.
    fn stops_at_encapsulated(what: &str, text: &str, twin: &str) {
        let refused = check(&format!("E0402-{what}"), text);
        assert!(
            refused.starts_with("error[E0402]"),
            "{what}: the lookup went past the encapsulated class:\n{refused}"
        );
        assert_eq!(
            check(&format!("E0402-{what}-twin"), twin),
            "",
            "{what}: twin refused"
        );
    }

    #[test]
    fn lookup_stops_at_an_encapsulated_class() {
        let lib = "package Lib\n  constant Real x = 2;\n  constant Integer n = 3;\n  model M\n    \
                   Real v = 1;\n  end M;\nend Lib;\n";
        let cases = [
            (
                "constant",
                "constant Real y = x;",
                "constant Real y = Lib.x;",
            ),
            ("binding", "Real z = n * time;", "Real z = Lib.n * time;"),
            ("class", "M m;", "Lib.M m;"),
            ("top-level-class", "Lib.M m;", ".Lib.M m;"),
        ];
        for (what, bad, good) in cases {
            // A constant of the enclosing package and a class of it are out of reach.
            let text = format!(
                "package Lib\n  constant Real x = 2;\n  constant Integer n = 3;\n  model M\n    \
                 Real v = 1;\n  end M;\n  model A\n    encapsulated model B\n      {bad}\n    \
                 end B;\n    B b;\n  end A;\nend Lib;\n"
            );
            let twin = format!(
                "{lib}model A\n  encapsulated model B\n    import Lib;\n    {good}\n    \
                 Real r = abs(-1) + sin(0);\n  end B;\n  B b;\nend A;\n"
            );
            stops_at_encapsulated(what, &text, &twin);
        }
    }

    #[test]
    fn lookup_stops_at_an_encapsulated_class_two_levels_out() {
        let text = "model A\n  constant Real x = 2;\n  encapsulated model B\n    model C\n      \
                    constant Real y = x;\n    end C;\n    C c;\n  end B;\n  B b;\nend A;\n";
        let twin = "model A\n  constant Real x = 2;\n  encapsulated model B\n    \
                    constant Real x = 2;\n    model C\n      constant Real y = x;\n    end C;\n    \
                    C c;\n  end B;\n  B b;\nend A;\n";
        stops_at_encapsulated("two-levels", text, twin);
    }

    #[test]
    fn a_component_named_like_its_own_local_class() {
        // `M M;` declares the name twice in one class (spec 5.3.2): E0451.
        let text = "model A\n  model M\n    Real v = 1;\n  end M;\n  M M;\nend A;\n";
        assert!(check("E0451-same-name", text).starts_with("error[E0451]"));
    }
}
