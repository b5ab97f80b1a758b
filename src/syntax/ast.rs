//! The typed syntax tree of a Modelica source file.
//!
//! Produced by `syntax::parser` from pest's pairs, read by the printer and by instantiation.
//! It mirrors the productions of the specification's Appendix A closely enough that
//! `printer::print` writes back a file that parses to the same tree; it resolves nothing
//! (names stay as written, literals stay as text).
//!
//! Every node carries a [`Span`]. Spans are where a thing was written, not what it says, so
//! they take no part in equality: two trees are equal when they say the same thing.

use std::fmt;

pub use smol_str::SmolStr;

mod expr;

pub use expr::*;

/// Index of a source file in the [`crate::syntax::SourceMap`].
pub type FileId = u32;

/// A byte range in one source file.
#[derive(Clone, Copy, Default)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span {
            file,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both.
    pub fn to(self, other: Span) -> Span {
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    /// True when both spans point at the same bytes of the same file (`==` ignores spans).
    pub fn same_location(&self, other: &Span) -> bool {
        (self.file, self.start, self.end) == (other.file, other.start, other.end)
    }

    pub fn range(&self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
}

/// Spans never make two nodes different: see the module comment.
impl PartialEq for Span {
    fn eq(&self, _: &Span) -> bool {
        true
    }
}

impl fmt::Debug for Span {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "@{}..{}", self.start, self.end)
    }
}

/// An identifier as written: `x`, `'quoted name'` (quotes kept). The name is a
/// [`SmolStr`]: kept inline up to 23 bytes (no allocation, nearly every identifier), cloned
/// in O(1); it derefs to `&str` and compares with `str` and `String`.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: SmolStr,
    pub span: Span,
}

/// A dotted name such as a type specifier: `Modelica.Units.SI.Pressure`, `.Real`.
#[derive(Clone, Debug, PartialEq)]
pub struct Name {
    /// Written with a leading `.`: looked up from the top level only.
    pub global: bool,
    pub parts: Vec<Ident>,
    pub span: Span,
}

/// A string literal; `raw` is the text between the quotes with escapes as written.
#[derive(Clone, Debug, PartialEq)]
pub struct StringLit {
    pub raw: String,
    pub span: Span,
}

