//! Every class of HydroSim at once: it instantiates and is locally balanced, every example
//! is simulated by a test, every class and parameter is documented.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

/// A class of the library: its full name and the names of its Real inputs.
struct LibraryClass {
    name: String,
    inputs: Vec<String>,
}

/// Every non-partial model and block declared in the files of stdlib/HydroSim, with its
/// Real inputs (declared as `Interfaces.RealInput x` or inherited from SISO / SI2SO).
fn library_classes() -> Vec<LibraryClass> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("stdlib/HydroSim");
    let mut classes = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "mo"))
        .collect();
    files.sort();
    for path in files {
        let package = path.file_stem().unwrap().to_str().unwrap().to_string();
        if package == "package" {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let mut current: Option<LibraryClass> = None;
        for line in text.lines() {
            // Classes of a package file are declared at two spaces of indentation, their
            // elements at four.
            if let Some(rest) = line.strip_prefix("  ")
                && !rest.starts_with(' ')
            {
                let mut words = rest.split_whitespace();
                let kind = words.next().unwrap_or_default();
                if matches!(kind, "model" | "block") {
                    let name = words.next().unwrap();
                    current = Some(LibraryClass {
                        name: format!("HydroSim.{package}.{name}"),
                        inputs: Vec::new(),
                    });
                } else if kind == "end"
                    && let Some(class) = current.take()
                {
                    classes.push(class);
                }
                continue;
            }
            let Some(class) = current.as_mut() else {
                continue;
            };
            let t = line.trim_start();
            if t.starts_with("extends Interfaces.SISO") {
                class.inputs.push("u".into());
            } else if t.starts_with("extends Interfaces.SI2SO") {
                class.inputs.extend(["u1".into(), "u2".into()]);
            } else if let Some(rest) = t.strip_prefix("Interfaces.RealInput ") {
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                class.inputs.push(name);
            }
        }
    }
    classes
}

/// Instantiates `model W  CLASS c(inputs = 0); end W;` and returns the errors that are not
/// the expected global imbalance of an open component: every instantiation error except an
/// E0411 whose list of not locally balanced components is empty. (A component alone has free
/// connector potentials, e.g. an unconnected port pressure, so the wrapper is not globally
/// balanced; spec 4.7 asks for local balance, which hydrosim reports per component.)
fn local_balance_errors(
    library: &mut hydrosim::library::Library,
    report: &mut Report,
    class: &str,
    inputs: &[String],
) -> Vec<String> {
    use hydrosim::instantiate::{InstErrorKind, instantiate};
    let bindings: Vec<String> = inputs.iter().map(|i| format!("{i} = 0")).collect();
    let modifier = if bindings.is_empty() {
        String::new()
    } else {
        format!("({})", bindings.join(", "))
    };
    let wrapper = format!("model W\n  {class} c{modifier};\nend W;\n");
    let ids = library.load_source(&format!("<check {class}>"), &wrapper, &mut report.sources);
    assert_eq!(ids.len(), 1, "{wrapper}");
    match instantiate(library, ids[0]) {
        Ok(_) => Vec::new(),
        Err(errors) => errors
            .iter()
            .filter(|e| !matches!(&e.kind, InstErrorKind::Unbalanced { culprits, .. } if culprits.is_empty()))
            .map(|e| format!("{}: {:?}", e.code(), e.kind))
            .collect(),
    }
}

