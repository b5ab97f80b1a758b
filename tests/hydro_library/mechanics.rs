//! HydroSim.Mechanics: masses, springs, dampers, stick-slip friction and position
//! sources.
//! Expected numbers are derived here from the physical laws (see `main.rs`).

use super::*;

#[test]
fn a_mass_on_an_inclined_axis_feels_g_sin_of_the_inclination() {
    let r = simulate("HydroSim.Examples.MassOnARamp", 1.0);
    let g_axis = 9.81 * (30.0f64).to_radians().sin();
    for t in [0.25, 0.5, 1.0] {
        let slide = -g_axis * t * t / 2.0;
        assert!(
            rel(r.at("slider.s", t), slide) < 1e-9,
            "t = {t}: {}",
            r.at("slider.s", t)
        );
    }
    // On the spring: s = -(m g_axis/c)(1 - cos w t), checked at every row to the bound of
    // the vertical MassSpring test (the same solver tolerance on a 0.5 mm deflection).
    let (c, m) = (1e4, 1.0f64);
    let (w, s_static) = ((c / m).sqrt(), m * g_axis / c);
    let worst = r
        .time()
        .iter()
        .zip(r.column("held.s"))
        .map(|(t, s)| (s + s_static * (1.0 - (w * t).cos())).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-4 * s_static,
        "max deviation {worst} m, static {s_static} m"
    );
}

#[test]
fn mass_on_a_spring_oscillates_about_the_static_deflection() {
    let r = simulate("HydroSim.Examples.MassSpring", 1.0);
    let (m, c, g) = (1.0f64, 1e4, 9.81);
    let (w, s_static) = ((c / m).sqrt(), m * g / c);
    let worst = r
        .time()
        .iter()
        .zip(r.column("mass.s"))
        .map(|(t, s)| (s + s_static * (1.0 - (w * t).cos())).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-4 * s_static,
        "max deviation {worst} m, static deflection {s_static} m"
    );
}

#[test]
fn spring_damper_releases_the_mass_into_the_analytic_damped_oscillation() {
    // m x'' + d x' + c x = 0, x(0) = 10 mm, v(0) = 0 (m = 1 kg, c = 1e4 N/m, d = 20 N s/m).
    let (m, c, d, x0) = (1.0f64, 1e4, 20.0, 0.01);
    let r = simulate("HydroSim.Examples.SpringDamperRelease", 0.2);
    let w0 = (c / m).sqrt();
    let zeta = d / (2.0 * (c * m).sqrt());
    let wd = w0 * (1.0 - zeta * zeta).sqrt();
    let x = |t: f64| {
        x0 * (-zeta * w0 * t).exp()
            * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin())
    };
    let time = r.time();
    for t in [0.01, 0.037, 0.1, 0.2] {
        let i = r.row_at(t);
        let (got, want) = (r.column("body.s")[i], x(time[i]));
        assert!(
            (got - want).abs() < 1e-6 * x0,
            "t = {}: x = {got}, analytic {want}",
            time[i]
        );
    }
}

/// Checks the stick phases of a `MassWithStickSlip` named `mass`: in every row where it is
/// stuck the velocity is exactly 0, the position does not move from the row before, and the
/// friction force is the driving force, within +-r_H.
fn assert_stuck_rows(r: &Results, mass: &str, r_h: f64, method: Method) -> usize {
    let col = |n: &str| r.column(&format!("{mass}.{n}"));
    let (stuck, v, s, f_f, f_load) = (col("stuck"), col("v"), col("s"), col("f_F"), col("f_load"));
    let mut rows = 0;
    for i in 1..stuck.len() {
        if stuck[i] == 1.0 && stuck[i - 1] == 1.0 {
            assert_eq!(v[i], 0.0, "{mass}: v at row {i} while stuck");
            // v = 0 makes der(s) = 0 exactly; the dense output of ESDIRK34 between its steps
            // still rounds s by an ulp (measured 5.6e-17 m at s = 0.29 m), BDF and TR-BDF2
            // keep it bit for bit.
            let ulps = if method == Method::Esdirk34 { 4.0 } else { 0.0 };
            assert!(
                (s[i] - s[i - 1]).abs() <= ulps * f64::EPSILON * s[i].abs(),
                "{mass}: s moved at row {i} while stuck ({method:?}): {} -> {}",
                s[i - 1],
                s[i]
            );
            assert_eq!(
                f_f[i], f_load[i],
                "{mass}: friction is not the load at row {i}"
            );
            assert!(
                f_load[i].abs() <= r_h * (1.0 + 1e-8),
                "{mass}: stuck under {}",
                f_load[i]
            );
            rows += 1;
        }
    }
    rows
}

