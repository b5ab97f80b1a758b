//! docs/library.md is the text `hydrosim doc HydroSim` generates from the library's
//! description strings and Documentation annotations, and the library lacks none of them
//! (`hydrosim doc --check`). The check itself is shown to fail on a library that lacks them.

use std::path::{Path, PathBuf};
use std::process::Command;

use hydrosim::docgen::{Unit, document_named};
use hydrosim::pipeline::LibraryOptions;

fn crate_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn docs_library_md_is_the_generated_text() {
    let doc = document_named("HydroSim", &LibraryOptions::default()).expect("HydroSim documents");
    let generated = doc.markdown();
    let path = crate_dir().join("docs/library.md");
    let written = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        written == generated,
        "docs/library.md is not the generated text: run \
         `target/debug/hydrosim doc HydroSim -o docs/library.md`"
    );
}

#[test]
fn every_class_parameter_and_connector_is_described_with_units() {
    let doc = document_named("HydroSim", &LibraryOptions::default()).unwrap();
    let problems: Vec<String> = doc.problems().iter().map(|p| p.to_string()).collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    // Every package of the library is documented, each class once.
    let names: Vec<&str> = doc
        .packages
        .iter()
        .map(|p| p.doc.full_name.as_str())
        .collect();
    for package in ["HydroSim.Units", "HydroSim.Valves", "HydroSim.Examples"] {
        assert!(names.contains(&package), "{names:?}");
    }
}

#[test]
fn units_come_from_the_types_and_inherited_members_are_listed() {
    let doc = document_named("HydroSim", &LibraryOptions::default()).unwrap();
    let class = |name: &str| {
        doc.packages
            .iter()
            .flat_map(|p| &p.classes)
            .find(|c| c.full_name == name)
            .unwrap_or_else(|| panic!("{name} not documented"))
            .clone()
    };
    let valve = class("HydroSim.Valves.SwitchingValve");
    let q_n = valve.parameters.iter().find(|p| p.name == "Q_N").unwrap();
    // Units.VolumeFlowRate = Real(final unit = "m3/s", displayUnit = "l/min").
    let want = Unit::Given {
        unit: "m3/s".into(),
        display: Some("l/min".into()),
    };
    assert_eq!(q_n.unit, want);
    // The ports come from Interfaces.PartialTwoPort.
    let port = valve
        .connectors
        .iter()
        .find(|c| c.name == "port_a")
        .unwrap();
    assert_eq!(
        port.inherited_from.as_deref(),
        Some("HydroSim.Interfaces.PartialTwoPort")
    );
    // A block's generic signal parameter has no unit and is not reported for it.
    let gain = class("HydroSim.Blocks.Gain");
    let k = gain.parameters.iter().find(|p| p.name == "k").unwrap();
    assert_eq!(k.unit, Unit::Missing);
}

/// A user library with one class of each kind of defect.
const DEFECTIVE: &str = r#"package Defective
  model NoDoc
    parameter Real x = 1 "A length without a unit";
    parameter Real y(unit = "m") = 2;
    Port port;
  end NoDoc;

  connector Port "A port"
    Real p(unit = "Pa") "Pressure";
    flow Real q(unit = "m3/s") "Flow";
    annotation(Documentation(info = "<html><p>A port.</p></html>"));
  end Port;

  block Signals "Generic signals need no unit"
    parameter Real k = 1 "Gain";
    annotation(Documentation(info = "<html><p>y = k.</p></html>"));
  end Signals;
  annotation(Documentation(info = "<html><p>Defects.</p></html>"));
end Defective;
"#;

/// A fresh folder holding `Defective.mo`, one per test (`tag`).
fn defective_library(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hydrosim-docs-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("Defective.mo"), DEFECTIVE).unwrap();
    dir
}

#[test]
fn the_check_reports_each_missing_description_unit_and_documentation() {
    let dir = defective_library("api");
    let options = LibraryOptions {
        lib_dirs: vec![dir.clone()],
        modelicapath: None,
    };
    let doc = document_named("Defective", &options).unwrap();
    let problems: Vec<String> = doc.problems().iter().map(|p| p.to_string()).collect();
    assert_eq!(
        problems,
        [
            "Defective: no description string on the class",
            "Defective.NoDoc: no description string on the class",
            "Defective.NoDoc: no Documentation(info = ...) annotation",
            "Defective.NoDoc: parameter `x` is a Real without a unit",
            "Defective.NoDoc: parameter `y` has no description string",
            "Defective.NoDoc: `port` has no description string",
        ]
    );
    let _ = std::fs::remove_dir_all(dir);
}

fn hydrosim(args: &[&str], lib: Option<&Path>) -> (i32, String) {
    let mut command = Command::new(env!("CARGO_BIN_EXE_hydrosim"));
    command.args(args).env_remove("MODELICAPATH");
    if let Some(lib) = lib {
        command.arg("--lib").arg(lib);
    }
    let out = command.output().expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (out.status.code().unwrap_or(-1), stderr)
}

#[test]
fn the_doc_command_checks_and_fails_on_missing_documentation() {
    let (code, stderr) = hydrosim(&["doc", "HydroSim", "--check"], None);
    assert_eq!(code, 0, "{stderr}");
    assert!(stderr.contains(": 0 missing"), "{stderr}");
    let dir = defective_library("cli");
    let (code, stderr) = hydrosim(&["doc", "Defective", "--check"], Some(&dir));
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("Defective.NoDoc: parameter `x` is a Real without a unit"));
    assert!(stderr.contains(": 6 missing"), "{stderr}");
    let _ = std::fs::remove_dir_all(dir);
    let (code, stderr) = hydrosim(&["doc", "NoSuchPackage"], None);
    assert_eq!(code, 1, "{stderr}");
}

#[test]
fn the_readme_comparison_table_has_the_generated_component_counts() {
    let doc = document_named("HydroSim", &LibraryOptions::default()).unwrap();
    let readme = std::fs::read_to_string(crate_dir().join("stdlib/README.md")).unwrap();
    let table = readme
        .split("### Compared with OpenHydraulics and Hopsan")
        .nth(1)
        .expect("the comparison section");
    let mut rows = 0;
    for package in &doc.packages[1..] {
        let (components, _) = package.counts();
        if components == 0 {
            continue;
        }
        let name = package.doc.full_name.trim_start_matches("HydroSim.");
        let row = format!("| `{name}` | {components} |");
        assert!(
            table.contains(&row),
            "stdlib/README.md lacks the row `{row}`"
        );
        rows += 1;
    }
    assert!(rows >= 10, "{rows} packages with components");
}

#[test]
fn bad_input_to_the_doc_command_is_an_error_not_a_panic() {
    // A class that is not a package.
    let (code, stderr) = hydrosim(&["doc", "HydroSim.Blocks.PT2"], None);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("is not a package"), "{stderr}");
    // A file that cannot be written.
    let (code, stderr) = hydrosim(&["doc", "HydroSim", "-o", "/nonexistent/dir/x.md"], None);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("cannot write"), "{stderr}");
    // A package that does not parse: its syntax error, rendered.
    let dir = std::env::temp_dir().join(format!("hydrosim-docs-broken-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("Broken.mo"),
        "package Broken\n  model M\n    Real x\n  end M;\nend Broken;\n",
    )
    .unwrap();
    let (code, stderr) = hydrosim(&["doc", "Broken"], Some(&dir));
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("error[E01"), "{stderr}");
    let _ = std::fs::remove_dir_all(dir);
}
