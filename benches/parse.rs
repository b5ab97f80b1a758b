//! Parse speed on a large generated circuit file and on the Modelica Standard Library's files
//! (when `MODELICAPATH` has it): `MODELICAPATH=/tmp/msl cargo bench --bench parse`.
//!
//! Prints MB/s of `syntax::parse` (text -> AST: the hand-written fast path, pest for what it
//! leaves), of pest and the AST builder alone (the parser before the fast path), and of a
//! plain scan that counts `;` bytes, all measured in the same run, so the figures can be
//! compared across machines as ratios. Goal (issue 14): at least 20 MB/s, stretch 50.

use std::fmt::Write as _;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
mod common;

/// A package of `n` hydraulic component models and one circuit that uses them: declarations
/// with modifiers and descriptions, equations with calls, if-expressions and arrays.
fn generate(n: usize) -> String {
    let mut s = String::from("within;\npackage Generated \"generated benchmark circuit\"\n");
    for i in 0..n {
        writeln!(
            s,
            "  model Orifice{i} \"square-root orifice number {i}\"
    parameter Real Qn = 1.6667e-4 \"nominal flow\" annotation(Dialog(group=\"Valve\"));
    parameter Real dpn(unit = \"Pa\", min = 0) = 5e5;
    Real dp, q, p[3](each start = 1e5), a = 0.5;
    // flow through the orifice, regularised at zero pressure drop
  equation
    dp = p[1] - p[2];
    q = a * Qn * dp / (dp^2 + (0.01 * dpn)^2)^0.25 / sqrt(dpn);
    der(p[3]) = if dp > 0 then 1.4e9 / 1e-6 * q elseif dp < -1 then -q else 0;
    p[2] = sum(p[k] for k in 1:2) / 2 + {{1, 2, 3}} * {{0.1, 0.2, 0.3}};
  end Orifice{i};"
        )
        .unwrap();
    }
    s.push_str("  model Circuit\n");
    for i in 0..n {
        writeln!(
            s,
            "    Orifice{i} o{i}(Qn = {i}.5e-4, dpn = 5e5) \"valve {i}\";"
        )
        .unwrap();
    }
    s.push_str("  equation\n");
    for i in 1..n {
        writeln!(s, "    connect(o{}.p[2], o{i}.p[1]);", i - 1).unwrap();
    }
    s.push_str("  end Circuit;\nend Generated;\n");
    s
}

/// Every `.mo` file under `dir`, sorted.
fn mo_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    for path in paths {
        if path.is_dir() {
            mo_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "mo") {
            out.push(path);
        }
    }
}

/// The texts of the Modelica Standard Library's files, when `MODELICAPATH` has it.
fn msl_texts() -> Option<Vec<String>> {
    let path = std::env::var_os("MODELICAPATH")?;
    let root = std::env::split_paths(&path).find(|p| p.join("Modelica/package.mo").is_file())?;
    let mut files = Vec::new();
    mo_files(&root, &mut files);
    Some(
        files
            .iter()
            .filter_map(|f| std::fs::read_to_string(f).ok())
            .collect(),
    )
}

/// Nanoseconds this thread has spent on a CPU (Linux `schedstat`): on a machine shared with
/// other work the wall-clock time also counts the time spent waiting for a core.
fn cpu_ns() -> Option<u64> {
    let stat = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    stat.split_whitespace().next()?.parse().ok()
}

/// The least wall-clock time and the least CPU time (when known) of `runs` runs of `f`.
fn best_of(runs: usize, mut f: impl FnMut()) -> (Duration, Option<Duration>) {
    let mut wall = Duration::MAX;
    let mut cpu: Option<Duration> = None;
    for _ in 0..runs {
        let (t, c) = (Instant::now(), cpu_ns());
        f();
        wall = wall.min(t.elapsed());
        if let (Some(c0), Some(c1)) = (c, cpu_ns()) {
            let d = Duration::from_nanos(c1 - c0);
            cpu = Some(cpu.map_or(d, |b| b.min(d)));
        }
    }
    (wall, cpu)
}