/// Mass m from rest, stuck, under A sin(w t) with a constant Coulomb level c = r_H and no
/// viscous friction: breakaway at sin(w t_b) = c/A, then m v' = A sin(w t) - c, so
/// v = A/(m w) (cos w t_b - cos w t) - c/m (t - t_b) and
/// x = A/(m w) (cos(w t_b) (t - t_b) - (sin w t - sin w t_b)/w) - c/(2m) (t - t_b)^2.
struct CoulombSlip {
    m: f64,
    a: f64,
    w: f64,
    c: f64,
}

impl CoulombSlip {
    fn t_b(&self) -> f64 {
        (self.c / self.a).asin() / self.w
    }
    fn v(&self, t: f64) -> f64 {
        let tb = self.t_b();
        self.a / (self.m * self.w) * ((self.w * tb).cos() - (self.w * t).cos())
            - self.c / self.m * (t - tb)
    }
    fn x(&self, t: f64) -> f64 {
        let (tb, w) = (self.t_b(), self.w);
        let k = self.a / (self.m * w);
        k * ((w * tb).cos() * (t - tb) - ((w * t).sin() - (w * tb).sin()) / w)
            - self.c / (2.0 * self.m) * (t - tb).powi(2)
    }
}

#[test]
fn stick_slip_mass_holds_below_the_stiction_force_and_breaks_away_above_it() {
    each_method(
        "HydroSim.Examples.StickSlipSine",
        2.0,
        stick_slip_sine_checks,
    );
}

fn stick_slip_sine_checks(r: &Results, method: Method) {
    let (r_h, f) = (400.0, 1.0);
    // 0.9 r_H: stuck the whole run, x and v exactly 0, the friction force is the load.
    for n in ["held.s", "held.v"] {
        assert!(r.column(n).iter().all(|&x| x == 0.0), "{n} moved");
    }
    assert!(r.column("held.stuck").iter().all(|&b| b == 1.0));
    assert_eq!(r.column("held.f_F"), r.column("below.y"));
    let peak = r.column("held.f_F").iter().cloned().fold(0.0, f64::max);
    assert!(
        (peak - 0.9 * r_h).abs() < 1e-3 * r_h,
        "largest holding force {peak}"
    );
    // 1.1 r_H: breakaway where 1.1 r_H sin(2 pi f t) = r_H, forward at t_b, backward half a
    // period later, each period; it sticks again in between (|load| <= r_H when v returns to 0).
    let t_b = (1.0f64 / 1.1).asin() / (2.0 * PI * f);
    let modes = r.changes("slides.mode");
    let breakaways: Vec<_> = modes.iter().filter(|m| m.1 != 0.0).collect();
    // Four breakaways and three re-sticks (the fourth slip lasts past the stop time).
    assert_eq!(modes.len(), 7, "mode changes {modes:?}");
    assert_eq!(breakaways.len(), 4);
    for (k, b) in breakaways.iter().enumerate() {
        let want = t_b + k as f64 * 0.5 / f;
        assert!(
            (b.0 - want).abs() < 1e-9,
            "breakaway {k} at {}, exact {want}",
            b.0
        );
        assert_eq!(
            b.1,
            if k % 2 == 0 { 1.0 } else { -1.0 },
            "direction of breakaway {k}"
        );
    }
    // Nothing moves before the first breakaway.
    let first = r.row_at(t_b) - 1;
    assert!(r.column("slides.s")[..first].iter().all(|&x| x == 0.0));
    // The stick band: stuck rows between the slips (and before the first one).
    let rows = assert_stuck_rows(r, "slides", r_h, method);
    assert!(rows > 500, "{rows} stuck rows");
    // The load is mirrored after half a period, so the backward slip undoes the forward
    // one: back at x = 0 (to the integration error) after each period.
    let x_slip = r.at("slides.s", 0.6);
    assert!(x_slip > 0.1, "forward slip {x_slip}");
    // (stuck again on [1.044, 1.18] and on [1.544, 1.68])
    let x = r.at("slides.s", 1.1);
    assert!(
        x.abs() < 1e-5 * x_slip,
        "x(1.1) = {x}, forward slip {x_slip}"
    );
    let x = r.at("slides.s", 1.6);
    assert!(
        (x - x_slip).abs() < 1e-5 * x_slip,
        "x(1.6) = {x}, forward slip {x_slip}"
    );
}

