//! The shipped rigs `HBC030` and `HPD` (models/) against the physics of shared/rigs.md.
//!
//! Every expected number is derived here from the rig's parameters (stiction band, holding
//! pressure, gas-spring frequency, leakage power), never taken from an earlier run. The runs
//! use the embedded library, so each class also proves that `hydrosim simulate CLASS` finds
//! it with no path. Each test prints its wall time and real-time factor (`--nocapture`).
//! The long HBC runs are cut with a shorter stop time (named in each test). docs/rigs.md is
//! written by docs/rigs/regenerate.sh (`the_regenerate_command_...` runs it in its quick
//! mode); the `#[ignore]`d tests of tests/rigs/sweeps.rs run the same kind of sweeps through
//! the library API.

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::LibraryOptions;
use hydrosim::solve::Method;
use std::f64::consts::PI;

#[path = "common/results.rs"]
mod results;

#[path = "rigs/rig.rs"]
mod rig;
use rig::*;

#[path = "rigs/sweeps.rs"]
mod sweeps;
use sweeps::*;

/// The stiction band of shared/rigs.md: p_A = (p_S A_2 + m g +- r_H)/A_1 while stuck.
#[test]
fn stiction_band_and_holding_pressure_are_those_of_rigs_md() {
    let (lo, hi) = stiction_band();
    assert!((lo / 1e5 - 58.4).abs() < 0.05, "{lo}");
    assert!((hi / 1e5 - 68.4).abs() < 0.05, "{hi}");
    assert!((p_hold() / 1e5 - 63.4).abs() < 0.05);
}

#[test]
fn hbc_holds_the_load_without_taking_energy() {
    let run = simulate("HBC030.Experiments.Holding", &[], Method::Bdf, None);
    let (x, v) = (run.r.column("x"), run.r.column("v"));
    assert!(x.iter().all(|&s| s == 0.1), "the load moved");
    assert!(v.iter().all(|&s| s == 0.0), "the load moved");
    // Both switching valves closed, node 0 between p_T and p_S: no flow from the supply.
    let w = run.r.last("energy.W");
    assert!(w.abs() <= 1e-9, "the HBC took {w} J at rest");
    let (lo, hi) = stiction_band();
    assert!(run.r.column("p_A").iter().all(|&p| p > lo && p < hi));
}

#[test]
fn hpd_takes_its_leakage_power_at_rest() {
    let run = simulate("HPD.Experiments.Holding", &[], Method::Bdf, None);
    let (lo, hi) = stiction_band();
    let p_a = run.r.column("p_A");
    let w = run.r.column("energy.W");
    let t = run.r.time();
    // At rest the A -> T edge is shut (y > 0) and leaks G (p_A - p_T) to the tank; the spool
    // opens P -> A just enough to replace it, so in steady state the supply delivers exactly
    // that flow at p_S: P = p_S G (p_A - p_T), with p_A anywhere in the stiction band (the
    // leakage lowers it to the band's lower edge, where the load starts to sink and the
    // controller answers).
    let g = 0.2 / 60000.0 / 100e5;
    let i0 = run.r.row_at(4.0);
    let power = (w[w.len() - 1] - w[i0]) / (t[t.len() - 1] - t[i0]);
    let p = p_a[p_a.len() - 1];
    assert!(
        p > lo - 1e3 && p < hi,
        "p_A = {p} outside the stiction band"
    );
    let want = P_S * g * (p - P_T);
    eprintln!(
        "HPD at rest: {power:.4} W at p_A = {:.3} bar, p_S G (p_A - p_T) = {want:.4} W",
        p / 1e5
    );
    assert!(
        rel(power, want) < 1e-3,
        "HPD at rest: {power} W, expected {want} W"
    );
    assert!(
        power > 5.0,
        "the HPD must consume energy at rest: {power} W"
    );
}