#[test]
fn every_library_class_instantiates_and_is_locally_balanced() {
    use hydrosim::library::{Library, LibraryPath};
    let classes = library_classes();
    assert!(classes.len() >= 50, "only {} classes found", classes.len());
    let mut report = Report::new();
    let mut library = Library::new(LibraryPath::new(&[], None));
    assert!(library.load_top("HydroSim", &mut report.sources).is_some());
    // The check must be able to fail: a block with an equation too few is caught.
    let bad =
        "block Bad\n  input Real u;\n  output Real y;\n  Real z;\nequation\n  y = u;\nend Bad;\n";
    library.load_source("<bad>", bad, &mut report.sources);
    assert!(!local_balance_errors(&mut library, &mut report, "Bad", &["u".into()]).is_empty());
    let mut failures = Vec::new();
    for class in &classes {
        // Instantiated by name, as `hydrosim flatten` and `hydrosim check` do.
        let mut by_name = Report::new();
        by_name.flatten(&class.name, None, &LibraryOptions::default());
        let unexpected: Vec<_> = by_name
            .diagnostics
            .iter()
            .filter(|d| d.code.as_deref() != Some("E0411"))
            .collect();
        if !unexpected.is_empty() {
            failures.push(format!("{}:\n{}", class.name, by_name.render()));
        }
        let errors = local_balance_errors(&mut library, &mut report, &class.name, &class.inputs);
        if !errors.is_empty() {
            failures.push(format!(
                "{} (inputs {:?}): {errors:?}",
                class.name, class.inputs
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The examples are closed circuits: they must be globally balanced as well.
    for class in classes
        .iter()
        .filter(|c| c.name.starts_with("HydroSim.Examples."))
    {
        let mut r = Report::new();
        assert!(
            r.flatten(&class.name, None, &LibraryOptions::default())
                .is_some(),
            "{}",
            r.render()
        );
    }
}

#[test]
fn every_example_is_simulated_by_a_test_and_every_component_is_in_an_example() {
    // Each example of HydroSim.Examples is named by a test file under tests/ (as the class
    // simulated, or extended by the model a test simulates), so none is left out of CI.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut tests = String::new();
    let mut dirs = vec![root.join("tests")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                tests.push_str(&std::fs::read_to_string(&path).unwrap());
            }
        }
    }
    let examples: Vec<_> = library_classes()
        .into_iter()
        .filter_map(|c| {
            c.name
                .strip_prefix("HydroSim.Examples.")
                .map(str::to_string)
        })
        .collect();
    assert!(examples.len() >= 40, "{} examples", examples.len());
    let named = |name: &str| {
        let full = format!("HydroSim.Examples.{name}");
        tests.match_indices(&full).any(|(i, _)| {
            let next = tests[i + full.len()..].chars().next();
            next.is_none_or(|c| !(c.is_alphanumeric() || c == '_'))
        })
    };
    let missing: Vec<_> = examples.iter().filter(|e| !named(e)).collect();
    assert!(
        missing.is_empty(),
        "examples no test simulates: {missing:?}"
    );
    // And every component is part of some example, so each one initializes from its
    // defaults and simulates in a closed circuit.
    let circuits = std::fs::read_to_string(root.join("stdlib/HydroSim/Examples.mo")).unwrap();
    let unused: Vec<_> = library_classes()
        .into_iter()
        .filter(|c| !c.name.starts_with("HydroSim.Examples."))
        .filter(|c| {
            let local = c.name.trim_start_matches("HydroSim.");
            !circuits.match_indices(local).any(|(i, _)| {
                let before = circuits[..i].chars().next_back();
                let after = circuits[i + local.len()..].chars().next();
                before.is_some_and(|b| !(b.is_alphanumeric() || b == '_' || b == '.'))
                    && after.is_some_and(|a| a == ' ' || a == '(')
            })
        })
        .map(|c| c.name)
        .collect();
    assert!(unused.is_empty(), "components no example uses: {unused:?}");
}

#[test]
fn every_class_and_parameter_has_a_description_units_and_every_class_documentation() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("stdlib/HydroSim");
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "mo") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            let t = line.trim_start();
            let is_class = [
                "model ",
                "block ",
                "record ",
                "function ",
                "connector ",
                "package ",
            ]
            .iter()
            .any(|k| t.starts_with(k) || t.starts_with(&format!("partial {k}")));
            let is_param = t.starts_with("parameter ") || t.starts_with("final parameter ");
            if (is_class || is_param) && !t.contains('"') {
                panic!("{}:{}: no description string: {t}", path.display(), n + 1);
            }
            // Units on every quantity: a plain `Real` declaration must carry a unit (the
            // physical ones use the Units types). Blocks are exempt: their signals are
            // generic, dimensionless by default.
            let declares_real = ["Real ", "parameter Real ", "final parameter Real "]
                .iter()
                .any(|k| t.starts_with(k));
            let in_blocks = path.file_name().is_some_and(|f| f == "Blocks.mo");
            if declares_real && !in_blocks && !t.contains("unit =") {
                panic!("{}:{}: a Real without a unit: {t}", path.display(), n + 1);
            }
        }
        // Every long class definition ends with a Documentation annotation before its `end`.
        let classes = text
            .lines()
            .filter(|l| {
                let t = l.trim_start();
                [
                    "model ",
                    "block ",
                    "record ",
                    "function ",
                    "package ",
                    "partial model ",
                    "partial block ",
                ]
                .iter()
                .any(|k| t.starts_with(k))
                    || (t.starts_with("connector ") && !t.contains('='))
            })
            .count();
        let docs = text.matches("Documentation(info").count();
        assert_eq!(
            docs,
            classes,
            "{}: {docs} Documentation annotations for {classes} classes",
            path.display()
        );
    }
}
