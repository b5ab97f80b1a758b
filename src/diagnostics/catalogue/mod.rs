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

mod front_end;
mod instantiation;
mod simulation;

/// Every entry, in code order: the front end's (E0001-E0414), the later instantiation ones
/// (E0415 upwards), then the structural analysis' and the simulator's (E05xx).
pub static CATALOGUE: std::sync::LazyLock<Vec<&'static Explanation>> =
    std::sync::LazyLock::new(|| {
        front_end::ENTRIES
            .iter()
            .chain(instantiation::ENTRIES)
            .chain(simulation::ENTRIES)
            .collect()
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

/// The whole catalogue as a Markdown page (`hydrosim explain --all`).
pub fn catalogue_markdown() -> String {
    let mut out = String::from("# hydrosim error codes\n\n");
    for e in CATALOGUE.iter() {
        out.push_str(&format!(
            "## {} — {}\n\n{}\n\n",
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
