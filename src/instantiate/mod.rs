//! Stage 2, instantiation: a class of the library -> one flat model.
//!
//! Reads the [`Library`], which reads the classes asked for. Builds the instance tree (`tree`: extends, components,
//! modifiers merged outer-over-inner; `redeclare`, `conditional`, `inner_outer`, `records`
//! for redeclarations, conditional components, inner/outer and record values), turns its
//! scalars into flat variables (`flat_variables`), its equations into flat equations with every name
//! resolved (`equations`, `expr`, with `algebra` and `array_functions` for arrays), and its
//! `connect` equations into connection-set equations (`connect`, over the
//! `connection_sets` that `balance` reads too); `rules` checks the language's rules that
//! a model can break while all of this succeeds; `balance` checks the counts. One component
//! declaration becomes its instances in `declaration`, in the order `element_order` gives
//! (a size or condition after the parameters it names); calls of user functions get their
//! arguments fitted in `call_args` and their bodies' package constants in
//! `function_constants`. Changes nothing in the library;
//! errors are collected, not thrown, so one run reports them all.

mod algebra;
mod algorithm;
mod array_functions;
mod balance;
mod call_args;
mod cardinality;
mod class_extends;
mod clocks;
mod conditional;
mod connect;
mod connection_sets;
mod constants;
mod conversions;
mod declaration;
mod dimensions;
mod element_order;
mod equations;
mod error;
mod expandable;
mod expandable_absent;
mod expandable_augment;
mod expandable_causality;
mod expr;
mod external_objects;
mod external_outputs;
mod flat_variables;
mod function_body;
mod function_callees;
mod function_constants;
mod function_derivatives;
mod function_lookup;
mod function_types;
mod if_expression;
mod inner_outer;
mod lookup;
mod modifier;
mod named_args;
mod operator_records;
mod operator_records_inline;
mod operator_records_inline_parts;
mod operator_records_lower;
mod output_selection;
mod overconstrained;
mod package_context;
mod purity;
mod record_arguments;
mod record_arrays;
mod record_values;
mod records;
mod redeclare;
mod resolve;
mod rooms;
mod rules;
mod stream;
mod stream_sets;
mod structural;
mod tree;
mod tree_env;
mod types;
mod variable_subscript;
mod when_equations;

pub use class_extends::ClassExtensionFault;
pub use error::{InstError, InstErrorKind, Unbalanced, suggestions};
pub use function_derivatives::DerivativeFault;
pub use purity::PurityFault;
pub use rules::Rule;
pub use stream::ConnectorFault;

use crate::flat::FlatModel;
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
    instantiate_warned(library, loader, class).0
}

/// [`instantiate_with`], with the warnings (E0473: a default `inner` added) found too,
/// whether or not there were errors.
pub fn instantiate_warned<'a>(
    library: &'a Library,
    loader: &'a dyn ClassLoader,
    class: ClassId,
) -> (Result<FlatModel, Vec<InstError>>, Vec<InstError>) {
    let mut inst = Instantiator::new(library, loader);
    let model = inst.run(class);
    let warnings = std::mem::take(&mut inst.warnings);
    if inst.errors.is_empty() {
        (Ok(model), warnings)
    } else {
        (Err(inst.errors), warnings)
    }
}

pub(crate) struct Instantiator<'a> {
    pub(crate) library: &'a Library,
    pub(crate) lookup: Lookup<'a>,
    /// The instance tree being built.
    pub(crate) tree: rooms::InstanceTree<'a>,
    pub(crate) errors: Vec<InstError>,
    /// Shown, but the model is accepted (`InstError::is_warning`).
    pub(crate) warnings: Vec<InstError>,
    /// The flat model being written.
    pub(crate) flat: rooms::FlatRoom,
    /// The `connect` equations, their connection sets and connection graph.
    pub(crate) wiring: rooms::Wiring,
    /// Parameters whose values fixed the structure (an array size, a for-range...), with the
    /// value used: their bindings are replaced by that value in the flat model.
    pub(crate) structural_values:
        std::cell::RefCell<std::collections::BTreeMap<tree::InstanceId, crate::eval::Value>>,
    /// Parameters an evaluation of structure read (an array size, a condition...), with
    /// what it fixed, in the order read (a log, so undoing is a truncation): the first
    /// entry of each becomes [`FlatModel::structural`].
    pub(crate) structural_uses: Vec<(tree::InstanceId, String)>,
    /// Element names per class, for the modifier check.
    pub(crate) element_names: std::cell::RefCell<std::collections::BTreeMap<ClassId, Vec<String>>>,
    /// Per class, the first element declaring each name, with whether it is protected (the
    /// rules look names up once per reference: a scan per lookup made flattening quadratic).
    pub(in crate::instantiate) element_index: std::cell::RefCell<
        std::collections::BTreeMap<ClassId, std::rc::Rc<rules::imports::ElementIndex<'a>>>,
    >,
    /// The package a function being called was reached through (`Water.f` for an `f`
    /// that `Water` inherits): the names its text takes from its package mean that
    /// package's members (`package_context`).
    pub(crate) call_package: std::cell::Cell<Option<ClassId>>,
    /// The flat functions whose callees were checked in a package context
    /// (`call_args::flat_function`): each pair once.
    pub(crate) callees_checked: std::collections::BTreeSet<(String, Option<ClassId>)>,
}

impl<'a> Instantiator<'a> {
    fn new(library: &'a Library, loader: &'a dyn ClassLoader) -> Instantiator<'a> {
        Instantiator {
            library,
            lookup: Lookup::new(library, loader),
            errors: Vec::new(),
            warnings: Vec::new(),
            tree: Default::default(),
            flat: Default::default(),
            wiring: Default::default(),
            element_names: Default::default(),
            element_index: Default::default(),
            structural_values: Default::default(),
            structural_uses: Default::default(),
            call_package: Default::default(),
            callees_checked: Default::default(),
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
            package: self.library.class(class).parent,
        });
        self.fill(root, class, Modifier::default(), &mut Vec::new());
        self.augment_expandable_connectors();
        self.flat.model.name = self.library.full_name(class);
        self.emit_variables();
        self.translate_equations();
        self.flat.own_equations = self.flat.model.equations.len();
        self.connect_equations();
        self.resolve_derivatives();
        self.check_rules(class);
        self.check_purity();
        self.read_experiment(class);
        if self.errors.is_empty() {
            self.check_balance(span);
        }
        // After the balance check, which counts the clocked equations where they were
        // written (the when-clauses gather several components' equations).
        self.lower_clocks();
        self.record_structural();
        std::mem::take(&mut self.flat.model)
    }

    /// The flat variables of the parameters that fixed the structure, with what they fixed.
    fn record_structural(&mut self) {
        for (id, what) in &self.structural_uses {
            if let Some(Some(v)) = self.tree.var_of.get(id.0 as usize) {
                self.flat
                    .model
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
