//! Ranges and iterators: `a:b`, `a:s:b`, `{e for i in r, j in s}`, and the reductions
//! `sum/product/min/max(e for i in r)`.
//!
//! Reads range and iterator expressions; produces lazy sequences ([`Seq`]: a loop over
//! `1:n` allocates nothing), arrays and reduced values. Several iterators nest as the
//! specification says: `{e for i in r, j in s}` is `{{e for i in r} for j in s}`, so the
//! first iterator varies fastest.

use super::arrays::{self, check_size};
use super::error::{EvalErrorKind, KindResult, unsupported, wrong_type};
use super::machine::{Local, Machine};
use super::ops::{self, Num, compare};
use super::types::enum_literals;
use super::{EvalError, MAX_LOOP_ITERATIONS, Value};
use crate::syntax::ast::{BinaryOp, ComponentRef, Expr, ExprKind, ForIndex, Span};

/// The values an iterator runs through.
pub(crate) enum Seq {
    Ints { start: i64, step: i64, count: usize },
    Reals { start: f64, step: f64, count: usize },
    Values(Vec<Value>),
}

impl Seq {
    pub(crate) fn len(&self) -> usize {
        match self {
            Seq::Ints { count, .. } | Seq::Reals { count, .. } => *count,
            Seq::Values(v) => v.len(),
        }
    }

    /// The `i`-th value; `i < len()`.
    pub(crate) fn get(&self, i: usize) -> Value {
        match self {
            Seq::Ints { start, step, .. } => {
                // In range by construction; wrapping avoids a spurious intermediate overflow.
                Value::Integer(start.wrapping_add((i as i64).wrapping_mul(*step)))
            }
            Seq::Reals { start, step, .. } => Value::Real(start + i as f64 * step),
            Seq::Values(v) => v[i].clone(),
        }
    }

    /// The sequence as a vector.
    pub(crate) fn into_value(self) -> KindResult<Value> {
        let n = check_size(&[self.len()])?;
        let elements = match self {
            Seq::Values(v) => v,
            seq => (0..n).map(|i| seq.get(i)).collect(),
        };
        arrays::stack(elements)
    }
}

/// `start:step:stop` of Integers, Reals (any operand Real) or Booleans.
pub(crate) fn range(start: &Value, step: Option<&Value>, stop: &Value) -> KindResult<Seq> {
    use Value::{Boolean, Integer};
    match (start, step, stop) {
        (Integer(a), None, Integer(b)) => integer_range(*a, 1, *b),
        (Integer(a), Some(Integer(s)), Integer(b)) => integer_range(*a, *s, *b),
        (Boolean(a), None, Boolean(b)) => Ok(Seq::Values(
            [false, true]
                .into_iter()
                .filter(|x| x >= a && x <= b)
                .map(Boolean)
                .collect(),
        )),
        _ => {
            let number = |v: &Value| Num::of(v).map(Num::real);
            let s = step.map_or(Some(1.0), number);
            match (number(start), s, number(stop)) {
                (Some(a), Some(s), Some(b)) => real_range(a, s, b),
                _ => Err(range_types(start, step, stop)),
            }
        }
    }
}

fn range_types(start: &Value, step: Option<&Value>, stop: &Value) -> EvalErrorKind {
    let mut found = vec![start.type_text()];
    found.extend(step.map(Value::type_text));
    found.push(stop.type_text());
    wrong_type(
        "the operands of a range",
        "Integer, Real, Boolean or enumeration scalars",
        found.join(", "),
    )
}

fn integer_range(start: i64, step: i64, stop: i64) -> KindResult<Seq> {
    if step == 0 {
        return Err(EvalErrorKind::ZeroStep);
    }
    let span = i128::from(stop) - i128::from(start);
    let n = span / i128::from(step);
    let count = if n < 0 || (n == 0 && span != 0 && (span < 0) != (step < 0)) {
        0
    } else {
        usize::try_from(n + 1).unwrap_or(usize::MAX)
    };
    Ok(Seq::Ints { start, step, count })
}

