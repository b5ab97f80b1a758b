//! Augmentation of expandable connectors (spec 9.1.3). The expandable connectors joined by
//! `connect` (directly, or as sub-buses of joined buses) form bus sets; the elements of
//! every member of a set are the union of the elements its members declare and of the
//! elements named in a `connect` with something that is not itself an added element
//! (`connect(sensor.y, bus.x)`). An added element takes the type and sizes of what it is
//! connected to; `bus.x[3]` makes `x` an array up to the largest index used. The elements a
//! member lacks become instances of the tree (copies of the declaration or of the connected
//! component, without its values and with no causality of their own), so `connect`s and
//! equations anywhere in the model find them; the ones nothing reaches are dropped later as
//! not present (`expandable_absent`).
//!
//! Runs after the instance tree is built and before the flat variables are made. Reads the
//! `connect` equations as written; adds instances to the tree. Errors met on the way are
//! dropped: the equations are translated afterwards and report them there.

use std::collections::BTreeMap;

use petgraph::unionfind::UnionFind;

use crate::eval::Value;
use crate::syntax::ast::{self, ClassKind, ComponentRef, Span, Subscript};

use super::Instantiator;
use super::expr::Locals;
use super::modifier::{Modifier, Scope};
use super::resolve::Selection;
use super::tree::{Instance, InstanceId, InstanceKind};

/// Rounds of augmentation: a round's new sub-buses join their sets in the next one.
const MAX_ROUNDS: usize = 8;

/// One side of a `connect`: instances that exist, or an element a bus does not have yet,
/// with its subscripts (`bus.x[3]`).
pub(super) enum Side {
    Present(Selection),
    Added {
        bus: InstanceId,
        name: String,
        index: Option<Vec<usize>>,
    },
}

pub(super) struct WrittenConnect {
    pub(super) scope: InstanceId,
    pub(super) a: Side,
    pub(super) b: Side,
    span: Span,
}

/// What the copies of one element of a bus set are made from: per instance of the element,
/// its subscripts (`""` or `"[2,1]"`) and the instance to copy.
#[derive(Clone)]
struct Template {
    parts: Vec<(String, InstanceId)>,
    span: Span,
    /// For an element added by subscripted connects: the largest index per dimension.
    indexed: Option<Vec<usize>>,
}

impl<'a> Instantiator<'a> {
    /// Adds to every expandable connector the elements of its bus set it lacks.
    pub(crate) fn augment_expandable_connectors(&mut self) {
        let any = (0..self.tree.instances.len()).any(|k| self.is_bus(InstanceId(k as u32)));
        if !any {
            return;
        }
        let (errors, uses) = (self.errors.len(), self.structural_uses.len());
        let mut connects = self.written_connects();
        for _ in 0..MAX_ROUNDS {
            let groups = self.bus_sets(&connects);
            if !self.complete_bus_sets(&connects, &groups) {
                break;
            }
            connects = self.written_connects();
        }
        self.deduce_bus_causalities(&connects);
        self.errors.truncate(errors);
        self.structural_uses.truncate(uses);
    }

    /// Whether an instance is an expandable connector.
    pub(crate) fn is_bus(&self, id: InstanceId) -> bool {
        let InstanceKind::Composite { class, .. } = self.instance(id).kind else {
            return false;
        };
        (self.library.def(class)).is_some_and(|d| d.kind == ClassKind::ExpandableConnector)
    }

    /// Every `connect` of the tree whose sides resolve, `for` loops unrolled and every
    /// branch of an `if` read.
    pub(super) fn written_connects(&mut self) -> Vec<WrittenConnect> {
        let mut out = Vec::new();
        for (scope, e) in self.written_equations() {
            self.connects_in(e, scope, &Locals::default(), &mut out);
        }
        out
    }

    fn connects_in(
        &mut self,
        e: &'a ast::Equation,
        scope: Scope,
        locals: &Locals,
        out: &mut Vec<WrittenConnect>,
    ) {
        match &e.kind {
            ast::EquationKind::Connect { from, to } => {
                let Some(at) = scope.instance else { return };
                let a = self.bus_side(at, from, scope, locals);
                let b = self.bus_side(at, to, scope, locals);
                if let (Some(a), Some(b)) = (a, b) {
                    let span = e.span;
                    out.push(WrittenConnect {
                        scope: at,
                        a,
                        b,
                        span,
                    });
                }
            }
            ast::EquationKind::For { indices, body } => {
                self.connects_in_for(indices, body, scope, locals, out)
            }
            ast::EquationKind::If {
                branches,
                otherwise,
            } => {
                let bodies = branches.iter().map(|(_, b)| b).chain(otherwise);
                for b in bodies.flatten() {
                    self.connects_in(b, scope, locals, out);
                }
            }
            _ => {}
        }
    }

