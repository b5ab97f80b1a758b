//! Words for syntax errors, grouped by what is wrong (an unexpected token, the text, an
//! operator, a form), one function a group. Reads the error; changes nothing.

use codespan_reporting::diagnostic::Diagnostic;

use super::words::Words;

use crate::syntax::SyntaxErrorKind as K;
use crate::syntax::ast::FileId;
use crate::syntax::tokens::is_keyword;
use crate::syntax::{Construct, Expected, Found, SyntaxError, SyntaxErrorKind};

pub fn syntax_diagnostic(e: &SyntaxError) -> Diagnostic<FileId> {
    let words = match &e.kind {
        K::Unexpected {
            expected,
            found,
            context,
        } => unexpected_words(expected, found, *context),
        K::EndNameMismatch {
            class,
            end,
            class_span,
        } => Words::new(format!("class `{class}` is closed by `end {end};`"))
            .label(format!("this should be `{class}`"))
            .secondary(*class_span, format!("class `{class}` begins here"))
            .note(format!("write `end {class};`")),
        K::UnterminatedString
        | K::UnterminatedQuotedName
        | K::UnterminatedComment
        | K::BadNumber
        | K::TooDeep
        | K::FileTooLarge { .. } => text_words(&e.kind),
        K::PowerChain | K::RelationChain | K::SignAfterOperator { .. } | K::MisplacedNot { .. } => {
            operator_words(&e.kind)
        }
        K::KeywordAsName { .. }
        | K::PositionalAfterNamed
        | K::ReductionArguments
        | K::WithinNotFirst
        | K::WrongAssignment { .. } => form_words(&e.kind),
    };
    words.at(e.code(), e.span)
}

/// A token the grammar does not allow here: what was expected, in which construct.
fn unexpected_words(expected: &[Expected], found: &Found, context: Option<Construct>) -> Words {
    let wanted = list(expected);
    let message = match (expected, context) {
        ([Expected::Token(";")], Some(c)) => format!("expected `;` after {}", construct(c)),
        ([], _) => format!("unexpected {}", found_words(found)),
        (_, Some(c)) if !matches!(c, Construct::Expression | Construct::FunctionArguments) => {
            format!(
                "expected {wanted} in {}, found {}",
                construct(c),
                found_words(found)
            )
        }
        _ => format!("expected {wanted}, found {}", found_words(found)),
    };
    let words = Words::new(message).label(if expected.is_empty() {
        "not expected here".to_string()
    } else {
        format!("expected {wanted} here")
    });
    match expected {
        [Expected::Token(";")] => {
            words.note("every declaration, equation and statement ends with `;`")
        }
        _ => words,
    }
}

/// The text itself cannot be read: an unclosed string, name or comment, a bad number, too
/// deep or too large.
fn text_words(kind: &SyntaxErrorKind) -> Words {
    match kind {
        K::UnterminatedString => {
            Words::new("unterminated string: no closing `\"` before the end of the file")
                .label("the string begins here")
        }
        K::UnterminatedQuotedName => Words::new("unterminated quoted name: no closing `'`")
            .label("the quoted name begins here")
            .note("a quoted name such as `'flow rate'` ends with `'` on the same line"),
        K::UnterminatedComment => {
            Words::new("unterminated comment: no closing `*/` before the end of the file")
                .label("the comment begins here")
        }
        K::BadNumber => Words::new("malformed number: the exponent has no digits")
            .label("digits expected after the exponent mark")
            .note("write e.g. `1e5` or `2.5E-3`"),
        K::TooDeep => Words::new("the text nests too deeply to be parsed")
            .label("nesting limit reached here")
            .note(
                "hydrosim accepts about 750 nested parentheses, or as many nested classes, \
                              if-expressions or equations; split the expression or the class",
            ),
        K::FileTooLarge { bytes, limit } => Words::new(format!(
            "the file has {bytes} bytes; at most {limit} are accepted"
        )),
        _ => unreachable!("syntax_diagnostic sends only text errors here"),
    }
}

