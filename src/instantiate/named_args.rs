//! Named arguments of calls in equations and bindings (spec 12.4.1): the positional
//! arguments fill the inputs in declaration order, each named argument the input of its
//! name; an input left without an argument takes its default. A call of a user function
//! whose given inputs are not the first ones in declaration order calls a specialisation
//! of the function with its inputs declared in the order of the call (the given ones
//! first), so the flat call stays positional and the defaults are computed by the
//! function as written. Built-ins take their parameter names from the specification.
//!
//! Reads the function's definition (its inputs and which have defaults) or the built-in's
//! parameter names; reports unknown names (with suggestions), inputs given twice, inputs
//! without an argument or a default, and more arguments than inputs.

use crate::syntax::ast::{
    Causality, ClassBody, ClassDef, Element, ElementKind, FunctionArgs, Section, Span,
};

use super::Instantiator;
use super::error::{InstErrorKind, suggestions};
use super::expr::{Locals, Shaped};
use super::modifier::Scope;

/// The translated arguments of one call, positional then named.
#[derive(Clone, Debug, Default)]
pub(crate) struct Arguments {
    pub positional: Vec<Shaped>,
    pub named: Vec<Named>,
}

#[derive(Clone, Debug)]
pub(crate) struct Named {
    pub name: String,
    pub value: Shaped,
    pub span: Span,
}

/// One input of a function as the call sees it: its name and whether it has a default.
#[derive(Clone, Debug)]
pub(crate) struct Input {
    pub name: String,
    pub default: bool,
}

impl Input {
    fn required(name: &str) -> Input {
        Input {
            name: name.to_string(),
            default: false,
        }
    }
}

impl<'a> Instantiator<'a> {
    /// The arguments of a call translated, named ones kept with their names.
    pub(crate) fn arguments(
        &mut self,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Arguments> {
        let positional = self.positional(args, scope, locals, span)?;
        let mut named = Vec::with_capacity(args.named.len());
        for n in &args.named {
            let crate::syntax::ast::FunctionArg::Expr(e) = &n.value else {
                return self.not_here("function partial application", n.name.span);
            };
            named.push(Named {
                name: n.name.name.to_string(),
                value: self.translate(e, scope, locals)?,
                span: n.name.span,
            });
        }
        Some(Arguments { positional, named })
    }

    /// Each input's argument (`None`: the input takes its default), or the error.
    pub(crate) fn argument_slots(
        &mut self,
        function: &str,
        inputs: &[Input],
        args: Arguments,
        span: Span,
    ) -> Option<Vec<Option<Shaped>>> {
        if args.positional.len() > inputs.len() {
            let kind = InstErrorKind::TooManyArguments {
                function: function.to_string(),
                given: args.positional.len(),
                inputs: inputs.len(),
            };
            self.error(kind, span);
            return None;
        }
        let mut slots: Vec<Option<Shaped>> = vec![None; inputs.len()];
        for (slot, value) in slots.iter_mut().zip(args.positional) {
            *slot = Some(value);
        }
        for named in args.named {
            self.place_named(function, inputs, &mut slots, named)?;
        }
        let missing: Vec<String> = inputs
            .iter()
            .zip(&slots)
            .filter(|(input, slot)| slot.is_none() && !input.default)
            .map(|(input, _)| input.name.clone())
            .collect();
        if !missing.is_empty() {
            let function = function.to_string();
            self.error(InstErrorKind::MissingArguments { function, missing }, span);
            return None;
        }
        Some(slots)
    }

    fn place_named(
        &mut self,
        function: &str,
        inputs: &[Input],
        slots: &mut [Option<Shaped>],
        named: Named,
    ) -> Option<()> {
        let function = function.to_string();
        let Some(k) = inputs.iter().position(|i| i.name == named.name) else {
            let suggestions = suggestions(&named.name, inputs.iter().map(|i| i.name.as_str()));
            let kind = InstErrorKind::UnknownArgument {
                function,
                name: named.name,
                suggestions,
            };
            self.error(kind, named.span);
            return None;
        };
        if slots[k].is_some() {
            let kind = InstErrorKind::DuplicateArgument {
                function,
                name: named.name,
            };
            self.error(kind, named.span);
            return None;
        }
        slots[k] = Some(named.value);
        Some(())
    }

    /// The arguments of built-in `name` in the order of its parameters (spec 3.7); a
    /// parameter left out is allowed only at the end where the built-in has a default
    /// (`delay(e, d)` without `delayMax`).
    pub(crate) fn builtin_arguments(
        &mut self,
        name: &str,
        args: Arguments,
        span: Span,
    ) -> Option<Vec<Shaped>> {
        if args.named.is_empty() {
            return Some(args.positional);
        }
        let Some(names) = builtin_parameters(name) else {
            return self.not_here(&format!("named arguments of `{name}`"), span);
        };
        let mut inputs: Vec<Input> = names.iter().map(|n| Input::required(n)).collect();
        if name == "delay"
            && let Some(last) = inputs.last_mut()
        {
            last.default = true;
        }
        let slots = self.argument_slots(name, &inputs, args, span)?;
        Some(slots.into_iter().map_while(|s| s).collect())
    }
}

/// The parameter names of the built-ins that take arguments (spec 3.7).
fn builtin_parameters(name: &str) -> Option<&'static [&'static str]> {
    Some(match name {
        "der" | "noEvent" => &["expr"],
        "pre" => &["y"],
        "edge" => &["b"],
        "change" => &["v"],
        "sample" => &["start", "interval"],
        "smooth" => &["p", "expr"],
        "delay" => &["expr", "delayTime", "delayMax"],
        "abs" | "sign" | "sqrt" => &["v"],
        "sin" | "cos" | "tan" | "asin" | "acos" | "atan" | "sinh" | "cosh" | "tanh" | "exp"
        | "log" | "log10" => &["u"],
        "atan2" => &["u1", "u2"],
        "min" | "max" | "div" | "mod" | "rem" => &["x", "y"],
        "ceil" | "floor" | "integer" => &["x"],
        _ => return None,
    })
}

