//! The adapter that shows an [`OdeModel`] to diffsol as `OdeEquations`: reads the model
//! through a shared `RefCell` (the driver borrows it mutably only between solver calls),
//! counts evaluations and records the first non-finite right-hand side value it sees.
//! It changes nothing in the model, and never evaluates it at a non-finite state.
//!
//! The Jacobian comes from the model's exact JVP, coloured with the model's own sparsity
//! pattern: diffsol's default pattern detection pushes NaN through the JVP, which gives a
//! wrong pattern on models that branch on the state.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use diffsol::matrix::sparsity::MatrixSparsity;
use diffsol::op::OpStatistics;
use diffsol::{
    ConstantOp, JacobianColoring, Matrix, NonLinearOp, NonLinearOpJacobian, OdeEquations,
    OdeEquationsRef, Op, ParameterisedOp, UnitCallable, Vector,
};

use super::OdeModel;

/// A non-finite value that came out of the model's right-hand side.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct NonFiniteRecord {
    pub t: f64,
    pub index: usize,
    pub x: Vec<f64>,
}

/// Evaluation counts and the non-finite record, shared by the ops and the driver.
#[derive(Default)]
pub(crate) struct Counters {
    pub rhs: Cell<usize>,
    pub jvp: Cell<usize>,
    pub jac: Cell<usize>,
    pub roots: Cell<usize>,
    /// The last time the driver reached (for a failure that leaves no other trace).
    pub reached: Cell<f64>,
    /// Cleared after every accepted step: a NaN in a rejected Newton trial is harmless.
    pub non_finite: RefCell<Option<NonFiniteRecord>>,
}

impl Counters {
    fn bump(c: &Cell<usize>) {
        c.set(c.get() + 1);
    }

    /// Records the first non-finite entry of `dx`, if any, since the last clear.
    pub fn check_finite(&self, t: f64, x: &[f64], dx: &[f64]) -> bool {
        let Some(index) = dx.iter().position(|v| !v.is_finite()) else {
            return true;
        };
        let mut slot = self.non_finite.borrow_mut();
        if slot.is_none() {
            *slot = Some(NonFiniteRecord {
                t,
                index,
                x: x.to_vec(),
            });
        }
        false
    }
}

/// The model as diffsol equations, over matrix type `M` (dense nalgebra or sparse faer).
pub(crate) struct ModelEqn<Mo: OdeModel, M: Matrix<T = f64>> {
    pub model: Rc<RefCell<Mo>>,
    pub counters: Rc<Counters>,
    n: usize,
    n_roots: usize,
    /// The state the solver starts from (after the initial event).
    x0: Vec<f64>,
    sparsity: M::Sparsity,
    coloring: JacobianColoring<M>,
    p: M::V,
    ctx: M::C,
}

impl<Mo: OdeModel, M: Matrix<T = f64>> ModelEqn<Mo, M> {
    /// `pattern` must be sorted, deduplicated and in range (the driver checks it).
    pub fn new(
        model: Rc<RefCell<Mo>>,
        counters: Rc<Counters>,
        x0: Vec<f64>,
        pattern: &[(usize, usize)],
    ) -> Result<Self, String> {
        let (n, n_roots) = {
            let m = model.borrow();
            (m.n_states(), m.n_roots())
        };
        let ctx = M::C::default();
        let sparsity = M::Sparsity::try_from_indices(n, n, pattern.to_vec())
            .map_err(|e| format!("invalid Jacobian sparsity pattern: {e}"))?;
        let coloring = JacobianColoring::new(&sparsity, pattern, ctx.clone());
        let p = M::V::zeros(0, ctx.clone());
        Ok(Self {
            model,
            counters,
            n,
            n_roots,
            x0,
            sparsity,
            coloring,
            p,
            ctx,
        })
    }
}

/// The right-hand side op, borrowed from the equations for one solver call.
pub(crate) struct RhsOp<'a, Mo: OdeModel, M: Matrix<T = f64>> {
    eqn: &'a ModelEqn<Mo, M>,
}

/// The zero-crossing functions.
pub(crate) struct RootOp<'a, Mo: OdeModel, M: Matrix<T = f64>> {
    eqn: &'a ModelEqn<Mo, M>,
}

/// The initial state: whatever the driver put in `x0`.
pub(crate) struct InitOp<'a, Mo: OdeModel, M: Matrix<T = f64>> {
    eqn: &'a ModelEqn<Mo, M>,
}

