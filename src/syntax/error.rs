//! Syntax errors as plain data. `diagnostics::syntax` turns them into words; nothing here
//! formats a message for people.

use super::ast::Span;

#[derive(Clone, Debug, PartialEq)]
pub struct SyntaxError {
    pub kind: SyntaxErrorKind,
    /// Where the caret goes.
    pub span: Span,
}

/// What the parser wanted where it stopped.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Expected {
    /// A literal token: `;`, `)`, `end`, `=`.
    Token(&'static str),
    /// Any expression.
    Expression,
    /// An identifier.
    Name,
    /// A class, component, import or extends clause.
    Element,
    /// An equation.
    Equation,
    /// A statement of an algorithm.
    Statement,
}

/// The construct being read when the parser stopped, for "after the component declaration".
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Construct {
    ComponentDeclaration,
    Modification,
    Equation,
    Statement,
    Import,
    Extends,
    Within,
    ClassDefinition,
    ClassHeader,
    Expression,
    FunctionArguments,
    Subscripts,
    Annotation,
    ExternalClause,
}

/// What stood where the parser stopped.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Found {
    EndOfFile,
    Token(String),
}

#[derive(Clone, Debug, PartialEq)]
pub enum SyntaxErrorKind {
    /// The general case: the parser wanted one of `expected` and saw `found`.
    Unexpected {
        expected: Vec<Expected>,
        found: Found,
        context: Option<Construct>,
    },
    /// `model A ... end B;`; `span` is the end name, `class_span` the class name.
    EndNameMismatch {
        class: String,
        end: String,
        class_span: Span,
    },
    /// A `"` with no closing `"` before the end of the file.
    UnterminatedString,
    /// A `'` opening a quoted name with no closing `'`.
    UnterminatedQuotedName,
    /// A `/*` with no closing `*/`.
    UnterminatedComment,
    /// `a^b^c`: `^` takes one operand on each side.
    PowerChain,
    /// `a < b < c`: relations take one operator.
    RelationChain,
    /// `2*-3`: a sign stands only at the start of an arithmetic expression.
    SignAfterOperator { operator: String, sign: String },
    /// `not` where no logical factor begins (`a < not b`, `not not a`).
    MisplacedNot { after: String },
    /// A reserved word where a name should stand (`Real end;`).
    KeywordAsName { keyword: String },
    /// `f(a = 1, 2)`: positional arguments come before named ones.
    PositionalAfterNamed,
    /// `f(a, b for i in 1:3)`: a reduction has exactly one argument before `for`.
    ReductionArguments,
    /// Nesting beyond what the parser's stack allows.
    TooDeep,
    /// `1e` or `2.5E+`: an exponent without digits.
    BadNumber,
    /// `within` after the first class: it must open the file.
    WithinNotFirst,
    /// `x := 1` in an equation section (`=` there), or `x = 1` in an algorithm (`:=` there).
    WrongAssignment { in_algorithm: bool },
    /// The file is larger than the parser accepts (offsets are 32-bit).
    FileTooLarge { bytes: usize, limit: usize },
}

impl SyntaxError {
    pub fn new(kind: SyntaxErrorKind, span: Span) -> SyntaxError {
        SyntaxError { kind, span }
    }

    /// Stable code of the error kind (see `hydrosim explain`).
    pub fn code(&self) -> &'static str {
        match self.kind {
            SyntaxErrorKind::Unexpected { .. } => "E0101",
            SyntaxErrorKind::EndNameMismatch { .. } => "E0102",
            SyntaxErrorKind::UnterminatedString => "E0103",
            SyntaxErrorKind::UnterminatedComment => "E0104",
            SyntaxErrorKind::PowerChain => "E0105",
            SyntaxErrorKind::RelationChain => "E0106",
            SyntaxErrorKind::SignAfterOperator { .. } => "E0107",
            SyntaxErrorKind::KeywordAsName { .. } => "E0108",
            SyntaxErrorKind::PositionalAfterNamed => "E0109",
            SyntaxErrorKind::ReductionArguments => "E0110",
            SyntaxErrorKind::TooDeep => "E0111",
            SyntaxErrorKind::FileTooLarge { .. } => "E0112",
            SyntaxErrorKind::BadNumber => "E0113",
            SyntaxErrorKind::UnterminatedQuotedName => "E0116",
            SyntaxErrorKind::MisplacedNot { .. } => "E0117",
            SyntaxErrorKind::WithinNotFirst => "E0114",
            SyntaxErrorKind::WrongAssignment { .. } => "E0115",
        }
    }
}