/// `n = floor((stop - start) / step)` with a relative tolerance of 1e-10, so that
/// `0:0.1:1` has 11 elements although `1 / 0.1` may round below 10.
fn real_range(start: f64, step: f64, stop: f64) -> KindResult<Seq> {
    if step == 0.0 {
        return Err(EvalErrorKind::ZeroStep);
    }
    let q = (stop - start) / step;
    if !q.is_finite() {
        let limit = super::MAX_ARRAY_ELEMENTS;
        return Err(EvalErrorKind::ArrayTooLarge {
            size: u64::MAX,
            limit,
        });
    }
    let n = (q + 1e-10 * q.abs().max(1.0)).floor();
    let count = if n < 0.0 {
        0
    } else {
        (n as usize).saturating_add(1)
    };
    Ok(Seq::Reals { start, step, count })
}

/// Whether two enumeration type names mean the same type: equal, or equal in their last
/// part (`P.E` and `E`, as different lookups may spell it).
pub(crate) fn same_enum_type(t: &str, u: &str) -> bool {
    t == u || t.rsplit('.').next() == u.rsplit('.').next()
}

impl Machine<'_> {
    pub(crate) fn range_value(
        &mut self,
        start: &Expr,
        step: Option<&Expr>,
        stop: &Expr,
        span: Span,
    ) -> Result<Value, EvalError> {
        let seq = self.range_seq(start, step, stop, span)?;
        seq.into_value().map_err(|k| EvalError::new(k, span))
    }

    fn range_seq(
        &mut self,
        start: &Expr,
        step: Option<&Expr>,
        stop: &Expr,
        span: Span,
    ) -> Result<Seq, EvalError> {
        let a = self.eval(start)?;
        let s = step.map(|e| self.eval(e)).transpose()?;
        let b = self.eval(stop)?;
        if let (Value::Enum { .. }, None, Value::Enum { .. }) = (&a, &s, &b) {
            return self.enum_range(a, b).map_err(|k| EvalError::new(k, span));
        }
        range(&a, s.as_ref(), &b).map_err(|k| EvalError::new(k, span))
    }

    /// `E.a : E.c`. Literals in between need the type's definition from the environment.
    fn enum_range(&self, a: Value, b: Value) -> KindResult<Seq> {
        let (
            Value::Enum {
                type_name: t,
                index: i,
                ..
            },
            Value::Enum {
                type_name: u,
                index: j,
                ..
            },
        ) = (&a, &b)
        else {
            return Err(range_types(&a, None, &b));
        };
        if !same_enum_type(t, u) {
            return Err(range_types(&a, None, &b));
        }
        let (t, i, j) = (t.clone(), *i, *j);
        match j.checked_sub(i) {
            None => Ok(Seq::Values(Vec::new())),
            Some(0) => Ok(Seq::Values(vec![a])),
            Some(1) => Ok(Seq::Values(vec![a, b])),
            Some(_) => {
                let literals = enum_literals(self.env, self.scope, &t).ok_or_else(|| {
                    unsupported(format!(
                        "a range of `{t}` literals with literals in between: the environment \
                         does not know the type `{t}`"
                    ))
                })?;
                Ok(Seq::Values(enum_values(&t, &literals, i..=j)))
            }
        }
    }

    /// The values an iterator takes: a range (lazily), the slices of an array, or the values
    /// of a type named as the range (`Boolean`, an enumeration type).
    pub(crate) fn sequence(&mut self, e: &Expr) -> Result<Seq, EvalError> {
        match &e.kind {
            ExprKind::Range { start, step, stop } => {
                return self.range_seq(start, step.as_deref(), stop, e.span);
            }
            ExprKind::Ref(r) => {
                if let Some(seq) = self.type_sequence(r) {
                    return Ok(seq);
                }
            }
            _ => {}
        }
        match self.eval(e)? {
            Value::Array(a) => {
                let slices = arrays::slices(a).map_err(|k| EvalError::new(k, e.span))?;
                Ok(Seq::Values(slices))
            }
            other => Err(EvalError::new(
                wrong_type("the range of an iterator", "an array", other.type_text()),
                e.span,
            )),
        }
    }

    /// The number of values of a type used as an array size (`Real x[Boolean]`).
    pub(crate) fn type_size(&self, r: &ComponentRef) -> Option<usize> {
        self.type_sequence(r).map(|s| s.len())
    }

    fn type_sequence(&self, r: &ComponentRef) -> Option<Seq> {
        if self.local_of(r).is_some() || r.parts.iter().any(|p| !p.subscripts.is_empty()) {
            return None;
        }
        let text = crate::syntax::printer::print_component_ref(r);
        if text == "Boolean" {
            return Some(Seq::Values(vec![
                Value::Boolean(false),
                Value::Boolean(true),
            ]));
        }
        let literals = enum_literals(self.env, self.scope, &text)?;
        let count = literals.len() as u32;
        Some(Seq::Values(enum_values(&text, &literals, 1..=count)))
    }

    /// The sequences of all iterators, evaluated before any iterator is set.
    pub(crate) fn sequences(
        &mut self,
        indices: &[ForIndex],
    ) -> Result<Vec<(String, Seq)>, EvalError> {
        let mut seqs = Vec::with_capacity(indices.len());
        for index in indices {
            let Some(range) = &index.range else {
                let what = format!(
                    "the iterator `{}` without `in` (a range deduced from its use)",
                    index.name.name
                );
                return Err(EvalError::new(unsupported(what), index.name.span));
            };
            seqs.push((index.name.name.to_string(), self.sequence(range)?));
        }
        Ok(seqs)
    }

    /// Runs `f` for every combination of iterator values, the first iterator fastest.
    pub(crate) fn each_combination(
        &mut self,
        seqs: &[(String, Seq)],
        f: &mut dyn FnMut(&mut Self) -> Result<(), EvalError>,
    ) -> Result<(), EvalError> {
        if seqs.iter().any(|(_, s)| s.len() == 0) {
            return Ok(());
        }
        let base = self.locals.len();
        for (name, seq) in seqs {
            self.locals
                .push(Local::iterator(name.clone(), Some(seq.get(0))));
        }
        let mut idx = vec![0usize; seqs.len()];
        let result = loop {
            if let Err(e) = f(self) {
                break Err(e);
            }
            if !self.advance(base, &mut idx, seqs) {
                break Ok(());
            }
        };
        self.locals.truncate(base);
        result
    }

    /// Steps the iterators to the next combination; false after the last one.
    fn advance(&mut self, base: usize, idx: &mut [usize], seqs: &[(String, Seq)]) -> bool {
        for (k, (_, seq)) in seqs.iter().enumerate() {
            idx[k] += 1;
            let done = idx[k] == seq.len();
            if done {
                idx[k] = 0;
            }
            self.locals[base + k].value = Some(seq.get(idx[k]));
            if !done {
                return true;
            }
        }
        false
    }

    /// `{e for i in r, j in s}`.
    pub(crate) fn comprehension(
        &mut self,
        body: &Expr,
        indices: &[ForIndex],
        span: Span,
    ) -> Result<Value, EvalError> {
        let at = |k| EvalError::new(k, span);
        let seqs = self.sequences(indices)?;
        let outer: Vec<usize> = seqs.iter().rev().map(|(_, s)| s.len()).collect();
        check_size(&outer).map_err(at)?;
        let mut values = Vec::new();
        self.each_combination(&seqs, &mut |m| {
            let v = m.eval(body)?;
            if values.is_empty() {
                // All elements have the first one's size: the result's size is known now.
                let dims: Vec<usize> = outer.iter().chain(v.dims()).copied().collect();
                check_size(&dims).map_err(at)?;
            }
            values.push(v);
            Ok(())
        })?;
        arrays::combine(outer, values, "{... for ...}").map_err(at)
    }

    /// `sum/product/min/max(e for i in r)`; `array(e for ...)` is a comprehension.
    pub(crate) fn reduction(
        &mut self,
        function: &str,
        body: &Expr,
        indices: &[ForIndex],
        span: Span,
    ) -> Result<Value, EvalError> {
        if function == "array" {
            return self.comprehension(body, indices, span);
        }
        let seqs = self.sequences(indices)?;
        let total = seqs
            .iter()
            .fold(1u128, |n, (_, s)| n.saturating_mul(s.len() as u128));
        if total > MAX_LOOP_ITERATIONS as u128 {
            let kind = EvalErrorKind::LoopLimit {
                function: self.function.clone(),
                limit: MAX_LOOP_ITERATIONS,
            };
            return Err(EvalError::new(kind, span));
        }
        let mut acc: Option<Value> = None;
        self.each_combination(&seqs, &mut |m| {
            let v = m.eval(body)?;
            let next = reduce(function, acc.take(), v);
            acc = Some(next.map_err(|k| EvalError::new(k, body.span))?);
            Ok(())
        })?;
        match acc {
            Some(v) => Ok(v),
            None => empty_reduction(function).map_err(|k| EvalError::new(k, span)),
        }
    }
}

