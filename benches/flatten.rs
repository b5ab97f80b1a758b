//! Flattening speed on a generated circuit: `cargo bench --bench flatten`.
//!
//! A chain of N orifice/volume pairs between a supply and a tank (N = 5,000 gives 10,000
//! components, plus the last orifice into the tank and the two sources). Prints the time to
//! parse, and to instantiate and flatten, next to a reference measured in the same run (the
//! time to clone the flat model), and the flat model's size. Goal (issue 3): a
//! 10,000-component circuit flattens in < 1 s.

use std::hint::black_box;
mod common;

use common::{TempModel, best_of, circuit};

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::LibraryOptions;

fn main() {
    let pairs: usize = std::env::var("PAIRS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5_000);
    let file = TempModel::new("Gen.mo", &circuit(pairs));
    let (path, target) = (&file.path, file.target());
    let mut model = None;
    let total = best_of(3, || {
        let mut report = Report::new();
        model = report.flatten(target, Some("Gen.Circuit"), &LibraryOptions::default());
        assert!(!report.has_errors(), "{}", report.render());
    });
    let model = model.unwrap();
    let parse = best_of(3, || {
        let text = std::fs::read_to_string(path).unwrap();
        black_box(hydrosim::syntax::parse(&text, 0).unwrap());
    });
    let clone = best_of(3, || {
        black_box(model.clone());
    });
    println!(
        "circuit: {} components, {} flat variables, {} equations",
        2 * pairs + 3,
        model.variables.len(),
        model.equations.len()
    );
    println!(
        "parse:                       {:>8.1} ms",
        parse.as_secs_f64() * 1e3
    );
    println!(
        "load + instantiate + flatten: {:>7.1} ms (includes the parse)",
        total.as_secs_f64() * 1e3
    );
    println!(
        "reference (clone flat model): {:>7.1} ms; ratio {:.1}",
        clone.as_secs_f64() * 1e3,
        total.as_secs_f64() / clone.as_secs_f64()
    );
    println!(
        "goal < 1 s for 10,000 components: {}",
        if total.as_secs_f64() < 1.0 {
            "met"
        } else {
            "NOT met"
        }
    );
}
