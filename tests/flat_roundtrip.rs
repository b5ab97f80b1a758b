//! `hydrosim flatten` prints valid Modelica that hydrosim reads back as the same model
//! (issue 11): for every shipped experiment of `models/HBC030` and `models/HPD`, the flat
//! text parses, flattens again to the same declarations and equations, and simulates (a
//! short run through the first switching periods) to the same numbers as the experiment
//! itself, column by column (the flat names are quoted identifiers: `'hbc.port.p'`).

use std::path::Path;

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::hydrosim;

/// The experiments: every class of `models/*/Experiments` but the partial drives.
fn experiments() -> Vec<String> {
    let mut out = Vec::new();
    for rig in ["HBC030", "HPD"] {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("models/{rig}/Experiments"));
        let mut names: Vec<String> = std::fs::read_dir(&dir)
            .expect("experiments folder")
            .filter_map(|e| {
                let name = e.ok()?.file_name().into_string().ok()?;
                let class = name.strip_suffix(".mo")?.to_string();
                (class != "package" && !class.starts_with("Partial")).then_some(class)
            })
            .collect();
        names.sort();
        out.extend(names.into_iter().map(|c| format!("{rig}.Experiments.{c}")));
    }
    out
}

fn flat_text(args: &[&str]) -> String {
    let run = hydrosim(&[&["flatten"], args].concat());
    assert!(run.ok, "flatten {args:?} failed:\n{}", run.stderr);
    run.stdout
}

/// A run of `args` to 20 ms, every millisecond.
fn short_run(args: &[&str]) -> Results {
    let grid = ["--stop", "0.02", "--interval", "0.001"];
    let run = hydrosim(&[&["simulate"], args, &grid].concat());
    assert!(run.ok, "simulate {args:?} failed:\n{}", run.stderr);
    Results::from_csv(&run.stdout)
}

fn sorted_lines(text: &str) -> Vec<&str> {
    let mut lines: Vec<&str> = text.lines().collect();
    lines.sort();
    lines
}

/// Flattens `class` (of the file `source`, or of the library when it is `None`), reads
/// the flat text back and checks it flattens to the same lines and simulates to the same
/// numbers.
fn reads_back(dir: &Path, class: &str, source: Option<&str>) {
    let model: Vec<&str> = match source {
        None => vec![class],
        Some(file) => vec![file, "--model", class],
    };
    let text = flat_text(&model);
    hydrosim::syntax::parse(&text, 0).unwrap_or_else(|e| panic!("{class}: {e:?}"));
    let file = dir.join(format!("{class}.mo"));
    std::fs::write(&file, &text).unwrap();
    let file = file.to_str().unwrap();
    let quoted = format!("'{class}'");
    let again = flat_text(&[file, "--model", &quoted]);
    assert_eq!(
        sorted_lines(&again),
        sorted_lines(&text),
        "{class}: flattened again"
    );
    let original = short_run(&model);
    let back = short_run(&[file, "--model", &quoted]);
    let names: Vec<String> = back
        .names
        .iter()
        .map(|n| n.trim_matches('\'').into())
        .collect();
    assert_eq!(names, original.names, "{class}: the columns");
    assert_eq!(back.rows, original.rows, "{class}: the numbers");
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hydrosim-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn every_experiment_reads_back_from_its_flat_text_and_simulates_the_same() {
    let dir = scratch("flat-experiments");
    let list = experiments();
    assert!(list.len() >= 10, "{list:?}");
    for class in &list {
        reads_back(&dir, class, None);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Functions the experiments do not call: a specialisation with its inputs reordered for
/// named arguments, the one-field variants of functions returning (nested) records and the
/// records they use, an if-expression decided when compiling.
#[test]
fn functions_of_every_kind_read_back_the_same() {
    let dir = scratch("flat-functions");
    for (file, class) in [
        ("tests/calls/Named.mo", "Named.Calls"),
        ("tests/calls/Sized.mo", "Sized.Picked"),
        ("tests/records/Values.mo", "Values.CallBinding"),
        ("tests/flatten/Records.mo", "Records.NotARecordValue"),
    ] {
        reads_back(&dir, class, Some(file));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn names_that_are_not_identifiers_are_quoted_in_the_flat_text() {
    let text = flat_text(&["HPD.Experiments.GainStep"]);
    assert!(text.contains("model 'HPD.Experiments.GainStep'"), "{text}");
    assert!(text.contains("Real 'drive.load.s'"), "{text}");
    assert!(text.contains("function 'HydroSim."), "{text}");
    assert!(!text.contains("\n  flow "), "{text}");
    assert!(
        text.contains("annotation(experiment(StartTime = 0.0, StopTime = 3.0"),
        "{text}"
    );
}
