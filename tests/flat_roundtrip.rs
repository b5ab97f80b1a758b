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

#[test]
fn every_experiment_reads_back_from_its_flat_text_and_simulates_the_same() {
    let dir = std::env::temp_dir().join(format!("hydrosim-flat-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let list = experiments();
    assert!(list.len() >= 10, "{list:?}");
    for class in &list {
        let text = flat_text(&[class]);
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
        let original = short_run(&[class]);
        let back = short_run(&[file, "--model", &quoted]);
        let names: Vec<String> = back
            .names
            .iter()
            .map(|n| n.trim_matches('\'').into())
            .collect();
        assert_eq!(names, original.names, "{class}: the columns");
        assert_eq!(back.rows, original.rows, "{class}: the numbers");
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
