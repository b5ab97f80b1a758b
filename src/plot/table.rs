//! A results table read back for plotting: a CSV as `simulate` or `sweep` writes it (a
//! header of names, quoted where they hold a comma; numeric cells, and for a sweep the
//! `status` and `error` text columns). Reads the file; changes nothing.

use std::path::Path;

use crate::diagnostics::ToolError;
use crate::output::split_header;

/// The columns by name; a cell that is not a number (text, empty) is `None`.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    pub names: Vec<String>,
    pub rows: Vec<Vec<Option<f64>>>,
    /// The `status` cell of each row (sweeps; empty otherwise).
    pub status: Vec<String>,
}

impl Table {
    pub fn read(path: &Path) -> Result<Table, ToolError> {
        let text = std::fs::read_to_string(path).map_err(|e| {
            ToolError::new("E0610", format!("cannot read `{}`: {e}", path.display()))
        })?;
        Table::parse(&text).map_err(|why| {
            ToolError::new(
                "E0610",
                format!("`{}` is not a results table: {why}", path.display()),
            )
        })
    }

    pub fn parse(text: &str) -> Result<Table, String> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or("the file is empty")?;
        let names = split_header(header);
        let status_column = names.iter().position(|n| n == "status");
        let mut table = Table {
            names,
            rows: Vec::new(),
            status: Vec::new(),
        };
        for (k, line) in lines.enumerate() {
            let cells = split_header(line);
            if cells.len() != table.names.len() {
                let (n, m) = (cells.len(), table.names.len());
                return Err(format!("row {} has {n} cells, the header {m}", k + 1));
            }
            if let Some(c) = status_column {
                table.status.push(cells[c].clone());
            }
            table
                .rows
                .push(cells.iter().map(|c| c.trim().parse().ok()).collect());
        }
        if table.rows.is_empty() {
            return Err("it has a header but no rows".into());
        }
        Ok(table)
    }

    pub fn column_index(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// A sweep's table: `point, parameters..., measures..., status, error[, wall_s]`.
    pub fn is_sweep(&self) -> bool {
        self.names.first().is_some_and(|n| n == "point") && self.column_index("status").is_some()
    }

    /// Whether row `r` is a point that ran (always true outside sweeps).
    pub fn row_ok(&self, r: usize) -> bool {
        self.status.get(r).is_none_or(|s| s == "ok")
    }

    /// An unknown column as an error, with the close names.
    pub fn unknown(&self, name: &str, option: &str) -> ToolError {
        let hint = crate::instantiate::suggestions(name, self.names.iter().map(String::as_str));
        ToolError::new(
            "E0611",
            format!("{option}: the table has no column `{name}`"),
        )
        .with_suggestions(&hint)
        .with_note(format!("its columns: {}", self.names.join(", ")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sweep_table_keeps_its_status_and_text_cells() {
        let text =
            "point,dp,q,status,error\n0,1,2,ok,\n1,-1,,failed,\"error[E0532]: sqrt, negative\"\n";
        let t = Table::parse(text).unwrap();
        assert!(t.is_sweep());
        assert_eq!(t.rows[0], vec![Some(0.0), Some(1.0), Some(2.0), None, None]);
        assert_eq!(t.rows[1][2], None);
        assert!(t.row_ok(0) && !t.row_ok(1));
    }

    #[test]
    fn ragged_and_empty_tables_are_refused() {
        assert!(Table::parse("").is_err());
        assert!(Table::parse("time,x\n").is_err());
        assert!(Table::parse("time,x\n0,1,2\n").is_err());
    }
}
