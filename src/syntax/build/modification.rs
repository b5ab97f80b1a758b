//! Modifications and redeclarations: `(a = 1, b(c = 2))`, `redeclare ...`, `break x`.

use super::class::{last_child, type_prefix};
use super::{Builder, Cursor, P, with_stack};
use crate::syntax::ast::*;
use crate::syntax::grammar::Rule;

impl Builder {
    pub(super) fn modification(&mut self, p: P) -> Modification {
        let assign = p.as_str().starts_with(":=");
        let mut c = Cursor::new(p);
        let arguments = c
            .take(Rule::class_modification)
            .map(|m| self.class_modification(m));
        let binding = c.take(Rule::modification_expression).map(|v| {
            let inner = v.into_inner().next().unwrap();
            let value = match inner.as_rule() {
                Rule::kw_break => ModificationValue::Break(self.span(&inner)),
                _ => ModificationValue::Expr(self.expression(inner)),
            };
            Binding { assign, value }
        });
        Modification { arguments, binding }
    }

    /// `class_modification` and `class_or_inheritance_modification`.
    pub(crate) fn class_modification(&mut self, p: P) -> ClassModification {
        with_stack(|| {
            let span = self.span(&p);
            let mut arguments = Vec::new();
            for child in p.into_inner() {
                match child.as_rule() {
                    Rule::argument_list => {
                        arguments.extend(child.into_inner().map(|a| self.argument(a)))
                    }
                    Rule::inheritance_modification => {
                        arguments.push(self.inheritance_modification(child))
                    }
                    _ => arguments.push(self.argument(child)),
                }
            }
            ClassModification { arguments, span }
        })
    }

    pub(super) fn inheritance_modification(&mut self, p: P) -> Argument {
        let target = last_child(p);
        if target.as_rule() == Rule::IDENT {
            return Argument::Break(InheritanceBreak::Element(self.ident(target)));
        }
        let mut c = Cursor::new(target);
        c.flag(Rule::kw_connect);
        let from = self.component_reference(c.next());
        Argument::Break(InheritanceBreak::Connect(
            from,
            self.component_reference(c.next()),
        ))
    }

    pub(super) fn argument(&mut self, p: P) -> Argument {
        let inner = p.into_inner().next().unwrap();
        let span = self.span(&inner);
        let is_redeclare = inner.as_rule() == Rule::element_redeclaration;
        let mut c = Cursor::new(inner);
        let redeclare = c.flag(Rule::kw_redeclare);
        let each = c.flag(Rule::kw_each);
        let is_final = c.flag(Rule::kw_final);
        let target = c.next();
        if target.as_rule() == Rule::element_modification {
            return Argument::Modify(self.element_modification(target, each, is_final));
        }
        let (replaceable, element, constraint) = match target.as_rule() {
            Rule::element_replaceable => self.element_replaceable(target),
            _ => (false, self.redeclared_element(target), None),
        };
        debug_assert!(is_redeclare == redeclare);
        Argument::Redeclare(ElementRedeclaration {
            redeclare,
            each,
            is_final,
            replaceable,
            element,
            constraint,
            span,
        })
    }

    pub(super) fn element_modification(
        &mut self,
        p: P,
        each: bool,
        is_final: bool,
    ) -> ElementModification {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        let name = self.name(c.next());
        let modification = c.take(Rule::modification).map(|m| self.modification(m));
        let description = self.description_string(c.next());
        ElementModification {
            each,
            is_final,
            name,
            modification,
            description,
            span,
        }
    }

    pub(super) fn element_replaceable(
        &mut self,
        p: P,
    ) -> (bool, RedeclaredElement, Option<ConstrainingClause>) {
        let mut c = Cursor::new(p);
        c.flag(Rule::kw_replaceable);
        let element = self.redeclared_element(c.next());
        let constraint = c
            .take(Rule::constraining_clause)
            .map(|k| self.constraining_clause(k));
        (true, element, constraint)
    }

    /// `short_class_definition` or `component_clause1`.
    pub(super) fn redeclared_element(&mut self, p: P) -> RedeclaredElement {
        let span = self.span(&p);
        let rule = p.as_rule();
        let mut c = Cursor::new(p);
        if rule == Rule::short_class_definition {
            let (partial, kind) = self.class_prefixes(c.next());
            let (name, body) = self.class_specifier(c.next());
            let class = ClassDef {
                encapsulated: false,
                partial,
                kind,
                name,
                body,
                span,
            };
            return RedeclaredElement::Class(Box::new(class));
        }
        let prefix = type_prefix(c.next());
        let type_name = self.type_specifier(c.next());
        let components = vec![self.component_declaration(c.next())];
        RedeclaredElement::Component(ComponentClause {
            prefix,
            type_name,
            subscripts: Vec::new(),
            components,
            span,
        })
    }
}