fn enum_values(
    type_name: &str,
    literals: &[String],
    range: std::ops::RangeInclusive<u32>,
) -> Vec<Value> {
    range
        .filter_map(|i| {
            let literal = literals.get(i as usize - 1)?.clone();
            Some(Value::Enum {
                type_name: type_name.to_string(),
                index: i,
                literal,
            })
        })
        .collect()
}

/// One step of a reduction: `acc` combined with `v` (the first `v` alone).
pub(crate) fn reduce(function: &str, acc: Option<Value>, v: Value) -> KindResult<Value> {
    let numeric = |v: &Value| v.scalars().iter().all(|e| Num::of(e).is_some());
    let ordered = |v: &Value| {
        v.dims().is_empty()
            && matches!(
                v,
                Value::Real(_) | Value::Integer(_) | Value::Boolean(_) | Value::Enum { .. }
            )
    };
    let fits = match function {
        "sum" => numeric(&v),
        "product" => numeric(&v) && v.dims().is_empty(),
        _ => ordered(&v),
    };
    if !fits {
        let expected = match function {
            "sum" => "Integer or Real values",
            "product" => "Integer or Real scalars",
            _ => "Integer, Real, Boolean or enumeration scalars",
        };
        return Err(wrong_type(
            format!("the elements of `{function}`"),
            expected,
            v.type_text(),
        ));
    }
    let Some(acc) = acc else {
        return Ok(v);
    };
    match function {
        "sum" => ops::binary(BinaryOp::Add, acc, v),
        "product" => ops::scalar_binary(BinaryOp::Mul, &acc, &v),
        _ => extremum(function == "min", acc, v),
    }
}