/// The public inputs of `def` in declaration order, with whether each has a default.
pub(crate) fn function_inputs(def: &ClassDef) -> Vec<Input> {
    let mut out = Vec::new();
    for element in public_elements(def) {
        if let Some(clause) = input_clause(element) {
            out.extend(clause.components.iter().map(|d| Input {
                name: d.name.name.to_string(),
                default: d.modification.as_ref().is_some_and(|m| m.binding.is_some()),
            }));
        }
    }
    out
}

/// The arguments of the slots as a positional list for `def`: as they are when the given
/// inputs come first, else with a specialisation of `def` declaring the given inputs first
/// (in declaration order) and those taking their defaults after them.
pub(crate) fn positional_call(
    def: ClassDef,
    inputs: &[Input],
    slots: Vec<Option<Shaped>>,
) -> (ClassDef, Vec<Shaped>) {
    let given_first = slots
        .iter()
        .skip_while(|s| s.is_some())
        .all(Option::is_none);
    let order: Vec<&str> = inputs
        .iter()
        .zip(&slots)
        .filter(|(_, s)| s.is_some())
        .chain(inputs.iter().zip(&slots).filter(|(_, s)| s.is_none()))
        .map(|(i, _)| i.name.as_str())
        .collect();
    let args = slots.into_iter().flatten().collect();
    if given_first {
        (def, args)
    } else {
        (inputs_in_order(def, &order), args)
    }
}

/// `def` with its inputs declared one per clause, first of its public elements, in `order`.
fn inputs_in_order(mut def: ClassDef, order: &[&str]) -> ClassDef {
    let ClassBody::Long { composition: c, .. } = &mut def.body else {
        return def;
    };
    let mut inputs = take_inputs(&mut c.elements);
    for section in &mut c.sections {
        if let Section::Public(list) = section {
            inputs.extend(take_inputs(list));
        }
    }
    inputs.sort_by_key(|(name, _)| order.iter().position(|n| n == name));
    c.elements
        .splice(0..0, inputs.into_iter().map(|(_, element)| element));
    def
}

/// Removes the input clauses from `list`, one element per declared name.
fn take_inputs(list: &mut Vec<Element>) -> Vec<(String, Element)> {
    let mut inputs = Vec::new();
    let mut kept = Vec::with_capacity(list.len());
    for element in list.drain(..) {
        let Some(clause) = input_clause(&element) else {
            kept.push(element);
            continue;
        };
        for decl in &clause.components {
            let mut one = element.clone();
            if let ElementKind::Component { clause, .. } = &mut one.kind {
                clause.components = vec![decl.clone()];
            }
            inputs.push((decl.name.name.to_string(), one));
        }
    }
    *list = kept;
    inputs
}

fn input_clause(element: &Element) -> Option<&crate::syntax::ast::ComponentClause> {
    match &element.kind {
        ElementKind::Component { clause, .. }
            if clause.prefix.causality == Some(Causality::Input) =>
        {
            Some(clause)
        }
        _ => None,
    }
}

fn public_elements(def: &ClassDef) -> impl Iterator<Item = &Element> {
    let composition = def.composition();
    let first = composition.into_iter().flat_map(|c| c.elements.iter());
    let sections = composition.into_iter().flat_map(|c| {
        c.sections.iter().flat_map(|s| match s {
            Section::Public(list) => list.iter(),
            _ => [].iter(),
        })
    });
    first.chain(sections)
}

impl<'a> Instantiator<'a> {
    /// The definition to call and its arguments in the order of its inputs.
    pub(crate) fn positional_arguments(
        &mut self,
        name: &str,
        definition: ClassDef,
        args: Arguments,
        span: Span,
    ) -> Option<(ClassDef, Vec<Shaped>)> {
        if !inputs_are_known(&definition) {
            if !args.named.is_empty() {
                let what = "named arguments of a function that extends another with a modification";
                return self.not_here(what, span);
            }
            return Some((definition, args.positional));
        }
        let inputs = function_inputs(&definition);
        let slots = self.argument_slots(name, &inputs, args, span)?;
        Some(positional_call(definition, &inputs, slots))
    }
}

/// Whether every input of `def` is declared in its own composition (no `extends` left that
/// was not inlined, not a short class definition).
fn inputs_are_known(def: &ClassDef) -> bool {
    def.composition().is_some()
        && !public_elements(def).any(|e| matches!(e.kind, ElementKind::Extends(_)))
}
