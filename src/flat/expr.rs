//! Flat expressions: names resolved to variables, parameters of the structure evaluated,
//! built-in operators named. The structural stage turns them into its expression graph.

use super::VarId;
use crate::syntax::ast::{BinaryOp, UnaryOp};

#[derive(Clone, Debug, PartialEq)]
pub enum Literal {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
    /// A literal of an enumeration type: `StateSelect.prefer` is `index` 4 of its type.
    Enum {
        type_name: String,
        literal: String,
        index: u32,
    },
}

/// Operators and functions of the language that later stages treat specially (events,
/// derivatives, delays) or evaluate natively.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BuiltinCall {
    Der,
    Pre,
    Edge,
    Change,
    Sample,
    Initial,
    Terminal,
    NoEvent,
    Smooth,
    Delay,
    Homotopy,
    Abs,
    Sign,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Atan2,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Log,
    Log10,
    Min,
    Max,
    Div,
    Mod,
    Rem,
    Ceil,
    Floor,
    Integer,
    SemiLinear,
    /// `Integer(e)`: the ordinal of an enumeration value (spec 4.9.5.2).
    Ordinal,
    /// The synchronous language elements (spec 16): a clock constructor and the clock
    /// operators. `instantiate::clocks` rewrites them all before the structural stage.
    Clock,
    Previous,
    Hold,
    Interval,
    FirstTick,
    SubSample,
    SuperSample,
    ShiftSample,
    BackSample,
    NoClock,
}

impl BuiltinCall {
    const ALL: &'static [(&'static str, BuiltinCall)] = &[
        ("der", BuiltinCall::Der),
        ("pre", BuiltinCall::Pre),
        ("edge", BuiltinCall::Edge),
        ("change", BuiltinCall::Change),
        ("sample", BuiltinCall::Sample),
        ("initial", BuiltinCall::Initial),
        ("terminal", BuiltinCall::Terminal),
        ("noEvent", BuiltinCall::NoEvent),
        ("smooth", BuiltinCall::Smooth),
        ("delay", BuiltinCall::Delay),
        ("homotopy", BuiltinCall::Homotopy),
        ("abs", BuiltinCall::Abs),
        ("sign", BuiltinCall::Sign),
        ("sqrt", BuiltinCall::Sqrt),
        ("sin", BuiltinCall::Sin),
        ("cos", BuiltinCall::Cos),
        ("tan", BuiltinCall::Tan),
        ("asin", BuiltinCall::Asin),
        ("acos", BuiltinCall::Acos),
        ("atan", BuiltinCall::Atan),
        ("atan2", BuiltinCall::Atan2),
        ("sinh", BuiltinCall::Sinh),
        ("cosh", BuiltinCall::Cosh),
        ("tanh", BuiltinCall::Tanh),
        ("exp", BuiltinCall::Exp),
        ("log", BuiltinCall::Log),
        ("log10", BuiltinCall::Log10),
        ("min", BuiltinCall::Min),
        ("max", BuiltinCall::Max),
        ("div", BuiltinCall::Div),
        ("mod", BuiltinCall::Mod),
        ("rem", BuiltinCall::Rem),
        ("ceil", BuiltinCall::Ceil),
        ("floor", BuiltinCall::Floor),
        ("integer", BuiltinCall::Integer),
        ("semiLinear", BuiltinCall::SemiLinear),
        ("Integer", BuiltinCall::Ordinal),
        ("Clock", BuiltinCall::Clock),
        ("previous", BuiltinCall::Previous),
        ("hold", BuiltinCall::Hold),
        ("interval", BuiltinCall::Interval),
        ("firstTick", BuiltinCall::FirstTick),
        ("subSample", BuiltinCall::SubSample),
        ("superSample", BuiltinCall::SuperSample),
        ("shiftSample", BuiltinCall::ShiftSample),
        ("backSample", BuiltinCall::BackSample),
        ("noClock", BuiltinCall::NoClock),
    ];

    /// The built-in called `name` in Modelica source, if there is one.
    pub fn from_name(name: &str) -> Option<BuiltinCall> {
        Self::ALL.iter().find(|(n, _)| *n == name).map(|(_, b)| *b)
    }

    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, b)| *b == self)
            .map(|(n, _)| *n)
            .unwrap_or("?")
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum FlatExpr {
    Literal(Literal),
    Var(VarId),
    /// The independent variable `time`.
    Time,
    Unary(UnaryOp, Box<FlatExpr>),
    Binary(BinaryOp, Box<FlatExpr>, Box<FlatExpr>),
    If {
        branches: Vec<(FlatExpr, FlatExpr)>,
        otherwise: Box<FlatExpr>,
    },
    Builtin(BuiltinCall, Vec<FlatExpr>),
    /// A call of a user function, by its full name, evaluated at run time.
    Call(String, Vec<FlatExpr>),
}

impl FlatExpr {
    pub fn real(value: f64) -> FlatExpr {
        FlatExpr::Literal(Literal::Real(value))
    }

    pub fn binary(op: BinaryOp, lhs: FlatExpr, rhs: FlatExpr) -> FlatExpr {
        FlatExpr::Binary(op, Box::new(lhs), Box::new(rhs))
    }

    /// Every variable this expression reads, in order of appearance (with repeats).
    pub fn variables(&self, out: &mut Vec<VarId>) {
        match self {
            FlatExpr::Var(v) => out.push(*v),
            _ => self.for_each_child(|c| c.variables(out)),
        }
    }

    /// Calls `f` on each direct subexpression, in order (conditions before their values).
    pub fn for_each_child<'e>(&'e self, mut f: impl FnMut(&'e FlatExpr)) {
        match self {
            FlatExpr::Var(_) | FlatExpr::Literal(_) | FlatExpr::Time => {}
            FlatExpr::Unary(_, e) => f(e),
            FlatExpr::Binary(_, a, b) => {
                f(a);
                f(b);
            }
            FlatExpr::If {
                branches,
                otherwise,
            } => {
                for (c, v) in branches {
                    f(c);
                    f(v);
                }
                f(otherwise);
            }
            FlatExpr::Builtin(_, args) | FlatExpr::Call(_, args) => args.iter().for_each(f),
        }
    }

    /// [`Self::for_each_child`], each subexpression given to `f` to change.
    pub fn for_each_child_mut(&mut self, mut f: impl FnMut(&mut FlatExpr)) {
        match self {
            FlatExpr::Var(_) | FlatExpr::Literal(_) | FlatExpr::Time => {}
            FlatExpr::Unary(_, e) => f(e),
            FlatExpr::Binary(_, a, b) => {
                f(a);
                f(b);
            }
            FlatExpr::If {
                branches,
                otherwise,
            } => {
                for (c, v) in branches {
                    f(c);
                    f(v);
                }
                f(otherwise);
            }
            FlatExpr::Builtin(_, args) | FlatExpr::Call(_, args) => args.iter_mut().for_each(f),
        }
    }
}
