//! Printing expressions in Modelica syntax with as few parentheses as the grammar allows.
//! Reads the graph only.
//!
//! Shared subexpressions are printed at every use (the text is a tree); printing uses an
//! explicit stack, so deep expressions need no recursion.

use super::expr_graph::ExprGraph;
use super::node::{Crossing, ExprId, Fn1, Fn2, Node, Relation};
use crate::flat::VarId;

// Precedence levels, loosest first (Modelica spec 3.2, table 3.1).
const IF: u8 = 0;
const OR: u8 = 1;
const AND: u8 = 2;
const NOT: u8 = 3;
const REL: u8 = 4;
const ADD: u8 = 5;
const MUL: u8 = 6;
const POW: u8 = 7;
const PRIMARY: u8 = 8;

/// `e` in Modelica syntax; variables are named by `name`, user functions print as `fn#k`.
pub fn to_text(g: &ExprGraph, e: ExprId, name: &dyn Fn(VarId) -> String) -> String {
    to_text_with(g, e, name, &|k| format!("fn#{k}"))
}

/// `e` in Modelica syntax, with names for variables and for user functions.
pub fn to_text_with(
    g: &ExprGraph,
    e: ExprId,
    name: &dyn Fn(VarId) -> String,
    function: &dyn Fn(u32) -> String,
) -> String {
    let mut out = String::new();
    let mut stack = vec![Task::Expr(e, IF)];
    while let Some(task) = stack.pop() {
        match task {
            Task::Text(s) => out.push_str(s),
            Task::Owned(s) => out.push_str(&s),
            Task::Expr(id, min) if level(g, id) < min => {
                stack.extend([Task::Text(")"), Task::Expr(id, IF), Task::Text("(")]);
            }
            Task::Expr(id, _) => {
                let mut parts = pieces(g, id, name, function);
                parts.reverse();
                stack.extend(parts);
            }
        }
    }
    out
}

enum Task {
    Text(&'static str),
    Owned(String),
    /// An expression that must bind at least as tightly as the level.
    Expr(ExprId, u8),
}

fn level(g: &ExprGraph, id: ExprId) -> u8 {
    match g.node(id) {
        Node::Const(c) if c.value().is_sign_negative() && !c.value().is_nan() => {
            if c.value().is_infinite() {
                PRIMARY
            } else {
                ADD
            }
        }
        Node::Neg(_) | Node::Add(..) | Node::Sub(..) => ADD,
        Node::Mul(..) | Node::Div(..) => MUL,
        Node::Pow(..) => POW,
        Node::Compare(_, Crossing::Event, ..) => REL,
        Node::Not(_) => NOT,
        Node::And(..) => AND,
        Node::Or(..) => OR,
        Node::If(..) => IF,
        _ => PRIMARY,
    }
}

/// The text of one node, its operands left as tasks with the level they need.
fn pieces(
    g: &ExprGraph,
    id: ExprId,
    name: &dyn Fn(VarId) -> String,
    function: &dyn Fn(u32) -> String,
) -> Vec<Task> {
    use Task::{Expr as E, Text as T};
    let bin = |a: ExprId, op: &'static str, b: ExprId, l: u8, r: u8| vec![E(a, l), T(op), E(b, r)];
    match g.node(id) {
        Node::Const(c) => vec![Task::Owned(number(c.value()))],
        Node::Var(v) | Node::Param(v) => vec![Task::Owned(name(*v))],
        Node::Der(v) => vec![T("der("), Task::Owned(name(*v)), T(")")],
        Node::Pre(v) => vec![T("pre("), Task::Owned(name(*v)), T(")")],
        Node::Time => vec![T("time")],
        Node::Initial => vec![T("initial()")],
        Node::Terminal => vec![T("terminal()")],
        Node::Neg(a) => vec![T("-"), E(*a, MUL)],
        Node::Add(a, b) => bin(*a, " + ", *b, ADD, MUL),
        Node::Sub(a, b) => bin(*a, " - ", *b, ADD, MUL),
        Node::Mul(a, b) => bin(*a, "*", *b, MUL, POW),
        Node::Div(a, b) => bin(*a, "/", *b, MUL, POW),
        Node::Pow(a, b) => bin(*a, "^", *b, PRIMARY, PRIMARY),
        Node::Compare(r, Crossing::Event, a, b) => bin(*a, relation(*r), *b, ADD, ADD),
        Node::Compare(r, Crossing::NoEvent, a, b) => {
            vec![
                T("noEvent("),
                E(*a, ADD),
                T(relation(*r)),
                E(*b, ADD),
                T(")"),
            ]
        }
        Node::And(a, b) => bin(*a, " and ", *b, AND, NOT),
        Node::Or(a, b) => bin(*a, " or ", *b, OR, AND),
        Node::Not(a) => vec![T("not "), E(*a, REL)],
        Node::If(c, a, b) => {
            vec![
                T("if "),
                E(*c, IF),
                T(" then "),
                E(*a, IF),
                T(" else "),
                E(*b, IF),
            ]
        }
        Node::Fn1(f, a) => call(T(fn1_name(*f)), &[*a]),
        Node::Fn2(f, a, b) => call(T(fn2_name(*f)), &[*a, *b]),
        Node::Delay(a, b, c) => call(T("delay"), &[*a, *b, *c]),
        Node::Sample(a, b) => call(T("sample"), &[*a, *b]),
        Node::Call(f, args) => call(Task::Owned(function(*f)), args),
    }
}

fn call(head: Task, args: &[ExprId]) -> Vec<Task> {
    let mut out = vec![head, Task::Text("(")];
    for (i, a) in args.iter().enumerate() {
        if i > 0 {
            out.push(Task::Text(", "));
        }
        out.push(Task::Expr(*a, IF));
    }
    out.push(Task::Text(")"));
    out
}

/// A real literal: integers without a fraction, others in the shortest form that reads back
/// exactly. Modelica has no literal for infinity or NaN, so those print as divisions.
fn number(x: f64) -> String {
    if x.is_nan() {
        "(0/0)".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "(1/0)".into()
        } else {
            "(-1/0)".into()
        }
    } else if x == x.trunc() && x.abs() < 1e15 {
        format!("{x}")
    } else {
        format!("{x:?}")
    }
}

