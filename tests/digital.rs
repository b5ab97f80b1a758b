//! What the `Modelica.Electrical.Digital` examples need of the language and the simulator,
//! each on a model small enough to check by hand: `break` in a model's algorithm (spec
//! 11.2.7), the event iteration after the initialization, where `initial()` is false
//! (spec 3.7.3, 8.6), discrete aliases whose fixed start values differ (they fix `pre`,
//! spec 8.6) and a jump of a delay's input at the initial event arriving one delay time
//! later (spec 3.7.4.1).

#[path = "common/results.rs"]
mod results;
#[path = "common/run.rs"]
mod run;

use hydrosim::pipeline::SimulateOptions;
use hydrosim::solve::Method;
use run::{stop_at, try_run_text};

/// The value of `name` in the row closest to `t`.
fn at(r: &results::Results, name: &str, t: f64) -> f64 {
    r.column(name)[r.row_at(t)]
}

const BREAK: &str = "model BreakAtRunTime
  Integer k(start = 0, fixed = true);
  Integer first;
  Integer count;
  Real s;
algorithm
  first := 0;
  s := 0;
  for i in 1:5 loop
    if i * k > 6 then
      first := i;
      break;
    end if;
    s := s + i;
  end for;
  count := 0;
  for i in 1:3 loop
    for j in 1:4 loop
      if j > k then
        break;
      end if;
      count := count + 1;
    end for;
  end for;
equation
  when sample(0.1, 0.1) then
    k = pre(k) + 1;
  end when;
end BreakAtRunTime;
";

/// The loops of [`BREAK`] run by hand for one `k`: `first`, `s` and `count`.
fn break_by_hand(k: i64) -> (f64, f64, f64) {
    let (mut first, mut s) = (0, 0);
    for i in 1..=5 {
        if i * k > 6 {
            first = i;
            break;
        }
        s += i;
    }
    let mut count = 0;
    for _ in 1..=3 {
        for j in 1..=4 {
            if j > k {
                break;
            }
            count += 1;
        }
    }
    (first as f64, s as f64, count as f64)
}

#[test]
fn break_leaves_the_innermost_loop_at_a_condition_known_at_run_time() {
    let r = try_run_text(BREAK, "BreakAtRunTime", &stop_at(0.95)).unwrap_or_else(|e| panic!("{e}"));
    for k in 0..=8 {
        let t = 0.05 + 0.1 * k as f64;
        assert_eq!(at(&r, "k", t), k as f64, "k at {t}");
        let (first, s, count) = break_by_hand(k);
        assert_eq!(at(&r, "first", t), first, "first at k = {k}");
        assert_eq!(at(&r, "s", t), s, "s at k = {k}");
        assert_eq!(at(&r, "count", t), count, "count at k = {k}");
    }
}

const BREAK_ALWAYS: &str = "model BreakAlways
  Integer n;
algorithm
  n := 0;
  for i in 1:10 loop
    n := n + i;
    if i >= 3 then
      break;
    end if;
  end for;
end BreakAlways;
";

#[test]
fn a_break_known_when_compiling_ends_the_unrolled_loop() {
    let r =
        try_run_text(BREAK_ALWAYS, "BreakAlways", &stop_at(0.1)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r.last("n"), 6.0);
}

const AFTER_INIT: &str = "model AfterInit
  Integer aux(start = 0, fixed = true);
  Integer g;
  Integer n(start = 0, fixed = true);
  Integer m(start = 0, fixed = true);
  Integer p(start = 0, fixed = true);
equation
  aux = if time < 100 then 5 else 6;
  g = pre(aux);
  when change(g) and not initial() then
    n = pre(n) + 1;
  end when;
  when not initial() then
    m = pre(m) + 1;
  end when;
  when initial() then
    p = pre(p) + 1;
  end when;
end AfterInit;
";

