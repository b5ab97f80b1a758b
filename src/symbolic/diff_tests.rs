//! Tests of differentiation: exact rules on small cases, deep chains, and derivatives of
//! random smooth expressions against central finite differences. Test builds only.

use proptest::prelude::*;

use super::diff::{DiffError, diff, diff_time, diff_time_with};
use super::expr_graph::ExprGraph;
use super::node::{Fn1, Fn2, Node};
use super::print::to_text;
use super::testgen::{self, NVARS, close, op};
use super::walk::eval_reference;
use crate::flat::VarId;

fn names(v: VarId) -> String {
    ["x", "y", "z", "w"][v.0 as usize % 4].to_string()
}

#[test]
fn partial_derivatives_print_simply() {
    let mut g = ExprGraph::new();
    let (x, y) = (g.var(VarId(0)), g.var(VarId(1)));
    let xy = g.mul(x, y);
    let s = g.fn1(Fn1::Sin, x);
    let e = g.add(xy, s);
    let d = diff(&mut g, e, VarId(0)).unwrap();
    assert_eq!(to_text(&g, d, &names), "y + cos(x)");
    let a = g.fn1(Fn1::Abs, x);
    let d = diff(&mut g, a, VarId(0)).unwrap();
    assert_eq!(to_text(&g, d, &names), "if noEvent(x >= 0) then 1 else -1");
    let m = g.fn2(Fn2::Max, x, y);
    let d = diff(&mut g, m, VarId(1)).unwrap();
    assert_eq!(to_text(&g, d, &names), "if noEvent(x >= y) then 0 else 1");
    let three = g.constant(3.0);
    let p = g.pow(x, three);
    let d = diff(&mut g, p, VarId(0)).unwrap();
    assert_eq!(to_text(&g, d, &names), "3*x^2");
}

#[test]
fn time_derivatives_and_second_derivatives() {
    let mut g = ExprGraph::new();
    let (x, y) = (g.var(VarId(0)), g.var(VarId(1)));
    let t = g.time();
    let xy = g.mul(x, y);
    let e = g.add(xy, t);
    let d = diff_time(&mut g, e).unwrap();
    assert_eq!(to_text(&g, d, &names), "der(x)*y + x*der(y) + 1");
    // der(x) has no time derivative unless the caller names one: der(x) = w, d/dt = der(w).
    assert_eq!(
        diff_time(&mut g, d),
        Err(DiffError::SecondDerivative(VarId(0)))
    );
    let d2 = diff_time_with(&mut g, d, &mut |g, v| {
        (v.0 <= 1).then(|| g.der(VarId(v.0 + 2)))
    });
    let expect = "der(z)*y + der(x)*der(y) + (der(x)*der(y) + x*der(w))";
    assert_eq!(to_text(&g, d2.unwrap(), &names), expect);
}

#[test]
fn delays_and_calls() {
    let mut g = ExprGraph::new();
    let (x, y) = (g.var(VarId(0)), g.var(VarId(1)));
    let (t, one) = (g.time(), g.constant(1.0));
    let half = g.mul(y, t);
    let d = g.intern(Node::Delay(x, half, one));
    let dd = diff(&mut g, d, VarId(0)).unwrap();
    // Only a delay time of zero makes the delay the identity (as the tape's tangent says).
    assert_eq!(
        to_text(&g, dd, &names),
        "if noEvent(y*time == 0) then 1 else 0"
    );
    let fixed = g.intern(Node::Delay(x, one, one));
    let dfixed = diff(&mut g, fixed, VarId(0)).unwrap();
    assert_eq!(g.as_const(dfixed), Some(0.0));
    let dt = diff_time(&mut g, d).unwrap();
    assert_eq!(
        to_text(&g, dt, &names),
        "delay(der(x), y*time, 1)*(1 - (der(y)*time + y))"
    );
    let c = g.intern(Node::Call(2, vec![x]));
    assert_eq!(
        diff(&mut g, c, VarId(0)),
        Err(DiffError::UserFunction("#2".into()))
    );
    let dc = diff(&mut g, c, VarId(1)).unwrap();
    assert_eq!(g.as_const(dc), Some(0.0));
}

#[test]
fn deep_chain_without_recursion() {
    let mut g = ExprGraph::new();
    let (x, y) = (g.var(VarId(0)), g.var(VarId(1)));
    let mut e = x;
    for _ in 0..100_000 {
        let t = g.mul(e, y);
        e = g.add(t, x);
    }
    let d = diff(&mut g, e, VarId(0)).unwrap();
    let xs = [1.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0];
    let v = eval_reference(&g, d, &testgen::leaf(&xs), &testgen::user);
    assert!(close(v, 2.0, 1e-12), "{v}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn derivative_matches_central_difference(
        prog in prop::collection::vec(op(), 1..25),
        xs in prop::array::uniform4(-1.5..1.5f64),
    ) {
        let mut g = ExprGraph::new();
        let e = *testgen::build(&mut g, &prog, true).last().unwrap();
        let at = |g: &ExprGraph, e, xs: [f64; 4]| {
            let all = [xs[0], xs[1], xs[2], xs[3], 0.0, 0.0, 0.0];
            eval_reference(g, e, &testgen::leaf(&all), &testgen::user)
        };
        let f = at(&g, e, xs);
        prop_assume!(f.is_finite() && f.abs() < 1e6);
        for i in 0..NVARS as usize {
            let d = diff(&mut g, e, VarId(i as u32)).unwrap();
            let h = 1e-5;
            let (mut hi, mut lo) = (xs, xs);
            hi[i] += h;
            lo[i] -= h;
            let fd = (at(&g, e, hi) - at(&g, e, lo)) / (2.0 * h);
            let exact = at(&g, d, xs);
            prop_assert!(close(exact, fd, 1e-4 * (1.0 + f.abs())), "d/dx{i}: {exact} vs {fd}");
        }
    }
}
