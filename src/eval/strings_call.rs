//! A call of a function whose `external "C"` clause names a C function of `ModelicaStrings`
//! or `ModelicaInternal` run natively (`strings`, `strings_streams`): the external call's
//! arguments are split into inputs (evaluated) and outputs (plain names of the function's
//! outputs, written by the C function through pointers), the native function runs, and its
//! return value and output arguments are assigned to the function's outputs.
//!
//! Reads the function's body and its locals after the inputs are bound; changes only the
//! outputs' values. An Integer given to an enumeration output (`compare` returns
//! `Modelica.Utilities.Types.Compare`) becomes that enumeration's literal of that index.

use super::class::Body;
use super::error::EvalErrorKind;
use super::machine::{Machine, Role};
use super::types::{self, VarType};
use super::{EvalError, Value, strings};
use crate::syntax::ast::{ComponentRef, Expr, ExprKind, External, Span};

impl Machine<'_> {
    /// Runs the native C function of `ext` and assigns the outputs of `body`.
    pub(super) fn native_external(
        &mut self,
        body: &Body,
        ext: &External,
        span: Span,
    ) -> Result<(), EvalError> {
        let Some(call) = &ext.call else {
            return Ok(());
        };
        let function = call.function.name.clone();
        let mut inputs = Vec::new();
        let mut targets = Vec::new();
        for arg in &call.args {
            match self.output_named(arg) {
                Some(pos) => targets.push(pos),
                None => inputs.push(self.eval(arg)?),
            }
        }
        let failed = |message| EvalErrorKind::ExternalCall {
            function: function.to_string(),
            message,
        };
        let returned =
            strings::call(&function, &inputs).map_err(|m| EvalError::new(failed(m), span))?;
        if let (Some(value), Some(out)) = (returned.value, &call.output) {
            let pos = self.output_of(out).ok_or_else(|| {
                let message = "its result is not assigned to an output".to_string();
                EvalError::new(failed(message), span)
            })?;
            self.assign_output(body, pos, value, span)?;
        }
        for (pos, value) in targets.into_iter().zip(returned.outputs) {
            self.assign_output(body, pos, value, span)?;
        }
        Ok(())
    }

    /// The local an argument names when it is a plain name of an output.
    fn output_named(&self, arg: &Expr) -> Option<usize> {
        match &arg.kind {
            ExprKind::Ref(r) => self.output_of(r),
            _ => None,
        }
    }

    fn output_of(&self, r: &ComponentRef) -> Option<usize> {
        let plain = r.parts.len() == 1 && r.parts[0].subscripts.is_empty();
        let pos = self.local_of(r).filter(|_| plain)?;
        (self.locals[pos].role == Role::Output).then_some(pos)
    }

    /// Sets output `pos` to `value`, converted to the output's type.
    fn assign_output(
        &mut self,
        body: &Body,
        pos: usize,
        value: Value,
        span: Span,
    ) -> Result<(), EvalError> {
        let d = &body.decls[pos];
        let value = match (&self.locals[pos].ty, &value) {
            (VarType::Enum, Value::Integer(i)) => {
                let type_name = d.type_name.dotted();
                let literals = types::enum_literals(self.env, d.scope, &type_name);
                let literal = usize::try_from(*i - 1)
                    .ok()
                    .and_then(|k| literals?.get(k).cloned());
                match literal {
                    Some(literal) => Value::Enum {
                        type_name,
                        index: *i as u32,
                        literal,
                    },
                    None => value,
                }
            }
            _ => value,
        };
        let what = || format!("`{}` of `{}`", d.name, body.name);
        let value = types::coerce(&self.locals[pos].ty, value, what)
            .map_err(|k| EvalError::new(k, span))?;
        self.locals[pos].value = Some(value);
        Ok(())
    }
}
