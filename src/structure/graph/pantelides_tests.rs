//! Tests of index reduction and state selection: read ASCII incidences over variables and
//! their derivatives, check the differentiated equations, the new variables, the matching
//! and the chosen states, spelled with names (`der(dx)`, `d(e4)`) in the expectations.

use super::super::dummy::select_states;
use super::super::testutil::{Named, assert_valid};
use super::*;

/// Parses the system and the derivative pairs `(x, dx)`: `dx` is der(x).
fn system(text: &str, ders: &[(&str, &str)]) -> (Named, Vec<Option<u32>>) {
    let n = Named::parse(text);
    let mut der = vec![None; n.inc.n_vars];
    for (x, dx) in ders {
        der[n.var(x) as usize] = Some(n.var(dx));
    }
    (n, der)
}

/// Names the new variables `der(..)` and new equations `d(..)`.
fn name_new(n: &mut Named, red: &IndexReduction) {
    for &(d, v) in &red.new_vars {
        assert_eq!(d as usize, n.vars.len());
        let name = format!("der({})", n.var_name(v));
        n.vars.push(name);
    }
    for e in n.eqs.len()..red.inc.n_eqs() {
        let of = red.eq_derivative_of[e].unwrap();
        let name = format!("d({})", n.eq_name(of));
        n.eqs.push(name);
    }
}

fn highest_matched(red: &IndexReduction) {
    assert_valid(&red.inc, &red.matching);
    let differentiated: Vec<u32> = red.eq_derivative_of.iter().flatten().copied().collect();
    for e in 0..red.inc.n_eqs() as u32 {
        let matched = red.matching.eq_to_var[e as usize];
        assert_eq!(matched.is_some(), !differentiated.contains(&e), "e{e}");
        if let Some(v) = matched {
            assert!(
                red.der[v as usize].is_none(),
                "e{e} matched to a known variable"
            );
        }
    }
}

const PENDULUM: &str = "
           x y vx vy lam dx dy dvx dvy
      e0   . .  *  .  .   *  .  .   .
      e1   . .  .  *  .   .  *  .   .
      e2   * .  .  .  *   .  .  *   .
      e3   . *  .  .  *   .  .  .   *
      e4   * *  .  .  .   .  .  .   .
";
const PENDULUM_DER: &[(&str, &str)] = &[("x", "dx"), ("y", "dy"), ("vx", "dvx"), ("vy", "dvy")];

#[test]
fn pendulum_differentiates_the_constraint_twice() {
    // e0: der(x) = vx  e1: der(y) = vy  e2: der(vx) = -lam*x  e3: der(vy) = -lam*y - g
    // e4: x^2 + y^2 = L^2
    let (mut n, mut der) = system(PENDULUM, PENDULUM_DER);
    let red = pantelides(&n.inc, &mut der).unwrap();
    name_new(&mut n, &red);
    assert_eq!(der, red.der);
    assert_eq!(
        n.show_eqs(&(5..red.inc.n_eqs() as u32).collect::<Vec<_>>()),
        "d(e4) d(d(e4)) d(e0) d(e1)"
    );
    let new: Vec<u32> = red.new_vars.iter().map(|&(d, _)| d).collect();
    assert_eq!(n.show_vars(&new), "der(dx) der(dy)");
    assert_eq!(n.show_vars(&red.inc.rows[6]), "der(dx) der(dy) dx dy x y");
    highest_matched(&red);
    assert_eq!(
        n.show_matching(&red.matching),
        "e0- e1- e2-lam e3-dvy e4- d(e4)- d(d(e4))-der(dx) d(e0)-dvx d(e1)-der(dy)"
    );
}

#[test]
fn pendulum_state_selection_follows_priority() {
    let (mut n, mut der) = system(PENDULUM, PENDULUM_DER);
    let red = pantelides(&n.inc, &mut der).unwrap();
    name_new(&mut n, &red);
    let s = select_states(&red, &|_| 0);
    assert_eq!(n.show_vars(&s.states), "y vy");
    assert_eq!(n.show_vars(&s.dummy), "dx dvx der(dx) der(dy)");
    let (x, vx) = (n.var("x"), n.var("vx"));
    let s = select_states(&red, &|v| i32::from(v == x || v == vx));
    assert_eq!(n.show_vars(&s.states), "x vx");
    assert_eq!(n.show_vars(&s.dummy), "dy dvy der(dx) der(dy)");
}

const HOSE: &str = "
           q v p2 x dq dv dx
      e0   . .  *  .  *  .  .
      e1   . .  *  *  .  *  .
      e2   . *  .  .  .  .  *
      e3   * *  .  .  .  .  .
";
const HOSE_DER: &[(&str, &str)] = &[("q", "dq"), ("v", "dv"), ("x", "dx")];

#[test]
fn hose_on_piston_differentiates_the_coupling_once() {
    // e0: der(q) = (p - p2)/L  e1: m*der(v) = A*p2 - k*x  e2: der(x) = v  e3: q = A*v
    let (mut n, mut der) = system(HOSE, HOSE_DER);
    let red = pantelides(&n.inc, &mut der).unwrap();
    name_new(&mut n, &red);
    assert!(red.new_vars.is_empty());
    assert_eq!(red.eq_derivative_of[4], Some(3));
    assert_eq!(n.show_vars(&red.inc.rows[4]), "dq dv q v");
    highest_matched(&red);
    assert_eq!(
        n.show_matching(&red.matching),
        "e0-p2 e1-dv e2-dx e3- d(e3)-dq"
    );
    let (q, v) = (n.var("q"), n.var("v"));
    let keep_q = select_states(&red, &|w| i32::from(w == q));
    assert_eq!(n.show_vars(&keep_q.states), "q x");
    assert_eq!(n.show_vars(&keep_q.dummy), "dv");
    let keep_v = select_states(&red, &|w| i32::from(w == v));
    assert_eq!(n.show_vars(&keep_v.states), "v x");
    assert_eq!(n.show_vars(&keep_v.dummy), "dq");
}