/// Small signal: friction off, controller off, the chamber displaced by 0.5 bar from the
/// holding pressure; the load oscillates on the gas spring. Analytic (rigs.md):
/// f = (1/2 pi) sqrt(A_1^2/(m C)), C = V_G/(kappa p) + (V_A - V_G)/E at 63.4 bar: 15.9 Hz;
/// the oil of the hose, chamber, pipe and node 0 adds its V/E to C.
#[test]
fn hbc_gas_spring_and_load_oscillate_at_the_natural_frequency() {
    let sets = [
        ("drive.r_H", 0.0),
        ("drive.d_c", 0.0),
        ("drive.d_v", 0.0),
        ("K_P", 0.0),
        ("drive.p_A_start", p_hold() + 0.5e5),
    ];
    let run = simulate_to("HBC030.Experiments.Holding", 0.5, &sets, Method::Bdf, None);
    let f = frequency_of(&run.r, "x", 0.05);
    let f_gas = gas_spring_frequency(0.0);
    let a1 = PI / 4.0 * 0.032f64.powi(2);
    let v_oil = 10e-6 + 1e-9 + a1 * 0.1 + PI / 4.0 * 3e-3f64.powi(2) * 1.15 + 0.5e-6;
    let f_oil = gas_spring_frequency(v_oil);
    eprintln!(
        "natural frequency {f:.4} Hz; rigs.md {f_gas:.4} Hz; with the oil volumes {f_oil:.4} Hz"
    );
    assert!((f_gas - 15.9).abs() < 0.05, "rigs.md formula {f_gas}");
    assert!(rel(f, 15.9) < 0.02, "{f} Hz is not within 2 % of 15.9 Hz");
    assert!(
        rel(f, f_oil) < 0.01,
        "{f} Hz against {f_oil} Hz with the oil volumes"
    );
}

/// While the load is stuck (v = 0 over consecutive rows) the chamber pressure is inside the
/// stiction band; moving slowly over a whole sine period the mean is the holding pressure
/// within 1 % (friction and inertia cancel over a period).
#[test]
fn hpd_sine_sticks_inside_the_band_and_averages_the_holding_pressure() {
    let run = simulate("HPD.Experiments.SineTracking", &[], Method::Bdf, None);
    assert_stuck_in_band(&run.r);
    let mean = mean_over(&run.r, "p_A", 1.0 / 0.33, 2.0 / 0.33);
    eprintln!(
        "HPD sine: mean p_A over the 2nd period {:.3} bar",
        mean / 1e5
    );
    assert!(rel(mean, p_hold()) < 0.01, "mean p_A {mean}");
}

/// The HBC against the HPD on the same trajectories, cut for CI: the ramp to 2 s (rest and the
/// extending ramp), the sine to 1.5 s. The converter takes less supply energy; while its load
/// is stuck the chamber pressure stays in the stiction band; on the sine its velocity
/// oscillates (many more reversals than the HPD's).
#[test]
fn hbc_takes_less_supply_energy_than_hpd_on_ramp_and_sine() {
    for (name, stop) in [("RampTracking", 2.0), ("SineTracking", 1.5)] {
        let hbc = simulate_to(
            &format!("HBC030.Experiments.{name}"),
            stop,
            &[],
            Method::Bdf,
            None,
        );
        let hpd = simulate_to(
            &format!("HPD.Experiments.{name}"),
            stop,
            &[],
            Method::Bdf,
            None,
        );
        assert_stuck_in_band(&hbc.r);
        let (w_hbc, w_hpd) = (hbc.r.last("energy.W"), hpd.r.last("energy.W"));
        eprintln!("{name} to {stop} s: HBC {w_hbc:.1} J, HPD {w_hpd:.1} J");
        assert!(w_hbc < w_hpd, "{name}: HBC {w_hbc} J, HPD {w_hpd} J");
        // Paper Fig. 13: the gas spring makes the HBC's velocity oscillate about the
        // trajectory; the HPD follows it (reversals faster than 1 mm/s, creep not counted).
        let (n_hbc, n_hpd) = (
            reversals_above(&hbc.r, 0.0, stop, 1e-3),
            reversals_above(&hpd.r, 0.0, stop, 1e-3),
        );
        eprintln!("{name} to {stop} s: velocity reversals above 1 mm/s HBC {n_hbc}, HPD {n_hpd}");
        if name == "SineTracking" {
            assert!(n_hbc > 2 * n_hpd + 4, "HBC {n_hbc}, HPD {n_hpd} reversals");
        }
    }
}

/// The default gains are those found by the test of rigs.md: no oscillation at the default,
/// oscillation at the next gain of the grid (docs/rigs.md).
#[test]
fn hpd_default_gain_is_the_last_before_the_loop_oscillates() {
    assert_gain_found("HPD.Experiments.GainStep", HPD_GAIN_STEP);
}

