//! Stage 1, syntax, the way back: typed AST -> Modelica source text.
//!
//! Reads a [`StoredDefinition`] (or one expression, class modification, component reference
//! or name) and produces canonical Modelica 3.6 source that `parser::parse` reads back to an
//! equal tree: two spaces of indentation a level, one element, equation or statement a line,
//! literals and identifiers exactly as stored, and parentheses only where the grammar needs
//! them (the AST has no parenthesis node; see `expr` for the rules).
//!
//! The work is split by what is printed: this file does classes, sections, equations and
//! statements (the parts that span lines); `expr` does expressions, references and call
//! arguments; `modification` does the one-line parts of elements (modifications, component
//! clauses, descriptions, short class specifiers, prefixes, imports).

mod expr;
mod modification;

use super::ast::*;

/// A whole file, ending with a newline.
pub fn print(def: &StoredDefinition) -> String {
    Printer::run(|p| p.stored_definition(def))
}

/// One expression, on one line.
pub fn print_expr(e: &Expr) -> String {
    Printer::run(|p| p.expr(e))
}

/// `(argument, ...)`, as in a declaration or an annotation.
pub fn print_class_modification(m: &ClassModification) -> String {
    Printer::run(|p| p.class_modification(m))
}

/// `a.b[1, :].c`
pub fn print_component_ref(r: &ComponentRef) -> String {
    Printer::run(|p| p.cref(r))
}

/// `A.B.C`, or `.A.B.C` when global.
pub fn print_name(n: &Name) -> String {
    Printer::run(|p| p.name(n))
}

/// The output text and the current indentation depth (two spaces a level).
#[derive(Default)]
struct Printer {
    out: String,
    depth: usize,
}

impl Printer {
    fn run(f: impl FnOnce(&mut Printer)) -> String {
        let mut p = Printer::default();
        f(&mut p);
        p.out
    }

    fn w(&mut self, s: &str) {
        self.out.push_str(s);
    }

    /// Starts a new line at the current depth.
    fn newline(&mut self) {
        self.out.push('\n');
        for _ in 0..self.depth {
            self.out.push_str("  ");
        }
    }

    /// Writes `items` with `f`, separated by `sep`.
    fn list<T>(&mut self, items: &[T], sep: &str, mut f: impl FnMut(&mut Self, &T)) {
        for (i, item) in items.iter().enumerate() {
            if i > 0 {
                self.w(sep);
            }
            f(self, item);
        }
    }

    /// Writes `items` one a line, one level deeper, each ending with `;`.
    fn block<T>(&mut self, items: &[T], f: impl Fn(&mut Self, &T)) {
        self.depth += 1;
        for item in items {
            self.newline();
            f(self, item);
            self.w(";");
        }
        self.depth -= 1;
    }

    fn stored_definition(&mut self, def: &StoredDefinition) {
        match &def.within {
            None => {}
            Some(None) => self.w("within;\n"),
            Some(Some(n)) => {
                self.w("within ");
                self.name(n);
                self.w(";\n");
            }
        }
        for (i, c) in def.classes.iter().enumerate() {
            if i > 0 || def.within.is_some() {
                self.w("\n");
            }
            if c.is_final {
                self.w("final ");
            }
            self.class_def(&c.class);
            self.w(";\n");
        }
    }

    /// A class definition without its closing `;`.
    fn class_def(&mut self, c: &ClassDef) {
        self.class_header(c);
        match &c.body {
            ClassBody::Long {
                description,
                composition,
                end_name,
            } => {
                self.w(" ");
                self.ident(&c.name);
                self.description_strings(description);
                self.composition(composition, end_name);
            }
            ClassBody::Extends {
                modification,
                description,
                composition,
                end_name,
            } => {
                self.w(" extends ");
                self.ident(&c.name);
                if let Some(m) = modification {
                    self.class_modification(m);
                }
                self.description_strings(description);
                self.composition(composition, end_name);
            }
            short => {
                self.w(" ");
                self.ident(&c.name);
                self.short_class_body(short);
            }
        }
    }

    /// The body of a long class, then `end name` on its own line.
    fn composition(&mut self, c: &Composition, end_name: &Ident) {
        self.block(&c.elements, Self::element);
        for section in &c.sections {
            self.section(section);
        }
        self.depth += 1;
        if let Some(e) = &c.external {
            self.newline();
            self.external(e);
        }
        if let Some(a) = &c.annotation {
            self.newline();
            self.annotation(a);
            self.w(";");
        }
        self.depth -= 1;
        self.newline();
        self.w("end ");
        self.ident(end_name);
    }

