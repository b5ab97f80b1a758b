//! Event handling with Modelica semantics: reads the event's cause; writes relation states,
//! discrete variables, `pre` values, reinitialised states and the schedule of time
//! relations. At an event: `pre` takes the left-limit values, relations are recomputed
//! (those whose crossing function fired are flipped, so an event found at `h = 1e-15`
//! still switches `h < 0`), when-clauses whose condition became true act, and this repeats
//! until no discrete variable changes (event iteration). The initial event's first pass
//! is the initialization's own (its `pre` values, `initial()` true); the event iteration
//! after it has `initial()` false (spec 3.7.3: a time event at the start), so
//! `when change(x) and not initial()` sees what the initialization changed.

use super::compile::ActionLayout;
use super::model::{EventFailure, SimModel};
use super::system::System;
use crate::solve::{EventAction, EventCause};
use crate::symbolic::Mode;

/// The most iterations of one event before it is reported as not settling.
const MAX_EVENT_ITERATIONS: usize = 100;

/// The first instant `start + k*interval` (k >= 0) strictly after `after`.
pub fn next_instant(start: f64, interval: f64, after: f64) -> Option<f64> {
    // NaN intervals (a sample of non-parameters) never fire.
    if interval.is_nan() || interval <= 0.0 || !start.is_finite() {
        return None;
    }
    let tolerance = 1e-12 * interval.max(after.abs());
    let k = ((after - start) / interval).floor().max(-1.0) + 1.0;
    let mut t = start + k * interval;
    if t <= after + tolerance {
        t = start + (k + 1.0) * interval;
    }
    Some(t)
}

/// The `k` of the instant `start + k*interval` that `t` is, if it is one.
fn instant_index(start: f64, interval: f64, t: f64) -> Option<i64> {
    if interval.is_nan() || interval <= 0.0 {
        return None;
    }
    let k = ((t - start) / interval).round();
    (k >= 0.0 && (start + k * interval - t).abs() <= 1e-9 * interval).then_some(k as i64)
}

/// Marks the samples whose instant `t` is (when `active`). An instant fires once: a state
/// event a picosecond after a sample's own time event (a relation on `time - tOn`) is within
/// the instant's tolerance, but the instant is already taken (`fired` holds the last
/// instant index of each sample).
fn set_samples(sys: &mut System, fired: &mut [Vec<i64>], t: f64, active: bool) {
    for (tape, flags) in sys.samples.iter_mut().enumerate() {
        for (k, flag) in flags.iter_mut().enumerate() {
            let (s, i) = sys.model.samples[tape][k];
            let index = instant_index(s, i, t);
            *flag = active && index.is_some_and(|n| n > fired[tape][k]);
            if *flag {
                fired[tape][k] = index.unwrap_or(-1);
            }
        }
    }
}

/// The (tape, relation) of each global root index.
fn root_location(sys: &System, root: usize) -> Option<(usize, usize)> {
    let mut offset = 0;
    for (tape, r) in sys.relations.iter().enumerate() {
        if root < offset + r.len() {
            return Some((tape, root - offset));
        }
        offset += r.len();
    }
    None
}

/// The global root index of relation `k` of `tape` (the inverse of [`root_location`]).
fn root_index(sys: &System, tape: usize, k: usize) -> usize {
    sys.relations[..tape].iter().map(Vec::len).sum::<usize>() + k
}

