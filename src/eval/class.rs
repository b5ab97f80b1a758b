//! The parts of a function or record class that a call needs: its variables (inputs,
//! outputs, protected ones, record fields) and its algorithm sections, with `extends` and
//! short definitions (`function f = g;`) followed through the environment.
//!
//! Reads a class definition and, for its bases, [`Env::function`] / [`Env::class`].
//! Produces a [`Body`]: declarations in order, inherited ones first.

use super::error::{EvalErrorKind, unsupported};
use super::machine::Role;
use super::{Env, EvalError, ScopeId};
use crate::syntax::ast::{
    Causality, ClassBody, ClassDef, ComponentClause, ComponentDecl, Composition, Element,
    ElementKind, Expr, External, ModificationValue, Name, Section, Span, Statement, Subscript,
    Variability,
};

/// One declared variable of a function or field of a record.
pub(crate) struct Decl<'a> {
    pub(crate) name: &'a str,
    pub(crate) role: Role,
    pub(crate) type_name: &'a Name,
    pub(crate) dims: Vec<&'a Subscript>,
    pub(crate) binding: Option<&'a Expr>,
    pub(crate) span: Span,
    /// The scope of the class that declares it (an inherited one for `extends`).
    pub(crate) scope: ScopeId,
}

/// A function or record with its inherited parts gathered.
pub(crate) struct Body<'a> {
    pub(crate) name: String,
    pub(crate) record: bool,
    pub(crate) decls: Vec<Decl<'a>>,
    pub(crate) algorithms: Vec<(&'a [Statement], ScopeId)>,
    pub(crate) external: Option<&'a External>,
}

/// How deep `extends` chains (and short definitions `function f = g;`) are followed.
const MAX_EXTENDS_DEPTH: usize = 32;

/// The body of `def` (named `name`; a record when `record`), inherited parts first.
pub(crate) fn body_of<'a>(
    env: &'a dyn Env,
    def: &'a ClassDef,
    scope: ScopeId,
    name: String,
    record: bool,
) -> Result<Body<'a>, EvalError> {
    let mut body = Body {
        name,
        record,
        decls: Vec::new(),
        algorithms: Vec::new(),
        external: None,
    };
    gather(env, def, scope, &mut body, 0)?;
    Ok(body)
}

/// Gathers the variables and algorithms of `def`, inherited ones first.
fn gather<'a>(
    env: &'a dyn Env,
    def: &'a ClassDef,
    scope: ScopeId,
    body: &mut Body<'a>,
    depth: usize,
) -> Result<(), EvalError> {
    if depth > MAX_EXTENDS_DEPTH {
        let what = format!("`extends` nested deeper than {MAX_EXTENDS_DEPTH} classes");
        return Err(EvalError::new(unsupported(what), def.name.span));
    }
    match &def.body {
        ClassBody::Long { composition, .. } => {
            gather_composition(env, composition, scope, body, depth)
        }
        ClassBody::Short {
            base,
            subscripts,
            modification,
            ..
        } if subscripts.is_empty() && modification.is_none() => {
            let (base_def, s) = find_class(env, scope, base)?;
            gather(env, base_def, s, body, depth + 1)
        }
        _ => Err(EvalError::new(
            unsupported(format!(
                "calling `{}`: only functions and records written out in full (or as \
                 `function f = g;`) can be evaluated",
                def.name.name
            )),
            def.name.span,
        )),
    }
}

