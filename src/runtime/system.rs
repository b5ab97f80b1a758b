//! Evaluating the compiled continuous system at a time and state: reads the compiled model,
//! writes the slot values (every unknown, every derivative), the relation states (in event
//! mode) and the delay inputs. Implicit and torn blocks are solved by Newton's method with
//! the exact Jacobian from the tapes' forward-mode tangents (`newton`).

use nalgebra::{DMatrix, DVector};

mod newton;

use super::compile::CompiledModel;
use super::delay::Delays;
use crate::symbolic::{Ctx, Mode, Scratch, Tape};

/// The hysteresis of event relations (see `symbolic::crossing`): 1e-9 relative to their
/// operands plus 1e-12 absolute; far below any tolerance a run uses, far above rounding
/// noise. Not applied at the initialization, where relations are exact.
pub const RELATION_HYSTERESIS: f64 = 1e-9;

/// The Newton step (relative to the tearing variables' scale) below which a step that
/// cannot lower the residual has reached its rounding floor: the block is solved.
const ROUNDING_FLOOR_STEP: f64 = 1e-8;

/// Why an evaluation failed.
#[derive(Clone, Debug, PartialEq)]
pub enum EvalFailure {
    /// Newton did not converge on the block made of these equations.
    Newton {
        segment: usize,
        equations: Vec<usize>,
        residual: f64,
    },
    /// The relations inside an algebraic loop do not settle: solving with one set of
    /// relation values gives a solution where they take other values, and back (spec 8.6).
    RelationsCycle {
        segment: usize,
        equations: Vec<usize>,
    },
    /// The initialization is over-determined and these of its extra equations (indices into
    /// the initial equations) do not hold at the solution of the others: their residuals.
    InconsistentInit {
        equations: Vec<usize>,
        residuals: Vec<f64>,
    },
    /// The tape was given arrays of the wrong size (a compiler bug, reported not panicked).
    Internal(String),
}

/// Mutable evaluation state: slot values, registers, relation states, sample flags.
pub struct System {
    pub model: CompiledModel,
    pub values: Vec<f64>,
    tangents: Vec<f64>,
    probe: Vec<f64>,
    pub(super) scratch: Vec<Scratch>,
    discrete_scratch: Scratch,
    /// Per segment, then the discrete tape last.
    pub relations: Vec<Vec<bool>>,
    /// Per tape (segments, then the discrete tape): is each of its samples active now.
    pub samples: Vec<Vec<bool>>,
    /// Per tape: each relation's relative hysteresis band (0 for relations on time, which
    /// switch at scheduled instants).
    pub(super) bands: Vec<Vec<f64>>,
    pub delays: Delays,
    pub initial: bool,
    pub terminal: bool,
    /// The when-branches (clause, branch) the initialization ran (those on `initial()`):
    /// the initial event does not assign their values again.
    pub fired_at_initialization: Vec<(usize, usize)>,
    pub(super) outputs: Vec<f64>,
    output_tangents: Vec<f64>,
    pub discrete_outputs: Vec<f64>,
    /// Per segment: its delays may read slots later segments assign ([`super::slopes`]).
    rerun_for_delays: Vec<bool>,
    /// Per segment: its tearing slots that hold a Boolean, Integer or enumeration.
    integral_tears: Vec<Vec<u32>>,
    /// The torn blocks' tearing values at the last accepted point ([`System::keep_branch`]).
    branch: Vec<f64>,
}

impl System {
    pub fn new(model: CompiledModel) -> System {
        let n = model.n_vars;
        let tapes: Vec<&Tape> = model
            .segments
            .iter()
            .map(|s| &s.tape)
            .chain([&model.discrete])
            .collect();
        let relations = tapes
            .iter()
            .map(|t| vec![false; t.relations().len()])
            .collect();
        let samples = tapes
            .iter()
            .map(|t| vec![false; t.samples().len()])
            .collect();
        let delays = Delays::new(&tapes);
        let bands = model
            .time_relations
            .iter()
            .map(|r| {
                let band = |o: &Option<f64>| {
                    if o.is_some() {
                        0.0
                    } else {
                        RELATION_HYSTERESIS
                    }
                };
                r.iter().map(band).collect()
            })
            .collect();
        let scratch = model.segments.iter().map(|s| s.tape.scratch()).collect();
        let width = model
            .segments
            .iter()
            .map(|s| s.tape.outputs())
            .max()
            .unwrap_or(0);
        let mut values = vec![0.0; 3 * n];
        for &(slot, x) in &model.parameters {
            values[slot as usize] = x;
            values[2 * n + slot as usize] = x;
        }
        System {
            rerun_for_delays: super::slopes::reads_later_segments(&model.segments),
            integral_tears: integral_tears(&model),
            discrete_scratch: model.discrete.scratch(),
            discrete_outputs: vec![0.0; model.discrete.outputs()],
            model,
            values,
            tangents: vec![0.0; 3 * n],
            probe: vec![0.0; 3 * n],
            scratch,
            relations,
            samples,
            bands,
            delays,
            initial: false,
            terminal: false,
            fired_at_initialization: Vec::new(),
            outputs: vec![0.0; width],
            output_tangents: vec![0.0; width],
            branch: Vec::new(),
        }
    }

