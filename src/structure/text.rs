//! Expressions of the DAE as Modelica text, with flat variable names, for `--emit blt` and
//! error messages. Reads only.

use super::dae::Dae;
use crate::flat::FlatModel;
use crate::symbolic::{ExprId, to_text};

pub fn expr_text(dae: &Dae, model: &FlatModel, e: ExprId) -> String {
    to_text(&dae.graph, e, &|v| model.variable(v).name.clone())
}

/// A residual as an equation: `0 = r`.
pub fn equation_text(dae: &Dae, model: &FlatModel, residual: ExprId) -> String {
    format!("0 = {}", expr_text(dae, model, residual))
}
