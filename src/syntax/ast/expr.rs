//! The expression part of the syntax tree: references, subscripts, expressions, call
//! arguments, operators and their precedence. Re-exported by `ast`.

use super::{Ident, Name, Span, StringLit};

/// `i in 1:n`, or `i` alone (range deduced from use).
#[derive(Clone, Debug, PartialEq)]
pub struct ForIndex {
    pub name: Ident,
    pub range: Option<Expr>,
}

/// `a.b[1, :].c`
#[derive(Clone, Debug, PartialEq)]
pub struct ComponentRef {
    pub global: bool,
    pub parts: Vec<RefPart>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RefPart {
    pub ident: Ident,
    pub subscripts: Vec<Subscript>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Subscript {
    /// `:`: the whole dimension.
    All(Span),
    Expr(Expr),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// An unsigned integer literal as written (`42`).
    Integer(String),
    /// An unsigned real literal as written (`1.5e-3`, `.5`, `2.`).
    Real(String),
    String(StringLit),
    Bool(bool),
    Ref(ComponentRef),
    /// The arguments are boxed: they are the largest part of any expression (72 bytes), and
    /// unboxed they made every `Expr` 128 bytes rather than 64.
    Call {
        function: CallTarget,
        args: Box<FunctionArgs>,
    },
    Unary {
        op: UnaryOp,
        operand: Box<Expr>,
    },
    Binary {
        op: BinaryOp,
        lhs: Box<Expr>,
        rhs: Box<Expr>,
    },
    /// `start:stop` or `start:step:stop`.
    Range {
        start: Box<Expr>,
        step: Option<Box<Expr>>,
        stop: Box<Expr>,
    },
    If {
        branches: Vec<(Expr, Expr)>,
        otherwise: Box<Expr>,
    },
    /// `(a, , b)` with two or more slots, or `()`: the output list of a multi-output call.
    Tuple(Vec<Option<Expr>>),
    /// `(expression)[subscripts]`.
    Index {
        base: Box<Expr>,
        subscripts: Vec<Subscript>,
    },
    /// `{a, b, c}`
    Array(Vec<Expr>),
    /// `{e for i in r}`
    ArrayComprehension {
        body: Box<Expr>,
        indices: Vec<ForIndex>,
    },
    /// `[a, b; c, d]`: rows of comma-separated expressions.
    Matrix(Vec<Vec<Expr>>),
    /// `end` inside a subscript.
    End,
}

#[derive(Clone, Debug, PartialEq)]
pub enum CallTarget {
    Ref(ComponentRef),
    Der,
    Initial,
    Pure,
}

/// Arguments of a call: positional ones first, then named ones; or one positional argument
/// followed by `for` indices (a reduction such as `sum(x[i] for i in 1:n)`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FunctionArgs {
    pub positional: Vec<FunctionArg>,
    pub named: Vec<NamedArg>,
    pub comprehension: Option<Vec<ForIndex>>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum FunctionArg {
    Expr(Expr),
    /// `function f(a = 1)`: a function with some inputs bound, passed as an argument.
    Partial {
        function: Name,
        args: Vec<NamedArg>,
        span: Span,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct NamedArg {
    pub name: Ident,
    pub value: FunctionArg,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnaryOp {
    Minus,
    Plus,
    ElemMinus,
    ElemPlus,
    Not,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOp {
    Add,
    Sub,
    ElemAdd,
    ElemSub,
    Mul,
    Div,
    ElemMul,
    ElemDiv,
    Pow,
    ElemPow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
}

impl UnaryOp {
    pub fn symbol(self) -> &'static str {
        match self {
            UnaryOp::Minus => "-",
            UnaryOp::Plus => "+",
            UnaryOp::ElemMinus => ".-",
            UnaryOp::ElemPlus => ".+",
            UnaryOp::Not => "not",
        }
    }
}

/// Binding strength of the specification's precedence table: higher binds tighter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Precedence {
    If,
    Range,
    Or,
    And,
    Not,
    Relation,
    Additive,
    Multiplicative,
    Power,
    Primary,
}

impl BinaryOp {
    pub fn symbol(self) -> &'static str {
        use BinaryOp::*;
        match self {
            Add => "+",
            Sub => "-",
            ElemAdd => ".+",
            ElemSub => ".-",
            Mul => "*",
            Div => "/",
            ElemMul => ".*",
            ElemDiv => "./",
            Pow => "^",
            ElemPow => ".^",
            Lt => "<",
            Le => "<=",
            Gt => ">",
            Ge => ">=",
            Eq => "==",
            Ne => "<>",
            And => "and",
            Or => "or",
        }
    }

    pub fn precedence(self) -> Precedence {
        use BinaryOp::*;
        match self {
            Add | Sub | ElemAdd | ElemSub => Precedence::Additive,
            Mul | Div | ElemMul | ElemDiv => Precedence::Multiplicative,
            Pow | ElemPow => Precedence::Power,
            Lt | Le | Gt | Ge | Eq | Ne => Precedence::Relation,
            And => Precedence::And,
            Or => Precedence::Or,
        }
    }

    pub fn from_symbol(symbol: &str) -> Option<BinaryOp> {
        use BinaryOp::*;
        Some(match symbol {
            "+" => Add,
            "-" => Sub,
            ".+" => ElemAdd,
            ".-" => ElemSub,
            "*" => Mul,
            "/" => Div,
            ".*" => ElemMul,
            "./" => ElemDiv,
            "^" => Pow,
            ".^" => ElemPow,
            "<" => Lt,
            "<=" => Le,
            ">" => Gt,
            ">=" => Ge,
            "==" => Eq,
            "<>" => Ne,
            "and" => And,
            "or" => Or,
            _ => return None,
        })
    }
}

impl Expr {
    pub fn new(kind: ExprKind, span: Span) -> Expr {
        Expr { kind, span }
    }

    /// How tightly this expression binds when written without parentheses.
    pub fn precedence(&self) -> Precedence {
        match &self.kind {
            ExprKind::If { .. } => Precedence::If,
            ExprKind::Range { .. } => Precedence::Range,
            ExprKind::Unary {
                op: UnaryOp::Not, ..
            } => Precedence::Not,
            ExprKind::Unary { .. } => Precedence::Additive,
            ExprKind::Binary { op, .. } => op.precedence(),
            _ => Precedence::Primary,
        }
    }
}

impl ComponentRef {
    /// The first `parts` parts as a class name (`Medium.rho` -> `Medium` for 1): for a
    /// reference that may name a package or function. Subscripts are dropped.
    pub fn as_name(&self, parts: usize) -> Name {
        let parts = self.parts[..parts.min(self.parts.len())]
            .iter()
            .map(|p| p.ident.clone())
            .collect();
        Name {
            global: self.global,
            parts,
            span: self.span,
        }
    }
}
