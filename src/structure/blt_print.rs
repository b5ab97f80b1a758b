//! `hydrosim flatten --emit blt`: the sorted system as deterministic text — states,
//! eliminated aliases, the blocks in evaluation order (what each solves, how, from which
//! equation) and the initial equations. Reads only.

use std::fmt::Write;

use super::alias::AliasValue;
use super::analyse::Analysis;
use super::causalize::SolvedBlock;
use super::text::{equation_text, expr_text};
use crate::flat::FlatModel;

pub fn emit_blt(a: &Analysis, model: &FlatModel) -> String {
    let model = &*super::analyse::with_auxiliary(model, &a.sorted.auxiliary);
    let name = |v: crate::flat::VarId| model.variable(v).name.clone();
    let mut out = String::new();
    let states: Vec<String> = a.sorted.states.iter().map(|v| name(*v)).collect();
    let _ = writeln!(
        out,
        "states ({}):{}{}",
        states.len(),
        if states.is_empty() { "" } else { " " },
        states.join(", ")
    );
    let _ = writeln!(out, "aliases ({}):", a.aliases.len());
    for alias in &a.aliases {
        let value = match alias.value {
            AliasValue::Var { of, negated: false } => name(of),
            AliasValue::Var { of, negated: true } => format!("-{}", name(of)),
            AliasValue::Const(c) => format!("{c}"),
        };
        let _ = writeln!(out, "  {} = {}", name(alias.var), value);
    }
    let _ = writeln!(out, "blocks ({}):", a.sorted.blocks.len());
    for (i, block) in a.sorted.blocks.iter().enumerate() {
        emit_block(&mut out, i + 1, block, a, model);
    }
    let names =
        |list: &[crate::flat::VarId]| list.iter().map(|v| name(*v)).collect::<Vec<_>>().join(", ");
    let init = &a.init;
    let solved: Vec<String> = (init.free_states.iter().chain(&init.discrete))
        .map(|v| name(*v))
        .chain(init.pre.iter().map(|v| format!("pre({})", name(*v))))
        .collect();
    let _ = writeln!(
        out,
        "initialization: solves for ({}): {}",
        solved.len(),
        solved.join(", ")
    );
    let _ = writeln!(
        out,
        "  at their start values, no equation determines them ({}): {}",
        init.defaulted.len(),
        names(&init.defaulted)
    );
    let (solving, redundant) = (init.equations).split_at(init.equations.len() - init.redundant);
    let _ = writeln!(out, "  equations ({}):", solving.len());
    for r in solving {
        let _ = writeln!(out, "    {}", equation_text(&a.dae, model, r.expr));
    }
    if !redundant.is_empty() {
        // Extra equations (spec 8.6): the run checks that they hold at the solution.
        let _ = writeln!(
            out,
            "  redundant, checked at the solution ({}):",
            redundant.len()
        );
        for r in redundant {
            let _ = writeln!(out, "    {}", equation_text(&a.dae, model, r.expr));
        }
    }
    out
}

fn origin(a: &Analysis, equation: usize) -> String {
    let component = &a.dae.equations[equation].origin.component;
    if component.is_empty() {
        String::new()
    } else {
        format!("  [in {component}]")
    }
}

fn emit_block(out: &mut String, i: usize, block: &SolvedBlock, a: &Analysis, model: &FlatModel) {
    let text = |e| expr_text(&a.dae, model, e);
    match block {
        SolvedBlock::Explicit {
            unknown,
            value,
            equation,
        } => {
            let _ = writeln!(
                out,
                "  {i}. {} := {}{}",
                unknown.name(model),
                text(*value),
                origin(a, *equation)
            );
        }
        SolvedBlock::Implicit {
            unknown,
            residual,
            equation,
        } => {
            let _ = writeln!(
                out,
                "  {i}. solve 0 = {} for {} (Newton){}",
                text(*residual),
                unknown.name(model),
                origin(a, *equation)
            );
        }
        SolvedBlock::Torn(t) => {
            let size = t.inner.len() + t.tear.len();
            let kind = if t.linear { "linear" } else { "nonlinear" };
            let tear: Vec<String> = t.tear.iter().map(|u| u.name(model)).collect();
            let _ = writeln!(
                out,
                "  {i}. torn {kind} loop of {size}, tearing {}:",
                tear.join(", ")
            );
            for (u, value, eq) in &t.inner {
                let _ = writeln!(
                    out,
                    "       {} := {}{}",
                    u.name(model),
                    text(*value),
                    origin(a, *eq)
                );
            }
            for (r, eq) in &t.residuals {
                let _ = writeln!(out, "       residual 0 = {}{}", text(*r), origin(a, *eq));
            }
        }
    }
}