    /// Remembers the torn blocks' solution at an accepted point (or after an event): the
    /// branch the run is on. A loop may have several solutions for one state (a Schmitt
    /// trigger by positive feedback has three between its thresholds).
    pub fn keep_branch(&mut self) {
        let values = &self.values;
        let tears = self.model.segments.iter().flat_map(|s| &s.tear_slots);
        self.branch = tears.map(|&slot| values[slot as usize]).collect();
    }

    /// Starts the torn blocks' Newton from the branch kept at the last accepted point, so
    /// that an evaluation between two accepted points (locating an event) continues that
    /// branch, whatever point was evaluated last: started from a trial point past the end
    /// of the branch, Newton would find the other branch at once, and the event would be
    /// located where the branch was left, not where it ends.
    pub fn restore_branch(&mut self) {
        let tears = self.model.segments.iter().flat_map(|s| &s.tear_slots);
        for (&slot, &x) in tears.zip(&self.branch) {
            self.values[slot as usize] = x;
        }
    }

    pub fn n(&self) -> usize {
        self.model.n_vars
    }

    /// Writes the state vector into the value slots.
    pub fn set_states(&mut self, x: &[f64]) {
        for (i, &v) in self.model.states.iter().enumerate() {
            self.values[v as usize] = x[i];
        }
    }

    /// The derivatives of the states, after [`System::evaluate`].
    pub fn derivatives(&self, dx: &mut [f64]) {
        let n = self.n();
        for (i, &v) in self.model.states.iter().enumerate() {
            dx[i] = self.values[n + v as usize];
        }
    }

    /// Evaluates every segment at time `t` (states already in their slots).
    pub fn evaluate(&mut self, t: f64, mode: Mode) -> Result<(), EvalFailure> {
        for i in 0..self.model.segments.len() {
            if self.model.segments[i].tear_slots.is_empty() {
                self.run_segment(i, t, mode, None)?;
            } else {
                self.newton(i, t, mode)?;
            }
        }
        Ok(())
    }

    /// Evaluates segment `i` once; with `crossings`, also writes its zero-crossing values.
    pub(super) fn run_segment(
        &mut self,
        i: usize,
        t: f64,
        mode: Mode,
        crossings: Option<&mut [f64]>,
    ) -> Result<(), EvalFailure> {
        // The hysteresis bands hold between events, not at the initialization.
        let banded = !self.initial;
        self.run_segment_banded(i, t, mode, crossings, banded)
    }

    /// [`System::run_segment`] with the relations' hysteresis bands if `banded`.
    pub(super) fn run_segment_banded(
        &mut self,
        i: usize,
        t: f64,
        mode: Mode,
        crossings: Option<&mut [f64]>,
        banded: bool,
    ) -> Result<(), EvalFailure> {
        let System {
            model,
            values,
            scratch,
            relations,
            samples,
            bands,
            delays,
            outputs,
            ..
        } = self;
        let tape = &model.segments[i].tape;
        let mut delay =
            |k: u32, input: f64, delay_time: f64| delays.value(i, k, input, t, delay_time);
        let mut call = |f: u32, a: &[f64]| model.functions.call(f, a);
        let mut ctx = Ctx::new(
            t,
            mode,
            &mut relations[i],
            &samples[i],
            &mut delay,
            &mut call,
        )
        .with_phase(self.initial, self.terminal)
        .with_bands(if banded { &bands[i] } else { &[] });
        let result = match crossings {
            Some(g) => tape.eval_crossings(&mut scratch[i], values, outputs, g, &mut ctx),
            None => tape.eval(&mut scratch[i], values, outputs, &mut ctx),
        };
        result.map_err(|e| EvalFailure::Internal(e.to_string()))
    }

