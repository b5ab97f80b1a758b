//! Stage 2, instantiation: a class of the library -> one flat model.
//!
//! Reads the [`Library`], which reads the classes asked for. Builds the instance tree (`tree`: extends, components,
//! modifiers merged outer-over-inner; `redeclare`, `conditional`, `inner_outer`, `records`
//! for redeclarations, conditional components, inner/outer and record values), turns its
//! scalars into flat variables (`flat_variables`), its equations into flat equations with every name
//! resolved (`equations`, `expr`, with `algebra` and `array_functions` for arrays), and its
//! `connect` equations into connection-set equations (`connect`, over the
//! `connection_sets` that `balance` reads too); `balance` checks the counts. One component
//! declaration becomes its instances in `declaration`. Changes nothing in the library;
//! errors are collected, not thrown, so one run reports them all.

mod algebra;
mod algorithm;
mod array_functions;
mod balance;
mod conditional;
mod connect;
mod connection_sets;
mod constants;
mod conversions;
mod declaration;
mod equations;
mod error;
mod expr;
mod flat_variables;
mod function_body;
mod function_lookup;
mod inner_outer;
mod lookup;
mod modifier;
mod overconstrained;
mod records;
mod redeclare;
mod resolve;
mod structural;
mod tree;
mod types;

pub use error::{InstError, InstErrorKind, Unbalanced, suggestions};

use crate::flat::{FlatModel, VarId};
use crate::library::{ClassId, ClassLoader, Library};
use crate::syntax::ast::{Span, TypePrefix};

use lookup::Lookup;
use modifier::Modifier;
use tree::{Instance, InstanceKind};

/// Instantiates `class` as the top-level model; the library reads the classes it needs.
pub fn instantiate(library: &Library, class: ClassId) -> Result<FlatModel, Vec<InstError>> {
    instantiate_with(library, library, class)
}

/// Instantiates `class`, asking `loader` for each class of the library path it has not met
/// (by full name, once) and reading the classes it gives through `library`.
pub fn instantiate_with<'a>(
    library: &'a Library,
    loader: &'a dyn ClassLoader,
    class: ClassId,
) -> Result<FlatModel, Vec<InstError>> {
    let mut inst = Instantiator::new(library, loader);
    let model = inst.run(class);
    if inst.errors.is_empty() {
        Ok(model)
    } else {
        Err(inst.errors)
    }
}

pub(crate) struct Instantiator<'a> {
    pub(crate) library: &'a Library,
    pub(crate) lookup: Lookup<'a>,
    pub(crate) instances: Vec<Instance<'a>>,
    pub(crate) errors: Vec<InstError>,
    /// The flat variable of each scalar instance, indexed like `instances`.
    pub(crate) var_of: Vec<Option<VarId>>,
    pub(crate) model: FlatModel,
    /// `connect` equations, turned into connection sets after all equations are read.
    pub(crate) pending: Vec<equations::PendingConnect>,
    /// Every pair of connector variables a `connect` joins, with where it is written, and
    /// the connection sets they form (built once by `connect`, read by `balance`).
    pub(crate) connections: connection_sets::ConnectionSets,
    /// How many equations precede the connection equations in the flat model.
    pub(crate) own_equations: usize,
    /// Components that could not be instantiated (error reported), by enclosing instance.
    pub(crate) broken: Vec<(tree::InstanceId, String)>,
    /// Conditional components whose condition is false, by enclosing instance, with their
    /// declaration: `connect` equations that reach them are dropped (spec 4.4.5).
    pub(crate) disabled: Vec<(tree::InstanceId, String, Span)>,
    /// Parameters whose values fixed the structure (an array size, a for-range...), with the
    /// value used: their bindings are replaced by that value in the flat model.
    pub(crate) structural_values:
        std::cell::RefCell<std::collections::BTreeMap<tree::InstanceId, crate::eval::Value>>,
    /// Parameters an evaluation of structure read (an array size, a condition...), with
    /// what it fixed, in the order read (a log, so undoing is a truncation): the first
    /// entry of each becomes [`FlatModel::structural`].
    pub(crate) structural_uses: Vec<(tree::InstanceId, String)>,
    /// Array expressions given as the value of a whole array, translated once: by the
    /// expression's address and its scope.
    pub(crate) element_cache: std::collections::BTreeMap<
        (usize, Option<tree::InstanceId>, ClassId),
        Option<expr::Shaped>,
    >,
    /// Components declared `inner`, by enclosing instance.
    pub(crate) inners: std::collections::BTreeSet<(tree::InstanceId, String)>,
    /// Components declared `outer`, by enclosing instance: no instances, names that refer
    /// to an `inner` further out.
    pub(crate) outers:
        std::collections::BTreeMap<(tree::InstanceId, String), inner_outer::Outer<'a>>,
    /// The names declared `outer` in each class or the classes of its components, for the
    /// order of `inner` components.
    pub(crate) outer_names:
        std::cell::RefCell<std::collections::BTreeMap<ClassId, std::collections::BTreeSet<String>>>,
    /// The virtual connection graph of overdetermined connectors (built on first use).
    pub(crate) graph: Option<overconstrained::Graph>,
    /// Element names per class, for the modifier check.
    pub(crate) element_names: std::cell::RefCell<std::collections::BTreeMap<ClassId, Vec<String>>>,
}

