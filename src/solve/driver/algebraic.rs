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
            if t >= self.opts.stop - tol {
                return Ok(());
            }
            // a time event due now (e.g. two at one instant): handled before moving on
            if self.next_te.is_some_and(|te| te <= t + tol) {
                self.time_event_here(t)?;
                continue;
            }
            self.between_steps(t)?;
            let next = self.next_visit(t)?;
            self.visit(next)?;
            t = next;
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

    /// One visit: the step budget, rows due at `t` (unless an event row stands for them),
    /// the step hook, and a state event for every root that changed sign since the last.
    fn visit(&mut self, t: f64) -> Result<(), SolveError> {
        self.stats.steps += 1;
        if self.stats.steps > self.opts.max_steps {
            let steps = self.opts.max_steps;
            return Err(SolveError::TooManySteps { t, steps });
        }
        self.stats.end_time = t;
        let mut x = Vec::new();
        let g = self.roots(t, &x);
        let fired = self.fired(&g);
        let tol = self.grid.tol;
        let time_event = t < self.opts.stop - tol && self.next_te.is_some_and(|te| te <= t + tol);
        if fired.is_empty() && !time_event {
            self.grid_rows_at(t, &x)?;
        }
        self.model.borrow_mut().accepted_step(t, &x);
        self.g_prev = g;
        if !fired.is_empty() && self.event_rows(t, &mut x, EventCause::State { roots: fired })? {
            self.g_prev = self.roots(t, &x);
            if t >= self.opts.stop - tol {
                // an event at stop does not stand for the last row
                self.grid_rows_at(t, &x)?;
            }
        }
        Ok(())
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
