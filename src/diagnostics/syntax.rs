//! Words for syntax errors.

use codespan_reporting::diagnostic::{Diagnostic, Label};

use crate::syntax::ast::FileId;
use crate::syntax::tokens::is_keyword;
use crate::syntax::{Construct, Expected, Found, SyntaxError, SyntaxErrorKind};

pub fn syntax_diagnostic(e: &SyntaxError) -> Diagnostic<FileId> {
    let here = |msg: String| Label::primary(e.span.file, e.span.range()).with_message(msg);
    let d = Diagnostic::error().with_code(e.code());
    match &e.kind {
        SyntaxErrorKind::Unexpected {
            expected,
            found,
            context,
        } => {
            let wanted = list(expected);
            let message = match (expected.as_slice(), context) {
                ([Expected::Token(";")], Some(c)) => {
                    format!("expected `;` after {}", construct(*c))
                }
                ([], _) => format!("unexpected {}", found_words(found)),
                (_, Some(c))
                    if !matches!(c, Construct::Expression | Construct::FunctionArguments) =>
                {
                    format!(
                        "expected {wanted} in {}, found {}",
                        construct(*c),
                        found_words(found)
                    )
                }
                _ => format!("expected {wanted}, found {}", found_words(found)),
            };
            let label = if expected.is_empty() {
                "not expected here".to_string()
            } else {
                format!("expected {wanted} here")
            };
            let d = d.with_message(message).with_labels(vec![here(label)]);
            match expected.as_slice() {
                [Expected::Token(";")] => d.with_notes(vec![
                    "every declaration, equation and statement ends with `;`".into(),
                ]),
                _ => d,
            }
        }
        SyntaxErrorKind::EndNameMismatch {
            class,
            end,
            class_span,
        } => d
            .with_message(format!("class `{class}` is closed by `end {end};`"))
            .with_labels(vec![
                here(format!("this should be `{class}`")),
                Label::secondary(class_span.file, class_span.range())
                    .with_message(format!("class `{class}` begins here")),
            ])
            .with_notes(vec![format!("write `end {class};`")]),
        SyntaxErrorKind::UnterminatedString => d
            .with_message("unterminated string: no closing `\"` before the end of the file")
            .with_labels(vec![here("the string begins here".into())]),
        SyntaxErrorKind::UnterminatedQuotedName => d
            .with_message("unterminated quoted name: no closing `'`")
            .with_labels(vec![here("the quoted name begins here".into())])
            .with_notes(vec![
                "a quoted name such as `'flow rate'` ends with `'` on the same line".into(),
            ]),
        SyntaxErrorKind::UnterminatedComment => d
            .with_message("unterminated comment: no closing `*/` before the end of the file")
            .with_labels(vec![here("the comment begins here".into())]),
        SyntaxErrorKind::PowerChain => d
            .with_message("`^` cannot be chained in Modelica")
            .with_labels(vec![here("a second `^`".into())])
            .with_notes(vec!["add parentheses: `(a^b)^c` or `a^(b^c)`".into()]),
        SyntaxErrorKind::RelationChain => d
            .with_message("relations cannot be chained in Modelica")
            .with_labels(vec![here("a second relational operator".into())])
            .with_notes(vec!["write `a < b and b < c`".into()]),
        SyntaxErrorKind::SignAfterOperator { operator, sign } if operator.is_empty() => d
            .with_message(format!("a second sign `{sign}`"))
            .with_labels(vec![here("this sign".into())])
            .with_notes(vec![format!(
                "put the signed operand in parentheses: `-({sign}b)`"
            )]),
        SyntaxErrorKind::SignAfterOperator { operator, sign } => d
            .with_message(format!(
                "a sign `{sign}` cannot follow `{operator}` directly"
            ))
            .with_labels(vec![here("this sign".into())])
            .with_notes(vec![format!(
                "put the signed operand in parentheses: `a {operator} ({sign}b)`"
            )]),
        SyntaxErrorKind::MisplacedNot { after } => d
            .with_message(format!("`not` cannot follow `{after}` directly"))
            .with_labels(vec![here("this `not`".into())])
            .with_notes(vec![format!(
                "put the negated operand in parentheses: `{after} (not b)`"
            )]),
        SyntaxErrorKind::KeywordAsName { keyword } => d
            .with_message(format!(
                "`{keyword}` is a reserved word and cannot be used as a name"
            ))
            .with_labels(vec![here("a name was expected here".into())])
            .with_notes(vec![format!(
                "choose another name, or quote it: `'{keyword}'`"
            )]),
        SyntaxErrorKind::PositionalAfterNamed => d
            .with_message("positional argument after a named argument")
            .with_labels(vec![here("this argument has no name".into())])
            .with_notes(vec![
                "positional arguments come first, named ones after them".into(),
            ]),
        SyntaxErrorKind::ReductionArguments => d
            .with_message("a reduction takes exactly one expression before `for`")
            .with_labels(vec![here("this `for`".into())])
            .with_notes(vec!["write e.g. `sum(x[i] for i in 1:n)`".into()]),
        SyntaxErrorKind::TooDeep => d
            .with_message("the text nests too deeply to be parsed")
            .with_labels(vec![here("nesting limit reached here".into())])
            .with_notes(vec![
                "hydrosim accepts about 750 nested parentheses, or as many nested classes, \
                              if-expressions or equations; split the expression or the class"
                    .into(),
            ]),
        SyntaxErrorKind::BadNumber => d
            .with_message("malformed number: the exponent has no digits")
            .with_labels(vec![here("digits expected after the exponent mark".into())])
            .with_notes(vec!["write e.g. `1e5` or `2.5E-3`".into()]),
        SyntaxErrorKind::WithinNotFirst => d
            .with_message("`within` must come first in the file, before any class")
            .with_labels(vec![here("too late here".into())]),
        SyntaxErrorKind::WrongAssignment {
            in_algorithm: false,
        } => d
            .with_message("`:=` in an equation section")
            .with_labels(vec![here("an equation is written with `=`".into())])
            .with_notes(vec![
                "`:=` assigns in an `algorithm` section; equations state `lhs = rhs`".into(),
            ]),
        SyntaxErrorKind::WrongAssignment { in_algorithm: true } => d
            .with_message("`=` in an algorithm section")
            .with_labels(vec![here("a statement assigns with `:=`".into())])
            .with_notes(vec![
                "write `x := expression;`, or move the line to an `equation` section".into(),
            ]),
        SyntaxErrorKind::FileTooLarge { bytes, limit } => d.with_message(format!(
            "the file has {bytes} bytes; at most {limit} are accepted"
        )),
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