/// Operators Modelica does not let follow each other.
fn operator_words(kind: &SyntaxErrorKind) -> Words {
    match kind {
        K::PowerChain => Words::new("`^` cannot be chained in Modelica")
            .label("a second `^`")
            .note("add parentheses: `(a^b)^c` or `a^(b^c)`"),
        K::RelationChain => Words::new("relations cannot be chained in Modelica")
            .label("a second relational operator")
            .note("write `a < b and b < c`"),
        K::SignAfterOperator { operator, sign } if operator.is_empty() => {
            Words::new(format!("a second sign `{sign}`"))
                .label("this sign")
                .note(format!(
                    "put the signed operand in parentheses: `-({sign}b)`"
                ))
        }
        K::SignAfterOperator { operator, sign } => Words::new(format!(
            "a sign `{sign}` cannot follow `{operator}` directly"
        ))
        .label("this sign")
        .note(format!(
            "put the signed operand in parentheses: `a {operator} ({sign}b)`"
        )),
        K::MisplacedNot { after } => Words::new(format!("`not` cannot follow `{after}` directly"))
            .label("this `not`")
            .note(format!(
                "put the negated operand in parentheses: `{after} (not b)`"
            )),
        _ => unreachable!("syntax_diagnostic sends only operator errors here"),
    }
}

/// Well-formed tokens in a form Modelica does not have: a keyword as a name, arguments in
/// the wrong order, `within` late, the wrong assignment sign.
fn form_words(kind: &SyntaxErrorKind) -> Words {
    match kind {
        K::KeywordAsName { keyword } => Words::new(format!(
            "`{keyword}` is a reserved word and cannot be used as a name"
        ))
        .label("a name was expected here")
        .note(format!("choose another name, or quote it: `'{keyword}'`")),
        K::PositionalAfterNamed => Words::new("positional argument after a named argument")
            .label("this argument has no name")
            .note("positional arguments come first, named ones after them"),
        K::ReductionArguments => {
            Words::new("a reduction takes exactly one expression before `for`")
                .label("this `for`")
                .note("write e.g. `sum(x[i] for i in 1:n)`")
        }
        K::WithinNotFirst => Words::new("`within` must come first in the file, before any class")
            .label("too late here"),
        K::WrongAssignment {
            in_algorithm: false,
        } => Words::new("`:=` in an equation section")
            .label("an equation is written with `=`")
            .note("`:=` assigns in an `algorithm` section; equations state `lhs = rhs`"),
        K::WrongAssignment { in_algorithm: true } => Words::new("`=` in an algorithm section")
            .label("a statement assigns with `:=`")
            .note("write `x := expression;`, or move the line to an `equation` section"),
        _ => unreachable!("syntax_diagnostic sends only form errors here"),
    }
}

fn list(expected: &[Expected]) -> String {
    let words: Vec<String> = expected.iter().map(expected_words).collect();
    match words.as_slice() {
        [] => "something else".into(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} or {last}", init.join(", ")),
    }
}

fn expected_words(e: &Expected) -> String {
    match e {
        Expected::Token(t) => format!("`{t}`"),
        Expected::Expression => "an expression".into(),
        Expected::Name => "a name".into(),
        Expected::Element => "a declaration".into(),
        Expected::Equation => "an equation".into(),
        Expected::Statement => "a statement".into(),
    }
}

fn found_words(found: &Found) -> String {
    match found {
        Found::EndOfFile => "the end of the file".into(),
        Found::Token(t) if is_keyword(t) => format!("the keyword `{t}`"),
        Found::Token(t) => format!("`{t}`"),
    }
}

fn construct(c: Construct) -> &'static str {
    match c {
        Construct::ComponentDeclaration => "the component declaration",
        Construct::Modification => "the modification",
        Construct::Equation => "the equation",
        Construct::Statement => "the statement",
        Construct::Import => "the import clause",
        Construct::Extends => "the extends clause",
        Construct::Within => "the within clause",
        Construct::ClassDefinition => "the class definition",
        Construct::ClassHeader => "the class header",
        Construct::Expression => "the expression",
        Construct::FunctionArguments => "the function arguments",
        Construct::Subscripts => "the subscripts",
        Construct::Annotation => "the annotation",
        Construct::ExternalClause => "the external clause",
    }
}
