//! The C functions of `ModelicaStandardTables` by their external names, run natively: the
//! constructors (`..._init2`, `..._init3`) build a table and return its handle, the look-ups
//! take the handle. Reads the external call's evaluated arguments; changes the [`store`]
//! only by adding tables. Tables on files (or in a `usertab` function) are refused.

use std::sync::Arc;

use super::store::{self, Table};
use super::time_table::{TimeEvents, TimeOptions};
use super::{Extrapolation, Matrix, Smoothness, Table1D, Table2D, TimeTable};
use crate::eval::{Array, Value};

/// Why a table function failed.
#[derive(Clone, Debug, PartialEq)]
pub enum TableError {
    /// The table is to be read from a file (or `usertab`): not supported.
    File { file: String, table: String },
    /// Anything else, in words.
    Failed(String),
}

impl From<String> for TableError {
    fn from(s: String) -> TableError {
        TableError::Failed(s)
    }
}

const PREFIX: &str = "ModelicaStandardTables_";

/// Whether `name` is one of the C functions run here.
pub fn is_table_function(name: &str) -> bool {
    name.strip_prefix(PREFIX).is_some_and(|rest| {
        ["CombiTable1D_", "CombiTable2D_", "CombiTimeTable_"]
            .iter()
            .any(|p| rest.starts_with(p))
    })
}

/// Whether an `external` clause calls one of the C functions run here.
pub fn runs_natively(ext: &crate::syntax::ast::External) -> bool {
    ext.call
        .as_ref()
        .is_some_and(|c| is_table_function(&c.function.name))
}

/// Runs the C function `name` on the external call's arguments.
pub fn call(name: &str, args: &[Value]) -> Result<Value, TableError> {
    let rest = name.strip_prefix(PREFIX).unwrap_or(name);
    let (kind, op) = rest.split_once('_').unwrap_or((rest, ""));
    let a = Args(args);
    match (kind, op) {
        ("CombiTable1D", "init2" | "init3") => init_1d(&a),
        ("CombiTable2D", "init2" | "init3") => init_2d(&a),
        ("CombiTimeTable", "init2" | "init3") => init_time(&a),
        (_, "close") => Ok(Value::Integer(0)),
        ("CombiTable1D", _) => one_d(op, &a),
        ("CombiTable2D", _) => two_d(op, &a),
        ("CombiTimeTable", _) => time(op, &a),
        _ => Err(unknown(name)),
    }
}

fn unknown(name: &str) -> TableError {
    TableError::Failed(format!("`{name}` is not supported yet"))
}

/// The evaluated arguments, read by position.
struct Args<'a>(&'a [Value]);

impl Args<'_> {
    fn get(&self, k: usize) -> Result<&Value, String> {
        self.0
            .get(k)
            .ok_or_else(|| format!("argument {} is missing", k + 1))
    }

    fn real(&self, k: usize) -> Result<f64, String> {
        let v = self.get(k)?;
        v.as_real()
            .ok_or_else(|| format!("argument {} is {}, not a number", k + 1, v.type_text()))
    }

    /// An Integer, an enumeration literal's ordinal, a Boolean, or a whole Real (a handle
    /// passed through the simulation's Reals).
    fn integer(&self, k: usize) -> Result<i64, String> {
        match self.get(k)? {
            Value::Integer(i) => Ok(*i),
            Value::Enum { index, .. } => Ok(i64::from(*index)),
            Value::Boolean(b) => Ok(i64::from(*b)),
            Value::Real(x) if x.fract() == 0.0 && x.abs() < 9.0e15 => Ok(*x as i64),
            v => Err(format!(
                "argument {} is {}, not an Integer",
                k + 1,
                v.type_text()
            )),
        }
    }

    fn string(&self, k: usize) -> Result<String, String> {
        let v = self.get(k)?;
        v.as_str()
            .map(str::to_string)
            .ok_or_else(|| format!("argument {} is {}, not a String", k + 1, v.type_text()))
    }

    fn matrix(&self, k: usize) -> Result<Matrix, String> {
        let v = self.get(k)?;
        let bad = || format!("argument {} is {}, not a Real matrix", k + 1, v.type_text());
        let Value::Array(a) = v else {
            return Err(bad());
        };
        let &[rows, cols] = a.dims() else {
            return Err(bad());
        };
        let data = a.elements().iter().map(|e| e.as_real().ok_or_else(bad));
        Ok(Matrix::new(rows, cols, data.collect::<Result<_, _>>()?))
    }

    fn integers(&self, k: usize) -> Result<Vec<i64>, String> {
        let elements = self.get(k)?.scalars();
        let each = elements.iter().enumerate().map(|(i, v)| {
            Args(std::slice::from_ref(v))
                .integer(0)
                .map_err(|_| format!("element {} of argument {} is not an Integer", i + 1, k + 1))
        });
        each.collect()
    }

    fn table(&self, k: usize) -> Result<Arc<Table>, String> {
        store::get(self.integer(k)?)
    }
}

