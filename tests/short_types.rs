//! Short type definitions with array dimensions (spec 4.5.1, 10.1; issue 11), as the
//! Modelica Standard Library's MultiBody declares its vectors (`type Axis =
//! Modelica.Icons.TypeReal[3](each final unit = "1")`, `type Orientation = Real[3, 3]`):
//! the small models of `tests/short_types/ShortTypes.mo`, each value checked against what
//! the declarations say, and the attributes the short types carry checked in the flat model.
//! Before, each declaration of such a type was refused with E0405.

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

const FILE: &str = "tests/short_types/ShortTypes.mo";
const METHODS: [&str; 3] = ["bdf", "esdirk34", "tr-bdf2"];

/// The results of `model` simulated to 1 s with `method` (exit 0, no error).
fn simulate_with(model: &str, method: &str) -> Results {
    let class = format!("ShortTypes.{model}");
    let args = [
        "simulate", FILE, "--model", &class, "--stop", "1", "--method", method,
    ];
    let run = hydrosim(&args);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    assert!(!run.stderr.contains("error["), "{}", run.stderr);
    from_csv(&run.stdout)
}

/// The table of a CSV whose header quotes the names holding a comma (`"g[1,2]"`).
fn from_csv(text: &str) -> Results {
    let (header, rows) = text.split_once('\n').expect("a header");
    let mut names = Vec::new();
    let mut quoted = false;
    let mut name = String::new();
    for c in header.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => names.push(std::mem::take(&mut name)),
            _ => name.push(c),
        }
    }
    names.push(name);
    let table = Results::from_csv(&format!("{}\n{rows}", vec!["_"; names.len()].join(",")));
    Results {
        names,
        rows: table.rows,
    }
}

fn simulate(model: &str) -> Results {
    simulate_with(model, "bdf")
}

/// The flat Modelica text of `model`, quotes taken off the names.
fn flat(model: &str) -> String {
    let class = format!("ShortTypes.{model}");
    let run = hydrosim(&["flatten", FILE, "--model", &class]);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    run.stdout.replace('\'', "")
}

#[test]
fn a_component_of_a_short_type_with_dimensions_is_an_array() {
    let r = simulate("Component");
    let x: Vec<f64> = (1..=3).map(|k| r.last(&format!("x[{k}]"))).collect();
    assert_eq!(x, [2.0, 4.0, 6.0]);
    assert_eq!(r.last("s"), 12.0);
}

#[test]
fn dimensions_of_nested_short_types_concatenate_outermost_first() {
    // Grid = Pair[3], Pair = Real[2]: g is Real[3, 2], g[i, j] = 10 i + j.
    let r = simulate("Nested");
    for i in 1..=3 {
        for j in 1..=2 {
            let name = format!("g[{i},{j}]");
            assert_eq!(r.last(&name), (10 * i + j) as f64, "{name}");
        }
    }
    assert_eq!(
        r.last("total"),
        129.0,
        "6 elements: 10 * (1+2+3) * 2 + 3 * (1+2)"
    );
}

#[test]
fn an_array_of_components_of_a_short_type_puts_its_own_dimensions_first() {
    let r = simulate("ArrayOfShort");
    assert_eq!(r.last("a[2,2]"), 3.0);
    assert_eq!(r.last("a[2,3]"), 4.0);
    assert_eq!((r.last("n1"), r.last("n2")), (1.0, 5.0));
}

#[test]
fn a_matrix_short_type_keeps_rows_and_columns() {
    let r = simulate("Matrix");
    assert_eq!(r.last("det"), -2.0);
    assert_eq!((r.last("y[1]"), r.last("y[2]")), (3.0, 7.0));
}

#[test]
fn a_size_in_a_short_type_is_read_where_the_type_is_written() {
    let r = simulate("SizeFromPackage");
    assert_eq!(r.last("n"), 4.0, "Sizes.n");
    assert_eq!(r.last("r[4]"), 0.5);
}

#[test]
fn attributes_of_short_types_reach_each_element() {
    let text = flat("Attributes");
    for line in [
        "Real p[1](unit = \"m\", start = 1, fixed = true);",
        "Real p[2](unit = \"m\", start = 2, fixed = true);",
        "Real b[1](unit = \"N\", max = 5);",
        "Real b[2](unit = \"N\", max = 7);",
        "discrete Integer q[2](min = 1, max = 3) = 2;",
        "Real n[2](unit = \"1\") = -1;",
    ] {
        assert!(text.contains(line), "{line} missing in\n{text}");
    }
    let nested = flat("Nested");
    assert!(
        nested.contains("Real g[3,2](unit = \"m\", min = -10);"),
        "{nested}"
    );
}

#[test]
fn start_values_from_a_short_type_modifier_start_each_state() {
    for method in METHODS {
        let r = simulate_with("Attributes", method);
        for (k, start) in [(1, 1.0), (2, 2.0)] {
            let p = r.last(&format!("p[{k}]"));
            let exact = start * (-1.0f64).exp();
            assert!(
                (p - exact).abs() < 1e-4 * start,
                "{method}: p[{k}] = {p}, exact {exact}"
            );
        }
    }
}

#[test]
fn functions_take_and_give_short_types_with_dimensions() {
    let r = simulate("InFunction");
    let c: Vec<f64> = (1..=3).map(|k| r.last(&format!("c[{k}]"))).collect();
    assert_eq!(c, [0.0, 0.0, 1.0], "{{1, 0, 0}} x {{0, 1, 0}}");
    assert_eq!(
        r.last("z"),
        1.0,
        "{{0, 1, 0}} x {{0, 0, 1}} evaluated when compiling"
    );
}

#[test]
fn record_fields_of_short_types_with_dimensions() {
    let r = simulate("InRecord");
    assert_eq!(r.last("len"), 3.0);
    assert_eq!(r.last("body.r[3]"), 2.0);
    assert_eq!(r.last("mass"), 7.0, "3 + 2 + 2 + 0");
}

#[test]
fn each_on_an_array_element_of_an_array_of_components_gives_the_whole_value() {
    let r = simulate("EachOfArrays");
    assert_eq!(
        r.last("y"),
        11.0,
        "widthDirection[2] = 1, w[3] = 1, widthDirection[1] = 0"
    );
}

#[test]
fn a_short_connector_type_with_dimensions_is_refused_by_name() {
    let run = hydrosim(&["flatten", FILE, "--model", "ShortTypes.Refused"]);
    assert!(!run.ok);
    assert_eq!(error_codes(&run.stderr), ["E0405"], "{}", run.stderr);
    assert!(
        run.stderr.contains(
            "array dimensions in a short definition of a record, connector or model type"
        ),
        "{}",
        run.stderr
    );
}
