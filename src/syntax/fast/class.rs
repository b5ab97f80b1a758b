//! The fast path's files, classes, compositions and elements, read as
//! `grammar/modelica.pest` reads them and built as `build::class` builds them.

use super::Fast;
use super::lexer::{K, Kw};
use crate::syntax::ast::*;

impl Fast<'_> {
    /// `stored_definition = SOI BOM? within_clause? stored_class* EOI`.
    pub(super) fn stored_definition(&mut self) -> Option<StoredDefinition> {
        self.sk();
        let mut within = None;
        if self.eat_kw(Kw::Within) {
            let name = if self.at(K::Ident) {
                Some(self.name()?)
            } else {
                None
            };
            self.expect(K::Semi)?;
            within = Some(name);
        }
        let mut classes = Vec::new();
        while !self.at(K::Eof) {
            let is_final = self.eat_kw(Kw::Final);
            let class = self.class_definition()?;
            self.expect(K::Semi)?;
            classes.push(StoredClass { is_final, class });
        }
        self.bump();
        Some(StoredDefinition {
            within,
            classes,
            span: self.span(0),
        })
    }

    /// `class_definition = encapsulated? class_prefixes class_specifier`.
    pub(super) fn class_definition(&mut self) -> Option<ClassDef> {
        self.nested(|p| {
            let start = p.here();
            let encapsulated = p.eat_kw(Kw::Encapsulated);
            let (partial, kind) = p.class_prefixes()?;
            let (name, body) = p.class_specifier(true)?;
            Some(ClassDef {
                encapsulated,
                partial,
                kind,
                name,
                body,
                span: p.span(start),
            })
        })
    }

    /// `class_prefixes = partial? class_kind`.
    pub(super) fn class_prefixes(&mut self) -> Option<(bool, ClassKind)> {
        let partial = self.eat_kw(Kw::Partial);
        let K::Kw(kw) = self.peek() else {
            return None;
        };
        let kind = match kw {
            Kw::Class => ClassKind::Class,
            Kw::Model => ClassKind::Model,
            Kw::Record => ClassKind::Record,
            Kw::Block => ClassKind::Block,
            Kw::Connector => ClassKind::Connector,
            Kw::Type => ClassKind::Type,
            Kw::Package => ClassKind::Package,
            Kw::Expandable => {
                self.eat_kw(Kw::Expandable);
                ClassKind::ExpandableConnector
            }
            Kw::Operator if self.peek2() == K::Kw(Kw::Record) => {
                self.eat_kw(Kw::Operator);
                ClassKind::OperatorRecord
            }
            Kw::Operator if self.peek2() != K::Kw(Kw::Function) => ClassKind::Operator,
            Kw::Pure | Kw::Impure | Kw::Operator | Kw::Function => {
                return Some((partial, self.function_kind()?));
            }
            _ => return None,
        };
        let last = match kind {
            ClassKind::ExpandableConnector => Kw::Connector,
            ClassKind::OperatorRecord => Kw::Record,
            _ => kw,
        };
        self.expect_kw(last)?;
        Some((partial, kind))
    }

    /// `function_prefixes function`.
    fn function_kind(&mut self) -> Option<ClassKind> {
        let purity = if self.eat_kw(Kw::Pure) {
            Purity::Pure
        } else if self.eat_kw(Kw::Impure) {
            Purity::Impure
        } else {
            Purity::Unspecified
        };
        let operator = self.eat_kw(Kw::Operator);
        self.expect_kw(Kw::Function)?;
        Some(ClassKind::Function { purity, operator })
    }

    /// `class_specifier`; `long` allows the long forms (a short class definition of a
    /// redeclaration has only the enumeration and short forms).
    pub(super) fn class_specifier(&mut self, long: bool) -> Option<(Ident, ClassBody)> {
        if self.at_kw(Kw::Extends) {
            return if long { self.extends_specifier() } else { None };
        }
        if self.peek2() != K::Eq {
            return if long { self.long_specifier() } else { None };
        }
        let name = self.ident()?;
        self.expect(K::Eq)?;
        match self.peek() {
            K::Kw(Kw::Enumeration) => self.enum_specifier(name),
            K::Kw(Kw::Der) => self.der_specifier(name),
            _ => self.short_specifier(name),
        }
    }

    fn long_specifier(&mut self) -> Option<(Ident, ClassBody)> {
        let name = self.ident()?;
        let description = self.description_string()?;
        let composition = self.composition()?;
        let end_name = self.end_name(&name)?;
        let body = ClassBody::Long {
            description,
            composition,
            end_name,
        };
        Some((name, body))
    }

    fn extends_specifier(&mut self) -> Option<(Ident, ClassBody)> {
        self.expect_kw(Kw::Extends)?;
        let name = self.ident()?;
        self.sk();
        let modification = if self.at(K::LParen) {
            Some(self.class_modification(true)?)
        } else {
            None
        };
        let description = self.description_string()?;
        let composition = self.composition()?;
        let end_name = self.end_name(&name)?;
        let body = ClassBody::Extends {
            modification,
            description,
            composition,
            end_name,
        };
        Some((name, body))
    }

    /// `end Name`, which must repeat the class name (else the builder reports it).
    fn end_name(&mut self, name: &Ident) -> Option<Ident> {
        self.expect_kw(Kw::End)?;
        let end_name = self.ident()?;
        (end_name.name == name.name).then_some(end_name)
    }

    fn short_specifier(&mut self, name: Ident) -> Option<(Ident, ClassBody)> {
        let causality = if self.eat_kw(Kw::Input) {
            Some(Causality::Input)
        } else if self.eat_kw(Kw::Output) {
            Some(Causality::Output)
        } else {
            None
        };
        let base = self.type_specifier()?;
        self.sk();
        let subscripts = if self.at(K::LBrack) {
            self.subscripts()?
        } else {
            Vec::new()
        };
        self.sk();
        let modification = if self.at(K::LParen) {
            Some(self.class_modification(false)?)
        } else {
            None
        };
        let description = self.description()?;
        let body = ClassBody::Short {
            causality,
            base,
            subscripts,
            modification,
            description,
        };
        Some((name, body))
    }

    fn enum_specifier(&mut self, name: Ident) -> Option<(Ident, ClassBody)> {
        self.expect_kw(Kw::Enumeration)?;
        self.expect(K::LParen)?;
        let literals = if self.eat(K::Colon) {
            EnumLiterals::Open
        } else {
            let mut list = Vec::new();
            if self.at(K::Ident) {
                list.push(self.enumeration_literal()?);
                while self.eat(K::Comma) {
                    list.push(self.enumeration_literal()?);
                }
            }
            EnumLiterals::List(list)
        };
        self.expect(K::RParen)?;
        let description = self.description()?;
        let body = ClassBody::Enumeration {
            literals,
            description,
        };
        Some((name, body))
    }

    fn enumeration_literal(&mut self) -> Option<EnumLiteral> {
        let name = self.ident()?;
        Some(EnumLiteral {
            name,
            description: self.description()?,
        })
    }

    fn der_specifier(&mut self, name: Ident) -> Option<(Ident, ClassBody)> {
        self.expect_kw(Kw::Der)?;
        self.expect(K::LParen)?;
        let function = self.type_specifier()?;
        self.expect(K::Comma)?;
        let mut wrt = vec![self.ident()?];
        while self.eat(K::Comma) {
            wrt.push(self.ident()?);
        }
        self.expect(K::RParen)?;
        let description = self.description()?;
        let body = ClassBody::Der {
            function,
            wrt,
            description,
        };
        Some((name, body))
    }

    /// `description = description_string annotation_clause?`.
    pub(super) fn description(&mut self) -> Option<Description> {
        let strings = self.description_string()?;
        self.sk();
        let annotation = if self.at_kw(Kw::Annotation) {
            Some(self.annotation()?)
        } else {
            None
        };
        Some(Description {
            strings,
            annotation,
        })
    }

    pub(super) fn annotation(&mut self) -> Option<ClassModification> {
        self.expect_kw(Kw::Annotation)?;
        self.class_modification(false)
    }

    /// `element_list = (element ";")*`.
    pub(super) fn element_list(&mut self) -> Option<Vec<Element>> {
        self.sk();
        let mut elements = Vec::new();
        while starts_element(self.peek()) {
            let start = self.here();
            let kind = match self.peek() {
                K::Kw(Kw::Import) => ElementKind::Import(self.import_clause()?),
                K::Kw(Kw::Extends) => ElementKind::Extends(self.extends_clause()?),
                _ => self.prefixed_element()?,
            };
            elements.push(Element {
                kind,
                span: self.span(start),
            });
            self.expect(K::Semi)?;
        }
        Some(elements)
    }

    fn prefixed_element(&mut self) -> Option<ElementKind> {
        let mut prefixes = ElementPrefixes {
            redeclare: self.eat_kw(Kw::Redeclare),
            is_final: self.eat_kw(Kw::Final),
            inner: self.eat_kw(Kw::Inner),
            outer: self.eat_kw(Kw::Outer),
            replaceable: false,
        };
        prefixes.replaceable = self.eat_kw(Kw::Replaceable);
        let class = if is_class_word(self.peek()) {
            Some(Box::new(self.class_definition()?))
        } else {
            None
        };
        let clause = match class {
            Some(_) => None,
            None => Some(self.component_clause()?),
        };
        let constraint = if prefixes.replaceable {
            self.sk();
            if self.at_kw(Kw::Constrainedby) {
                let clause = self.constraining_clause()?;
                Some(Constraint {
                    clause,
                    description: self.description()?,
                })
            } else {
                None
            }
        } else {
            None
        };
        Some(match (class, clause) {
            (Some(class), _) => ElementKind::Class {
                prefixes,
                class,
                constraint,
            },
            (None, clause) => ElementKind::Component {
                prefixes,
                clause: clause?,
                constraint,
            },
        })
    }

    fn import_clause(&mut self) -> Option<Import> {
        self.expect_kw(Kw::Import)?;
        let kind = if self.peek2() == K::Eq {
            let alias = self.ident()?;
            self.expect(K::Eq)?;
            ImportKind::Renaming {
                alias,
                name: self.name()?,
            }
        } else {
            let name = self.name()?;
            self.import_tail(name)?
        };
        Some(Import {
            kind,
            description: self.description()?,
        })
    }

    /// After the name of an import: `.*`, `.{a, b}` or nothing.
    fn import_tail(&mut self, name: Name) -> Option<ImportKind> {
        let star = self.op_text() == Some(".*");
        if star || (self.at(K::Dot) && self.peek2() == K::Op) {
            self.sk();
            self.bump();
            if !star {
                if self.op_text() != Some("*") {
                    return None;
                }
                self.eat(K::Op);
            }
            return Some(ImportKind::Unqualified(name));
        }
        if self.at(K::Dot) && self.peek2() == K::LBrace {
            self.eat(K::Dot);
            self.eat(K::LBrace);
            let mut idents = vec![self.ident()?];
            while self.eat(K::Comma) {
                idents.push(self.ident()?);
            }
            self.expect(K::RBrace)?;
            return Some(ImportKind::Multiple { name, idents });
        }
        Some(ImportKind::Qualified(name))
    }

    fn extends_clause(&mut self) -> Option<Extends> {
        self.expect_kw(Kw::Extends)?;
        let base = self.type_specifier()?;
        self.sk();
        let modification = if self.at(K::LParen) {
            Some(self.class_modification(true)?)
        } else {
            None
        };
        self.sk();
        let annotation = if self.at_kw(Kw::Annotation) {
            Some(self.annotation()?)
        } else {
            None
        };
        Some(Extends {
            base,
            modification,
            annotation,
        })
    }

    /// `component_clause = type_prefix type_specifier array_subscripts? component_list`.
    fn component_clause(&mut self) -> Option<ComponentClause> {
        let start = self.here();
        let prefix = self.type_prefix();
        let type_name = self.type_specifier()?;
        self.sk();
        let subscripts = if self.at(K::LBrack) {
            self.subscripts()?
        } else {
            Vec::new()
        };
        let mut components = vec![self.component_declaration(true)?];
        while self.eat(K::Comma) {
            components.push(self.component_declaration(true)?);
        }
        Some(ComponentClause {
            prefix,
            type_name,
            subscripts,
            components,
            span: self.span(start),
        })
    }

    /// `type_prefix`: flow/stream, then variability, then causality, each optional.
    pub(super) fn type_prefix(&mut self) -> TypePrefix {
        let mut prefix = TypePrefix::default();
        if self.eat_kw(Kw::Flow) {
            prefix.connection = Some(Connection::Flow);
        } else if self.eat_kw(Kw::Stream) {
            prefix.connection = Some(Connection::Stream);
        }
        for (kw, v) in [
            (Kw::Discrete, Variability::Discrete),
            (Kw::Parameter, Variability::Parameter),
            (Kw::Constant, Variability::Constant),
        ] {
            if prefix.variability.is_none() && self.eat_kw(kw) {
                prefix.variability = Some(v);
            }
        }
        if self.eat_kw(Kw::Input) {
            prefix.causality = Some(Causality::Input);
        } else if self.eat_kw(Kw::Output) {
            prefix.causality = Some(Causality::Output);
        }
        prefix
    }

    /// `component_declaration` (with a condition when `conditional`) or
    /// `component_declaration1`.
    pub(super) fn component_declaration(&mut self, conditional: bool) -> Option<ComponentDecl> {
        let start = self.here();
        let name = self.ident()?;
        self.sk();
        let subscripts = if self.at(K::LBrack) {
            self.subscripts()?
        } else {
            Vec::new()
        };
        self.sk();
        let modification = if matches!(self.peek(), K::LParen | K::Eq | K::Assign) {
            Some(self.modification()?)
        } else {
            None
        };
        self.sk();
        let condition = if conditional && self.eat_kw(Kw::If) {
            Some(self.expression()?)
        } else {
            None
        };
        let description = self.description()?;
        Some(ComponentDecl {
            name,
            subscripts,
            modification,
            condition,
            description,
            span: self.span(start),
        })
    }
}

/// Whether an element can begin with this token (else the element list ends).
fn starts_element(k: K) -> bool {
    match k {
        K::Ident | K::Dot => true,
        K::Kw(kw) => {
            matches!(
                kw,
                Kw::Import
                    | Kw::Extends
                    | Kw::Redeclare
                    | Kw::Final
                    | Kw::Inner
                    | Kw::Outer
                    | Kw::Replaceable
                    | Kw::Flow
                    | Kw::Stream
                    | Kw::Discrete
                    | Kw::Parameter
                    | Kw::Constant
                    | Kw::Input
                    | Kw::Output
            ) || is_class_word(k)
        }
        _ => false,
    }
}

/// The grammar's `class_word`: a keyword that begins a class definition.
pub(super) fn is_class_word(k: K) -> bool {
    matches!(
        k,
        K::Kw(
            Kw::Encapsulated
                | Kw::Partial
                | Kw::Class
                | Kw::Model
                | Kw::Operator
                | Kw::Record
                | Kw::Block
                | Kw::Expandable
                | Kw::Connector
                | Kw::Type
                | Kw::Package
                | Kw::Function
                | Kw::Pure
                | Kw::Impure
        )
    )
}
