//! Classes, compositions, elements and modifications.

use super::{Builder, Cursor, P, with_stack};
use crate::syntax::ast::*;
use crate::syntax::error::SyntaxErrorKind;
use crate::syntax::grammar::Rule;

impl Builder {
    pub(crate) fn stored_definition(&mut self, p: P) -> StoredDefinition {
        let span = self.span(&p);
        let mut within = None;
        let mut classes = Vec::new();
        for child in p.into_inner() {
            match child.as_rule() {
                Rule::within_clause => {
                    let mut c = Cursor::new(child);
                    c.flag(Rule::kw_within);
                    within = Some(c.take(Rule::name).map(|n| self.name(n)));
                }
                Rule::stored_class => {
                    let mut c = Cursor::new(child);
                    let is_final = c.flag(Rule::kw_final);
                    classes.push(StoredClass {
                        is_final,
                        class: self.class_definition(c.next()),
                    });
                }
                _ => {}
            }
        }
        StoredDefinition {
            within,
            classes,
            span,
        }
    }

    pub(crate) fn class_definition(&mut self, p: P) -> ClassDef {
        with_stack(|| {
            let span = self.span(&p);
            let mut c = Cursor::new(p);
            let encapsulated = c.flag(Rule::kw_encapsulated);
            let (partial, kind) = self.class_prefixes(c.next());
            let (name, body) = self.class_specifier(c.next().into_inner().next().unwrap());
            ClassDef {
                encapsulated,
                partial,
                kind,
                name,
                body,
                span,
            }
        })
    }

    pub(super) fn class_prefixes(&self, p: P) -> (bool, ClassKind) {
        let mut c = Cursor::new(p);
        let partial = c.flag(Rule::kw_partial);
        let rules: Vec<P> = c.next().into_inner().collect();
        let kind = match rules
            .iter()
            .map(|r| r.as_rule())
            .collect::<Vec<_>>()
            .as_slice()
        {
            [Rule::kw_class] => ClassKind::Class,
            [Rule::kw_model] => ClassKind::Model,
            [Rule::kw_operator, Rule::kw_record] => ClassKind::OperatorRecord,
            [Rule::kw_record] => ClassKind::Record,
            [Rule::kw_block] => ClassKind::Block,
            [Rule::kw_expandable, Rule::kw_connector] => ClassKind::ExpandableConnector,
            [Rule::kw_connector] => ClassKind::Connector,
            [Rule::kw_type] => ClassKind::Type,
            [Rule::kw_package] => ClassKind::Package,
            [Rule::function_prefixes, Rule::kw_function] => function_kind(rules[0].clone()),
            _ => ClassKind::Operator,
        };
        (partial, kind)
    }

    pub(super) fn class_specifier(&mut self, p: P) -> (Ident, ClassBody) {
        let rule = p.as_rule();
        let mut c = Cursor::new(p);
        match rule {
            Rule::long_class_specifier => {
                let name = self.ident(c.next());
                let description = self.description_string(c.next());
                let composition = self.composition(c.next());
                let end_name = self.end_name(&name, &mut c);
                (
                    name,
                    ClassBody::Long {
                        description,
                        composition,
                        end_name,
                    },
                )
            }
            Rule::extends_class_specifier => {
                c.flag(Rule::kw_extends);
                let name = self.ident(c.next());
                let modification = c
                    .take(Rule::class_or_inheritance_modification)
                    .map(|m| self.class_modification(m));
                let description = self.description_string(c.next());
                let composition = self.composition(c.next());
                let end_name = self.end_name(&name, &mut c);
                (
                    name,
                    ClassBody::Extends {
                        modification,
                        description,
                        composition,
                        end_name,
                    },
                )
            }
            Rule::short_class_specifier => self.short_class_specifier(c),
            Rule::enum_class_specifier => self.enum_class_specifier(c),
            _ => self.der_class_specifier(c),
        }
    }

    /// `end Name`, checked against the class name.
    fn end_name(&mut self, name: &Ident, c: &mut Cursor) -> Ident {
        c.flag(Rule::kw_end);
        let end_name = self.ident(c.next());
        if end_name.name != name.name {
            let kind = SyntaxErrorKind::EndNameMismatch {
                class: name.name.to_string(),
                end: end_name.name.to_string(),
                class_span: name.span,
            };
            self.error(kind, end_name.span);
        }
        end_name
    }

    fn short_class_specifier(&mut self, mut c: Cursor) -> (Ident, ClassBody) {
        let name = self.ident(c.next());
        let causality = c.next().into_inner().next().map(|k| match k.as_rule() {
            Rule::kw_input => Causality::Input,
            _ => Causality::Output,
        });
        let base = self.type_specifier(c.next());
        let subscripts = c
            .take(Rule::array_subscripts)
            .map(|s| self.subscripts(s))
            .unwrap_or_default();
        let modification = c
            .take(Rule::class_modification)
            .map(|m| self.class_modification(m));
        let description = self.description(c.next());
        (
            name,
            ClassBody::Short {
                causality,
                base,
                subscripts,
                modification,
                description,
            },
        )
    }