#[test]
fn stick_slip_mass_under_constant_coulomb_friction_follows_the_exact_piecewise_solution() {
    // d_v = 0 and d_c = r_H = 400 N: slipping against a constant force.
    let opts = SimulateOptions {
        sets: vec![("slides.d_v".into(), 0.0), ("slides.d_c".into(), 400.0)],
        ..SimulateOptions::default()
    };
    let r = simulate_with("HydroSim.Examples.StickSlipSine", 2.0, &opts);
    let slip = CoulombSlip {
        m: 20.0,
        a: 440.0,
        w: 2.0 * PI,
        c: 400.0,
    };
    let t_b = slip.t_b();
    let t_s = bisect(|t| slip.v(t), t_b + 0.05, t_b + 0.5);
    assert!(slip.v(t_b + 0.05) > 0.0 && slip.v(t_b + 0.5) < 0.0);
    let x_slip = slip.x(t_s);
    // Stuck at t_s: the load 440 sin(2 pi t_s) must lie in the band for the mass to stay.
    assert!((440.0 * (2.0 * PI * t_s).sin()).abs() <= 400.0);
    let modes = r.changes("slides.mode");
    assert_eq!(modes.len(), 8, "mode changes {modes:?}");
    for k in 0..4 {
        let half = k as f64 * 0.5;
        let dir = if k % 2 == 0 { 1.0 } else { -1.0 };
        let (b, s) = (modes[2 * k], modes[2 * k + 1]);
        assert!(
            (b.0 - (t_b + half)).abs() < 1e-9 && b.1 == dir,
            "breakaway {b:?}"
        );
        assert!(
            (s.0 - (t_s + half)).abs() < 1e-6 && s.1 == 0.0,
            "re-stick {s:?}, exact {}",
            t_s + half
        );
    }
    // The forward slip against the closed form (measured: 8e-9 m with Tolerance 1e-8).
    let (time, x) = (r.time(), r.column("slides.s"));
    let mut n = 0;
    for i in 0..time.len() {
        if time[i] > t_b && time[i] < t_s {
            let want = slip.x(time[i]);
            assert!(
                (x[i] - want).abs() < 1e-7,
                "x({}) = {}, exact {want}",
                time[i],
                x[i]
            );
            n += 1;
        }
    }
    assert!(n > 150, "{n} rows in the slip");
    // Held at the slip distance, then slid back by the mirrored slip.
    for t in [0.5, 0.68] {
        assert!(
            (r.at("slides.s", t) - x_slip).abs() < 1e-7,
            "x({t}), exact {x_slip}"
        );
    }
    assert!(
        r.at("slides.s", 1.0).abs() < 1e-7,
        "x(1) = {}",
        r.at("slides.s", 1.0)
    );
    assert!(assert_stuck_rows(&r, "slides", 400.0, Method::Bdf) > 500);
}