    /// Forward-mode tangents of segment `i` with the tangents currently in `self.tangents`
    /// (or `self.probe` when `probe`), writing output tangents. `along_time`: the tangent
    /// is the time derivative (time has tangent 1, a delay the slope of its history).
    fn tangent_segment(
        &mut self,
        i: usize,
        t: f64,
        probe: bool,
        along_time: bool,
    ) -> Result<(), EvalFailure> {
        let System {
            model,
            values,
            tangents,
            probe: p,
            scratch,
            relations,
            samples,
            bands,
            delays,
            outputs,
            output_tangents,
            ..
        } = self;
        let tape = &model.segments[i].tape;
        let delays = std::cell::RefCell::new(delays);
        let mut delay = |k: u32, input: f64, delay_time: f64| {
            delays.borrow_mut().value(i, k, input, t, delay_time)
        };
        let mut slope = |k: u32, d_input: f64, delay_time: f64, d_delay_time: f64| {
            let slope = delays.borrow_mut().slope(i, k, d_input, t, delay_time);
            slope * (1.0 - d_delay_time)
        };
        let mut call = |f: u32, a: &[f64]| model.functions.call(f, a);
        let mut ctx = Ctx::new(
            t,
            Mode::Continuous,
            &mut relations[i],
            &samples[i],
            &mut delay,
            &mut call,
        )
        .with_phase(self.initial, self.terminal)
        .with_bands(if self.initial { &[] } else { &bands[i] })
        .with_delay_slope(if along_time { Some(&mut slope) } else { None });
        let tangents = if probe { p } else { tangents };
        tape.eval_tangent(
            &mut scratch[i],
            values,
            tangents,
            outputs,
            output_tangents,
            &mut ctx,
        )
        .map_err(|e| EvalFailure::Internal(e.to_string()))
    }

    /// The Jacobian of segment `i`'s residuals with respect to its tearing variables.
    fn block_jacobian(&mut self, i: usize, t: f64) -> Result<DMatrix<f64>, EvalFailure> {
        let k = self.model.segments[i].tear_slots.len();
        let mut j = DMatrix::zeros(k, k);
        for col in 0..k {
            let slot = self.model.segments[i].tear_slots[col] as usize;
            self.probe[slot] = 1.0;
            let result = self.tangent_segment(i, t, true, false);
            // `probe` stays all zero between passes: clear only what this pass wrote (the
            // seed and the segment's assigned slots), not all 3n slots, in the hot path.
            self.probe[slot] = 0.0;
            for step in &self.model.segments[i].steps {
                if let crate::symbolic::Step::Assign { slot, .. } = step {
                    self.probe[*slot as usize] = 0.0;
                }
            }
            result?;
            for row in 0..k {
                j[(row, col)] = self.output_tangents[row];
            }
        }
        Ok(j)
    }

    /// Evaluates the discrete tape (when-conditions, assigned values, asserts).
    pub fn evaluate_discrete(
        &mut self,
        t: f64,
        mode: Mode,
        crossings: Option<&mut [f64]>,
    ) -> Result<(), EvalFailure> {
        let last = self.model.segments.len();
        let System {
            model,
            values,
            discrete_scratch,
            relations,
            samples,
            bands,
            delays,
            discrete_outputs,
            ..
        } = self;
        let mut delay =
            |k: u32, input: f64, delay_time: f64| delays.value(last, k, input, t, delay_time);
        let mut call = |f: u32, a: &[f64]| model.functions.call(f, a);
        let mut ctx = Ctx::new(
            t,
            mode,
            &mut relations[last],
            &samples[last],
            &mut delay,
            &mut call,
        )
        .with_phase(self.initial, self.terminal)
        .with_bands(if self.initial { &[] } else { &bands[last] });
        let result = match crossings {
            Some(g) => model.discrete.eval_crossings(
                discrete_scratch,
                values,
                discrete_outputs,
                g,
                &mut ctx,
            ),
            None => model
                .discrete
                .eval(discrete_scratch, values, discrete_outputs, &mut ctx),
        };
        result.map_err(|e| EvalFailure::Internal(e.to_string()))
    }

    /// Zero-crossing functions of every tape, concatenated (segments, then discrete), at the
    /// values last evaluated.
    pub fn crossings(&mut self, t: f64, g: &mut [f64]) -> Result<(), EvalFailure> {
        let mut offset = 0;
        for i in 0..self.model.segments.len() {
            let m = self.relations[i].len();
            self.run_segment(i, t, Mode::Continuous, Some(&mut g[offset..offset + m]))?;
            offset += m;
        }
        let m = self.relations[self.model.segments.len()].len();
        self.evaluate_discrete(t, Mode::Continuous, Some(&mut g[offset..offset + m]))
    }

    /// `(d der(x)/dx) v` at the values last evaluated.
    pub fn jvp(&mut self, t: f64, v: &[f64], jv: &mut [f64]) -> Result<(), EvalFailure> {
        let n = self.n();
        self.seed_states(v);
        self.propagate_tangents(t, false)?;
        for (i, &s) in self.model.states.iter().enumerate() {
            jv[i] = self.tangents[n + s as usize];
        }
        Ok(())
    }

