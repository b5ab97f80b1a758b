//! Compile-time evaluation of Modelica functions: the package `tests/eval/Functions.mo` is
//! parsed, and calls of its functions are evaluated through a small environment that
//! resolves names among the package's classes and constants. Expected values are computed
//! by hand or by the same formula in Rust; rendered errors are insta snapshots (kept in
//! `tests/eval/snapshots`).

use std::cell::RefCell;

use hydrosim::diagnostics::{SourceMap, eval_diagnostic, render};
use hydrosim::eval::{
    self, Array, Env, EvalError, EvalErrorKind, MAX_CALL_DEPTH, NotAssignableReason, ScopeId,
    Value, call_function,
};
use hydrosim::syntax::ast::{
    ClassBody, ClassDef, ComponentRef, Element, ElementKind, EnumLiterals, Expr, ModificationValue,
    Name, Section,
};
use hydrosim::syntax::{parse, parse_expression};

const PATH: &str = "tests/eval/Functions.mo";
const SOURCE: &str = include_str!("eval/Functions.mo");

/// The package's classes by path. A scope is the index of the class whose body a name is
/// written in; lookup goes outwards from there, as Modelica's does.
struct PackageEnv {
    classes: Vec<(Vec<String>, &'static ClassDef)>,
    /// Constants being evaluated, to report cycles.
    evaluating: RefCell<Vec<String>>,
}

impl PackageEnv {
    fn new() -> PackageEnv {
        let def = parse(SOURCE, 0).expect("Functions.mo parses");
        let def: &'static _ = Box::leak(Box::new(def));
        let mut classes = Vec::new();
        collect(&def.classes[0].class, Vec::new(), &mut classes);
        PackageEnv {
            classes,
            evaluating: RefCell::new(Vec::new()),
        }
    }

    /// The class `parts` names as seen from the class `scope`.
    fn resolve(&self, scope: ScopeId, parts: &[String]) -> Option<usize> {
        let base = &self.classes[scope.0 as usize].0;
        (0..=base.len()).rev().find_map(|len| {
            let mut path = base[..len].to_vec();
            path.extend_from_slice(parts);
            self.classes.iter().position(|(p, _)| *p == path)
        })
    }

    fn index(&self, name: &str) -> usize {
        self.resolve(ScopeId(0), &[name.to_string()]).expect(name)
    }

    /// A constant declared in class `owner` or a class enclosing it.
    fn constant(&self, owner: usize, name: &str) -> Option<(usize, &'static Expr)> {
        let base = &self.classes[owner].0;
        (1..=base.len()).rev().find_map(|len| {
            let class = self.classes.iter().position(|(p, _)| *p == base[..len])?;
            binding_of(self.classes[class].1, name).map(|e| (class, e))
        })
    }

    fn enum_literal(&self, class: usize, literal: &str) -> Option<Value> {
        let (path, def) = &self.classes[class];
        let ClassBody::Enumeration {
            literals: EnumLiterals::List(list),
            ..
        } = &def.body
        else {
            return None;
        };
        let index = list.iter().position(|l| l.name.name == literal)?;
        Some(Value::Enum {
            type_name: path.join("."),
            index: index as u32 + 1,
            literal: literal.to_string(),
        })
    }
}

fn collect(
    def: &'static ClassDef,
    mut path: Vec<String>,
    out: &mut Vec<(Vec<String>, &'static ClassDef)>,
) {
    path.push(def.name.name.to_string());
    out.push((path.clone(), def));
    for element in elements(def) {
        if let ElementKind::Class { class, .. } = &element.kind {
            collect(class, path.clone(), out);
        }
    }
}

fn elements(def: &ClassDef) -> Vec<&Element> {
    let Some(c) = def.composition() else {
        return Vec::new();
    };
    let mut all: Vec<&Element> = c.elements.iter().collect();
    for section in &c.sections {
        if let Section::Public(e) | Section::Protected(e) = section {
            all.extend(e.iter());
        }
    }
    all
}

fn binding_of<'a>(def: &'a ClassDef, name: &str) -> Option<&'a Expr> {
    elements(def).into_iter().find_map(|e| match &e.kind {
        ElementKind::Component { clause, .. } => clause.components.iter().find_map(|d| {
            let binding = d.modification.as_ref()?.binding.as_ref()?;
            match &binding.value {
                ModificationValue::Expr(expr) if d.name.name == name => Some(expr),
                _ => None,
            }
        }),
        _ => None,
    })
}

