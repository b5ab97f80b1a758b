//! Tests of the BLT sort: read ASCII incidences, check the blocks and their order.

use super::super::matching::maximum_matching;
use super::super::testutil::Named;
use super::*;

fn sorted(text: &str) -> String {
    let n = Named::parse(text);
    let m = maximum_matching(&n.inc);
    assert!(m.is_perfect());
    n.show_blocks(&blt(&n.inc, &m))
}

#[test]
fn lower_triangular_chain() {
    let blocks = sorted(
        "
              x y z
          e0  . * *
          e1  . * .
          e2  * . *
        ",
    );
    // e1 gives y; e0 then gives z; e2 then gives x.
    assert_eq!(blocks, "[e1: y] [e0: z] [e2: x]");
}

#[test]
fn algebraic_loop_is_one_block() {
    let blocks = sorted(
        "
              x y z w
          e0  * * . .
          e1  * * . .
          e2  . . * .
          e3  . * * *
        ",
    );
    assert_eq!(blocks, "[e0 e1: x y] [e2: z] [e3: w]");
}

#[test]
fn independent_blocks_follow_lowest_equation() {
    // e0 needs z from e2; e1 is independent. Ready blocks are taken by lowest equation:
    // e1 (ready, lowest) before e2, and e0 only once e2 is placed.
    let blocks = sorted(
        "
              x y z
          e0  * . *
          e1  . * .
          e2  . . *
        ",
    );
    assert_eq!(blocks, "[e1: y] [e2: z] [e0: x]");
}

#[test]
fn unmatched_equations_are_left_out() {
    let n = Named::parse(
        "
              x y
          e0  * .
          e1  * .
          e2  * *
        ",
    );
    let m = maximum_matching(&n.inc);
    assert_eq!(n.show_matching(&m), "e0-x e1- e2-y");
    assert_eq!(n.show_blocks(&blt(&n.inc, &m)), "[e0: x] [e2: y]");
}

/// eq i = {i, i+1}: eq i needs eq i+1, so the first DFS is 100,000 deep.
#[test]
fn deep_chain_and_big_loop_without_recursion() {
    let n = 100_000u32;
    let mut chain = Incidence::new(n as usize);
    let mut ring = Incidence::new(n as usize);
    for i in 0..n {
        chain.push_row(if i + 1 < n { vec![i, i + 1] } else { vec![i] });
        ring.push_row(vec![i, (i + 1) % n]);
    }
    let m = maximum_matching(&chain);
    let blocks = blt(&chain, &m);
    assert_eq!(blocks.len(), n as usize);
    assert_eq!(blocks[0].eqs, vec![n - 1]);
    assert_eq!(blocks[n as usize - 1].eqs, vec![0]);
    let m = maximum_matching(&ring);
    let blocks = blt(&ring, &m);
    assert_eq!(blocks.len(), 1);
    assert_eq!(blocks[0].eqs.len(), n as usize);
}

/// Run with `-- --ignored --nocapture`: BLT of a 200,000-equation banded system, then
/// tearing of its largest block, and tearing of a 100,000-equation ring.
#[test]
#[ignore]
fn timing_blt_and_tearing() {
    use super::super::tearing::tear;
    use super::super::testutil::Lcg;
    let n = 200_000u32;
    let mut rng = Lcg(5);
    let mut inc = Incidence::new(n as usize);
    for i in 0..n {
        let mut row = vec![i];
        for _ in 0..4 {
            let v = (i + n - 3 + rng.below(5)) % n;
            if !row.contains(&v) {
                row.push(v);
            }
        }
        inc.push_row(row);
    }
    let m = maximum_matching(&inc);
    let t = std::time::Instant::now();
    let blocks = blt(&inc, &m);
    let largest = blocks.iter().max_by_key(|b| b.eqs.len()).unwrap();
    println!(
        "blt 200k: {:?}, {} blocks, largest {}",
        t.elapsed(),
        blocks.len(),
        largest.eqs.len()
    );
    let t = std::time::Instant::now();
    let torn = tear(largest, &inc, &|e, v| (e + v) % 3 != 0, &|_| 0);
    println!(
        "tear largest: {:?}, {} tear vars",
        t.elapsed(),
        torn.tear_vars.len()
    );
    let k = 100_000u32;
    let mut ring = Incidence::new(k as usize);
    for i in 0..k {
        ring.push_row(vec![i, (i + 1) % k]);
    }
    let block = Block {
        eqs: (0..k).collect(),
        vars: (0..k).collect(),
    };
    let t = std::time::Instant::now();
    let torn = tear(&block, &ring, &|_, _| true, &|_| 0);
    println!(
        "tear ring 100k: {:?}, {} tear vars",
        t.elapsed(),
        torn.tear_vars.len()
    );
}
