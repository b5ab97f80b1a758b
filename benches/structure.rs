//! Structural analysis speed on generated circuits: `cargo bench --bench structure`
//! (`PAIRS=n` sets the chain length, default 5,000 pairs = 10,000 components; `RUNS=n` the
//! number of timed runs, best taken, default 3).
//!
//! Three circuits of about 10,000 components: the orifice/volume chain of `flatten.rs`, and
//! two chains with 3 and 19 orifices in series between volumes, whose volume-free junctions
//! make one linear algebraic loop per stage for tearing. For each it prints parse, flatten,
//! lowering, alias elimination, causalization (matching, BLT, tearing), the whole
//! `structure::analyse` and `runtime::compile`, each next to a reference measured in the
//! same run (cloning the stage's input or output) and the ratio; then the sizes. Goal
//! (issue): structural analysis of a 10,000-component circuit in < 1 s.

use std::hint::black_box;
use std::time::Duration;
mod common;

use common::{TempModel, best_of, best_of_with, chain, ms};
use hydrosim::flat::FlatModel;
use hydrosim::runtime::{CompiledModel, compile};
use hydrosim::structure::{self, Analysis, Dae, Role, SolvedBlock};
use hydrosim::symbolic::{ExprId, Node, reachable, solve_for_node};

fn env(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let (pairs, runs) = (env("PAIRS", 5_000), env("RUNS", 3));
    println!("structural analysis, best of {runs} runs; times in ms\n");
    measure("chain: orifice, volume", &chain(pairs, 1), runs);
    measure(
        "loops: 3 orifices in series, volume",
        &chain(pairs / 2, 3),
        runs,
    );
    measure(
        "loops: 19 orifices in series, volume",
        &chain(pairs / 10, 19),
        runs,
    );
}

/// One row of the table: a stage and its reference.
struct Row {
    stage: &'static str,
    time: Duration,
    reference: &'static str,
    reference_time: Duration,
}

fn measure(title: &str, text: &str, runs: usize) {
    let file = TempModel::new("Gen.mo", text);
    let flat = file.flatten(Some("Gen.Circuit"));
    let clone_flat = best_of(runs, || drop(black_box(flat.clone())));
    let mut rows = front_end(&file, text, clone_flat, runs);
    let (analysis, more, detail) = passes(&flat, runs);
    rows.extend(more);
    let (compiled, more) = compile_stage(&flat, &analysis, runs);
    rows.extend(more);
    println!("== {title}: {} components", components(&flat));
    print_rows(&rows);
    println!("{detail}");
    print_sizes(&flat, &analysis, &compiled);
    let total = rows
        .iter()
        .find(|r| r.stage == "structure::analyse")
        .unwrap()
        .time;
    let verdict = if total.as_secs_f64() < 1.0 {
        "met"
    } else {
        "NOT met"
    };
    println!("goal: analyse < 1 s: {verdict} ({:.0} ms)\n", ms(total));
}

fn components(flat: &FlatModel) -> usize {
    let mut names: Vec<&str> = flat
        .variables
        .iter()
        .filter_map(|v| v.name.split_once('.').map(|(c, _)| c))
        .collect();
    names.sort_unstable();
    names.dedup();
    names.len()
}

fn front_end(file: &TempModel, text: &str, clone_flat: Duration, runs: usize) -> Vec<Row> {
    let parse = best_of(runs, || {
        drop(black_box(hydrosim::syntax::parse(text, 0).unwrap()))
    });
    let flatten = best_of(runs, || drop(black_box(file.flatten(Some("Gen.Circuit")))));
    vec![
        Row {
            stage: "parse",
            time: parse,
            reference: "clone flat model",
            reference_time: clone_flat,
        },
        Row {
            stage: "flatten (incl. parse)",
            time: flatten,
            reference: "clone flat model",
            reference_time: clone_flat,
        },
    ]
}

/// Lowering, alias elimination and causalization one at a time, then `analyse` whole.
fn passes(flat: &FlatModel, runs: usize) -> (Analysis, Vec<Row>, String) {
    let clone_flat = best_of(runs, || drop(black_box(flat.clone())));
    let lower = best_of(runs, || drop(black_box(structure::lower(flat).unwrap())));
    let lowered = structure::lower(flat).unwrap();
    let clone_dae = best_of(runs, || drop(black_box(lowered.clone())));
    let alias = best_of_with(
        runs,
        || lowered.clone(),
        |mut d: Dae| {
            black_box(structure::eliminate_aliases(&mut d, flat).unwrap());
        },
    );
    let mut reduced = lowered.clone();
    structure::eliminate_aliases(&mut reduced, flat).unwrap();
    let causalize = best_of_with(
        runs,
        || reduced.clone(),
        |mut d: Dae| {
            black_box(structure::causalize(&mut d, flat).unwrap());
        },
    );
    let detail = solve_detail(&reduced, runs);
    let mut analysis = None;
    let analyse = best_of(runs, || analysis = Some(structure::analyse(flat).unwrap()));
    let rows = vec![
        Row {
            stage: "structure::lower",
            time: lower,
            reference: "clone flat model",
            reference_time: clone_flat,
        },
        Row {
            stage: "eliminate_aliases",
            time: alias,
            reference: "clone DAE",
            reference_time: clone_dae,
        },
        Row {
            stage: "causalize",
            time: causalize,
            reference: "clone DAE",
            reference_time: clone_dae,
        },
        Row {
            stage: "structure::analyse",
            time: analyse,
            reference: "clone flat model",
            reference_time: clone_flat,
        },
    ];
    (analysis.unwrap(), rows, detail)
}