impl Env for PackageEnv {
    fn variable(&self, scope: ScopeId, name: &ComponentRef) -> Result<Option<Value>, EvalError> {
        let parts: Vec<String> = name
            .parts
            .iter()
            .map(|p| p.ident.name.to_string())
            .collect();
        let (last, prefix) = parts.split_last().expect("a name has parts");
        let found = if prefix.is_empty() {
            self.constant(scope.0 as usize, last)
        } else {
            let Some(owner) = self.resolve(scope, prefix) else {
                return Ok(None);
            };
            if let Some(literal) = self.enum_literal(owner, last) {
                return Ok(Some(literal));
            }
            binding_of(self.classes[owner].1, last).map(|e| (owner, e))
        };
        let Some((owner, expr)) = found else {
            return Ok(None);
        };
        let key = format!("{}.{last}", self.classes[owner].0.join("."));
        if self.evaluating.borrow().contains(&key) {
            let kind = EvalErrorKind::Cycle { name: key };
            return Err(EvalError::new(kind, name.span));
        }
        self.evaluating.borrow_mut().push(key);
        let value = eval::eval(expr, ScopeId(owner as u32), self);
        self.evaluating.borrow_mut().pop();
        value.map(Some)
    }

    fn function(&self, scope: ScopeId, name: &ComponentRef) -> Option<(&ClassDef, ScopeId)> {
        let parts: Vec<String> = name
            .parts
            .iter()
            .map(|p| p.ident.name.to_string())
            .collect();
        let index = self.resolve(scope, &parts)?;
        Some((self.classes[index].1, ScopeId(index as u32)))
    }

    fn class(&self, scope: ScopeId, name: &Name) -> Option<(&ClassDef, ScopeId)> {
        let parts: Vec<String> = name.parts.iter().map(|p| p.name.to_string()).collect();
        let index = self.resolve(scope, &parts)?;
        Some((self.classes[index].1, ScopeId(index as u32)))
    }
}

/// Evaluates `text` (written in the package `Functions`).
fn call(text: &str) -> Result<Value, EvalError> {
    let expr = parse_expression(text, 1).unwrap_or_else(|e| panic!("{text}: {e:?}"));
    eval::eval(&expr, ScopeId(0), &PackageEnv::new())
}

fn value(text: &str) -> Value {
    call(text).unwrap_or_else(|e| panic!("{text}: {e:?}"))
}

fn kind(text: &str) -> EvalErrorKind {
    match call(text) {
        Ok(v) => panic!("{text} gave {v}, expected an error"),
        Err(e) => e.kind,
    }
}

/// `text` must be a Real within 1e-12 relative of `expected`.
fn close(text: &str, expected: f64) {
    match value(text) {
        Value::Real(x) => assert!(
            (x - expected).abs() <= 1e-12 * expected.abs(),
            "{text} = {x:e}, expected {expected:e}"
        ),
        other => panic!("{text} = {other}, expected a Real"),
    }
}

fn int(i: i64) -> Value {
    Value::Integer(i)
}

fn real(x: f64) -> Value {
    Value::Real(x)
}

fn reals(v: &[f64]) -> Value {
    Value::Array(Array::vector(v.iter().map(|x| real(*x)).collect()).unwrap())
}

/// The error of `text` as `hydrosim check` would print it.
fn rendered(text: &str) -> String {
    let mut sources = SourceMap::new();
    sources.add(PATH, SOURCE);
    sources.add("<call>", text);
    let e = call(text).expect_err(text);
    render(&sources, &[eval_diagnostic(&e)])
}

fn snapshot(name: &str, text: &str) {
    let settings = insta::Settings::clone_current();
    let mut settings = settings;
    settings.set_snapshot_path("eval/snapshots");
    settings.set_prepend_module_to_snapshot(false);
    settings.set_description(text);
    settings.bind(|| insta::assert_snapshot!(name, rendered(text)));
}

#[test]
fn recursive_factorial_and_fibonacci() {
    assert_eq!(value("factorial(0)"), int(1));
    assert_eq!(value("factorial(10)"), int(3_628_800));
    assert_eq!(value("factorial(20)"), int(2_432_902_008_176_640_000));
    // 21! = 51090942171709440000 does not fit in 64 bits.
    assert!(matches!(
        kind("factorial(21)"),
        EvalErrorKind::IntegerOverflow { .. }
    ));
    assert_eq!(value("fibonacci(1)"), int(1));
    assert_eq!(value("fibonacci(20)"), int(6765));
    assert_eq!(
        value("{fibonacci(i) for i in 1:8}"),
        value("{1, 1, 2, 3, 5, 8, 13, 21}")
    );
}

#[test]
fn loops_with_break_return_and_while() {
    assert_eq!(value("smallestFactor(91)"), int(7));
    assert_eq!(value("smallestFactor(97)"), int(97));
    assert_eq!(value("smallestFactor(1)"), int(1));
    assert_eq!(value("smallestFactor(4)"), int(2));
    assert_eq!(value("collatzSteps(1)"), int(0));
    assert_eq!(value("collatzSteps(6)"), int(8));
    assert_eq!(value("collatzSteps(27)"), int(111));
}

