//! One insta snapshot per error code (`error_codes__E0304.snap`), rendered as `hydrosim
//! check`, `flatten` and `simulate` print it (`Report::render`). Where one file produces
//! the code, the snapshot is of the catalogue's example; codes that need a library tree, a
//! command-line option or bytes an example cannot hold are produced by the special cases
//! below. `every_code_has_a_snapshot` fails for a code with neither, so no code is added
//! without one. Paths are shown relative to a scratch directory, so snapshots are stable.

use std::io::Write;
use std::path::{Path, PathBuf};

use hydrosim::diagnostics::Report;
use hydrosim::diagnostics::catalogue::CATALOGUE;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};

/// Codes produced by the special cases of this file, not by a catalogue example.
const SPECIAL: &[&str] = &[
    "E0001", "E0111", "E0112", "E0201", "E0202", "E0203", "E0204", "E0205", "E0206", "E0207",
    "E0208", "E0209", "E0210", "E0211", "E0212", "E0401", "E0521", "E0522", "E0523", "E0536",
    // Sweep and plot errors: produced and snapshotted by tests/sweep.rs and tests/plot.rs.
    "E0601", "E0602", "E0603", "E0604", "E0605", "E0610", "E0611", "E0612",
];

/// Codes in the catalogue that no input produces, and why.
const EXCEPTIONS: &[(&str, &str)] = &[
    (
        "E0339",
        "no environment of the evaluator reports cycles itself: instantiation reports \
         parameter bindings that need each other as E0413",
    ),
    (
        "E0412",
        "no longer shown: evaluation failures are reported with the evaluator's code \
         (E0301-E0340)",
    ),
    (
        "E0520",
        "an internal compiler error: compiling the sorted equations to tapes failed, a bug \
         in hydrosim that no known model produces",
    ),
    (
        "E0539",
        "a panic inside the solver library: no known model produces one; the guard is tested \
         with a model whose right-hand side panics (src/solve/tests.rs)",
    ),
];

/// The codes this file must snapshot: all of the catalogue's.
fn covered_codes() -> impl Iterator<Item = &'static hydrosim::diagnostics::catalogue::Explanation> {
    CATALOGUE.iter().copied()
}

#[test]
fn every_code_has_a_snapshot() {
    let codes: Vec<&str> = CATALOGUE.iter().map(|e| e.code).collect();
    for code in SPECIAL.iter().chain(EXCEPTIONS.iter().map(|(c, _)| c)) {
        assert!(codes.contains(code), "{code} is not in the catalogue");
    }
    for entry in covered_codes() {
        let ways = [
            !entry.example.is_empty(),
            SPECIAL.contains(&entry.code),
            EXCEPTIONS.iter().any(|(c, _)| *c == entry.code),
        ];
        assert_eq!(
            ways.iter().filter(|w| **w).count(),
            1,
            "{}: give it a catalogue example, or a special case in tests/error_codes.rs \
             (example, special, exception: {ways:?})",
            entry.code
        );
    }
}

/// A scratch directory for files of one case; paths in the output are shown relative to it.
struct Scratch(PathBuf);

