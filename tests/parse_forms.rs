//! The syntax forms of the specification's Appendix A, file by file.
//!
//! Reads `tests/syntax/forms/*.mo` (one topic a file, valid Modelica 3.6),
//! `tests/syntax/packages/*.mo` (realistic packages) and `tests/syntax/errors/*.mo` (one
//! mistake a file). Checks that every valid file parses, that the tree of each forms file
//! says what the file says (the construct was understood, not only accepted), that every
//! broken file is rejected, and snapshots the tree of `FluidPower.mo`.

use std::fs;
use std::path::{Path, PathBuf};

use hydrosim::syntax::ast::*;
use hydrosim::syntax::{Expected, SyntaxError, SyntaxErrorKind, parse, parse_expression};

// ---------------------------------------------------------------------------------------
// Files and errors
// ---------------------------------------------------------------------------------------

fn syntax_dir(sub: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("syntax")
        .join(sub)
}

/// The `.mo` files of `tests/syntax/<sub>`, sorted by name.
fn mo_files(sub: &str) -> Vec<PathBuf> {
    let dir = syntax_dir(sub);
    let mut files: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|ext| ext == "mo"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "no .mo files in {}", dir.display());
    files
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .expect("file name")
        .to_string_lossy()
        .into_owned()
}

fn read(path: &Path) -> String {
    fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// 1-based line and column (in bytes) of a byte offset.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let bytes = &text.as_bytes()[..offset.min(text.len())];
    let line = bytes.iter().filter(|&&b| b == b'\n').count() + 1;
    let col = match bytes.iter().rposition(|&b| b == b'\n') {
        Some(nl) => bytes.len() - nl,
        None => bytes.len() + 1,
    };
    (line, col)
}

fn render_errors(origin: &str, text: &str, errors: &[SyntaxError]) -> String {
    errors
        .iter()
        .map(|e| {
            let (line, col) = line_col(text, e.span.start as usize);
            format!(
                "  {origin}:{line}:{col} [bytes {}..{}] {}: {:?}",
                e.span.start,
                e.span.end,
                e.code(),
                e.kind
            )
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn parse_text(origin: &str, text: &str) -> StoredDefinition {
    match parse(text, 0) {
        Ok(def) => def,
        Err(errors) => {
            panic!(
                "{origin} failed to parse:\n{}",
                render_errors(origin, text, &errors)
            )
        }
    }
}

fn parse_form(name: &str) -> StoredDefinition {
    let path = syntax_dir("forms").join(name);
    parse_text(&format!("tests/syntax/forms/{name}"), &read(&path))
}

fn expr(text: &str) -> Expr {
    match parse_expression(text, 0) {
        Ok(e) => e,
        Err(errors) => {
            panic!(
                "`{text}` failed to parse:\n{}",
                render_errors("<expr>", text, &errors)
            )
        }
    }
}

// ---------------------------------------------------------------------------------------
// Navigating the tree
// ---------------------------------------------------------------------------------------

fn top<'a>(def: &'a StoredDefinition, name: &str) -> &'a ClassDef {
    def.classes
        .iter()
        .map(|c| &c.class)
        .find(|c| c.name.name == name)
        .unwrap_or_else(|| {
            let names: Vec<&str> = def
                .classes
                .iter()
                .map(|c| c.class.name.name.as_str())
                .collect();
            panic!("no top-level class `{name}`; there are {names:?}")
        })
}

fn composition(class: &ClassDef) -> &Composition {
    class.composition().unwrap_or_else(|| {
        panic!(
            "class `{}` is not a long class: {:?}",
            class.name.name, class.body
        )
    })
}

/// Every element of a long class: before the first section and in public/protected sections.
fn elements(class: &ClassDef) -> Vec<&Element> {
    let comp = composition(class);
    let mut all: Vec<&Element> = comp.elements.iter().collect();
    for section in &comp.sections {
        if let Section::Public(els) | Section::Protected(els) = section {
            all.extend(els.iter());
        }
    }
    all
}

/// The classes defined directly in a long class, in order.
fn nested_classes(class: &ClassDef) -> Vec<(&ElementPrefixes, &ClassDef, Option<&Constraint>)> {
    elements(class)
        .into_iter()
        .filter_map(|e| match &e.kind {
            ElementKind::Class {
                prefixes,
                class,
                constraint,
            } => Some((prefixes, &**class, constraint.as_ref())),
            _ => None,
        })
        .collect()
}

fn nested<'a>(class: &'a ClassDef, name: &str) -> &'a ClassDef {
    nested_element(class, name).1
}

fn nested_element<'a>(
    class: &'a ClassDef,
    name: &str,
) -> (&'a ElementPrefixes, &'a ClassDef, Option<&'a Constraint>) {
    let all = nested_classes(class);
    let names: Vec<String> = all
        .iter()
        .map(|(_, c, _)| c.name.name.to_string())
        .collect();
    all.into_iter()
        .find(|(_, c, _)| c.name.name == name)
        .unwrap_or_else(|| {
            panic!(
                "no class `{name}` in `{}`; there are {names:?}",
                class.name.name
            )
        })
}

/// A class by its path from the top level, one identifier a step (Q-identifiers may hold dots).
fn class_at<'a>(def: &'a StoredDefinition, path: &[&str]) -> &'a ClassDef {
    let mut class = top(def, path[0]);
    for step in &path[1..] {
        class = nested(class, step);
    }
    class
}

#[derive(Clone, Copy)]
struct Comp<'a> {
    prefixes: &'a ElementPrefixes,
    clause: &'a ComponentClause,
    decl: &'a ComponentDecl,
    constraint: Option<&'a Constraint>,
}

fn components(class: &ClassDef) -> Vec<Comp<'_>> {
    let mut out = Vec::new();
    for e in elements(class) {
        if let ElementKind::Component {
            prefixes,
            clause,
            constraint,
        } = &e.kind
        {
            for decl in &clause.components {
                out.push(Comp {
                    prefixes,
                    clause,
                    decl,
                    constraint: constraint.as_ref(),
                });
            }
        }
    }
    out
}

fn component_names(class: &ClassDef) -> Vec<String> {
    components(class)
        .iter()
        .map(|c| c.decl.name.name.to_string())
        .collect()
}

fn comp<'a>(class: &'a ClassDef, name: &str) -> Comp<'a> {
    components(class)
        .into_iter()
        .find(|c| c.decl.name.name == name)
        .unwrap_or_else(|| {
            panic!(
                "no component `{name}` in `{}`; there are {:?}",
                class.name.name,
                component_names(class)
            )
        })
}

fn extends_clauses(class: &ClassDef) -> Vec<&Extends> {
    elements(class)
        .into_iter()
        .filter_map(|e| match &e.kind {
            ElementKind::Extends(x) => Some(x),
            _ => None,
        })
        .collect()
}

fn imports(class: &ClassDef) -> Vec<&Import> {
    elements(class)
        .into_iter()
        .filter_map(|e| match &e.kind {
            ElementKind::Import(i) => Some(i),
            _ => None,
        })
        .collect()
}

/// The binding value of a declaration (`= e`).
fn binding(decl: &ComponentDecl) -> &Expr {
    match decl
        .modification
        .as_ref()
        .and_then(|m| m.binding.as_ref())
        .map(|b| &b.value)
    {
        Some(ModificationValue::Expr(e)) => e,
        other => panic!("`{}` has no expression binding: {other:?}", decl.name.name),
    }
}

fn mod_binding(m: &Option<Modification>) -> Option<&ModificationValue> {
    m.as_ref()
        .and_then(|m| m.binding.as_ref())
        .map(|b| &b.value)
}

fn mod_binding_expr<'a>(m: &'a Option<Modification>, what: &str) -> &'a Expr {
    match mod_binding(m) {
        Some(ModificationValue::Expr(e)) => e,
        other => panic!("{what}: expected an expression binding, got {other:?}"),
    }
}

/// The arguments of the class modification of a declaration (`x(a = 1, b(c = 2))`).
fn decl_args(decl: &ComponentDecl) -> &[Argument] {
    match decl
        .modification
        .as_ref()
        .and_then(|m| m.arguments.as_ref())
    {
        Some(cm) => &cm.arguments,
        None => panic!("`{}` has no class modification", decl.name.name),
    }
}

fn mod_args<'a>(m: &'a Option<Modification>, what: &str) -> &'a [Argument] {
    match m.as_ref().and_then(|m| m.arguments.as_ref()) {
        Some(cm) => &cm.arguments,
        None => panic!("{what}: no class modification"),
    }
}

fn as_modify(arg: &Argument) -> &ElementModification {
    match arg {
        Argument::Modify(m) => m,
        other => panic!("expected an element modification, got {other:?}"),
    }
}

fn as_redeclare(arg: &Argument) -> &ElementRedeclaration {
    match arg {
        Argument::Redeclare(r) => r,
        other => panic!("expected a redeclaration, got {other:?}"),
    }
}

/// The element modification named `name` among `args`.
fn arg<'a>(args: &'a [Argument], name: &str) -> &'a ElementModification {
    args.iter()
        .find_map(|a| match a {
            Argument::Modify(m) if m.name.dotted() == name => Some(m),
            _ => None,
        })
        .unwrap_or_else(|| panic!("no modification of `{name}` in {args:?}"))
}

fn arg_names(args: &[Argument]) -> Vec<String> {
    args.iter()
        .map(|a| match a {
            Argument::Modify(m) => m.name.dotted(),
            Argument::Redeclare(_) => "<redeclare>".to_string(),
            Argument::Break(_) => "<break>".to_string(),
        })
        .collect()
}

fn annotation_of(class: &ClassDef) -> &[Argument] {
    match &composition(class).annotation {
        Some(cm) => &cm.arguments,
        None => panic!("class `{}` has no annotation", class.name.name),
    }
}

fn equations(class: &ClassDef) -> Vec<&Equation> {
    composition(class)
        .sections
        .iter()
        .filter_map(|s| match s {
            Section::Equations {
                initial: false,
                equations,
            } => Some(equations.iter()),
            _ => None,
        })
        .flatten()
        .collect()
}

fn statements(class: &ClassDef) -> Vec<&Statement> {
    composition(class)
        .sections
        .iter()
        .filter_map(|s| match s {
            Section::Algorithm {
                initial: false,
                statements,
            } => Some(statements.iter()),
            _ => None,
        })
        .flatten()
        .collect()
}

fn strings(lits: &[StringLit]) -> Vec<&str> {
    lits.iter().map(|s| s.raw.as_str()).collect()
}

// ---------------------------------------------------------------------------------------
// Looking at expressions
// ---------------------------------------------------------------------------------------

fn binary(e: &Expr) -> (BinaryOp, &Expr, &Expr) {
    match &e.kind {
        ExprKind::Binary { op, lhs, rhs } => (*op, lhs, rhs),
        other => panic!("expected a binary expression, got {other:?}"),
    }
}

fn binary_op(e: &Expr) -> BinaryOp {
    binary(e).0
}

fn unary(e: &Expr) -> (UnaryOp, &Expr) {
    match &e.kind {
        ExprKind::Unary { op, operand } => (*op, operand),
        other => panic!("expected a unary expression, got {other:?}"),
    }
}

/// `a.b.c` of a component reference, subscripts left out.
fn cref_path(c: &ComponentRef) -> String {
    let parts: Vec<&str> = c.parts.iter().map(|p| p.ident.name.as_str()).collect();
    format!("{}{}", if c.global { "." } else { "" }, parts.join("."))
}

fn as_ref(e: &Expr) -> &ComponentRef {
    match &e.kind {
        ExprKind::Ref(c) => c,
        other => panic!("expected a component reference, got {other:?}"),
    }
}

fn is_ref(e: &Expr, path: &str) -> bool {
    matches!(&e.kind, ExprKind::Ref(c) if cref_path(c) == path && c.parts.iter().all(|p| p.subscripts.is_empty()))
}

fn assert_ref(e: &Expr, path: &str) {
    assert!(
        is_ref(e, path),
        "expected the plain reference `{path}`, got {:?}",
        e.kind
    );
}

fn assert_int(e: &Expr, text: &str) {
    assert_eq!(
        e.kind,
        ExprKind::Integer(text.to_string()),
        "expected the integer {text}"
    );
}

fn assert_real(e: &Expr, text: &str) {
    assert_eq!(
        e.kind,
        ExprKind::Real(text.to_string()),
        "expected the real {text}"
    );
}

fn assert_string(e: &Expr, raw: &str) {
    match &e.kind {
        ExprKind::String(s) => assert_eq!(s.raw, raw),
        other => panic!("expected the string \"{raw}\", got {other:?}"),
    }
}

fn call(e: &Expr) -> (&CallTarget, &FunctionArgs) {
    match &e.kind {
        ExprKind::Call { function, args } => (function, args),
        other => panic!("expected a call, got {other:?}"),
    }
}

/// The called name of a call of a named function.
fn callee(e: &Expr) -> String {
    match call(e).0 {
        CallTarget::Ref(c) => cref_path(c),
        other => panic!("expected a call of a named function, got {other:?}"),
    }
}

fn positional_expr(args: &FunctionArgs, i: usize) -> &Expr {
    match &args.positional[i] {
        FunctionArg::Expr(e) => e,
        other => panic!("positional argument {i} is not an expression: {other:?}"),
    }
}

fn named_names(args: &FunctionArgs) -> Vec<&str> {
    args.named.iter().map(|n| n.name.name.as_str()).collect()
}

fn subscripts_of(e: &Expr) -> &[Subscript] {
    let c = as_ref(e);
    &c.parts.last().expect("reference parts").subscripts
}

fn sub_expr(s: &Subscript) -> &Expr {
    match s {
        Subscript::Expr(e) => e,
        Subscript::All(_) => panic!("expected an expression subscript, got `:`"),
    }
}

fn range(e: &Expr) -> (&Expr, Option<&Expr>, &Expr) {
    match &e.kind {
        ExprKind::Range { start, step, stop } => (start, step.as_deref(), stop),
        other => panic!("expected a range, got {other:?}"),
    }
}

fn index_names(indices: &[ForIndex]) -> Vec<&str> {
    indices.iter().map(|i| i.name.name.as_str()).collect()
}

