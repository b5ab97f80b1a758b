//! Errors of the structural analysis: plain data, rendered by `diagnostics::structure`.

use crate::flat::{CallFailure, Origin};

#[derive(Clone, Debug, PartialEq)]
pub struct StructureError {
    pub kind: StructureErrorKind,
    /// Where the offending equation or declaration came from.
    pub origin: Origin,
}

/// A variable or equation named in an error, with where it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Culprit {
    pub text: String,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq)]
pub enum StructureErrorKind {
    /// A construct the simulator does not handle yet (named).
    Unsupported { construct: String },
    /// A String variable read by an equation the simulator must solve.
    StringInEquation { name: String },
    /// A parameter whose value could not be computed, and why.
    ParameterValue {
        name: String,
        problem: ParameterProblem,
    },
    /// The branches of an if-equation with a time-varying condition have different numbers
    /// of equations.
    IfBranchSizes { counts: Vec<usize> },
    /// `reinit` outside a when-clause.
    ReinitOutsideWhen,
    /// An equation in a when-clause that is not `v = expr` for a variable `v`.
    WhenEquationForm,
    /// `reinit` of a variable that is not a state.
    ReinitNotState { name: String },
    /// The equations cannot be matched to the unknowns.
    Singular {
        over_equations: Vec<Culprit>,
        under_variables: Vec<Culprit>,
    },
    /// `der` of something that cannot be differentiated.
    Derivative { reason: String },
    /// The initialization problem has a different number of equations than unknowns.
    InitializationBalance {
        equations: usize,
        unknowns: usize,
        free: Vec<Culprit>,
        over: Vec<Culprit>,
    },
    /// A Real declared `discrete` that no when-clause assigns (spec 4.5).
    DiscreteOutsideWhen { name: String },
    /// `stateSelect = StateSelect.always` on a variable that cannot be a state.
    AlwaysNotState { name: String },
}

/// Why a parameter's value could not be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterProblem {
    /// The binding reads something time-varying.
    NotConstant,
    /// The binding evaluates to NaN or infinity.
    NotFinite(f64),
    /// A user function called by the binding failed.
    CallFailed(Box<CallFailure>),
    /// The binding depends on itself.
    DependsOnItself,
    /// Neither binding nor start value.
    NoValue,
}

impl StructureError {
    pub fn new(kind: StructureErrorKind, origin: Origin) -> StructureError {
        StructureError { kind, origin }
    }

    pub fn code(&self) -> &'static str {
        match self.kind {
            StructureErrorKind::Unsupported { .. } => "E0501",
            StructureErrorKind::StringInEquation { .. } => "E0502",
            StructureErrorKind::ParameterValue { .. } => "E0503",
            StructureErrorKind::IfBranchSizes { .. } => "E0504",
            StructureErrorKind::ReinitOutsideWhen => "E0505",
            StructureErrorKind::WhenEquationForm => "E0506",
            StructureErrorKind::ReinitNotState { .. } => "E0507",
            StructureErrorKind::Singular { .. } => "E0508",
            StructureErrorKind::Derivative { .. } => "E0509",
            StructureErrorKind::InitializationBalance { .. } => "E0510",
            StructureErrorKind::DiscreteOutsideWhen { .. } => "E0511",
            StructureErrorKind::AlwaysNotState { .. } => "E0512",
        }
    }
}
