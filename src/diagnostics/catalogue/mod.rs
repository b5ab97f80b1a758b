//! The error catalogue behind `hydrosim explain CODE`: for each stable code a title, an
//! explanation, a small input that produces it and the fix. The tests check that every
//! example really produces its code, so the catalogue cannot drift from the compiler.

/// One entry of the catalogue.
pub struct Explanation {
    pub code: &'static str,
    pub title: &'static str,
    pub explanation: &'static str,
    /// A file that produces exactly this error.
    pub example: &'static str,
    pub fix: &'static str,
}

mod algorithm_rules;
mod calls;
mod class_extends;
mod clocks;
mod connectors;
mod derivatives;
mod evaluation;
mod front_end;
mod funcs;
mod functions;
mod instantiation;
mod language_rules;
mod library;
mod names;
mod operator_records;
mod restriction_rules;
mod rules;
mod simulation;
mod tables;
mod tools;

/// Every entry, in code order, one file per stage: reading and syntax (E0001-E01xx),
/// libraries (E02xx), evaluation (E03xx, in two files), instantiation (E04xx, in five files: the language rules E0440-E0455 in `rules`, derivative annotations E0456-E0459 in `derivatives`, the arguments of calls E0460-E0463 in `calls`), then the
/// structural analysis' and the simulator's (E05xx), then the tools' (sweep, plot: E06xx).
pub static CATALOGUE: std::sync::LazyLock<Vec<&'static Explanation>> =
    std::sync::LazyLock::new(|| {
        let mut entries = front_end::ENTRIES
            .iter()
            .chain(library::ENTRIES)
            .chain(evaluation::ENTRIES)
            .chain(functions::ENTRIES)
            .chain(funcs::EVALUATION)
            .chain(names::ENTRIES)
            .chain(instantiation::ENTRIES)
            .chain(rules::ENTRIES)
            .chain(algorithm_rules::ENTRIES)
            .chain(derivatives::ENTRIES)
            .chain(calls::ENTRIES)
            .chain(connectors::ENTRIES)
            .chain(class_extends::ENTRIES)
            .chain(class_extends::INNER_OUTER)
            .chain(operator_records::ENTRIES)
            .chain(tables::ENTRIES)
            .chain(language_rules::ENTRIES)
            .chain(funcs::INSTANTIATION)
            .chain(algorithm_rules::PURITY)
            .chain(restriction_rules::ENTRIES)
            .chain(restriction_rules::STRUCTURE)
            .chain(clocks::ENTRIES)
            .chain(simulation::ENTRIES)
            .chain(tools::ENTRIES)
            .collect::<Vec<_>>();
        // E0436-E0439 (algorithm_rules) fall between rules' E0431 and E0440
        entries.sort_by_key(|e| e.code);
        entries
    });

/// The entry for a code such as `E0101` (case-insensitive; `0101` and `101` work too).
pub fn explain(code: &str) -> Option<&'static Explanation> {
    let digits: String = code.trim().trim_start_matches(['E', 'e']).to_string();
    let wanted = format!("E{digits:0>4}");
    CATALOGUE.iter().find(|e| e.code == wanted).copied()
}

/// One entry as text for the terminal.
pub fn render_explanation(e: &Explanation) -> String {
    let mut out = format!("{}: {}\n\n{}\n", e.code, e.title, wrap(e.explanation));
    if !e.example.is_empty() {
        out.push_str("\nExample:\n\n");
        for line in e.example.lines() {
            out.push_str(&format!("    {line}\n"));
        }
    }
    out.push_str(&format!("\nFix: {}\n", wrap(e.fix)));
    out
}

/// The stages whose codes the catalogue lists, by the code's first digits.
const STAGES: &[(&str, &str)] = &[
    ("E00", "Reading files and syntax (E00xx, E01xx)"),
    ("E02", "Libraries on disk (E02xx)"),
    ("E03", "Values computed when compiling (E03xx)"),
    ("E04", "Instantiation (E04xx)"),
    ("E05", "Structural analysis and simulation (E05xx)"),
    ("E06", "Sweeps and plots (E06xx)"),
];

fn stage_heading(code: &str) -> Option<&'static str> {
    // E01xx belongs to the first stage: reading and syntax share it.
    let prefix = if code.starts_with("E01") {
        "E00"
    } else {
        code.get(..3)?
    };
    STAGES.iter().find(|(p, _)| *p == prefix).map(|(_, h)| *h)
}

/// The whole catalogue as a Markdown page (`hydrosim explain --all`); `docs/errors.md` is
/// this text, and a test keeps it so.
pub fn catalogue_markdown() -> String {
    let mut out = String::from(
        "# hydrosim error codes\n\n\
         Every error hydrosim reports has a stable code, given by the stage that finds it. \
         `hydrosim explain CODE` prints one entry of this page; `hydrosim explain --all` \
         prints the page itself (this file is its output). Each example is a file that \
         produces its code as the first error, with `hydrosim check FILE` for codes below \
         E0500 and `hydrosim simulate FILE` for the others.\n\n",
    );
    let mut heading = None;
    for e in CATALOGUE.iter() {
        let stage = stage_heading(e.code);
        if stage.is_some() && stage != heading {
            heading = stage;
            out.push_str(&format!("## {}\n\n", stage.unwrap_or_default()));
        }
        out.push_str(&format!(
            "### {} — {}\n\n{}\n\n",
            e.code, e.title, e.explanation
        ));
        if !e.example.is_empty() {
            out.push_str(&format!("```modelica\n{}```\n\n", e.example));
        }
        out.push_str(&format!("Fix: {}\n\n", e.fix));
    }
    out
}

fn wrap(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}
