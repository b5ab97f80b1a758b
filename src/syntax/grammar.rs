//! The pest parser generated from `grammar/modelica.pest`; nothing else lives here, because
//! pest's derive defines `Rule` in the module it expands in.

#[derive(pest_derive::Parser)]
#[grammar = "grammar/modelica.pest"]
pub(crate) struct ModelicaParser;
