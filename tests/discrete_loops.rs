//! Algebraic loops with discrete parts and the events they cause (issue 11): each case is a
//! small model in tests/discrete_loops/ whose switching instants are exact (derived here
//! from its equations), run with every integration method; then the Standard Library
//! examples that exposed the faults, when `MODELICAPATH` holds the library (skipped with a
//! message otherwise).

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, SimulateOptions};
use hydrosim::solve::Method;
use std::f64::consts::PI;

#[path = "common/binary.rs"]
mod binary;

const METHODS: [Method; 3] = [Method::Bdf, Method::Esdirk34, Method::TrBdf2];

/// One run's result table: column names and rows (time, values).
struct Run {
    names: Vec<String>,
    rows: Vec<(f64, Vec<f64>)>,
}

impl Run {
    fn from_csv(text: &str) -> Run {
        let mut lines = text.lines();
        let header = lines.next().expect("header");
        let names = header.split(',').skip(1).map(str::to_string).collect();
        let number = |x: &str| x.parse::<f64>().expect("number");
        let rows = lines
            .map(|l| {
                let mut v = l.split(',').map(number);
                (v.next().expect("time"), v.collect())
            })
            .collect();
        Run { names, rows }
    }

    fn col(&self, name: &str) -> usize {
        let i = self.names.iter().position(|n| n == name);
        i.unwrap_or_else(|| panic!("no column {name}: {:?}", self.names))
    }

    /// The instants at which `name` jumps by more than `by` from one row to the next.
    fn jumps(&self, name: &str, by: f64) -> Vec<f64> {
        let c = self.col(name);
        let w = self.rows.windows(2);
        w.filter(|w| (w[0].1[c] - w[1].1[c]).abs() > by)
            .map(|w| w[1].0)
            .collect()
    }

    fn last(&self, name: &str) -> f64 {
        self.rows.last().expect("rows").1[self.col(name)]
    }
}

/// Simulates tests/discrete_loops/`case`.mo with `method`; it must reach its stop time.
fn run(case: &str, method: Method) -> Run {
    let mut report = Report::new();
    let path = format!("tests/discrete_loops/{case}.mo");
    let flat = report.flatten(&path, None, &LibraryOptions::default());
    let flat = flat.unwrap_or_else(|| panic!("{}", report.render()));
    let stop = flat.experiment.stop_time.unwrap_or(1.0);
    let opts = SimulateOptions {
        method,
        ..SimulateOptions::default()
    };
    let mut csv = Vec::new();
    let outcome = report.simulate(flat, &opts, &mut csv);
    let outcome = outcome.unwrap_or_else(|| panic!("{}", report.render()));
    let label = format!("{case} with {method:?}");
    assert!(outcome.failure.is_none(), "{label}: {}", report.render());
    assert_eq!(outcome.stats.end_time, stop, "{label}: ended early");
    Run::from_csv(&String::from_utf8(csv).expect("utf-8"))
}

fn assert_instants(got: &[f64], want: &[f64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: {got:?} vs {want:?}");
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() <= tol, "{what}: at {g}, expected {w}");
    }
}

/// The instants in (0, stop) where `A cos(2 pi f t)` falls through `-u` and rises through
/// `u` (0 < u < A), in time order.
fn cosine_crossings(a: f64, f: f64, u: f64, stop: f64) -> Vec<f64> {
    let w = 2.0 * PI * f;
    let down = (-u / a).acos() / w;
    let up = (2.0 * PI - (u / a).acos()) / w;
    let mut out: Vec<f64> = (0..10)
        .flat_map(|k| [down + k as f64 / f, up + k as f64 / f])
        .filter(|t| *t < stop)
        .collect();
    out.sort_by(f64::total_cmp);
    out
}

/// The input at which the Schmitt loop's branch ends: the output saturated at `Vs` holds
/// while `V0 vp >= Vs` with `vp = (R2 u + R1 Vs) / (R1 + R2)`, i.e. down to
/// `u = Vs ((R1 + R2) / V0 - R1) / R2 = -0.99893 V`; symmetric for the lower branch.
fn schmitt_threshold() -> f64 {
    let (vs, v0, r1, r2) = (15.0, 15000.0, 1000.0, 15000.0);
    -vs * ((r1 + r2) / v0 - r1) / r2
}

#[test]
fn a_schmitt_trigger_by_positive_feedback_switches_where_its_branch_ends() {
    // Between the thresholds the loop has three solutions; the run must stay on its branch
    // until the branch ends. Locating the crossing from the other branch's warm start put
    // the switch anywhere between the last accepted point and the threshold (0.14 V).
    let want = cosine_crossings(5.0, 10.0, schmitt_threshold(), 0.25);
    assert_eq!(want.len(), 5);
    for method in METHODS {
        let r = run("SchmittLoop", method);
        let what = format!("SchmittLoop with {method:?}");
        assert_instants(&r.jumps("y", 1.0), &want, 1e-8, &what);
    }
}

