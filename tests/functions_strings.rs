//! The C functions of the MSL's `ModelicaStrings` and `ModelicaInternal` run natively (issue
//! 11): `Modelica.Utilities.Strings` and `Streams` through self-contained copies of their
//! declarations (`tests/functions/Strings.mo`, CI has no MSL) and through the MSL itself when
//! it is on `MODELICAPATH` (skipped otherwise). Expected values are those the MSL documents
//! (`hashString("this is a test") = 1827717433`, `substring("This is line 111", 9, 12) =
//! "line"`, ...).

#[path = "common/results.rs"]
mod results;
use results::Results;

#[path = "common/binary.rs"]
mod binary;
use binary::{hydrosim, msl_root};

const STRINGS: &str = "tests/functions/Strings.mo";

fn simulate(file: &str, model: &str) -> Results {
    let run = hydrosim(&["simulate", file, "--model", model]);
    assert!(run.ok, "{model} failed:\n{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// Whether the array `name` has one element (its check held) and not two.
fn held(r: &Results, name: &str) -> bool {
    has(r, &format!("{name}[1]")) && !has(r, &format!("{name}[2]"))
}

fn has(r: &Results, column: &str) -> bool {
    r.names.iter().any(|n| n == column)
}

#[test]
fn string_functions_give_the_documented_values() {
    // Each check of Strings.Values is an array size (a value computed when compiling):
    // okN[1] alone when it holds. The checks: length 16, substring "line" and "", Less,
    // Equal case-blind, Greater, isEqual, the two documented hashes, the scanned second
    // number, scanInteger's and skipWhiteSpace's next indices.
    let r = simulate(STRINGS, "Strings.Values");
    for k in 1..=12 {
        assert!(
            held(&r, &format!("ok{k}")),
            "check {k} of Strings.Values fails"
        );
    }
}

#[test]
fn scans_return_their_next_index_and_fail_without_moving() {
    let r = simulate(STRINGS, "Strings.Scans");
    assert!(
        held(&r, "ok"),
        "the scans of Strings.Scans do not give their documented results"
    );
}

#[test]
fn reading_a_missing_file_is_an_error_naming_it() {
    let run = hydrosim(&["simulate", STRINGS, "--model", "Strings.MissingFile"]);
    assert!(!run.ok, "accepted:\n{}", run.stdout);
    assert!(run.stderr.contains("error[E0341]"), "{}", run.stderr);
    assert!(
        run.stderr.contains("hydrosim-missing.txt"),
        "{}",
        run.stderr
    );
}

#[test]
fn the_msl_string_functions_run_through_the_library() {
    let Some(root) = msl_root() else {
        return;
    };
    let dir = std::env::temp_dir().join(format!("hydrosim-strings-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("UseStrings.mo");
    std::fs::write(
        &file,
        "model UseStrings\n  import Modelica.Utilities.Strings;\n  \
         Real ok1[if Strings.length(\"hydraulic\") == 9 then 1 else 2] = {1};\n  \
         Real ok2[if Strings.hashString(\"this is a test\") == 1827717433 then 1 else 2] = {1};\n  \
         Real ok3[if Strings.compare(\"ABC\", \"abd\", false) == Modelica.Utilities.Types.Compare.Less then 1 else 2] = {1};\n  \
         Real ok4[if Strings.scanReal(\"  -2.5e3 rest\") == -2500 then 1 else 2] = {1};\n  \
         Real ok5[if Strings.find(\"a pump and a pump\", \"pump\", 4) == 14 then 1 else 2] = {1};\n  \
         Real ok6[if Strings.isEqual(Strings.substring(\"This is line 111\", 9, 12), \"line\") then 1 else 2] = {1};\n  \
         Real ok7[if Strings.length(Strings.repeat(3, \"ab\")) == 6 then 1 else 2] = {1};\n  \
         annotation(experiment(StopTime = 1));\nend UseStrings;\n",
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args(["simulate", file.to_str().unwrap(), "--model", "UseStrings"])
        .env("MODELICAPATH", root)
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let r = Results::from_csv(&String::from_utf8_lossy(&out.stdout));
    for k in 1..=7 {
        assert!(
            held(&r, &format!("ok{k}")),
            "check {k} through the MSL fails"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn print_appends_lines_to_the_file_named_once_per_call() {
    let dir = std::env::temp_dir().join(format!("hydrosim-print-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let model = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(STRINGS);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args([
            "simulate",
            model.to_str().unwrap(),
            "--model",
            "Strings.Printing",
        ])
        .current_dir(&dir)
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let written = std::fs::read_to_string(dir.join("hydrosim-print-test.txt")).unwrap();
    assert_eq!(written, "first line\nx = 2.5\n");
    let r = Results::from_csv(&String::from_utf8_lossy(&out.stdout));
    assert!(
        has(&r, "n[2]") && !has(&r, "n[3]"),
        "countLines after two prints is not 2"
    );
    std::fs::remove_dir_all(&dir).ok();
}