fn gather_composition<'a>(
    env: &'a dyn Env,
    c: &'a Composition,
    scope: ScopeId,
    body: &mut Body<'a>,
    depth: usize,
) -> Result<(), EvalError> {
    gather_elements(env, &c.elements, false, scope, body, depth)?;
    for section in &c.sections {
        match section {
            Section::Public(elements) => gather_elements(env, elements, false, scope, body, depth)?,
            Section::Protected(elements) => {
                gather_elements(env, elements, true, scope, body, depth)?
            }
            Section::Algorithm {
                initial: false,
                statements,
            } => body.algorithms.push((statements, scope)),
            Section::Algorithm { statements, .. } => {
                let span = statements.first().map_or(Span::default(), |s| s.span);
                let what = format!("an `initial algorithm` in `{}`", body.name);
                return Err(EvalError::new(unsupported(what), span));
            }
            Section::Equations { equations, .. } => {
                let span = equations.first().map_or(Span::default(), |e| e.span);
                let what = format!(
                    "equations in `{}`: a function computes with algorithms",
                    body.name
                );
                return Err(EvalError::new(unsupported(what), span));
            }
        }
    }
    if c.external.is_some() && body.external.is_none() {
        body.external = c.external.as_ref();
    }
    Ok(())
}

fn gather_elements<'a>(
    env: &'a dyn Env,
    elements: &'a [Element],
    protected: bool,
    scope: ScopeId,
    body: &mut Body<'a>,
    depth: usize,
) -> Result<(), EvalError> {
    for element in elements {
        match &element.kind {
            ElementKind::Component { clause, .. } => {
                declare_clause(env, clause, protected, scope, body)?
            }
            ElementKind::Extends(ext) if ext.modification.is_some() => {
                let what = "`extends` with modifications in a function or record";
                return Err(EvalError::new(unsupported(what), element.span));
            }
            ElementKind::Extends(ext) => {
                let (base, s) = find_class(env, scope, &ext.base)?;
                gather(env, base, s, body, depth + 1)?;
            }
            ElementKind::Import(_) | ElementKind::Class { .. } => {}
        }
    }
    Ok(())
}

fn declare_clause<'a>(
    env: &'a dyn Env,
    clause: &'a ComponentClause,
    protected: bool,
    scope: ScopeId,
    body: &mut Body<'a>,
) -> Result<(), EvalError> {
    let constant = clause.prefix.variability == Some(Variability::Constant);
    for decl in &clause.components {
        if let Some(condition) = &decl.condition {
            let what = "a conditional component (`if ...`) in a function or record";
            return Err(EvalError::new(unsupported(what), condition.span));
        }
        let binding = binding_of(decl);
        let role = match clause.prefix.causality {
            _ if protected => Role::Protected,
            Some(Causality::Input) => Role::Input,
            Some(Causality::Output) => Role::Output,
            None if body.record && !(constant && binding.is_some()) => Role::Input,
            None => Role::Protected,
        };
        let mut dims: Vec<&Subscript> = decl.subscripts.iter().collect();
        dims.extend(clause.subscripts.iter());
        dims.extend(super::types::short_type_dims(
            env,
            scope,
            &clause.type_name,
        )?);
        body.decls.push(Decl {
            name: &decl.name.name,
            role,
            type_name: &clause.type_name,
            dims,
            binding,
            span: decl.span,
            scope,
        });
    }
    Ok(())
}

/// The expression after `=` in a declaration.
fn binding_of(decl: &ComponentDecl) -> Option<&Expr> {
    let binding = decl.modification.as_ref()?.binding.as_ref()?;
    match &binding.value {
        ModificationValue::Expr(e) => Some(e),
        ModificationValue::Break(_) => None,
    }
}

/// A class for `extends` or `function f = g`: looked up as a function first, then as a class.
fn find_class<'a>(
    env: &'a dyn Env,
    scope: ScopeId,
    name: &Name,
) -> Result<(&'a ClassDef, ScopeId), EvalError> {
    let cref = super::machine::name_ref(name);
    env.function(scope, &cref)
        .or_else(|| env.class(scope, name))
        .ok_or_else(|| {
            let name = name.dotted();
            EvalError::new(EvalErrorKind::UnknownName { name }, cref.span)
        })
}

pub(crate) fn is_builtin_external(ext: &External) -> bool {
    ext.language.as_ref().is_some_and(|l| l.raw == "builtin")
}