pub fn handle(model: &mut SimModel, t: f64, x: &mut [f64], cause: EventCause) -> EventAction {
    let initial = cause == EventCause::Initial;
    let fired: Vec<(usize, usize)> = match &cause {
        EventCause::State { roots } => {
            let sys = model.sys.borrow();
            roots
                .iter()
                .filter_map(|r| root_location(&sys, *r))
                .collect()
        }
        // A relation on time scheduled for now switches now, whatever rounding says.
        EventCause::Time => {
            let tolerance = 1e-12 * t.abs().max(1.0);
            model
                .scheduled
                .iter()
                .filter(|s| (s.0 - t).abs() <= tolerance)
                .map(|s| (s.1, s.2))
                .collect()
        }
        EventCause::Initial | EventCause::Terminal => Vec::new(),
    };
    let flipped: Vec<(usize, usize, bool)> = {
        let sys = model.sys.borrow();
        fired
            .iter()
            .map(|&(a, b)| (a, b, !sys.relations[a][b]))
            .collect()
    };
    let left_inputs = delay_inputs_now(model, t, x);
    model.sys.borrow_mut().delays.right_limit = true;
    model.sys.borrow_mut().delays.event_time = t;
    {
        let mut sys = model.sys.borrow_mut();
        sys.set_states(x);
        sys.initial = initial;
        sys.terminal = cause == EventCause::Terminal;
        set_samples(&mut sys, &mut model.samples_fired, t, true);
        if !initial {
            let n = sys.n();
            let (values, pre) = sys.values.split_at_mut(2 * n);
            pre.copy_from_slice(&values[..n]);
        }
    }
    let action = iterate(model, t, x, &flipped, initial);
    let mut sys = model.sys.borrow_mut();
    set_samples(&mut sys, &mut model.samples_fired, t, false);
    sys.initial = false;
    sys.set_states(x);
    // Twice, so the delays see their inputs' right-limit values; recorded, so a jump at an
    // event stays a jump when it arrives at the end of a delay line.
    let result = sys
        .evaluate(t, Mode::Continuous)
        .and_then(|_| sys.evaluate(t, Mode::Continuous));
    let action = match result {
        Ok(()) => {
            sys.keep_branch();
            sys.record_delays(t);
            action
        }
        Err(e) => {
            model.failure.borrow_mut().get_or_insert((t, e));
            EventAction::Fail
        }
    };
    remember_conditions(&mut sys, &mut model.when_before, t);
    let right_inputs = sys.delays.inputs.clone();
    sys.delays.right_limit = false;
    let delay_times = sys.model.delay_times.clone();
    drop(sys);
    schedule_arrivals(model, t, &left_inputs, &right_inputs, &delay_times);
    model.check_asserts(t);
    schedule_time_relations(model, t);
    action
}

/// Evaluates in event mode with the fired relations flipped.
fn evaluate_event(model: &SimModel, t: f64, flipped: &[(usize, usize, bool)]) -> bool {
    let mut sys = model.sys.borrow_mut();
    let mut result = sys.evaluate(t, Mode::Event);
    if result.is_ok() && !flipped.is_empty() {
        for &(tape, k, value) in flipped {
            sys.relations[tape][k] = value;
        }
        result = sys.evaluate(t, Mode::Continuous);
    }
    let segments = sys.model.segments.len();
    result = result.and_then(|_| sys.evaluate_discrete(t, Mode::Event, None));
    if result.is_ok() && flipped.iter().any(|f| f.0 == segments) {
        for &(tape, k, value) in flipped.iter().filter(|f| f.0 == segments) {
            sys.relations[tape][k] = value;
        }
        result = sys.evaluate_discrete(t, Mode::Continuous, None);
    }
    match result {
        Ok(()) => true,
        Err(e) => {
            model.failure.borrow_mut().get_or_insert((t, e));
            false
        }
    }
}

fn iterate(
    model: &mut SimModel,
    t: f64,
    x: &mut [f64],
    flipped: &[(usize, usize, bool)],
    initial: bool,
) -> EventAction {
    let mut reinitialised = false;
    for iteration in 0..MAX_EVENT_ITERATIONS {
        // The crossing's flips hold for the state where it was located; after a pass that
        // reinitialised a state, relations are evaluated afresh (exactly, as at any event).
        let flips = match (reinitialised, iteration) {
            (true, _) => Vec::new(),
            (false, 0) => flipped.to_vec(),
            (false, _) => flips_still_due(model, t, flipped),
        };
        if !evaluate_event(model, t, &flips) {
            return EventAction::Fail;
        }
        // `initial()` and a sample at the start fire once, in the first pass; later passes
        // fire only conditions that became true since the pass before.
        let (reinit, action) = fire_whens(model, t, x, initial && iteration == 0);
        if let Some(action) = action {
            return action;
        }
        reinitialised |= reinit;
        let changing = changed_discrete(&model.sys.borrow());
        // After the initialization's pass, one with `initial()` false always follows.
        let initialization = initial && iteration == 0;
        if !reinit && changing.is_empty() && !initialization {
            return EventAction::Continue;
        }
        if iteration + 1 == MAX_EVENT_ITERATIONS {
            let failure = EventFailure::NotSettled {
                iterations: MAX_EVENT_ITERATIONS,
                changing,
                reinit,
            };
            model.event_failure.get_or_insert((t, failure));
            return EventAction::Fail;
        }
        let mut sys = model.sys.borrow_mut();
        sys.initial &= !initialization;
        let n = sys.n();
        let (values, pre) = sys.values.split_at_mut(2 * n);
        pre.copy_from_slice(&values[..n]);
        sys.set_states(x);
    }
    EventAction::Continue
}