#[test]
fn stick_slip_mass_reverses_at_once_above_the_stiction_force_and_stays_stuck_below_it() {
    let r = simulate("HydroSim.Examples.StickSlipReversal", 0.05);
    let (m, c, v0) = (20.0, 400.0, -0.5);
    for (name, f) in [("reverses", 500.0), ("stops", 300.0)] {
        // Sliding backwards: m v' = F + c, v = v0 + (F + c) t / m, zero at t_0.
        let t0 = -v0 * m / (f + c);
        let x0 = v0 * t0 + 0.5 * (f + c) / m * t0 * t0;
        let modes = r.changes(&format!("{name}.mode"));
        let (s, v) = (
            r.column(&format!("{name}.s")),
            r.column(&format!("{name}.v")),
        );
        let time = r.time();
        let exact = |t: f64| {
            if t <= t0 {
                (v0 * t + 0.5 * (f + c) / m * t * t, v0 + (f + c) / m * t)
            } else if f > c {
                let dt = t - t0;
                (x0 + 0.5 * (f - c) / m * dt * dt, (f - c) / m * dt)
            } else {
                (x0, 0.0)
            }
        };
        // Within the run's Tolerance = 1e-8 (absolute at these magnitudes); measured 1.8e-9
        // at worst.
        for i in 0..time.len() {
            let (xw, vw) = exact(time[i]);
            assert!(
                (s[i] - xw).abs() < 1e-8 && (v[i] - vw).abs() < 1e-8,
                "{name}: s({t}) = {}, v = {}, exact {xw}, {vw}",
                s[i],
                v[i],
                t = time[i]
            );
        }
        assert!(
            (modes[0].0 - t0).abs() < 1e-9,
            "{name}: v = 0 at {:?}, exact {t0}",
            modes[0]
        );
        if f > c {
            // Stuck and broken away again within the event at t_0: mode -1 -> 1.
            assert_eq!(modes.len(), 1, "{name}: {modes:?}");
            assert_eq!(modes[0].1, 1.0);
            assert!(r.column("reverses.stuck").iter().all(|&b| b == 0.0));
        } else {
            assert_eq!(modes, vec![(modes[0].0, 0.0)], "{name}");
            assert!(assert_stuck_rows(&r, name, c, Method::Bdf) > 300);
        }
    }
}

/// A mass at rest with a load above r_H from the very start slips at once (the breakaway
/// condition is already true at t = 0, so only `when initial()` can start the slip). Analytic:
/// m a(0+) = F - r_H (the Stribeck term is r_H at v = 0) and the friction stays between d_c
/// and r_H + d_v v, which bounds v(1 ms); the terminal velocity is (F - d_c)/d_v, reached with the time constant m/d_v = 0.1 s.
#[test]
fn stick_slip_mass_loaded_above_stiction_from_the_start_slips_at_once() {
    each_method("tests/rigs/BreakawayAtStart.mo", 1.0, |r, method| {
        let (f, m, d_v, d_c, r_h) = (500.0, 20.0, 200.0, 100.0, 400.0);
        let v_early = r.at("load.v", 1e-3);
        // Friction between d_c and r_H + d_v v while it speeds up from rest.
        let (lower, upper) = ((f - r_h - d_v * 0.01) / m * 1e-3, (f - d_c) / m * 1e-3);
        assert!(
            v_early > lower && v_early < upper,
            "{method:?}: v(1 ms) = {v_early}, expected in [{lower}, {upper}]"
        );
        let v_end = r.last("load.v");
        let terminal = (f - d_c) / d_v;
        assert!(
            rel(v_end, terminal) < 1e-3,
            "{method:?}: v(1 s) = {v_end}, terminal {terminal}"
        );
    });
}

#[test]
fn smooth_stribeck_friction_gives_the_viscous_terminal_velocity() {
    let r = simulate("HydroSim.Examples.FrictionSlide", 1.0);
    // F = d_v v + d_c + (r_H - d_c) exp(-(v/v_0)^2): 500 = 200 v + 100 at v = 2 m/s. Once the
    // Stribeck term has gone (v >> v_0, within the first ~0.03 s) m dv/dt = 400 - 200 v, so
    // the remaining gap after 1 s is below 2 exp(-0.97 * 10) = 1.2e-4 m/s.
    let v = r.last("load.v");
    assert!((v - 2.0).abs() < 2e-4, "v = {v}, terminal 2 m/s");
    assert!(v < 2.0, "overshoot {v}");
}

#[test]
fn position_source_excites_a_spring_mass_at_the_analytic_amplitude() {
    // m x'' + c x = c A sin(w t) from rest: x = A c/(c - m w^2)(sin w t - w/w0 sin w0 t).
    let (m, c, a, w) = (10.0, 1e4, 0.01, 4.0 * PI);
    let w0 = f64::sqrt(c / m);
    let r = simulate("HydroSim.Examples.PositionDrive", 1.0);
    for t in [0.1, 0.25, 0.5, 0.75, 1.0] {
        let want = a * c / (c - m * w * w) * ((w * t).sin() - w / w0 * (w0 * t).sin());
        let got = r.at("mass.s", t);
        // Undamped: the phase error of the solver (tolerance 1e-9) accumulates over the
        // five periods, about 1e-6 of the amplitude at the end.
        assert!((got - want).abs() < 1e-5 * a, "t = {t}: {got} vs {want}");
        // The source follows its signal exactly and carries the spring force.
        assert!((r.at("source.flange.s", t) - a * (w * t).sin()).abs() < 1e-12);
    }
}

