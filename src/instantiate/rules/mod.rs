//! The rules of the language that a model can break while instantiation still succeeds:
//! restricted classes and names (`classes`, spec 4, 5, 7), the types and variability of
//! values (`values`, spec 3, 4, 8) and connections (`connections`, spec 8, 9). Each broken
//! rule is an [`InstErrorKind::RuleBroken`] with its own code, the rule and its section.
//!
//! Reads the instance tree, the class definitions it was built from and the flat model after
//! the equations and connection sets are made; adds errors and changes nothing else.

mod block_connectors;
mod break_statements;
mod call_bounds;
mod classes;
mod connections;
pub(super) mod imports;
mod protection;
mod restrictions;
mod values;
pub(crate) use values::equation_exprs;

use super::Instantiator;
use super::error::InstErrorKind;
use crate::library::ClassId;
use crate::syntax::ast::Span;

/// A rule of the Modelica language that hydrosim checks after instantiation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rule {
    /// An Integer bound to a Real value (`/` and `^` give Real).
    IntegerFromReal,
    /// A built-in function given a constant argument outside its domain.
    ConstantOutsideDomain,
    /// `sign` or `abs` of a Boolean.
    NumericOfBoolean,
    /// `assert` whose condition is not a Boolean.
    AssertCondition,
    /// A constant bound to a parameter, a variable or `time`.
    BindingVariability,
    /// `flow` or `stream` on a variable that is not a Real.
    FlowNotReal,
    /// A record or connector with equations or algorithms.
    EquationsInRecord,
    /// A record or connector with protected elements.
    ProtectedInRecord,
    /// `extends` of a class of a kind this class may not extend.
    ExtendsKind,
    /// A partial class instantiated.
    PartialInstance,
    /// A predefined type's name (`Real`, ...) declared as an element.
    ReservedName,
    /// Two elements of one class with the same name.
    DuplicateName,
    /// An enumeration literal written twice.
    RepeatedLiteral,
    /// `connect` inside a when-equation.
    ConnectInWhen,
    /// Two outputs connected together.
    OutputsConnected,
    /// A for-loop or iterator over a scalar (`for i in 3 loop`).
    ScalarForRange,
    /// An array dimension `:` of a component with no binding to take its size from.
    ColonWithoutBinding,
    /// A name used that two unqualified imports provide.
    ImportConflict,
    /// Two qualified imports with one import name, or one named like a local element.
    ImportNameTaken,
    /// An import from a class that is not a package.
    ImportNotFromPackage,
    /// An import of a protected element.
    ImportProtected,
    /// A causal connector variable connected to one without causality.
    ConnectCausality,
    /// A parameter or constant connector variable connected to one of another variability.
    ConnectVariability,
    /// A connection set with an outside input and another signal source.
    SignalSources,
    /// A protected element modified or redeclared from outside, or redeclared public.
    ProtectedModified,
    /// A component named like the first part of a type it or its class uses.
    ComponentHidesType,
    /// No operator function of the operand records matches (spec 14).
    OperatorNoMatch,
    /// Several operator functions match (spec 14).
    OperatorAmbiguous,
    /// A class extends an operator record (spec 14).
    ExtendsOperatorRecord,
    /// The branches of an if-equation inside a when-clause assign different variables.
    WhenIfBranches,
    /// An element of a record declared `inner` or `outer`.
    InnerOuterInRecord,
    /// `time` read in a declaration of a record or connector.
    TimeInRecord,
    /// A bound of `delay` or `sample` that is not a parameter expression.
    CallBoundVariable,
    /// A variable of a block's public connector with neither `input` nor `output`.
    BlockConnectorDirection,
    /// An enumeration literal named like an attribute of the type (`start`, ...).
    LiteralNamedLikeAttribute,
    /// `break` outside a `for` or `while` loop.
    BreakOutsideLoop,
    /// Two different clocks on one clocked partition (spec 16.7).
    ClockConflict,
    /// A clocked partition with continuous-time equations: a clocked variable read without
    /// `hold` where time is continuous (spec 16.7.1).
    ClockedInContinuous,
    /// A clock operator (`previous`, `hold`, `sample(u)`, ...) on an expression that no clock
    /// reaches (spec 16.7).
    ClockMissing,
}