/// Two HBC gain tests of 3 s each: 360,000 steps at the default gain, about three minutes of
/// CPU together (15 min wall each on the loaded build machine), so not in CI.
#[test]
#[ignore = "long: two 3 s HBC runs; run with --ignored (passed, see docs/rigs.md)"]
fn hbc_default_gain_is_the_last_before_the_loop_oscillates() {
    assert_gain_found("HBC030.Experiments.GainStep", HBC_GAIN_STEP);
}

fn assert_gain_found(class: &str, step: f64) {
    let calm = simulate(class, &[], Method::Bdf, None);
    assert!(
        !oscillates(&calm.r),
        "{class} oscillates at its default gain"
    );
    let k = parameter_default(class, "K_P");
    let next = simulate(class, &[("K_P", k + step)], Method::Bdf, None);
    assert!(
        oscillates(&next.r),
        "{class} does not oscillate at K_P = {}",
        k + step
    );
}

/// Convergence: each HPD experiment and the first 0.3 s of the HBC sine (cut for CI), BDF at
/// the experiment's tolerance against BDF at a tenth of it, on the quantities docs/rigs.md
/// reports: supply energy to 1e-3 (HPD; 1e-2 for the HBC cut, see below), the mean chamber
/// pressure to 2e-3 (a fifth of the 1 % it is claimed to). Pointwise positions are printed, not asserted: on the stick-slip limit cycle a breakaway a little earlier shifts the motion, and
/// even BDF at 1e-7 and 1e-8 differ by 0.13 mm on the HPD sine (docs/rigs.md).
#[test]
fn experiments_agree_with_a_tenth_of_the_tolerance() {
    // (class, stop for CI, energy tolerance). The HBC's energy at the cut instant follows the
    // load position (p_S A_2 dx goes back to the supply), and the breakaway instant moves
    // with the tolerance: 70 um and 6.7e-3 between 1e-5 and 1e-6 at 0.3 s, measured before
    // this bound of 1e-2 was set; the note's HBC/HPD energy ratios (0.3) need far less.
    let cases = [
        ("HPD.Experiments.RampTracking", None, 1e-3),
        ("HPD.Experiments.SineTracking", None, 1e-3),
        ("HPD.Experiments.Holding", None, 1e-3),
        ("HPD.Experiments.GainStep", None, 1e-3),
        ("HBC030.Experiments.SineTracking", Some(0.3), 1e-2),
    ];
    for (class, stop, energy_tol) in cases {
        let (a, b) = tenth_pair(class, stop, Method::Bdf);
        let d = compare(&a.r, &b.r);
        eprintln!(
            "{class}: BDF {:e} vs BDF {:e}: {d}",
            a.tolerance, b.tolerance
        );
        // The mean chamber pressure is claimed to 1 % (tested above); its numerical spread,
        // 1.06e-3 between 1e-5 and 1e-6 on the HPD sine, must stay below a fifth of that.
        assert!(
            d.p_a_mean_rel < 2e-3,
            "{class}: mean p_A differs by {}",
            d.p_a_mean_rel
        );
        assert!(
            d.energy_rel < energy_tol,
            "{class}: energies differ by {}",
            d.energy_rel
        );
    }
}

/// BDF at the tolerance and `second` at a tenth of it.
fn tenth_pair(class: &str, stop: Option<f64>, second: Method) -> (Run, Run) {
    let stop = stop.unwrap_or_else(|| parameter_stop(class));
    let a = simulate_to(class, stop, &[], Method::Bdf, None);
    let b = simulate_to(class, stop, &[], second, Some(a.tolerance / 10.0));
    (a, b)
}

