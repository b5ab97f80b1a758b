//! External objects (spec 12.9.7), the tables of the Modelica Standard Library: a component
//! whose class `extends ExternalObject` is an Integer handle (see `types`), and its binding,
//! the call of the class's `constructor`, is evaluated when compiling: the table is built
//! natively (`eval::tables`) and the handle becomes the parameter's value. Reads the
//! instance tree; records the handles as structural values.

use crate::flat::ScalarType;
use crate::library::ClassId;
use crate::syntax::ast::Name;

use super::Instantiator;
use super::expr::Locals;
use super::tree::{InstanceId, InstanceKind};

impl Instantiator<'_> {
    /// Builds every external object whose binding calls its constructor; an argument not
    /// known when compiling is an error naming it.
    pub(crate) fn construct_external_objects(&mut self) {
        for k in 0..self.tree.instances.len() {
            let id = InstanceId(k as u32);
            let instance = self.instance(id);
            if !matches!(instance.kind, InstanceKind::Scalar(ScalarType::Integer)) {
                continue;
            }
            let Some(value) = instance.modifier.value.clone() else {
                continue;
            };
            let known = self.structural_values.borrow().contains_key(&id);
            if known || !value.field.is_empty() {
                continue;
            }
            if !self.calls_external_object(value.expr, value.scope) {
                continue;
            }
            let what = "an external object (a table)";
            // A failed construction is reported once; handle 0 (no table) then stands, so
            // the constructor call is not translated as an equation too.
            let v = self.structural(value.expr, value.scope, &Locals::default(), what);
            let handle = v.unwrap_or(crate::eval::Value::Integer(0));
            self.structural_values.borrow_mut().insert(id, handle);
        }
    }

    /// Whether `base`, written in `class`, names the predefined `ExternalObject` (no class
    /// of that name being found): such an `extends` is not an unknown name.
    pub(crate) fn is_predefined_external_object(&self, class: ClassId, base: &Name) -> bool {
        base.parts.len() == 1
            && base.parts[0].name == "ExternalObject"
            && self.lookup.base_class(class, base).is_none()
    }
}
