//! The component types of a function put in the flat model, written as what they stand
//! for, so the definition means the same without the library it came from (the run time
//! and the flat Modelica text see only the flat model): a short type of a predefined one
//! (`Units.PressureDifference`, `type Vec3 = Real[3]`) becomes that predefined type with
//! the short type's literal dimensions after the component's own; a record becomes its
//! full name (records called or declared are flat functions of their own). Other types
//! (enumerations, types with other dimensions) stay as written.
//!
//! Reads the library; changes the definition it is given.

use crate::library::ClassId;
use crate::syntax::ast::{
    ClassBody, ClassDef, ClassKind, ExprKind, Ident, Name, Section, Subscript,
};

use super::Instantiator;
use super::lookup::TypeRef;

/// How many short classes one type may pass through.
const MAX_SHORT_CHAIN: usize = 32;

/// What a written type stands for.
enum Plain {
    Predefined(&'static str, Vec<Subscript>),
    Record(String),
}

impl<'a> Instantiator<'a> {
    /// `def` (of function or record `class`) with its component types made plain.
    pub(crate) fn with_plain_types(&self, class: ClassId, mut def: ClassDef) -> ClassDef {
        let (ClassBody::Long { composition: c, .. } | ClassBody::Extends { composition: c, .. }) =
            &mut def.body
        else {
            return def;
        };
        let lists =
            std::iter::once(&mut c.elements).chain(c.sections.iter_mut().filter_map(|s| match s {
                Section::Public(list) | Section::Protected(list) => Some(list),
                _ => None,
            }));
        for list in lists {
            for element in list.iter_mut() {
                let crate::syntax::ast::ElementKind::Component { clause, .. } = &mut element.kind
                else {
                    continue;
                };
                match self.plain_type(class, &clause.type_name) {
                    Some(Plain::Predefined(name, dims)) => {
                        clause.type_name = plain_name(name, false, &clause.type_name);
                        clause.subscripts.extend(dims);
                    }
                    Some(Plain::Record(full)) => {
                        clause.type_name = plain_name(&full, true, &clause.type_name);
                    }
                    None => {}
                }
            }
        }
        def
    }

    /// The predefined type (with the dimensions the short types add) or the record a type
    /// name written in `class` stands for.
    fn plain_type(&self, class: ClassId, name: &Name) -> Option<Plain> {
        let mut found = self.lookup.class(Some(class), name)?;
        let mut dims = Vec::new();
        for _ in 0..MAX_SHORT_CHAIN {
            let id = match found {
                TypeRef::Builtin(t) => {
                    let predefined = match t {
                        crate::flat::ScalarType::Real => "Real",
                        crate::flat::ScalarType::Integer => "Integer",
                        crate::flat::ScalarType::Boolean => "Boolean",
                        crate::flat::ScalarType::String => "String",
                        crate::flat::ScalarType::Enumeration { .. } => return None,
                    };
                    return (!dims.is_empty()
                        || name.parts.len() > 1
                        || name.parts[0].name != predefined)
                        .then_some(Plain::Predefined(predefined, dims));
                }
                TypeRef::Class(id) => id,
            };
            // A type extending a predefined one (`type TypeReal extends Real; end TypeReal;`
            // of Modelica.Icons) stands for it as a short definition would.
            if let Some((ty, _)) = self.lookup.predefined_base(id) {
                found = TypeRef::Builtin(ty);
                continue;
            }
            let def = self.library.def(id)?;
            match &def.body {
                ClassBody::Short {
                    base,
                    subscripts,
                    causality: None,
                    ..
                } if subscripts.iter().all(is_literal) => {
                    dims.extend(subscripts.iter().cloned());
                    found = self.lookup.base_class(id, base)?;
                }
                _ if def.kind == ClassKind::Record && dims.is_empty() => {
                    return Some(Plain::Record(self.library.full_name(id)));
                }
                _ => return None,
            }
        }
        None
    }
}

fn is_literal(s: &Subscript) -> bool {
    matches!(s, Subscript::Expr(e) if matches!(e.kind, ExprKind::Integer(_)))
}

fn plain_name(dotted: &str, global: bool, written: &Name) -> Name {
    Name {
        global,
        parts: name_parts(dotted)
            .into_iter()
            .map(|p| Ident {
                name: p.into(),
                span: written.span,
            })
            .collect(),
        span: written.span,
    }
}

/// The parts of a dotted full name; a quoted part keeps its dots (`'A.B'.c`).
fn name_parts(dotted: &str) -> Vec<&str> {
    let mut parts = Vec::new();
    let (mut start, mut quoted) = (0, false);
    for (k, c) in dotted.char_indices() {
        match c {
            '\'' => quoted = !quoted,
            '.' if !quoted => {
                parts.push(&dotted[start..k]);
                start = k + 1;
            }
            _ => {}
        }
    }
    parts.push(&dotted[start..]);
    parts
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_quoted_part_keeps_its_dots() {
        assert_eq!(super::name_parts("A.B.c"), ["A", "B", "c"]);
        assert_eq!(super::name_parts("'A.B'.c"), ["'A.B'", "c"]);
        assert_eq!(super::name_parts("'Values.Outer'"), ["'Values.Outer'"]);
    }
}
