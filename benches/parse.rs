//! Parse speed on a large generated circuit file: `cargo bench --bench parse`.
//!
//! Prints MB/s of `syntax::parse` (text -> AST) and, as a reference measured in the same
//! run, of a plain scan that counts `;` bytes, so the figure can be compared across machines
//! as a ratio. Goal (issue 2): at least 20 MB/s.

use std::fmt::Write as _;
use std::hint::black_box;
mod common;

use common::best_of;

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

fn main() {
    let n: usize = std::env::var("GEN_N")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(8_000);
    let text = generate(n);
    let mb = text.len() as f64 / 1e6;
    let parse = best_of(5, || {
        black_box(hydrosim::syntax::parse(black_box(&text), 0).expect("generated file parses"));
    });
    let scan = best_of(5, || {
        black_box(black_box(&text).bytes().filter(|b| *b == b';').count());
    });
    let parse_rate = mb / parse.as_secs_f64();
    let scan_rate = mb / scan.as_secs_f64();
    println!(
        "input: {mb:.1} MB generated circuit ({} lines)",
        text.lines().count()
    );
    println!(
        "parse (text -> AST): {:>8.1} ms  {parse_rate:>8.1} MB/s",
        parse.as_secs_f64() * 1e3
    );
    println!(
        "reference byte scan: {:>8.1} ms  {scan_rate:>8.1} MB/s",
        scan.as_secs_f64() * 1e3
    );
    println!("parse / scan speed ratio: {:.4}", parse_rate / scan_rate);
    println!(
        "goal >= 20 MB/s: {}",
        if parse_rate >= 20.0 { "met" } else { "NOT met" }
    );
}
