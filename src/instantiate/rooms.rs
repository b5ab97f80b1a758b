//! The three rooms of an [`Instantiator`](super::Instantiator), by what they hold: the
//! instance tree being built, the flat model being written, and the `connect` wiring. Plain
//! data; the passes in the sibling modules fill and read them.

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};

use super::records::Fields;
use super::tree::{Instance, InstanceId};
use super::{connection_sets, dimensions, equations, expr, inner_outer, overconstrained, stream};
use crate::flat::{FlatModel, VarId};
use crate::library::ClassId;
use crate::syntax::ast::{self, Span};

/// The instance tree: every instance, its flat variable, and what could not be or is not
/// instantiated.
#[derive(Default)]
pub(crate) struct InstanceTree<'a> {
    pub(crate) instances: Vec<Instance<'a>>,
    /// The flat variable of each scalar instance, indexed like `instances`.
    pub(crate) var_of: Vec<Option<VarId>>,
    /// Components that could not be instantiated (error reported), by enclosing instance.
    pub(crate) broken: Vec<(InstanceId, String)>,
    /// Arrays with a size 0 (spec 10.1: `u[nu]` with `nu = 0`), by enclosing instance, with
    /// their dimensions: no instances, but a name (`size(u, 1)` is 0, `sum(u)` is 0).
    pub(crate) empty_arrays: BTreeMap<(InstanceId, String), Vec<usize>>,
    /// The declaration whose array sizes are being evaluated (`dimensions`).
    pub(crate) declaring: Option<dimensions::Declaring>,
    /// Conditional components whose condition is false, by enclosing instance, with their
    /// declaration: `connect` equations that reach them are dropped (spec 4.4.5).
    pub(crate) disabled: Vec<(InstanceId, String, Span)>,
    /// Components declared `inner`, by enclosing instance.
    pub(crate) inners: BTreeSet<(InstanceId, String)>,
    /// Components declared `outer`, by enclosing instance: no instances, names that refer
    /// to an `inner` further out.
    pub(crate) outers: BTreeMap<(InstanceId, String), inner_outer::Outer<'a>>,
    /// Each component's declaration, by enclosing instance and name: one inherited again
    /// with the same declaration is the same component (spec 7.1.4).
    pub(crate) declared: DeclaredComponents<'a>,
    /// The names declared `outer` in each class or the classes of its components, for the
    /// order of `inner` components.
    pub(crate) outer_names: RefCell<BTreeMap<ClassId, BTreeSet<String>>>,
}

type DeclaredComponents<'a> =
    BTreeMap<(InstanceId, String), (&'a ast::ComponentClause, &'a ast::ComponentDecl)>;

/// The flat model being written: its variables and equations.
#[derive(Default)]
pub(crate) struct FlatRoom {
    pub(crate) model: FlatModel,
    /// How many equations precede the connection equations in the flat model.
    pub(crate) own_equations: usize,
    /// Array expressions given as the value of a whole array, translated once: by the
    /// expression's address and its scope.
    pub(crate) element_cache: BTreeMap<(usize, Option<InstanceId>, ClassId), Option<expr::Shaped>>,
    /// Record values of bindings lowered through inlined functions, all fields at once, keyed
    /// like `element_cache` (`record_values::shared_operator_fields`).
    pub(crate) record_cache: BTreeMap<(usize, Option<InstanceId>, ClassId), Option<Option<Fields>>>,
}

/// The `connect` equations and what they become: connection sets and, for overdetermined
/// connectors, the virtual connection graph.
#[derive(Default)]
pub(crate) struct Wiring {
    /// `connect` equations, turned into connection sets after all equations are read.
    pub(crate) pending: Vec<equations::PendingConnect>,
    /// Every pair of connector variables a `connect` joins, with where it is written, and
    /// the connection sets they form (built once by `connect`, read by `balance`).
    pub(crate) sets: connection_sets::ConnectionSets,
    /// The virtual connection graph of overdetermined connectors (built on first use).
    pub(crate) graph: Option<overconstrained::Graph>,
    /// The variables standing for `inStream` of stream variables (spec 15.2).
    pub(crate) streams: stream::InStreams,
}
