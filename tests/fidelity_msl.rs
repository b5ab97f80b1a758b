//! The Modelica Standard Library as a corpus (issue 11): examples of its Translational,
//! Rotational, Analog and HeatTransfer packages simulated by the `hydrosim` binary and
//! compared with the physics, and (ignored, minutes long) the count of all their examples
//! that run to their StopTime. The library's files are never in this repository: the tests
//! find it through `MODELICAPATH` and skip with a message when it is not there.

use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "common/binary.rs"]
mod binary;
use binary::msl_root;

#[path = "common/results.rs"]
mod results;
use results::Results;

struct Run {
    ok: bool,
    stdout: String,
    stderr: String,
}

fn simulate(root: &Path, class: &str, extra: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_hydrosim"))
        .args([&["simulate", class][..], extra].concat())
        .env("MODELICAPATH", root)
        .output()
        .expect("hydrosim runs");
    Run {
        ok: out.status.success(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

fn results(root: &Path, class: &str, vars: &str) -> Results {
    let run = simulate(root, class, &["--vars", vars]);
    assert!(run.ok, "{class} failed:\n{}", run.stderr);
    Results::from_csv(&run.stdout)
}

/// The largest difference between column `name` (minus `offset`) and `exact(t)`.
fn max_error(r: &Results, name: &str, offset: f64, exact: impl Fn(f64) -> f64) -> f64 {
    let rows = r.time().into_iter().zip(r.column(name));
    rows.map(|(t, x)| (x - offset - exact(t)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_translational_oscillator_follows_the_forced_spring_mass_solution() {
    let Some(root) = msl_root() else { return };
    let class = "Modelica.Mechanics.Translational.Examples.Oscillator";
    let r = results(&root, class, "mass1.s,mass2.s");
    assert_eq!(*r.time().last().unwrap(), 1.0);
    // m = 1 kg, c = 1e4 N/m (w0 = 100 rad/s), F = sin(w t) with f = 15.9155 Hz, at rest
    // at the spring's free length (s = -0.5 m). Undamped mass1:
    // x = (sin(w t) - (w/w0) sin(w0 t)) / (w0^2 - w^2), growing to 4.3e-3 m at 1 s.
    let (w0, w) = (100.0f64, 2.0 * std::f64::consts::PI * 15.9155);
    let undamped = |t: f64| ((w * t).sin() - w / w0 * (w0 * t).sin()) / (w0 * w0 - w * w);
    let e1 = max_error(&r, "mass1.s", -0.5, undamped);
    assert!(e1 < 2e-5, "mass1 is {e1} off the exact motion");
    // mass2 with a damper d = 10 N s/m: the steady state X = 1 / (c - m w^2 + i d w) plus
    // the decaying free motion (a = d / 2m, wd = sqrt(w0^2 - a^2)) that starts it at rest.
    let (k, d) = (1e4 - w * w, 10.0 * w);
    let (re, im) = (k / (k * k + d * d), -d / (k * k + d * d));
    let a = 5.0f64;
    let wd = (w0 * w0 - a * a).sqrt();
    let (xp0, vp0) = (im, w * re);
    let (ca, cb) = (-xp0, (-vp0 - a * xp0) / wd);
    let damped = |t: f64| {
        let steady = re * (w * t).sin() + im * (w * t).cos();
        steady + (-a * t).exp() * (ca * (wd * t).cos() + cb * (wd * t).sin())
    };
    let e2 = max_error(&r, "mass2.s", -0.5, damped);
    assert!(e2 < 2e-6, "mass2 is {e2} off the exact motion");
}

/// The class names of the `.mo` files under `dir` (recursively) that hold an `experiment`
/// annotation, sorted: the examples of a package's `Examples`.
fn examples_under(root: &Path, dir: &Path, out: &mut Vec<String>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| Some(e.ok()?.path())).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() {
            examples_under(root, &p, out);
        } else if p.extension().is_some_and(|e| e == "mo")
            && std::fs::read_to_string(&p).is_ok_and(|t| t.contains("experiment("))
        {
            let relative = p
                .strip_prefix(root)
                .expect("under the root")
                .with_extension("");
            let parts: Vec<String> = relative
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .filter(|c| c != "package")
                .collect();
            out.push(parts.join("."));
        }
    }
}

const PACKAGES: [&str; 4] = [
    "Modelica/Mechanics/Translational",
    "Modelica/Mechanics/Rotational",
    "Modelica/Electrical/Analog",
    "Modelica/Thermal/HeatTransfer",
];

/// Prints each example with the first error of those that do not run to their StopTime
/// and the count; minutes long: `cargo test --test fidelity_msl -- --ignored --nocapture`.
#[test]
#[ignore]
fn the_examples_of_four_packages_that_simulate_to_their_stop_time() {
    let Some(root) = msl_root() else { return };
    let mut examples = Vec::new();
    for package in PACKAGES {
        examples_under(&root, &root.join(package).join("Examples"), &mut examples);
    }
    let out = std::env::temp_dir().join(format!("fidelity_msl_{}.csv", std::process::id()));
    let out_arg = out.to_string_lossy().into_owned();
    let mut passed = 0;
    for class in &examples {
        let run = simulate(&root, class, &["--timeout", "120", "--out", &out_arg]);
        let _ = std::fs::remove_file(&out);
        let first_error = run.stderr.lines().find(|l| l.starts_with("error["));
        match (run.ok, first_error) {
            (true, None) => passed += 1,
            (_, error) => println!("FAILS {class}: {}", error.unwrap_or(&run.stderr)),
        }
    }
    println!(
        "{passed} of {} examples simulate to their StopTime",
        examples.len()
    );
    assert_eq!(
        examples.len(),
        93,
        "the examples of MSL 4.x in the four packages"
    );
    assert!(
        passed >= 89,
        "fewer examples run than at the last count (89 of 93 in session 27)"
    );
}

#[test]
fn two_heat_capacities_joined_by_a_conductor_equalise_with_the_time_constant() {
    let Some(root) = msl_root() else { return };
    let class = "Modelica.Thermal.HeatTransfer.Examples.TwoMasses";
    let vars = "mass1.T,mass2.T,Tsensor1.T,Tsensor2.T,T_final_K";
    let r = results(&root, class, vars);
    assert_eq!(*r.time().last().unwrap(), 1.0);
    // C1 = C2 = 15 J/K at 373.15 K and 273.15 K, G = 10 W/K: the difference decays as
    // exp(-t / tau) with tau = C1 C2 / (G (C1 + C2)) = 0.75 s around the mean, which the
    // energy C1 T1 + C2 T2 keeps at 323.15 K.
    let tau = 15.0 * 15.0 / (10.0 * (15.0 + 15.0));
    let (mean, half) = (323.15, 50.0);
    let e1 = max_error(&r, "mass1.T", 0.0, |t| mean + half * (-t / tau).exp());
    let e2 = max_error(&r, "mass2.T", 0.0, |t| mean - half * (-t / tau).exp());
    assert!(
        e1 < 1e-3 && e2 < 1e-3,
        "the masses are {e1} K and {e2} K off"
    );
    // The sensors in degC call Units.Conversions.to_degC, which reads
    // Modelica.Constants.T_zero while the simulation runs.
    let e3 = max_error(&r, "Tsensor1.T", 0.0, |t| {
        mean - 273.15 + half * (-t / tau).exp()
    });
    assert!(e3 < 1e-3, "Tsensor1 is {e3} degC off");
    assert!((r.last("T_final_K") - mean).abs() < 1e-9);
}

/// Translational.Examples.Brake (table objects, records of friction, `pre(mode)`): two
/// masses of 1 kg at 1 m/s; from t = 0.1 the brakes press with fn = fn_max * 2 = 2 N at
/// mu = 0.5 (the table `mu_pos = [0, 0.5]`): a Coulomb force F = 1 N decelerates each mass at
/// F / m until it stops at t = 0.1 + m v0 / F = 1.1 s, and it stays stuck to StopTime.
#[test]
fn the_translational_brake_stops_the_mass_at_m_v0_over_the_coulomb_force() {
    let Some(root) = msl_root() else { return };
    let class = "Modelica.Mechanics.Translational.Examples.Brake";
    let r = results(&root, class, "mass1.v,mass2.v,brake.f");
    assert_eq!(r.last("time"), 2.0, "ran to StopTime");
    let (m, v0, force, t_on) = (1.0, 1.0, 0.5 * 2.0, 0.1);
    let t_stop = t_on + m * v0 / force;
    let exact = |t: f64| {
        if t <= t_on {
            v0
        } else {
            (v0 - force / m * (t - t_on)).max(0.0)
        }
    };
    for name in ["mass1.v", "mass2.v"] {
        let err = max_error(&r, name, 0.0, exact);
        assert!(err < 1e-6, "{name} differs from the braked motion by {err}");
    }
    // Stuck from the stop on: zero force, the mass at rest.
    let after = r.row_at(t_stop + 0.05);
    assert!(r.column("brake.f")[after..].iter().all(|f| f.abs() < 1e-9));
    assert!(r.column("mass1.v")[after..].iter().all(|v| v.abs() < 1e-9));
}

/// The MSL's own declarations of the table objects and functions
/// (`Modelica.Blocks.Types.ExternalCombiTimeTable`, `ExternalCombiTable1D`, their
/// `Tables.Internal` functions, with the real enumerations), run natively: a time table with a
/// jump (a time event at its time) feeding a 1-D table, against the tables' values. (The
/// blocks `CombiTimeTable` and `CombiTable1Ds` themselves need `size(columns, 1)` in their
/// `extends` modifier, which instantiation does not find yet.)
#[test]
fn the_msl_table_functions_follow_their_tables() {
    let Some(root) = msl_root() else { return };
    let dir = std::env::temp_dir().join(format!("fidelity_msl_tables_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("TableFunctions.mo");
    std::fs::write(&file, TABLE_FUNCTIONS).unwrap();
    let target = file.to_string_lossy().into_owned();
    let run = simulate(&root, &target, &["--stop", "3", "--vars", "y,z"]);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(run.ok, "{}", run.stderr);
    let r = Results::from_csv(&run.stdout);
    let source = |t: f64| if t < 1.0 { t } else { 3.0 };
    let lookup = |u: f64| {
        if u <= 1.0 {
            2.0 * u
        } else {
            2.0 + 0.5 * (u - 1.0)
        }
    };
    let (time, y, z) = (r.time(), r.column("y"), r.column("z"));
    for k in 0..time.len() {
        let t = time[k];
        if t != 1.0 {
            assert!((y[k] - source(t)).abs() < 1e-9, "y({t}) = {}", y[k]);
        }
        assert!(
            (z[k] - lookup(y[k])).abs() < 1e-9,
            "z({t}) = {} for u = {}",
            z[k],
            y[k]
        );
    }
    assert!(
        time.iter().zip(&y).any(|(t, y)| *t == 1.0 && *y == 3.0),
        "the jump at t = 1"
    );
}

const TABLE_FUNCTIONS: &str = r#"model TableFunctions
  import Modelica.Blocks.Types;
  import Modelica.Blocks.Tables.Internal;
  parameter Types.ExternalCombiTimeTable source = Types.ExternalCombiTimeTable("NoName",
    "NoName", [0, 0; 1, 1; 1, 3; 2, 3], 0.0, {2}, Types.Smoothness.LinearSegments,
    Types.Extrapolation.HoldLastPoint, 0.0, Types.TimeEvents.Always, false);
  parameter Types.ExternalCombiTable1D lookup = Types.ExternalCombiTable1D("NoName",
    "NoName", [0, 0; 1, 2; 3, 3], {2}, Types.Smoothness.LinearSegments,
    Types.Extrapolation.LastTwoPoints, false);
  discrete Real next(start = 0, fixed = true);
  Real y;
  Real z;
equation
  when {time >= pre(next), initial()} then
    next = Internal.getNextTimeEvent(source, time);
  end when;
  y = Internal.getTimeTableValueNoDer(source, 1, time, next, pre(next));
  z = Internal.getTable1DValueNoDer(lookup, 1, y);
end TableFunctions;
"#;

#[test]
fn the_eddy_current_brakes_turn_the_kinetic_energy_into_heat() {
    // Their torque/force calls `linearTemperatureDependency`, whose body calls
    // `convertAlpha`: a function reached only from a function (was NaN at t = 0).
    let Some(root) = msl_root() else { return };
    let cases = [
        (
            "Modelica.Mechanics.Rotational.Examples.EddyCurrentBrake",
            "inertia.w",
        ),
        (
            "Modelica.Mechanics.Translational.Examples.EddyCurrentBrake",
            "mass.v",
        ),
    ];
    for (class, speed) in cases {
        let r = results(&root, class, &format!("{speed},heatCapacitor.T"));
        assert_eq!(
            *r.time().last().unwrap(),
            1.0,
            "{class} ran to its StopTime"
        );
        // J = 1 (m = 1) from 20 rad/s (m/s) into an adiabatic capacitor C = 1 J/K:
        // C (T - T0) = J (w0^2 - w^2) / 2 at every instant.
        let (w, temperature) = (r.column(speed), r.column("heatCapacitor.T"));
        let (w0, t0) = (w[0], temperature[0]);
        assert_eq!(w0, 20.0);
        for (wi, ti) in w.iter().zip(&temperature) {
            let kinetic = (w0 * w0 - wi * wi) / 2.0;
            let heat = ti - t0;
            assert!(
                (heat - kinetic).abs() <= 1e-3 * 200.0,
                "{class}: {heat} J against {kinetic} J"
            );
        }
        let last = *w.last().unwrap();
        assert!(last < 0.5 * w0 && last > 0.0, "{class} brakes, to {last}");
    }
}

/// `x` solving `a x = b` by Gaussian elimination with partial pivoting (small systems).
fn solve_linear<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> [f64; N] {
    for c in 0..N {
        let p = (c..N)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..N {
            let f = a[r][c] / a[c][c];
            let pivot = a[c];
            for (v, p) in a[r].iter_mut().zip(pivot).skip(c) {
                *v -= f * p;
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = [0.0; N];
    for r in (0..N).rev() {
        let known: f64 = (r + 1..N).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - known) / a[r][r];
    }
    x
}

#[test]
fn the_differential_amplifier_follows_its_circuit_equations() {
    // A loop with the OpAmp's power `p_out = v_out*i_out` was torn by dividing by v_out,
    // a tearing variable that starts at 0 (residual inf at t = 0).
    let Some(root) = msl_root() else { return };
    let class = "Modelica.Electrical.Analog.Examples.OpAmps.DifferentialAmplifier";
    let vars = "voltageSensor.v,sourceVoltage1.v,sourceVoltage2.v,rootMeanSquare.y";
    let r = results(&root, class, vars);
    assert_eq!(*r.time().last().unwrap(), 0.2);
    // Unsaturated, the circuit is linear: node a (in_n) between R1 = 100k from v1 and
    // R3 = 1k to the output, node b (in_p) between R2 = 100k from v2 and R4 = 1k to the
    // OpAmp's ground g, which floats on RGround = 100k and carries RInstrument = 100k from
    // the output; out = V0 (b - a) with V0 = 1e4. The sensor reads out - g = G1 v1 + G2 v2.
    let (r1, r3, r2, r4, ri, rg, v0) = (1e5, 1e3, 1e5, 1e3, 1e5, 1e5, 1e4);
    let gain = |s1: f64, s2: f64| {
        let a = [
            [-1.0 / r1 - 1.0 / r3, 0.0, 1.0 / r3, 0.0],
            [0.0, -1.0 / r2 - 1.0 / r4, 0.0, 1.0 / r4],
            [v0, -v0, 1.0, 0.0],
            [0.0, 1.0 / r4, 1.0 / ri, -1.0 / ri - 1.0 / r4 - 1.0 / rg],
        ];
        let [_, _, out, g] = solve_linear(a, [-s1 / r1, -s2 / r2, 0.0, 0.0]);
        out - g
    };
    let (g1, g2) = (gain(1.0, 0.0), gain(0.0, 1.0));
    // Close to -1/k and 1/k (k = 100), not equal: the floating ground rejects the common
    // mode only partly (an error of 17 mV on the 5.66 V output against the ideal).
    assert!((g1 + 0.01).abs() < 1e-5 && (g2 - 0.01).abs() < 1e-4);
    let inputs = r
        .column("sourceVoltage1.v")
        .into_iter()
        .zip(r.column("sourceVoltage2.v"));
    let exact: Vec<f64> = inputs.map(|(v1, v2)| g1 * v1 + g2 * v2).collect();
    let amplitude = exact.iter().fold(0.0f64, |m, y| m.max(y.abs()));
    assert!(amplitude > 5.0, "the output peaks at {amplitude} V");
    for (got, want) in r.column("voltageSensor.v").iter().zip(&exact) {
        assert!(
            (got - want).abs() <= 1e-6 * amplitude,
            "{got} V against {want} V"
        );
    }
    rms_of_the_last_period(&r);
}

/// RootMeanSquare (Blocks.Math.Mean of u^2, sampled every period from `t0 = time` set by
/// an initial equation): its output at the end is the RMS of the sensor's voltage over the
/// last period, integrated here by the trapezoid rule on the output grid. It stayed 0
/// while a sample whose start the initialization computes never fired.
fn rms_of_the_last_period(r: &Results) {
    let (t, v, y) = (
        r.time(),
        r.column("voltageSensor.v"),
        r.column("rootMeanSquare.y"),
    );
    let first = (1..t.len())
        .find(|&i| y[i] != y[i - 1])
        .expect("the RMS output changes");
    let period = t[first];
    let end = *t.last().unwrap();
    let mut integral = 0.0;
    for i in 1..t.len() {
        if t[i - 1] >= end - period - 1e-12 && t[i] > t[i - 1] {
            integral += (t[i] - t[i - 1]) * (v[i] * v[i] + v[i - 1] * v[i - 1]) / 2.0;
        }
    }
    let rms = (integral / period).sqrt();
    let got = *y.last().unwrap();
    assert!(
        (got - rms).abs() <= 1e-4 * rms,
        "RMS {got} against {rms} over the last period"
    );
}
