//! External objects (spec 12.9.7) of the Modelica Standard Library's 1-D tables: a component
//! whose class extends the predefined `ExternalObject` keeps its constructor call, and a call
//! of `ModelicaStandardTables_CombiTable1D_getValue` (or of the abscissa bounds) on it becomes
//! the interpolation written out as a flat expression, with the semantics of the library's C
//! source for tables given in the model. No external code runs; a table read from a file, a
//! spline or another external function stays a clear error.
//!
//! Reads the instance tree, the classes of the object and of the called function and the
//! constructor's arguments; records the external objects of the tree and errors.

use crate::flat::{BuiltinCall, FlatExpr};
use crate::library::ClassId;
use crate::syntax::ast::{
    BinaryOp, CallTarget, Causality, ComponentRef, ElementKind, Expr, ExprKind, FunctionArg,
    FunctionArgs, Name, Span,
};

use super::Instantiator;
use super::error::InstErrorKind;
use super::expr::{Locals, Shaped};
use super::lookup::{TypeRef, elements};
use super::modifier::{ModValue, Modifier, Scope};
use super::tree::InstanceId;
use crate::eval::Value;

/// The constructors of table objects this module understands.
const TABLE_1D_INIT: &[&str] = &[
    "ModelicaStandardTables_CombiTable1D_init2",
    "ModelicaStandardTables_CombiTable1D_init3",
];

/// How values between and beyond the abscissa points are found.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Smoothness {
    Linear,
    Constant,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Extrapolation {
    HoldLastPoint,
    LastTwoPoints,
}

/// A 1-D table object: its rows of flat expressions, the columns it interpolates.
struct Table1D {
    rows: Vec<Vec<FlatExpr>>,
    columns: Vec<i64>,
    smoothness: Smoothness,
    extrapolation: Extrapolation,
}

impl<'a> Instantiator<'a> {
    /// Whether `class` extends the predefined `ExternalObject` (spec 12.9.7).
    pub(crate) fn is_external_object(&self, class: ClassId) -> bool {
        self.library.def(class).is_some_and(|def| {
            elements(def).iter().any(|(e, _)| match &e.kind {
                ElementKind::Extends(x) => self.is_predefined_external_object(class, &x.base),
                _ => false,
            })
        })
    }

    /// Whether `base`, written in `class`, names the predefined `ExternalObject` (no class
    /// of that name being found).
    pub(crate) fn is_predefined_external_object(&self, class: ClassId, base: &Name) -> bool {
        base.parts.len() == 1
            && base.parts[0].name == "ExternalObject"
            && self.lookup.base_class(class, base).is_none()
    }

