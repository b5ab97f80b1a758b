//! The one-line parts of elements: modifications, component clauses, descriptions, class
//! specifiers of the short forms, element prefixes and imports.
//!
//! Everything here fits on one line except a long class definition inside a redeclaration,
//! which the grammar does not allow there and which is printed anyway through
//! [`Printer::class_def`].

use super::Printer;
use crate::syntax::ast::*;

fn class_kind(kind: ClassKind) -> &'static str {
    use ClassKind::*;
    match kind {
        Class => "class",
        Model => "model",
        Record => "record",
        OperatorRecord => "operator record",
        Block => "block",
        Connector => "connector",
        ExpandableConnector => "expandable connector",
        Type => "type",
        Package => "package",
        Operator => "operator",
        Function { purity, operator } => match (purity, operator) {
            (Purity::Unspecified, false) => "function",
            (Purity::Unspecified, true) => "operator function",
            (Purity::Pure, false) => "pure function",
            (Purity::Pure, true) => "pure operator function",
            (Purity::Impure, false) => "impure function",
            (Purity::Impure, true) => "impure operator function",
        },
    }
}

impl Printer {
    /// `(argument, ...)`
    pub(super) fn class_modification(&mut self, m: &ClassModification) {
        self.w("(");
        self.list(&m.arguments, ", ", Self::argument);
        self.w(")");
    }

    pub(super) fn annotation(&mut self, m: &ClassModification) {
        self.w("annotation");
        self.class_modification(m);
    }

    fn argument(&mut self, a: &Argument) {
        match a {
            Argument::Modify(m) => {
                self.each_final(m.each, m.is_final);
                self.name(&m.name);
                if let Some(modification) = &m.modification {
                    self.modification(modification);
                }
                self.description_strings(&m.description);
            }
            Argument::Redeclare(r) => self.redeclaration(r),
            Argument::Break(InheritanceBreak::Element(ident)) => {
                self.w("break ");
                self.ident(ident);
            }
            Argument::Break(InheritanceBreak::Connect(from, to)) => {
                self.w("break ");
                self.connect(from, to);
            }
        }
    }

    fn each_final(&mut self, each: bool, is_final: bool) {
        if each {
            self.w("each ");
        }
        if is_final {
            self.w("final ");
        }
    }

    /// `redeclare each final replaceable Real x constrainedby Real`, words as set.
    fn redeclaration(&mut self, r: &ElementRedeclaration) {
        if r.redeclare {
            self.w("redeclare ");
        }
        self.each_final(r.each, r.is_final);
        if r.replaceable {
            self.w("replaceable ");
        }
        match &r.element {
            RedeclaredElement::Class(c) => self.class_def(c),
            RedeclaredElement::Component(c) => self.component_clause(c),
        }
        if let Some(c) = &r.constraint {
            self.w(" ");
            self.constraining_clause(c);
        }
    }

    /// `(arguments) = value`, `= value` or `:= value`, directly after the name.
    pub(super) fn modification(&mut self, m: &Modification) {
        if let Some(arguments) = &m.arguments {
            self.class_modification(arguments);
        }
        if let Some(binding) = &m.binding {
            self.w(if binding.assign { " := " } else { " = " });
            match &binding.value {
                ModificationValue::Expr(e) => self.expr(e),
                ModificationValue::Break(_) => self.w("break"),
            }
        }
    }

    /// `constrainedby Base(modification)`
    pub(super) fn constraining_clause(&mut self, c: &ConstrainingClause) {
        self.w("constrainedby ");
        self.name(&c.base);
        if let Some(m) = &c.modification {
            self.class_modification(m);
        }
    }

    /// `flow parameter input Real[2] a(start = 1) if c "description", b`
    pub(super) fn component_clause(&mut self, c: &ComponentClause) {
        self.type_prefix(&c.prefix);
        self.name(&c.type_name);
        self.subscripts(&c.subscripts);
        self.w(" ");
        self.list(&c.components, ", ", |p, d| {
            p.ident(&d.name);
            p.subscripts(&d.subscripts);
            if let Some(m) = &d.modification {
                p.modification(m);
            }
            if let Some(condition) = &d.condition {
                p.w(" if ");
                p.expr(condition);
            }
            p.description(&d.description);
        });
    }