    fn connects_in_for(
        &mut self,
        indices: &'a [ast::ForIndex],
        body: &'a [ast::Equation],
        scope: Scope,
        locals: &Locals,
        out: &mut Vec<WrittenConnect>,
    ) {
        let Some((first, rest)) = indices.split_first() else {
            body.iter()
                .for_each(|b| self.connects_in(b, scope, locals, out));
            return;
        };
        let Some(range) = &first.range else { return };
        if self.range_within_limit(range, scope, locals).is_none() {
            return;
        }
        let Some(values) = self.integer_values(range, scope, locals) else {
            return;
        };
        for v in values {
            let inner = locals.with(&first.name.name, v);
            self.connects_in_for(rest, body, scope, &inner, out);
        }
    }

    /// A side of a `connect`: what it selects, or the element it adds to a bus (its last
    /// part, absent from one expandable connector).
    fn bus_side(
        &mut self,
        start: InstanceId,
        r: &'a ComponentRef,
        scope: Scope,
        locals: &Locals,
    ) -> Option<Side> {
        let mut current = Selection {
            dims: Vec::new(),
            ids: vec![start],
        };
        for (k, part) in r.parts.iter().enumerate() {
            let mut next = Selection {
                dims: Vec::new(),
                ids: Vec::new(),
            };
            for &id in &current.ids {
                let elements = self.children_named(id, &part.ident.name);
                if !elements.exists() {
                    let last = k + 1 == r.parts.len();
                    if !(last && current.ids.len() == 1 && self.is_bus(id)) {
                        return None;
                    }
                    let index = self.added_index(&part.subscripts, scope, locals)?;
                    let name = part.ident.name.to_string();
                    return Some(Side::Added {
                        bus: id,
                        name,
                        index,
                    });
                }
                let picked =
                    self.subscript(elements, &part.subscripts, scope, locals, part.ident.span)?;
                next.dims = picked.dims;
                next.ids.extend(picked.ids);
            }
            current = Selection {
                dims: [current.dims, next.dims].concat(),
                ids: next.ids,
            };
        }
        Some(Side::Present(current))
    }

    /// The subscripts of an added element: none, or positive Integers known now.
    fn added_index(
        &mut self,
        subscripts: &'a [Subscript],
        scope: Scope,
        locals: &Locals,
    ) -> Option<Option<Vec<usize>>> {
        if subscripts.is_empty() {
            return Some(None);
        }
        let mut index = Vec::new();
        for s in subscripts {
            let Subscript::Expr(e) = s else { return None };
            match self.structural(e, scope, locals, "a subscript")? {
                Value::Integer(i) if i >= 1 => index.push(usize::try_from(i).ok()?),
                _ => return None,
            }
        }
        Some(Some(index))
    }

    /// The bus sets: expandable connectors joined by a `connect`, and the sub-buses of
    /// the same name of joined buses; each set in the order of its first member.
    fn bus_sets(&self, connects: &[WrittenConnect]) -> Vec<Vec<InstanceId>> {
        let buses: Vec<InstanceId> = (0..self.tree.instances.len())
            .map(|k| InstanceId(k as u32))
            .filter(|&id| self.is_bus(id))
            .collect();
        let number: BTreeMap<InstanceId, usize> =
            buses.iter().enumerate().map(|(k, &id)| (id, k)).collect();
        let mut sets = UnionFind::new(buses.len());
        for c in connects {
            let (Side::Present(a), Side::Present(b)) = (&c.a, &c.b) else {
                continue;
            };
            for (x, y) in a.ids.iter().zip(&b.ids) {
                if let (Some(&x), Some(&y)) = (number.get(x), number.get(y)) {
                    sets.union(x, y);
                }
            }
        }
        while self.join_sub_buses(&buses, &number, &mut sets) {}
        let mut groups: BTreeMap<usize, Vec<InstanceId>> = BTreeMap::new();
        for (k, &id) in buses.iter().enumerate() {
            groups.entry(sets.find(k)).or_default().push(id);
        }
        let mut ordered: Vec<Vec<InstanceId>> = groups.into_values().collect();
        ordered.sort_by_key(|g| g[0]);
        ordered
    }

    /// Joins the sub-buses of the same name of the members of each set; whether any set
    /// grew.
    fn join_sub_buses(
        &self,
        buses: &[InstanceId],
        number: &BTreeMap<InstanceId, usize>,
        sets: &mut UnionFind<usize>,
    ) -> bool {
        let mut first: BTreeMap<(usize, &str), usize> = BTreeMap::new();
        let mut grew = false;
        for (k, &bus) in buses.iter().enumerate() {
            let root = sets.find(k);
            for &child in &self.instance(bus).children {
                let Some(&c) = number.get(&child) else {
                    continue;
                };
                let name = self.instance(child).name.as_str();
                let other = *first.entry((root, name)).or_insert(c);
                grew |= sets.union(other, c);
            }
        }
        grew
    }

