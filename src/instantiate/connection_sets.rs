//! Connection sets (spec 9.2): the elements `connect`s join, grouped with petgraph's
//! union-find. One type for both users: connect.rs builds the model's sets once from every
//! join, keeps them in `Instantiator::connections` and turns them into equations;
//! balance.rs reads the same joins and forms the sets of a subtree's joins alone
//! ([`ConnectionSets::among`]) to count a component's connection equations.
//!
//! Reads joins only; changes nothing outside itself.

use std::collections::BTreeMap;

use petgraph::unionfind::UnionFind;

use crate::flat::VarId;
use crate::syntax::ast::Span;

use super::tree::InstanceId;

/// One participant of a connection set: a variable, taken from inside or outside.
pub(crate) type Element = (VarId, bool);

/// Two elements a `connect` written in instance `scope` (at `span`) joins.
#[derive(Clone, Copy)]
pub(crate) struct Join {
    pub scope: InstanceId,
    pub a: Element,
    pub b: Element,
    pub span: Span,
}

/// One connection set: its elements in the order they first appear in a join, and the first
/// join that reaches it.
pub(crate) struct ConnectionSet<'s> {
    pub first_join: &'s Join,
    pub elements: Vec<Element>,
}

/// The joins, their elements numbered in order of first appearance, and the union-find over
/// those numbers.
#[derive(Default)]
pub(crate) struct ConnectionSets {
    joins: Vec<Join>,
    index: BTreeMap<Element, usize>,
    elements: Vec<Element>,
    /// Per join, the numbers of its two elements.
    pairs: Vec<(usize, usize)>,
    sets: UnionFind<usize>,
}

impl ConnectionSets {
    /// The sets the given joins form, and nothing else.
    pub(crate) fn of(joins: Vec<Join>) -> ConnectionSets {
        let mut index = BTreeMap::new();
        let mut elements = Vec::new();
        let mut pairs = Vec::new();
        for join in &joins {
            let a = number(&mut index, &mut elements, join.a);
            let b = number(&mut index, &mut elements, join.b);
            pairs.push((a, b));
        }
        let mut sets = UnionFind::new(elements.len());
        for &(a, b) in &pairs {
            sets.union(a, b);
        }
        ConnectionSets {
            joins,
            index,
            elements,
            pairs,
            sets,
        }
    }

    /// The sets the joins at these positions form alone.
    pub(crate) fn among(&self, joins: &[usize]) -> ConnectionSets {
        ConnectionSets::of(joins.iter().map(|&k| self.joins[k]).collect())
    }

    /// Every join, in the order the `connect`s were read.
    pub(crate) fn joins(&self) -> &[Join] {
        &self.joins
    }

    /// Whether a join reaches this element.
    pub(crate) fn contains(&self, element: &Element) -> bool {
        self.index.contains_key(element)
    }

    /// Every set, in the order of the first join that reaches it.
    pub(crate) fn sets(&self) -> Vec<ConnectionSet<'_>> {
        let mut members: BTreeMap<usize, Vec<Element>> = BTreeMap::new();
        for (k, &element) in self.elements.iter().enumerate() {
            members.entry(self.sets.find(k)).or_default().push(element);
        }
        let mut sets = Vec::new();
        for (join, &(a, _)) in self.joins.iter().zip(&self.pairs) {
            if let Some(elements) = members.remove(&self.sets.find(a)) {
                sets.push(ConnectionSet {
                    first_join: join,
                    elements,
                });
            }
        }
        sets
    }
}

fn number(
    index: &mut BTreeMap<Element, usize>,
    elements: &mut Vec<Element>,
    element: Element,
) -> usize {
    *index.entry(element).or_insert_with(|| {
        elements.push(element);
        elements.len() - 1
    })
}