/// A whole file: `within` and its top-level classes.
#[derive(Clone, Debug, PartialEq)]
pub struct StoredDefinition {
    /// `None`: no within clause; `Some(None)`: `within;`; `Some(Some(n))`: `within n;`.
    pub within: Option<Option<Name>>,
    pub classes: Vec<StoredClass>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct StoredClass {
    pub is_final: bool,
    pub class: ClassDef,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ClassDef {
    pub encapsulated: bool,
    pub partial: bool,
    pub kind: ClassKind,
    pub name: Ident,
    pub body: ClassBody,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClassKind {
    Class,
    Model,
    Record,
    OperatorRecord,
    Block,
    Connector,
    ExpandableConnector,
    Type,
    Package,
    Function { purity: Purity, operator: bool },
    Operator,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Purity {
    Unspecified,
    Pure,
    Impure,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ClassBody {
    /// `name "description" composition end name`
    Long {
        description: Vec<StringLit>,
        composition: Composition,
        end_name: Ident,
    },
    /// `extends name(modification) "description" composition end name`
    Extends {
        modification: Option<ClassModification>,
        description: Vec<StringLit>,
        composition: Composition,
        end_name: Ident,
    },
    /// `name = input Base[3](modification) "description"`
    Short {
        causality: Option<Causality>,
        base: Name,
        subscripts: Vec<Subscript>,
        modification: Option<ClassModification>,
        description: Description,
    },
    /// `name = enumeration(a, b)` or `name = enumeration(:)`
    Enumeration {
        literals: EnumLiterals,
        description: Description,
    },
    /// `name = der(f, x, y)`
    Der {
        function: Name,
        wrt: Vec<Ident>,
        description: Description,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub enum EnumLiterals {
    /// `enumeration(:)`: literals given later by a redeclaration.
    Open,
    List(Vec<EnumLiteral>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct EnumLiteral {
    pub name: Ident,
    pub description: Description,
}

/// Description strings and an optional annotation, the specification's `description`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Description {
    pub strings: Vec<StringLit>,
    pub annotation: Option<ClassModification>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Composition {
    /// The elements before the first section keyword (public).
    pub elements: Vec<Element>,
    pub sections: Vec<Section>,
    pub external: Option<External>,
    pub annotation: Option<ClassModification>,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Section {
    Public(Vec<Element>),
    Protected(Vec<Element>),
    Equations {
        initial: bool,
        equations: Vec<Equation>,
    },
    Algorithm {
        initial: bool,
        statements: Vec<Statement>,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct External {
    pub language: Option<StringLit>,
    pub call: Option<ExternalCall>,
    pub annotation: Option<ClassModification>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ExternalCall {
    pub output: Option<ComponentRef>,
    pub function: Ident,
    pub args: Vec<Expr>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    pub kind: ElementKind,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ElementKind {
    Import(Import),
    Extends(Extends),
    Class {
        prefixes: ElementPrefixes,
        class: Box<ClassDef>,
        constraint: Option<Constraint>,
    },
    Component {
        prefixes: ElementPrefixes,
        clause: ComponentClause,
        constraint: Option<Constraint>,
    },
}

/// `redeclare final inner outer replaceable`, in that order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ElementPrefixes {
    pub redeclare: bool,
    pub is_final: bool,
    pub inner: bool,
    pub outer: bool,
    pub replaceable: bool,
}

/// `constrainedby Base(modification) "description"` after a replaceable element.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    pub clause: ConstrainingClause,
    pub description: Description,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ConstrainingClause {
    pub base: Name,
    pub modification: Option<ClassModification>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Import {
    pub kind: ImportKind,
    pub description: Description,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ImportKind {
    /// `import A = B.C;`
    Renaming { alias: Ident, name: Name },
    /// `import B.C;`
    Qualified(Name),
    /// `import B.*;`
    Unqualified(Name),
    /// `import B.{C, D};`
    Multiple { name: Name, idents: Vec<Ident> },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Extends {
    pub base: Name,
    pub modification: Option<ClassModification>,
    pub annotation: Option<ClassModification>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Connection {
    Flow,
    Stream,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Discrete,
    Parameter,
    Constant,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Input,
    Output,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TypePrefix {
    pub connection: Option<Connection>,
    pub variability: Option<Variability>,
    pub causality: Option<Causality>,
}

/// `parameter Real[2] a(start = 1), b = 2 "description";`
#[derive(Clone, Debug, PartialEq)]
pub struct ComponentClause {
    pub prefix: TypePrefix,
    pub type_name: Name,
    pub subscripts: Vec<Subscript>,
    pub components: Vec<ComponentDecl>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ComponentDecl {
    pub name: Ident,
    pub subscripts: Vec<Subscript>,
    pub modification: Option<Modification>,
    /// `if expression`: a conditional component.
    pub condition: Option<Expr>,
    pub description: Description,
    pub span: Span,
}

/// `(arguments) = value`, `= value` or `:= value`.
#[derive(Clone, Debug, PartialEq)]
pub struct Modification {
    pub arguments: Option<ClassModification>,
    pub binding: Option<Binding>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Binding {
    /// Written `:=` rather than `=`.
    pub assign: bool,
    pub value: ModificationValue,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ModificationValue {
    Expr(Expr),
    /// `= break`: removes an inherited binding (selective model extension).
    Break(Span),
}

/// `(argument, ...)`: a class modification, and the tree an annotation is kept as.
#[derive(Clone, Debug, PartialEq)]
pub struct ClassModification {
    pub arguments: Vec<Argument>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Argument {
    /// `each final a.b(modification) = value "description"`
    Modify(ElementModification),
    /// `redeclare each final replaceable Real x constrainedby ...`, or without `redeclare`.
    Redeclare(ElementRedeclaration),
    /// `break x` or `break connect(a, b)` in an extends clause.
    Break(InheritanceBreak),
}

#[derive(Clone, Debug, PartialEq)]
pub struct ElementModification {
    pub each: bool,
    pub is_final: bool,
    pub name: Name,
    pub modification: Option<Modification>,
    pub description: Vec<StringLit>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ElementRedeclaration {
    pub redeclare: bool,
    pub each: bool,
    pub is_final: bool,
    pub replaceable: bool,
    pub element: RedeclaredElement,
    pub constraint: Option<ConstrainingClause>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum RedeclaredElement {
    /// A short class definition (`model M = N(...)`, `type E = enumeration(...)`).
    Class(Box<ClassDef>),
    /// A component clause with one declaration and no subscripts after the type.
    Component(ComponentClause),
}

#[derive(Clone, Debug, PartialEq)]
pub enum InheritanceBreak {
    Element(Ident),
    Connect(ComponentRef, ComponentRef),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Equation {
    pub kind: EquationKind,
    pub description: Description,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum EquationKind {
    Simple {
        lhs: Expr,
        rhs: Expr,
    },
    If {
        branches: Vec<(Expr, Vec<Equation>)>,
        otherwise: Option<Vec<Equation>>,
    },
    For {
        indices: Vec<ForIndex>,
        body: Vec<Equation>,
    },
    Connect {
        from: ComponentRef,
        to: ComponentRef,
    },
    When {
        branches: Vec<(Expr, Vec<Equation>)>,
    },
    Call {
        function: ComponentRef,
        args: FunctionArgs,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub struct Statement {
    pub kind: StatementKind,
    pub description: Description,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StatementKind {
    Assign {
        target: ComponentRef,
        value: Expr,
    },
    Call {
        function: ComponentRef,
        args: FunctionArgs,
    },
    /// `(a, , b) := f(x)`
    MultiAssign {
        targets: Vec<Option<Expr>>,
        function: ComponentRef,
        args: FunctionArgs,
    },
    Break,
    Return,
    If {
        branches: Vec<(Expr, Vec<Statement>)>,
        otherwise: Option<Vec<Statement>>,
    },
    For {
        indices: Vec<ForIndex>,
        body: Vec<Statement>,
    },
    While {
        condition: Expr,
        body: Vec<Statement>,
    },
    When {
        branches: Vec<(Expr, Vec<Statement>)>,
    },
}

impl Name {
    /// The name as written, `A.B.C`.
    pub fn dotted(&self) -> String {
        let parts: Vec<&str> = self.parts.iter().map(|p| p.name.as_str()).collect();
        let prefix = if self.global { "." } else { "" };
        format!("{prefix}{}", parts.join("."))
    }
}

impl ClassKind {
    /// The class keyword as written, without purity prefixes: `model`, `operator record`.
    pub fn keyword(self) -> &'static str {
        match self {
            ClassKind::Class => "class",
            ClassKind::Model => "model",
            ClassKind::Record => "record",
            ClassKind::OperatorRecord => "operator record",
            ClassKind::Block => "block",
            ClassKind::Connector => "connector",
            ClassKind::ExpandableConnector => "expandable connector",
            ClassKind::Type => "type",
            ClassKind::Package => "package",
            ClassKind::Function { .. } => "function",
            ClassKind::Operator => "operator",
        }
    }
}

impl ClassDef {
    /// The composition of a long class (with or without `extends`), if it has one.
    pub fn composition(&self) -> Option<&Composition> {
        match &self.body {
            ClassBody::Long { composition, .. } | ClassBody::Extends { composition, .. } => {
                Some(composition)
            }
            _ => None,
        }
    }
}
