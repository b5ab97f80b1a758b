//! The starting value of a record variable of a function whose record has fields without
//! defaults (spec 12.4.4: an output assigned field by field, `o.r := R(x); o.c := 3 * x;`):
//! each field its binding where the record gives one, else the default of its type (0,
//! false, ""), nested records the same way. A record constructor call without arguments
//! (every field with a default) is tried first by the caller.
//!
//! Reads the record's class through the [`Env`](super::Env); evaluates constant bindings.

use crate::syntax::ast::ClassDef;

use super::class;
use super::machine::Machine;
use super::types;
use super::{ScopeId, Value};

/// How deep records nest in a starting value.
const MAX_NESTING: usize = 32;

impl Machine<'_> {
    /// The starting value of a record of class `def` (looked up in `scope`); `None` when a
    /// field is an array or its type is not known.
    pub(crate) fn record_skeleton(
        &mut self,
        def: &ClassDef,
        scope: ScopeId,
        depth: usize,
    ) -> Option<Value> {
        if depth > MAX_NESTING {
            return None;
        }
        let env = self.env;
        let body = class::body_of(env, def, scope, def.name.name.to_string(), true).ok()?;
        let mut fields = Vec::new();
        for d in &body.decls {
            if !d.dims.is_empty() {
                return None;
            }
            let resolved = types::resolve(env, d.scope, d.type_name);
            let value = match (resolved.record, d.binding) {
                (Some((inner, s)), _) => self.record_skeleton(inner, s, depth + 1)?,
                (None, Some(binding)) => {
                    let outer = std::mem::replace(&mut self.scope, d.scope);
                    let v = self.eval(binding).ok();
                    self.scope = outer;
                    v.or_else(|| types::default_element(&resolved.ty))?
                }
                (None, None) => types::default_element(&resolved.ty)?,
            };
            fields.push((d.name.to_string(), value));
        }
        Some(Value::Record {
            type_name: body.name,
            fields,
        })
    }
}
