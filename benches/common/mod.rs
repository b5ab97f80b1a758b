//! Shared by the bench binaries: timing, the generated orifice/volume circuit, and a
//! temporary model file to flatten. Not every bench uses every item.
#![allow(dead_code)]

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use hydrosim::diagnostics::Report;
use hydrosim::flat::FlatModel;
use hydrosim::pipeline::LibraryOptions;

/// The best of `runs` timed runs of `f`: the least disturbed by the rest of the machine.
pub fn best_of(runs: usize, mut f: impl FnMut()) -> Duration {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .min()
        .unwrap()
}

/// As [`best_of`], with an untimed `setup` before each run whose result `f` consumes.
pub fn best_of_with<T>(
    runs: usize,
    mut setup: impl FnMut() -> T,
    mut f: impl FnMut(T),
) -> Duration {
    (0..runs)
        .map(|_| {
            let input = setup();
            let t = Instant::now();
            f(input);
            t.elapsed()
        })
        .min()
        .unwrap()
}

pub fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

const COMPONENTS: &str = "package Gen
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
";

/// A chain of `pairs` orifice/volume pairs between a supply and a tank (`Gen.Circuit`;
/// 5,000 pairs give 10,000 components, plus the last orifice into the tank and the two
/// sources).
pub fn circuit(pairs: usize) -> String {
    chain(pairs, 1)
}

/// A chain of `stages` stages between a supply and a tank (`Gen.Circuit`), each `series`
/// orifices in series and then a volume, and one more orifice from the last volume into the
/// tank (a volume connected straight to the tank would be structurally singular: its
/// pressure is fixed, so is its derivative, and its flow has no equation). With
/// `series > 1` the junctions between orifices have no volume: each stage is an algebraic
/// loop (linear) for tearing.
pub fn chain(stages: usize, series: usize) -> String {
    let name = |i: usize, k: usize| {
        if series == 1 {
            format!("o{i}")
        } else {
            format!("o{i}_{k}")
        }
    };
    let mut s = String::from(COMPONENTS);
    for i in 0..stages {
        for k in 0..series {
            writeln!(s, "    Orifice {}(G = {}e-9);", name(i, k), 1 + (i + k) % 7).unwrap();
        }
        writeln!(s, "    Volume v{i};").unwrap();
    }
    writeln!(
        s,
        "    Orifice {}(G = {}e-9);",
        name(stages, 0),
        1 + stages % 7
    )
    .unwrap();
    writeln!(s, "  equation\n    connect(supply.port, {}.a);", name(0, 0)).unwrap();
    for i in 0..stages {
        for k in 1..series {
            writeln!(s, "    connect({}.b, {}.a);", name(i, k - 1), name(i, k)).unwrap();
        }
        writeln!(s, "    connect({}.b, v{i}.port);", name(i, series - 1)).unwrap();
        writeln!(s, "    connect(v{i}.port, {}.a);", name(i + 1, 0)).unwrap();
    }
    writeln!(s, "    connect({}.b, tank.port);", name(stages, 0)).unwrap();
    s.push_str("  end Circuit;\nend Gen;\n");
    s
}

/// A model text written to a fresh temporary directory, removed on drop.
pub struct TempModel {
    dir: PathBuf,
    pub path: PathBuf,
}

impl TempModel {
    pub fn new(file: &str, text: &str) -> TempModel {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("hydrosim-bench-{}-{k}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join(file);
        std::fs::write(&path, text).unwrap();
        TempModel { dir, path }
    }

    pub fn target(&self) -> &str {
        self.path.to_str().unwrap()
    }

    /// Loads, instantiates and flattens `model` (a class of the file), panicking on errors.
    pub fn flatten(&self, model: Option<&str>) -> FlatModel {
        let mut report = Report::new();
        let flat = report.flatten(self.target(), model, &LibraryOptions::default());
        assert!(!report.has_errors(), "{}", report.render());
        flat.unwrap()
    }
}

impl Drop for TempModel {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.dir).ok();
    }
}