/// The smaller (`min`) or greater of two scalars; numbers of mixed types give a Real.
pub(crate) fn extremum(min: bool, a: Value, b: Value) -> KindResult<Value> {
    let ordered =
        |v: &Value| !matches!(v, Value::String(_) | Value::Record { .. } | Value::Array(_));
    let order = compare(&a, &b).filter(|_| ordered(&a) && ordered(&b));
    let order = order.ok_or_else(|| EvalErrorKind::BinaryTypes {
        op: if min { "min" } else { "max" }.to_string(),
        lhs: a.type_text(),
        rhs: b.type_text(),
    })?;
    let real = matches!(a, Value::Real(_)) || matches!(b, Value::Real(_));
    let keep_a = if min { order.is_le() } else { order.is_ge() };
    let chosen = if keep_a { a } else { b };
    Ok(if real {
        arrays::to_real(chosen)
    } else {
        chosen
    })
}

/// A reduction over nothing: `sum` gives 0, `product` 1; `min`/`max` have no value.
pub(crate) fn empty_reduction(function: &str) -> KindResult<Value> {
    match function {
        "sum" => Ok(Value::Integer(0)),
        "product" => Ok(Value::Integer(1)),
        _ => Err(EvalErrorKind::EmptyReduction {
            function: function.to_string(),
        }),
    }
}
