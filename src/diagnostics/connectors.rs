//! Words for the errors of stream and expandable connectors (spec 15, 9.1.3: E0464-E0467, E0427). Reads the error;
//! changes nothing.

use super::words::Words;
use crate::instantiate::ConnectorFault;

pub(super) fn connector_words(fault: &ConnectorFault) -> Words {
    match fault {
        ConnectorFault::FlowCount {
            connector,
            stream,
            flows,
        } => {
            let found = match flows.as_slice() {
                [] => "no scalar flow variable".to_string(),
                names => format!("{} scalar flow variables ({})", names.len(), names.join(", ")),
            };
            Words::new(format!(
                "the stream connector `{connector}` has {found}, not exactly one"
            ))
            .label(format!("`{stream}` is a stream variable"))
            .note("a connector with a `stream` variable has exactly one scalar `flow` variable, the flow that carries its streams (spec 15.1)")
        }
        ConnectorFault::NotAStream { operator, argument } => Words::new(format!(
            "`{operator}` of {argument}, which is not a stream variable"
        ))
        .label("not a `stream` variable of a connector")
        .note(format!(
            "`{operator}(v)` takes one variable `v` declared with the `stream` prefix in a connector, or an array of them (spec 15.2, 15.3)"
        )),
        ConnectorFault::MixedSet { stream, other } => Words::new(format!(
            "`connect` joins the stream variable `{stream}` to `{other}`, which is not a stream variable"
        ))
        .label("in this connection")
        .note("stream variables connect only to stream variables (spec 9.3)"),
        ConnectorFault::FlowInExpandable { connector, flow } => Words::new(format!(
            "the expandable connector `{connector}` declares the flow variable `{flow}`"
        ))
        .label("a `flow` variable of an expandable connector")
        .note("an expandable connector holds no flow variable of its own; it may hold connectors that have flows (spec 9.1.3)"),
        ConnectorFault::NotInExpandable { name } => Words::new(format!(
            "`{name}` is not an element of its expandable connector: it does not declare it and no `connect` adds it"
        ))
        .label("used here")
        .note("an expandable connector has the elements it declares and those a `connect` adds anywhere in its connection set (spec 9.1.3); an equation alone does not add one"),
    }
}