/// The flips of a later pass: a relation on time scheduled for now keeps its switched
/// value while its crossing function is still zero (up to rounding), but one whose discrete
/// operands changed in the pass before is evaluated as it now is: `time - tOn < d` at a sample
/// that sets `tOn = time` holds again at once. Relations located by a crossing keep theirs.
fn flips_still_due(
    model: &SimModel,
    t: f64,
    flipped: &[(usize, usize, bool)],
) -> Vec<(usize, usize, bool)> {
    let mut sys = model.sys.borrow_mut();
    let mut g = vec![0.0; sys.n_relations()];
    if sys.crossings(t, &mut g).is_err() {
        return flipped.to_vec();
    }
    let on_time = |tape: usize, k: usize| {
        sys.model
            .time_relations
            .get(tape)
            .and_then(|r| r.get(k))
            .is_some_and(Option::is_some)
    };
    let at_switch =
        |tape: usize, k: usize| g[root_index(&sys, tape, k)].abs() <= 1e-9 * t.abs().max(1.0);
    flipped
        .iter()
        .copied()
        .filter(|&(tape, k, _)| !on_time(tape, k) || at_switch(tape, k))
        .collect()
}

/// The discrete variables whose value differs from their `pre` value.
fn changed_discrete(sys: &System) -> Vec<u32> {
    let n = sys.n();
    let differs = |v: usize| {
        let (now, pre) = (sys.values[v], sys.values[2 * n + v]);
        now != pre && !(now.is_nan() && pre.is_nan())
    };
    let vars = sys.model.discrete_vars.iter().copied();
    let mut out: Vec<u32> = vars.filter(|&v| differs(v as usize)).collect();
    // Solved with a loop, a Boolean may read 1e-80 for false: compared as integers.
    let integral = |v: usize| {
        let (now, pre) = (sys.values[v].round(), sys.values[2 * n + v].round());
        now != pre && !(now.is_nan() && pre.is_nan())
    };
    out.extend(
        sys.model
            .typed_discrete
            .iter()
            .filter(|&&v| integral(v as usize)),
    );
    out
}

/// After an event (samples inactive again): each when-condition's value, the reference
/// for "became true" at the next event. A `sample` is true only at its instants, so it
/// must read false here, or its next instant would not count as becoming true.
fn remember_conditions(sys: &mut System, before: &mut [Vec<bool>], t: f64) {
    if sys.evaluate_discrete(t, Mode::Continuous, None).is_err() {
        return;
    }
    for (c, branches) in sys.model.whens.iter().enumerate() {
        for (b, branch) in branches.iter().enumerate() {
            before[c][b] = sys.discrete_outputs[branch.condition as usize] != 0.0;
        }
    }
}