    fn enum_class_specifier(&mut self, mut c: Cursor) -> (Ident, ClassBody) {
        let name = self.ident(c.next());
        c.flag(Rule::kw_enumeration);
        let literals = if c.flag(Rule::enum_colon) {
            EnumLiterals::Open
        } else if let Some(list) = c.take(Rule::enum_list) {
            EnumLiterals::List(
                list.into_inner()
                    .map(|l| self.enumeration_literal(l))
                    .collect(),
            )
        } else {
            EnumLiterals::List(Vec::new())
        };
        let description = self.description(c.next());
        (
            name,
            ClassBody::Enumeration {
                literals,
                description,
            },
        )
    }

    fn enumeration_literal(&mut self, p: P) -> EnumLiteral {
        let mut c = Cursor::new(p);
        let name = self.ident(c.next());
        EnumLiteral {
            name,
            description: self.description(c.next()),
        }
    }

    fn der_class_specifier(&mut self, mut c: Cursor) -> (Ident, ClassBody) {
        let name = self.ident(c.next());
        c.flag(Rule::kw_der);
        let function = self.type_specifier(c.next());
        let mut wrt = Vec::new();
        while let Some(i) = c.take(Rule::IDENT) {
            wrt.push(self.ident(i));
        }
        let description = self.description(c.next());
        (
            name,
            ClassBody::Der {
                function,
                wrt,
                description,
            },
        )
    }

    pub(crate) fn description(&mut self, p: P) -> Description {
        let mut c = Cursor::new(p);
        let strings = self.description_string(c.next());
        let annotation = c.take(Rule::annotation_clause).map(|a| self.annotation(a));
        Description {
            strings,
            annotation,
        }
    }

    fn annotation(&mut self, p: P) -> ClassModification {
        let mut c = Cursor::new(p);
        c.flag(Rule::kw_annotation);
        self.class_modification(c.next())
    }

    fn composition(&mut self, p: P) -> Composition {
        let mut c = Cursor::new(p);
        let elements = self.element_list(c.next());
        let mut composition = Composition {
            elements,
            sections: Vec::new(),
            external: None,
            annotation: None,
        };
        for child in c.rest() {
            match child.as_rule() {
                Rule::public_section => composition
                    .sections
                    .push(Section::Public(self.element_list(last_child(child)))),
                Rule::protected_section => composition
                    .sections
                    .push(Section::Protected(self.element_list(last_child(child)))),
                Rule::equation_section => composition.sections.push(self.equation_section(child)),
                Rule::algorithm_section => composition.sections.push(self.algorithm_section(child)),
                Rule::external_clause => composition.external = Some(self.external_clause(child)),
                _ => {
                    composition.annotation =
                        Some(self.annotation(child.into_inner().next().unwrap()))
                }
            }
        }
        composition
    }

    fn external_clause(&mut self, p: P) -> External {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        c.flag(Rule::kw_external);
        let language = c.take(Rule::STRING).map(|s| self.string(s));
        let call = c.take(Rule::external_function_call).map(|f| {
            let mut c = Cursor::new(f);
            let output = c
                .take(Rule::component_reference)
                .map(|r| self.component_reference(r));
            let function = self.ident(c.next());
            let args = c
                .take(Rule::expression_list)
                .map(|l| self.expression_list(l))
                .unwrap_or_default();
            ExternalCall {
                output,
                function,
                args,
            }
        });
        let annotation = c.take(Rule::annotation_clause).map(|a| self.annotation(a));
        External {
            language,
            call,
            annotation,
            span,
        }
    }

    fn element_list(&mut self, p: P) -> Vec<Element> {
        p.into_inner().map(|e| self.element(e)).collect()
    }

    fn element(&mut self, p: P) -> Element {
        let span = self.span(&p);
        let inner = p.into_inner().next().unwrap();
        let kind = match inner.as_rule() {
            Rule::import_clause => ElementKind::Import(self.import_clause(inner)),
            Rule::extends_clause => ElementKind::Extends(self.extends_clause(inner)),
            _ => self.prefixed_element(inner),
        };
        Element { kind, span }
    }

