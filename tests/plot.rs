//! `hydrosim plot` and `simulate --plot` end to end, through the binary: PNG and SVG
//! figures written with the size asked for, axis labels with the model's units, a sweep
//! drawn as characteristic curves, and bad inputs as errors with codes (snapshotted).

use std::path::PathBuf;
use std::process::{Command, Output};

struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Scratch {
        let dir = std::env::temp_dir().join(format!("hydrosim-plot-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        Scratch(dir)
    }

    fn write(&self, rel: &str, text: &str) {
        std::fs::write(self.0.join(rel), text).unwrap();
    }

    fn read(&self, rel: &str) -> String {
        std::fs::read_to_string(self.0.join(rel)).unwrap()
    }

    fn bytes(&self, rel: &str) -> Vec<u8> {
        std::fs::read(self.0.join(rel)).unwrap()
    }

    fn run(&self, args: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_hydrosim"))
            .args(args)
            .current_dir(&self.0)
            .output()
            .unwrap()
    }

    fn ok(&self, args: &[&str]) -> Output {
        let out = self.run(args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        out
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const TANK: &str = r#"model Tank "a volume filled through an orifice"
  parameter Real dp(unit = "Pa") = 1e5;
  parameter Real rho(unit = "kg/m3") = 850;
  parameter Real V0(unit = "m3") = 1e-3;
  parameter Real beta(unit = "Pa") = 1.4e9;
  Real p(unit = "Pa", start = 0, fixed = true);
  Real q(unit = "m3/s");
equation
  q = 0.6 * 1e-6 * sqrt(2 * max(dp - p, 0) / rho);
  V0 / beta * der(p) = q;
  annotation(experiment(StopTime = 0.02, Interval = 1e-4));
end Tank;
"#;

/// Width and height from a PNG's IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(bytes.len() > 24, "a PNG of {} bytes", bytes.len());
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

#[test]
fn a_run_is_drawn_as_png_and_svg_with_units_on_the_axes() {
    let s = Scratch::new("run");
    s.write("Tank.mo", TANK);
    s.ok(&["simulate", "Tank.mo", "--out", "tank.csv"]);
    let sidecar = s.read("tank.units.csv");
    assert!(sidecar.lines().any(|l| l == "p,Pa,variable"), "{sidecar}");
    s.ok(&["plot", "tank.csv", "--vars", "p,q", "-o", "tank.png"]);
    let png = s.bytes("tank.png");
    assert_eq!(png_size(&png), (1200, 800));
    // A drawn figure, not a blank page: it compresses worse than an empty one would.
    assert!(png.len() > 10_000, "{} bytes", png.len());
    s.ok(&[
        "plot", "tank.csv", "--vars", "p,q", "-o", "tank.svg", "--size", "900x700",
    ]);
    let svg = s.read("tank.svg");
    assert!(
        svg.starts_with("<svg") && svg.contains(r#"width="900""#),
        "{}",
        &svg[..200.min(svg.len())]
    );
    // Two units, two panels: each with its axis label, and the legend names.
    for text in [
        "time [s]",
        "p [Pa]",
        "q [m3/s]",
        ">\np\n</text>",
        ">\nq\n</text>",
    ] {
        assert!(svg.contains(text), "`{text}` is not in the SVG");
    }
    s.ok(&[
        "plot", "tank.csv", "--vars", "q", "--x", "p", "-o", "qp.png", "--size", "640x480",
    ]);
    assert_eq!(png_size(&s.bytes("qp.png")), (640, 480));
}

#[test]
fn simulate_draws_its_own_results() {
    let s = Scratch::new("simulate");
    s.write("Tank.mo", TANK);
    // To stdout, so the figure is drawn from the copy of the rows kept in memory.
    let out = s.ok(&[
        "simulate",
        "Tank.mo",
        "--plot",
        "tank.svg",
        "--plot-vars",
        "p",
    ]);
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("time,"));
    let svg = s.read("tank.svg");
    assert!(svg.contains("p [Pa]") && svg.contains("time [s]") && svg.contains("Tank"));
    assert!(!svg.contains("q [m3/s]"));
    s.ok(&[
        "simulate", "Tank.mo", "--out", "t.csv", "--plot", "tank.png",
    ]);
    assert_eq!(png_size(&s.bytes("tank.png")), (1200, 800));
}

#[test]
fn a_sweep_is_drawn_as_characteristic_curves() {
    let s = Scratch::new("sweep");
    s.write("Tank.mo", TANK);
    s.ok(&[
        "sweep",
        "Tank.mo",
        "--param",
        "dp=1e5:4e5:4",
        "--param",
        "rho=800,900",
        "--measure",
        "pmax=max(p)",
        "--measure",
        "qmean=mean(q)",
        "--out",
        "sweep.csv",
    ]);
    s.ok(&["plot", "sweep.csv", "--vars", "qmean", "-o", "sweep.svg"]);
    let svg = s.read("sweep.svg");
    for text in [
        "dp [Pa]",
        "qmean [m3/s]",
        "qmean, rho = 800 kg/m3",
        "qmean, rho = 900 kg/m3",
    ] {
        assert!(svg.contains(text), "`{text}` is not in the SVG");
    }
    // --by and --x chosen by hand: curves over rho, one per dp.
    s.ok(&[
        "plot",
        "sweep.csv",
        "--vars",
        "pmax",
        "--x",
        "rho",
        "--by",
        "dp",
        "-o",
        "by.svg",
    ]);
    let svg = s.read("by.svg");
    assert!(
        svg.contains("rho [kg/m3]") && svg.contains("pmax, dp = 4e5 Pa"),
        "by.svg"
    );
    s.ok(&[
        "plot",
        "sweep.csv",
        "--vars",
        "pmax,qmean",
        "-o",
        "sweep.png",
    ]);
    assert_eq!(png_size(&s.bytes("sweep.png")), (1200, 800));
}

/// A plot that must fail with `code` (exit code 2), its message snapshotted.
fn refused(s: &Scratch, args: &[&str], code: &str, name: &str) {
    let out = s.run(args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(
        stderr.starts_with(&format!("error[{code}]")),
        "{args:?}: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    insta::assert_snapshot!(name, stderr);
}

#[test]
fn bad_inputs_are_errors_with_codes() {
    let s = Scratch::new("bad");
    s.write("r.csv", "time,p,q\n0,1,2\n1,2,3\n");
    s.write("ragged.csv", "time,p\n0,1\n1,2,3\n");
    refused(
        &s,
        &["plot", "missing.csv", "--vars", "p", "-o", "f.png"],
        "E0610",
        "E0610",
    );
    refused(
        &s,
        &["plot", "ragged.csv", "--vars", "p", "-o", "f.png"],
        "E0610",
        "E0610-ragged",
    );
    refused(
        &s,
        &["plot", "r.csv", "--vars", "pp", "-o", "f.png"],
        "E0611",
        "E0611",
    );
    refused(
        &s,
        &["plot", "r.csv", "--vars", "p", "--x", "t", "-o", "f.png"],
        "E0611",
        "E0611-x",
    );
    refused(
        &s,
        &["plot", "r.csv", "--vars", "p", "-o", "f.jpg"],
        "E0612",
        "E0612",
    );
    refused(
        &s,
        &["plot", "r.csv", "--vars", "p", "-o", "no/such/dir/f.png"],
        "E0612",
        "E0612-dir",
    );
    assert!(!s.0.join("f.png").exists());
    // `simulate --plot` with a bad name: the run's results are written, the plot refused.
    s.write("Tank.mo", TANK);
    let out = s.run(&[
        "simulate",
        "Tank.mo",
        "--out",
        "t.csv",
        "--plot",
        "t.png",
        "--plot-vars",
        "pp",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).starts_with("error[E0611]"));
    assert!(s.read("t.csv").lines().count() > 100);
}
