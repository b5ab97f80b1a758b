//! The fast path's modifications and redeclarations, read as `grammar/modelica.pest` reads
//! them and built as `build::modification` builds them.

use super::Fast;
use super::lexer::{K, Kw};
use crate::syntax::ast::*;

impl Fast<'_> {
    /// `class_modification ("=" value)? | "=" value | ":=" value`.
    pub(super) fn modification(&mut self) -> Option<Modification> {
        let assign = self.at(K::Assign);
        if !self.at(K::LParen) {
            if !(self.eat(K::Eq) || self.eat(K::Assign)) {
                return None;
            }
            return Some(Modification {
                arguments: None,
                binding: Some(self.modification_value(assign)?),
            });
        }
        let arguments = Some(self.class_modification(false)?);
        self.sk();
        let binding = if self.eat(K::Eq) {
            Some(self.modification_value(false)?)
        } else {
            None
        };
        Some(Modification { arguments, binding })
    }

    /// `modification_expression = break | expression`.
    fn modification_value(&mut self, assign: bool) -> Option<Binding> {
        let value = if self.at_kw(Kw::Break) {
            self.sk();
            let t = self.bump();
            ModificationValue::Break(self.tok_span(t))
        } else {
            ModificationValue::Expr(self.expression()?)
        };
        Some(Binding { assign, value })
    }

    /// `class_modification`, or with `inheritance` `class_or_inheritance_modification`
    /// (which also takes `break x` and `break connect(a, b)`).
    pub(super) fn class_modification(&mut self, inheritance: bool) -> Option<ClassModification> {
        self.nested(|p| {
            let start = p.here();
            p.expect(K::LParen)?;
            let mut arguments = Vec::new();
            if !p.at(K::RParen) {
                loop {
                    if inheritance && p.at_kw(Kw::Break) {
                        arguments.push(p.inheritance_break()?);
                    } else {
                        arguments.push(p.argument()?);
                    }
                    if !p.eat(K::Comma) {
                        break;
                    }
                }
            }
            p.expect(K::RParen)?;
            Some(ClassModification {
                arguments,
                span: p.span(start),
            })
        })
    }

    /// `break (connect_clause | IDENT)`.
    fn inheritance_break(&mut self) -> Option<Argument> {
        self.expect_kw(Kw::Break)?;
        if !self.eat_kw(Kw::Connect) {
            return Some(Argument::Break(InheritanceBreak::Element(self.ident()?)));
        }
        self.expect(K::LParen)?;
        let from = self.component_reference()?;
        self.expect(K::Comma)?;
        let to = self.component_reference()?;
        self.expect(K::RParen)?;
        Some(Argument::Break(InheritanceBreak::Connect(from, to)))
    }

    /// `element_redeclaration | element_modification_or_replaceable`.
    fn argument(&mut self) -> Option<Argument> {
        let start = self.here();
        let redeclare = self.eat_kw(Kw::Redeclare);
        let each = self.eat_kw(Kw::Each);
        let is_final = self.eat_kw(Kw::Final);
        let (replaceable, element, constraint) = if self.at_kw(Kw::Replaceable) {
            self.element_replaceable()?
        } else if redeclare {
            (false, self.redeclared_element()?, None)
        } else {
            let modification = self.element_modification(each, is_final)?;
            return Some(Argument::Modify(modification));
        };
        Some(Argument::Redeclare(ElementRedeclaration {
            redeclare,
            each,
            is_final,
            replaceable,
            element,
            constraint,
            span: self.span(start),
        }))
    }

    /// `element_modification = name modification? description_string`.
    fn element_modification(&mut self, each: bool, is_final: bool) -> Option<ElementModification> {
        let start = self.here();
        let name = self.name()?;
        self.sk();
        let modification = if matches!(self.peek(), K::LParen | K::Eq | K::Assign) {
            Some(self.modification()?)
        } else {
            None
        };
        let description = self.description_string()?;
        Some(ElementModification {
            each,
            is_final,
            name,
            modification,
            description,
            span: self.span(start),
        })
    }

    /// `replaceable (short_class_definition | component_clause1) constraining_clause?`.
    fn element_replaceable(
        &mut self,
    ) -> Option<(bool, RedeclaredElement, Option<ConstrainingClause>)> {
        self.expect_kw(Kw::Replaceable)?;
        let element = self.redeclared_element()?;
        self.sk();
        let constraint = if self.at_kw(Kw::Constrainedby) {
            Some(self.constraining_clause()?)
        } else {
            None
        };
        Some((true, element, constraint))
    }

    /// `short_class_definition` or `component_clause1`.
    fn redeclared_element(&mut self) -> Option<RedeclaredElement> {
        let start = self.here();
        if matches!(self.peek(), K::Kw(Kw::Encapsulated)) {
            return None;
        }
        if super::class::is_class_word(self.peek()) {
            let (partial, kind) = self.class_prefixes()?;
            let (name, body) = self.class_specifier(false)?;
            let class = ClassDef {
                encapsulated: false,
                partial,
                kind,
                name,
                body,
                span: self.span(start),
            };
            return Some(RedeclaredElement::Class(Box::new(class)));
        }
        let prefix = self.type_prefix();
        let type_name = self.type_specifier()?;
        let components = vec![self.component_declaration(false)?];
        Some(RedeclaredElement::Component(ComponentClause {
            prefix,
            type_name,
            subscripts: Vec::new(),
            components,
            span: self.span(start),
        }))
    }

    /// `constrainedby type_specifier class_modification?`.
    pub(super) fn constraining_clause(&mut self) -> Option<ConstrainingClause> {
        let start = self.here();
        self.expect_kw(Kw::Constrainedby)?;
        let base = self.type_specifier()?;
        self.sk();
        let modification = if self.at(K::LParen) {
            Some(self.class_modification(false)?)
        } else {
            None
        };
        Some(ConstrainingClause {
            base,
            modification,
            span: self.span(start),
        })
    }
}