    fn section(&mut self, s: &Section) {
        self.newline();
        match s {
            Section::Public(elements) => {
                self.w("public");
                self.block(elements, Self::element);
            }
            Section::Protected(elements) => {
                self.w("protected");
                self.block(elements, Self::element);
            }
            Section::Equations { initial, equations } => {
                self.w(if *initial {
                    "initial equation"
                } else {
                    "equation"
                });
                self.block(equations, Self::equation);
            }
            Section::Algorithm {
                initial,
                statements,
            } => {
                self.w(if *initial {
                    "initial algorithm"
                } else {
                    "algorithm"
                });
                self.block(statements, Self::statement);
            }
        }
    }

    /// `external "C" y = f(x) annotation(...);`
    fn external(&mut self, e: &External) {
        self.w("external");
        if let Some(language) = &e.language {
            self.w(" ");
            self.string(language);
        }
        if let Some(call) = &e.call {
            self.w(" ");
            if let Some(output) = &call.output {
                self.cref(output);
                self.w(" = ");
            }
            self.ident(&call.function);
            self.w("(");
            self.list(&call.args, ", ", Self::expr);
            self.w(")");
        }
        if let Some(a) = &e.annotation {
            self.w(" ");
            self.annotation(a);
        }
        self.w(";");
    }

    fn element(&mut self, e: &Element) {
        match &e.kind {
            ElementKind::Import(i) => self.import(i),
            ElementKind::Extends(x) => {
                self.w("extends ");
                self.name(&x.base);
                if let Some(m) = &x.modification {
                    self.class_modification(m);
                }
                if let Some(a) = &x.annotation {
                    self.w(" ");
                    self.annotation(a);
                }
            }
            ElementKind::Class {
                prefixes,
                class,
                constraint,
            } => {
                self.element_prefixes(prefixes);
                self.class_def(class);
                self.constraint(constraint.as_ref());
            }
            ElementKind::Component {
                prefixes,
                clause,
                constraint,
            } => {
                self.element_prefixes(prefixes);
                self.component_clause(clause);
                self.constraint(constraint.as_ref());
            }
        }
    }

    /// `kw c then ... elsewhen c then ...`: the branches of an `if` or `when` construct.
    fn branches<T>(&mut self, kw: [&str; 2], branches: &[(Expr, Vec<T>)], body: fn(&mut Self, &T)) {
        for (i, (condition, items)) in branches.iter().enumerate() {
            if i > 0 {
                self.newline();
                self.w(kw[1]);
            } else {
                self.w(kw[0]);
            }
            self.w(" ");
            self.expr(condition);
            self.w(" then");
            self.block(items, body);
        }
    }

    /// An `if` equation or statement, `end if` included.
    fn if_block<T>(
        &mut self,
        branches: &[(Expr, Vec<T>)],
        otherwise: Option<&[T]>,
        body: fn(&mut Self, &T),
    ) {
        self.branches(["if", "elseif"], branches, body);
        if let Some(items) = otherwise {
            self.newline();
            self.w("else");
            self.block(items, body);
        }
        self.newline();
        self.w("end if");
    }

    /// `for i in r loop ... end for`
    fn for_loop<T>(&mut self, indices: &[ForIndex], items: &[T], body: fn(&mut Self, &T)) {
        self.w("for ");
        self.for_indices(indices);
        self.loop_block(items, body, "end for");
    }

    /// `loop ... end for` or `loop ... end while`, after the header.
    fn loop_block<T>(&mut self, items: &[T], body: fn(&mut Self, &T), end: &str) {
        self.w(" loop");
        self.block(items, body);
        self.newline();
        self.w(end);
    }

    fn equation(&mut self, eq: &Equation) {
        match &eq.kind {
            EquationKind::Simple { lhs, rhs } => {
                self.expr_at(lhs, Precedence::Range);
                self.w(" = ");
                self.expr(rhs);
            }
            EquationKind::If {
                branches,
                otherwise,
            } => self.if_block(branches, otherwise.as_deref(), Self::equation),
            EquationKind::For { indices, body } => self.for_loop(indices, body, Self::equation),
            EquationKind::Connect { from, to } => self.connect(from, to),
            EquationKind::When { branches } => {
                self.branches(["when", "elsewhen"], branches, Self::equation);
                self.newline();
                self.w("end when");
            }
            EquationKind::Call { function, args } => {
                self.cref(function);
                self.function_args(args);
            }
        }
        self.description(&eq.description);
    }

