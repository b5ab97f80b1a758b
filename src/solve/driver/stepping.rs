//! The part of the loop that talks to a diffsol solver (generic over the method): steps,
//! grid rows by interpolation, event instants and restarts. Changes the solver state only
//! at event instants; changes the model only through `event` and `accepted_step`.

use super::*;

pub(super) type Eqn<Mo, M> = ModelEqn<Mo, M>;

impl<Mo: OdeModel> Run<'_, Mo> {
    /// Runs the loop and copies diffsol's statistics, whatever the outcome.
    pub(super) fn drive_counted<'a, M, S>(&mut self, mut solver: S) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        // A panic inside diffsol (e.g. its root finder unwrapping an interpolation) must
        // not end the process: it becomes a failure at the last time reached.
        let result =
            super::super::guard::guarded(|| self.drive(&mut solver)).unwrap_or_else(|message| {
                Err(SolveError::SolverPanicked {
                    t: self.counters.reached.get(),
                    message,
                })
            });
        let s = solver.get_statistics();
        self.stats.steps = s.number_of_steps;
        self.stats.rejected_steps = s.number_of_error_test_failures;
        self.stats.nonlinear_iterations = s.number_of_nonlinear_solver_iterations;
        self.stats.nonlinear_failures = s.number_of_nonlinear_solver_fails;
        self.stats.linear_setups = s.number_of_linear_solver_setups;
        self.stats.end_time = solver.state().t;
        result
    }

    fn drive<'a, M, S>(&mut self, solver: &mut S) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        while !self.done {
            let t = solver.state().t;
            // a time event due now (two switchings at one instant, or one at the stop
            // time, which is processed like any other): no step in between
            if self.next_te.is_some_and(|te| te <= t + self.grid.tol) {
                let x = solver.state().y.clone_as_vec();
                self.event(solver, t, x, EventCause::Time)?;
                continue;
            }
            if t >= self.opts.stop - self.grid.tol {
                self.emit_grid(solver, self.opts.stop, false)?;
                return self.terminal(t, solver.state().y.clone_as_vec());
            }
            self.between_steps(t)?;
            let target = self.next_target(t);
            if self.target != Some(target) {
                let set = solver.set_stop_time(target);
                set.map_err(|e| self.step_error(solver, e))?;
                self.target = Some(target);
            }
            let reason = solver.step();
            let reason = reason.map_err(|e| self.step_error(solver, e))?;
            self.after_step(solver)?;
            if self.crossing_in_step(solver)? {
                continue;
            }
            match reason {
                OdeSolverStopReason::TstopReached => self.at_stop_time(solver)?,
                // diffsol is given no root function: crossings are found above
                _ => {
                    self.record_step(solver.state().t - self.t_prev);
                    self.accepted(solver, false)?
                }
            }
        }
        Ok(())
    }

    /// A step the error control chose, for [`Stats::h_min`] and [`Stats::h_max`].
    fn record_step(&mut self, h: f64) {
        let s = &mut *self.stats;
        if h > 0.0 {
            s.h_min = if s.h_min > 0.0 { s.h_min.min(h) } else { h };
            s.h_max = s.h_max.max(h);
        }
    }

    /// The next time the solver must land on exactly: a time event, stop, or the max step.
    /// A max-step waypoint that rounding puts within the grid tolerance of the time event
    /// or the stop after it is that instant: steps of 1 ms summed to 1.99999999999989
    /// would otherwise take the event at 2 s there, and `when sample(0, 1) then t_i =
    /// time` would store the rounding (a Digital clock's edges drifted so, run after run).
    pub(super) fn next_target(&self, t: f64) -> f64 {
        let mut target = self.opts.stop;
        if let Some(te) = self.next_te {
            target = target.min(te);
        }
        if let Some(h) = self.h_max
            && t + h < target - self.grid.tol
        {
            target = t + h;
        }
        target
    }

    /// Every accepted state must be finite; a NaN seen in a rejected trial is forgotten.
    fn after_step<'a, M, S>(&mut self, solver: &S) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        let rec = self.counters.non_finite.borrow_mut().take();
        let state = solver.state();
        let x = state.y.clone_as_vec();
        if let Err(e) = check_state(state.t, &x) {
            return Err(match rec {
                Some(r) => SolveError::NonFinite {
                    t: r.t,
                    index: r.index,
                    x: r.x,
                    in_rhs: true,
                },
                None => e,
            });
        }
        Ok(())
    }

    fn step_error<'a, M, S>(&self, solver: &S, e: DiffsolError) -> SolveError
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        if let Some(r) = self.counters.non_finite.borrow_mut().take() {
            return SolveError::NonFinite {
                t: r.t,
                index: r.index,
                x: r.x,
                in_rhs: true,
            };
        }
        if let DiffsolError::OdeSolverError(OdeSolverError::TooManyTimesteps { time, num_steps }) =
            e
        {
            return SolveError::TooManySteps {
                t: time,
                steps: num_steps,
            };
        }
        let state = solver.state();
        let (t, h, x) = (state.t, state.h, state.y.clone_as_vec());
        SolveError::StepFailed {
            t,
            h,
            message: e.to_string(),
            x,
        }
    }

    /// Writes the grid rows up to `limit` (before it if `exclusive`), by interpolation.
    fn emit_grid<'a, M, S>(
        &mut self,
        solver: &S,
        limit: f64,
        exclusive: bool,
    ) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        let tol = self.grid.tol;
        while let Some(g) = self.grid.peek() {
            if (exclusive && g >= limit - tol) || (!exclusive && g > limit + tol) {
                break;
            }
            // interpolate is strict about the step end: clamp a grid time rounded past it
            let x = self.interpolate(solver, g.min(solver.state().t))?;
            self.row(g, &x)?;
            self.grid.advance();
        }
        Ok(())
    }

    pub(super) fn interpolate<'a, M, S>(&self, solver: &S, t: f64) -> Result<Vec<f64>, SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        match solver.interpolate(t) {
            Ok(x) => Ok(x.clone_as_vec()),
            Err(e) => Err(self.step_error(solver, e)),
        }
    }

    /// After an accepted step: rows, the model's step hook, the new root reference.
    fn accepted<'a, M, S>(&mut self, solver: &S, event_here: bool) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        let t = solver.state().t;
        self.emit_grid(solver, t, event_here)?;
        let x = solver.state().y.clone_as_vec();
        self.model.borrow_mut().accepted_step(t, &x);
        self.g_prev = match self.g_end.take() {
            Some((te, g)) if te == t => g,
            _ => self.roots(t, &x),
        };
        self.t_prev = t;
        Ok(())
    }

    /// diffsol landed on the stop time: a time event, `stop`, or a max-step waypoint.
    fn at_stop_time<'a, M, S>(&mut self, solver: &mut S) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        self.target = None;
        let t = solver.state().t;
        let tol = self.grid.tol;
        let is_event = self.next_te.is_some_and(|te| te <= t + tol);
        self.accepted(solver, is_event)?;
        if is_event {
            let x = solver.state().y.clone_as_vec();
            self.event(solver, t, x, EventCause::Time)?;
        }
        Ok(())
    }

    /// Whether a root changed in the step just taken; if so, the event at the first change
    /// is handled (the solver rewound there) and the step's end is not accepted.
    fn crossing_in_step<'a, M, S>(&mut self, solver: &mut S) -> Result<bool, SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        if self.g_prev.is_empty() {
            return Ok(false);
        }
        let t1 = solver.state().t;
        let x1 = solver.state().y.clone_as_vec();
        let g1 = self.roots(t1, &x1);
        let changing = self.changed_roots(&g1);
        if changing.is_empty() {
            self.g_end = Some((t1, g1));
            return Ok(false);
        }
        let tr = self.bracket_crossing(solver, self.t_prev, t1, g1, changing)?;
        self.root_found(solver, tr)?;
        Ok(true)
    }

    /// A root changed at `tr` inside the last step: rows up to it, the solver rewound to it,
    /// the event there.
    fn root_found<'a, M, S>(&mut self, solver: &mut S, tr: f64) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        let (tr, x, fired) = self.locate_crossing(solver, tr)?;
        self.emit_grid(solver, tr, true)?;
        if let Err(e) = solver.state_mut_back(tr) {
            return Err(self.step_error(solver, e));
        }
        self.model.borrow_mut().accepted_step(tr, &x);
        self.event(solver, tr, x, EventCause::State { roots: fired })
    }

    /// The event instant at or just after `tr` where every crossed root is strictly past
    /// zero, the state there, and the roots that changed sign since the last accepted point.
    /// The search may land exactly on g = 0; the model would then see its relation unchanged,
    /// and the next crossing (a sign change starting from exactly 0) would look like a
    /// departure from zero.
    fn locate_crossing<'a, M, S>(
        &self,
        solver: &S,
        tr: f64,
    ) -> Result<(f64, Vec<f64>, Vec<usize>), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        let t_end = solver.state().t;
        let mut dt = self.grid.tol;
        let mut t = tr;
        loop {
            let x = self.interpolate(solver, t)?;
            let g = self.roots(t, &x);
            let fired = self.fired(&g);
            if !fired.iter().any(|&i| g[i] == 0.0) || t >= t_end {
                return Ok((t, x, fired));
            }
            t = (tr + dt).min(t_end);
            dt *= 2.0;
        }
    }

    /// An event instant: left-limit row, the model's event, right-limit row, restart.
    fn event<'a, M, S>(
        &mut self,
        solver: &mut S,
        t: f64,
        mut x: Vec<f64>,
        cause: EventCause,
    ) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        if self.event_rows(t, &mut x, cause)? {
            self.restart(solver, t, &x)?;
        }
        Ok(())
    }

    /// Puts the solver at `(t, x)` with a consistent derivative and a fresh first step
    /// (BDF drops to order 1 by itself on a mutated state).
    fn restart<'a, M, S>(&mut self, solver: &mut S, t: f64, x: &[f64]) -> Result<(), SolveError>
    where
        M: Matrix<T = f64>,
        S: OdeSolverMethod<'a, Eqn<Mo, M>>,
        Eqn<Mo, M>: 'a,
    {
        let dx = self.check_rhs(t, x)?;
        self.stats.restarts += 1;
        self.g_prev = self.roots(t, x);
        self.t_prev = t;
        self.g_end = None;
        let problem = solver.problem();
        let order = if self.opts.method == Method::Bdf {
            1
        } else {
            solver.order()
        };
        let mut state = solver.state_mut();
        state
            .y
            .for_each_batch_host([], |y, [], _| y.copy_from_slice(x));
        state
            .dy
            .for_each_batch_host([], |d, [], _| d.copy_from_slice(&dx));
        *state.t = t;
        state.set_step_size(1.0, &problem.atol, problem.rtol, &problem.eqn, order);
        if let Some(h) = self.h_max {
            *state.h = state.h.min(h);
        }
        self.target = None;
        Ok(())
    }
}