#[test]
fn defaults_use_other_inputs() {
    assert_eq!(value("area(3)"), real(18.0));
    assert_eq!(value("area(3, 4)"), real(24.0));
    assert_eq!(value("area(3, factor = 0.5)"), real(9.0));
    assert_eq!(value("area(3, scale = 1)"), real(9.0));
    assert_eq!(value("area(height = 2, width = 5)"), real(20.0));
    let function = || "area".to_string();
    assert_eq!(
        kind("area(height = 2)"),
        EvalErrorKind::MissingArgument {
            function: function(),
            name: "width".into()
        }
    );
    assert_eq!(
        kind("area(3, width = 4)"),
        EvalErrorKind::DuplicateArgument {
            function: function(),
            name: "width".into()
        }
    );
    assert_eq!(
        kind("area(3, depth = 1)"),
        EvalErrorKind::UnknownArgument {
            function: function(),
            name: "depth".into()
        }
    );
    assert_eq!(
        kind("area(1, 2, 3, 4, 5)"),
        EvalErrorKind::ArgumentCount {
            function: function(),
            given: 5,
            expected: "at most 4".into()
        }
    );
    assert!(matches!(
        kind("area(true)"),
        EvalErrorKind::WrongType { .. }
    ));
}

#[test]
fn multiple_outputs() {
    let env = PackageEnv::new();
    let divmod = env.index("divmod");
    let outputs = call_function(
        env.classes[divmod].1,
        ScopeId(divmod as u32),
        vec![int(17), int(5)],
        vec![],
        &env,
    );
    assert_eq!(outputs.unwrap(), vec![int(3), int(2)]);
    let named = vec![("b".to_string(), int(4))];
    let outputs = call_function(
        env.classes[divmod].1,
        ScopeId(divmod as u32),
        vec![int(-9)],
        named,
        &env,
    );
    assert_eq!(outputs.unwrap(), vec![int(-2), int(-1)]);
    // In an expression a call gives its first output.
    assert_eq!(value("divmod(17, 5)"), int(3));
    // 30 = 4 * 7 + 2 and div(30, 3) = 10.
    assert_eq!(value("useDivmod(30)"), int(100_402));
}

#[test]
fn arrays_in_and_out() {
    assert_eq!(value("polyval({1, -3, 2}, 4)"), real(6.0));
    // 2 * 1.5^3 - 1.5 + 5, exact in binary.
    assert_eq!(value("polyval({2, 0, -1, 5}, 1.5)"), real(10.25));
    assert_eq!(value("polyval({1, 0}, {1, 2, 3})"), reals(&[1.0, 2.0, 3.0]));
    assert_eq!(
        value("bubbleSort({3, 1, 2, 5, 4})"),
        reals(&[1.0, 2.0, 3.0, 4.0, 5.0])
    );
    assert_eq!(
        value("bubbleSort({2.5, -1, 2.5, 0})"),
        reals(&[-1.0, 0.0, 2.5, 2.5])
    );
    assert_eq!(
        value("bubbleSort(fill(1.0, 0))"),
        Value::Array(Array::new(vec![0], vec![]).unwrap())
    );
    assert_eq!(value("cumsum(4)"), value("{1, 3, 6, 10}"));
    assert_eq!(
        value("swapRows([1, 2; 3, 4; 5, 6], 1, 3)"),
        value("[5.0, 6; 3, 4; 1, 2]")
    );
    assert_eq!(
        kind("pick({1, 2, 3}, 5)"),
        EvalErrorKind::IndexOutOfRange {
            index: 5,
            size: 3,
            dim: 1
        }
    );
}

#[test]
fn regularised_square_root_of_fluid_power() {
    let reg_root = |x: f64, delta: f64| x / (x * x + delta * delta).powf(0.25);
    assert_eq!(value("regRoot(4, 0)"), real(2.0));
    close("regRoot(-9, 0)", -3.0);
    close("regRoot(1e-6)", reg_root(1e-6, 0.01));
    close("regRoot(-2.5e5, 1e3)", reg_root(-2.5e5, 1e3));
    assert_eq!(value("regRoot(0)"), real(0.0));
    // The valve's flow is odd in the pressure difference and finite around zero.
    close("valveFlow(1e5, 2e-7)", 2e-7 * reg_root(1e5, 1e3));
    close("valveFlow(-1e5, 2e-7)", -2e-7 * reg_root(1e5, 1e3));
    close("valveFlow(1, 2e-7)", 2e-7 * reg_root(1.0, 1e3));
}

