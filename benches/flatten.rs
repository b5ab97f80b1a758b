//! Flattening speed on a generated circuit: `cargo bench --bench flatten`.
//!
//! A chain of N orifice/volume pairs between a supply and a tank (N = 5,000 gives 10,000
//! components plus the two sources). Prints the time to parse, and to instantiate and flatten,
//! next to a reference measured in the same run (the time to clone the flat model), and the
//! flat model's size. Goal (issue 3): a 10,000-component circuit flattens in < 1 s.

use std::fmt::Write as _;
use std::hint::black_box;
mod common;

use common::best_of;

use hydrosim::driver::{LibraryOptions, Report};

fn circuit(pairs: usize) -> String {
    let mut s = String::from(
        "package Gen
  connector Port
    Real p(unit = \"Pa\");
    flow Real q(unit = \"m3/s\");
  end Port;
  partial model TwoPort
    Port a;
    Port b;
    Real q;
  equation
    a.q = q;
    b.q = -q;
  end TwoPort;
  model Orifice
    extends TwoPort;
    parameter Real G = 1e-9;
  equation
    q = G * (a.p - b.p);
  end Orifice;
  model Volume
    parameter Real V = 1e-6;
    parameter Real E = 1.4e9;
    Port port(p(start = 1e5, fixed = true));
  equation
    der(port.p) = E / V * port.q;
  end Volume;
  model Source
    parameter Real p0 = 1e7;
    Port port;
  equation
    port.p = p0;
  end Source;
  model Circuit
    Source supply;
    Source tank(p0 = 8e5);
",
    );
    for i in 0..pairs {
        writeln!(
            s,
            "    Orifice o{i}(G = {}e-9);\n    Volume v{i};",
            1 + i % 7
        )
        .unwrap();
    }
    s.push_str("  equation\n    connect(supply.port, o0.a);\n");
    for i in 0..pairs {
        writeln!(s, "    connect(o{i}.b, v{i}.port);").unwrap();
        let next = if i + 1 < pairs {
            format!("o{}.a", i + 1)
        } else {
            "tank.port".to_string()
        };
        writeln!(s, "    connect(v{i}.port, {next});").unwrap();
    }
    s.push_str("  end Circuit;\nend Gen;\n");
    s
}

fn main() {
    let pairs: usize = std::env::var("PAIRS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5_000);
    let dir = std::env::temp_dir().join(format!("hydrosim-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("Gen.mo");
    std::fs::write(&path, circuit(pairs)).unwrap();
    let target = path.to_str().unwrap().to_string();
    let mut model = None;
    let total = best_of(3, || {
        let mut report = Report::new();
        model = report.flatten(&target, Some("Gen.Circuit"), &LibraryOptions::default());
        assert!(!report.has_errors(), "{}", report.render());
    });
    let model = model.unwrap();
    let parse = best_of(3, || {
        let text = std::fs::read_to_string(&path).unwrap();
        black_box(hydrosim::syntax::parse(&text, 0).unwrap());
    });
    let clone = best_of(3, || {
        black_box(model.clone());
    });
    println!(
        "circuit: {} components, {} flat variables, {} equations",
        2 * pairs + 2,
        model.variables.len(),
        model.equations.len()
    );
    println!(
        "parse:                       {:>8.1} ms",
        parse.as_secs_f64() * 1e3
    );
    println!(
        "load + instantiate + flatten: {:>7.1} ms (includes the parse)",
        total.as_secs_f64() * 1e3
    );
    println!(
        "reference (clone flat model): {:>7.1} ms; ratio {:.1}",
        clone.as_secs_f64() * 1e3,
        total.as_secs_f64() / clone.as_secs_f64()
    );
    println!(
        "goal < 1 s for 10,000 components: {}",
        if total.as_secs_f64() < 1.0 {
            "met"
        } else {
            "NOT met"
        }
    );
    std::fs::remove_dir_all(&dir).ok();
}