// ---------------------------------------------------------------------------------------
// (a) Every valid file parses
// ---------------------------------------------------------------------------------------

#[test]
fn every_valid_file_parses() {
    let mut failures = Vec::new();
    let mut count = 0;
    for sub in ["forms", "packages"] {
        for path in mo_files(sub) {
            count += 1;
            let text = read(&path);
            let origin = format!("tests/syntax/{sub}/{}", file_name(&path));
            if let Err(errors) = parse(&text, 0) {
                failures.push(format!(
                    "{origin}:\n{}",
                    render_errors(&origin, &text, &errors)
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {count} valid files failed to parse:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Every forms file says what it covers, and every one has its own checks below.
#[test]
fn every_forms_file_is_documented_and_checked() {
    const CHECKED: &[&str] = &[
        "annotations.mo",
        "class_kinds.mo",
        "comments.mo",
        "component_declarations.mo",
        "component_prefixes.mo",
        "crlf.mo",
        "der_class.mo",
        "descriptions_unicode.mo",
        "element_prefixes.mo",
        "enumerations.mo",
        "equations.mo",
        "expressions_arrays.mo",
        "expressions_calls.mo",
        "expressions_operators.mo",
        "extends_class_specifier.mo",
        "extends_clause.mo",
        "external_functions.mo",
        "imports.mo",
        "keyword_prefixed_names.mo",
        "modifications.mo",
        "numbers.mo",
        "only_comments.mo",
        "operator_record.mo",
        "q_identifiers.mo",
        "sections.mo",
        "selective_extension.mo",
        "short_class.mo",
        "statements.mo",
        "within_empty.mo",
        "within_named.mo",
        "within_none.mo",
    ];
    let files: Vec<String> = mo_files("forms").iter().map(|p| file_name(p)).collect();
    assert_eq!(
        files, CHECKED,
        "a forms file was added or removed: give it its checks here"
    );
    for path in mo_files("forms") {
        let text = read(&path);
        assert!(
            text.starts_with("// Covers: "),
            "{} must start with a `// Covers: ...` header",
            file_name(&path)
        );
        assert!(
            !text.starts_with('\u{FEFF}'),
            "{} must not have a byte order mark",
            file_name(&path)
        );
    }
}

// ---------------------------------------------------------------------------------------
// Stored definition: within and top-level classes
// ---------------------------------------------------------------------------------------

#[test]
fn within_with_a_name_and_final_top_level_classes() {
    let def = parse_form("within_named.mo");
    let within = def
        .within
        .as_ref()
        .expect("a within clause")
        .as_ref()
        .expect("a within name");
    assert_eq!(within.dotted(), "FluidPower.Examples.Circuits");
    assert!(!within.global);
    let summary: Vec<(bool, &str, ClassKind)> = def
        .classes
        .iter()
        .map(|c| (c.is_final, c.class.name.name.as_str(), c.class.kind))
        .collect();
    assert_eq!(
        summary,
        vec![
            (true, "SupplyUnit", ClassKind::Model),
            (false, "ReturnLine", ClassKind::Model),
            (true, "RigData", ClassKind::Record),
        ]
    );
}

#[test]
fn within_without_a_name() {
    let def = parse_form("within_empty.mo");
    assert_eq!(def.within, Some(None));
    assert_eq!(def.classes.len(), 1);
    assert!(def.classes[0].is_final);
    assert_eq!(def.classes[0].class.kind, ClassKind::Package);
    assert_eq!(
        component_names(&def.classes[0].class),
        ["rho", "nu", "E_oil"]
    );
}

#[test]
fn no_within_clause_and_an_empty_file() {
    let def = parse_form("within_none.mo");
    assert_eq!(def.within, None);
    let names: Vec<&str> = def
        .classes
        .iter()
        .map(|c| c.class.name.name.as_str())
        .collect();
    assert_eq!(names, ["SupplyPressure", "TankPressure"]);
    assert!(def.classes.iter().all(|c| !c.is_final));

    let empty = parse_form("only_comments.mo");
    assert_eq!(empty.within, None);
    assert!(empty.classes.is_empty());
}

// ---------------------------------------------------------------------------------------
// Class definitions
// ---------------------------------------------------------------------------------------

#[test]
fn class_kinds_and_class_prefixes() {
    use ClassKind::*;
    let def = parse_form("class_kinds.mo");
    let pkg = top(&def, "ClassKinds");
    assert_eq!(pkg.kind, Package);
    let got: Vec<(&str, ClassKind, bool, bool)> = nested_classes(pkg)
        .iter()
        .map(|(_, c, _)| (c.name.name.as_str(), c.kind, c.partial, c.encapsulated))
        .collect();
    let f = |purity| Function {
        purity,
        operator: false,
    };
    assert_eq!(
        got,
        vec![
            ("Note", Class, false, false),
            ("PartialValve", Model, true, false),
            ("FixedOrifice", Model, false, false),
            ("ValveData", Record, false, false),
            ("Gain", Block, false, false),
            ("HydraulicPort", Connector, false, false),
            ("SignalBus", ExpandableConnector, false, false),
            ("Pressure", Type, false, false),
            ("Angle", Type, false, false),
            ("square", f(Purity::Unspecified), false, false),
            ("cube", f(Purity::Pure), false, false),
            ("logValue", f(Purity::Impure), false, false),
            ("PartialFlowLaw", f(Purity::Unspecified), true, false),
            ("Internal", Package, false, true),
            ("PartialController", Block, true, true),
            ("Empty", Model, false, false),
        ]
    );
}

#[test]
fn long_class_descriptions_end_names_and_bodies() {
    let def = parse_form("class_kinds.mo");
    let pkg = top(&def, "ClassKinds");
    match &pkg.body {
        ClassBody::Long {
            description,
            end_name,
            ..
        } => {
            assert_eq!(strings(description), ["One class of each kind"]);
            assert_eq!(end_name.name, "ClassKinds");
        }
        other => panic!("ClassKinds is a long class, got {other:?}"),
    }
    // `"Nominal operating point" + " of a valve"`: two strings, kept apart.
    match &nested(pkg, "ValveData").body {
        ClassBody::Long { description, .. } => {
            assert_eq!(
                strings(description),
                ["Nominal operating point", " of a valve"]
            )
        }
        other => panic!("ValveData is a long class, got {other:?}"),
    }
    // A class holding only its annotation.
    let note = nested(pkg, "Note");
    let comp = composition(note);
    assert!(comp.elements.is_empty() && comp.sections.is_empty());
    assert_eq!(arg_names(annotation_of(note)), ["Documentation"]);
    // An empty class has no description, elements, sections or annotation.
    let empty = nested(pkg, "Empty");
    match &empty.body {
        ClassBody::Long {
            description,
            composition,
            end_name,
        } => {
            assert!(description.is_empty());
            assert!(composition.elements.is_empty() && composition.sections.is_empty());
            assert!(composition.annotation.is_none() && composition.external.is_none());
            assert_eq!(end_name.name, "Empty");
        }
        other => panic!("Empty is a long class, got {other:?}"),
    }
    // A short and a long type definition.
    assert!(matches!(
        nested(pkg, "Pressure").body,
        ClassBody::Short { .. }
    ));
    let angle = nested(pkg, "Angle");
    let ext = extends_clauses(angle);
    assert_eq!(ext.len(), 1);
    assert_eq!(ext[0].base.dotted(), "Real");
    assert!(arg(mod_args_of_extends(ext[0]), "unit").is_final);
}

fn mod_args_of_extends(e: &Extends) -> &[Argument] {
    &e.modification
        .as_ref()
        .expect("extends modification")
        .arguments
}

#[test]
fn operator_record_operators_and_operator_functions() {
    let def = parse_form("operator_record.mo");
    let rec = top(&def, "FlowState");
    assert_eq!(rec.kind, ClassKind::OperatorRecord);
    assert_eq!(component_names(rec), ["p", "q"]);

    let ctor = nested(rec, "'constructor'");
    assert_eq!(ctor.kind, ClassKind::Operator);
    assert!(ctor.encapsulated);
    match &ctor.body {
        ClassBody::Long { end_name, .. } => assert_eq!(end_name.name, "'constructor'"),
        other => panic!("'constructor' is a long class, got {other:?}"),
    }
    let from_values = nested(ctor, "fromValues");
    assert_eq!(
        from_values.kind,
        ClassKind::Function {
            purity: Purity::Unspecified,
            operator: false
        }
    );
    // `algorithm` followed directly by the annotation: an empty algorithm section.
    let comp = composition(from_values);
    assert_eq!(comp.sections.len(), 1);
    assert!(
        matches!(&comp.sections[0], Section::Algorithm { initial: false, statements } if statements.is_empty())
    );
    assert_eq!(arg_names(annotation_of(from_values)), ["Inline"]);

    let plus = nested(rec, "'+'");
    assert_eq!(
        plus.kind,
        ClassKind::Function {
            purity: Purity::Unspecified,
            operator: true
        }
    );
    assert!(plus.encapsulated);
    let minus = nested(rec, "'-'");
    assert_eq!(minus.kind, ClassKind::Operator);
    let fns: Vec<&str> = nested_classes(minus)
        .iter()
        .map(|(_, c, _)| c.name.name.as_str())
        .collect();
    assert_eq!(fns, ["negate", "subtract"]);
    assert_eq!(
        nested(rec, "'0'").kind,
        ClassKind::Function {
            purity: Purity::Unspecified,
            operator: true
        }
    );
}

/// `pure`/`impure` combined with `operator function` (syntax only).
#[test]
fn pure_and_impure_operator_functions() {
    let source = "operator record R\n  Real x;\n  encapsulated pure operator function '+'\n    import R;\n    input R a;\n    input R b;\n    output R c;\n  algorithm\n    c := R(a.x + b.x);\n  end '+';\n  encapsulated impure operator function 'String'\n    import R;\n    input R a;\n    output String s;\n  algorithm\n    s := String(a.x);\n  end 'String';\nend R;\n";
    let def = parse_text("<pure operator function>", source);
    let r = top(&def, "R");
    assert_eq!(
        nested(r, "'+'").kind,
        ClassKind::Function {
            purity: Purity::Pure,
            operator: true
        }
    );
    assert_eq!(
        nested(r, "'String'").kind,
        ClassKind::Function {
            purity: Purity::Impure,
            operator: true
        }
    );
}

#[test]
fn class_extends_specifier() {
    let def = parse_form("extends_class_specifier.mo");
    let tuned = class_at(&def, &["ValveVariants", "Tuned"]);
    assert_eq!(extends_clauses(tuned)[0].base.dotted(), "Base");

    let (prefixes, valve, _) = nested_element(tuned, "Valve");
    assert!(prefixes.redeclare && !prefixes.replaceable);
    assert_eq!(valve.kind, ClassKind::Model);
    match &valve.body {
        ClassBody::Extends {
            modification,
            description,
            composition,
            end_name,
        } => {
            let args = &modification.as_ref().expect("`Valve(k = 2e-7)`").arguments;
            assert_eq!(arg_names(args), ["k"]);
            assert_real(mod_binding_expr(&arg(args, "k").modification, "k"), "2e-7");
            assert_eq!(strings(description), ["Valve with internal leakage"]);
            assert_eq!(composition.elements.len(), 2);
            assert_eq!(end_name.name, "Valve");
        }
        other => panic!("`model extends Valve` has an extends body, got {other:?}"),
    }
    let (prefixes, medium, _) = nested_element(tuned, "Medium");
    assert!(prefixes.redeclare);
    assert_eq!(medium.kind, ClassKind::Package);
    match &medium.body {
        ClassBody::Extends {
            modification,
            description,
            end_name,
            ..
        } => {
            assert!(modification.is_none());
            assert!(description.is_empty());
            assert_eq!(end_name.name, "Medium");
        }
        other => panic!("`package extends Medium` has an extends body, got {other:?}"),
    }
}

fn short_body(
    class: &ClassDef,
) -> (
    Option<Causality>,
    &Name,
    &[Subscript],
    Option<&ClassModification>,
    &Description,
) {
    match &class.body {
        ClassBody::Short {
            causality,
            base,
            subscripts,
            modification,
            description,
        } => (
            *causality,
            base,
            subscripts,
            modification.as_ref(),
            description,
        ),
        other => panic!("`{}` is a short class, got {other:?}", class.name.name),
    }
}

#[test]
fn short_class_definitions() {
    let def = parse_form("short_class.mo");
    let pkg = top(&def, "ShortClasses");

    let (causality, base, subs, modification, description) = short_body(nested(pkg, "Pressure"));
    assert_eq!(
        (causality, base.dotted().as_str(), subs.len()),
        (None, "Real", 0)
    );
    let args = &modification.expect("Real(...)").arguments;
    assert_eq!(arg_names(args), ["unit", "min"]);
    assert!(arg(args, "unit").is_final && !arg(args, "min").is_final);
    assert_string(
        mod_binding_expr(&arg(args, "unit").modification, "unit"),
        "Pa",
    );
    assert_int(mod_binding_expr(&arg(args, "min").modification, "min"), "0");
    assert!(description.strings.is_empty() && description.annotation.is_none());

    // `connector Pin = input Real[3](start = 0) "..."`
    let pin = nested(pkg, "Pin");
    assert_eq!(pin.kind, ClassKind::Connector);
    let (causality, base, subs, modification, description) = short_body(pin);
    assert_eq!(causality, Some(Causality::Input));
    assert_eq!(base.dotted(), "Real");
    assert_eq!(subs.len(), 1);
    assert_int(sub_expr(&subs[0]), "3");
    assert_eq!(
        arg_names(&modification.expect("(start = 0)").arguments),
        ["start"]
    );
    assert_eq!(strings(&description.strings), ["Three measured pressures"]);

    let (causality, _, _, _, description) = short_body(nested(pkg, "PressureOutput"));
    assert_eq!(causality, Some(Causality::Output));
    assert!(
        description.annotation.is_some(),
        "annotation of a short class"
    );

    let (_, base, _, _, _) = short_body(nested(pkg, "Temperature"));
    assert!(base.global);
    assert_eq!(base.dotted(), ".Real");

    let (_, _, subs, modification, _) = short_body(nested(pkg, "Position3"));
    assert_eq!(subs.len(), 1);
    assert!(as_modify(&modification.expect("each unit").arguments[0]).each);
    assert_eq!(short_body(nested(pkg, "Matrix22")).2.len(), 2);

    let heavy = nested(pkg, "HeavyRig");
    assert_eq!(heavy.kind, ClassKind::Record);
    assert_eq!(short_body(heavy).1.dotted(), "RigParameters");
    assert_eq!(nested(pkg, "StiffSpring").kind, ClassKind::Model);
    let controller = nested(pkg, "Controller");
    assert_eq!(controller.kind, ClassKind::Block);
    assert_eq!(
        short_body(controller).1.dotted(),
        "Modelica.Blocks.Continuous.LimPID"
    );
    let oil = nested(pkg, "Oil");
    assert_eq!(oil.kind, ClassKind::Package);
    assert_eq!(
        strings(&short_body(oil).4.strings),
        ["Alias of the fluid package"]
    );
}

fn enum_body(class: &ClassDef) -> (&EnumLiterals, &Description) {
    match &class.body {
        ClassBody::Enumeration {
            literals,
            description,
        } => (literals, description),
        other => panic!("`{}` is an enumeration, got {other:?}", class.name.name),
    }
}

fn literal_list(literals: &EnumLiterals) -> &[EnumLiteral] {
    match literals {
        EnumLiterals::List(l) => l,
        EnumLiterals::Open => panic!("expected a list of literals, got `enumeration(:)`"),
    }
}

#[test]
fn enumerations_literals_and_the_open_enumeration() {
    let def = parse_form("enumerations.mo");
    let pkg = top(&def, "Enumerations");

    let (literals, description) = enum_body(nested(pkg, "SwitchingMode"));
    let lits = literal_list(literals);
    let names: Vec<&str> = lits.iter().map(|l| l.name.name.as_str()).collect();
    assert_eq!(names, ["Signed", "Complementary", "Off"]);
    assert_eq!(
        strings(&lits[0].description.strings),
        ["kappa in [-1, 1], rests at zero"]
    );
    assert!(lits[2].description.strings.is_empty());
    assert_eq!(
        strings(&description.strings),
        ["Actuation of the converter valves"]
    );
    assert!(description.annotation.is_some());

    let (literals, _) = enum_body(nested(pkg, "ValveState"));
    let lits = literal_list(literals);
    assert_eq!(lits.len(), 4);
    assert_eq!(lits[2].name.name, "open");
    assert!(lits[2].description.strings.is_empty() && lits[2].description.annotation.is_some());

    let converter = nested(pkg, "Converter");
    let (prefixes, fluid, _) = nested_element(converter, "Fluid");
    assert!(prefixes.replaceable);
    let (literals, description) = enum_body(fluid);
    assert_eq!(*literals, EnumLiterals::Open);
    assert_eq!(
        strings(&description.strings),
        ["Given by the user of the model"]
    );
    assert_eq!(
        binary_op(binding(comp(converter, "complementary").decl)),
        BinaryOp::Eq
    );

    // `hbc(redeclare type Fluid = enumeration(mineralOil, water "HFA fluid"), mode = ...)`
    let args = decl_args(comp(nested(pkg, "Rig"), "hbc").decl);
    let redeclaration = as_redeclare(&args[0]);
    assert!(redeclaration.redeclare && !redeclaration.replaceable);
    match &redeclaration.element {
        RedeclaredElement::Class(class) => {
            assert_eq!(class.kind, ClassKind::Type);
            assert_eq!(class.name.name, "Fluid");
            let lits = literal_list(enum_body(class).0);
            let names: Vec<&str> = lits.iter().map(|l| l.name.name.as_str()).collect();
            assert_eq!(names, ["mineralOil", "water"]);
            assert_eq!(strings(&lits[1].description.strings), ["HFA fluid"]);
        }
        other => panic!("expected a redeclared class, got {other:?}"),
    }
    assert_eq!(as_modify(&args[1]).name.dotted(), "mode");
}

#[test]
fn der_class_specifier() {
    let def = parse_form("der_class.mo");
    let pkg = top(&def, "Derivatives");
    let der = |name: &str| match &nested(pkg, name).body {
        ClassBody::Der {
            function,
            wrt,
            description,
        } => (
            function.dotted(),
            wrt.iter().map(|i| i.name.to_string()).collect::<Vec<_>>(),
            description.clone(),
        ),
        other => panic!("`{name}` is a der class, got {other:?}"),
    };
    let (function, wrt, description) = der("dq_ddp");
    assert_eq!(
        (function.as_str(), wrt),
        ("flowLaw", vec!["dp".to_string()])
    );
    assert_eq!(
        strings(&description.strings),
        ["Partial derivative by the pressure drop"]
    );
    let (function, wrt, description) = der("d2q");
    assert_eq!(
        (function.as_str(), wrt),
        ("flowLaw", vec!["dp".to_string(), "k".to_string()])
    );
    assert!(description.annotation.is_some());
    assert_eq!(der("dq_dk").0, ".Derivatives.flowLaw");
    assert!(matches!(
        nested(pkg, "dq_ddp").kind,
        ClassKind::Function { .. }
    ));

    // `k*dp*(dp^2 + dp_reg^2)^(-0.25)`: the exponent is a parenthesised signed number.
    let stmts = statements(nested(pkg, "flowLaw"));
    let StatementKind::Assign { value, .. } = &stmts[0].kind else {
        panic!("an assignment")
    };
    let (op, _, power) = binary(value);
    assert_eq!(op, BinaryOp::Mul);
    let (op, base, exponent) = binary(power);
    assert_eq!((op, binary_op(base)), (BinaryOp::Pow, BinaryOp::Add));
    let (op, operand) = unary(exponent);
    assert_eq!(op, UnaryOp::Minus);
    assert_real(operand, "0.25");
}

// ---------------------------------------------------------------------------------------
// Imports and extends
// ---------------------------------------------------------------------------------------

#[test]
fn the_four_import_forms_in_order() {
    let def = parse_form("imports.mo");
    let class = top(&def, "Imports");
    let imports = imports(class);
    assert_eq!(imports.len(), 5);
    match &imports[0].kind {
        ImportKind::Renaming { alias, name } => {
            assert_eq!(
                (alias.name.as_str(), name.dotted().as_str()),
                ("SI", "Modelica.Units.SI")
            )
        }
        other => panic!("import 1 is a renaming import, got {other:?}"),
    }
    match &imports[1].kind {
        ImportKind::Qualified(name) => assert_eq!(name.dotted(), "Modelica.Constants.pi"),
        other => panic!("import 2 is a qualified import, got {other:?}"),
    }
    match &imports[2].kind {
        ImportKind::Unqualified(name) => assert_eq!(name.dotted(), "Modelica.Math"),
        other => panic!("import 3 is an unqualified import, got {other:?}"),
    }
    match &imports[3].kind {
        ImportKind::Multiple { name, idents } => {
            assert_eq!(name.dotted(), "Modelica.Units.Conversions");
            let idents: Vec<&str> = idents.iter().map(|i| i.name.as_str()).collect();
            assert_eq!(idents, ["from_bar", "to_bar"]);
        }
        other => panic!("import 4 is a multiple import, got {other:?}"),
    }
    assert!(matches!(&imports[4].kind, ImportKind::Renaming { alias, .. } if alias.name == "g"));
    assert_eq!(
        strings(&imports[4].description.strings),
        ["Standard gravity"]
    );
    assert!(
        imports[..4]
            .iter()
            .all(|i| i.description.strings.is_empty())
    );
    assert_eq!(comp(class, "d_P").clause.type_name.dotted(), "SI.Diameter");
}

#[test]
fn extends_clauses_with_modifications_and_annotations() {
    let def = parse_form("extends_clause.mo");
    let orifice = class_at(&def, &["ExtendsForms", "Orifice"]);
    let ext = extends_clauses(orifice);
    let bases: Vec<String> = ext.iter().map(|e| e.base.dotted()).collect();
    assert_eq!(bases, ["TwoPort", "Thermal", ".ExtendsForms.Marker"]);
    assert!(ext[0].modification.is_none() && ext[0].annotation.is_none());

    let args = mod_args_of_extends(ext[1]);
    assert_eq!(arg_names(args), ["useHeat", "T"]);
    let use_heat = arg(args, "useHeat");
    assert!(use_heat.is_final && !use_heat.each);
    assert_eq!(
        mod_binding_expr(&use_heat.modification, "useHeat").kind,
        ExprKind::Bool(true)
    );
    let t = arg(args, "T");
    assert_eq!(
        arg_names(mod_args(&t.modification, "T")),
        ["start", "fixed"]
    );
    assert!(mod_binding(&t.modification).is_none());
    assert!(ext[1].annotation.is_some());

    assert!(ext[2].base.global && ext[2].modification.is_none() && ext[2].annotation.is_some());

    // `p(each start = 2e5), p_nom(min = 0) = 2e5 "raised nominal pressure"`
    let shifted = class_at(&def, &["ExtendsForms", "ShiftedOrifice"]);
    let args = mod_args_of_extends(extends_clauses(shifted)[0]);
    assert_eq!(arg_names(args), ["R", "p", "p_nom"]);
    let p = arg(args, "p");
    assert!(!p.each);
    assert!(as_modify(&mod_args(&p.modification, "p")[0]).each);
    let p_nom = arg(args, "p_nom");
    assert_eq!(arg_names(mod_args(&p_nom.modification, "p_nom")), ["min"]);
    assert_real(mod_binding_expr(&p_nom.modification, "p_nom"), "2e5");
    assert_eq!(strings(&p_nom.description), ["raised nominal pressure"]);
}

#[test]
fn selective_model_extension_with_break() {
    let def = parse_form("selective_extension.mo");
    let bypassed = class_at(&def, &["SelectiveExtension", "Bypassed"]);
    let args = mod_args_of_extends(extends_clauses(bypassed)[0]);
    assert_eq!(args.len(), 4);
    match &args[0] {
        Argument::Break(InheritanceBreak::Element(id)) => assert_eq!(id.name, "r2"),
        other => panic!("`break r2`, got {other:?}"),
    }
    match &args[1] {
        Argument::Break(InheritanceBreak::Connect(a, b)) => {
            assert_eq!(
                (cref_path(a).as_str(), cref_path(b).as_str()),
                ("r1.n", "r2.p")
            )
        }
        other => panic!("`break connect(r1.n, r2.p)`, got {other:?}"),
    }
    assert_real(
        mod_binding_expr(&as_modify(&args[2]).modification, "R"),
        "5e8",
    );
    assert!(
        matches!(&args[3], Argument::Break(InheritanceBreak::Connect(a, b))
        if cref_path(a) == "r2.n" && cref_path(b) == "b")
    );
    assert_eq!(equations(bypassed).len(), 1);

    // `extends Circuit(R = break)`
    let unset = class_at(&def, &["SelectiveExtension", "Unset"]);
    let r = as_modify(&mod_args_of_extends(extends_clauses(unset)[0])[0]);
    assert_eq!(r.name.dotted(), "R");
    assert!(matches!(
        mod_binding(&r.modification),
        Some(ModificationValue::Break(_))
    ));
}

// ---------------------------------------------------------------------------------------
// Components, prefixes, modifications
// ---------------------------------------------------------------------------------------

fn prefix(c: Option<Connection>, v: Option<Variability>, k: Option<Causality>) -> TypePrefix {
    TypePrefix {
        connection: c,
        variability: v,
        causality: k,
    }
}

#[test]
fn type_prefixes_in_the_forms_file() {
    use Causality::*;
    use Connection::*;
    use Variability::*;
    let def = parse_form("component_prefixes.mo");
    let pkg = top(&def, "TypePrefixes");
    let port = nested(pkg, "FluidPort");
    assert_eq!(comp(port, "p").clause.prefix, TypePrefix::default());
    assert_eq!(
        comp(port, "m_flow").clause.prefix,
        prefix(Some(Flow), None, None)
    );
    assert_eq!(
        comp(port, "h_outflow").clause.prefix,
        prefix(Some(Stream), None, None)
    );

    let block = nested(pkg, "SampleHold");
    let table = [
        ("T_P", prefix(None, Some(Parameter), None)),
        ("nStates", prefix(None, Some(Constant), None)),
        ("u", prefix(None, None, Some(Input))),
        ("mode", prefix(None, Some(Discrete), Some(Input))),
        ("y", prefix(None, Some(Discrete), Some(Output))),
        ("k", prefix(None, Some(Discrete), None)),
        ("active", prefix(None, None, Some(Output))),
        ("offset", prefix(None, Some(Parameter), None)),
    ];
    for (name, expected) in table {
        assert_eq!(
            comp(block, name).clause.prefix,
            expected,
            "prefixes of `{name}`"
        );
    }
    assert_eq!(comp(block, "offset").clause.type_name.dotted(), "RealInput");
}

/// All 3 x 4 x 3 combinations of the specification's `type-prefix` (syntax only: some of
/// them are rejected later, by the semantic rules).
#[test]
fn every_type_prefix_combination() {
    let connections = [
        (None, ""),
        (Some(Connection::Flow), "flow "),
        (Some(Connection::Stream), "stream "),
    ];
    let variabilities = [
        (None, ""),
        (Some(Variability::Discrete), "discrete "),
        (Some(Variability::Parameter), "parameter "),
        (Some(Variability::Constant), "constant "),
    ];
    let causalities = [
        (None, ""),
        (Some(Causality::Input), "input "),
        (Some(Causality::Output), "output "),
    ];
    let mut count = 0;
    for (c, c_text) in connections {
        for (v, v_text) in variabilities {
            for (k, k_text) in causalities {
                let source = format!("connector C\n  {c_text}{v_text}{k_text}Real x;\nend C;\n");
                let def = parse_text(&format!("<{}>", source.trim()), &source);
                assert_eq!(
                    comp(top(&def, "C"), "x").clause.prefix,
                    prefix(c, v, k),
                    "{source}"
                );
                count += 1;
            }
        }
    }
    assert_eq!(count, 36);
}

#[test]
fn component_declarations_dimensions_conditions_and_lists() {
    let def = parse_form("component_declarations.mo");
    let pkg = top(&def, "Declarations");

    let norm = nested(pkg, "weightedNorm");
    let v = comp(norm, "v");
    assert!(v.clause.subscripts.is_empty());
    assert!(matches!(v.decl.subscripts.as_slice(), [Subscript::All(_)]));
    let w = comp(norm, "W");
    assert!(matches!(
        w.clause.subscripts.as_slice(),
        [Subscript::All(_), Subscript::All(_)]
    ));
    assert!(w.decl.subscripts.is_empty());

    let pipe = nested(pkg, "Pipe");
    // `parameter Real L = 1.15, d = 3e-3 "..."`: one clause, the description is d's.
    let (l, d) = (comp(pipe, "L"), comp(pipe, "d"));
    assert!(std::ptr::eq(l.clause, d.clause));
    assert!(l.decl.description.strings.is_empty());
    assert_eq!(
        strings(&d.decl.description.strings),
        ["Length and diameter in m"]
    );
    // Dimensions on the name, on the type, on both.
    let p = comp(pipe, "p");
    assert_eq!(binary_op(sub_expr(&p.decl.subscripts[0])), BinaryOp::Add);
    assert!(as_modify(&decl_args(p.decl)[0]).each);
    let q = comp(pipe, "q");
    assert_eq!((q.clause.subscripts.len(), q.decl.subscripts.len()), (1, 0));
    let a = comp(pipe, "A");
    assert_eq!((a.clause.subscripts.len(), a.decl.subscripts.len()), (1, 1));
    assert_int(sub_expr(&a.clause.subscripts[0]), "2");
    assert_ref(sub_expr(&a.decl.subscripts[0]), "nSeg");
    // Conditional components.
    let heat = comp(pipe, "heatPort");
    assert_ref(
        heat.decl.condition.as_ref().expect("`if useHeat`"),
        "useHeat",
    );
    assert_eq!(
        strings(&heat.decl.description.strings),
        ["Optional thermal port"]
    );
    assert!(heat.decl.description.annotation.is_some());
    let wall = comp(pipe, "wall");
    assert_eq!(
        binary_op(wall.decl.condition.as_ref().expect("a condition")),
        BinaryOp::And
    );
    assert!(comp(pipe, "q").decl.condition.is_none());
    // Three declarations in one clause, each with its own modification and description.
    let (re, lambda, tau) = (comp(pipe, "Re"), comp(pipe, "lambda"), comp(pipe, "tau_w"));
    assert!(std::ptr::eq(re.clause, tau.clause));
    assert_eq!(re.clause.components.len(), 3);
    assert!(re.decl.modification.is_none());
    assert_eq!(arg_names(decl_args(lambda.decl)), ["min"]);
    assert_eq!(
        strings(&lambda.decl.description.strings),
        ["Friction factor"]
    );
    assert_eq!(arg_names(decl_args(tau.decl)), ["start", "fixed"]);
    assert_int(binding(tau.decl), "0");
}

#[test]
fn modifications_each_final_nested_and_bindings() {
    let def = parse_form("modifications.mo");
    let rig = class_at(&def, &["Modifications", "Rig"]);

    // `p(each start = 1e5, each final unit = "Pa", nominal = {...}) "Node pressures"`
    let p = comp(rig, "p");
    let flags: Vec<(String, bool, bool)> = decl_args(p.decl)
        .iter()
        .map(|a| {
            let m = as_modify(a);
            (m.name.dotted(), m.each, m.is_final)
        })
        .collect();
    assert_eq!(
        flags,
        [
            ("start".to_string(), true, false),
            ("unit".to_string(), true, true),
            ("nominal".to_string(), false, false)
        ]
    );
    assert!(
        matches!(&mod_binding_expr(&arg(decl_args(p.decl), "nominal").modification, "nominal").kind,
        ExprKind::Array(items) if items.len() == 3)
    );
    assert_eq!(strings(&p.decl.description.strings), ["Node pressures"]);

    // `cyl(final m = 20, friction(d_v = 200, d_c(min = 0) = 100 "..."), stroke(...))`
    let cyl = decl_args(comp(rig, "cyl").decl);
    assert_eq!(arg_names(cyl), ["m", "friction", "stroke"]);
    assert!(arg(cyl, "m").is_final);
    let friction = mod_args(&arg(cyl, "friction").modification, "friction");
    assert_eq!(arg_names(friction), ["d_v", "d_c"]);
    let d_c = arg(friction, "d_c");
    assert_eq!(arg_names(mod_args(&d_c.modification, "d_c")), ["min"]);
    assert_int(mod_binding_expr(&d_c.modification, "d_c"), "100");
    assert_eq!(
        strings(&d_c.description),
        ["Coulomb friction, paper Tab. 2"]
    );
    assert!(mod_binding(&arg(cyl, "friction").modification).is_none());

    // `pair(each m = 10, each final friction(d_v = 100))`
    let pair = decl_args(comp(rig, "pair").decl);
    assert!(arg(pair, "m").each && !arg(pair, "m").is_final);
    assert!(arg(pair, "friction").each && arg(pair, "friction").is_final);

    // `=` and `:=` bindings.
    let cylinder = class_at(&def, &["Modifications", "Cylinder"]);
    let m = comp(cylinder, "m")
        .decl
        .modification
        .as_ref()
        .unwrap()
        .binding
        .as_ref()
        .unwrap();
    assert!(!m.assign);
    let scaled = class_at(&def, &["Modifications", "scaled"]);
    let factor = comp(scaled, "factor").decl;
    let b = factor
        .modification
        .as_ref()
        .unwrap()
        .binding
        .as_ref()
        .expect("`:= 2`");
    assert!(b.assign, "`:=` binding");
    assert!(
        matches!(&b.value, ModificationValue::Expr(e) if e.kind == ExprKind::Integer("2".into()))
    );
    assert_eq!(
        strings(&factor.description.strings),
        ["Deprecated := binding of a function input"]
    );
}

#[test]
fn replaceable_constrainedby_and_redeclarations() {
    let def = parse_form("modifications.mo");
    let rig = class_at(&def, &["Modifications", "Rig"]);

    // `replaceable model Valve = Orifice constrainedby PartialValve(k(min = 0)) "..."`
    let (prefixes, valve, constraint) = nested_element(rig, "Valve");
    assert!(prefixes.replaceable && !prefixes.redeclare);
    assert_eq!(short_body(valve).1.dotted(), "Orifice");
    let constraint = constraint.expect("constrainedby");
    assert_eq!(constraint.clause.base.dotted(), "PartialValve");
    let k = arg(
        &constraint
            .clause
            .modification
            .as_ref()
            .expect("(k(min = 0))")
            .arguments,
        "k",
    );
    assert_eq!(arg_names(mod_args(&k.modification, "k")), ["min"]);
    assert_eq!(
        strings(&constraint.description.strings),
        ["Any valve with a flow coefficient"]
    );

    // `replaceable Orifice valve(k = 2e-7) constrainedby PartialValve(k(max = 1)) "..."`
    let valve = comp(rig, "valve");
    assert!(valve.prefixes.replaceable);
    assert_eq!(arg_names(decl_args(valve.decl)), ["k"]);
    let constraint = valve.constraint.expect("constrainedby");
    assert_eq!(constraint.clause.base.dotted(), "PartialValve");
    assert!(constraint.clause.modification.is_some());
    assert_eq!(strings(&constraint.description.strings), ["The main valve"]);
    assert!(valve.decl.description.strings.is_empty());

    // `extends Rig(redeclare model Valve = Nozzle(k = 3e-8), redeclare Nozzle valve(k = 1e-8), cyl(m = break))`
    let tuned = class_at(&def, &["Modifications", "TunedRig"]);
    let args = mod_args_of_extends(extends_clauses(tuned)[0]);
    assert_eq!(args.len(), 3);
    let r0 = as_redeclare(&args[0]);
    assert!(r0.redeclare && !r0.replaceable && !r0.each && !r0.is_final && r0.constraint.is_none());
    match &r0.element {
        RedeclaredElement::Class(class) => {
            assert_eq!(
                (class.kind, class.name.name.as_str()),
                (ClassKind::Model, "Valve")
            );
            let (_, base, _, modification, _) = short_body(class);
            assert_eq!(base.dotted(), "Nozzle");
            assert_eq!(
                arg_names(&modification.expect("(k = 3e-8)").arguments),
                ["k"]
            );
        }
        other => panic!("expected a redeclared class, got {other:?}"),
    }
    let r1 = as_redeclare(&args[1]);
    match &r1.element {
        RedeclaredElement::Component(clause) => {
            assert_eq!(clause.type_name.dotted(), "Nozzle");
            assert_eq!(clause.components.len(), 1);
            assert_eq!(clause.components[0].name.name, "valve");
            assert_eq!(arg_names(decl_args(&clause.components[0])), ["k"]);
        }
        other => panic!("expected a redeclared component, got {other:?}"),
    }
    let cyl = as_modify(&args[2]);
    assert_eq!(cyl.name.dotted(), "cyl");
    let m = arg(mod_args(&cyl.modification, "cyl"), "m");
    assert!(
        matches!(
            mod_binding(&m.modification),
            Some(ModificationValue::Break(_))
        ),
        "`m = break`"
    );

    // `redeclare replaceable model Valve = ... constrainedby PartialValve(k = 1e-7), redeclare final Orifice valve`
    let open = class_at(&def, &["Modifications", "OpenRig"]);
    let args = mod_args_of_extends(extends_clauses(open)[0]);
    let r0 = as_redeclare(&args[0]);
    assert!(r0.redeclare && r0.replaceable);
    let c = r0
        .constraint
        .as_ref()
        .expect("constrainedby in a modification");
    assert_eq!(c.base.dotted(), "PartialValve");
    assert!(c.modification.is_some());
    let r1 = as_redeclare(&args[1]);
    assert!(r1.redeclare && r1.is_final && !r1.replaceable && !r1.each);

    // `rigs(redeclare each Nozzle valve(k = 5e-8), each cyl(m = 15))`, `spare(replaceable model ...)`
    let bank = class_at(&def, &["Modifications", "Bank"]);
    let rigs = decl_args(comp(bank, "rigs").decl);
    let r = as_redeclare(&rigs[0]);
    assert!(r.redeclare && r.each && !r.is_final);
    assert!(
        matches!(&r.element, RedeclaredElement::Component(c) if c.type_name.dotted() == "Nozzle")
    );
    assert!(as_modify(&rigs[1]).each);
    let spare = decl_args(comp(bank, "spare").decl);
    let r = as_redeclare(&spare[0]);
    assert!(
        !r.redeclare && r.replaceable,
        "`replaceable` without `redeclare` in a modification"
    );
    assert!(matches!(&r.element, RedeclaredElement::Class(c) if c.name.name == "Valve"));
    assert_eq!(
        r.constraint.as_ref().expect("constrainedby").base.dotted(),
        "PartialValve"
    );
}

#[test]
fn element_prefixes_inner_outer_replaceable_redeclare_final() {
    let def = parse_form("element_prefixes.mo");
    let pkg = top(&def, "ElementPrefixes");
    let flags = |p: &ElementPrefixes| (p.redeclare, p.is_final, p.inner, p.outer, p.replaceable);

    assert_eq!(
        flags(comp(nested(pkg, "PartialAccumulator"), "env").prefixes),
        (false, false, false, true, false)
    );
    let sub = nested(pkg, "Subsystem");
    assert_eq!(
        flags(comp(sub, "env").prefixes),
        (false, false, true, true, false)
    );
    let acc = comp(sub, "acc");
    assert_eq!(flags(acc.prefixes), (false, false, false, false, true));
    let constraint = acc.constraint.expect("constrainedby");
    assert_eq!(constraint.clause.base.dotted(), "PartialAccumulator");
    assert_eq!(
        arg_names(&constraint.clause.modification.as_ref().unwrap().arguments),
        ["V_A"]
    );
    assert_eq!(
        strings(&constraint.description.strings),
        ["Accumulator at node A"]
    );
    assert!(constraint.description.annotation.is_some());
    let n = comp(sub, "n");
    assert_eq!(flags(n.prefixes), (false, true, false, false, false));
    assert_eq!(n.clause.prefix.variability, Some(Variability::Parameter));
    let (p, _, c) = nested_element(sub, "Valve");
    assert_eq!(flags(p), (false, false, false, false, true));
    assert_eq!(
        c.expect("constrainedby").clause.base.dotted(),
        "PartialValve"
    );

    let heavy = nested(pkg, "HeavySubsystem");
    let acc = comp(heavy, "acc");
    assert_eq!(flags(acc.prefixes), (true, false, false, false, true));
    assert_eq!(
        acc.constraint.expect("constrainedby").clause.base.dotted(),
        "PistonAccumulator"
    );
    let (p, valve, _) = nested_element(heavy, "Valve");
    assert_eq!(flags(p), (true, true, false, false, false));
    assert_eq!(short_body(valve).1.dotted(), "ValveB");

    assert_eq!(
        flags(comp(nested(pkg, "Top"), "env").prefixes),
        (false, true, true, false, false)
    );

    // All five in the specification's order (syntax only).
    let source = "model M\n  redeclare final inner outer replaceable Real x;\nend M;\n";
    let def = parse_text("<all element prefixes>", source);
    assert_eq!(
        flags(comp(top(&def, "M"), "x").prefixes),
        (true, true, true, true, true)
    );
}

// ---------------------------------------------------------------------------------------
// Sections, equations, statements
// ---------------------------------------------------------------------------------------

#[test]
fn public_protected_equation_and_algorithm_sections() {
    let def = parse_form("sections.mo");
    let class = top(&def, "ValveSpool");
    let comp = composition(class);
    assert_eq!(comp.elements.len(), 3);
    let kinds: Vec<String> = comp
        .sections
        .iter()
        .map(|s| match s {
            Section::Public(e) => format!("public {}", e.len()),
            Section::Protected(e) => format!("protected {}", e.len()),
            Section::Equations { initial, equations } => {
                format!(
                    "{}equation {}",
                    if *initial { "initial " } else { "" },
                    equations.len()
                )
            }
            Section::Algorithm {
                initial,
                statements,
            } => {
                format!(
                    "{}algorithm {}",
                    if *initial { "initial " } else { "" },
                    statements.len()
                )
            }
        })
        .collect();
    assert_eq!(
        kinds,
        [
            "protected 2",
            "public 1",
            "initial equation 1",
            "initial algorithm 1",
            "equation 1",
            "algorithm 1",
            "equation 0",
            "protected 1",
            "algorithm 1",
        ]
    );
    assert_eq!(
        component_names(class),
        [
            "t_sw", "command", "a", "s", "s_switch", "overlap", "nSwitch"
        ]
    );
}

#[test]
fn equation_forms() {
    let def = parse_form("equations.mo");
    let stack = class_at(&def, &["Equations", "CheckValveStack"]);
    let eqs = equations(stack);
    let kind = |e: &Equation| match &e.kind {
        EquationKind::Simple { .. } => "simple",
        EquationKind::If { .. } => "if",
        EquationKind::For { .. } => "for",
        EquationKind::Connect { .. } => "connect",
        EquationKind::When { .. } => "when",
        EquationKind::Call { .. } => "call",
    };
    let kinds: Vec<&str> = eqs.iter().map(|e| kind(e)).collect();
    assert_eq!(
        kinds,
        [
            "for", "for", "for", "simple", "simple", "simple", "when", "call", "call", "when"
        ]
    );

    // `for i in 1:n loop connect(inlet[i], vol[i].port) annotation(...); ... end for`
    let EquationKind::For { indices, body } = &eqs[0].kind else {
        unreachable!()
    };
    assert_eq!(index_names(indices), ["i"]);
    let (start, step, stop) = range(indices[0].range.as_ref().expect("in 1:n"));
    assert_int(start, "1");
    assert!(step.is_none());
    assert_ref(stop, "n");
    let body_kinds: Vec<&str> = body.iter().map(kind).collect();
    assert_eq!(body_kinds, ["connect", "simple", "simple"]);
    let EquationKind::Connect { from, to } = &body[0].kind else {
        unreachable!()
    };
    assert_eq!(
        (cref_path(from).as_str(), cref_path(to).as_str()),
        ("inlet", "vol.port")
    );
    assert_eq!(from.parts[0].subscripts.len(), 1);
    assert_eq!(to.parts[0].subscripts.len(), 1);
    assert!(to.parts[1].subscripts.is_empty());
    assert!(body[0].description.annotation.is_some());

    // `for i loop if ... elseif ... else ... end if; end for`
    let EquationKind::For { indices, body } = &eqs[1].kind else {
        unreachable!()
    };
    assert_eq!(index_names(indices), ["i"]);
    assert!(indices[0].range.is_none(), "implicit range");
    let EquationKind::If {
        branches,
        otherwise,
    } = &body[0].kind
    else {
        panic!("an if-equation, got {:?}", body[0].kind)
    };
    assert_eq!(branches.len(), 2);
    assert_eq!(binary_op(&branches[0].0), BinaryOp::Gt);
    assert_eq!(strings(&branches[0].1[0].description.strings), ["open"]);
    assert_eq!(
        strings(&branches[1].1[0].description.strings),
        ["closed, inside the cracking band"]
    );
    let otherwise = otherwise.as_ref().expect("else branch");
    assert_eq!(
        strings(&otherwise[0].description.strings),
        ["closed, leakage only"]
    );

    // `for j in 1:2, i in 1:n loop`
    let EquationKind::For { indices, .. } = &eqs[2].kind else {
        unreachable!()
    };
    assert_eq!(index_names(indices), ["j", "i"]);
    assert!(indices.iter().all(|i| i.range.is_some()));

    // `(qTot, qMax) = sumAndMax(q)`
    let EquationKind::Simple { lhs, rhs } = &eqs[3].kind else {
        unreachable!()
    };
    match &lhs.kind {
        ExprKind::Tuple(slots) => {
            assert_eq!(slots.len(), 2);
            assert_ref(slots[0].as_ref().unwrap(), "qTot");
            assert_ref(slots[1].as_ref().unwrap(), "qMax");
        }
        other => panic!("a tuple on the left, got {other:?}"),
    }
    assert_eq!(callee(rhs), "sumAndMax");
    let EquationKind::Simple { lhs, .. } = &eqs[4].kind else {
        unreachable!()
    };
    assert!(matches!(call(lhs).0, CallTarget::Der));

    // `when x < 0 then reinit(v, -0.5*pre(v)); elsewhen x > 0.02 then reinit(v, 0); end when`
    let EquationKind::When { branches } = &eqs[6].kind else {
        unreachable!()
    };
    assert_eq!(branches.len(), 2);
    assert_eq!(binary_op(&branches[0].0), BinaryOp::Lt);
    let EquationKind::Call { function, args } = &branches[0].1[0].kind else {
        panic!("reinit call, got {:?}", branches[0].1[0].kind)
    };
    assert_eq!(cref_path(function), "reinit");
    assert_eq!(args.positional.len(), 2);
    let (op, operand) = unary(positional_expr(args, 1));
    assert_eq!((op, binary_op(operand)), (UnaryOp::Minus, BinaryOp::Mul));

    // assert with two and with three arguments.
    let EquationKind::Call { function, args } = &eqs[7].kind else {
        unreachable!()
    };
    assert_eq!(
        (cref_path(function).as_str(), args.positional.len()),
        ("assert", 2)
    );
    assert_string(positional_expr(args, 1), "Plate left its seat");
    let EquationKind::Call { args, .. } = &eqs[8].kind else {
        unreachable!()
    };
    assert_eq!(args.positional.len(), 3);
    assert_eq!(
        cref_path(as_ref(positional_expr(args, 2))),
        "AssertionLevel.warning"
    );

    let EquationKind::When { branches } = &eqs[9].kind else {
        unreachable!()
    };
    let EquationKind::Call { function, args } = &branches[0].1[0].kind else {
        unreachable!()
    };
    assert_eq!(cref_path(function), "terminate");
    assert_string(positional_expr(args, 0), "Stack saturated");
}

#[test]
fn statement_forms() {
    let def = parse_form("statements.mo");
    let pkg = top(&def, "Statements");

    // for ... loop if ... then index := i; break; end if; end for
    let first = statements(nested(pkg, "firstAbove"));
    assert_eq!(first.len(), 1);
    let StatementKind::For { indices, body } = &first[0].kind else {
        panic!("a for statement")
    };
    assert_eq!(callee(range(indices[0].range.as_ref().unwrap()).2), "size");
    let StatementKind::If {
        branches,
        otherwise,
    } = &body[0].kind
    else {
        panic!("an if statement")
    };
    assert_eq!(branches.len(), 1);
    assert!(otherwise.is_none());
    assert!(
        matches!(&branches[0].1[0].kind, StatementKind::Assign { target, .. } if cref_path(target) == "index")
    );
    assert_eq!(branches[0].1[1].kind, StatementKind::Break);

    // if ... return; while ... loop ... if/elseif/else ... end while
    let newton = statements(nested(pkg, "newtonRoot"));
    assert_eq!(newton.len(), 3);
    let StatementKind::If { branches, .. } = &newton[0].kind else {
        panic!("an if statement")
    };
    assert_eq!(
        strings(&branches[0].1[0].description.strings),
        ["trivial root"]
    );
    assert_eq!(branches[0].1[1].kind, StatementKind::Return);
    let StatementKind::While { condition, body } = &newton[2].kind else {
        panic!("a while statement")
    };
    assert_eq!(binary_op(condition), BinaryOp::Gt);
    assert_eq!(body.len(), 4);
    let StatementKind::If {
        branches,
        otherwise,
    } = &body[3].kind
    else {
        panic!("an if statement")
    };
    assert_eq!(branches.len(), 2);
    assert!(
        matches!(&branches[0].1[0].kind, StatementKind::Call { function, .. } if cref_path(function) == "assert")
    );
    assert_eq!(branches[1].1[0].kind, StatementKind::Break);
    assert_eq!(otherwise.as_deref(), Some(&[][..]), "an empty else branch");

    let sum = statements(nested(pkg, "matrixSum"));
    let StatementKind::For { indices, .. } = &sum[0].kind else {
        panic!("a for statement")
    };
    assert_eq!(index_names(indices), ["i", "j"]);

    // (mean, , hi) := stats(p) "..."; for i loop ...; when ... elsewhen ...
    let monitor = statements(nested(pkg, "Monitor"));
    assert_eq!(monitor.len(), 3);
    let StatementKind::MultiAssign {
        targets,
        function,
        args,
    } = &monitor[0].kind
    else {
        panic!("a multi-output assignment, got {:?}", monitor[0].kind)
    };
    assert_eq!(targets.len(), 3);
    assert_ref(targets[0].as_ref().unwrap(), "mean");
    assert!(targets[1].is_none(), "the omitted output");
    assert_ref(targets[2].as_ref().unwrap(), "hi");
    assert_eq!(cref_path(function), "stats");
    assert_eq!(args.positional.len(), 1);
    assert_eq!(
        strings(&monitor[0].description.strings),
        ["the minimum is not needed"]
    );
    let StatementKind::For { indices, .. } = &monitor[1].kind else {
        panic!("a for statement")
    };
    assert!(indices[0].range.is_none());
    let StatementKind::When { branches } = &monitor[2].kind else {
        panic!("a when statement")
    };
    assert_eq!(branches.len(), 2);
    assert_eq!(branches[0].1.len(), 2);
    assert_eq!(strings(&branches[1].1[0].description.strings), ["reset"]);
}

// ---------------------------------------------------------------------------------------
// Expressions
// ---------------------------------------------------------------------------------------

#[test]
fn operators_precedence_and_associativity_in_the_forms_file() {
    use BinaryOp::*;
    let def = parse_form("expressions_operators.mo");
    let class = top(&def, "Operators");
    let b = |name: &str| binding(comp(class, name).decl).clone();

    // -a^2 is -(a^2)
    let x = b("x");
    let (op, operand) = unary(&x);
    assert_eq!((op, binary_op(operand)), (UnaryOp::Minus, Pow));
    // +a - b - c is ((+a) - b) - c
    let y = b("y");
    let (op, lhs, rhs) = binary(&y);
    assert_eq!(op, Sub);
    assert_ref(rhs, "c");
    let (op, inner_lhs, inner_rhs) = binary(lhs);
    assert_eq!(op, Sub);
    assert_ref(inner_rhs, "b");
    assert_eq!(unary(inner_lhs).0, UnaryOp::Plus);
    // a/b*c is (a/b)*c
    let z = b("z");
    let (op, lhs, _) = binary(&z);
    assert_eq!((op, binary_op(lhs)), (Mul, Div));
    // 2*(-3) + a^(-2) - (-b)
    let w = b("w");
    let (op, sum, neg_b) = binary(&w);
    assert_eq!(op, Sub);
    assert_eq!(unary(neg_b).0, UnaryOp::Minus);
    let (op, product, power) = binary(sum);
    assert_eq!(op, Add);
    let (op, two, neg_three) = binary(product);
    assert_eq!(op, Mul);
    assert_int(two, "2");
    assert_int(unary(neg_three).1, "3");
    let (op, _, exponent) = binary(power);
    assert_eq!((op, unary(exponent).0), (Pow, UnaryOp::Minus));
    // Element-wise operators.
    let ops: Vec<BinaryOp> = ["e1", "e2", "e3", "e4", "e5"]
        .iter()
        .map(|n| binary_op(&b(n)))
        .collect();
    assert_eq!(ops, [ElemAdd, ElemSub, ElemMul, ElemDiv, ElemPow]);
    assert_eq!(unary(&b("e6")).0, UnaryOp::ElemMinus);
    // Relations.
    let ops: Vec<BinaryOp> = ["r1", "r2", "r3", "r4", "r5", "r6"]
        .iter()
        .map(|n| binary_op(&b(n)))
        .collect();
    assert_eq!(ops, [Lt, Le, Gt, Ge, Eq, Ne]);
    // not r1 and r2 or r3 is ((not r1) and r2) or r3
    let l1 = b("l1");
    let (op, lhs, rhs) = binary(&l1);
    assert_eq!(op, Or);
    assert_ref(rhs, "r3");
    let (op, not_r1, _) = binary(lhs);
    assert_eq!((op, unary(not_r1).0), (And, UnaryOp::Not));
    // a < -b or -a > b: signs at the start of each relation operand.
    let l3 = b("l3");
    let (op, lt, gt) = binary(&l3);
    assert_eq!((op, binary_op(lt), binary_op(gt)), (Or, Lt, Gt));
    assert_eq!(unary(binary(lt).2).0, UnaryOp::Minus);
    assert_eq!(unary(binary(gt).1).0, UnaryOp::Minus);
    // if-expression with elseif, and one in parentheses as a factor.
    match &b("s").kind {
        ExprKind::If {
            branches,
            otherwise,
        } => {
            assert_eq!(branches.len(), 2);
            assert_eq!(unary(otherwise).0, UnaryOp::Minus);
        }
        other => panic!("an if-expression, got {other:?}"),
    }
    let t = b("t");
    let (op, lhs, _) = binary(&t);
    assert_eq!(op, Mul);
    assert!(matches!(lhs.kind, ExprKind::If { .. }));
    // String concatenation is left-associative `+`.
    let msg = b("msg");
    let (op, lhs, rhs) = binary(&msg);
    assert_eq!((op, callee(rhs)), (Add, "String".to_string()));
    let (op, lhs, rhs) = binary(lhs);
    assert_eq!(op, Add);
    assert_string(rhs, ", b = ");
    let (_, first, _) = binary(lhs);
    assert_string(first, "a = ");
}

#[test]
fn expression_precedence_with_parse_expression() {
    use BinaryOp::*;
    // -x^2 is Unary(Minus, Binary(Pow))
    let e = expr("-x^2");
    let (op, operand) = unary(&e);
    assert_eq!(op, UnaryOp::Minus);
    let (op, base, exp) = binary(operand);
    assert_eq!(op, Pow);
    assert_ref(base, "x");
    assert_int(exp, "2");
    // a - b - c is Sub(Sub(a, b), c)
    let e = expr("a - b - c");
    let (op, lhs, rhs) = binary(&e);
    assert_eq!(op, Sub);
    assert_ref(rhs, "c");
    let (op, a, b) = binary(lhs);
    assert_eq!(op, Sub);
    assert_ref(a, "a");
    assert_ref(b, "b");
    // a + b*c is Add(a, Mul(b, c)); -a*b + c is Add(Unary(Minus, Mul(a, b)), c)
    let e = expr("a + b*c");
    let (op, _, rhs) = binary(&e);
    assert_eq!((op, binary_op(rhs)), (Add, Mul));
    let e = expr("-a*b + c");
    let (op, lhs, _) = binary(&e);
    assert_eq!(op, Add);
    assert_eq!(binary_op(unary(lhs).1), Mul);
    // a ^ b with an element-wise power, x .* y ./ z is (x .* y) ./ z
    assert_eq!(binary_op(&expr("a .^ b")), ElemPow);
    let e = expr("x .* y ./ z");
    let (op, lhs, _) = binary(&e);
    assert_eq!((op, binary_op(lhs)), (ElemDiv, ElemMul));
    // a or b and c is Or(a, And(b, c)); not a = b binds the relation first
    let e = expr("a or b and c");
    let (op, _, rhs) = binary(&e);
    assert_eq!((op, binary_op(rhs)), (Or, And));
    let e = expr("not a == b");
    let (op, operand) = unary(&e);
    assert_eq!((op, binary_op(operand)), (UnaryOp::Not, Eq));
    // a < b + 1 compares after adding
    let e = expr("a < b + 1");
    let (op, _, rhs) = binary(&e);
    assert_eq!((op, binary_op(rhs)), (Lt, Add));
    // A range binds weaker than `or`: 1:n+1 is 1:(n+1)
    let e = expr("1:n+1");
    assert_eq!(binary_op(range(&e).2), Add);
    // A parenthesised single expression is that expression.
    let e = expr("(a + b)*c");
    let (op, lhs, _) = binary(&e);
    assert_eq!((op, binary_op(lhs)), (Mul, Add));
}

#[test]
fn ranges_and_if_expressions_with_parse_expression() {
    let e = expr("1:n");
    let (start, step, stop) = range(&e);
    assert_int(start, "1");
    assert!(step.is_none());
    assert_ref(stop, "n");
    let e = expr("1:2:n");
    let (start, step, stop) = range(&e);
    assert_int(start, "1");
    assert_int(step.expect("a step"), "2");
    assert_ref(stop, "n");
    let e = expr("if a then 1 elseif b then 2 else 3");
    match &e.kind {
        ExprKind::If {
            branches,
            otherwise,
        } => {
            assert_eq!(branches.len(), 2);
            assert_ref(&branches[0].0, "a");
            assert_int(&branches[0].1, "1");
            assert_ref(&branches[1].0, "b");
            assert_int(otherwise, "3");
        }
        other => panic!("an if-expression, got {other:?}"),
    }
}

#[test]
fn array_expressions_with_parse_expression() {
    match &expr("{1, 2, 3}").kind {
        ExprKind::Array(items) => assert_eq!(items.len(), 3),
        other => panic!("an array, got {other:?}"),
    }
    match &expr("{i^2 for i in 1:10}").kind {
        ExprKind::ArrayComprehension { body, indices } => {
            assert_eq!(binary_op(body), BinaryOp::Pow);
            assert_eq!(index_names(indices), ["i"]);
            let (_, _, stop) = range(indices[0].range.as_ref().unwrap());
            assert_int(stop, "10");
        }
        other => panic!("a comprehension, got {other:?}"),
    }
    match &expr("[1, 2; 3, 4]").kind {
        ExprKind::Matrix(rows) => {
            assert_eq!(rows.iter().map(Vec::len).collect::<Vec<_>>(), [2, 2]);
            assert_int(&rows[1][0], "3");
        }
        other => panic!("a matrix, got {other:?}"),
    }
    // x[end - 1]
    let e = expr("x[end - 1]");
    let (op, lhs, _) = binary(sub_expr(&subscripts_of(&e)[0]));
    assert_eq!(op, BinaryOp::Sub);
    assert_eq!(lhs.kind, ExprKind::End);
    // x[2:end], x[:, 1]
    let e = expr("x[2:end]");
    let (start, step, stop) = range(sub_expr(&subscripts_of(&e)[0]));
    assert_int(start, "2");
    assert!(step.is_none());
    assert_eq!(stop.kind, ExprKind::End);
    let e = expr("x[:, 1]");
    let subs = subscripts_of(&e);
    assert!(matches!(subs[0], Subscript::All(_)));
    assert_int(sub_expr(&subs[1]), "1");
    // a.b[1, :].c keeps subscripts on their part
    let e = expr("a.b[1, :].c");
    let c = as_ref(&e);
    let shape: Vec<(&str, usize)> = c
        .parts
        .iter()
        .map(|p| (p.ident.name.as_str(), p.subscripts.len()))
        .collect();
    assert_eq!(shape, [("a", 0), ("b", 2), ("c", 0)]);
    assert!(!c.global);
    assert!(as_ref(&expr(".Modelica.Constants.pi")).global);
    // (a, , b): an output list with an empty slot
    match &expr("(a, , b)").kind {
        ExprKind::Tuple(slots) => {
            assert_eq!(slots.len(), 3);
            assert!(slots[0].is_some() && slots[1].is_none() && slots[2].is_some());
        }
        other => panic!("a tuple, got {other:?}"),
    }
    // (f(x))[1]
    match &expr("(f(x))[1]").kind {
        ExprKind::Index { base, subscripts } => {
            assert_eq!(callee(base), "f");
            assert_eq!(subscripts.len(), 1);
        }
        other => panic!("a subscripted parenthesised expression, got {other:?}"),
    }
}

#[test]
fn calls_with_parse_expression() {
    // sum(x[i] for i in 1:n): a reduction
    let e = expr("sum(x[i] for i in 1:n)");
    let (_, args) = call(&e);
    assert_eq!(callee(&e), "sum");
    assert_eq!(args.positional.len(), 1);
    assert!(args.named.is_empty());
    assert_eq!(
        index_names(args.comprehension.as_ref().expect("for indices")),
        ["i"]
    );
    // Positional then named arguments.
    let e = expr("f(1, 2, k = 3)");
    let (_, args) = call(&e);
    assert_eq!(args.positional.len(), 2);
    assert_eq!(named_names(args), ["k"]);
    assert!(args.comprehension.is_none());
    // Partial application, positional and named.
    let e = expr("quadrature(0, 1, function valveCurve(a = 2))");
    let (_, args) = call(&e);
    match &args.positional[2] {
        FunctionArg::Partial { function, args, .. } => {
            assert_eq!(function.dotted(), "valveCurve");
            assert_eq!(args.len(), 1);
            assert_eq!(args[0].name.name, "a");
        }
        other => panic!("a partial application, got {other:?}"),
    }
    let e = expr("quadrature(0, 1, f = function valveCurve(a = 2, b = 3))");
    let (_, args) = call(&e);
    assert_eq!(named_names(args), ["f"]);
    assert!(matches!(&args.named[0].value, FunctionArg::Partial { args, .. } if args.len() == 2));
    // der, initial, pure
    let e = expr("der(x)");
    let (target, args) = call(&e);
    assert_eq!(*target, CallTarget::Der);
    assert_ref(positional_expr(args, 0), "x");
    let e = expr("initial()");
    let (target, args) = call(&e);
    assert_eq!(*target, CallTarget::Initial);
    assert!(args.positional.is_empty() && args.named.is_empty());
    let e = expr("pure(f(x))");
    let (target, args) = call(&e);
    assert_eq!(*target, CallTarget::Pure);
    assert_eq!(callee(positional_expr(args, 0)), "f");
    // String concatenation with +
    let e = expr("\"a\" + \"b\"");
    let (op, lhs, rhs) = binary(&e);
    assert_eq!(op, BinaryOp::Add);
    assert_string(lhs, "a");
    assert_string(rhs, "b");
}

#[test]
fn literals_with_parse_expression() {
    let numbers = [
        ("1", ExprKind::Integer("1".into())),
        ("42", ExprKind::Integer("42".into())),
        ("1.5", ExprKind::Real("1.5".into())),
        ("2.", ExprKind::Real("2.".into())),
        (".5", ExprKind::Real(".5".into())),
        ("1e5", ExprKind::Real("1e5".into())),
        ("1.5E-3", ExprKind::Real("1.5E-3".into())),
        ("3e+2", ExprKind::Real("3e+2".into())),
        ("true", ExprKind::Bool(true)),
        ("false", ExprKind::Bool(false)),
    ];
    for (text, kind) in numbers {
        assert_eq!(expr(text).kind, kind, "literal `{text}`");
    }
}

#[test]
fn invalid_expressions_are_rejected() {
    for text in [
        "a^b^c",
        "a < b < c",
        "2*-3",
        "a - -b",
        "x^-2",
        "f(a = 1, 2)",
        "2 * * 3",
        "a + * b",
        "x[]",
        "1e",
        "(1 + 2",
        "if a then 1",
        "a b",
        "f(x)[1]",
        "x.",
        "sum(x[i], y for i in 1:3)",
    ] {
        assert!(
            parse_expression(text, 0).is_err(),
            "`{text}` is not a valid expression"
        );
    }
}

#[test]
fn array_forms_in_the_forms_file() {
    let def = parse_form("expressions_arrays.mo");
    let class = top(&def, "Arrays");
    let b = |name: &str| binding(comp(class, name).decl).clone();

    let odd = b("odd");
    let (_, step, stop) = range(&odd);
    assert_int(step.expect("a step"), "2");
    assert_ref(stop, "n");
    let down = b("down");
    let (start, step, stop) = range(&down);
    assert_real(start, "1.0");
    assert_real(unary(step.expect("a negative step")).1, "0.25");
    assert_real(stop, "0.0");
    match &b("T").kind {
        ExprKind::ArrayComprehension { indices, .. } => {
            assert_eq!(index_names(indices), ["i", "j"])
        }
        other => panic!("a comprehension, got {other:?}"),
    }
    let rows = |name: &str| match &b(name).kind {
        ExprKind::Matrix(rows) => rows.iter().map(Vec::len).collect::<Vec<_>>(),
        other => panic!("`{name}` is a matrix, got {other:?}"),
    };
    assert_eq!(rows("M"), [2, 2]);
    assert_eq!(rows("Mh"), [2]);
    assert_eq!(rows("Mv"), [1, 2]);
    assert_eq!(rows("row"), [3]);
    assert_eq!(rows("col"), [1, 1, 1]);
    match &b("nested").kind {
        ExprKind::Array(items) => {
            assert!(
                items
                    .iter()
                    .all(|i| matches!(&i.kind, ExprKind::Array(inner) if inner.len() == 3))
            )
        }
        other => panic!("an array of arrays, got {other:?}"),
    }
    let total2 = b("total2");
    assert_eq!(
        index_names(call(&total2).1.comprehension.as_ref().unwrap()),
        ["i", "j"]
    );
    assert_eq!(callee(&b("fact5")), "product");
    assert_eq!(sub_expr(&subscripts_of(&b("last"))[0]).kind, ExprKind::End);
    let evens = b("evens");
    let (start, step, stop) = range(sub_expr(&subscripts_of(&evens)[0]));
    assert_int(start, "2");
    assert_int(step.expect("step"), "2");
    assert_eq!(stop.kind, ExprKind::End);
    let first_row = b("firstRow");
    let subs = subscripts_of(&first_row);
    assert!(matches!(subs, [Subscript::Expr(_), Subscript::All(_)]));
    // T[end - 1:end, {1, 4}]
    let corner = b("corner");
    let subs = subscripts_of(&corner);
    let (start, _, stop) = range(sub_expr(&subs[0]));
    assert_eq!(binary(start).1.kind, ExprKind::End);
    assert_eq!(stop.kind, ExprKind::End);
    assert!(matches!(&sub_expr(&subs[1]).kind, ExprKind::Array(items) if items.len() == 2));
    // (M*M)[1, 2] and (linspace(0, 1, 5))[2]
    match &b("m12").kind {
        ExprKind::Index { base, subscripts } => {
            assert_eq!(binary_op(base), BinaryOp::Mul);
            assert_eq!(subscripts.len(), 2);
        }
        other => panic!("a subscripted parenthesised expression, got {other:?}"),
    }
    assert!(
        matches!(&b("second").kind, ExprKind::Index { base, .. } if callee(base) == "linspace")
    );
    // segs[2].p[end]
    let p_last = b("pLast");
    let c = as_ref(&p_last);
    assert_eq!(cref_path(c), "segs.p");
    assert_int(sub_expr(&c.parts[0].subscripts[0]), "2");
    assert_eq!(sub_expr(&c.parts[1].subscripts[0]).kind, ExprKind::End);
}

#[test]
fn call_forms_in_the_forms_file() {
    let def = parse_form("expressions_calls.mo");
    let class = class_at(&def, &["Calls", "Use"]);
    let rhs: Vec<Expr> = equations(class)
        .iter()
        .map(|e| match &e.kind {
            EquationKind::Simple { rhs, .. } => rhs.clone(),
            other => panic!("only simple equations here, got {other:?}"),
        })
        .collect();
    assert_eq!(rhs.len(), 11);
    // y = valveCurve(x, 2, 0.5); z = valveCurve(x, b = 0.5, a = 2)
    assert_eq!(call(&rhs[1]).1.positional.len(), 3);
    let (_, args) = call(&rhs[2]);
    assert_eq!(args.positional.len(), 1);
    assert_eq!(named_names(args), ["b", "a"]);
    // w = .Calls.valveCurve(x = x)
    assert_eq!(callee(&rhs[3]), ".Calls.valveCurve");
    assert_eq!(named_names(call(&rhs[3]).1), ["x"]);
    // energy = der(x*x)/2
    let (op, lhs, _) = binary(&rhs[4]);
    assert_eq!(op, BinaryOp::Div);
    let (target, args) = call(lhs);
    assert_eq!(*target, CallTarget::Der);
    assert_eq!(binary_op(positional_expr(args, 0)), BinaryOp::Mul);
    // Partial applications.
    let (_, args) = call(&rhs[5]);
    assert!(
        matches!(&args.positional[2], FunctionArg::Partial { function, args, .. }
        if function.dotted() == "valveCurve" && args.len() == 2)
    );
    let (_, args) = call(&rhs[6]);
    assert_eq!((args.positional.len(), named_names(args)), (2, vec!["f"]));
    let (_, args) = call(&rhs[7]);
    assert!(args.positional.is_empty());
    assert_eq!(named_names(args), ["x1", "x2", "f", "n"]);
    assert!(matches!(&args.named[2].value, FunctionArg::Partial { args, .. } if args.is_empty()));
    // pure(readSensor(time)), initial(), sample(0, 0.1) or terminal()
    let (target, args) = call(&rhs[8]);
    assert_eq!(*target, CallTarget::Pure);
    assert_eq!(callee(positional_expr(args, 0)), "readSensor");
    assert_eq!(*call(&rhs[9]).0, CallTarget::Initial);
    let (op, lhs, rhs_call) = binary(&rhs[10]);
    assert_eq!(
        (op, callee(lhs), callee(rhs_call)),
        (BinaryOp::Or, "sample".into(), "terminal".into())
    );
    assert!(call(rhs_call).1.positional.is_empty());
}

#[test]
fn number_literals_in_the_forms_file() {
    let def = parse_form("numbers.mo");
    let class = top(&def, "Numbers");
    for (name, text) in [("zero", "0"), ("one", "1"), ("answer", "42")] {
        assert_int(binding(comp(class, name).decl), text);
    }
    for (name, text) in [
        ("r1", "1.5"),
        ("r2", "2."),
        ("r3", ".5"),
        ("r4", "1e5"),
        ("r5", "1.5E-3"),
        ("r6", "3e+2"),
        ("r7", "2.e3"),
        ("r8", ".5e-2"),
        ("r9", "1E5"),
    ] {
        assert_real(binding(comp(class, name).decl), text);
    }
    match &binding(comp(class, "v").decl).kind {
        ExprKind::Array(items) => {
            assert_real(&items[0], "1.");
            assert_real(&items[1], ".25");
            assert_real(&items[2], "1e-3");
        }
        other => panic!("an array, got {other:?}"),
    }
    let args = decl_args(comp(class, "x").decl);
    assert_real(
        mod_binding_expr(&arg(args, "start").modification, "start"),
        "1.0e-3",
    );
    assert_real(
        mod_binding_expr(&arg(args, "nominal").modification, "nominal"),
        "1E-4",
    );
}

// ---------------------------------------------------------------------------------------
// Annotations, external functions, strings, identifiers, comments
// ---------------------------------------------------------------------------------------

#[test]
fn annotations_on_classes_components_equations_and_statements() {
    let def = parse_form("annotations.mo");
    let pkg = top(&def, "Annotated");
    let rig = nested(pkg, "Rig");

    let ann = annotation_of(rig);
    assert_eq!(
        arg_names(ann),
        ["Documentation", "experiment", "Icon", "__hydrosim"]
    );
    // Documentation(info = "...", revisions = "...")
    let doc = mod_args(&arg(ann, "Documentation").modification, "Documentation");
    assert_eq!(arg_names(doc), ["info", "revisions"]);
    let info = mod_binding_expr(&arg(doc, "info").modification, "info");
    let ExprKind::String(info) = &info.kind else {
        panic!("info is a string")
    };
    assert!(
        info.raw
            .contains("<a href=\\\"https://modelica.org/documents\\\">"),
        "escapes kept: {}",
        info.raw
    );
    assert!(info.raw.contains("//modelica.org") && info.raw.contains("/* not a comment */"));
    // experiment(StartTime = 0, StopTime = 1, Interval = 1e-3, Tolerance = 1e-6)
    let exp = mod_args(&arg(ann, "experiment").modification, "experiment");
    assert_eq!(
        arg_names(exp),
        ["StartTime", "StopTime", "Interval", "Tolerance"]
    );
    assert_int(
        mod_binding_expr(&arg(exp, "StopTime").modification, "StopTime"),
        "1",
    );
    assert_real(
        mod_binding_expr(&arg(exp, "Interval").modification, "Interval"),
        "1e-3",
    );
    // Icon(coordinateSystem(...), graphics = {Line(points = {{0, 0}, {10, 10}}), Rectangle(...), Text(...)})
    let icon = mod_args(&arg(ann, "Icon").modification, "Icon");
    assert_eq!(arg_names(icon), ["coordinateSystem", "graphics"]);
    let coordinate_system = mod_args(
        &arg(icon, "coordinateSystem").modification,
        "coordinateSystem",
    );
    assert_eq!(
        arg_names(coordinate_system),
        ["preserveAspectRatio", "extent"]
    );
    let graphics = mod_binding_expr(&arg(icon, "graphics").modification, "graphics");
    let ExprKind::Array(items) = &graphics.kind else {
        panic!("graphics is an array")
    };
    let callees: Vec<String> = items.iter().map(callee).collect();
    assert_eq!(callees, ["Line", "Rectangle", "Text"]);
    let (_, line_args) = call(&items[0]);
    assert_eq!(named_names(line_args), ["points"]);
    match &line_args.named[0].value {
        FunctionArg::Expr(Expr {
            kind: ExprKind::Array(points),
            ..
        }) => {
            assert_eq!(points.len(), 2);
            assert!(
                points
                    .iter()
                    .all(|p| matches!(&p.kind, ExprKind::Array(xy) if xy.len() == 2))
            );
        }
        other => panic!("points is an array of pairs, got {other:?}"),
    }
    // __hydrosim(solver(method = "dassl", maxStep = 1e-4), note = "built " + "from two strings")
    let vendor = mod_args(&arg(ann, "__hydrosim").modification, "__hydrosim");
    assert_eq!(
        arg_names(mod_args(&arg(vendor, "solver").modification, "solver")),
        ["method", "maxStep"]
    );
    assert_eq!(
        binary_op(mod_binding_expr(&arg(vendor, "note").modification, "note")),
        BinaryOp::Add
    );

    // On an extends clause, components, a connect equation, an equation and a statement.
    assert!(extends_clauses(rig)[0].annotation.is_some());
    assert!(comp(rig, "p_S").decl.description.annotation.is_some());
    assert_eq!(
        strings(&comp(rig, "p_S").decl.description.strings),
        ["Supply pressure"]
    );
    let k = comp(rig, "k").decl;
    assert!(k.description.strings.is_empty() && k.description.annotation.is_some());
    let placement = &comp(rig, "b")
        .decl
        .description
        .annotation
        .as_ref()
        .expect("Placement")
        .arguments;
    let placement = mod_args(&arg(placement, "Placement").modification, "Placement");
    assert_eq!(
        arg_names(placement),
        ["transformation", "iconTransformation"]
    );
    let eqs = equations(rig);
    assert!(matches!(eqs[0].kind, EquationKind::Connect { .. }));
    assert_eq!(
        arg_names(
            &eqs[0]
                .description
                .annotation
                .as_ref()
                .expect("Line")
                .arguments
        ),
        ["Line"]
    );
    assert!(eqs[1].description.annotation.is_some());
    let stmts = statements(rig);
    let StatementKind::When { branches } = &stmts[0].kind else {
        panic!("a when statement")
    };
    assert!(branches[0].1[0].description.annotation.is_some());

    // annotation(derivative(noDerivative = k) = flowLaw_der, inverse(dp = ...), ...)
    let ann = annotation_of(nested(pkg, "flowLaw"));
    assert_eq!(
        arg_names(ann),
        ["derivative", "inverse", "Inline", "smoothOrder"]
    );
    let derivative = arg(ann, "derivative");
    assert_eq!(
        arg_names(mod_args(&derivative.modification, "derivative")),
        ["noDerivative"]
    );
    assert_ref(
        mod_binding_expr(&derivative.modification, "derivative"),
        "flowLaw_der",
    );
    let inverse = mod_args(&arg(ann, "inverse").modification, "inverse");
    assert_eq!(
        callee(mod_binding_expr(&arg(inverse, "dp").modification, "dp")),
        "flowLaw_inv"
    );
    // The connector's annotation is the annotation of its composition.
    assert_eq!(arg_names(annotation_of(nested(pkg, "Port"))), ["Icon"]);
}

#[test]
fn external_function_clauses() {
    let def = parse_form("external_functions.mo");
    let pkg = top(&def, "ExternalFunctions");
    let ext = |name: &str| {
        composition(nested(pkg, name))
            .external
            .clone()
            .unwrap_or_else(|| panic!("`{name}` has an external clause"))
    };

    let e = ext("bulkModulus");
    assert_eq!(e.language.as_ref().map(|l| l.raw.as_str()), Some("C"));
    let c = e.call.as_ref().expect("an external call");
    assert_eq!(c.output.as_ref().map(cref_path).as_deref(), Some("E"));
    assert_eq!(c.function.name, "hs_bulk_modulus");
    assert_eq!(c.args.len(), 2);
    let ann = &e
        .annotation
        .as_ref()
        .expect("annotation of the external clause")
        .arguments;
    assert_eq!(arg_names(ann), ["Library", "Include"]);
    assert_string(
        mod_binding_expr(&arg(ann, "Include").modification, "Include"),
        "#include \\\"hs_fluids.h\\\"",
    );
    assert!(composition(nested(pkg, "bulkModulus")).annotation.is_none());

    let e = ext("fillTable");
    let c = e.call.as_ref().expect("an external call");
    assert!(c.output.is_none());
    assert_eq!(
        (c.function.name.as_str(), c.args.len()),
        ("hs_fill_table", 3)
    );
    assert_eq!(callee(&c.args[1]), "size");

    let solve = nested(pkg, "solve");
    let e = ext("solve");
    assert_eq!(
        e.language.as_ref().map(|l| l.raw.as_str()),
        Some("FORTRAN 77")
    );
    assert_eq!(e.call.as_ref().expect("call").args.len(), 8);
    assert!(e.annotation.is_some());
    assert!(
        matches!(composition(solve).sections.as_slice(), [Section::Protected(els)] if els.len() == 3)
    );

    let e = ext("hs_viscosity");
    assert!(e.language.is_none() && e.call.is_none() && e.annotation.is_none());

    let e = ext("hs_density");
    assert_eq!(e.language.as_ref().map(|l| l.raw.as_str()), Some("C"));
    assert!(e.call.is_none() && e.annotation.is_none());
    assert_eq!(
        arg_names(annotation_of(nested(pkg, "hs_density"))),
        ["Documentation"]
    );
}

#[test]
fn unicode_descriptions_escapes_and_string_comments() {
    let def = parse_form("descriptions_unicode.mo");
    let class = top(&def, "Manifold");
    let ClassBody::Long { description, .. } = &class.body else {
        panic!("a long class")
    };
    assert_eq!(
        strings(description),
        ["Verteilerblock — Druck in bar, Δp ≥ 0"]
    );
    let desc = |name: &str| {
        comp(class, name)
            .decl
            .description
            .strings
            .iter()
            .map(|s| s.raw.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(desc("dp_max"), ["Maximaler Druckabfall Δp_max ≥ 0 (5 bar)"]);
    assert_eq!(desc("q"), ["流量 (m³/s)"]);
    assert_eq!(desc("p"), ["Druck in bar — Δp ≥ 0"]);
    let dialog = &comp(class, "p")
        .decl
        .description
        .annotation
        .as_ref()
        .expect("Dialog")
        .arguments;
    let dialog = mod_args(&arg(dialog, "Dialog").modification, "Dialog");
    assert_string(
        mod_binding_expr(&arg(dialog, "group").modification, "group"),
        "Zustände — état",
    );
    // Escapes are kept as written.
    assert_eq!(
        desc("x"),
        [r#"Line one\nline two, a tab:\there, a quote: \" and a backslash: \\"#]
    );
    assert_eq!(desc("w"), [r"Escapes \' \? \a \b \f \r \v"]);
    assert_eq!(desc("y"), ["Written as", " three strings", " joined by +"]);
    assert_eq!(desc("z"), ["A string\nthat spans two lines"]);
    // On equations and statements.
    let eqs = equations(class);
    assert_eq!(
        strings(&eqs[0].description.strings),
        ["Konstanter Zufluss — 6 l/min"]
    );
    assert_eq!(strings(&eqs[1].description.strings), ["dp/dt = E/V·q"]);
    assert!(eqs[2].description.strings.is_empty());
    let stmts = statements(class);
    let StatementKind::When { branches } = &stmts[0].kind else {
        panic!("a when statement")
    };
    assert_eq!(
        strings(&branches[0].1[0].description.strings),
        ["Zähler erhöhen — count up"]
    );
    let doc = mod_args(
        &arg(annotation_of(class), "Documentation").modification,
        "Documentation",
    );
    let info = mod_binding_expr(&arg(doc, "info").modification, "info");
    assert!(
        matches!(&info.kind, ExprKind::String(s) if s.raw.contains("油压系统") && s.raw.contains("∑q = 0 ✓"))
    );
}

#[test]
fn quoted_identifiers_keep_their_quotes() {
    let def = parse_form("q_identifiers.mo");
    let pkg = top(&def, "'Hydraulic Tests'");
    let valve = nested(pkg, "'Valve Model'");
    let ClassBody::Long { end_name, .. } = &valve.body else {
        panic!("a long class")
    };
    assert_eq!(end_name.name, "'Valve Model'");
    assert_eq!(
        component_names(valve),
        [
            "'flow coefficient'",
            "'my var'",
            "'x.y'",
            r"'a\'b'",
            "'p[bar]'",
            r#"'q"l/min"'"#,
            "'end'",
            "x",
            "'x'",
        ]
    );
    let eqs = equations(valve);
    let EquationKind::Simple { lhs, rhs } = &eqs[0].kind else {
        panic!("a simple equation")
    };
    assert_ref(lhs, "'my var'");
    assert_ref(binary(rhs).1, "'flow coefficient'");
    let EquationKind::Simple { lhs, .. } = &eqs[1].kind else {
        panic!("a simple equation")
    };
    let c = as_ref(lhs);
    assert_eq!(c.parts.len(), 1, "'x.y' is one identifier");
    assert_eq!(c.parts[0].ident.name, "'x.y'");

    let rig = nested(pkg, "Rig");
    let v = comp(rig, "v");
    assert_eq!(v.clause.type_name.parts[0].name, "'Valve Model'");
    let m = as_modify(&decl_args(v.decl)[0]);
    assert_eq!(m.name.parts.len(), 1);
    assert_eq!(m.name.parts[0].name, "'flow coefficient'");
    let r = binding(comp(rig, "r").decl);
    let names: Vec<&str> = as_ref(r)
        .parts
        .iter()
        .map(|p| p.ident.name.as_str())
        .collect();
    assert_eq!(names, ["v", "'my var'"]);
}

#[test]
fn comments_between_tokens() {
    let def = parse_form("comments.mo");
    assert_eq!(def.classes.len(), 1);
    let class = top(&def, "Comments");
    let ClassBody::Long {
        description,
        end_name,
        ..
    } = &class.body
    else {
        panic!("a long class")
    };
    assert_eq!(strings(description), ["comment test"]);
    assert_eq!(end_name.name, "Comments");
    assert_eq!(
        component_names(class),
        ["k", "x", "y", "z", "'/*not a comment*/'"]
    );

    let k = comp(class, "k");
    assert_eq!(k.clause.prefix.variability, Some(Variability::Parameter));
    assert_eq!(arg_names(decl_args(k.decl)), ["start"]);
    assert_int(binding(k.decl), "2");
    assert_eq!(strings(&k.decl.description.strings), ["gain"]);
    assert_int(sub_expr(&comp(class, "x").decl.subscripts[0]), "3");
    assert_eq!(
        strings(&comp(class, "y").decl.description.strings),
        ["a string with // not a comment and /* not one either */"]
    );

    let rhs: Vec<Expr> = equations(class)
        .iter()
        .map(|e| match &e.kind {
            EquationKind::Simple { rhs, .. } => rhs.clone(),
            other => panic!("simple equations only, got {other:?}"),
        })
        .collect();
    assert_eq!(rhs.len(), 6);
    // { 1, /* two */ 2, 3 } * {1, 0, 0}
    let (op, lhs, _) = binary(&rhs[0]);
    assert!(op == BinaryOp::Mul && matches!(&lhs.kind, ExprKind::Array(a) if a.len() == 3));
    // k/**/*x[1]
    let (op, lhs, _) = binary(&rhs[1]);
    assert_eq!(op, BinaryOp::Mul);
    assert_ref(lhs, "k");
    // k //2 ... \n * 3
    let (op, lhs, rhs3) = binary(&rhs[2]);
    assert_eq!(op, BinaryOp::Mul);
    assert_ref(lhs, "k");
    assert_int(rhs3, "3");
    // - /* operand */ x[1]
    assert_eq!(unary(&rhs[3]).0, UnaryOp::Minus);
    assert_eq!(
        index_names(call(&rhs[4]).1.comprehension.as_ref().unwrap()),
        ["i"]
    );
}

#[test]
fn crlf_line_endings() {
    let path = syntax_dir("forms").join("crlf.mo");
    let bytes = fs::read(&path).expect("crlf.mo");
    let lf = bytes.iter().filter(|&&b| b == b'\n').count();
    let crlf = bytes.windows(2).filter(|w| *w == b"\r\n").count();
    assert!(
        lf > 10 && lf == crlf,
        "every line of crlf.mo ends with CR LF"
    );
    assert!(
        !bytes.starts_with(&[0xEF, 0xBB, 0xBF]),
        "no byte order mark"
    );

    let def = parse_form("crlf.mo");
    let class = top(&def, "CrlfModel");
    // `Real x` comes right after a line comment ended by CR LF.
    assert_eq!(component_names(class), ["k", "x", "y"]);
    assert_eq!(
        strings(&comp(class, "y").decl.description.strings),
        ["first line\r\nsecond line"]
    );
    assert_eq!(equations(class).len(), 2);
}

#[test]
fn names_that_start_like_keywords_are_identifiers() {
    let def = parse_form("keyword_prefixed_names.mo");
    let class = top(&def, "KeywordPrefixes");
    let names = component_names(class);
    for expected in [
        "endTime",
        "initialValue",
        "flowRate",
        "derivative",
        "orifice",
        "android",
        "notch",
        "iff",
        "thenValue",
        "elsewhere",
        "whenever",
        "loopGain",
        "returnLine",
        "breakPressure",
        "streamline",
        "classic",
        "modelled",
        "equationCount",
        "algorithmic",
        "external_",
        "eachValue",
        "finalValue",
        "innerRadius",
        "outerRadius",
        "typeCode",
        "importance",
        "extendsLength",
        "withinLimit",
        "trueValue",
        "falseAlarm",
        "constantFlow",
        "discreteState",
        "parameterSet",
        "connectorCount",
        "protectedFlag",
        "publicFlag",
        "pureWater",
        "impureSource",
        "partialSum",
        "recordCount",
        "blockSize",
        "functional",
        "operatorGain",
        "packageName",
        "encapsulatedFlag",
        "expandableBus",
        "enumerationSize",
        "redeclared",
        "replaceableValve",
        "constrainedbyX",
        "annotationText",
        "forceValue",
        "whileCount",
        "end_",
        "_end",
        "inputSignal",
        "outputSignal",
        "inlet",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "`{expected}` is a component; got {names:?}"
        );
    }
    assert_eq!(names.len(), 58);
    assert_eq!(
        comp(class, "inputSignal").clause.prefix.causality,
        Some(Causality::Input)
    );
    let eqs = equations(class);
    let EquationKind::Simple { lhs, rhs } = &eqs[0].kind else {
        panic!("a simple equation")
    };
    assert_ref(lhs, "inlet");
    let ExprKind::If { branches, .. } = &rhs.kind else {
        panic!("an if-expression")
    };
    let (op, lhs, rhs) = binary(&branches[0].0);
    assert_eq!(op, BinaryOp::And);
    assert_ref(lhs, "trueValue");
    assert_ref(unary(rhs).1, "falseAlarm");
}

// ---------------------------------------------------------------------------------------
// The FluidPower package
// ---------------------------------------------------------------------------------------

fn fluid_power() -> StoredDefinition {
    let path = syntax_dir("packages").join("FluidPower.mo");
    parse_text("tests/syntax/packages/FluidPower.mo", &read(&path))
}

#[test]
fn fluid_power_package_structure() {
    let def = fluid_power();
    assert_eq!(def.within, Some(None));
    let pkg = top(&def, "FluidPower");
    assert_eq!(pkg.kind, ClassKind::Package);
    let classes: Vec<&str> = nested_classes(pkg)
        .iter()
        .map(|(_, c, _)| c.name.name.as_str())
        .collect();
    assert_eq!(
        classes,
        [
            "Pressure",
            "AbsolutePressure",
            "VolumeFlowRate",
            "OilVolume",
            "BulkModulus",
            "Area",
            "Length",
            "Velocity",
            "Force",
            "Mass",
            "Port",
            "regRoot",
            "TwoPort",
            "Orifice",
            "Volume",
            "Tank",
            "Friction",
            "Cylinder",
            "Examples",
        ]
    );

    let port = nested(pkg, "Port");
    assert_eq!(port.kind, ClassKind::Connector);
    assert_eq!(comp(port, "p").clause.prefix.connection, None);
    assert_eq!(
        comp(port, "q").clause.prefix.connection,
        Some(Connection::Flow)
    );
    assert_eq!(comp(port, "q").clause.type_name.dotted(), "VolumeFlowRate");

    let reg = nested(pkg, "regRoot");
    assert!(matches!(reg.kind, ClassKind::Function { .. }));
    assert_eq!(
        comp(reg, "x").clause.prefix.causality,
        Some(Causality::Input)
    );
    assert_real(binding(comp(reg, "delta").decl), "0.01");
    assert_eq!(
        comp(reg, "y").clause.prefix.causality,
        Some(Causality::Output)
    );
    let stmts = statements(reg);
    assert_eq!(stmts.len(), 2);
    assert!(
        matches!(&stmts[1].kind, StatementKind::If { branches, otherwise: Some(_) } if branches.len() == 1)
    );

    let two_port = nested(pkg, "TwoPort");
    assert!(two_port.partial);
    assert_eq!(equations(two_port).len(), 3);
    let orifice = nested(pkg, "Orifice");
    assert_eq!(extends_clauses(orifice)[0].base.dotted(), "TwoPort");
    let EquationKind::Simple { rhs, .. } = &equations(orifice)[0].kind else {
        panic!("simple")
    };
    assert_eq!(callee(binary(rhs).2), "regRoot");

    let volume = nested(pkg, "Volume");
    let eqs = equations(volume);
    assert!(matches!(eqs[0].kind, EquationKind::For { .. }));
    let EquationKind::Simple { lhs, rhs } = &eqs[1].kind else {
        panic!("simple")
    };
    assert_eq!(*call(lhs).0, CallTarget::Der);
    let (op, _, sum) = binary(rhs);
    assert_eq!((op, callee(sum)), (BinaryOp::Mul, "sum".to_string()));

    let cylinder = nested(pkg, "Cylinder");
    assert_eq!(
        comp(cylinder, "friction").clause.type_name.dotted(),
        "Friction"
    );
    assert!(comp(cylinder, "A_1").prefixes.is_final);
    assert_eq!(nested(pkg, "Friction").kind, ClassKind::Record);

    let example = class_at(&def, &["FluidPower", "Examples", "HoldLoad"]);
    let connects = equations(example)
        .iter()
        .filter(|e| matches!(e.kind, EquationKind::Connect { .. }))
        .count();
    assert_eq!(connects, 6);
    let ann = annotation_of(example);
    let exp = mod_args(&arg(ann, "experiment").modification, "experiment");
    assert_int(
        mod_binding_expr(&arg(exp, "StopTime").modification, "StopTime"),
        "1",
    );
    assert!(
        ann.iter()
            .any(|a| matches!(a, Argument::Modify(m) if m.name.dotted() == "Documentation"))
    );
}

#[test]
fn fluid_power_ast_snapshot() {
    insta::assert_debug_snapshot!("fluid_power_ast", fluid_power());
}

// ---------------------------------------------------------------------------------------
// (b) Every broken file is rejected
// ---------------------------------------------------------------------------------------

#[test]
fn every_error_file_fails_to_parse() {
    let files = mo_files("errors");
    assert!(
        files.len() >= 14,
        "at least 14 broken inputs, found {}",
        files.len()
    );
    let mut accepted = Vec::new();
    for path in &files {
        let text = read(path);
        let first = text.lines().next().unwrap_or("");
        assert!(
            first.starts_with("// expect: "),
            "{}: first line must be `// expect: ...`",
            file_name(path)
        );
        if parse(&text, 0).is_ok() {
            accepted.push(file_name(path));
        }
    }
    assert!(
        accepted.is_empty(),
        "broken files that parsed without an error: {accepted:?}"
    );
}

fn expects_token(errors: &[SyntaxError], token: &str) -> bool {
    errors.iter().any(|e| matches!(&e.kind,
        SyntaxErrorKind::Unexpected { expected, .. } if expected.iter().any(|x| matches!(x, Expected::Token(t) if *t == token))))
}

fn first_kind(errors: &[SyntaxError]) -> SyntaxErrorKind {
    errors[0].kind.clone()
}

/// Parses a broken file; `None` when the report passes `ok`, else what went wrong.
fn check_error(name: &str, ok: impl Fn(&str, &[SyntaxError]) -> bool) -> Option<String> {
    let text = read(&syntax_dir("errors").join(name));
    match parse(&text, 0) {
        Ok(_) => Some(format!("{name}: parsed without an error")),
        Err(errors) if ok(&text, &errors) => None,
        Err(errors) => Some(format!(
            "{name}: unexpected report:\n{}",
            render_errors(name, &text, &errors)
        )),
    }
}

fn error_line(text: &str, e: &SyntaxError) -> usize {
    line_col(text, e.span.start as usize).0
}

/// The error kinds the parser promises for the mistakes with a kind of their own, the caret
/// of a missing `;`, and recovery (two errors in one file).
#[test]
fn error_files_report_the_right_mistake() {
    use SyntaxErrorKind as K;
    let problems: Vec<String> = [
        check_error("missing_semicolon.mo", |text, errors| {
            let line2 = text.lines().nth(1).unwrap();
            expects_token(errors, ";") && line_col(text, errors[0].span.start as usize) == (2, line2.len() + 1)
        }),
        check_error("end_name_mismatch.mo", |_, errors| {
            matches!(first_kind(errors), K::EndNameMismatch { class, end, .. } if class == "A" && end == "B")
        }),
        check_error("power_chain.mo", |_, errors| first_kind(errors) == K::PowerChain),
        check_error("relation_chain.mo", |_, errors| first_kind(errors) == K::RelationChain),
        check_error("unterminated_string.mo", |text, errors| {
            first_kind(errors) == K::UnterminatedString && error_line(text, &errors[0]) == 3
        }),
        check_error("unterminated_comment.mo", |text, errors| {
            first_kind(errors) == K::UnterminatedComment && error_line(text, &errors[0]) == 3
        }),
        check_error("keyword_as_name.mo", |_, errors| {
            matches!(first_kind(errors), K::KeywordAsName { keyword } if keyword == "equation")
        }),
        check_error("unary_after_mul.mo", |_, errors| {
            matches!(first_kind(errors), K::SignAfterOperator { operator, sign } if operator == "*" && sign == "-")
        }),
        check_error("named_before_positional.mo", |_, errors| first_kind(errors) == K::PositionalAfterNamed),
        check_error("missing_end.mo", |_, errors| {
            errors.iter().any(|e| matches!(&e.kind, K::Unexpected { found, .. } if format!("{found:?}") == "EndOfFile"))
        }),
        check_error("missing_then.mo", |_, errors| expects_token(errors, "then")),
        check_error("missing_loop.mo", |_, errors| expects_token(errors, "loop")),
        check_error("unbalanced_paren.mo", |_, errors| expects_token(errors, ")")),
        check_error("two_errors.mo", |text, errors| {
            errors.len() >= 2
                && errors.iter().any(|e| error_line(text, e) <= 4)
                && errors.iter().any(|e| error_line(text, e) >= 5)
        }),
    ]
    .into_iter()
    .flatten()
    .collect();
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
