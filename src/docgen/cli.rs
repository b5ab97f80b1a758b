//! The `hydrosim doc` command: documents a package, writes the Markdown to a file or to
//! standard output, and with `--check` lists what the documentation lacks on standard error.
//! Writes only the file it is given.

use std::path::Path;

use super::document_named;
use crate::pipeline::LibraryOptions;

/// Runs `hydrosim doc`; returns the exit code: 0 clean, 1 when the package cannot be
/// documented or (`check`) lacks something, 2 when the output file cannot be written.
pub fn run(package: &str, output: Option<&Path>, check: bool, options: &LibraryOptions) -> u8 {
    let doc = match document_named(package, options) {
        Ok(doc) => doc,
        Err(message) => {
            eprintln!("{message}");
            return 1;
        }
    };
    match output {
        Some(path) => {
            if let Err(e) = std::fs::write(path, doc.markdown()) {
                eprintln!("error: cannot write `{}`: {e}", path.display());
                return 2;
            }
        }
        None if !check => print!("{}", doc.markdown()),
        None => {}
    }
    if !check {
        return 0;
    }
    let problems = doc.problems();
    for p in &problems {
        eprintln!("missing: {p}");
    }
    let classes: usize = doc.packages.iter().map(|p| p.classes.len() + 1).sum();
    eprintln!(
        "documented {classes} classes of `{package}`: {} missing",
        problems.len()
    );
    u8::from(!problems.is_empty())
}
