//! Purity (spec 12.3), issue 11: an impure function called from a pure function (E0492) or
//! in an equation outside when-clauses and initial sections (E0493) is refused; the valid
//! twins (a when-equation, a parameter binding, `pure(...)`, an initial equation, an impure
//! caller) run. Models: `tests/functions/Purity.mo`.

#[path = "common/binary.rs"]
mod binary;
use binary::{error_codes, hydrosim};

const PURITY: &str = "tests/functions/Purity.mo";

fn codes(model: &str) -> Vec<String> {
    let run = hydrosim(&["flatten", PURITY, "--model", model]);
    assert!(!run.ok, "{model} was accepted:\n{}", run.stdout);
    error_codes(&run.stderr)
}

#[test]
fn an_impure_call_in_an_equation_is_refused() {
    assert_eq!(codes("Purity.InEquation"), ["E0493"]);
    assert_eq!(codes("Purity.InBinding"), ["E0493"]);
}

#[test]
fn a_pure_function_calling_an_impure_one_is_refused() {
    assert_eq!(codes("Purity.FromPure"), ["E0492"]);
}

#[test]
fn impure_calls_where_the_spec_allows_them_run() {
    for model in ["Purity.InWhen", "Purity.InInitial"] {
        let run = hydrosim(&["simulate", PURITY, "--model", model]);
        assert!(run.ok, "{model} failed:\n{}", run.stderr);
    }
}