#[test]
fn the_event_iteration_after_the_initialization_sees_initial_false() {
    // The initialization gives g = pre(aux) = 0; the event iteration after it (pre(aux) =
    // aux = 5, initial() false) changes g, so `change(g) and not initial()` acts once, and
    // `not initial()` becomes true once; `initial()` acts in the initialization only.
    // With `aux = 5` the equation is a constant alias, which must not replace pre(aux)
    // by 5: its fixed start 0 is pre(aux) at the initialization.
    let constant = AFTER_INIT.replace("aux = if time < 100 then 5 else 6;", "aux = 5;");
    for text in [AFTER_INIT, constant.as_str()] {
        for method in [Method::Bdf, Method::Esdirk34, Method::TrBdf2] {
            let opts = SimulateOptions {
                method,
                ..stop_at(1.0)
            };
            let r = try_run_text(text, "AfterInit", &opts).unwrap_or_else(|e| panic!("{e}"));
            for t in [0.0, 0.5, 1.0] {
                assert_eq!(at(&r, "g", t), 5.0, "g at {t} ({method:?})");
                assert_eq!(at(&r, "n", t), 1.0, "n at {t} ({method:?})");
                assert_eq!(at(&r, "m", t), 1.0, "m at {t} ({method:?})");
                assert_eq!(at(&r, "p", t), 1.0, "p at {t} ({method:?})");
            }
        }
    }
}

const DISCRETE_ALIASES: &str = "model DiscreteAliases
  Integer a(start = 1, fixed = true);
  Integer b(start = 2, fixed = true);
  Integer c;
  Integer pa;
equation
  a = c;
  c = b;
  when sample(0.25, 0.25) then
    b = pre(b) + 10;
  end when;
  pa = pre(a);
end DiscreteAliases;
";

#[test]
fn discrete_aliases_with_different_fixed_starts_keep_their_own_pre_values() {
    // `fixed` fixes pre(a) = 1 and pre(b) = 2 (spec 8.6); a = c = b at every instant.
    let r = try_run_text(DISCRETE_ALIASES, "DiscreteAliases", &stop_at(1.1))
        .unwrap_or_else(|e| panic!("{e}"));
    for k in 0..=4 {
        let t = 0.1 + 0.25 * k as f64;
        let b = 2.0 + 10.0 * k as f64;
        assert_eq!(at(&r, "b", t), b, "b at {t}");
        assert_eq!(at(&r, "a", t), b, "a at {t}");
        assert_eq!(at(&r, "c", t), b, "c at {t}");
        assert_eq!(at(&r, "pa", t), b, "pa at {t}");
    }
}

const REAL_ALIASES: &str = "model RealAliases
  Real a(start = 1, fixed = true);
  Real b(start = 2, fixed = true);
equation
  der(a) = -a;
  a = b;
end RealAliases;
";

#[test]
fn continuous_aliases_with_different_fixed_starts_are_still_refused() {
    let file = run::ModelFile::new(REAL_ALIASES, "RealAliases");
    let codes = run::refused_codes(&file.path, "RealAliases");
    assert_eq!(codes, ["E0501"]);
}

const DELAYED_START: &str = "model DelayedStart
  Integer x(start = 1, fixed = true);
  Real xr;
  Integer xd;
equation
  x = if time < 100 then 3 else 4;
  xr = pre(x);
  xd = integer(delay(xr, 0.5));
end DelayedStart;
";

#[test]
fn the_initial_events_jump_comes_out_of_a_delay_one_delay_time_later() {
    // xr is 1 in the initialization (pre(x) = start) and 3 after the initial event: the
    // delay holds the start value 1 until t = 0.5, where the jump arrives (its right limit
    // at the event there is 3), and the run has exactly one event there.
    let r = try_run_text(DELAYED_START, "DelayedStart", &stop_at(1.0))
        .unwrap_or_else(|e| panic!("{e}"));
    let (time, xd) = (r.time(), r.column("xd"));
    for (t, v) in time.iter().zip(&xd) {
        let expected = if *t < 0.5 { 1.0 } else { 3.0 };
        if (*t - 0.5).abs() > 1e-9 {
            assert_eq!(*v, expected, "xd at {t}");
        }
    }
    let last_at_half = time
        .iter()
        .rposition(|t| (*t - 0.5).abs() <= 1e-9)
        .expect("a row at 0.5");
    assert_eq!(xd[last_at_half], 3.0, "the right limit at 0.5");
}
