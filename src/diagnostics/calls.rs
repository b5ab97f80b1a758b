//! Words for the arguments of a call that do not fit the function's inputs (E0460-E0463,
//! spec 12.4.1). Reads the error; changes nothing.

use super::instantiate::did_you_mean;
use super::words::Words;
use crate::instantiate::InstErrorKind as K;

pub(super) fn call_words(kind: &K) -> Words {
    match kind {
        K::UnknownArgument {
            function,
            name,
            suggestions,
        } => Words::new(format!("`{function}` has no input named `{name}`"))
            .label("this named argument")
            .notes(did_you_mean(suggestions)),
        K::DuplicateArgument { function, name } => Words::new(format!(
            "the input `{name}` of `{function}` is given two arguments"
        ))
        .label("given again here")
        .note("each input takes one argument, by position or by name (spec 12.4.1)"),
        K::MissingArguments { function, missing } => {
            let names: Vec<String> = missing.iter().map(|n| format!("`{n}`")).collect();
            let (noun, verb) = if missing.len() == 1 {
                ("input", "has")
            } else {
                ("inputs", "have")
            };
            Words::new(format!(
                "this call of `{function}` gives no argument for the {noun} {}",
                names.join(", ")
            ))
            .label("this call")
            .note(format!("the {noun} {verb} no default value (spec 12.4.1)"))
        }
        K::TooManyArguments {
            function,
            given,
            inputs,
        } => Words::new(format!(
            "`{function}` takes {inputs} input{}, but this call gives {given} positional arguments",
            if *inputs == 1 { "" } else { "s" }
        ))
        .label("this call"),
        _ => unreachable!("instantiate_diagnostic sends only call errors here"),
    }
}