    fn statement(&mut self, s: &Statement) {
        match &s.kind {
            StatementKind::Assign { target, value } => {
                self.cref(target);
                self.w(" := ");
                self.expr(value);
            }
            StatementKind::Call { function, args } => {
                self.cref(function);
                self.function_args(args);
            }
            StatementKind::MultiAssign {
                targets,
                function,
                args,
            } => {
                self.slots(targets);
                self.w(" := ");
                self.cref(function);
                self.function_args(args);
            }
            StatementKind::Break => self.w("break"),
            StatementKind::Return => self.w("return"),
            StatementKind::If {
                branches,
                otherwise,
            } => self.if_block(branches, otherwise.as_deref(), Self::statement),
            StatementKind::For { indices, body } => self.for_loop(indices, body, Self::statement),
            StatementKind::While { condition, body } => {
                self.w("while ");
                self.expr(condition);
                self.loop_block(body, Self::statement, "end while");
            }
            StatementKind::When { branches } => {
                self.branches(["when", "elsewhen"], branches, Self::statement);
                self.newline();
                self.w("end when");
            }
        }
        self.description(&s.description);
    }

    /// `connect(a, b)`
    fn connect(&mut self, from: &ComponentRef, to: &ComponentRef) {
        self.w("connect(");
        self.cref(from);
        self.w(", ");
        self.cref(to);
        self.w(")");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(kind: ExprKind) -> Expr {
        Expr::new(kind, Span::default())
    }

    fn var(name: &str) -> Expr {
        let ident = Ident {
            name: name.into(),
            span: Span::default(),
        };
        let part = RefPart {
            ident,
            subscripts: vec![],
        };
        e(ExprKind::Ref(ComponentRef {
            global: false,
            parts: vec![part],
            span: Span::default(),
        }))
    }

    fn int(text: &str) -> Expr {
        e(ExprKind::Integer(text.into()))
    }

    fn bin(op: BinaryOp, lhs: Expr, rhs: Expr) -> Expr {
        e(ExprKind::Binary {
            op,
            lhs: Box::new(lhs),
            rhs: Box::new(rhs),
        })
    }

    fn un(op: UnaryOp, operand: Expr) -> Expr {
        e(ExprKind::Unary {
            op,
            operand: Box::new(operand),
        })
    }

    fn range(start: Expr, stop: Expr) -> Expr {
        e(ExprKind::Range {
            start: Box::new(start),
            step: None,
            stop: Box::new(stop),
        })
    }

    fn if_(c: Expr, a: Expr, b: Expr) -> Expr {
        e(ExprKind::If {
            branches: vec![(c, a)],
            otherwise: Box::new(b),
        })
    }

    fn p(x: Expr) -> String {
        print_expr(&x)
    }

    use BinaryOp::*;
    use UnaryOp::{Minus, Not};

    #[test]
    fn unary_sign_applies_to_a_term() {
        assert_eq!(p(un(Minus, bin(Add, var("a"), var("b")))), "-(a + b)");
        assert_eq!(p(un(Minus, bin(Mul, var("a"), var("b")))), "-a * b");
        assert_eq!(p(un(Minus, bin(Pow, var("x"), int("2")))), "-x ^ 2");
        assert_eq!(p(un(Minus, un(Minus, var("x")))), "-(-x)");
        assert_eq!(p(bin(Mul, un(Minus, var("a")), var("b"))), "(-a) * b");
    }

    #[test]
    fn unary_sign_only_first_in_a_sum() {
        assert_eq!(p(bin(Add, un(Minus, var("x")), var("y"))), "-x + y");
        assert_eq!(p(bin(Add, var("a"), un(Minus, var("x")))), "a + (-x)");
        assert_eq!(p(bin(Lt, var("a"), un(Minus, var("x")))), "a < -x");
    }

    #[test]
    fn left_associative_operators() {
        assert_eq!(
            p(bin(Sub, var("a"), bin(Sub, var("b"), var("c")))),
            "a - (b - c)"
        );
        assert_eq!(
            p(bin(Sub, bin(Sub, var("a"), var("b")), var("c"))),
            "a - b - c"
        );
        assert_eq!(
            p(bin(Div, var("a"), bin(Mul, var("b"), var("c")))),
            "a / (b * c)"
        );
        assert_eq!(
            p(bin(Mul, bin(Add, var("a"), var("b")), var("c"))),
            "(a + b) * c"
        );
        assert_eq!(
            p(bin(Or, var("a"), bin(Or, var("b"), var("c")))),
            "a or (b or c)"
        );
        assert_eq!(
            p(bin(And, bin(Or, var("a"), var("b")), var("c"))),
            "(a or b) and c"
        );
    }

    #[test]
    fn power_and_relation_do_not_chain() {
        assert_eq!(
            p(bin(Pow, bin(Pow, var("a"), var("b")), var("c"))),
            "(a ^ b) ^ c"
        );
        assert_eq!(p(bin(Pow, var("a"), un(Minus, var("b")))), "a ^ (-b)");
        assert_eq!(
            p(bin(ElemPow, int("2"), bin(ElemMul, var("b"), var("c")))),
            "2 .^ (b .* c)"
        );
        assert_eq!(
            p(bin(Lt, bin(Lt, var("a"), var("b")), var("c"))),
            "(a < b) < c"
        );
        assert_eq!(
            p(bin(Eq, var("a"), bin(Ne, var("b"), var("c")))),
            "a == (b <> c)"
        );
    }

    #[test]
    fn not_takes_a_relation() {
        assert_eq!(p(un(Not, un(Not, var("a")))), "not (not a)");
        assert_eq!(p(un(Not, bin(And, var("a"), var("b")))), "not (a and b)");
        assert_eq!(p(un(Not, bin(Lt, var("a"), var("b")))), "not a < b");
        assert_eq!(p(bin(And, un(Not, var("a")), var("b"))), "not a and b");
        assert_eq!(p(bin(Lt, un(Not, var("a")), var("b"))), "(not a) < b");
    }

    #[test]
    fn ranges_and_ifs_inside_operators() {
        assert_eq!(p(range(int("1"), bin(Add, var("n"), int("1")))), "1:n + 1");
        assert_eq!(
            p(bin(Add, range(int("1"), var("n")), int("1"))),
            "(1:n) + 1"
        );
        assert_eq!(p(range(range(int("1"), int("2")), int("3"))), "(1:2):3");
        let cond = if_(var("c"), var("a"), var("b"));
        assert_eq!(
            p(bin(Mul, cond.clone(), int("2"))),
            "(if c then a else b) * 2"
        );
        assert_eq!(
            p(if_(var("c"), cond.clone(), cond)),
            "if c then if c then a else b else if c then a else b"
        );
    }

    #[test]
    fn primaries() {
        let index = e(ExprKind::Index {
            base: Box::new(var("a")),
            subscripts: vec![Subscript::Expr(int("1"))],
        });
        assert_eq!(p(index), "(a)[1]");
        assert_eq!(
            p(e(ExprKind::Tuple(vec![
                Some(var("a")),
                None,
                Some(var("b"))
            ]))),
            "(a, , b)"
        );
        assert_eq!(p(e(ExprKind::Tuple(vec![]))), "()");
        let matrix = e(ExprKind::Matrix(vec![
            vec![int("1"), int("2")],
            vec![int("3"), int("4")],
        ]));
        assert_eq!(p(matrix), "[1, 2; 3, 4]");
        assert_eq!(p(bin(ElemMul, int("2"), var("x"))), "2 .* x");
        assert_eq!(p(e(ExprKind::Array(vec![]))), "{}");
    }

    #[test]
    fn canonical_layout() {
        let source = "within A.B; model M \"m\" extends C(x=1) annotation(a=1); protected Real y(start=1)=2 \"d\";
            equation if y>1 then y=2; else connect(a,b) annotation(c); end if; algorithm (a,,b):=f(x);
            annotation(version=\"1\"); end M; type E=enumeration(:);";
        let expected = "within A.B;

model M \"m\"
  extends C(x = 1) annotation(a = 1);
protected
  Real y(start = 1) = 2 \"d\";
equation
  if y > 1 then
    y = 2;
  else
    connect(a, b) annotation(c);
  end if;
algorithm
  (a, , b) := f(x);
  annotation(version = \"1\");
end M;

type E = enumeration(:);
";
        let def = crate::syntax::parse(source, 0).expect("the sample parses");
        assert_eq!(print(&def), expected);
    }
}
