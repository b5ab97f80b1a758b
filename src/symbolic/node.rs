//! The nodes of the expression graph. A node refers to its operands by [`ExprId`]; equal
//! nodes are stored once (hash-consing), so an id identifies a value, and structural
//! algorithms can compare expressions by id.

use crate::flat::{BuiltinCall, VarId};

/// Index of a node in an [`ExprGraph`](super::ExprGraph).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct ExprId(pub u32);

/// A real constant, compared and hashed by its bits so that nodes can be interned.
/// `-0.0` and `0.0` are distinct constants; every NaN with the same bits is one constant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Const(u64);

impl Const {
    pub fn new(value: f64) -> Const {
        Const(value.to_bits())
    }

    pub fn value(self) -> f64 {
        f64::from_bits(self.0)
    }
}

/// Relations. They evaluate to 1.0 (true) or 0.0 (false).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Relation {
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
}

/// Whether a relation generates events (Modelica spec 3.7.4.2: relations outside `noEvent`
/// in continuous-time equations become zero-crossing functions) or is evaluated literally.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Crossing {
    Event,
    NoEvent,
}

/// Functions of one real argument.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Fn1 {
    Abs,
    Sign,
    Sqrt,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Log,
    Log10,
    Ceil,
    Floor,
    /// `integer(x)`: the largest integer not greater than x, as a real.
    Integer,
}

/// Functions of two real arguments.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Fn2 {
    Atan2,
    Min,
    Max,
    /// `div(x, y)`: the quotient truncated toward zero.
    Div,
    /// `mod(x, y)`: `x - floor(x/y)*y`.
    Mod,
    /// `rem(x, y)`: `x - div(x, y)*y`.
    Rem,
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    Const(Const),
    /// The value of a flat variable at the current time.
    Var(VarId),
    /// The time derivative `der(v)` of a flat variable.
    Der(VarId),
    /// A tunable parameter: constant during a run, but not folded into the expressions
    /// that read it; the tape loads it from the parameter's own slot, so a compiled model
    /// can be run again with a new value (a sweep). Its time derivative is 0.
    Param(VarId),
    /// `pre(v)`: the value of a discrete variable before the current event.
    Pre(VarId),
    Time,
    Neg(ExprId),
    Add(ExprId, ExprId),
    Sub(ExprId, ExprId),
    Mul(ExprId, ExprId),
    Div(ExprId, ExprId),
    Pow(ExprId, ExprId),
    Compare(Relation, Crossing, ExprId, ExprId),
    And(ExprId, ExprId),
    Or(ExprId, ExprId),
    Not(ExprId),
    /// `if c then a else b`, with `c` a Boolean expression (nonzero is true).
    If(ExprId, ExprId, ExprId),
    Fn1(Fn1, ExprId),
    Fn2(Fn2, ExprId, ExprId),
    /// `delay(expr, delayTime, delayMax)`.
    Delay(ExprId, ExprId, ExprId),
    /// `sample(start, interval)`: true at the instants `start + k*interval`.
    Sample(ExprId, ExprId),
    /// `initial()`: true during the initialization.
    Initial,
    /// `terminal()`: true at the end of a successful run.
    Terminal,
    /// A user function with one scalar result, by index in the flat model's functions.
    Call(u32, Vec<ExprId>),
}

impl Node {
    /// Whether this node's value is fixed by its operands alone: not a variable, `time`, a
    /// delay, a sample or `initial()`/`terminal()`. A tunable parameter is (it is constant
    /// during a run).
    pub fn is_constant_operation(&self) -> bool {
        !matches!(
            self,
            Node::Var(_)
                | Node::Der(_)
                | Node::Pre(_)
                | Node::Time
                | Node::Delay(..)
                | Node::Sample(..)
                | Node::Initial
                | Node::Terminal
        )
    }

    /// The operands of this node, in order.
    pub fn operands(&self) -> Vec<ExprId> {
        match self {
            Node::Const(_)
            | Node::Var(_)
            | Node::Param(_)
            | Node::Der(_)
            | Node::Pre(_)
            | Node::Time
            | Node::Initial
            | Node::Terminal => Vec::new(),
            Node::Neg(a) | Node::Not(a) | Node::Fn1(_, a) => vec![*a],
            Node::Add(a, b)
            | Node::Sub(a, b)
            | Node::Mul(a, b)
            | Node::Div(a, b)
            | Node::Pow(a, b)
            | Node::Compare(_, _, a, b)
            | Node::And(a, b)
            | Node::Or(a, b)
            | Node::Fn2(_, a, b)
            | Node::Sample(a, b) => vec![*a, *b],
            Node::If(c, a, b) | Node::Delay(c, a, b) => vec![*c, *a, *b],
            Node::Call(_, args) => args.clone(),
        }
    }
}

impl Fn1 {
    /// The function a built-in call of one argument computes, if it is one.
    pub fn of_builtin(b: BuiltinCall) -> Option<Fn1> {
        use BuiltinCall as B;
        Some(match b {
            B::Abs => Fn1::Abs,
            B::Sign => Fn1::Sign,
            B::Sqrt => Fn1::Sqrt,
            B::Sin => Fn1::Sin,
            B::Cos => Fn1::Cos,
            B::Tan => Fn1::Tan,
            B::Asin => Fn1::Asin,
            B::Acos => Fn1::Acos,
            B::Atan => Fn1::Atan,
            B::Sinh => Fn1::Sinh,
            B::Cosh => Fn1::Cosh,
            B::Tanh => Fn1::Tanh,
            B::Exp => Fn1::Exp,
            B::Log => Fn1::Log,
            B::Log10 => Fn1::Log10,
            B::Ceil => Fn1::Ceil,
            B::Floor => Fn1::Floor,
            B::Integer => Fn1::Integer,
            _ => return None,
        })
    }
}

impl Fn2 {
    /// The function a built-in call of two arguments computes, if it is one.
    pub fn of_builtin(b: BuiltinCall) -> Option<Fn2> {
        use BuiltinCall as B;
        Some(match b {
            B::Atan2 => Fn2::Atan2,
            B::Min => Fn2::Min,
            B::Max => Fn2::Max,
            B::Div => Fn2::Div,
            B::Mod => Fn2::Mod,
            B::Rem => Fn2::Rem,
            _ => return None,
        })
    }
}