    /// Takes the value of an external object's modifier (its constructor call), to be kept
    /// with its instance; `None` for other classes.
    pub(crate) fn take_external_object(
        &self,
        class: ClassId,
        modifier: &mut Modifier<'a>,
    ) -> Option<ModValue<'a>> {
        if self.is_external_object(class) {
            modifier.value.take()
        } else {
            None
        }
    }

    /// A call whose first argument is an external table object: its value, or `None` when
    /// the call is not one (`Some(None)` when an error was recorded).
    pub(crate) fn external_table_call(
        &mut self,
        target: &'a CallTarget,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Option<Shaped>> {
        let CallTarget::Ref(function) = target else {
            return None;
        };
        let Some(FunctionArg::Expr(first)) = args.positional.first() else {
            return None;
        };
        let ExprKind::Ref(r) = &first.kind else {
            return None;
        };
        let object = self.object_named(scope.instance?, r)?;
        let value = self.tree.external_objects.get(&object)?.clone();
        let name = function.as_name(function.parts.len());
        let external = self.external_name(scope, &name);
        Some(self.table_function(external, object, &value, args, scope, locals, span))
    }

    /// The external object a plain reference names, following components by name.
    fn object_named(&self, start: InstanceId, r: &ComponentRef) -> Option<InstanceId> {
        let mut at = start;
        for part in &r.parts {
            if !part.subscripts.is_empty() {
                return None;
            }
            at = *self.instance(at).by_name.get(&part.ident.name)?.first()?;
        }
        Some(at)
    }

    /// The C name of the external function a function class calls.
    fn external_name(&self, scope: Scope, name: &Name) -> Option<String> {
        let TypeRef::Class(c) = self.class_in_scope(scope.instance, scope.class, name)? else {
            return None;
        };
        self.external_name_of(c)
    }

    fn external_name_of(&self, class: ClassId) -> Option<String> {
        let def = self.library.def(class)?;
        let call = def.composition()?.external.as_ref()?.call.as_ref()?;
        Some(call.function.name.clone())
    }

    #[allow(clippy::too_many_arguments)]
    fn table_function(
        &mut self,
        external: Option<String>,
        object: InstanceId,
        value: &ModValue<'a>,
        args: &'a FunctionArgs,
        scope: Scope,
        locals: &Locals,
        span: Span,
    ) -> Option<Shaped> {
        let external = external.unwrap_or_default();
        let table = self.table_1d(object, value)?;
        let expr = match external.as_str() {
            "ModelicaStandardTables_CombiTable1D_getValue" => {
                let (icol, u) = match &args.positional[..] {
                    [_, FunctionArg::Expr(i), FunctionArg::Expr(u)] if args.named.is_empty() => {
                        (i, u)
                    }
                    _ => return self.table_misuse(object, "3 arguments (table, icol, u)", span),
                };
                let icol = self.structural_integer(icol, scope, locals, "a table column")?;
                let u = self.translate_scalar(u, scope, locals)?;
                let column = self.table_column(&table, object, icol, span)?;
                interpolate(&table, column, u)
            }
            "ModelicaStandardTables_CombiTable1D_minimumAbscissa" => table.rows[0][0].clone(),
            "ModelicaStandardTables_CombiTable1D_maximumAbscissa" => {
                table.rows[table.rows.len() - 1][0].clone()
            }
            _ => {
                let what = format!(
                    "the external function `{external}` on the table object `{}`",
                    self.instance(object).path
                );
                self.unsupported(&what, span);
                return None;
            }
        };
        Some(Shaped::scalar(expr))
    }

    fn table_misuse<T>(&mut self, object: InstanceId, wanted: &str, span: Span) -> Option<T> {
        let kind = InstErrorKind::ShapeMismatch {
            what: format!(
                "the arguments of a call on the table `{}`",
                self.instance(object).path
            ),
            left: "the arguments written".into(),
            right: wanted.into(),
        };
        self.error(kind, span);
        None
    }

    /// The table column `icol` (counted in `columns`, from 1) reads, from 0.
    fn table_column(
        &mut self,
        table: &Table1D,
        object: InstanceId,
        icol: i64,
        span: Span,
    ) -> Option<usize> {
        let width = table.rows[0].len() as i64;
        let column = usize::try_from(icol - 1)
            .ok()
            .and_then(|k| table.columns.get(k).copied());
        match column {
            Some(c) if (1..=width).contains(&c) => Some(c as usize - 1),
            _ => {
                let kind = InstErrorKind::ShapeMismatch {
                    what: format!(
                        "the column read from the table `{}`",
                        self.instance(object).path
                    ),
                    left: format!("column {icol} of the columns {:?}", table.columns),
                    right: format!("a table of {width} column(s)"),
                };
                self.error(kind, span);
                None
            }
        }
    }

    /// The table an object's constructor call builds: `ExternalCombiTable1D(table = ...,
    /// columns = ..., smoothness = ..., extrapolation = ...)` with the table in the model.
    fn table_1d(&mut self, object: InstanceId, value: &ModValue<'a>) -> Option<Table1D> {
        let path = self.instance(object).path.clone();
        let ExprKind::Call {
            function: CallTarget::Ref(r),
            args,
        } = &value.expr.kind
        else {
            let what = format!("`{path}`: an external object not given by its constructor call");
            self.unsupported(&what, value.expr.span);
            return None;
        };
        let name = r.as_name(r.parts.len());
        let constructor = match self.class_in_scope(value.scope.instance, value.scope.class, &name)
        {
            Some(TypeRef::Class(c)) => self.lookup.member(c, "constructor"),
            _ => None,
        };
        let init = constructor.and_then(|c| self.external_name_of(c));
        let (Some(constructor), Some(true)) = (
            constructor,
            init.as_ref().map(|n| TABLE_1D_INIT.contains(&n.as_str())),
        ) else {
            let what = format!(
                "the external object `{path}` (its constructor calls `{}`)",
                init.unwrap_or_else(|| "no external function".into())
            );
            self.unsupported(&what, value.expr.span);
            return None;
        };
        let inputs = self.constructor_arguments(constructor, args, value.scope, value.expr.span)?;
        self.table_from(&path, &inputs, value.expr.span)
    }

    /// The constructor's inputs by name, each with its expression and the scope to read it
    /// in: the call's arguments, else the input's default.
    fn constructor_arguments(
        &mut self,
        constructor: ClassId,
        args: &'a FunctionArgs,
        scope: Scope,
        span: Span,
    ) -> Option<Vec<(String, &'a Expr, Scope)>> {
        let def = self.library.def(constructor)?;
        let mut inputs = Vec::new();
        for (element, _) in elements(def) {
            if let ElementKind::Component { clause, .. } = &element.kind
                && clause.prefix.causality == Some(Causality::Input)
            {
                inputs.extend(clause.components.iter());
            }
        }
        let own = Scope {
            instance: None,
            class: constructor,
        };
        let mut out = Vec::new();
        for (k, decl) in inputs.iter().enumerate() {
            let name = decl.name.name.as_str();
            let named = args
                .named
                .iter()
                .find(|n| n.name.name == name)
                .map(|n| &n.value);
            match (
                args.positional.get(k).or(named),
                super::records::default_of(decl),
            ) {
                (Some(FunctionArg::Expr(e)), _) => out.push((name.to_string(), e, scope)),
                (None, Some(d)) => out.push((name.to_string(), d, own)),
                _ => {
                    let kind = InstErrorKind::ShapeMismatch {
                        what: "the arguments of the table constructor".into(),
                        left: format!("no value for `{name}`"),
                        right: "an argument or a default for every input".into(),
                    };
                    self.error(kind, span);
                    return None;
                }
            }
        }
        Some(out)
    }

    fn table_from(
        &mut self,
        path: &str,
        inputs: &[(String, &'a Expr, Scope)],
        span: Span,
    ) -> Option<Table1D> {
        let get = |n: &str| {
            inputs
                .iter()
                .find(|(name, _, _)| name == n)
                .map(|(_, e, s)| (*e, *s))
        };
        let (Some(table), Some(columns), Some(smooth), Some(extra)) = (
            get("table"),
            get("columns"),
            get("smoothness"),
            get("extrapolation"),
        ) else {
            let what = format!(
                "the external object `{path}`: a constructor without the inputs table, columns, smoothness and extrapolation"
            );
            self.unsupported(&what, span);
            return None;
        };
        for input in ["tableName", "fileName"] {
            if let Some((e, s)) = get(input) {
                let what = "the name of a table";
                match self.structural(e, s, &Locals::default(), what)? {
                    Value::String(name) if name == "NoName" || name.is_empty() => {}
                    _ => {
                        let what = format!("`{path}`: a table read from a file or `usertab`");
                        self.unsupported(&what, e.span);
                        return None;
                    }
                }
            }
        }
        let smoothness = self.table_enum(smooth, path, "smoothness")?;
        let extrapolation = self.table_enum(extra, path, "extrapolation")?;
        let smoothness = match smoothness.as_str() {
            "LinearSegments" => Smoothness::Linear,
            "ConstantSegments" => Smoothness::Constant,
            other => return self.table_kind(path, "smoothness", other, smooth.0.span),
        };
        let extrapolation = match extrapolation.as_str() {
            "HoldLastPoint" => Extrapolation::HoldLastPoint,
            "LastTwoPoints" => Extrapolation::LastTwoPoints,
            other => return self.table_kind(path, "extrapolation", other, extra.0.span),
        };
        let columns = self.table_columns(columns, path)?;
        let rows = self.table_rows(table, path)?;
        Some(Table1D {
            rows,
            columns,
            smoothness,
            extrapolation,
        })
    }

    fn table_kind<T>(&mut self, path: &str, what: &str, literal: &str, span: Span) -> Option<T> {
        let what = format!("the {what} `{literal}` of the table `{path}`");
        self.unsupported(&what, span);
        None
    }

    /// The literal of an enumeration input, known when compiling.
    fn table_enum(&mut self, (e, s): (&'a Expr, Scope), path: &str, what: &str) -> Option<String> {
        let text = format!("the {what} of the table `{path}`");
        match self.structural(e, s, &Locals::default(), &text)? {
            Value::Enum { literal, .. } => Some(literal),
            other => {
                let kind = InstErrorKind::NotStructural {
                    what: text,
                    reason: format!("it is {}, not an enumeration literal", other.type_text()),
                };
                self.error(kind, e.span);
                None
            }
        }
    }

    fn table_columns(&mut self, (e, s): (&'a Expr, Scope), path: &str) -> Option<Vec<i64>> {
        let text = format!("the columns of the table `{path}`");
        let value = self.structural(e, s, &Locals::default(), &text)?;
        let items: Vec<Value> = match value {
            Value::Array(a) => a.elements().to_vec(),
            v @ Value::Integer(_) => vec![v],
            _ => Vec::new(),
        };
        let columns: Vec<i64> = items
            .iter()
            .filter_map(|v| match v {
                Value::Integer(i) => Some(*i),
                _ => None,
            })
            .collect();
        if columns.is_empty() || columns.len() != items.len() {
            let kind = InstErrorKind::NotStructural {
                what: text,
                reason: "it is not a non-empty vector of Integers".into(),
            };
            self.error(kind, e.span);
            return None;
        }
        Some(columns)
    }

    /// The rows of the table matrix: at least one row and two columns, the abscissa
    /// strictly increasing where it is known when compiling.
    fn table_rows(&mut self, (e, s): (&'a Expr, Scope), path: &str) -> Option<Vec<Vec<FlatExpr>>> {
        let shaped = self.translate(e, s, &Locals::default())?;
        let (rows, width) = match shaped.dims[..] {
            [rows, width] if rows >= 1 && width >= 2 => (rows, width),
            _ => {
                let kind = InstErrorKind::ShapeMismatch {
                    what: format!("the table of `{path}`"),
                    left: format!("a matrix {}", crate::eval::dims_text(&shaped.dims)),
                    right: "a matrix of at least one row and two columns".into(),
                };
                self.error(kind, e.span);
                return None;
            }
        };
        let out: Vec<Vec<FlatExpr>> = shaped
            .elements
            .chunks(width)
            .take(rows)
            .map(<[FlatExpr]>::to_vec)
            .collect();
        if let Ok(Value::Array(a)) = self.evaluate_quietly(e, s, &Locals::default()) {
            let abscissa: Vec<f64> = a
                .elements()
                .iter()
                .step_by(width)
                .filter_map(Value::as_real)
                .collect();
            if let Some(k) = abscissa.windows(2).position(|w| w[0] >= w[1]) {
                let kind = InstErrorKind::ShapeMismatch {
                    what: format!("the first column of the table of `{path}`"),
                    left: format!("row {} at {} after {}", k + 2, abscissa[k + 1], abscissa[k]),
                    right: "strictly increasing abscissa values".into(),
                };
                self.error(kind, e.span);
                return None;
            }
        }
        Some(out)
    }
}

/// `y(u)` of column `c` with the C source's rules: one row is a constant; else the segment
/// `x[k] <= u < x[k+1]` (the last one up to `x[n]`), beyond the ends by the extrapolation.
/// Conditions read `noEvent`: an external function generates no events.
fn interpolate(table: &Table1D, c: usize, u: FlatExpr) -> FlatExpr {
    let rows = &table.rows;
    let n = rows.len();
    if n == 1 {
        return rows[0][c].clone();
    }
    let x = |k: usize| rows[k][0].clone();
    let y = |k: usize| rows[k][c].clone();
    let line = |k: usize| segment(&rows[k], &rows[k + 1], c, u.clone());
    let below = |x: FlatExpr| no_event(FlatExpr::binary(BinaryOp::Lt, u.clone(), x));
    let above = |x: FlatExpr| no_event(FlatExpr::binary(BinaryOp::Gt, u.clone(), x));
    let mut branches = Vec::new();
    let outside_left = match table.extrapolation {
        Extrapolation::LastTwoPoints => line(0),
        Extrapolation::HoldLastPoint => y(0),
    };
    let outside_right = match table.extrapolation {
        Extrapolation::LastTwoPoints => line(n - 2),
        Extrapolation::HoldLastPoint => y(n - 1),
    };
    branches.push((below(x(0)), outside_left));
    branches.push((above(x(n - 1)), outside_right));
    for k in 0..n - 1 {
        let inside = match table.smoothness {
            Smoothness::Linear => line(k),
            Smoothness::Constant => y(k),
        };
        branches.push((below(x(k + 1)), inside));
    }
    // At `u = x[n]`: the last segment's end, which is the last point for both kinds.
    FlatExpr::If {
        branches,
        otherwise: Box::new(y(n - 1)),
    }
}

/// `y0 + (y1 - y0) * (u - u0) / (u1 - u0)` between two rows.
fn segment(r0: &[FlatExpr], r1: &[FlatExpr], c: usize, u: FlatExpr) -> FlatExpr {
    let sub = |a: &FlatExpr, b: &FlatExpr| FlatExpr::binary(BinaryOp::Sub, a.clone(), b.clone());
    let rise = sub(&r1[c], &r0[c]);
    let run = sub(&r1[0], &r0[0]);
    let offset = FlatExpr::binary(BinaryOp::Sub, u, r0[0].clone());
    let slope_part = FlatExpr::binary(
        BinaryOp::Div,
        FlatExpr::binary(BinaryOp::Mul, rise, offset),
        run,
    );
    FlatExpr::binary(BinaryOp::Add, r0[c].clone(), slope_part)
}

fn no_event(e: FlatExpr) -> FlatExpr {
    FlatExpr::Builtin(BuiltinCall::NoEvent, vec![e])
}