#[test]
fn package_constants_records_enumerations_and_extends() {
    close("weight(2)", 19.62);
    assert_eq!(value("nMax + 1"), int(11));
    assert_eq!(value("norm(Point(3, 4))"), real(5.0));
    let point = |x: f64, y: f64| Value::Record {
        type_name: "Point".into(),
        fields: vec![("x".into(), real(x)), ("y".into(), real(y))],
    };
    assert_eq!(value("Point(1)"), point(1.0, 0.0));
    assert_eq!(value("Point(y = 2, x = 1)"), point(1.0, 2.0));
    assert_eq!(value("move(Point(1, 2), 0.5)"), point(1.5, 2.0));
    assert_eq!(value("flowOf(Mode.high)"), real(3.0));
    assert_eq!(value("flowOf(Mode.low)"), real(1.5));
    assert_eq!(value("totalFlow()"), real(4.5));
    assert_eq!(value("twice(3)"), real(6.0));
    assert_eq!(value("builtinSin(0.5)"), real(0.5f64.sin()));
}

#[test]
fn function_errors() {
    assert_eq!(
        kind("cFunction(1)"),
        EvalErrorKind::ExternalFunction {
            name: "cFunction".into()
        }
    );
    assert_eq!(
        kind("checkedRoot(-2)"),
        EvalErrorKind::AssertionFailed {
            message: "x must not be negative, got -2".into()
        }
    );
    assert_eq!(value("checkedRoot(2.25)"), real(1.5));
    assert_eq!(
        kind("positivePart(-1)"),
        EvalErrorKind::OutputNotAssigned {
            function: "positivePart".into(),
            name: "y".into()
        }
    );
    assert_eq!(
        kind("setInput(1)"),
        EvalErrorKind::NotAssignable {
            name: "x".into(),
            reason: NotAssignableReason::Input
        }
    );
    assert_eq!(
        kind("forever(0)"),
        EvalErrorKind::RecursionTooDeep {
            function: "forever".into(),
            depth: MAX_CALL_DEPTH
        }
    );
    assert_eq!(
        kind("callsUnknown(1)"),
        EvalErrorKind::UnknownFunction {
            name: "notDefinedAnywhere".into()
        }
    );
    assert!(matches!(
        kind("Mode(1)"),
        EvalErrorKind::NotAFunction { .. }
    ));
}

#[test]
fn statements_and_assignments() {
    // 3 + 5, then the n(n + 1)/2 pairs i <= j, then 100 * 4.
    assert_eq!(value("loops(3)"), int(414));
    assert_eq!(value("loops(0)"), int(408));
    assert_eq!(value("sliceAssign()"), reals(&[2.0, 7.0, 8.0, 0.0, 1.5]));
    assert_eq!(
        kind("wrongSize()"),
        EvalErrorKind::DeclaredSize {
            name: "y".into(),
            declared: vec![Some(3)],
            found: vec![2]
        }
    );
    assert_eq!(value("takesThree({1, 2, 3.5})"), real(6.5));
    assert_eq!(
        kind("takesThree({1, 2})"),
        EvalErrorKind::DeclaredSize {
            name: "takesThree.x".into(),
            declared: vec![Some(3)],
            found: vec![2]
        }
    );
    assert_eq!(
        kind("readsUnassigned(1)"),
        EvalErrorKind::Unassigned { name: "t".into() }
    );
    assert_eq!(
        kind("tooManyTargets()"),
        EvalErrorKind::OutputCount {
            function: "divmod".into(),
            targets: 3,
            outputs: 2
        }
    );
    assert_eq!(
        kind("assignsIterator()"),
        EvalErrorKind::NotAssignable {
            name: "i".into(),
            reason: NotAssignableReason::Iterator
        }
    );
}

#[test]
fn endless_while_loop_stops_at_the_limit() {
    assert_eq!(
        kind("spin(1)"),
        EvalErrorKind::LoopLimit {
            function: Some("spin".into()),
            limit: eval::MAX_LOOP_ITERATIONS
        }
    );
}

#[test]
fn rendered_errors() {
    snapshot("assertion_failed", "checkedRoot(-2)");
    snapshot("domain_error_in_function", "rootOfDifference(1, 3)");
    snapshot("recursion_too_deep", "forever(0)");
    snapshot("external_function", "2 * cFunction(1)");
    snapshot("index_out_of_range", "pick({1, 2, 3}, 5)");
    snapshot("missing_argument", "area(height = 2)");
    snapshot("integer_overflow", "factorial(21)");
    snapshot("unknown_function", "callsUnknown(1)");
    snapshot("not_constant", "1 + der(weight(2))");
    snapshot("shape_mismatch", "polyval({1, 2}, 3) + {1, 2}");
}
