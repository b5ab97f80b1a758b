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