#[test]
fn index_one_system_is_left_alone() {
    let (n, mut der) = system(
        "
               x y dx
          e0   . * *
          e1   * * .
        ",
        &[("x", "dx")],
    );
    let red = pantelides(&n.inc, &mut der).unwrap();
    assert_eq!(red.inc, n.inc);
    assert_eq!(n.show_matching(&red.matching), "e0-dx e1-y");
    let s = select_states(&red, &|_| 0);
    assert_eq!(n.show_vars(&s.states), "x");
    assert!(s.dummy.is_empty());
}

#[test]
fn structurally_singular_system_is_an_error() {
    // e0 and e1 both only determine x (or its derivative); y is never used.
    let (n, mut der) = system(
        "
               x y dx
          e0   * . *
          e1   * . .
          e2   * . .
        ",
        &[("x", "dx")],
    );
    let err = pantelides(&n.inc, &mut der).unwrap_err();
    assert_eq!(err.eq, 1);
    assert_eq!(n.show_eqs(&err.over_determined_eqs), "e0 e1 e2");
}

/// `k` hose/piston systems (4 equations each) chained through their pressures, so the
/// system is one connected index-2 DAE.
fn hose_chain(k: u32) -> (Incidence, Vec<Option<u32>>) {
    // Per system s, variables 7s..7s+7: q v p2 x dq dv dx.
    let mut inc = Incidence::new(7 * k as usize);
    let mut der = vec![None; inc.n_vars];
    for s in 0..k {
        let b = 7 * s;
        let (q, v, p2, x, dq, dv, dx) = (b, b + 1, b + 2, b + 3, b + 4, b + 5, b + 6);
        der[q as usize] = Some(dq);
        der[v as usize] = Some(dv);
        der[x as usize] = Some(dx);
        let upstream = if s == 0 { vec![] } else { vec![p2 - 7] };
        inc.push_row([vec![dq, p2], upstream].concat());
        inc.push_row(vec![dv, p2, x]);
        inc.push_row(vec![dx, v]);
        inc.push_row(vec![q, v]);
    }
    (inc, der)
}

#[test]
fn hose_chain_reduces_every_coupling() {
    let (inc, mut der) = hose_chain(1000);
    let red = pantelides(&inc, &mut der).unwrap();
    assert_eq!(red.inc.n_eqs(), 5000);
    highest_matched(&red);
    let s = select_states(&red, &|_| 0);
    assert_eq!(s.states.len(), 2000);
    assert_eq!(s.dummy.len(), 1000);
}

/// Run with `-- --ignored --nocapture`.
#[test]
#[ignore]
fn timing_pantelides_200k() {
    let (inc, mut der) = hose_chain(50_000);
    let t = std::time::Instant::now();
    let red = pantelides(&inc, &mut der).unwrap();
    let tp = t.elapsed();
    let t = std::time::Instant::now();
    let s = select_states(&red, &|_| 0);
    println!(
        "hose chain, {} eqs: pantelides {tp:?}, select_states {:?} ({} states)",
        inc.n_eqs(),
        t.elapsed(),
        s.states.len()
    );
}

/// Random small DAEs: whenever the merged system is square and regular, the reduced system
/// with the selected states is square (unknowns = all variables but the states), every
/// level chose as many dummies as it had equations, and the result is deterministic.
#[test]
fn random_daes_reduce_to_square_systems() {
    use super::super::testutil::Lcg;
    let mut rng = Lcg(9);
    let mut regular = 0;
    for _ in 0..300 {
        let k = 2 + rng.below(6);
        // Variables 0..k; the first `s` have derivatives k..k+s.
        let s = rng.below(k + 1);
        let mut inc = Incidence::new((k + s) as usize);
        let mut der = vec![None; (k + s) as usize];
        for v in 0..s {
            der[v as usize] = Some(k + v);
        }
        for _ in 0..k {
            let len = 1 + rng.below(3);
            let mut row: Vec<u32> = Vec::new();
            for _ in 0..len {
                let v = rng.below(k + s);
                if !row.contains(&v) {
                    row.push(v);
                }
            }
            inc.push_row(row);
        }
        let Ok(red) = pantelides(&inc, &mut der.clone()) else {
            continue;
        };
        regular += 1;
        highest_matched(&red);
        let sel = select_states(&red, &|v| (v % 3) as i32 - 1);
        let n_new_eqs = red.inc.n_eqs() - inc.n_eqs();
        assert_eq!(sel.dummy.len(), n_new_eqs);
        assert_eq!(red.inc.n_vars - sel.states.len(), red.inc.n_eqs());
        assert_eq!(red, pantelides(&inc, &mut der.clone()).unwrap());
        assert_eq!(sel, select_states(&red, &|v| (v % 3) as i32 - 1));
    }
    assert!(regular > 50, "only {regular} regular systems generated");
}