#[test]
fn a_position_imposed_on_a_mass_takes_the_force_of_newtons_law() {
    // Index 3, reduced: s = A sin(w t) is imposed, so the source pushes with
    // f = m (s'' + g) = m (g - A w^2 sin(w t)). The mass's fixed start values are released:
    // the source determines them.
    let text = "model PositionOnMass\n  HydroSim.Blocks.Sine motion(amplitude = 0.01);\n  \
                HydroSim.Mechanics.Position source;\n  \
                HydroSim.Mechanics.Mass mass(g = 9.81, s(fixed = false), v(fixed = false));\n\
                equation\n  connect(motion.y, source.s_ref);\n  \
                connect(source.flange, mass.flange_a);\nend PositionOnMass;\n";
    let r = simulate_text(text, "PositionOnMass", 1.0).unwrap_or_else(|e| panic!("{e}"));
    let (a, w, m, g) = (0.01, 2.0 * PI, 20.0, 9.81);
    let (t, f) = (r.time(), r.column("mass.flange_a.f"));
    for i in 0..t.len() {
        let want = m * (g - a * w * w * (w * t[i]).sin());
        assert!(
            (f[i] - want).abs() < 1e-9 * m * g,
            "t = {}: {} vs {want}",
            t[i],
            f[i]
        );
        assert!((r.column("source.flange.f")[i] + f[i]).abs() < 1e-12);
    }
}

#[test]
fn a_stick_slip_mass_driven_by_a_position_source_takes_the_friction_of_its_velocity() {
    // s = A sin(w t) imposed on a vertical load (g = 9.81) with the paper's friction: the
    // mass slides at v = A w cos(w t), the friction is the slip law of that velocity,
    // F_F = d_v v + sign(v) (d_c + (r_H - d_c) exp(-(v/v_0)^2)), reversing at v = 0, and the
    // source pushes with f = m (s'' + g) + F_F.
    let text = "model PositionOnStickSlip\n  HydroSim.Blocks.Sine motion(amplitude = 0.01);\n  \
                HydroSim.Mechanics.Position source;\n  \
                HydroSim.Mechanics.MassWithStickSlip mass(g = 9.81, prescribedMotion = true);\n\
                equation\n  connect(motion.y, source.s_ref);\n  \
                connect(source.flange, mass.flange_a);\nend PositionOnStickSlip;\n";
    let r = simulate_text(text, "PositionOnStickSlip", 2.0).unwrap_or_else(|e| panic!("{e}"));
    let (a, w, m, g) = (0.01, 2.0 * PI, 20.0, 9.81);
    let (d_v, d_c, r_h, v_0) = (200.0, 100.0, 400.0, 0.01);
    let (t, f, mode) = (r.time(), r.column("mass.flange_a.f"), r.column("mass.mode"));
    let mut reversals = 0;
    for i in 0..t.len() {
        let v = a * w * (w * t[i]).cos();
        let acc = -a * w * w * (w * t[i]).sin();
        if v.abs() > 1e-9 {
            assert_eq!(mode[i], v.signum(), "t = {}: mode", t[i]);
        } else {
            reversals += 1;
        }
        // At a reversal the event rows carry the mode before and after it.
        let friction = d_v * v + mode[i] * (d_c + (r_h - d_c) * (-(v / v_0).powi(2)).exp());
        let want = m * (acc + g) + friction;
        assert!(
            (f[i] - want).abs() < 1e-9 * r_h,
            "t = {}: {} vs {want}",
            t[i],
            f[i]
        );
    }
    // v = 0 at t = 0.25, 0.75, 1.25, 1.75: two event rows each.
    assert_eq!(reversals, 8, "{reversals} rows at a reversal");
}