fn relation(r: Relation) -> &'static str {
    match r {
        Relation::Lt => " < ",
        Relation::Le => " <= ",
        Relation::Gt => " > ",
        Relation::Ge => " >= ",
        Relation::Eq => " == ",
        Relation::Ne => " <> ",
    }
}

fn fn1_name(f: Fn1) -> &'static str {
    match f {
        Fn1::Abs => "abs",
        Fn1::Sign => "sign",
        Fn1::Sqrt => "sqrt",
        Fn1::Sin => "sin",
        Fn1::Cos => "cos",
        Fn1::Tan => "tan",
        Fn1::Asin => "asin",
        Fn1::Acos => "acos",
        Fn1::Atan => "atan",
        Fn1::Sinh => "sinh",
        Fn1::Cosh => "cosh",
        Fn1::Tanh => "tanh",
        Fn1::Exp => "exp",
        Fn1::Log => "log",
        Fn1::Log10 => "log10",
        Fn1::Ceil => "ceil",
        Fn1::Floor => "floor",
        Fn1::Integer => "integer",
    }
}

fn fn2_name(f: Fn2) -> &'static str {
    match f {
        Fn2::Atan2 => "atan2",
        Fn2::Min => "min",
        Fn2::Max => "max",
        Fn2::Div => "div",
        Fn2::Mod => "mod",
        Fn2::Rem => "rem",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(v: VarId) -> String {
        format!("x{}", v.0)
    }

    #[test]
    fn minimal_parentheses() {
        let mut g = ExprGraph::new();
        let [a, b, c] = [0, 1, 2].map(|i| g.var(VarId(i)));
        let ab = g.add(a, b);
        let abc = g.mul(ab, c);
        let bc = g.sub(b, c);
        let a_bc = g.sub(a, bc);
        let na = g.neg(a);
        let sum = g.add(abc, a_bc);
        let p = g.pow(na, b);
        let m = g.mul(c, na);
        let all = g.div(sum, p);
        let all = g.sub(all, m);
        assert_eq!(
            to_text(&g, all, &names),
            "((x0 + x1)*x2 + (x0 - (x1 - x2)))/(-x0)^x1 - x2*(-x0)"
        );
    }

    #[test]
    fn logic_relations_and_calls() {
        let mut g = ExprGraph::new();
        let [a, b] = [0, 1].map(|i| g.var(VarId(i)));
        let lt = g.compare(Relation::Lt, Crossing::Event, a, b);
        let ne = g.compare(Relation::Ge, Crossing::NoEvent, a, b);
        let and = g.and(lt, ne);
        let not = g.not(and);
        let two = g.constant(-2.5);
        let s = g.fn1(Fn1::Sqrt, a);
        let m = g.fn2(Fn2::Max, s, two);
        let t = g.time();
        let d = g.intern(Node::Delay(m, t, two));
        let k = g.intern(Node::Call(3, vec![a, b]));
        let e = g.if_(not, d, k);
        let expect = "if not (x0 < x1 and noEvent(x0 >= x1)) then delay(max(sqrt(x0), -2.5), time, -2.5) else fn#3(x0, x1)";
        assert_eq!(to_text(&g, e, &names), expect);
    }

    #[test]
    fn deep_chain_prints_without_recursion() {
        let mut g = ExprGraph::new();
        let x = g.var(VarId(0));
        let mut e = x;
        for _ in 0..100_000 {
            e = g.add(e, x);
        }
        let text = to_text(&g, e, &names);
        assert_eq!(text.len(), 100_001 * 2 + 100_000 * 3);
    }
}