    /// Gives every member of each bus set the elements of the set it lacks; whether any
    /// instance was added.
    fn complete_bus_sets(
        &mut self,
        connects: &[WrittenConnect],
        groups: &[Vec<InstanceId>],
    ) -> bool {
        let group_of: BTreeMap<InstanceId, usize> = (groups.iter().enumerate())
            .flat_map(|(k, g)| g.iter().map(move |&id| (id, k)))
            .collect();
        let mut tables: Vec<BTreeMap<String, Template>> = groups
            .iter()
            .map(|members| self.declared_elements(members))
            .collect();
        for c in connects {
            for (added, other) in [(&c.a, &c.b), (&c.b, &c.a)] {
                let (Side::Added { bus, name, index }, Side::Present(other)) = (added, other)
                else {
                    continue;
                };
                let table = &mut tables[group_of[bus]];
                add_connected(table, name, index.as_deref(), other, c.span);
            }
        }
        let mut added = false;
        for (members, table) in groups.iter().zip(tables) {
            for (name, template) in table {
                for &member in members {
                    if self.instance(member).by_name.contains_key(&name) {
                        continue;
                    }
                    for (suffix, source) in template_parts(&template) {
                        self.copy_element(source, member, format!("{name}{suffix}"), template.span);
                        added = true;
                    }
                }
            }
        }
        added
    }

    /// The elements the members of one bus set have, by name, the first member's first.
    fn declared_elements(&self, members: &[InstanceId]) -> BTreeMap<String, Template> {
        let mut table = BTreeMap::new();
        for &member in members {
            for (name, ids) in &self.instance(member).by_name {
                table.entry(name.clone()).or_insert_with(|| Template {
                    parts: (ids.iter())
                        .map(|&c| (self.instance(c).name[name.len()..].to_string(), c))
                        .collect(),
                    span: self.instance(member).span,
                    indexed: None,
                });
            }
        }
        table
    }

    /// A copy of instance `source` and its elements as element `name` of bus `parent`:
    /// the same kind and prefixes but no causality of its own, no values, no equations.
    fn copy_element(&mut self, source: InstanceId, parent: InstanceId, name: String, span: Span) {
        let copied = self.copy_instance(source, parent, name, span);
        self.tree.instances[copied.0 as usize].prefix.causality = None;
    }

    fn copy_instance(
        &mut self,
        source: InstanceId,
        parent: InstanceId,
        name: String,
        span: Span,
    ) -> InstanceId {
        let s = self.instance(source).clone();
        let owner = self.instance(parent);
        let declared_in = match owner.kind {
            InstanceKind::Composite { class, .. } => Some(class),
            InstanceKind::Scalar(_) => s.declared_in,
        };
        let path = format!("{}.{name}", owner.path);
        let id = self.add_instance(Instance {
            path,
            name,
            parent: Some(parent),
            kind: s.kind,
            prefix: s.prefix,
            modifier: Modifier::default(),
            children: Vec::new(),
            by_name: Default::default(),
            equations: Vec::new(),
            class_overrides: s.class_overrides,
            description: s.description,
            span,
            declared_in,
            package: s.package,
        });
        for child in s.children {
            let child_name = self.instance(child).name.clone();
            self.copy_instance(child, id, child_name, span);
        }
        id
    }
}

/// Records in a bus set's table the element a `connect` adds: made like `other`, whole or
/// (subscripted) as the element of an array up to the largest index used.
fn add_connected(
    table: &mut BTreeMap<String, Template>,
    name: &str,
    index: Option<&[usize]>,
    other: &Selection,
    span: Span,
) {
    let Some(index) = index else {
        if !table.contains_key(name) {
            let parts = if other.dims.is_empty() {
                other.ids.iter().map(|&id| (String::new(), id)).collect()
            } else {
                let suffixes = subscript_suffixes(&other.dims);
                suffixes
                    .into_iter()
                    .zip(other.ids.iter().copied())
                    .collect()
            };
            let indexed = None;
            table.insert(
                name.to_string(),
                Template {
                    parts,
                    span,
                    indexed,
                },
            );
        }
        return;
    };
    let [source] = other.ids[..] else { return };
    let entry = table.entry(name.to_string()).or_insert_with(|| Template {
        parts: vec![(String::new(), source)],
        span,
        indexed: Some(vec![0; index.len()]),
    });
    if let Some(max) = &mut entry.indexed
        && max.len() == index.len()
    {
        max.iter_mut()
            .zip(index)
            .for_each(|(m, &i)| *m = (*m).max(i));
    }
}

/// The parts of a template, an indexed one expanded to every index up to its largest.
fn template_parts(template: &Template) -> Vec<(String, InstanceId)> {
    match &template.indexed {
        None => template.parts.clone(),
        Some(max) => {
            let source = template.parts[0].1;
            let suffixes = subscript_suffixes(max);
            suffixes.into_iter().map(|s| (s, source)).collect()
        }
    }
}

/// `[1,1]`, `[1,2]`, ... for every index of an array of these sizes, in row-major order.
fn subscript_suffixes(dims: &[usize]) -> Vec<String> {
    let mut indices: Vec<Vec<usize>> = vec![Vec::new()];
    for &size in dims {
        indices = indices
            .into_iter()
            .flat_map(|prefix| (1..=size).map(move |i| [prefix.clone(), vec![i]].concat()))
            .collect();
    }
    indices
        .into_iter()
        .map(|index| {
            let text: Vec<String> = index.iter().map(usize::to_string).collect();
            format!("[{}]", text.join(","))
        })
        .collect()
}
