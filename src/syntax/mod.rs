//! Stage 1, syntax: source text -> typed AST ([`ast`]) with spans, and back ([`printer`]).
//!
//! Reads: one file's text. Produces: a [`ast::StoredDefinition`] or the syntax errors found,
//! several per file where the parser can recover at the next `;` or `end`.

pub mod ast;
mod build;
mod error;
mod fast;
mod grammar;
pub mod parser;
pub mod printer;
mod recovery;
mod source_map;
pub(crate) mod tokens;

pub use error::{Construct, Expected, Found, SyntaxError, SyntaxErrorKind};
pub use parser::{
    parse, parse_expression, parse_expression_with_pest, parse_fast_only, parse_with_pest,
};
pub use source_map::SourceMap;