impl Scratch {
    fn new(code: &str) -> Scratch {
        let dir =
            std::env::temp_dir().join(format!("hydrosim-codes-{code}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }

    fn write(&self, rel: &str, bytes: &[u8]) -> PathBuf {
        let path = self.0.join(rel);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, bytes).unwrap();
        path
    }

    fn path(&self, rel: &str) -> PathBuf {
        self.0.join(rel)
    }

    /// `text` with the scratch directory's path taken out.
    fn shown(&self, text: &str) -> String {
        text.replace(&format!("{}/", self.0.display()), "")
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Checks that the first error is `code` and snapshots the output under the code's name.
fn snapshot(code: &str, rendered: &str) {
    let first = rendered.lines().next().unwrap_or_default();
    // A warning's code (E0473) is rendered `warning[...]`.
    let shown = |level: &str| first.starts_with(&format!("{level}[{code}]"));
    assert!(
        shown("error") || shown("warning"),
        "{code}: the first error is not {code}:\n{rendered}"
    );
    insta::assert_snapshot!(code, rendered);
}

/// An example as the command that reports its stage prints it: syntax errors as `hydrosim
/// check` (parse), evaluation and instantiation errors as `hydrosim check`, structural
/// errors as `hydrosim flatten --emit blt` (the analysis `simulate` runs first).
fn render_example(code: &str, text: &str) -> String {
    let mut report = Report::new();
    if code < "E0300" {
        report.parse_source(&format!("{code}.mo"), text);
        return report.render();
    }
    let scratch = Scratch::new(code);
    let path = scratch.write(&format!("{code}.mo"), text.as_bytes());
    let options = LibraryOptions::default();
    if code < "E0500" {
        report.check_file(&path, &options).unwrap();
    } else if let Some(flat) = report.flatten(path.to_str().unwrap(), None, &options) {
        if code < "E0520" {
            report.analyse(&flat);
        } else {
            // Run options and run failures: as `hydrosim simulate` prints them.
            report.simulate(flat, &SimulateOptions::default(), &mut std::io::sink());
        }
    }
    let shown = scratch.shown(&report.render());
    if code >= RUN_FAILURES {
        redact_run_values(&shown)
    } else {
        shown
    }
}

/// The first code of a failure during the run (E0530-E0539).
const RUN_FAILURES: &str = "E0530";

/// A run failure's text with the numbers the run produced (the instant, a step size, a
/// residual, the values the equation read) replaced by `[value]`: they depend on the
/// integrator's steps, so a snapshot would only store what one run gave. The instants are
/// asserted against their analytic values in `run_failures_stop_at_the_analytic_instant`.
/// Source lines (`8 |   q = k * p / opening;`) are kept as they are.
fn redact_run_values(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        let gutter = line.trim_start().split_once(" |").map(|(n, _)| n);
        let source_line = line.trim_start().starts_with('|')
            || gutter.is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
        if source_line {
            out.push_str(line);
        } else {
            out.push_str(&redact_line(line));
        }
        out.push('\n');
    }
    out
}

/// `line` with each number after `= `, `step size ` or `residual ` replaced.
fn redact_line(line: &str) -> String {
    const AFTER: [&str; 3] = ["= ", "step size ", "residual "];
    let mut out = String::new();
    let mut rest = line;
    while !rest.is_empty() {
        let len = if AFTER.iter().any(|a| out.ends_with(a)) {
            number_len(rest)
        } else {
            0
        };
        if len > 0 {
            out.push_str("[value]");
            rest = &rest[len..];
        } else {
            let c = rest.chars().next().unwrap();
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// The length of the decimal number `text` starts with (`-1.5e-3`), 0 if none.
fn number_len(text: &str) -> usize {
    let b = text.as_bytes();
    let digits = |mut i: usize| {
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        i
    };
    let start = usize::from(b.first() == Some(&b'-'));
    let mut i = digits(start);
    if i == start {
        return 0;
    }
    if b.get(i) == Some(&b'.') {
        i = digits(i + 1);
    }
    if matches!(b.get(i), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(b.get(i + 1), Some(b'-' | b'+')));
        let end = digits(i + 1 + sign);
        if end > i + 1 + sign {
            i = end;
        }
    }
    i
}

#[test]
fn redaction_replaces_run_values_and_keeps_source_lines() {
    let text = "error[E0532]: the simulation failed at t = 0.0042: `sqrt` called with `p - 200000` = -5.8e-11, outside\n  |\n9 |   q = k * sqrt(p - pT);\n  = it reads p = 199999.9, x = 1\n  = the results up to t = 0.5 are kept (step size 1.8e-16, residual 1e0)\n";
    assert_eq!(
        redact_run_values(text),
        "error[E0532]: the simulation failed at t = [value]: `sqrt` called with `p - 200000` = [value], outside\n  |\n9 |   q = k * sqrt(p - pT);\n  = it reads p = [value], x = [value]\n  = the results up to t = [value] are kept (step size [value], residual [value])\n"
    );
}

/// The catalogue example of `code` run as `hydrosim simulate` runs it: its failure.
fn run_failure_of_example(code: &str) -> hydrosim::pipeline::RunFailure {
    let entry = CATALOGUE.iter().find(|e| e.code == code).unwrap();
    let scratch = Scratch::new(&format!("{code}-instant"));
    let path = scratch.write(&format!("{code}.mo"), entry.example.as_bytes());
    let mut report = Report::new();
    let flat = report
        .flatten(path.to_str().unwrap(), None, &LibraryOptions::default())
        .unwrap_or_else(|| panic!("{}", report.render()));
    let outcome = report
        .simulate(flat, &SimulateOptions::default(), &mut std::io::sink())
        .unwrap_or_else(|| panic!("{}", report.render()));
    let failure = outcome
        .failure
        .unwrap_or_else(|| panic!("{code}: the example ran through"));
    assert_eq!(failure.code(), code, "{failure:?}");
    failure
}

#[test]
fn run_failures_stop_at_the_analytic_instant() {
    // E0530: x' = x^2, x(0) = 1 gives x = 1/(1 - t), unbounded at t = 1; the integrator
    // gives up just before it (within 1e-4, where x = 1e4).
    let t = run_failure_of_example("E0530").t;
    assert!(t < 1.0 && 1.0 - t < 1e-4, "E0530 at t = {t}, blow-up at 1");
    // E0531: the opening becomes 0 at the time event t = 0.5.
    let t = run_failure_of_example("E0531").t;
    assert!((t - 0.5).abs() < 1e-12, "E0531 at t = {t}, closing at 0.5");
    // E0532: V/beta p' = -k sqrt(p - pT), so sqrt(p - pT) = sqrt(p0 - pT) - a t with
    // a = k beta / (2 V): the argument reaches zero at t* = sqrt(p0 - pT) / a. It touches
    // zero with zero slope, so it turns negative at a step just past t* (within 1 %).
    let (v, beta, k, p_t, p0) = (1e-3, 1.5e9, 1e-7, 2e5, 3e5f64);
    let t_star = (p0 - p_t).sqrt() / (k * beta / (2.0 * v));
    let t = run_failure_of_example("E0532").t;
    assert!(
        t >= t_star * (1.0 - 1e-6) && t < 1.01 * t_star,
        "E0532 at t = {t}, the argument reaches 0 at {t_star}"
    );
    // E0533: y*y = -x has no real solution from the start, x(0) = 1.
    let t = run_failure_of_example("E0533").t;
    assert_eq!(t, 0.0, "E0533 at t = {t}");
    // E0534: p' = 1e5 from 0.5e5 reaches p_set = 1e5 at t = 0.5, where the relay chatters:
    // 101 events within the window of 1e-6 of the run (1 s).
    let t = run_failure_of_example("E0534").t;
    assert!(
        (0.5..0.5 + 1e-6).contains(&t),
        "E0534 at t = {t}, switching at 0.5"
    );
    // E0535: p = 1e5 + 1e5 t reaches p_max = 2e5 at t = 1; the relation `p < p_max` switches
    // past its hysteresis band, 1e-9 * (2e5 + 1e-3) Pa, which p crosses 2e-9 s later.
    let t = run_failure_of_example("E0535").t;
    let band = 1e-9 * (2e5 + 1e-3);
    let t_star = 1.0 + band / 1e5;
    assert!(
        (t - t_star).abs() < 1e-9,
        "E0535 at t = {t}, crossing at {t_star}"
    );
    // E0537: the assert y > 0 of logArea(1 - 2 t) fails from t = 0.5; the first accepted
    // step there fails (steps are at most an output interval, 1/500 of the run).
    let t = run_failure_of_example("E0537").t;
    assert!(
        (0.5..0.5 + 0.002).contains(&t),
        "E0537 at t = {t}, log(0) at 0.5"
    );
}

#[test]
fn catalogue_examples() {
    for entry in covered_codes().filter(|e| !e.example.is_empty()) {
        snapshot(entry.code, &render_example(entry.code, entry.example));
    }
}

#[test]
fn e0001_bytes_that_are_not_utf8() {
    let scratch = Scratch::new("E0001");
    // "Behälter" saved as Latin-1.
    let path = scratch.write(
        "E0001.mo",
        b"model Tank \"Beh\xe4lter\"\n  parameter Real V = 1e-3;\nend Tank;\n",
    );
    let mut report = Report::new();
    report
        .check_file(&path, &LibraryOptions::default())
        .unwrap();
    snapshot("E0001", &scratch.shown(&report.render()));
}

#[test]
fn e0111_nesting_deeper_than_the_parser_goes() {
    // One parenthesis a line, so the snapshot shows a short line.
    let text = format!(
        "model Deep\n  Real x = {}1{};\nend Deep;\n",
        "(\n".repeat(2000),
        ")".repeat(2000)
    );
    let mut report = Report::new();
    assert!(report.parse_source("E0111.mo", &text).is_none());
    snapshot("E0111", &report.render());
}

#[test]
fn e0112_file_too_large() {
    // A file above 2 GiB is too much for a test to build: the error is made as the parser
    // makes it for one (at offset 0, with the file's size) and rendered.
    use hydrosim::diagnostics::{SourceMap, render, syntax_diagnostic};
    use hydrosim::syntax::ast::Span;
    use hydrosim::syntax::{SyntaxError, SyntaxErrorKind};
    let mut sources = SourceMap::new();
    let file = sources.add("E0112.mo", "model Huge\n");
    let kind = SyntaxErrorKind::FileTooLarge {
        bytes: 3_000_000_000,
        limit: u32::MAX as usize / 2,
    };
    let error = SyntaxError::new(kind, Span::new(file, 0, 0));
    snapshot("E0112", &render(&sources, &[syntax_diagnostic(&error)]));
}

/// A valid model of the package `Hyd` in `lib/Hyd/Valve.mo`.
const VALVE: &[u8] = b"within Hyd;\nmodel Valve\n  parameter Real k = 1e-5;\n  Real q;\nequation\n  q = k * sqrt(1e5);\nend Valve;\n";
const HYD: &[u8] = b"within;\npackage Hyd\nend Hyd;\n";

/// Files of a tree: path under the scratch directory, contents.
type Files<'a> = &'a [(&'a str, &'a [u8])];

/// `hydrosim flatten --lib lib Hyd.Valve` on a tree of `files` (path, contents) in a
/// scratch directory.
fn flatten_in_tree(code: &str, files: Files, links: &[(&str, &str)]) -> String {
    let scratch = Scratch::new(code);
    for (path, text) in files {
        scratch.write(path, text);
    }
    #[cfg(unix)]
    for (link, target) in links {
        std::os::unix::fs::symlink(scratch.path(target), scratch.path(link)).unwrap();
    }
    #[cfg(not(unix))]
    assert!(links.is_empty(), "links need unix");
    let options = LibraryOptions {
        lib_dirs: vec![scratch.path("lib")],
        modelicapath: None,
    };
    let mut report = Report::new();
    report.flatten("Hyd.Valve", None, &options);
    scratch.shown(&report.render())
}

#[test]
fn e0201_to_e0203_library_roots() {
    let mut report = Report::new();
    let options = LibraryOptions {
        lib_dirs: vec!["tests/library/no_such_root".into()],
        modelicapath: None,
    };
    report.flatten("Examples.GasSpringMass", None, &options);
    snapshot("E0201", &report.render());

    let mut report = Report::new();
    report.flatten(
        "tests/library/no_such_file.mo",
        None,
        &LibraryOptions::default(),
    );
    snapshot("E0202", &report.render());

    // The tree loads with its root given, `--lib lib`; E0203 is for `--lib lib/Hyd`.
    let files: Files = &[("lib/Hyd/package.mo", HYD), ("lib/Hyd/Valve.mo", VALVE)];
    let rendered = flatten_in_tree("E0203", files, &[]);
    assert!(rendered.is_empty(), "{rendered}");
    let scratch = Scratch::new("E0203b");
    for (path, text) in files {
        scratch.write(path, text);
    }
    let options = LibraryOptions {
        lib_dirs: vec![scratch.path("lib/Hyd")],
        modelicapath: None,
    };
    let mut report = Report::new();
    report.flatten("Hyd.Valve", None, &options);
    snapshot("E0203", &scratch.shown(&report.render()));
}

#[cfg(unix)]
#[test]
fn e0204_e0205_links() {
    let files: Files = &[
        ("lib/Hyd/package.mo", HYD),
        ("lib/Hyd/Valve.mo", VALVE),
        (
            "outside/Secret.mo",
            b"within Hyd;\nmodel Secret\nend Secret;\n",
        ),
    ];
    let rendered = flatten_in_tree(
        "E0204",
        files,
        &[("lib/Hyd/Secret.mo", "outside/Secret.mo")],
    );
    snapshot("E0204", &rendered);
    let rendered = flatten_in_tree("E0205", files, &[("lib/Hyd/Loop", "lib/Hyd")]);
    snapshot("E0205", &rendered);
}

#[test]
fn e0206_to_e0210_package_files() {
    let cases: &[(&str, Files)] = &[
        (
            "E0206",
            &[
                ("lib/Hyd/package.mo", HYD),
                (
                    "lib/Hyd/Valve.mo",
                    b"within Fluid;\nmodel Valve\nend Valve;\n",
                ),
            ],
        ),
        (
            "E0207",
            &[
                ("lib/Hyd/package.mo", HYD),
                (
                    "lib/Hyd/Valve.mo",
                    b"within Hyd;\nmodel Valve\nend Valve;\nmodel Orifice\nend Orifice;\n",
                ),
            ],
        ),
        (
            "E0208",
            &[
                ("lib/Hyd/package.mo", HYD),
                (
                    "lib/Hyd/Valve.mo",
                    b"within Hyd;\nmodel Vavle\nend Vavle;\n",
                ),
            ],
        ),
        (
            "E0209",
            &[
                ("lib/Hyd/package.mo", b"within;\nmodel Hyd\nend Hyd;\n"),
                ("lib/Hyd/Valve.mo", VALVE),
            ],
        ),
        (
            "E0210",
            &[
                ("lib/Hyd/package.mo", HYD),
                ("lib/Hyd/Valve.mo", VALVE),
                (
                    "lib/Hyd/Valve/package.mo",
                    b"within Hyd;\npackage Valve\nend Valve;\n",
                ),
            ],
        ),
        (
            "E0211",
            &[
                ("lib/Hyd/package.mo", HYD),
                ("lib/Hyd/package.order", b"Valve\nPump\n"),
                ("lib/Hyd/Valve.mo", VALVE),
            ],
        ),
        (
            "E0212",
            &[
                ("lib/Hyd/package.mo", HYD),
                ("lib/Hyd/package.order", b"Valve\nValve\n"),
                ("lib/Hyd/Valve.mo", VALVE),
            ],
        ),
    ];
    for (code, files) in cases {
        snapshot(code, &flatten_in_tree(code, files, &[]));
    }
}

#[test]
fn e0401_a_class_name_that_is_nowhere() {
    let mut report = Report::new();
    report.flatten("Examples.GasSprngMass", None, &LibraryOptions::default());
    snapshot("E0401", &report.render());
}

/// A writer whose disk is full.
struct Full;

impl Write for Full {
    fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
        Err(std::io::Error::other("no space left on device"))
    }

    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// `hydrosim simulate Orifice.mo` with `options`, writing to `out`.
fn simulate(options: &SimulateOptions, out: &mut dyn Write) -> String {
    let scratch = Scratch::new("simulate");
    let model = b"model Orifice\n  parameter Real Kv = 1e-5;\n  parameter Real V = 1e-3;\n  Real p(start = 2e5, fixed = true);\nequation\n  der(p) = -1e9 / V * Kv * sqrt(max(p, 0));\nend Orifice;\n";
    let path = scratch.write("Orifice.mo", model);
    let mut report = Report::new();
    let flat = report
        .flatten(path.to_str().unwrap(), None, &LibraryOptions::default())
        .unwrap_or_else(|| panic!("{}", report.render()));
    assert!(report.simulate(flat, options, out).is_none());
    scratch.shown(&report.render())
}

fn short_run() -> SimulateOptions {
    SimulateOptions {
        stop: Some(0.01),
        ..SimulateOptions::default()
    }
}

#[test]
fn e0521_to_e0523_command_line_options() {
    let options = SimulateOptions {
        vars: vec!["p".into(), "valve.*".into()],
        ..short_run()
    };
    snapshot("E0521", &simulate(&options, &mut Vec::new()));
    snapshot("E0522", &simulate(&short_run(), &mut Full));
    let options = SimulateOptions {
        sets: vec![("Kw".into(), 2e-5)],
        ..short_run()
    };
    snapshot("E0523", &simulate(&options, &mut Vec::new()));
}

#[test]
fn special_cases_need_no_paths_outside_the_repository() {
    // The relative paths above are read from the repository root, where cargo runs tests.
    assert!(Path::new("tests/library").is_dir());
    assert!(!Path::new("tests/library/no_such_root").exists());
    assert!(!Path::new("tests/library/no_such_file.mo").exists());
}

#[test]
fn docs_page_is_the_generated_catalogue() {
    let page = std::fs::read_to_string("docs/errors.md").unwrap_or_default();
    let generated = hydrosim::diagnostics::catalogue::catalogue_markdown();
    assert!(
        page == generated,
        "docs/errors.md differs from the catalogue: regenerate it with \
         `cargo run -- explain --all > docs/errors.md`"
    );
}

#[test]
fn e0536_a_run_stopped_by_its_wall_clock_limit() {
    let scratch = Scratch::new("E0536");
    let model =
        "model Decay\n  Real x(start = 1, fixed = true);\nequation\n  der(x) = -x;\nend Decay;\n";
    let path = scratch.write("E0536.mo", model.as_bytes());
    let mut report = Report::new();
    let flat = report
        .flatten(path.to_str().unwrap(), None, &LibraryOptions::default())
        .unwrap();
    // A deadline already passed: the run stops before its first step.
    let opts = SimulateOptions {
        deadline: Some(std::time::Instant::now()),
        ..SimulateOptions::default()
    };
    let outcome = report.simulate(flat, &opts, &mut std::io::sink()).unwrap();
    assert_eq!(outcome.failure.map(|f| f.code()), Some("E0536"));
    snapshot("E0536", &scratch.shown(&report.render()));
}
