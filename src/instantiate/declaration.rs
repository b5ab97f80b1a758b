//! One component declaration -> its instances: the type, the array dimensions, the
//! prefixes and the modifier of each element, checked against the depth and size limits
//! (an error recorded instead of instances when a limit is passed or the type or size
//! cannot be found); an array of size 0 has no instances and is only recorded with its
//! dimensions. Called by the instance tree (`tree`) for each declaration.
//!
//! Reads the library through the instantiator's lookups; adds instances to the arena.

use std::collections::BTreeMap;

use crate::library::ClassId;
use crate::syntax::ast::{ComponentClause, ComponentDecl, Subscript, TypePrefix};

use super::Instantiator;
use super::error::InstErrorKind;
use super::modifier::{Modifier, Scope};
use super::tree::{
    Instance, InstanceId, InstanceKind, MAX_DEPTH, MAX_INSTANCES, indices, subscript_text,
};

/// A declaration's dimensions: all of them (its own, then its short type's), and its short
/// type's alone.
type Dimensions = (Vec<usize>, Vec<usize>);

/// A declaration resolved: what each of its elements is made from.
struct Declared<'a, 'd> {
    parent: InstanceId,
    /// The class the declaration is written in.
    class: ClassId,
    clause: &'a ComponentClause,
    decl: &'a ComponentDecl,
    kind: InstanceKind,
    dims: Vec<usize>,
    /// The trailing dimensions of `dims` that the short type definitions of the type give.
    type_dims: Vec<usize>,
    prefix: TypePrefix,
    description: &'d str,
    modifier: Modifier<'a>,
}

impl<'a> Instantiator<'a> {
    /// The instances of `decl` (one per array element) under `parent`, with `modifier`.
    pub(crate) fn component(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
        decl: &'a ComponentDecl,
        modifier: Modifier<'a>,
    ) {
        if self.too_deep(parent, decl) {
            return;
        }
        let Some((kind, (dims, type_dims), modifier)) =
            self.shape(parent, class, clause, decl, modifier)
        else {
            // Already reported; uses of the component would only repeat it.
            self.tree.broken.push((parent, decl.name.name.to_string()));
            return;
        };
        if self.too_large(&dims, decl) {
            self.tree.broken.push((parent, decl.name.name.to_string()));
            return;
        }
        if dims.contains(&0) {
            let key = (parent, decl.name.name.to_string());
            self.tree.empty_arrays.insert(key, dims);
            return;
        }
        let description: String = decl
            .description
            .strings
            .iter()
            .map(|s| s.raw.as_str())
            .collect();
        let mut declared = Declared {
            parent,
            class,
            clause,
            decl,
            kind,
            prefix: self.component_prefix(parent, class, clause),
            dims,
            type_dims,
            description: &description,
            modifier,
        };
        for index in indices(&declared.dims) {
            self.array_element(&mut declared, &index);
        }
    }

    /// Whether `parent` is nested as deep as allowed (then reported at `decl`).
    fn too_deep(&mut self, parent: InstanceId, decl: &ComponentDecl) -> bool {
        if self.depth(parent) < MAX_DEPTH {
            return false;
        }
        let path = self.instance(parent).path.clone();
        let limit = MAX_DEPTH;
        self.error(InstErrorKind::TooDeep { path, limit }, decl.span);
        true
    }

    /// The declaration's type, dimensions (its own followed by its type's, and the type's
    /// alone) and modifier (a class override's modifier merged in); `None` when the type or
    /// a dimension cannot be found (reported).
    fn shape(
        &mut self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
        decl: &'a ComponentDecl,
        modifier: Modifier<'a>,
    ) -> Option<(InstanceKind, Dimensions, Modifier<'a>)> {
        let subscripts: Vec<&Subscript> =
            clause.subscripts.iter().chain(&decl.subscripts).collect();
        let kind = self.type_of(parent, class, clause);
        let modifier = match self.override_modifier(parent, &clause.type_name) {
            Some(redeclared) => modifier.merged_over(redeclared),
            None => modifier,
        };
        let scope = Scope {
            instance: Some(parent),
            class,
        };
        let own = (parent, decl.name.name.as_str());
        let binding = modifier.value.as_ref();
        let type_dims = self.short_type_dims(parent, class, clause, decl.span);
        let mut dims = self.dimensions(own, &subscripts, binding, scope, decl.span)?;
        let type_dims = type_dims?;
        dims.extend_from_slice(&type_dims);
        Some((kind?, (dims, type_dims), modifier))
    }

    /// Whether the declaration's elements would pass the instance limit (then reported).
    fn too_large(&mut self, dims: &[usize], decl: &ComponentDecl) -> bool {
        let elements = dims.iter().product::<usize>() as u128;
        let size = self.tree.instances.len() as u128 + elements;
        if size <= MAX_INSTANCES as u128 {
            return false;
        }
        let what = "the model".to_string();
        let limit = MAX_INSTANCES;
        self.error(InstErrorKind::TooLarge { what, size, limit }, decl.span);
        true
    }

    /// The prefixes of the declaration combined with its parent's; without a causality of
    /// its own, the short class's (`connector RealInput = input Real;`, spec 4.5.1).
    fn component_prefix(
        &self,
        parent: InstanceId,
        class: ClassId,
        clause: &'a ComponentClause,
    ) -> TypePrefix {
        let mut prefix = self.effective_prefix(parent, clause.prefix);
        if prefix.causality.is_none() {
            prefix.causality = self.short_class_causality(parent, class, clause);
        }
        prefix
    }

    /// One element of the declaration (`index` empty for a scalar component): its instance,
    /// with its share of the modifier; a composite one filled with its class's contents.
    /// A scalar component (its one element) takes the declaration's modifier whole, as
    /// `modifier_for_element` would copy it.
    fn array_element(&mut self, d: &mut Declared<'a, '_>, index: &[usize]) {
        let name = format!("{}{}", d.decl.name.name, subscript_text(index));
        let path = self.child_path(d.parent, &name);
        let element_modifier = match index.is_empty() {
            true => std::mem::take(&mut d.modifier),
            false => self.modifier_for_element(&d.modifier, index, &d.dims),
        };
        let instance = Instance {
            name,
            path,
            parent: Some(d.parent),
            kind: d.kind.clone(),
            prefix: d.prefix,
            modifier: Modifier::default(),
            children: Vec::new(),
            by_name: BTreeMap::new(),
            equations: Vec::new(),
            class_overrides: Vec::new(),
            description: d.description.to_string(),
            span: d.decl.span,
            declared_in: Some(d.class),
            package: match d.kind {
                InstanceKind::Composite { .. } => {
                    self.type_package(d.parent, d.class, &d.clause.type_name)
                }
                InstanceKind::Scalar(_) => None,
            },
        };
        match d.kind {
            InstanceKind::Scalar(_) => {
                let type_index = &index[index.len() - d.type_dims.len()..];
                let shape = (type_index, d.type_dims.as_slice());
                let type_modifier = self.type_modifier(d.parent, d.class, d.clause, shape);
                let child = self.add_instance(instance);
                self.tree.instances[child.0 as usize].modifier =
                    element_modifier.merged_over(type_modifier);
            }
            InstanceKind::Composite { class, .. } => {
                let mut m = element_modifier;
                self.spread_record_value(class, &mut m);
                let child = self.add_instance(instance);
                self.fill(child, class, m, &mut Vec::new());
            }
        }
    }
}