    /// The time derivatives of the delays' inputs at the values last evaluated (the states'
    /// seed is their derivative), left in `delays` for the next record.
    pub fn delay_input_slopes(&mut self, t: f64) -> Result<(), EvalFailure> {
        let n = self.n();
        let dx: Vec<f64> = (self.model.states.iter())
            .map(|&s| self.values[n + s as usize])
            .collect();
        self.seed_states(&dx);
        self.propagate_tangents(t, true)?;
        // Every tangent is final now (a delay's output slope comes from its history, not
        // from its input); a delay that read its input before a later segment computed it
        // reads it once more.
        for i in 0..self.model.segments.len() {
            if self.rerun_for_delays[i] {
                self.tangent_segment(i, t, false, true)?;
            }
        }
        self.delays.slopes_taken_at(t);
        Ok(())
    }

    /// Records the delays' inputs at the values last evaluated at `t`, with their slopes
    /// (without them, by the monotone estimate, if the slopes cannot be computed).
    pub fn record_delays(&mut self, t: f64) {
        if self.delays.is_empty() {
            return;
        }
        // One evaluation left every value final; a delay whose input a later segment
        // computes reads it once more (within a tape, `Op::DelayInput` already did).
        for i in 0..self.model.segments.len() {
            if self.rerun_for_delays[i] && self.run_segment(i, t, Mode::Continuous, None).is_err() {
                break;
            }
        }
        let _ = self.delay_input_slopes(t);
        self.delays.record(t);
    }

    fn seed_states(&mut self, v: &[f64]) {
        self.tangents.iter_mut().for_each(|x| *x = 0.0);
        for (i, &s) in self.model.states.iter().enumerate() {
            self.tangents[s as usize] = v[i];
        }
    }

    /// Tangents of every segment from the seeded ones, through the torn blocks by the
    /// implicit function theorem: r(z, y) = 0 => dz = -J_z^{-1} (dr/dy dy).
    fn propagate_tangents(&mut self, t: f64, along_time: bool) -> Result<(), EvalFailure> {
        for i in 0..self.model.segments.len() {
            let tear = self.model.segments[i].tear_slots.clone();
            if tear.is_empty() {
                self.tangent_segment(i, t, false, along_time)?;
                continue;
            }
            tear.iter().for_each(|s| self.tangents[*s as usize] = 0.0);
            self.tangent_segment(i, t, false, along_time)?;
            let rhs = DVector::from_column_slice(&self.output_tangents[..tear.len()]);
            let j = self.block_jacobian(i, t)?;
            // A singular loop (two stuck friction elements) moves along its least-norm
            // solution, as its Newton step does.
            let dz = newton::newton_step(j, &rhs)
                .unwrap_or_else(|| DVector::from_element(tear.len(), f64::NAN));
            for (c, s) in tear.iter().enumerate() {
                self.tangents[*s as usize] = -dz[c];
            }
            self.tangent_segment(i, t, false, along_time)?;
        }
        Ok(())
    }

    pub fn n_relations(&self) -> usize {
        self.relations.iter().map(Vec::len).sum()
    }
}

impl System {
    /// The residuals of the initial equations at the values last evaluated.
    pub fn initial_residuals(&mut self, t: f64, out: &mut [f64]) -> Result<(), EvalFailure> {
        let System { model, values, .. } = self;
        run_at_initialization(&model.initial, &model.functions, values, t, out)
    }
}

/// Runs `tape` over `values` as the initialization does: event mode, `initial()` true, no
/// sample active, a delay passing its input through.
pub(super) fn run_at_initialization(
    tape: &Tape,
    functions: &crate::flat::Functions,
    values: &mut [f64],
    t: f64,
    out: &mut [f64],
) -> Result<(), EvalFailure> {
    let mut scratch = tape.scratch();
    let mut relations = vec![false; tape.relations().len()];
    let samples = vec![false; tape.samples().len()];
    let mut delay = |_: u32, input: f64, _: f64| input;
    let mut call = |f: u32, a: &[f64]| functions.call(f, a);
    let mut ctx = Ctx::new(
        t,
        Mode::Event,
        &mut relations,
        &samples,
        &mut delay,
        &mut call,
    )
    .with_phase(true, false);
    tape.eval(&mut scratch, values, out, &mut ctx)
        .map_err(|e| EvalFailure::Internal(e.to_string()))
}

/// Per segment, its tearing slots that hold a Boolean, Integer or enumeration.
fn integral_tears(model: &CompiledModel) -> Vec<Vec<u32>> {
    let segments = model.segments.iter();
    (segments.map(|s| s.tear_slots.iter().copied()))
        .map(|tears| tears.filter(|t| model.typed_discrete.contains(t)).collect())
        .collect()
}