/// One line of the table: wall-clock and CPU time with their rates.
fn line(label: &str, mb: f64, (wall, cpu): (Duration, Option<Duration>)) -> f64 {
    let rate = |d: Duration| mb / d.as_secs_f64();
    // schedstat advances with the scheduler's ticks: a run too short shows none.
    let cpu = cpu.filter(|c| !c.is_zero());
    let cpu_text = cpu.map_or(String::new(), |c| {
        format!(
            "  CPU {:>8.1} ms {:>8.1} MB/s",
            c.as_secs_f64() * 1e3,
            rate(c)
        )
    });
    println!(
        "  {label:<32} wall {:>8.1} ms {:>8.1} MB/s{cpu_text}",
        wall.as_secs_f64() * 1e3,
        rate(wall)
    );
    rate(cpu.unwrap_or(wall))
}

/// MB/s of `parse` (the fast path, falling back to pest) and of pest alone on `texts`, and
/// how many texts the fast path left to pest.
fn measure(label: &str, texts: &[String]) {
    let mb = texts.iter().map(|t| t.len()).sum::<usize>() as f64 / 1e6;
    let runs = if mb > 20.0 { 3 } else { 5 };
    let fast = best_of(runs, || {
        for t in texts {
            let _ = black_box(hydrosim::syntax::parse(black_box(t), 0));
        }
    });
    // `PARSE_BENCH=fast`: the fast path alone (for a profiler); pest's time is then not taken.
    let fast_only = std::env::var("PARSE_BENCH").is_ok_and(|v| v == "fast");
    let pest = (!fast_only).then(|| {
        best_of(runs, || {
            for t in texts {
                let _ = black_box(hydrosim::syntax::parse_with_pest(black_box(t), 0));
            }
        })
    });
    // The fast path's time includes dropping the trees (as every caller does); how much of
    // it that is, measured on one kept set of trees.
    let kept: Vec<_> = texts
        .iter()
        .map(|t| hydrosim::syntax::parse(t, 0))
        .collect();
    let mut kept = Some(kept);
    let drop_time = best_of(1, || drop(kept.take()));
    // The scan is repeated so that its CPU time is long enough to measure; `scan` is per pass.
    let passes = 40;
    let (wall, cpu) = best_of(runs, || {
        for _ in 0..passes {
            for t in texts {
                black_box(black_box(t).bytes().filter(|b| *b == b';').count());
            }
        }
    });
    let scan = (wall / passes, cpu.map(|c| c / passes));
    let left = texts
        .iter()
        .filter(|t| hydrosim::syntax::parse_fast_only(t, 0).is_none())
        .count();
    println!(
        "{label}: {mb:.1} MB in {} files ({left} left to pest by the fast path)",
        texts.len()
    );
    let fast_rate = line("parse (fast path, text -> AST)", mb, fast);
    line("  of which dropping the trees", mb, drop_time);
    if let Some(pest) = pest {
        let pest_rate = line("pest + builder (the old parser)", mb, pest);
        println!("  fast path / pest: {:.1}x", fast_rate / pest_rate);
    }
    let scan_rate = line("byte scan (machine reference)", mb, scan);
    println!(
        "  parse / scan: {:.4}; goal >= 20 MB/s (CPU time): {}",
        fast_rate / scan_rate,
        if fast_rate >= 20.0 { "met" } else { "NOT met" }
    );
}

fn main() {
    let n: usize = std::env::var("GEN_N")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(8_000);
    let text = generate(n);
    assert!(
        hydrosim::syntax::parse(&text, 0).is_ok(),
        "generated file parses"
    );
    let lines = text.lines().count();
    measure(&format!("generated circuit ({lines} lines)"), &[text]);
    match msl_texts() {
        Some(texts) => measure("Modelica Standard Library", &texts),
        None => println!("Modelica Standard Library: skipped (not on MODELICAPATH)"),
    }
}