impl Rule {
    pub fn code(self) -> &'static str {
        match self {
            Rule::IntegerFromReal => "E0440",
            Rule::ConstantOutsideDomain => "E0441",
            Rule::NumericOfBoolean => "E0442",
            Rule::AssertCondition => "E0443",
            Rule::BindingVariability => "E0444",
            Rule::FlowNotReal => "E0445",
            Rule::EquationsInRecord => "E0446",
            Rule::ProtectedInRecord => "E0447",
            Rule::ExtendsKind => "E0448",
            Rule::PartialInstance => "E0449",
            Rule::ReservedName => "E0450",
            Rule::DuplicateName => "E0451",
            Rule::RepeatedLiteral => "E0452",
            Rule::ConnectInWhen => "E0453",
            Rule::OutputsConnected => "E0454",
            Rule::ScalarForRange => "E0455",
            Rule::ColonWithoutBinding => "E0431",
            Rule::ImportConflict => "E0482",
            Rule::ImportNameTaken => "E0483",
            Rule::ImportNotFromPackage => "E0484",
            Rule::ImportProtected => "E0485",
            Rule::ConnectCausality => "E0486",
            Rule::ConnectVariability => "E0487",
            Rule::SignalSources => "E0488",
            Rule::ProtectedModified => "E0489",
            Rule::ComponentHidesType => "E0490",
            Rule::OperatorNoMatch => "E0475",
            Rule::OperatorAmbiguous => "E0476",
            Rule::ExtendsOperatorRecord => "E0477",
            Rule::WhenIfBranches => "E0436",
            Rule::InnerOuterInRecord => "E0437",
            Rule::TimeInRecord => "E0438",
            Rule::CallBoundVariable => "E0439",
            Rule::BlockConnectorDirection => "E0498",
            Rule::LiteralNamedLikeAttribute => "E0499",
            Rule::BreakOutsideLoop => "E0468",
            Rule::ClockConflict => "E0429",
            Rule::ClockedInContinuous => "E0432",
            Rule::ClockMissing => "E0433",
        }
    }

    /// The rule as the specification states it, with its section.
    pub fn statement(self) -> &'static str {
        match self {
            Rule::IntegerFromReal => {
                "`/` and `^` give a Real even of two Integers; an Integer cannot be bound to a \
                 Real (spec 3.4, 10.6)"
            }
            Rule::ConstantOutsideDomain => {
                "`sqrt` needs an argument >= 0, `log` and `log10` one > 0, `asin` and `acos` one \
                 in [-1, 1] (spec 3.7.3)"
            }
            Rule::NumericOfBoolean => "`sign` and `abs` take a Real or an Integer (spec 3.7.1)",
            Rule::AssertCondition => "the condition of `assert` is a Boolean (spec 8.3.7)",
            Rule::BindingVariability => {
                "a constant is bound to a constant expression: literals and other constants \
                 (spec 3.8, 4.5)"
            }
            Rule::FlowNotReal => "`flow` and `stream` apply to subtypes of Real (spec 4.5, 9.3)",
            Rule::EquationsInRecord => {
                "records and connectors hold no equations or algorithms (spec 4.7)"
            }
            Rule::ProtectedInRecord => {
                "records and connectors have only public sections (spec 4.7)"
            }
            Rule::ExtendsKind => {
                "a package extends packages, a function functions, a record records; models, \
                 blocks, records and connectors extend no package or function (spec 7.1.3)"
            }
            Rule::PartialInstance => {
                "a partial class cannot be instantiated; extend it or redeclare it with a \
                 complete class (spec 4.7)"
            }
            Rule::ReservedName => {
                "`Real`, `Integer`, `Boolean` and `String` are reserved: no element may be \
                 declared with these names (spec 4.9)"
            }
            Rule::DuplicateName => "the elements of a class have distinct names (spec 4.4, 5.6)",
            Rule::RepeatedLiteral => "the literals of an enumeration are distinct (spec 4.9.5)",
            Rule::ConnectInWhen => {
                "`connect` is not allowed inside a when-equation (spec 8.3.5, 9.1)"
            }
            Rule::ScalarForRange => {
                "the range of a for-loop or an iterator is a vector: `1:n`, `{1, 3}` (spec \
                 8.3.2.1, 10.4.2)"
            }
            Rule::ColonWithoutBinding => {
                "a `:` dimension of a component takes its size from the component's binding \
                 (spec 10.1); only function inputs and outputs may leave it open"
            }
            Rule::OperatorNoMatch => {
                "an operator on operator records is a call of the unique function of the \
                 operands' operator (or constructor) whose inputs the arguments match, else \
                 of one whose inputs they match after one constructor conversion (spec 14.3, \
                 14.5, 14.6)"
            }
            Rule::OperatorAmbiguous => {
                "exactly one operator function may match an operator call: an ambiguous \
                 match is an error (spec 14.3, 14.5)"
            }
            Rule::ExtendsOperatorRecord => {
                "no class extends an operator record, except a short class definition \
                 modifying its components (spec 14)"
            }
            Rule::WhenIfBranches => {
                "inside a when-clause, every branch of an if-equation assigns the same \
                 variables, each once: the when-clause assigns them at each of its events \
                 (spec 8.3.4, 8.3.5)"
            }
            Rule::InnerOuterInRecord => {
                "the elements of a record are not `inner` or `outer` (spec 4.7)"
            }
            Rule::TimeInRecord => {
                "`time` is a variable of models and blocks: the declarations of a record or \
                 connector do not read it (spec 3.6.7, 4.7)"
            }
            Rule::CallBoundVariable => {
                "the delay time of `delay(e, delayTime)`, the maximum of `delay(e, \
                 delayTime, delayMax)` and both arguments of `sample(start, interval)` are \
                 parameter expressions (spec 3.7.4, 3.7.5)"
            }
            Rule::BlockConnectorDirection => {
                "every variable of a public connector of a block is an `input` or an `output`: \
                 blocks connect by block-diagram semantics (spec 4.7)"
            }
            Rule::ClockConflict => {
                "the equations of a clocked partition share one clock: the clocks named by \
                 `sample(u, c)` and `when c` and those that `subSample`, `superSample`, \
                 `shiftSample` and `backSample` relate to it agree (spec 16.7)"
            }
            Rule::ClockedInContinuous => {
                "a clocked variable is read where time is continuous only through `hold` \
                 (spec 16.5.1, 16.7.1): an equation reading it without is clocked, and a \
                 clocked partition holds no `der` unless its clock names a solver method"
            }
            Rule::ClockMissing => {
                "`previous`, `hold`, `noClock`, `interval`, `firstTick`, `sample(u)` and the \
                 sub-clock operators apply to clocked expressions: some clock (`sample(u, c)`, \
                 `when c`) must reach their partition (spec 16.4, 16.5, 16.7)"
            }
            Rule::BreakOutsideLoop => {
                "`break` leaves the innermost enclosing `for` or `while` loop: it is only \
                 allowed inside one (spec 11.2.7)"
            }
            Rule::LiteralNamedLikeAttribute => {
                "the literals of an enumeration are not named `quantity`, `min`, `max`, \
                 `start` or `fixed`, the attributes of the type (spec 4.9.5)"
            }
            Rule::OutputsConnected => {
                "a connection set holds at most one output of a component: two signal sources \
                 cannot drive one signal (spec 9.3)"
            }
            Rule::ImportConflict => {
                "a name used must not be found through several unqualified imports (spec 5.3.1)"
            }
            Rule::ImportNameTaken => {
                "qualified imports have distinct import names, and names that no element of \
                 the class has: that element would hide the import (spec 5.3.1, 13.2.2)"
            }
            Rule::ImportNotFromPackage => {
                "one can import only from packages: in `import A.B.C;` and `import A.B.*;`, \
                 `A.B` is a package (spec 13.2.1, 13.2.2)"
            }
            Rule::ImportProtected => {
                "a protected element cannot be imported: imports reach the public elements of \
                 a package (spec 4.1, 5.3.1)"
            }
            Rule::ConnectCausality => {
                "causal variables (`input`/`output`) connect only to causal variables (spec 9.3)"
            }
            Rule::ConnectVariability => {
                "`connect` joins parameters only to parameters and constants only to constants \
                 (spec 9.3)"
            }
            Rule::SignalSources => {
                "a connection set holds at most one source of a signal: one output of a \
                 component or one public input connector of the class itself (spec 9.3)"
            }
            Rule::ProtectedModified => {
                "a protected element is modified only in an `extends` clause of a class \
                 extending it (not inside a component) or on its own declaration, is not \
                 redeclared from outside, and is not redeclared public (spec 4.1, 7.3.3)"
            }
            Rule::ComponentHidesType => {
                "components and classes share one namespace: a component cannot have the name \
                 of its type or of the first part of a type name of its class (spec 5.3.2)"
            }
        }
    }
}

impl<'a> Instantiator<'a> {
    /// Checks every rule of this module; called once the flat model and its connection sets
    /// are made, before the balance check.
    pub(crate) fn check_rules(&mut self, top: ClassId) {
        self.class_rules(top);
        self.value_rules();
        self.call_bound_rules();
        self.connection_rules();
        self.block_connector_rules();
        self.function_break_rules();
    }

    /// Records that `rule` is broken at `span`; `message` says by what.
    pub(in crate::instantiate) fn broken(&mut self, rule: Rule, message: String, span: Span) {
        self.error(InstErrorKind::RuleBroken { rule, message }, span);
    }
}