impl<'a> Instantiator<'a> {
    fn new(library: &'a Library, loader: &'a dyn ClassLoader) -> Instantiator<'a> {
        Instantiator {
            library,
            lookup: Lookup::new(library, loader),
            instances: Vec::new(),
            errors: Vec::new(),
            var_of: Vec::new(),
            model: FlatModel::default(),
            pending: Vec::new(),
            connections: Default::default(),
            own_equations: 0,
            broken: Vec::new(),
            disabled: Vec::new(),
            element_names: Default::default(),
            element_cache: Default::default(),
            inners: Default::default(),
            outers: Default::default(),
            outer_names: Default::default(),
            graph: None,
            structural_values: Default::default(),
            structural_uses: Default::default(),
        }
    }

    fn run(&mut self, class: ClassId) -> FlatModel {
        let span = self
            .library
            .def(class)
            .map(|d| d.name.span)
            .unwrap_or_default();
        let connector = false;
        let root = self.add_instance(Instance {
            name: String::new(),
            path: String::new(),
            parent: None,
            kind: InstanceKind::Composite { class, connector },
            prefix: TypePrefix::default(),
            modifier: Modifier::default(),
            children: Vec::new(),
            by_name: Default::default(),
            equations: Vec::new(),
            class_overrides: Vec::new(),
            description: String::new(),
            span,
            declared_in: None,
        });
        self.fill(root, class, Modifier::default(), &mut Vec::new());
        self.model.name = self.library.full_name(class);
        self.emit_variables();
        self.translate_equations();
        self.own_equations = self.model.equations.len();
        self.connect_equations();
        self.read_experiment(class);
        if self.errors.is_empty() {
            self.check_balance(span);
        }
        self.record_structural();
        std::mem::take(&mut self.model)
    }

    /// The flat variables of the parameters that fixed the structure, with what they fixed.
    fn record_structural(&mut self) {
        for (id, what) in &self.structural_uses {
            if let Some(Some(v)) = self.var_of.get(id.0 as usize) {
                self.model
                    .structural
                    .entry(*v)
                    .or_insert_with(|| what.clone());
            }
        }
    }

    /// Records an error once: the same error at the same place (a cycle met from several
    /// uses) is reported one time.
    pub(crate) fn error(&mut self, kind: InstErrorKind, span: Span) {
        let error = InstError::new(kind, span);
        let same_cycle = |e: &InstError| {
            matches!(e.kind, InstErrorKind::CyclicBindings { .. }) && e.kind == error.kind
        };
        let seen = self
            .errors
            .iter()
            .any(|e| e.kind == error.kind && e.span.same_location(&error.span) || same_cycle(e));
        if !seen {
            self.errors.push(error);
        }
    }
}
