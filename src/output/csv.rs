//! CSV results: a header `time,<names>` and one row per grid point or event side, numbers
//! printed in Rust's shortest round-trip form (the same input gives the same bytes).

use std::io::{self, Write};

use crate::solve::ResultSink;

pub struct CsvSink<W: Write> {
    out: W,
    columns: Vec<usize>,
    rows: usize,
    /// One line, reused: formatting a row allocates nothing.
    line: String,
}

impl<W: Write> CsvSink<W> {
    /// Writes the header at once, so even a run that fails at the start leaves it.
    pub fn new(mut out: W, names: &[String], columns: Vec<usize>) -> io::Result<CsvSink<W>> {
        let mut header = String::from("time");
        for &c in &columns {
            header.push(',');
            header.push_str(&quote(&names[c]));
        }
        writeln!(out, "{header}")?;
        Ok(CsvSink {
            out,
            columns,
            rows: 0,
            line: String::new(),
        })
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}

/// A CSV field: quoted when it holds a comma or a quote (`"a[1,2]"`); [`split_header`]
/// reads it back.
pub fn quote(name: &str) -> String {
    if name.contains([',', '"']) {
        format!("\"{}\"", name.replace('"', "\"\""))
    } else {
        name.to_string()
    }
}

/// The fields of a CSV line as [`CsvSink`] writes them (the header's names, a row's cells); names with a comma or a quote are quoted (`"a[1,2]"`).
pub fn split_header(line: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut current = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if quoted && chars.peek() == Some(&'"') => {
                current.push('"');
                chars.next();
            }
            '"' => quoted = !quoted,
            ',' if !quoted => names.push(std::mem::take(&mut current)),
            _ => current.push(c),
        }
    }
    names.push(current);
    names
}

impl<W: Write> ResultSink for CsvSink<W> {
    fn row(&mut self, t: f64, values: &[f64]) -> io::Result<()> {
        use std::fmt::Write as _;
        self.line.clear();
        let _ = write!(self.line, "{t:?}");
        for &c in &self.columns {
            let _ = write!(self.line, ",{:?}", values[c]);
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())?;
        self.rows += 1;
        Ok(())
    }
}