/// Where `causalize` spends its time: `solve_for_node` on every (equation, unknown) pair,
/// as it does to rank the incidence rows, against one `reachable` walk per equation.
fn solve_detail(dae: &Dae, runs: usize) -> String {
    let pairs = equation_unknown_pairs(dae);
    let solve = best_of_with(
        runs,
        || dae.clone(),
        |mut d: Dae| {
            for &(e, u) in &pairs {
                black_box(solve_for_node(&mut d.graph, e, u));
            }
        },
    );
    let walk = best_of(runs, || {
        for r in &dae.equations {
            black_box(reachable(&dae.graph, &[r.expr]));
        }
    });
    let us = |d: Duration, n: usize| d.as_secs_f64() * 1e6 / n as f64;
    let (np, ne) = (pairs.len(), dae.equations.len());
    format!(
        "  causalize detail: solve_for_node on all {np} (equation, unknown) pairs {:.1} ms ({:.2} us/call); \
         reference: one `reachable` walk per equation {:.1} ms ({:.2} us/walk)",
        ms(solve),
        us(solve, np),
        ms(walk),
        us(walk, ne)
    )
}

/// Each equation's residual with each unknown node it contains (`der(x)` for states).
fn equation_unknown_pairs(dae: &Dae) -> Vec<(ExprId, ExprId)> {
    let states = dae.state_flags();
    let unknown = |v: usize| dae.roles[v] == Role::Unknown;
    let mut pairs = Vec::new();
    for r in &dae.equations {
        for id in reachable(&dae.graph, &[r.expr]) {
            let is_unknown = match dae.graph.node(id) {
                Node::Var(v) => unknown(v.0 as usize) && !states[v.0 as usize],
                Node::Der(v) => unknown(v.0 as usize) && states[v.0 as usize],
                _ => false,
            };
            if is_unknown {
                pairs.push((r.expr, id));
            }
        }
    }
    pairs
}

fn compile_stage(flat: &FlatModel, a: &Analysis, runs: usize) -> (CompiledModel, Vec<Row>) {
    let mut compiled = None;
    let time = best_of(runs, || {
        compiled = Some(compile(flat, a).unwrap());
    });
    let compiled = compiled.unwrap();
    let reference_time = best_of(runs, || drop(black_box(compiled.clone())));
    let row = Row {
        stage: "runtime::compile",
        time,
        reference: "clone compiled model",
        reference_time,
    };
    (compiled, vec![row])
}

fn print_rows(rows: &[Row]) {
    println!(
        "  {:<24} {:>9}   {:<22} {:>9} {:>7}",
        "stage", "ms", "reference", "ms", "ratio"
    );
    for r in rows {
        let ratio = r.time.as_secs_f64() / r.reference_time.as_secs_f64();
        println!(
            "  {:<24} {:>9.1}   {:<22} {:>9.2} {:>7.1}",
            r.stage,
            ms(r.time),
            r.reference,
            ms(r.reference_time),
            ratio
        );
    }
}

fn print_sizes(flat: &FlatModel, a: &Analysis, c: &CompiledModel) {
    let torn: Vec<_> = a
        .sorted
        .blocks
        .iter()
        .filter_map(|b| {
            if let SolvedBlock::Torn(t) = b {
                Some(t)
            } else {
                None
            }
        })
        .collect();
    let count = |f: fn(&SolvedBlock) -> bool| a.sorted.blocks.iter().filter(|b| f(b)).count();
    let explicit = count(|b| matches!(b, SolvedBlock::Explicit { .. }));
    let implicit = count(|b| matches!(b, SolvedBlock::Implicit { .. }));
    let tears: usize = torn.iter().map(|t| t.tear.len()).sum();
    let largest = torn
        .iter()
        .map(|t| t.inner.len() + t.residuals.len())
        .max()
        .unwrap_or(0);
    let linear = torn.iter().filter(|t| t.linear).count();
    let instructions: usize = c.segments.iter().map(|s| s.tape.len()).sum();
    println!(
        "  sizes: {} flat variables, {} flat equations; DAE {} equations after alias elimination, {} aliases",
        flat.variables.len(),
        flat.equations.len(),
        a.dae.equations.len(),
        a.aliases.len()
    );
    println!(
        "         {} states, {} blocks ({explicit} explicit, {implicit} implicit, {} torn: {linear} linear, {tears} tearing variables, largest {largest} equations)",
        a.sorted.states.len(),
        a.sorted.blocks.len(),
        torn.len()
    );
    println!(
        "         {} segments, {instructions} tape instructions",
        c.segments.len()
    );
}