/// The second methods at a tenth of the tolerance against BDF: measured and printed, not
/// asserted. ESDIRK34 drifts by tenths of a millimetre on the stick-slip motions and TR-BDF2
/// stops with chattering of the stick-slip relations (docs/rigs.md has the numbers).
#[test]
#[ignore = "report: one-step methods drift on the stick-slip rigs (numbers in docs/rigs.md)"]
fn experiments_against_the_one_step_methods() {
    let cases = [
        ("HPD.Experiments.RampTracking", None),
        ("HPD.Experiments.SineTracking", None),
        ("HPD.Experiments.Holding", None),
        ("HPD.Experiments.GainStep", None),
        ("HBC030.Experiments.SineTracking", Some(0.3)),
        ("HBC030.Experiments.Holding", Some(1.0)),
    ];
    for (class, stop) in cases {
        for method in [Method::Esdirk34, Method::TrBdf2] {
            let stop = stop.unwrap_or_else(|| parameter_stop(class));
            let a = simulate_to(class, stop, &[], Method::Bdf, None);
            match try_simulate_to(class, stop, method, a.tolerance / 10.0) {
                Ok(b) => println!(
                    "{class}: BDF vs {method:?} at a tenth: {}",
                    compare(&a.r, &b.r)
                ),
                Err(e) => println!("{class}: {method:?} at a tenth failed: {e}"),
            }
        }
    }
}

#[test]
#[ignore = "sweep: the gain grid of each drive (docs/rigs.md), long"]
fn sweep_gain_grids() {
    let hpd: Vec<f64> = (1..=10).map(|i| i as f64 * HPD_GAIN_STEP).collect();
    let hbc: Vec<f64> = (1..=6).map(|i| i as f64 * HBC_GAIN_STEP).collect();
    for (class, grid) in [
        ("HPD.Experiments.GainStep", hpd),
        ("HBC030.Experiments.GainStep", hbc),
    ] {
        let osc = par_map(&grid, |k| gain_point(class, *k));
        let first = grid.iter().zip(&osc).find(|(_, o)| **o).map(|(k, _)| *k);
        println!("{class}: first oscillating gain {first:?}");
    }
}

#[test]
#[ignore = "sweep: forward efficiency characteristic, static and plate check valves (docs/rigs.md), long"]
fn sweep_forward_efficiency() {
    let mut points = Vec::new();
    for class in [
        "HBC030.Experiments.SteadyStateForward",
        "HBC030.Experiments.SteadyStateForwardPlate",
    ] {
        for duty in [0.25, 0.5, 0.75] {
            for q in [1.5, 5.0] {
                points.push((class, duty, q / 60000.0));
            }
        }
    }
    par_map(&points, |(class, duty, q)| forward_point(class, *duty, *q));
}

#[test]
#[ignore = "sweep: recuperation efficiency characteristic (docs/rigs.md), long"]
fn sweep_recuperation_efficiency() {
    // The throttle passes 5 l/min at 10 bar; the duty ratio sets the flow.
    let points: Vec<(f64, f64)> = [-0.25, -0.5, -0.75].map(|d| (d, 5.0 / 60000.0)).to_vec();
    par_map(&points, |(duty, q)| recuperation_point(*duty, *q));
}

#[test]
#[ignore = "sweep: energy, velocity reversals, minimum pressure and wall time per experiment (docs/rigs.md), long"]
fn table_of_experiments() {
    let classes = [
        "HBC030.Experiments.RampTracking",
        "HBC030.Experiments.SineTracking",
        "HBC030.Experiments.Holding",
        "HBC030.Experiments.ComplementaryHolding",
        "HPD.Experiments.RampTracking",
        "HPD.Experiments.SineTracking",
        "HPD.Experiments.Holding",
    ];
    par_map(&classes, |c| experiment_row(c));
}

/// Every experiment is found by its class name in the embedded library and carries an
/// experiment annotation with a stop time.
#[test]
fn every_experiment_flattens_by_class_name_with_an_experiment_annotation() {
    for class in EXPERIMENTS {
        let mut report = Report::new();
        let flat = report.flatten(class, None, &LibraryOptions::default());
        let flat = flat.unwrap_or_else(|| panic!("{class}: {}", report.render()));
        assert!(flat.experiment.stop_time.is_some(), "{class}: no StopTime");
    }
}

