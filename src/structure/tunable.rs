//! Tunable parameters: the parameters a sweep changes between runs of one compiled model.
//! Reads the flat model's parameter bindings; writes only the flags it returns. A swept
//! parameter is tunable, and so is every parameter whose binding (or, without one, start
//! value) reads a tunable one: lowering keeps them as [`Node::Param`] leaves instead of
//! folding their values, and records how the dependent ones and the start values that read
//! them are computed (`Dae::tuned_bindings`, `Dae::tuned_attributes`).
//!
//! [`Node::Param`]: crate::symbolic::Node::Param

use crate::flat::{FlatModel, VarId, Variability};

/// Per flat variable: whether it is tunable when `swept` are.
pub fn tunable_parameters(model: &FlatModel, swept: &[VarId]) -> Vec<bool> {
    let n = model.variables.len();
    let mut readers: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, var) in model.variables.iter().enumerate() {
        if var.variability != Variability::Parameter {
            continue;
        }
        let mut read = Vec::new();
        if let Some(e) = var.binding.as_ref().or(var.attributes.start.as_ref()) {
            e.variables(&mut read);
        }
        for r in read {
            readers[r.0 as usize].push(i);
        }
    }
    let mut tunable = vec![false; n];
    let mut stack: Vec<usize> = swept.iter().map(|v| v.0 as usize).collect();
    while let Some(i) = stack.pop() {
        if i >= n || tunable[i] || model.variables[i].variability != Variability::Parameter {
            continue;
        }
        tunable[i] = true;
        stack.extend(readers[i].iter().copied());
    }
    tunable
}