#[test]
fn a_schmitt_trigger_by_positive_feedback_without_states_switches_where_its_branch_ends() {
    // No states: the system is evaluated at the output points (1 ms, 0.5 V of input apart)
    // and a change between two is located between them; it was placed just after the
    // earlier point (at -0.5 V in the Standard Library's SchmittTrigger).
    let want = cosine_crossings(5.0, 10.0, schmitt_threshold(), 0.25);
    let r = run("SchmittLoopAlgebraic", Method::Bdf);
    assert_instants(&r.jumps("y", 1.0), &want, 1e-8, "SchmittLoopAlgebraic");
}

#[test]
fn a_schmitt_trigger_by_pre_switches_at_plus_and_minus_its_hysteresis() {
    let want = cosine_crossings(5.0, 10.0, 1.0, 0.25);
    for method in METHODS {
        let r = run("SchmittPre", method);
        let what = format!("SchmittPre with {method:?}");
        assert_instants(&r.jumps("y", 1.0), &want, 1e-8, &what);
    }
}

#[test]
fn a_mass_against_coulomb_friction_in_the_library_style_stops_at_the_analytic_time() {
    // m = 2, F = 3, F0 = 5, v0 = 4: a = (F - F0)/m = -1, so v = 4 - t stops at t = 4 with
    // x = v0^2 / 2 = 8, and then sticks (|F| < F0): the friction force becomes F.
    for method in METHODS {
        let r = run("CoulombStop", method);
        let what = format!("CoulombStop with {method:?}");
        assert_instants(&r.jumps("mode", 0.5), &[4.0], 1e-6, &what);
        assert!(
            (r.last("x") - 8.0).abs() < 1e-6,
            "{what}: x = {}",
            r.last("x")
        );
        assert!(r.last("v").abs() < 1e-9, "{what}: v = {}", r.last("v"));
        assert_eq!(r.last("f"), 3.0, "{what}: the stuck friction force");
    }
}

/// Simulates a Standard Library example with the binary; it must run to its stop time.
fn msl_run(class: &str, vars: &str) -> Option<Run> {
    Some(Run::from_csv(&binary::msl_simulate_csv(class, vars)?))
}

#[test]
fn the_library_schmitt_trigger_switches_at_its_one_volt_hysteresis() {
    // vIn: a trapezoid from -5 to 5 V rising and falling in 20 ms; vHys = 1 V, Vps = 15 V,
    // R2 = R1 Vps / vHys: the output falls when vIn drops below -1 V (less the opamp's
    // 1 mV of input for saturation, 16/15 mV), and rises above +1 V.
    let class = "Modelica.Electrical.Analog.Examples.OpAmps.SchmittTrigger";
    let Some(r) = msl_run(class, "vIn.v,vOut.v") else {
        return;
    };
    let (cin, cout) = (r.col("vIn.v"), r.col("vOut.v"));
    let mut switches = 0;
    for w in r.rows.windows(2) {
        if (w[0].1[cout] - w[1].1[cout]).abs() > 1.0 {
            let vin = w[1].1[cin];
            assert!(
                (vin.abs() - 0.998933).abs() < 1e-5,
                "switched at vIn = {vin}"
            );
            switches += 1;
        }
    }
    assert_eq!(switches, 20, "two switches per period of 0.1 s");
}

#[test]
fn the_library_lossy_gear_that_stops_stays_stuck_until_its_torque_step() {
    // LossyGearDemo3: the inertias start at w = 10 rad/s and the gear's losses stop them at
    // t = 0.02 s; both friction starts then disagree with the rolling solutions (each
    // reverses the other's acceleration) and only the locked set agrees. It cycled (E0540).
    let class = "Modelica.Mechanics.Rotational.Examples.LossyGearDemo3";
    let Some(r) = msl_run(class, "Inertia1.w") else {
        return;
    };
    let c = r.col("Inertia1.w");
    let stuck = r.rows.iter().filter(|(t, _)| (0.03..0.5).contains(t));
    for (t, v) in stuck {
        assert!(v[c].abs() < 1e-6, "w = {} at t = {t}", v[c]);
    }
}

#[test]
fn the_library_gear_shift_runs_to_its_stop_time() {
    // SimpleGearShift: its clutch's Booleans are tearing variables of the loop; Newton left
    // `startForward` at 4.5e-13, which the tape reads as true (E0540 at t = 2.11 s).
    let class = "Modelica.Mechanics.Rotational.Examples.SimpleGearShift";
    let Some(r) = msl_run(class, "clutch.mode") else {
        return;
    };
    assert!(r.rows.len() > 100, "{} rows", r.rows.len());
}