    fn type_prefix(&mut self, p: &TypePrefix) {
        match p.connection {
            Some(Connection::Flow) => self.w("flow "),
            Some(Connection::Stream) => self.w("stream "),
            None => {}
        }
        match p.variability {
            Some(Variability::Discrete) => self.w("discrete "),
            Some(Variability::Parameter) => self.w("parameter "),
            Some(Variability::Constant) => self.w("constant "),
            None => {}
        }
        self.causality(p.causality);
    }

    fn causality(&mut self, c: Option<Causality>) {
        match c {
            Some(Causality::Input) => self.w("input "),
            Some(Causality::Output) => self.w("output "),
            None => {}
        }
    }

    /// ` "a" + "b" annotation(...)`, with its leading space; nothing when empty.
    pub(super) fn description(&mut self, d: &Description) {
        self.description_strings(&d.strings);
        if let Some(a) = &d.annotation {
            self.w(" ");
            self.annotation(a);
        }
    }

    /// ` "a" + "b"`, with its leading space; nothing when empty.
    pub(super) fn description_strings(&mut self, strings: &[StringLit]) {
        if !strings.is_empty() {
            self.w(" ");
            self.list(strings, " + ", Self::string);
        }
    }

    /// `encapsulated partial model`: everything before the class name.
    pub(super) fn class_header(&mut self, c: &ClassDef) {
        if c.encapsulated {
            self.w("encapsulated ");
        }
        if c.partial {
            self.w("partial ");
        }
        self.w(class_kind(c.kind));
    }

    /// ` = enumeration(a "description", b)` or ` = enumeration(:)`.
    fn enumeration(&mut self, literals: &EnumLiterals) {
        self.w(" = enumeration(");
        match literals {
            EnumLiterals::Open => self.w(":"),
            EnumLiterals::List(list) => self.list(list, ", ", |p, literal| {
                p.ident(&literal.name);
                p.description(&literal.description);
            }),
        }
        self.w(")");
    }

    /// ` = input Base[3](modification) "description"`, ` = enumeration(...)`, ` = der(...)`.
    pub(super) fn short_class_body(&mut self, body: &ClassBody) {
        match body {
            ClassBody::Short {
                causality,
                base,
                subscripts,
                modification,
                description,
            } => {
                self.w(" = ");
                self.causality(*causality);
                self.name(base);
                self.subscripts(subscripts);
                if let Some(m) = modification {
                    self.class_modification(m);
                }
                self.description(description);
            }
            ClassBody::Enumeration {
                literals,
                description,
            } => {
                self.enumeration(literals);
                self.description(description);
            }
            ClassBody::Der {
                function,
                wrt,
                description,
            } => {
                self.w(" = der(");
                self.name(function);
                for ident in wrt {
                    self.w(", ");
                    self.ident(ident);
                }
                self.w(")");
                self.description(description);
            }
            ClassBody::Long { .. } | ClassBody::Extends { .. } => {}
        }
    }

    pub(super) fn element_prefixes(&mut self, p: &ElementPrefixes) {
        let words = [
            (p.redeclare, "redeclare "),
            (p.is_final, "final "),
            (p.inner, "inner "),
            (p.outer, "outer "),
            (p.replaceable, "replaceable "),
        ];
        for (on, word) in words {
            if on {
                self.w(word);
            }
        }
    }

    pub(super) fn constraint(&mut self, c: Option<&Constraint>) {
        if let Some(c) = c {
            self.w(" ");
            self.constraining_clause(&c.clause);
            self.description(&c.description);
        }
    }

    pub(super) fn import(&mut self, i: &Import) {
        self.w("import ");
        match &i.kind {
            ImportKind::Renaming { alias, name } => {
                self.ident(alias);
                self.w(" = ");
                self.name(name);
            }
            ImportKind::Qualified(name) => self.name(name),
            ImportKind::Unqualified(name) => {
                self.name(name);
                self.w(".*");
            }
            ImportKind::Multiple { name, idents } => {
                self.name(name);
                self.w(".{");
                self.list(idents, ", ", Self::ident);
                self.w("}");
            }
        }
        self.description(&i.description);
    }
}
