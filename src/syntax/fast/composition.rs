//! The fast path's compositions: element lists, the public, protected, equation and algorithm
//! sections, the external clause and the class annotation, read as `grammar/modelica.pest`
//! reads them and built as `build::class` builds them.

use super::Fast;
use super::lexer::{K, Kw};
use crate::syntax::ast::*;

impl Fast<'_> {
    pub(super) fn composition(&mut self) -> Option<Composition> {
        let elements = self.element_list()?;
        let mut composition = Composition {
            elements,
            sections: Vec::new(),
            external: None,
            annotation: None,
        };
        self.sk();
        loop {
            let section = match (self.peek(), self.peek2()) {
                (K::Kw(Kw::Public), _) => {
                    self.eat_kw(Kw::Public);
                    Section::Public(self.element_list()?)
                }
                (K::Kw(Kw::Protected), _) => {
                    self.eat_kw(Kw::Protected);
                    Section::Protected(self.element_list()?)
                }
                (K::Kw(Kw::Equation), _) | (K::Kw(Kw::Initial), K::Kw(Kw::Equation)) => {
                    self.equation_section()?
                }
                (K::Kw(Kw::Algorithm), _) | (K::Kw(Kw::Initial), K::Kw(Kw::Algorithm)) => {
                    self.algorithm_section()?
                }
                _ => break,
            };
            composition.sections.push(section);
        }
        self.sk();
        if self.at_kw(Kw::External) {
            composition.external = Some(self.external_clause()?);
        }
        self.sk();
        if self.at_kw(Kw::Annotation) {
            composition.annotation = Some(self.annotation()?);
            self.expect(K::Semi)?;
        }
        Some(composition)
    }

    fn external_clause(&mut self) -> Option<External> {
        let start = self.here();
        self.expect_kw(Kw::External)?;
        let language = if self.at(K::Str) {
            Some(self.string()?)
        } else {
            None
        };
        let call = if matches!(self.peek(), K::Ident | K::Dot) {
            Some(self.external_call()?)
        } else {
            None
        };
        let annotation = if self.at_kw(Kw::Annotation) {
            Some(self.annotation()?)
        } else {
            None
        };
        self.expect(K::Semi)?;
        Some(External {
            language,
            call,
            annotation,
            span: self.span(start),
        })
    }

    /// `(component_reference "=")? IDENT "(" expression_list? ")"`.
    fn external_call(&mut self) -> Option<ExternalCall> {
        let output = if self.at(K::Ident) && self.peek2() == K::LParen {
            None
        } else {
            let r = self.component_reference()?;
            self.expect(K::Eq)?;
            Some(r)
        };
        let function = self.ident()?;
        self.expect(K::LParen)?;
        let args = if self.at(K::RParen) {
            Vec::new()
        } else {
            self.expression_list()?
        };
        self.expect(K::RParen)?;
        Some(ExternalCall {
            output,
            function,
            args,
        })
    }
}
