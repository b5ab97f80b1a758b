//! Tests of tearing: read ASCII blocks where `s` marks an entry the equation can be solved
//! for explicitly and `n` one it cannot, check the torn result against spelled-out
//! expectations and against the TornBlock contract.

use super::super::matching::maximum_matching;
use super::super::testutil::{Lcg, Named};
use super::*;
use std::collections::BTreeSet;

/// The block's incidence (`s`/`n` both present) and its solvable pairs.
fn parse(text: &str) -> (Named, BTreeSet<(u32, u32)>) {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let mut plain = vec![lines.next().unwrap().to_string()];
    let mut solvable = BTreeSet::new();
    for (e, line) in lines.enumerate() {
        let mut cells = line.split_whitespace();
        let mut out = vec![cells.next().unwrap()];
        for (v, cell) in cells.enumerate() {
            if cell == "s" {
                solvable.insert((e as u32, v as u32));
            }
            out.push(if cell == "." { "." } else { "*" });
        }
        plain.push(out.join(" "));
    }
    (Named::parse(&plain.join("\n")), solvable)
}

/// The whole incidence as one block, paired by a maximum matching.
fn whole_block(n: &Named) -> Block {
    let m = maximum_matching(&n.inc);
    let eqs: Vec<u32> = (0..n.inc.n_eqs() as u32).collect();
    let vars = eqs
        .iter()
        .map(|&e| m.eq_to_var[e as usize].unwrap())
        .collect();
    Block { eqs, vars }
}

fn show(n: &Named, t: &TornBlock) -> String {
    let inner: Vec<String> = t
        .inner
        .iter()
        .map(|&(e, v)| format!("{}:{}", n.eq_name(e), n.var_name(v)))
        .collect();
    format!(
        "tear [{}] residual [{}] inner [{}]",
        n.show_vars(&t.tear_vars),
        n.show_eqs(&t.residual_eqs),
        inner.join(" ")
    )
}

/// Checks the TornBlock contract for `block`.
fn check_contract(
    block: &Block,
    inc: &Incidence,
    solvable: &dyn Fn(u32, u32) -> bool,
    t: &TornBlock,
) {
    assert_eq!(t.residual_eqs.len(), t.tear_vars.len());
    let block_vars: BTreeSet<u32> = block.vars.iter().copied().collect();
    let mut known: BTreeSet<u32> = t.tear_vars.iter().copied().collect();
    let mut eqs_seen: BTreeSet<u32> = t.residual_eqs.iter().copied().collect();
    for &(e, v) in &t.inner {
        assert!(solvable(e, v), "e{e} not solvable for v{v}");
        for &w in &inc.rows[e as usize] {
            assert!(
                w == v || !block_vars.contains(&w) || known.contains(&w),
                "e{e} uses v{w} early"
            );
        }
        assert!(known.insert(v), "v{v} assigned twice");
        assert!(eqs_seen.insert(e), "e{e} used twice");
    }
    assert_eq!(known, block_vars);
    assert_eq!(eqs_seen, block.eqs.iter().copied().collect());
}

fn tear_text(text: &str, priority: &dyn Fn(u32) -> i32) -> String {
    let (n, solvable) = parse(text);
    let block = whole_block(&n);
    let solv = |e: u32, v: u32| solvable.contains(&(e, v));
    let t = tear(&block, &n.inc, &solv, priority);
    check_contract(&block, &n.inc, &solv, &t);
    show(&n, &t)
}

#[test]
fn two_orifices_leak_and_junction_tear_the_pressure() {
    // e0: q1 = f(p0 - p)   e1: q2 = g(p - p3)   e2: q3 = c*p   e3: q1 = q2 + q3
    // The orifice laws are not inverted for p; everything follows from p.
    let text = "
              p q1 q2 q3
          e0  n s  .  .
          e1  n .  s  .
          e2  s .  .  s
          e3  . s  s  s
        ";
    assert_eq!(
        tear_text(text, &|_| 0),
        "tear [p] residual [e3] inner [e0:q1 e1:q2 e2:q3]"
    );
}

#[test]
fn fully_coupled_linear_3x3_needs_two_tears() {
    let text = "
              x y z
          e0  s s s
          e1  s s s
          e2  s s s
        ";
    assert_eq!(
        tear_text(text, &|_| 0),
        "tear [x y] residual [e1 e2] inner [e0:z]"
    );
    // Higher priority makes z and y the tear variables instead.
    assert_eq!(
        tear_text(text, &|v| v as i32),
        "tear [y z] residual [e1 e2] inner [e0:x]"
    );
}

#[test]
fn nothing_solvable_tears_everything() {
    let text = "
              x y
          e0  n n
          e1  n n
        ";
    assert_eq!(
        tear_text(text, &|_| 0),
        "tear [x y] residual [e0 e1] inner []"
    );
}

#[test]
fn random_blocks_satisfy_contract() {
    let mut rng = Lcg(42);
    for round in 0..200 {
        let size = 2 + rng.below(12);
        let mut inc = Incidence::new(size as usize);
        let mut solvable = BTreeSet::new();
        for e in 0..size {
            let mut row = vec![e];
            for _ in 0..rng.below(4) {
                let v = rng.below(size);
                if !row.contains(&v) {
                    row.push(v);
                }
            }
            for &v in &row {
                if rng.below(3) > 0 {
                    solvable.insert((e, v));
                }
            }
            inc.push_row(row);
        }
        let block = Block {
            eqs: (0..size).collect(),
            vars: (0..size).collect(),
        };
        let solv = |e: u32, v: u32| solvable.contains(&(e, v));
        let t = tear(&block, &inc, &solv, &|v| (v % 3) as i32);
        check_contract(&block, &inc, &solv, &t);
        assert_eq!(
            t,
            tear(&block, &inc, &solv, &|v| (v % 3) as i32),
            "round {round}"
        );
    }
}