/// Runs the when-clauses whose condition became true. Returns whether a state was
/// reinitialised, and an action that ends the run (terminate, failed assert).
fn fire_whens(
    model: &mut SimModel,
    t: f64,
    x: &mut [f64],
    initial: bool,
) -> (bool, Option<EventAction>) {
    let mut sys = model.sys.borrow_mut();
    let mut reinit = false;
    let whens = sys.model.whens.clone();
    for (c, branches) in whens.iter().enumerate() {
        let mut acted = false;
        for (b, branch) in branches.iter().enumerate() {
            let now = sys.discrete_outputs[branch.condition as usize] != 0.0;
            let became = now
                && if initial {
                    branch.fires_at_start
                } else {
                    !model.when_before[c][b]
                };
            model.when_before[c][b] = now;
            if !became || acted {
                continue;
            }
            acted = true;
            // The initialization already solved this branch's equations with its own.
            let assigned = initial && sys.fired_at_initialization.contains(&(c, b));
            if !assigned {
                settle_assignments(&mut sys, &branch.actions, t);
            }
            for action in &branch.actions {
                match action {
                    ActionLayout::Assign { .. } if assigned => {}
                    ActionLayout::Assign { slot, output } => {
                        sys.values[*slot as usize] = sys.discrete_outputs[*output as usize]
                    }
                    ActionLayout::Reinit { state, output } => {
                        if let Some(xi) = x.get_mut(*state) {
                            *xi = sys.discrete_outputs[*output as usize];
                            reinit = true;
                        }
                    }
                    ActionLayout::Assert {
                        output,
                        message,
                        warning,
                    } => {
                        if sys.discrete_outputs[*output as usize] == 0.0 {
                            model.messages.push(format!("assert at t = {t}: {message}"));
                            if !warning {
                                model.assert_failed = true;
                                return (
                                    reinit,
                                    Some(EventAction::Terminate {
                                        message: format!("assertion failed at t = {t}: {message}"),
                                    }),
                                );
                            }
                        }
                    }
                    ActionLayout::Terminate { message } => {
                        return (
                            reinit,
                            Some(EventAction::Terminate {
                                message: message.clone(),
                            }),
                        );
                    }
                }
            }
        }
    }
    if reinit {
        sys.set_states(x);
    }
    (reinit, None)
}

/// The equations of one when-branch hold together (they are equations, not statements in
/// order): `b = 2*a; a = u;` gives `b = 2*u`. Assigning and re-evaluating the discrete tape
/// as often as the branch has assignments settles any acyclic dependency among them.
pub(super) fn settle_assignments(sys: &mut System, actions: &[ActionLayout], t: f64) {
    let assigns: Vec<(u32, u32)> = actions
        .iter()
        .filter_map(|a| match a {
            ActionLayout::Assign { slot, output } => Some((*slot, *output)),
            _ => None,
        })
        .collect();
    for _ in 1..assigns.len() {
        let mut changed = false;
        for &(slot, output) in &assigns {
            let value = sys.discrete_outputs[output as usize];
            changed |= sys.values[slot as usize].to_bits() != value.to_bits();
            sys.values[slot as usize] = value;
        }
        if !changed || sys.evaluate_discrete(t, Mode::Event, None).is_err() {
            return;
        }
    }
}

/// The delays' inputs at the left limit of an event.
fn delay_inputs_now(model: &SimModel, t: f64, x: &[f64]) -> Vec<f64> {
    let _ = model.evaluate_at(t, x) && model.evaluate_at(t, x);
    model.sys.borrow().delays.inputs.clone()
}

/// A delay whose input jumped at this event emits the jump one delay time later: that
/// instant becomes a time event.
fn schedule_arrivals(
    model: &mut SimModel,
    t: f64,
    left: &[f64],
    right: &[f64],
    times: &[Option<f64>],
) {
    model.arrivals.retain(|a| *a > t);
    for ((l, r), delay) in left.iter().zip(right).zip(times) {
        let jump = (r - l).abs();
        let scale = l.abs().max(r.abs());
        if let Some(d) = delay.filter(|d| *d > 0.0)
            && jump > 1e-9 * scale
            && jump.is_finite()
        {
            model.arrivals.push(t + d);
        }
    }
    model.arrivals.sort_by(f64::total_cmp);
    model.arrivals.dedup();
}

/// After an event, the times at which relations on `time` will switch: a crossing function
/// `c*time + k` with value `g` now is zero at `t - g/c`.
fn schedule_time_relations(model: &mut SimModel, t: f64) {
    let mut sys = model.sys.borrow_mut();
    let mut g = vec![0.0; sys.n_relations()];
    if sys.crossings(t, &mut g).is_err() {
        return;
    }
    model.scheduled.clear();
    let mut k = 0;
    for (tape, relations) in sys.model.time_relations.iter().enumerate() {
        for (r, orientation) in relations.iter().enumerate() {
            if let Some(o) = orientation {
                let at = t - g[k] / o;
                if at > t + 1e-12 * t.abs().max(1.0) && at.is_finite() {
                    model.scheduled.push((at, tape, r));
                }
            }
            k += 1;
        }
    }
    model.scheduled.sort_by(|a, b| a.0.total_cmp(&b.0));
}
