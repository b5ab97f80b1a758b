//! The process-wide store of tables: the MSL's external objects become integer handles
//! (from 1) into it. Equal tables share one handle, so compiling a model twice gives the
//! same handles and the store grows only with distinct tables. Reads and adds tables.

use std::sync::{Arc, Mutex};

use super::{Table1D, Table2D, TimeTable};

/// A stored table of one of the three kinds.
#[derive(Clone, Debug, PartialEq)]
pub enum Table {
    OneD(Table1D),
    TwoD(Table2D),
    Time(TimeTable),
}

/// At most this many distinct tables live in one process.
pub const MAX_TABLES: usize = 100_000;

static TABLES: Mutex<Vec<Arc<Table>>> = Mutex::new(Vec::new());

/// The handle of `table`, adding it if no equal table is stored.
pub fn insert(table: Table) -> Result<i64, String> {
    let mut tables = TABLES.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(k) = tables.iter().position(|t| **t == table) {
        return Ok(k as i64 + 1);
    }
    if tables.len() >= MAX_TABLES {
        return Err(format!(
            "more than {MAX_TABLES} distinct tables in one process"
        ));
    }
    tables.push(Arc::new(table));
    Ok(tables.len() as i64)
}

/// The table behind `handle`.
pub fn get(handle: i64) -> Result<Arc<Table>, String> {
    let tables = TABLES.lock().unwrap_or_else(|e| e.into_inner());
    usize::try_from(handle - 1)
        .ok()
        .and_then(|k| tables.get(k).cloned())
        .ok_or_else(|| format!("{handle} is not the handle of a table"))
}
