//! Declared types of function variables and record fields, as far as evaluation needs them:
//! which built-in type a name stands for (through `type P = Real(...)` chains), which
//! records and enumerations exist, and the conversion of a value to its variable's type.
//!
//! Reads type names and, through [`Env::class`], their definitions. Produces a [`VarType`]
//! (`Unknown` when the environment cannot say) and converted values.

use super::EvalError;
use super::arrays::to_real;
use super::error::{KindResult, wrong_type};
use super::{Env, ScopeId, Value};
use crate::syntax::ast::{
    ClassBody, ClassDef, ClassKind, EnumLiterals, ExprKind, Ident, Name, Span, Subscript,
};

/// How deep `type A = B; type B = C; ...` chains are followed.
const MAX_ALIAS_DEPTH: usize = 32;

/// The type of a variable, as far as evaluation cares.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enum,
    Record,
    /// Not known to the environment: values are taken as they are.
    Unknown,
}

/// A resolved type name; for records also the class, to build default values from.
pub(crate) struct Resolved<'e> {
    pub(crate) ty: VarType,
    pub(crate) record: Option<(&'e ClassDef, ScopeId)>,
}

/// The type `name` stands for, looked up from `scope`.
pub(crate) fn resolve<'e>(env: &'e dyn Env, scope: ScopeId, name: &Name) -> Resolved<'e> {
    let (mut scope, mut name) = (scope, name.clone());
    for _ in 0..MAX_ALIAS_DEPTH {
        if let [only] = name.parts.as_slice() {
            let ty = match only.name.as_str() {
                "Real" => Some(VarType::Real),
                "Integer" => Some(VarType::Integer),
                "Boolean" => Some(VarType::Boolean),
                "String" => Some(VarType::String),
                _ => None,
            };
            if let Some(ty) = ty {
                return Resolved { ty, record: None };
            }
        }
        let Some((def, s)) = env.class(scope, &name) else {
            break;
        };
        match &def.body {
            ClassBody::Short { base, .. } => (scope, name) = (s, base.clone()),
            ClassBody::Enumeration { .. } => return plain(VarType::Enum),
            _ if matches!(def.kind, ClassKind::Record | ClassKind::OperatorRecord) => {
                return Resolved {
                    ty: VarType::Record,
                    record: Some((def, s)),
                };
            }
            _ => break,
        }
    }
    plain(VarType::Unknown)
}

/// The array dimensions that the short type definitions behind `name` add after a
/// variable's own (spec 4.5.1: `type A = Real[2]; type B = A[3];` makes `B b` a
/// `Real[3, 2]`), outermost first. Only literal sizes: a size written as an expression
/// would be evaluated where the variable is declared, not where its type is (an error).
pub(crate) fn short_type_dims<'e>(
    env: &'e dyn Env,
    scope: ScopeId,
    name: &Name,
) -> Result<Vec<&'e Subscript>, EvalError> {
    let (mut scope, mut name) = (scope, name.clone());
    let mut dims = Vec::new();
    for _ in 0..MAX_ALIAS_DEPTH {
        let Some((def, s)) = env.class(scope, &name) else {
            break;
        };
        let ClassBody::Short {
            base, subscripts, ..
        } = &def.body
        else {
            break;
        };
        for sub in subscripts {
            let literal =
                matches!(sub, Subscript::Expr(e) if matches!(e.kind, ExprKind::Integer(_)));
            if !literal {
                let what = "a size of a short type definition that is not an Integer literal, in a function or record";
                return Err(EvalError::new(super::error::unsupported(what), name.span));
            }
            dims.push(sub);
        }
        (scope, name) = (s, base.clone());
    }
    Ok(dims)
}

fn plain<'e>(ty: VarType) -> Resolved<'e> {
    Resolved { ty, record: None }
}

/// Converts `v` to type `ty`: Integers become Real for a Real variable (also in arrays);
/// other mismatches are errors naming `what`.
pub(crate) fn coerce(ty: &VarType, v: Value, what: impl FnOnce() -> String) -> KindResult<Value> {
    let fits = |f: fn(&Value) -> bool| v.scalars().iter().all(f);
    let (ok, expected) = match ty {
        VarType::Unknown => return Ok(v),
        VarType::Real => (
            fits(|e| matches!(e, Value::Real(_) | Value::Integer(_))),
            "Real",
        ),
        VarType::Integer => (fits(|e| matches!(e, Value::Integer(_))), "Integer"),
        VarType::Boolean => (fits(|e| matches!(e, Value::Boolean(_))), "Boolean"),
        VarType::String => (fits(|e| matches!(e, Value::String(_))), "String"),
        VarType::Enum => (
            fits(|e| matches!(e, Value::Enum { .. })),
            "an enumeration literal",
        ),
        VarType::Record => (fits(|e| matches!(e, Value::Record { .. })), "a record"),
    };
    match (ok, ty) {
        (true, VarType::Real) => Ok(to_real(v)),
        (true, _) => Ok(v),
        (false, _) => Err(wrong_type(what(), expected, v.type_text())),
    }
}

/// Whether a value of sizes `found` fits declared sizes (`None` is `:`).
pub(crate) fn fits(declared: &[Option<usize>], found: &[usize]) -> bool {
    declared.len() == found.len()
        && declared
            .iter()
            .zip(found)
            .all(|(d, f)| d.is_none_or(|d| d == *f))
}

/// The default element of a variable of type `ty` that is allocated before it is assigned
/// (an array declared with its sizes); `None` when there is none to give.
pub(crate) fn default_element(ty: &VarType) -> Option<Value> {
    match ty {
        VarType::Real | VarType::Unknown => Some(Value::Real(0.0)),
        VarType::Integer => Some(Value::Integer(0)),
        VarType::Boolean => Some(Value::Boolean(false)),
        VarType::String => Some(Value::String(String::new())),
        VarType::Enum | VarType::Record => None,
    }
}

/// The literals of the enumeration type written `type_name` (dotted), if the environment
/// knows it.
pub(crate) fn enum_literals(env: &dyn Env, scope: ScopeId, type_name: &str) -> Option<Vec<String>> {
    let (mut scope, mut name) = (scope, dotted_name(type_name));
    for _ in 0..MAX_ALIAS_DEPTH {
        let (def, s) = env.class(scope, &name)?;
        match &def.body {
            ClassBody::Short { base, .. } => (scope, name) = (s, base.clone()),
            ClassBody::Enumeration {
                literals: EnumLiterals::List(list),
                ..
            } => return Some(list.iter().map(|l| l.name.name.to_string()).collect()),
            _ => return None,
        }
    }
    None
}

fn dotted_name(text: &str) -> Name {
    let parts = text
        .split('.')
        .map(|p| Ident {
            name: p.into(),
            span: Span::default(),
        })
        .collect();
    Name {
        global: false,
        parts,
        span: Span::default(),
    }
}
