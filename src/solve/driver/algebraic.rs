//! The loop for models without states: no solver, only time. Reads the options and the
//! model; visits, in time order, every grid point, time event and max-step waypoint, and
//! changes the model only through `event` and `accepted_step`, as the diffsol loop does.
//!
//! Zero-crossing functions are evaluated at the visited times only: a sign change between
//! two visits is a state event at the later one (approximate: late by up to one interval).

use super::*;

impl<Mo: OdeModel> Run<'_, Mo> {
    /// From the start (after the initial event) to `stop`, the terminate instant or an error.
    pub(super) fn drive_algebraic(&mut self) -> Result<(), SolveError> {
        let mut t = self.opts.start;
        let tol = self.grid.tol;
        while !self.done {
            // a time event due now (two at one instant, or one at stop): handled first
            if self.next_te.is_some_and(|te| te <= t + tol) {
                self.time_event_here(t)?;
                continue;
            }
            if t >= self.opts.stop - tol {
                return self.terminal(t, Vec::new());
            }
            self.between_steps(t)?;
            let next = self.next_visit(t)?;
            t = self.visit(t, next)?;
        }
        Ok(())
    }

    /// The next time to visit: a grid point, a time event, `stop` or the max step.
    fn next_visit(&self, t: f64) -> Result<f64, SolveError> {
        let grid = self.grid.peek().unwrap_or(self.opts.stop);
        let next = self.next_target(t).min(grid);
        if next > t {
            return Ok(next);
        }
        Err(SolveError::StepFailed {
            t,
            h: next - t,
            message: "time does not advance (the step is below rounding)".into(),
            x: vec![],
        })
    }

    fn time_event_here(&mut self, t: f64) -> Result<(), SolveError> {
        let mut x = Vec::new();
        if self.event_rows(t, &mut x, EventCause::Time)? {
            self.g_prev = self.roots(t, &x);
        }
        Ok(())
    }

    /// One visit from `t0` to `t`: the step budget, rows due at `t`, the step hook. A root
    /// that changed since `t0` is located between the two (the system is evaluated at any
    /// time, there is no state) and its event handled there; returns the time reached.
    fn visit(&mut self, t0: f64, t: f64) -> Result<f64, SolveError> {
        self.stats.steps += 1;
        if self.stats.steps > self.opts.max_steps {
            let steps = self.opts.max_steps;
            return Err(SolveError::TooManySteps { t, steps });
        }
        let g = self.roots(t, &[]);
        let changing = self.changed_roots(&g);
        if !changing.is_empty() {
            let ends = ((t0, self.g_prev.clone()), (t, g));
            let te = crossing::bracket(ends, changing, self.crossing_tol(t), |tm| {
                Ok(self.roots(tm, &[]))
            })?;
            return self.state_event_at(self.past_zero(te, t));
        }
        self.stats.end_time = t;
        let tol = self.grid.tol;
        let time_event = self.next_te.is_some_and(|te| te <= t + tol);
        if !time_event {
            self.grid_rows_at(t, &[])?;
        }
        self.model.borrow_mut().accepted_step(t, &[]);
        self.g_prev = g;
        Ok(t)
    }

    /// The first time from `te` on (at most `t_end`) where no root that fired rests at
    /// exactly zero: there the model sees its relation switched, and the next change of that
    /// root is a sign change, not a departure from zero (which would be a second event).
    fn past_zero(&self, te: f64, t_end: f64) -> f64 {
        let mut dt = self.grid.tol;
        let mut t = te;
        loop {
            let g = self.roots(t, &[]);
            if !self.fired(&g).iter().any(|&i| g[i] == 0.0) || t >= t_end {
                return t;
            }
            t = (te + dt).min(t_end);
            dt *= 2.0;
        }
    }

    /// A state event at `t` (rows up to it already written).
    fn state_event_at(&mut self, t: f64) -> Result<f64, SolveError> {
        self.stats.end_time = t;
        let mut x = Vec::new();
        let g = self.roots(t, &x);
        let fired = self.fired(&g);
        self.model.borrow_mut().accepted_step(t, &x);
        self.g_prev = g;
        if self.event_rows(t, &mut x, EventCause::State { roots: fired })? {
            self.g_prev = self.roots(t, &x);
            if t >= self.opts.stop - self.grid.tol {
                // an event at stop does not stand for the last row
                self.grid_rows_at(t, &x)?;
            }
        }
        Ok(t)
    }

    /// Rows for the grid points at `t` (within the grid's tolerance).
    fn grid_rows_at(&mut self, t: f64, x: &[f64]) -> Result<(), SolveError> {
        while let Some(g) = self.grid.peek() {
            if g > t + self.grid.tol {
                break;
            }
            self.row(g, x)?;
            self.grid.advance();
        }
        Ok(())
    }
}