    fn prefixed_element(&mut self, p: P) -> ElementKind {
        let mut c = Cursor::new(p);
        let mut prefixes = ElementPrefixes {
            redeclare: c.flag(Rule::kw_redeclare),
            is_final: c.flag(Rule::kw_final),
            inner: c.flag(Rule::kw_inner),
            outer: c.flag(Rule::kw_outer),
            replaceable: false,
        };
        let mut element = c.next();
        let mut constraint = None;
        if element.as_rule() == Rule::replaceable_element {
            prefixes.replaceable = true;
            let mut r = Cursor::new(element);
            r.flag(Rule::kw_replaceable);
            element = r.next();
            constraint = r.take(Rule::element_constraint).map(|k| {
                let mut k = Cursor::new(k);
                let clause = self.constraining_clause(k.next());
                Constraint {
                    clause,
                    description: self.description(k.next()),
                }
            });
        }
        match element.as_rule() {
            Rule::class_definition => ElementKind::Class {
                prefixes,
                class: Box::new(self.class_definition(element)),
                constraint,
            },
            _ => ElementKind::Component {
                prefixes,
                clause: self.component_clause(element),
                constraint,
            },
        }
    }

    fn import_clause(&mut self, p: P) -> Import {
        let mut c = Cursor::new(p);
        c.flag(Rule::kw_import);
        let form = c.next();
        let rule = form.as_rule();
        let mut f = Cursor::new(form);
        let kind = match rule {
            Rule::import_renaming => {
                let alias = self.ident(f.next());
                ImportKind::Renaming {
                    alias,
                    name: self.name(f.next()),
                }
            }
            Rule::import_unqualified => ImportKind::Unqualified(self.name(f.next())),
            Rule::import_multiple => {
                let name = self.name(f.next());
                ImportKind::Multiple {
                    name,
                    idents: f.rest().map(|i| self.ident(i)).collect(),
                }
            }
            _ => ImportKind::Qualified(self.name(f.next())),
        };
        Import {
            kind,
            description: self.description(c.next()),
        }
    }

    fn extends_clause(&mut self, p: P) -> Extends {
        let mut c = Cursor::new(p);
        c.flag(Rule::kw_extends);
        let base = self.type_specifier(c.next());
        let modification = c
            .take(Rule::class_or_inheritance_modification)
            .map(|m| self.class_modification(m));
        let annotation = c.take(Rule::annotation_clause).map(|a| self.annotation(a));
        Extends {
            base,
            modification,
            annotation,
        }
    }

    pub(super) fn constraining_clause(&mut self, p: P) -> ConstrainingClause {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        c.flag(Rule::kw_constrainedby);
        let base = self.type_specifier(c.next());
        let modification = c
            .take(Rule::class_modification)
            .map(|m| self.class_modification(m));
        ConstrainingClause {
            base,
            modification,
            span,
        }
    }

    pub(crate) fn component_clause(&mut self, p: P) -> ComponentClause {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        let prefix = type_prefix(c.next());
        let type_name = self.type_specifier(c.next());
        let subscripts = c
            .take(Rule::array_subscripts)
            .map(|s| self.subscripts(s))
            .unwrap_or_default();
        let components = c
            .next()
            .into_inner()
            .map(|d| self.component_declaration(d))
            .collect();
        ComponentClause {
            prefix,
            type_name,
            subscripts,
            components,
            span,
        }
    }

    /// `component_declaration` and `component_declaration1` (the latter has no condition).
    pub(super) fn component_declaration(&mut self, p: P) -> ComponentDecl {
        let span = self.span(&p);
        let mut c = Cursor::new(p);
        let mut d = Cursor::new(c.next());
        let name = self.ident(d.next());
        let subscripts = d
            .take(Rule::array_subscripts)
            .map(|s| self.subscripts(s))
            .unwrap_or_default();
        let modification = d.take(Rule::modification).map(|m| self.modification(m));
        let condition = c
            .take(Rule::condition_attribute)
            .map(|a| self.expression(last_child(a)));
        let description = self.description(c.next());
        ComponentDecl {
            name,
            subscripts,
            modification,
            condition,
            description,
            span,
        }
    }
}

fn function_kind(prefixes: P) -> ClassKind {
    let mut purity = Purity::Unspecified;
    let mut operator = false;
    for k in prefixes.into_inner() {
        match k.as_rule() {
            Rule::kw_pure => purity = Purity::Pure,
            Rule::kw_impure => purity = Purity::Impure,
            _ => operator = true,
        }
    }
    ClassKind::Function { purity, operator }
}

pub(super) fn type_prefix(p: P) -> TypePrefix {
    let mut prefix = TypePrefix::default();
    for k in p.into_inner() {
        match k.as_rule() {
            Rule::kw_flow => prefix.connection = Some(Connection::Flow),
            Rule::kw_stream => prefix.connection = Some(Connection::Stream),
            Rule::kw_discrete => prefix.variability = Some(Variability::Discrete),
            Rule::kw_parameter => prefix.variability = Some(Variability::Parameter),
            Rule::kw_constant => prefix.variability = Some(Variability::Constant),
            Rule::kw_input => prefix.causality = Some(Causality::Input),
            _ => prefix.causality = Some(Causality::Output),
        }
    }
    prefix
}

/// The last child of a pair (the payload after its leading keywords).
pub(crate) fn last_child(p: P) -> P {
    p.into_inner()
        .last()
        .expect("grammar guarantees a child here")
}
