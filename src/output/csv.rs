//! CSV results: a header `time,<names>` and one row per grid point or event side, numbers
//! in their shortest round-trip form by ryu (reading one back gives the same bits; the same
//! input gives the same bytes), `NaN`, `inf` and `-inf` as Rust writes them.

use std::io::{self, Write};

use crate::solve::ResultSink;

pub struct CsvSink<W: Write> {
    out: W,
    columns: Vec<usize>,
    rows: usize,
    /// One line, reused: formatting a row allocates nothing.
    line: String,
    numbers: ryu::Buffer,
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
            numbers: ryu::Buffer::new(),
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
        self.line.clear();
        push_number(&mut self.line, &mut self.numbers, t);
        for &c in &self.columns {
            self.line.push(',');
            push_number(&mut self.line, &mut self.numbers, values[c]);
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())?;
        self.rows += 1;
        Ok(())
    }
}

fn push_number(line: &mut String, numbers: &mut ryu::Buffer, x: f64) {
    if x.is_finite() {
        line.push_str(numbers.format_finite(x));
    } else {
        use std::fmt::Write as _;
        let _ = write!(line, "{x:?}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(values: &[f64]) -> String {
        let mut out = Vec::new();
        let names: Vec<String> = (0..values.len()).map(|i| format!("v{i}")).collect();
        let mut sink = CsvSink::new(&mut out, &names, (0..values.len()).collect()).unwrap();
        sink.row(0.5, values).unwrap();
        String::from_utf8(out)
            .unwrap()
            .lines()
            .nth(1)
            .unwrap()
            .to_string()
    }

    #[test]
    fn every_number_reads_back_to_the_same_bits() {
        let values = [
            0.0,
            -0.0,
            1.0,
            0.1,
            -2.5e-7,
            6337704.686208046,
            1e15,
            1e16,
            1e300,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
            1.0 / 3.0,
        ];
        let line = row(&values);
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells[0], "0.5");
        for (cell, x) in cells[1..].iter().zip(values) {
            let back: f64 = cell.parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{cell} for {x:?}");
        }
    }

    #[test]
    fn non_finite_values_are_written_as_rust_reads_them() {
        let line = row(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]);
        assert_eq!(line, "0.5,NaN,inf,-inf");
        for cell in line.split(',') {
            assert!(cell.parse::<f64>().is_ok(), "{cell}");
        }
    }
}