macro_rules! impl_op {
    ($name:ident, $nout:expr) => {
        impl<Mo: OdeModel, M: Matrix<T = f64>> Op for $name<'_, Mo, M> {
            type T = f64;
            type V = M::V;
            type M = M;
            type C = M::C;
            fn context(&self) -> &M::C {
                &self.eqn.ctx
            }
            fn nstates(&self) -> usize {
                self.eqn.n
            }
            #[allow(clippy::redundant_closure_call)]
            fn nout(&self) -> usize {
                ($nout)(self.eqn)
            }
            fn nparams(&self) -> usize {
                0
            }
            fn statistics(&self) -> OpStatistics {
                let c = &self.eqn.counters;
                OpStatistics {
                    number_of_calls: c.rhs.get(),
                    number_of_jac_muls: c.jvp.get(),
                    number_of_matrix_evals: c.jac.get(),
                    number_of_jac_adj_muls: 0,
                }
            }
        }
    };
}

impl_op!(RhsOp, |e: &ModelEqn<Mo, M>| e.n);
impl_op!(RootOp, |e: &ModelEqn<Mo, M>| e.n_roots);
impl_op!(InitOp, |e: &ModelEqn<Mo, M>| e.n);

impl<Mo: OdeModel, M: Matrix<T = f64>> NonLinearOp for RhsOp<'_, Mo, M> {
    fn call_inplace(&self, x: &M::V, t: f64, y: &mut M::V) {
        let c = &self.eqn.counters;
        Counters::bump(&c.rhs);
        let model = self.eqn.model.borrow();
        y.for_each_batch_host([x], |dx, [x], _| {
            // A trial state with a NaN or an infinity (from a Newton update of the
            // integrator) is not the model's to evaluate: its NaN fails the trial, the
            // integrator shrinks its step, and no block is blamed for it.
            if x.iter().all(|v| v.is_finite()) {
                model.rhs(t, x, dx);
            } else {
                dx.fill(f64::NAN);
            }
            c.check_finite(t, x, dx);
        });
    }
}

impl<Mo: OdeModel, M: Matrix<T = f64>> NonLinearOpJacobian for RhsOp<'_, Mo, M> {
    fn jac_mul_inplace(&self, x: &M::V, t: f64, v: &M::V, y: &mut M::V) {
        Counters::bump(&self.eqn.counters.jvp);
        let model = self.eqn.model.borrow();
        y.for_each_batch_host([x, v], |jv, [x, v], _| {
            if x.iter().all(|v| v.is_finite()) {
                model.jvp(t, x, v, jv);
            } else {
                jv.fill(f64::NAN);
            }
        });
    }
    fn jacobian_inplace(&self, x: &M::V, t: f64, y: &mut M) {
        Counters::bump(&self.eqn.counters.jac);
        self.eqn.coloring.jacobian_inplace(self, x, t, y);
    }
    fn jacobian_sparsity(&self) -> Option<M::Sparsity> {
        Some(self.eqn.sparsity.clone())
    }
}

impl<Mo: OdeModel, M: Matrix<T = f64>> NonLinearOp for RootOp<'_, Mo, M> {
    fn call_inplace(&self, x: &M::V, t: f64, y: &mut M::V) {
        Counters::bump(&self.eqn.counters.roots);
        let model = self.eqn.model.borrow();
        y.for_each_batch_host([x], |g, [x], _| model.roots(t, x, g));
    }
}

impl<Mo: OdeModel, M: Matrix<T = f64>> ConstantOp for InitOp<'_, Mo, M> {
    fn call_inplace(&self, _t: f64, y: &mut M::V) {
        y.for_each_batch_host([], |y, [], _| y.copy_from_slice(&self.eqn.x0));
    }
}

impl<Mo: OdeModel, M: Matrix<T = f64>> Op for ModelEqn<Mo, M> {
    type T = f64;
    type V = M::V;
    type M = M;
    type C = M::C;
    fn context(&self) -> &M::C {
        &self.ctx
    }
    fn nstates(&self) -> usize {
        self.n
    }
    fn nout(&self) -> usize {
        self.n
    }
    fn nparams(&self) -> usize {
        0
    }
}

impl<'a, Mo: OdeModel, M: Matrix<T = f64>> OdeEquationsRef<'a> for ModelEqn<Mo, M> {
    type Rhs = RhsOp<'a, Mo, M>;
    type Init = InitOp<'a, Mo, M>;
    type Root = RootOp<'a, Mo, M>;
    type Mass = ParameterisedOp<'a, UnitCallable<M>>;
    type Out = ParameterisedOp<'a, UnitCallable<M>>;
    type Reset = ParameterisedOp<'a, UnitCallable<M>>;
}