/// docs/rigs/regenerate.sh, the one command behind docs/rigs.md, in its quick mode (every
/// run cut short, fewer sweep points) into a scratch folder: it must fill every value of
/// the template, write every table with a row per experiment or sweep point, and draw every
/// figure the page shows, each a small PNG. The physics is asserted by the tests above; the
/// quick numbers mean nothing.
#[test]
fn the_regenerate_command_writes_every_table_and_figure() {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("hydrosim-rigs-regen-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let started = std::time::Instant::now();
    let out = std::process::Command::new("sh")
        .arg(root.join("docs/rigs/regenerate.sh"))
        .current_dir(&root)
        .env("HYDROSIM", env!("CARGO_BIN_EXE_hydrosim"))
        .env("QUICK", "1")
        .env("OUT", &dir)
        .env_remove("KEEP")
        .env_remove("REUSE")
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{log}");
    eprintln!(
        "regenerate.sh QUICK=1: {:.1} s wall",
        started.elapsed().as_secs_f64()
    );
    let md = std::fs::read_to_string(dir.join("rigs.md")).unwrap();
    assert!(!md.contains("{{"), "a value of the template was not filled");
    assert!(
        md.contains("QUICK mode"),
        "the page does not say it is a quick run"
    );
    // (the header of a table, its rows): one per experiment, per sweep point, per sweep.
    let tables = [
        ("| experiment | stop (s) |", 8),
        ("| trajectory | HBC (J) |", 3),
        ("| duty | Q_load (l/min) | p_A (bar) | q_A", 4),
        ("| duty | Q_load (l/min) | p_A (bar), short run |", 1),
        ("| duty | Q_load (l/min at 10 bar) |", 2),
        ("| sweep | points (failed) |", 3),
        ("| experiment | BDF tolerance |", 8),
        ("| experiment | energy at BDF 1e-8 (J) |", 4),
        ("| experiment | K_P run (1/m) |", 2),
    ];
    for (header, rows) in tables {
        let found = table_rows(&md, header);
        assert!(!found.is_empty(), "no table `{header}`");
        for t in &found {
            assert_eq!(t.len(), rows, "table `{header}`: {t:?}");
            assert_numbers_in(t);
        }
    }
    // Forward with static and with plate check valves: two tables of the same header.
    assert_eq!(
        table_rows(&md, "| duty | Q_load (l/min) | p_A (bar) | q_A").len(),
        2
    );
    assert_every_figure_drawn(&md, &dir);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The body rows of every table whose header starts with `header`.
fn table_rows(md: &str, header: &str) -> Vec<Vec<String>> {
    let lines: Vec<&str> = md.lines().collect();
    let mut tables = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        if line.starts_with(header) {
            let body = lines[i + 2..]
                .iter()
                .take_while(|l| l.starts_with('|'))
                .map(|l| l.to_string());
            tables.push(body.collect());
        }
    }
    tables
}

/// Every row of a generated table has a number in its second or third cell, and no cell
/// is empty but for a failed run's (which says so).
fn assert_numbers_in(rows: &[String]) {
    for row in rows {
        let cells: Vec<&str> = row.trim_matches('|').split('|').map(str::trim).collect();
        let number = |c: &str| {
            c.split_whitespace()
                .next()
                .is_some_and(|w| w.parse::<f64>().is_ok())
        };
        assert!(
            cells.iter().skip(1).take(2).any(|c| number(c)),
            "no number in `{row}`"
        );
        assert!(
            row.contains("failed") || cells.iter().all(|c| !c.is_empty()),
            "an empty cell in `{row}`"
        );
    }
}

/// Every `![...](rigs/NAME.png)` of the page is a PNG 900 pixels wide under 100 kB, and
/// every PNG written is on the page.
fn assert_every_figure_drawn(md: &str, dir: &std::path::Path) {
    let shown: Vec<&str> = md
        .split("](rigs/")
        .skip(1)
        .map(|rest| &rest[..rest.find(')').unwrap()])
        .collect();
    assert!(shown.len() >= 16, "{} figures on the page", shown.len());
    for name in &shown {
        let bytes =
            std::fs::read(dir.join("rigs").join(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{name} is not a PNG");
        let width = u32::from_be_bytes([bytes[16], bytes[17], bytes[18], bytes[19]]);
        assert_eq!(width, 900, "{name}");
        assert!(bytes.len() < 100_000, "{name}: {} bytes", bytes.len());
    }
    let mut written: Vec<String> = std::fs::read_dir(dir.join("rigs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    let mut on_page: Vec<String> = shown.iter().map(|s| s.to_string()).collect();
    on_page.sort();
    on_page.dedup();
    assert_eq!(written, on_page, "figures written and figures on the page");
}
