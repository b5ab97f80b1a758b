//! Tests of the matching: read ASCII incidences and generated systems, check the matchings
//! returned against spelled-out expectations.

use super::super::testutil::{Lcg, Named, assert_valid};
use super::*;
use std::time::Instant;

#[test]
fn greedy_takes_preferred_variable() {
    // e0 prefers z (rank 1) over x; nothing forces otherwise, so it keeps z.
    let n = Named::parse(
        "
              x y z
          e0  2 . 1
          e1  . * .
          e2  * * .
        ",
    );
    let m = maximum_matching(&n.inc);
    assert_valid(&n.inc, &m);
    assert_eq!(n.show_matching(&m), "e0-z e1-y e2-x");
}

#[test]
fn augmenting_path_overrides_greedy_choice() {
    // Greedy gives e0 x, then e1 has nothing; the path e1-x, e0-y, e2-z fixes it.
    let n = Named::parse(
        "
              x y z
          e0  * * .
          e1  * . .
          e2  . * *
        ",
    );
    let m = maximum_matching(&n.inc);
    assert_valid(&n.inc, &m);
    assert!(m.is_perfect());
    assert_eq!(n.show_matching(&m), "e0-y e1-x e2-z");
}

#[test]
fn structurally_singular_leaves_unmatched() {
    let n = Named::parse(
        "
              x y z
          e0  * . .
          e1  * . .
          e2  . * *
        ",
    );
    let m = maximum_matching(&n.inc);
    assert_valid(&n.inc, &m);
    assert_eq!(n.show_matching(&m), "e0-x e1- e2-y");
    assert_eq!(n.show_eqs(&m.unmatched_eqs()), "e1");
    assert_eq!(n.show_vars(&m.unmatched_vars()), "z");
}

/// eq i prefers var i+1 then var i; the last equation only has its own variable. Greedy
/// shifts everything by one, leaving one augmenting path through the whole chain.
fn shifted_chain(n: u32) -> Incidence {
    let mut inc = Incidence::new(n as usize);
    for i in 0..n - 1 {
        inc.push_row(vec![i + 1, i]);
    }
    inc.push_row(vec![n - 1]);
    inc
}

#[test]
fn long_chain_needs_one_path_through_everything() {
    let inc = shifted_chain(100_000);
    let m = maximum_matching(&inc);
    assert!(m.is_perfect());
    assert_eq!(m.eq_to_var[0], Some(0));
    assert_eq!(m.eq_to_var[99_999], Some(99_999));
}

/// A banded ladder with ~5 entries a row, rows listed in scrambled preference order, with a
/// perfect matching guaranteed by the diagonal.
fn ladder(n: u32, seed: u64) -> Incidence {
    let mut rng = Lcg(seed);
    let mut inc = Incidence::new(n as usize);
    for i in 0..n {
        let mut row = vec![i];
        for _ in 0..4 {
            let v = (i + n - 2 + rng.below(5)) % n;
            if !row.contains(&v) {
                row.push(v);
            }
        }
        let shift = rng.below(row.len() as u32) as usize;
        row.rotate_left(shift);
        inc.push_row(row);
    }
    inc
}

#[test]
fn ladder_100k_is_perfect_and_deterministic() {
    let inc = ladder(100_000, 7);
    let m = maximum_matching(&inc);
    assert!(m.is_perfect());
    assert_valid(&inc, &m);
    assert_eq!(m, maximum_matching(&inc));
}

/// Timing of the sizes the brief asks for; run with
/// `cargo test --lib structure::graph -- --ignored --nocapture`.
#[test]
#[ignore]
fn timing_200k() {
    let inc = ladder(200_000, 11);
    let t = Instant::now();
    let m = maximum_matching(&inc);
    println!("ladder 200k: {:?}, perfect {}", t.elapsed(), m.is_perfect());
    let mut rng = Lcg(3);
    let mut random = Incidence::new(200_000);
    for i in 0..200_000 {
        let row = (0..5).map(|k| if k == 2 { i } else { rng.below(200_000) });
        random.push_row(row.collect());
    }
    let t = Instant::now();
    let m = maximum_matching(&random);
    println!("random 200k x5: {:?}, size {}", t.elapsed(), m.size());
    let chain = shifted_chain(200_000);
    let t = Instant::now();
    let m = maximum_matching(&chain);
    println!(
        "shifted chain 200k: {:?}, perfect {}",
        t.elapsed(),
        m.is_perfect()
    );
}

#[test]
fn extend_matching_finds_path_through_matched_equation() {
    let n = Named::parse(
        "
              x y
          e0  * *
          e1  * .
        ",
    );
    let mut m = Matching::new(2, 2);
    m.set(0, n.var("x"));
    let mut vis = Visited::new();
    assert!(extend_matching(&n.inc, &mut m, 1, None, &mut vis));
    assert_eq!(n.show_matching(&m), "e0-y e1-x");
}

#[test]
fn extend_matching_failure_reports_visited_sets() {
    // x and y are already matched to e0, e1; e2 competes for them and z is not allowed.
    let n = Named::parse(
        "
              x y z
          e0  * . .
          e1  * * .
          e2  . * *
        ",
    );
    let mut m = Matching::new(3, 3);
    m.set(0, n.var("x"));
    m.set(1, n.var("y"));
    let before = m.clone();
    let z = n.var("z");
    let mut vis = Visited::new();
    let allowed = |v: u32| v != z;
    assert!(!extend_matching(
        &n.inc,
        &mut m,
        2,
        Some(&allowed),
        &mut vis
    ));
    assert_eq!(m, before);
    assert_eq!(n.show_eqs(&vis.eqs), "e2 e1 e0");
    assert_eq!(n.show_vars(&vis.vars), "y x");
    // Without the filter z is free and taken directly.
    assert!(extend_matching(&n.inc, &mut m, 2, None, &mut vis));
    assert_eq!(n.show_matching(&m), "e0-x e1-y e2-z");
}
