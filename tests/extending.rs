//! docs/extending.md as a new user would follow it: the files it shows are written into a
//! fresh folder, every ```sh block is run there with `hydrosim` on the PATH, each must
//! succeed, and the results are checked against what the text says they show.

use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "common/results.rs"]
mod results;
use results::Results;

/// A file the walk-through asks the reader to write.
struct DocFile {
    path: String,
    text: String,
}

/// The files (a "File `path`:" line before a fenced block) and the shell blocks, in order.
fn walkthrough(markdown: &str) -> (Vec<DocFile>, Vec<String>) {
    let (mut files, mut commands) = (Vec::new(), Vec::new());
    let mut pending: Option<String> = None;
    let mut lines = markdown.lines();
    while let Some(line) = lines.next() {
        if let Some(rest) = line.strip_prefix("File `") {
            pending = rest.split('`').next().map(str::to_string);
            continue;
        }
        let Some(lang) = line.strip_prefix("```") else {
            continue;
        };
        let body: Vec<&str> = lines.by_ref().take_while(|l| *l != "```").collect();
        let text = body.join("\n") + "\n";
        match (lang, pending.take()) {
            ("sh", _) => commands.push(text),
            (_, Some(path)) => files.push(DocFile { path, text }),
            _ => {}
        }
    }
    (files, commands)
}

/// Runs one shell block in `dir` with the test's `hydrosim` first on the PATH.
fn run_block(dir: &Path, block: &str) -> String {
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_hydrosim"));
    let path = std::env::join_paths(std::iter::once(bin.parent().unwrap().to_path_buf()).chain(
        std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default()),
    ))
    .unwrap();
    let out = Command::new("sh")
        .arg("-ec")
        .arg(block)
        .current_dir(dir)
        .env("PATH", path)
        .env_remove("MODELICAPATH")
        .output()
        .expect("sh runs");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "`{block}` failed:\n{stderr}");
    stderr
}

#[test]
fn every_command_of_the_extending_guide_runs_and_shows_what_it_says() {
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/extending.md"))
            .unwrap();
    let (files, commands) = walkthrough(&doc);
    assert_eq!(
        files.len(),
        3,
        "files found: {:?}",
        files.iter().map(|f| &f.path).collect::<Vec<_>>()
    );
    assert_eq!(commands.len(), 3, "{commands:?}");
    let dir = std::env::temp_dir().join(format!("hydrosim-extending-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for file in &files {
        let path = dir.join(&file.path);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, &file.text).unwrap();
    }
    let stderr: Vec<String> = commands.iter().map(|c| run_block(&dir, c)).collect();
    // What the text says the commands print.
    assert!(stderr[0].contains("checked 1 file (1 model instantiated): no errors"));
    assert!(
        stderr[1].contains("documented 2 classes of `MyHydraulics`: 0 missing"),
        "{}",
        stderr[1]
    );
    let md = std::fs::read_to_string(dir.join("MyHydraulics.md")).unwrap();
    assert!(md.contains("### CompensatedFlowValve") && md.contains("| `dp_c` |"));
    assert!(stderr[2].contains("no errors"), "{}", stderr[2]);
    check_flow(&dir.join("flow.csv"));
    let _ = std::fs::remove_dir_all(dir);
}

/// Section 5: while the supply is 10 bar or more above the load the flow stays within
/// [Q_set, Q_set sqrt(1 + dp_band/dp_c)]; at 99 bar it has fallen below Q_set.
fn check_flow(csv: &Path) {
    let r = Results::from_csv(&std::fs::read_to_string(csv).unwrap());
    let (q, p_load, a) = (
        r.column("valve.port_a.q"),
        r.column("load.port.p"),
        r.column("valve.compensator.a"),
    );
    let q_set = 5.0 / 60000.0;
    let q_max = q_set * (1.0f64 + 0.5 / 5.0).sqrt();
    let mut compensated = 0;
    for i in 0..q.len() {
        if 100e5 - p_load[i] >= 10e5 {
            compensated += 1;
            assert!(
                q[i] >= q_set * (1.0 - 1e-9) && q[i] <= q_max * (1.0 + 1e-9),
                "p_load {} bar: q = {} l/min",
                p_load[i] / 1e5,
                q[i] * 60000.0
            );
            assert!(a[i] > 0.0 && a[i] < 1.0, "compensator opening {}", a[i]);
            assert!(
                i == 0 || a[i] > a[i - 1],
                "the opening grows with the load pressure"
            );
        }
    }
    assert!(compensated >= 90, "{compensated} rows with 10 bar or more");
    assert!(*q.last().unwrap() < q_set && *a.last().unwrap() == 1.0);
}
