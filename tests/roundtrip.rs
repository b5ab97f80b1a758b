//! Round trips through the printer: `parse(print(tree)) == tree`.
//!
//! Reads generated trees (random expressions and small classes, valid per the grammar), the
//! sample files under `tests/syntax/` (not `errors/`) and random small edits of them.
//! Checks that the printed text parses back to an equal tree and that printing what was
//! parsed again gives the same text. Runs are deterministic: fixed seeds, fixed case counts.

use std::fmt::Debug;
use std::path::{Path, PathBuf};

use hydrosim::syntax::ast::*;
use hydrosim::syntax::{parse, parse_expression, printer};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestRunner};

/// Runs `test` on `cases` values of `strategy` with a fixed seed; panics with the reason.
fn check<S: Strategy>(cases: u32, strategy: S, test: impl Fn(S::Value) -> Result<(), String>)
where
    S::Value: Debug,
{
    let config = Config {
        cases,
        rng_seed: RngSeed::Fixed(0x6879_6472_6f73_696d),
        failure_persistence: None,
        max_shrink_iters: 2048,
        ..Config::default()
    };
    let result = TestRunner::new(config).run(&strategy, |v| test(v).map_err(TestCaseError::fail));
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// Prints `def`, parses the text, and checks the tree and a second printing are the same.
/// Returns the printed text.
fn roundtrip(def: &StoredDefinition) -> Result<String, String> {
    let text = printer::print(def);
    let back = parse(&text, 0)
        .map_err(|errors| format!("printed text does not parse:\n{text}\nerrors: {errors:#?}"))?;
    if &back != def {
        let again = printer::print(&back);
        return Err(format!(
            "printed text parses to a different tree:\n{text}\nwhich prints as:\n{again}\n\
             parsed: {back:#?}"
        ));
    }
    let again = printer::print(&back);
    if again != text {
        return Err(format!(
            "printing is not idempotent:\n{text}\nthen:\n{again}"
        ));
    }
    Ok(text)
}

#[test]
fn generated_expressions_roundtrip() {
    check(3000, generate::expr(4), |e| {
        let text = printer::print_expr(&e);
        let back = parse_expression(&text, 0)
            .map_err(|errors| format!("`{text}` does not parse: {errors:#?}"))?;
        if back != e {
            let again = printer::print_expr(&back);
            return Err(format!("`{text}` parses to `{again}`: {back:#?}"));
        }
        Ok(())
    });
}

#[test]
fn generated_files_roundtrip() {
    check(600, generate::stored_definition(), |def| {
        roundtrip(&def).map(drop)
    });
}

/// The `.mo` files under `tests/syntax/`, except the ones under `tests/syntax/errors/`.
fn sample_files() -> Vec<(PathBuf, String)> {
    fn walk(dir: &Path, skip: &Path, out: &mut Vec<PathBuf>) {
        let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        for entry in entries {
            let path = entry.expect("directory entry").path();
            if path.is_dir() && path != skip {
                walk(&path, skip, out);
            } else if path.extension().is_some_and(|x| x == "mo") {
                out.push(path);
            }
        }
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/syntax");
    let mut paths = Vec::new();
    walk(&root, &root.join("errors"), &mut paths);
    paths.sort();
    assert!(!paths.is_empty(), "no .mo files under {}", root.display());
    let read = |p: PathBuf| {
        let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        (p, text)
    };
    paths.into_iter().map(read).collect()
}

#[test]
fn sample_files_roundtrip() {
    let mut failures = Vec::new();
    for (path, text) in sample_files() {
        let outcome = match parse(&text, 0) {
            Ok(def) => roundtrip(&def).map(drop),
            Err(errors) => Err(format!("does not parse: {errors:#?}")),
        };
        if let Err(why) = outcome {
            failures.push(format!("{}: {why}", path.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// Splits source text into token-sized slices: names and numbers, strings, quoted names,
/// comments, two-character operators, single characters, and runs of white space.
fn tokens(text: &str) -> Vec<&str> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let len = token_len(&text[i..]);
        out.push(&text[i..i + len]);
        i += len;
    }
    out
}

fn token_len(rest: &str) -> usize {
    let b = rest.as_bytes();
    let run = |f: fn(u8) -> bool| b.iter().position(|&c| !f(c)).unwrap_or(b.len());
    let until = |from: usize, end: &str| {
        rest[from..]
            .find(end)
            .map_or(b.len(), |k| from + k + end.len())
    };
    match b[0] {
        c if c.is_ascii_whitespace() => run(|c| c.is_ascii_whitespace()),
        c if c.is_ascii_alphanumeric() || c == b'_' => {
            run(|c| c.is_ascii_alphanumeric() || c == b'_')
        }
        b'"' | b'\'' => quoted_len(b),
        _ if rest.starts_with("//") => until(0, "\n"),
        _ if rest.starts_with("/*") => until(2, "*/"),
        _ if [":=", "==", "<=", ">=", "<>", ".*", "./", ".^", ".+", ".-"]
            .iter()
            .any(|op| rest.starts_with(op)) =>
        {
            2
        }
        _ => rest.chars().next().map_or(1, char::len_utf8),
    }
}

/// Length of a string or quoted name starting at `b[0]`, escapes skipped.
fn quoted_len(b: &[u8]) -> usize {
    let mut i = 1;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            c if c == b[0] => return i + 1,
            _ => i += 1,
        }
    }
    b.len()
}

/// One small edit on the non-blank tokens: delete one, duplicate one, swap two, copy one over
/// another, or insert a copy of one before another.
#[derive(Clone, Debug)]
struct Edit {
    op: u8,
    at: Index,
    other: Index,
}

fn mutate(tokens: &[&str], edits: &[Edit]) -> String {
    let mut tokens: Vec<&str> = tokens.to_vec();
    for edit in edits {
        let solid: Vec<usize> = (0..tokens.len())
            .filter(|&i| !tokens[i].trim().is_empty())
            .collect();
        if solid.is_empty() {
            break;
        }
        let (a, b) = (
            solid[edit.at.index(solid.len())],
            solid[edit.other.index(solid.len())],
        );
        match edit.op % 5 {
            0 => {
                tokens.remove(a);
            }
            1 => tokens.insert(a, tokens[a]),
            2 => tokens.swap(a, b),
            3 => tokens[a] = tokens[b],
            _ => tokens.insert(a, tokens[b]),
        }
    }
    tokens.concat()
}

#[test]
fn mutated_sample_files_roundtrip() {
    let files = sample_files();
    let tokenized: Vec<Vec<&str>> = files.iter().map(|(_, text)| tokens(text)).collect();
    for (t, (path, text)) in tokenized.iter().zip(&files) {
        assert_eq!(
            t.concat(),
            *text,
            "tokens of {} do not cover it",
            path.display()
        );
    }
    let parsed = std::cell::Cell::new(0u32);
    let edit = (any::<u8>(), any::<Index>(), any::<Index>()).prop_map(|(op, at, other)| Edit {
        op,
        at,
        other,
    });
    let strategy = (any::<Index>(), vec(edit, 1..=2));
    check(500, strategy, |(file, edits)| {
        let file = file.index(files.len());
        let mutant = mutate(&tokenized[file], &edits);
        let Ok(def) = parse(&mutant, 0) else {
            return Ok(());
        };
        parsed.set(parsed.get() + 1);
        let origin = files[file].0.display();
        roundtrip(&def)
            .map(drop)
            .map_err(|why| format!("mutant of {origin}:\n{mutant}\n{why}"))
    });
    assert!(
        parsed.get() > 0,
        "no mutant parsed: the property was never checked"
    );
}

#[test]
fn tokens_split_as_expected() {
    let got = tokens("x := 1.5e3 .* a/*c*/\"s\\\"t\" 'q r'; // end\n");
    #[rustfmt::skip]
    let want = [
        "x", " ", ":=", " ", "1", ".", "5e3", " ", ".*", " ", "a", "/*c*/", "\"s\\\"t\"", " ",
        "'q r'", ";", " ", "// end\n",
    ];
    assert_eq!(got, want);
}

/// Strategies for trees the grammar can write, with every span the default one (equality
/// ignores spans). They keep to the grammar's shapes (a tuple has zero or two or more slots,
/// a redeclared component has one declaration, `break` arguments only in extends clauses)
/// and leave operator nesting free: the printer must parenthesize.
mod generate {
    use hydrosim::syntax::ast::*;
    use proptest::collection::vec;
    use proptest::option::weighted as sometimes;
    use proptest::prelude::*;
    use proptest::sample::select;
    use proptest::strategy::Union;
    use std::fmt::Debug;

    type S<T> = BoxedStrategy<T>;

    /// Plain names, names that begin or end like a keyword, keyword prefixes, quoted names.
    #[rustfmt::skip]
    const NAMES: &[&str] = &[
        "a", "b", "x", "y1", "_z", "T", "Real", "time", "sum", "endValue", "ifx", "initialValue",
        "notA", "ori", "andy", "in_", "loop2", "derX", "elsewhere", "connectors", "form", "types",
        "ends", "i", "e", "re", "con", "inp", "outerX", "functional", "Modelica", "'quoted id'",
        "'a+b.c'", "'it\\'s'", "'end'",
    ];
    const INTEGERS: &[&str] = &["0", "1", "2", "42", "007", "123456789012"];
    const REALS: &[&str] = &["1.5", "2.", ".5", "1e3", "1.5E-3", "0.0", "1.e+2", "6E2"];
    const STRINGS: &[&str] = &[
        "",
        "hello",
        "a \\\"quoted\\\" word",
        "tab\\t",
        "two\nlines",
        "unicode \u{fc}",
        "\\\\",
        "it's",
        "/* not a comment */ // nor this",
    ];
    const UNARY: &[UnaryOp] = &[
        UnaryOp::Minus,
        UnaryOp::Plus,
        UnaryOp::ElemMinus,
        UnaryOp::ElemPlus,
        UnaryOp::Not,
    ];
    const BINARY: &[BinaryOp] = {
        use BinaryOp::*;
        &[
            Add, Sub, ElemAdd, ElemSub, Mul, Div, ElemMul, ElemDiv, Pow, ElemPow, Lt, Le, Gt, Ge,
            Eq, Ne, And, Or,
        ]
    };

    fn sp() -> Span {
        Span::default()
    }

    fn ex(kind: ExprKind) -> Expr {
        Expr::new(kind, sp())
    }

    fn maybe(p: f64) -> S<bool> {
        prop::bool::weighted(p).boxed()
    }

    /// One of `options`, chosen by weight.
    fn one_of<T: Debug + 'static>(options: Vec<(u32, S<T>)>) -> S<T> {
        Union::new_weighted(options).boxed()
    }

    pub fn ident() -> S<Ident> {
        select(NAMES)
            .prop_map(|n| Ident {
                name: n.into(),
                span: sp(),
            })
            .boxed()
    }

    fn string_lit() -> S<StringLit> {
        select(STRINGS)
            .prop_map(|s| StringLit {
                raw: s.to_string(),
                span: sp(),
            })
            .boxed()
    }

    /// Zero to two strings, mostly none.
    fn strings() -> S<Vec<StringLit>> {
        one_of(vec![
            (3, Just(vec![]).boxed()),
            (1, vec(string_lit(), 1..=2).boxed()),
        ])
    }

    /// A dotted name; `global` allows a leading dot (a type specifier, not a plain name).
    fn name(global: bool) -> S<Name> {
        let parts = vec(ident(), 1..=3);
        (maybe(0.15), parts)
            .prop_map(move |(g, parts)| Name {
                global: g && global,
                parts,
                span: sp(),
            })
            .boxed()
    }

    fn subscript(e: S<Expr>) -> S<Subscript> {
        one_of(vec![
            (1, Just(Subscript::All(sp())).boxed()),
            (4, e.prop_map(Subscript::Expr).boxed()),
        ])
    }

    /// Mostly no subscripts, sometimes one or two.
    fn subscripts(e: S<Expr>) -> S<Vec<Subscript>> {
        one_of(vec![
            (3, Just(vec![]).boxed()),
            (1, vec(subscript(e), 1..=2).boxed()),
        ])
    }

    fn cref(subscripts: S<Vec<Subscript>>) -> S<ComponentRef> {
        let part =
            (ident(), subscripts).prop_map(|(ident, subscripts)| RefPart { ident, subscripts });
        (maybe(0.15), vec(part, 1..=3))
            .prop_map(|(global, parts)| ComponentRef {
                global,
                parts,
                span: sp(),
            })
            .boxed()
    }

    /// An expression nested up to `depth` levels.
    pub fn expr(depth: u32) -> S<Expr> {
        leaf().prop_recursive(depth, 48, 4, compound).boxed()
    }

    fn leaf() -> S<Expr> {
        one_of(vec![
            (
                2,
                select(INTEGERS)
                    .prop_map(|t| ex(ExprKind::Integer(t.into())))
                    .boxed(),
            ),
            (
                2,
                select(REALS)
                    .prop_map(|t| ex(ExprKind::Real(t.into())))
                    .boxed(),
            ),
            (
                1,
                string_lit().prop_map(|s| ex(ExprKind::String(s))).boxed(),
            ),
            (1, any::<bool>().prop_map(|b| ex(ExprKind::Bool(b))).boxed()),
            (1, Just(ex(ExprKind::End)).boxed()),
            (
                4,
                cref(Just(vec![]).boxed())
                    .prop_map(|r| ex(ExprKind::Ref(r)))
                    .boxed(),
            ),
        ])
    }

    fn compound(e: S<Expr>) -> S<Expr> {
        let reference = cref(subscripts(e.clone())).prop_map(|r| ex(ExprKind::Ref(r)));
        one_of(vec![
            (8, operators(e.clone())),
            (3, forms(e.clone())),
            (1, tuple(e.clone())),
            (3, arrays(e.clone())),
            (2, call(e)),
            (2, reference.boxed()),
        ])
    }

    /// Unary and binary operators, nested freely.
    fn operators(e: S<Expr>) -> S<Expr> {
        let unary = (select(UNARY), e.clone()).prop_map(|(op, x)| {
            ex(ExprKind::Unary {
                op,
                operand: Box::new(x),
            })
        });
        let binary = (select(BINARY), e.clone(), e).prop_map(|(op, l, r)| {
            ex(ExprKind::Binary {
                op,
                lhs: Box::new(l),
                rhs: Box::new(r),
            })
        });
        one_of(vec![(1, unary.boxed()), (3, binary.boxed())])
    }

    /// Ranges, if-expressions and `(e)[i]`.
    fn forms(e: S<Expr>) -> S<Expr> {
        let b = Box::new;
        let range = (e.clone(), sometimes(0.3, e.clone()), e.clone()).prop_map(
            move |(start, step, stop)| {
                ex(ExprKind::Range {
                    start: b(start),
                    step: step.map(b),
                    stop: b(stop),
                })
            },
        );
        let if_ = (vec((e.clone(), e.clone()), 1..=2), e.clone()).prop_map(move |(branches, o)| {
            ex(ExprKind::If {
                branches,
                otherwise: b(o),
            })
        });
        let index = (e.clone(), vec(subscript(e), 1..=2)).prop_map(move |(base, subscripts)| {
            ex(ExprKind::Index {
                base: b(base),
                subscripts,
            })
        });
        one_of(vec![
            (1, range.boxed()),
            (1, if_.boxed()),
            (1, index.boxed()),
        ])
    }

    /// `()` or `(a, , b)`: never one slot, which would be a parenthesized expression.
    fn tuple(e: S<Expr>) -> S<Expr> {
        let slots = one_of(vec![
            (1, Just(vec![]).boxed()),
            (3, vec(sometimes(0.8, e), 2..=4).boxed()),
        ]);
        slots.prop_map(|s| ex(ExprKind::Tuple(s))).boxed()
    }

    /// `{a, b}`, `{e for i in r}` and `[a, b; c]`.
    fn arrays(e: S<Expr>) -> S<Expr> {
        let array = vec(e.clone(), 0..=3).prop_map(|items| ex(ExprKind::Array(items)));
        let comprehension = (e.clone(), for_indices(e.clone())).prop_map(|(body, indices)| {
            ex(ExprKind::ArrayComprehension {
                body: Box::new(body),
                indices,
            })
        });
        let matrix = vec(vec(e, 1..=3), 1..=2).prop_map(|rows| ex(ExprKind::Matrix(rows)));
        one_of(vec![
            (2, array.boxed()),
            (1, comprehension.boxed()),
            (1, matrix.boxed()),
        ])
    }

    fn call(e: S<Expr>) -> S<Expr> {
        let target = one_of(vec![
            (
                6,
                cref(subscripts(e.clone()))
                    .prop_map(CallTarget::Ref)
                    .boxed(),
            ),
            (1, Just(CallTarget::Der).boxed()),
            (1, Just(CallTarget::Initial).boxed()),
            (1, Just(CallTarget::Pure).boxed()),
        ]);
        (target, function_args(e))
            .prop_map(|(function, args)| {
                ex(ExprKind::Call {
                    function,
                    args: Box::new(args),
                })
            })
            .boxed()
    }

    /// Positional then named arguments, or one argument and `for` indices.
    pub fn function_args(e: S<Expr>) -> S<FunctionArgs> {
        let plain = (
            vec(function_arg(e.clone()), 0..=3),
            vec(named_arg(e.clone()), 0..=2),
        )
            .prop_map(|(positional, named)| FunctionArgs {
                positional,
                named,
                comprehension: None,
            });
        let reduction = (e.clone(), for_indices(e)).prop_map(|(x, indices)| FunctionArgs {
            positional: vec![FunctionArg::Expr(x)],
            named: vec![],
            comprehension: Some(indices),
        });
        one_of(vec![(4, plain.boxed()), (1, reduction.boxed())])
    }

    fn function_arg(e: S<Expr>) -> S<FunctionArg> {
        let named = (ident(), e.clone()).prop_map(|(name, x)| NamedArg {
            name,
            value: FunctionArg::Expr(x),
        });
        let partial =
            (name(true), vec(named, 0..=2)).prop_map(|(function, args)| FunctionArg::Partial {
                function,
                args,
                span: sp(),
            });
        one_of(vec![
            (8, e.prop_map(FunctionArg::Expr).boxed()),
            (1, partial.boxed()),
        ])
    }

    fn named_arg(e: S<Expr>) -> S<NamedArg> {
        (ident(), function_arg(e))
            .prop_map(|(name, value)| NamedArg { name, value })
            .boxed()
    }

    pub fn for_indices(e: S<Expr>) -> S<Vec<ForIndex>> {
        vec(
            (ident(), sometimes(0.7, e)).prop_map(|(name, range)| ForIndex { name, range }),
            1..=2,
        )
        .boxed()
    }

    /// A description: strings and, sometimes, an annotation.
    fn description(cm: S<ClassModification>) -> S<Description> {
        (strings(), sometimes(0.15, cm))
            .prop_map(|(strings, annotation)| Description {
                strings,
                annotation,
            })
            .boxed()
    }

    /// Class modifications nested up to two levels, expressions from `e`.
    pub fn class_modification(e: S<Expr>) -> S<ClassModification> {
        let empty = Just(ClassModification {
            arguments: vec![],
            span: sp(),
        });
        let nested = move |cm: S<ClassModification>| {
            vec(argument(e.clone(), cm), 0..=3).prop_map(|arguments| ClassModification {
                arguments,
                span: sp(),
            })
        };
        empty.prop_recursive(2, 12, 3, nested).boxed()
    }

    fn argument(e: S<Expr>, cm: S<ClassModification>) -> S<Argument> {
        let modify = (
            maybe(0.2),
            maybe(0.2),
            name(false),
            sometimes(0.7, modification(e.clone(), cm.clone())),
            strings(),
        )
            .prop_map(|(each, is_final, name, modification, description)| {
                Argument::Modify(ElementModification {
                    each,
                    is_final,
                    name,
                    modification,
                    description,
                    span: sp(),
                })
            });
        one_of(vec![(5, modify.boxed()), (1, redeclaration(e, cm))])
    }

    /// `redeclare each final replaceable ...`; without `redeclare` it must be replaceable.
    fn redeclaration(e: S<Expr>, cm: S<ClassModification>) -> S<Argument> {
        let element = one_of(vec![
            (
                1,
                short_class(e.clone(), cm.clone(), true)
                    .prop_map(|c| RedeclaredElement::Class(Box::new(c)))
                    .boxed(),
            ),
            (
                2,
                component_clause(e.clone(), cm.clone(), true)
                    .prop_map(RedeclaredElement::Component)
                    .boxed(),
            ),
        ]);
        let flags = (any::<bool>(), maybe(0.2), maybe(0.2), any::<bool>());
        (flags, element, sometimes(0.3, constraining_clause(cm)))
            .prop_map(
                |((redeclare, each, is_final, replaceable), element, constraint)| {
                    let replaceable = replaceable || !redeclare;
                    let constraint = constraint.filter(|_| replaceable);
                    let r = ElementRedeclaration {
                        redeclare,
                        each,
                        is_final,
                        replaceable,
                        element,
                        constraint,
                        span: sp(),
                    };
                    Argument::Redeclare(r)
                },
            )
            .boxed()
    }

    fn constraining_clause(cm: S<ClassModification>) -> S<ConstrainingClause> {
        (name(true), sometimes(0.5, cm))
            .prop_map(|(base, modification)| ConstrainingClause {
                base,
                modification,
                span: sp(),
            })
            .boxed()
    }

    /// `(arguments) = value`, `= value` or `:= value`.
    fn modification(e: S<Expr>, cm: S<ClassModification>) -> S<Modification> {
        let value = one_of(vec![
            (9, e.prop_map(ModificationValue::Expr).boxed()),
            (1, Just(ModificationValue::Break(sp())).boxed()),
        ]);
        let with_arguments =
            (cm, sometimes(0.4, value.clone())).prop_map(|(a, value)| Modification {
                arguments: Some(a),
                binding: value.map(|value| Binding {
                    assign: false,
                    value,
                }),
            });
        let binding = (maybe(0.3), value).prop_map(|(assign, value)| Modification {
            arguments: None,
            binding: Some(Binding { assign, value }),
        });
        one_of(vec![(1, with_arguments.boxed()), (2, binding.boxed())])
    }

    fn type_prefix() -> S<TypePrefix> {
        let connection = sometimes(0.2, select(vec![Connection::Flow, Connection::Stream]));
        let variability = sometimes(
            0.3,
            select(vec![
                Variability::Discrete,
                Variability::Parameter,
                Variability::Constant,
            ]),
        );
        (connection, variability, causality())
            .prop_map(|(connection, variability, causality)| TypePrefix {
                connection,
                variability,
                causality,
            })
            .boxed()
    }

    fn causality() -> S<Option<Causality>> {
        sometimes(0.2, select(vec![Causality::Input, Causality::Output])).boxed()
    }

    /// A component clause; a `redeclared` one has one declaration, no subscripts after the
    /// type and no condition.
    fn component_clause(
        e: S<Expr>,
        cm: S<ClassModification>,
        redeclared: bool,
    ) -> S<ComponentClause> {
        let decl = component_decl(e.clone(), cm, !redeclared);
        let (type_subscripts, count) = if redeclared {
            (Just(vec![]).boxed(), 1..=1)
        } else {
            (subscripts(e), 1..=2)
        };
        let clause = (type_prefix(), name(true), type_subscripts, vec(decl, count));
        let build = |(prefix, type_name, subscripts, components)| ComponentClause {
            prefix,
            type_name,
            subscripts,
            components,
            span: sp(),
        };
        clause.prop_map(build).boxed()
    }

    /// `x[2](start = 1) = 2 if c "description"`; the condition only when `conditional`.
    fn component_decl(e: S<Expr>, cm: S<ClassModification>, conditional: bool) -> S<ComponentDecl> {
        let condition = if conditional {
            sometimes(0.15, e.clone()).boxed()
        } else {
            Just(None).boxed()
        };
        let modification = sometimes(0.5, modification(e.clone(), cm.clone()));
        let decl = (
            ident(),
            subscripts(e),
            modification,
            condition,
            description(cm),
        );
        let build = |(name, subscripts, modification, condition, description)| ComponentDecl {
            name,
            subscripts,
            modification,
            condition,
            description,
            span: sp(),
        };
        decl.prop_map(build).boxed()
    }

    fn class_kind() -> S<ClassKind> {
        use ClassKind::*;
        let function = (
            select(vec![Purity::Unspecified, Purity::Pure, Purity::Impure]),
            any::<bool>(),
        )
            .prop_map(|(purity, operator)| Function { purity, operator });
        let kinds = vec![
            Class,
            Model,
            Record,
            OperatorRecord,
            Block,
            Connector,
            ExpandableConnector,
            Type,
            Package,
            Operator,
        ];
        one_of(vec![(4, select(kinds).boxed()), (1, function.boxed())])
    }

    /// A short class, enumeration or (unless `redeclared`) derivative class definition.
    fn short_class(e: S<Expr>, cm: S<ClassModification>, redeclared: bool) -> S<ClassDef> {
        let mut bodies = vec![
            (3, short_body(e, cm.clone())),
            (1, enumeration_body(cm.clone())),
        ];
        if !redeclared {
            let der = (name(true), vec(ident(), 1..=2), description(cm));
            let der = der.prop_map(|(function, wrt, description)| ClassBody::Der {
                function,
                wrt,
                description,
            });
            bodies.push((1, der.boxed()));
        }
        let encapsulated = maybe(if redeclared { 0.0 } else { 0.1 });
        let class = (
            encapsulated,
            maybe(0.2),
            class_kind(),
            ident(),
            one_of(bodies),
        );
        let build = |(encapsulated, partial, kind, name, body)| ClassDef {
            encapsulated,
            partial,
            kind,
            name,
            body,
            span: sp(),
        };
        class.prop_map(build).boxed()
    }

    /// `= input Base[2](modification) "description"`
    fn short_body(e: S<Expr>, cm: S<ClassModification>) -> S<ClassBody> {
        let modification = sometimes(0.4, cm.clone());
        let body = (
            causality(),
            name(true),
            subscripts(e),
            modification,
            description(cm),
        );
        let build = |(causality, base, subscripts, modification, description)| ClassBody::Short {
            causality,
            base,
            subscripts,
            modification,
            description,
        };
        body.prop_map(build).boxed()
    }

    /// `= enumeration(a "description", b)` or `= enumeration(:)`
    fn enumeration_body(cm: S<ClassModification>) -> S<ClassBody> {
        let literal = (ident(), description(cm.clone()))
            .prop_map(|(name, description)| EnumLiteral { name, description });
        let literals = one_of(vec![
            (1, Just(EnumLiterals::Open).boxed()),
            (3, vec(literal, 0..=3).prop_map(EnumLiterals::List).boxed()),
        ]);
        let build = |(literals, description)| ClassBody::Enumeration {
            literals,
            description,
        };
        (literals, description(cm)).prop_map(build).boxed()
    }

    /// One weighted option for [`one_of`]: `s` mapped by `f`.
    fn arm<T, V>(weight: u32, s: T, f: impl Fn(T::Value) -> V + 'static) -> (u32, S<V>)
    where
        T: Strategy + 'static,
        V: Debug + 'static,
    {
        (weight, s.prop_map(f).boxed())
    }

    /// Branches `(condition, body)` of an `if` or `when` construct.
    fn branches<T: Debug + Clone + 'static>(e: S<Expr>, body: S<T>) -> S<Vec<(Expr, Vec<T>)>> {
        vec((e, vec(body, 0..=2)), 1..=2).boxed()
    }

    fn equation(e: S<Expr>, cm: S<ClassModification>) -> S<Equation> {
        let (e2, cm2) = (e.clone(), cm.clone());
        let kind = equation_leaf(e).prop_recursive(2, 12, 3, move |inner| {
            nested_equation(inner, e2.clone(), cm2.clone())
        });
        let build = |(kind, description)| Equation {
            kind,
            description,
            span: sp(),
        };
        (kind, description(cm)).prop_map(build).boxed()
    }

    fn equation_leaf(e: S<Expr>) -> S<EquationKind> {
        use EquationKind::*;
        let plain = cref(subscripts(e.clone()));
        one_of(vec![
            arm(4, (e.clone(), e.clone()), |(lhs, rhs)| Simple { lhs, rhs }),
            arm(1, (plain.clone(), plain.clone()), |(from, to)| Connect {
                from,
                to,
            }),
            arm(1, (plain, function_args(e)), |(function, args)| Call {
                function,
                args,
            }),
        ])
    }

    /// `if`, `for` and `when` equations around `inner` ones.
    fn nested_equation(
        inner: S<EquationKind>,
        e: S<Expr>,
        cm: S<ClassModification>,
    ) -> S<EquationKind> {
        use EquationKind::*;
        let build = |(kind, description)| Equation {
            kind,
            description,
            span: sp(),
        };
        let body = (inner, description(cm)).prop_map(build).boxed();
        let otherwise = sometimes(0.5, vec(body.clone(), 0..=2));
        let loop_ = (for_indices(e.clone()), vec(body.clone(), 0..=2));
        one_of(vec![
            arm(
                1,
                (branches(e.clone(), body.clone()), otherwise),
                |(branches, otherwise)| If {
                    branches,
                    otherwise,
                },
            ),
            arm(1, loop_, |(indices, body)| For { indices, body }),
            arm(1, branches(e, body), |branches| When { branches }),
        ])
    }

    fn statement(e: S<Expr>, cm: S<ClassModification>) -> S<Statement> {
        let (e2, cm2) = (e.clone(), cm.clone());
        let kind = statement_leaf(e).prop_recursive(2, 12, 3, move |inner| {
            nested_statement(inner, e2.clone(), cm2.clone())
        });
        let build = |(kind, description)| Statement {
            kind,
            description,
            span: sp(),
        };
        (kind, description(cm)).prop_map(build).boxed()
    }

    fn statement_leaf(e: S<Expr>) -> S<StatementKind> {
        use StatementKind::*;
        let target = cref(subscripts(e.clone()));
        let args = function_args(e.clone());
        let targets = vec(sometimes(0.8, e.clone()), 2..=3);
        one_of(vec![
            arm(4, (target.clone(), e), |(target, value)| Assign {
                target,
                value,
            }),
            arm(1, (target.clone(), args.clone()), |(function, args)| Call {
                function,
                args,
            }),
            arm(1, (targets, target, args), |(targets, function, args)| {
                MultiAssign {
                    targets,
                    function,
                    args,
                }
            }),
            (1, Just(Break).boxed()),
            (1, Just(Return).boxed()),
        ])
    }

    /// `if`, `for`, `while` and `when` statements around `inner` ones.
    fn nested_statement(
        inner: S<StatementKind>,
        e: S<Expr>,
        cm: S<ClassModification>,
    ) -> S<StatementKind> {
        use StatementKind::*;
        let build = |(kind, description)| Statement {
            kind,
            description,
            span: sp(),
        };
        let body = (inner, description(cm)).prop_map(build).boxed();
        let otherwise = sometimes(0.5, vec(body.clone(), 0..=2));
        let for_ = (for_indices(e.clone()), vec(body.clone(), 0..=2));
        let while_ = (e.clone(), vec(body.clone(), 0..=2));
        one_of(vec![
            arm(
                1,
                (branches(e.clone(), body.clone()), otherwise),
                |(branches, otherwise)| If {
                    branches,
                    otherwise,
                },
            ),
            arm(1, for_, |(indices, body)| For { indices, body }),
            arm(1, while_, |(condition, body)| While { condition, body }),
            arm(1, branches(e, body), |branches| When { branches }),
        ])
    }

    fn import(cm: S<ClassModification>) -> S<Import> {
        use ImportKind::*;
        let kind = one_of(vec![
            arm(1, (ident(), name(false)), |(alias, name)| Renaming {
                alias,
                name,
            }),
            arm(2, name(false), Qualified),
            arm(1, name(false), Unqualified),
            arm(1, (name(false), vec(ident(), 1..=3)), |(name, idents)| {
                Multiple { name, idents }
            }),
        ]);
        let build = |(kind, description)| Import { kind, description };
        (kind, description(cm)).prop_map(build).boxed()
    }

    /// `(arguments)` of an extends clause, where `break` arguments are allowed too.
    fn inheritance_modification(e: S<Expr>, cm: S<ClassModification>) -> S<ClassModification> {
        let plain = cref(Just(vec![]).boxed());
        let argument = one_of(vec![
            (6, argument(e, cm)),
            arm(1, ident(), |i| {
                Argument::Break(InheritanceBreak::Element(i))
            }),
            arm(1, (plain.clone(), plain), |(a, b)| {
                Argument::Break(InheritanceBreak::Connect(a, b))
            }),
        ]);
        let build = |arguments| ClassModification {
            arguments,
            span: sp(),
        };
        vec(argument, 0..=3).prop_map(build).boxed()
    }

    fn element_prefixes() -> S<ElementPrefixes> {
        let flags = (maybe(0.15), maybe(0.15), maybe(0.1), maybe(0.1), maybe(0.2));
        let build = |(redeclare, is_final, inner, outer, replaceable)| ElementPrefixes {
            redeclare,
            is_final,
            inner,
            outer,
            replaceable,
        };
        flags.prop_map(build).boxed()
    }

    /// `constrainedby Base(modification) "description"`, sometimes.
    fn constraint(cm: S<ClassModification>) -> S<Option<Constraint>> {
        let build = |(clause, description)| Constraint {
            clause,
            description,
        };
        let constraint = (constraining_clause(cm.clone()), description(cm)).prop_map(build);
        sometimes(0.5, constraint).boxed()
    }

    fn element(e: S<Expr>, cm: S<ClassModification>, classes: S<ClassDef>) -> S<Element> {
        use ElementKind as K;
        let extends = (
            name(true),
            sometimes(0.4, inheritance_modification(e.clone(), cm.clone())),
            sometimes(0.2, cm.clone()),
        );
        let class = (element_prefixes(), classes, constraint(cm.clone()));
        let clause = component_clause(e, cm.clone(), false);
        let component = (element_prefixes(), clause, constraint(cm.clone()));
        let kind = one_of(vec![
            arm(1, import(cm), K::Import),
            arm(1, extends, |(base, modification, annotation)| {
                K::Extends(Extends {
                    base,
                    modification,
                    annotation,
                })
            }),
            arm(1, class, |(prefixes, class, constraint)| K::Class {
                prefixes,
                class: Box::new(class),
                constraint: constraint.filter(|_| prefixes.replaceable),
            }),
            arm(4, component, |(prefixes, clause, constraint)| {
                K::Component {
                    prefixes,
                    clause,
                    constraint: constraint.filter(|_| prefixes.replaceable),
                }
            }),
        ]);
        kind.prop_map(|kind| Element { kind, span: sp() }).boxed()
    }

    fn external(e: S<Expr>, cm: S<ClassModification>) -> S<External> {
        let call = (
            sometimes(0.5, cref(subscripts(e.clone()))),
            ident(),
            vec(e, 0..=2),
        );
        let call = call.prop_map(|(output, function, args)| ExternalCall {
            output,
            function,
            args,
        });
        let external = (
            sometimes(0.7, string_lit()),
            sometimes(0.7, call),
            sometimes(0.3, cm),
        );
        let build = |(language, call, annotation)| External {
            language,
            call,
            annotation,
            span: sp(),
        };
        external.prop_map(build).boxed()
    }

    fn composition(e: S<Expr>, cm: S<ClassModification>, classes: S<ClassDef>) -> S<Composition> {
        let elements = vec(element(e.clone(), cm.clone(), classes), 0..=2);
        let equations = (maybe(0.2), vec(equation(e.clone(), cm.clone()), 0..=3));
        let statements = (maybe(0.2), vec(statement(e.clone(), cm.clone()), 0..=3));
        let section = one_of(vec![
            arm(1, elements.clone(), Section::Public),
            arm(1, elements.clone(), Section::Protected),
            arm(2, equations, |(initial, equations)| Section::Equations {
                initial,
                equations,
            }),
            arm(2, statements, |(initial, statements)| Section::Algorithm {
                initial,
                statements,
            }),
        ]);
        let external = sometimes(0.1, external(e, cm.clone()));
        let composition = (elements, vec(section, 0..=3), external, sometimes(0.2, cm));
        let build = |(elements, sections, external, annotation)| Composition {
            elements,
            sections,
            external,
            annotation,
        };
        composition.prop_map(build).boxed()
    }

    /// A long class (`model M ... end M`) or `model extends M(...) ... end M`.
    fn long_class(e: S<Expr>, cm: S<ClassModification>, classes: S<ClassDef>) -> S<ClassDef> {
        let composition = composition(e.clone(), cm.clone(), classes);
        let extends = sometimes(0.3, sometimes(0.5, inheritance_modification(e, cm)));
        let body = (extends, strings(), composition);
        let header = (maybe(0.1), maybe(0.2), class_kind(), ident());
        let build = |((encapsulated, partial, kind, name), (extends, description, composition))| {
            let end_name = Ident::clone(&name);
            let body = match extends {
                Some(modification) => ClassBody::Extends {
                    modification,
                    description,
                    composition,
                    end_name,
                },
                None => ClassBody::Long {
                    description,
                    composition,
                    end_name,
                },
            };
            ClassDef {
                encapsulated,
                partial,
                kind,
                name,
                body,
                span: sp(),
            }
        };
        (header, body).prop_map(build).boxed()
    }

    /// A class definition of any form, long ones nesting up to two levels.
    fn class_def() -> S<ClassDef> {
        let e = expr(2);
        let cm = class_modification(e.clone());
        let short = short_class(e.clone(), cm.clone(), false);
        let long = move |inner| long_class(e.clone(), cm.clone(), inner);
        short.prop_recursive(2, 6, 2, long).boxed()
    }

    pub fn stored_definition() -> S<StoredDefinition> {
        let within = one_of(vec![
            (2, Just(None).boxed()),
            (1, Just(Some(None)).boxed()),
            arm(1, name(false), |n| Some(Some(n))),
        ]);
        let class =
            (maybe(0.2), class_def()).prop_map(|(is_final, class)| StoredClass { is_final, class });
        let build = |(within, classes)| StoredDefinition {
            within,
            classes,
            span: sp(),
        };
        (within, vec(class, 0..=2)).prop_map(build).boxed()
    }
}