impl<Mo: OdeModel, M: Matrix<T = f64>> OdeEquations for ModelEqn<Mo, M> {
    fn rhs(&self) -> RhsOp<'_, Mo, M> {
        RhsOp { eqn: self }
    }
    fn init(&self) -> InitOp<'_, Mo, M> {
        InitOp { eqn: self }
    }
    fn mass(&self) -> Option<<Self as OdeEquationsRef<'_>>::Mass> {
        None
    }
    /// No root op for diffsol: the driver locates crossings itself (`driver::crossing`).
    /// diffsol's root finder stops at any function resting at exactly zero inside a step
    /// (a stuck velocity `v = 0`), so a real crossing later in the same step was lost, and
    /// it unwraps an interpolation that the one-step methods can refuse (a panic).
    fn root(&self) -> Option<RootOp<'_, Mo, M>> {
        None
    }
    fn out(&self) -> Option<<Self as OdeEquationsRef<'_>>::Out> {
        None
    }
    fn reset(&self) -> Option<<Self as OdeEquationsRef<'_>>::Reset> {
        None
    }
    fn set_params(&mut self, _p: &M::V) {}
    fn get_params(&self, p: &mut M::V) {
        p.copy_from(&self.p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solve::{EventAction, EventCause};
    use diffsol::{DenseMatrix, FaerSparseMat, NalgebraMat};

    /// xi' = -xi + max(x(i-1), 0): its JVP branches on x, so NaN probing at x = 0 would find
    /// only the diagonal.
    struct Kinked;

    impl OdeModel for Kinked {
        fn n_states(&self) -> usize {
            3
        }
        fn n_roots(&self) -> usize {
            0
        }
        fn initial_state(&self, _t: f64, x: &mut [f64]) {
            x.fill(0.0);
        }
        fn rhs(&self, _t: f64, x: &[f64], dx: &mut [f64]) {
            dx[0] = -x[0];
            for i in 1..3 {
                dx[i] = -x[i] + x[i - 1].max(0.0);
            }
        }
        fn jvp(&self, _t: f64, x: &[f64], v: &[f64], jv: &mut [f64]) {
            jv[0] = -v[0];
            for i in 1..3 {
                jv[i] = -v[i] + if x[i - 1] > 0.0 { v[i - 1] } else { 0.0 };
            }
        }
        fn jacobian_sparsity(&self) -> Vec<(usize, usize)> {
            vec![(0, 0), (1, 0), (1, 1), (2, 1), (2, 2)]
        }
        fn roots(&self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
        fn next_time_event(&self, _after: f64) -> Option<f64> {
            None
        }
        fn event(&mut self, _t: f64, _x: &mut [f64], _c: EventCause) -> EventAction {
            EventAction::Continue
        }
        fn n_outputs(&self) -> usize {
            0
        }
        fn outputs(&self, _t: f64, _x: &[f64], _out: &mut [f64]) {}
    }

    fn eqn<M: Matrix<T = f64>>() -> ModelEqn<Kinked, M> {
        let model = Rc::new(RefCell::new(Kinked));
        let pattern = Kinked.jacobian_sparsity();
        ModelEqn::new(model, Rc::default(), vec![0.0; 3], &pattern).unwrap()
    }

    fn jacobian<M: Matrix<T = f64>>(eqn: &ModelEqn<Kinked, M>) -> M {
        let ctx = M::C::default();
        let x = M::V::from_vec(vec![1.0; 3], ctx.clone());
        let mut j = M::new_from_sparsity(3, 3, eqn.rhs().jacobian_sparsity(), ctx);
        eqn.rhs().jacobian_inplace(&x, 0.0, &mut j);
        j
    }

    #[test]
    fn dense_jacobian_uses_the_model_pattern() {
        let e = eqn::<NalgebraMat<f64>>();
        let j = jacobian(&e);
        assert_eq!(j.get_index(1, 0), 1.0);
        assert_eq!(j.get_index(2, 1), 1.0);
        assert_eq!(j.get_index(2, 2), -1.0);
        assert_eq!(j.get_index(0, 2), 0.0);
        assert_eq!(e.counters.jac.get(), 1);
    }

    #[test]
    fn sparse_jacobian_uses_the_model_pattern() {
        let e = eqn::<FaerSparseMat<f64>>();
        let j = jacobian(&e);
        let (indices, values) = j.triplet_iter();
        let mut triplets: Vec<_> = indices.zip(values).map(|((r, c), v)| (r, c, v)).collect();
        triplets.sort_by_key(|a| (a.0, a.1));
        let expected = vec![
            (0, 0, -1.0),
            (1, 0, 1.0),
            (1, 1, -1.0),
            (2, 1, 1.0),
            (2, 2, -1.0),
        ];
        assert_eq!(triplets, expected);
    }

    #[test]
    fn non_finite_rhs_is_recorded_once() {
        let c = Counters::default();
        assert!(c.check_finite(0.1, &[1.0], &[2.0]));
        assert!(!c.check_finite(0.2, &[1.0, 2.0], &[0.0, f64::NAN]));
        assert!(!c.check_finite(0.3, &[1.0], &[f64::INFINITY]));
        let rec = c.non_finite.borrow().clone().unwrap();
        assert_eq!((rec.t, rec.index), (0.2, 1));
    }
}