/// Refuses tables from files (`fileName` given) or from `usertab` (`tableName` only).
fn from_model(a: &Args) -> Result<(), TableError> {
    let (file, table) = (a.string(0)?, a.string(1)?);
    let given = |s: &str| !s.is_empty() && s != "NoName";
    if given(&file) || given(&table) {
        return Err(TableError::File { file, table });
    }
    Ok(())
}

fn init_1d(a: &Args) -> Result<Value, TableError> {
    from_model(a)?;
    let (m, columns) = (a.matrix(2)?, a.integers(5)?);
    let smoothness = Smoothness::from_ordinal(a.integer(7)?)?;
    let extrapolation = Extrapolation::from_ordinal(a.integer(8)?)?;
    let t = Table1D::new(&m, &columns, smoothness, extrapolation)?;
    Ok(Value::Integer(store::insert(Table::OneD(t))?))
}

fn init_2d(a: &Args) -> Result<Value, TableError> {
    from_model(a)?;
    let m = a.matrix(2)?;
    let smoothness = Smoothness::from_ordinal(a.integer(5)?)?;
    let extrapolation = Extrapolation::from_ordinal(a.integer(6)?)?;
    let t = Table2D::new(&m, smoothness, extrapolation)?;
    Ok(Value::Integer(store::insert(Table::TwoD(t))?))
}

fn init_time(a: &Args) -> Result<Value, TableError> {
    from_model(a)?;
    let (m, columns) = (a.matrix(2)?, a.integers(6)?);
    let options = TimeOptions {
        start_time: a.real(5)?,
        smoothness: Smoothness::from_ordinal(a.integer(8)?)?,
        extrapolation: Extrapolation::from_ordinal(a.integer(9)?)?,
        shift_time: a.real(10)?,
        time_events: TimeEvents::from_ordinal(a.integer(11)?)?,
    };
    let t = TimeTable::new(&m, &columns, options)?;
    Ok(Value::Integer(store::insert(Table::Time(t))?))
}

fn one_d(op: &str, a: &Args) -> Result<Value, TableError> {
    let table = a.table(0)?;
    let Table::OneD(t) = table.as_ref() else {
        return Err(TableError::Failed("the handle is not a 1-D table's".into()));
    };
    let x = match op {
        "getValue" => t.value(a.integer(1)?, a.real(2)?)?,
        "getDerValue" => t.derivative(a.integer(1)?, a.real(2)?, a.real(3)?)?,
        "minimumAbscissa" => t.minimum_abscissa(),
        "maximumAbscissa" => t.maximum_abscissa(),
        _ => return Err(unknown(&format!("{PREFIX}CombiTable1D_{op}"))),
    };
    Ok(Value::Real(x))
}

fn two_d(op: &str, a: &Args) -> Result<Value, TableError> {
    let table = a.table(0)?;
    let Table::TwoD(t) = table.as_ref() else {
        return Err(TableError::Failed("the handle is not a 2-D table's".into()));
    };
    let pair = |p: [f64; 2]| {
        let v = Array::vector(vec![Value::Real(p[0]), Value::Real(p[1])]);
        v.map(Value::Array).unwrap_or(Value::Real(p[0]))
    };
    Ok(match op {
        "getValue" => Value::Real(t.value(a.real(1)?, a.real(2)?)?),
        "getDerValue" => {
            Value::Real(t.derivative(a.real(1)?, a.real(2)?, a.real(3)?, a.real(4)?)?)
        }
        "minimumAbscissa" => pair(t.minimum_abscissa()),
        "maximumAbscissa" => pair(t.maximum_abscissa()),
        _ => return Err(unknown(&format!("{PREFIX}CombiTable2D_{op}"))),
    })
}

fn time(op: &str, a: &Args) -> Result<Value, TableError> {
    let table = a.table(0)?;
    let Table::Time(t) = table.as_ref() else {
        return Err(TableError::Failed(
            "the handle is not a time table's".into(),
        ));
    };
    let x = match op {
        "getValue" => t.value(a.integer(1)?, a.real(2)?, a.real(3)?)?,
        "getDerValue" => t.derivative(a.integer(1)?, a.real(2)?, a.real(3)?, a.real(5)?)?,
        "minimumTime" => t.minimum_time(),
        "maximumTime" => t.maximum_time(),
        "nextTimeEvent" => t.next_event(a.real(1)?),
        _ => return Err(unknown(&format!("{PREFIX}CombiTimeTable_{op}"))),
    };
    Ok(Value::Real(x))
}
