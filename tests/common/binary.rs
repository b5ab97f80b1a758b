//! Running the `hydrosim` binary as a user would, from the crate's directory: its exit
//! status and both outputs. One copy for the test files that drive the command line
//! (included with `#[path]`).

#![allow(dead_code)]

use std::process::Command;

pub struct Run {
    pub ok: bool,
    pub stdout: String,
    pub stderr: String,
}

/// `hydrosim ARGS...`, run in `CARGO_MANIFEST_DIR`.
pub fn hydrosim(args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("hydrosim runs");
    Run {
        ok: out.status.success(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The codes of the errors in `stderr`, in order: `error[E0464]: ...` gives `E0464`.
pub fn error_codes(stderr: &str) -> Vec<String> {
    (stderr.match_indices("error[E"))
        .map(|(i, _)| stderr[i + 6..i + 11].to_string())
        .collect()
}

/// The `MODELICAPATH` root that holds `Modelica/package.mo`, if any: a test that needs the
/// Modelica Standard Library skips, with a message, where it is absent.
pub fn msl_root() -> Option<std::path::PathBuf> {
    let path = std::env::var_os("MODELICAPATH")?;
    let root = std::env::split_paths(&path).find(|p| p.join("Modelica/package.mo").is_file());
    if root.is_none() {
        eprintln!("skipped: no Modelica/package.mo on MODELICAPATH");
    }
    root
}

/// `hydrosim simulate CLASS --vars VARS` with the Modelica Standard Library on
/// `MODELICAPATH`: the CSV it prints, which must come with exit 0; `None` without the library.
pub fn msl_simulate_csv(class: &str, vars: &str) -> Option<String> {
    let root = msl_root()?;
    let out = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args(["simulate", class, "--vars", vars])
        .env("MODELICAPATH", root)
        .output()
        .expect("hydrosim runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{class} failed:\n{stderr}");
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}
