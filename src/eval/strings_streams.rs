//! The text-stream C functions of `ModelicaInternal` that `Modelica.Utilities.Streams`
//! calls, run natively: `print` (a line to standard error, or appended to the file named,
//! which is created if missing), `countLines`, `readLine` and `readFile` (lines separated
//! by LF or CR-LF), and `closeFile` (nothing to close: every call opens and closes).
//!
//! Reads the evaluated input arguments; reads and appends to the files they name (the
//! user's paths, relative to the working directory). A file that cannot be read or
//! written is an error naming it.

use std::io::Write;

use super::Value;
use super::strings::{Args, Returned};

pub(crate) fn call(name: &str, args: &[Value]) -> Result<Returned, String> {
    let a = Args(args);
    match name {
        "ModelicaInternal_print" => print(a.text(0)?, a.text(1)?).map(|()| Returned::default()),
        "ModelicaInternal_countLines" => {
            let n = file_lines(a.text(0)?)?.len();
            Ok(returned(Value::Integer(n as i64), Vec::new()))
        }
        "ModelicaInternal_readLine" => read_line(a.text(0)?, a.int(1)?),
        "ModelicaInternal_readFile" => read_file(a.text(0)?, a.int(1)?),
        "ModelicaStreams_closeFile" => Ok(Returned::default()),
        _ => Err(format!("`{name}` is not run by hydrosim")),
    }
}

fn returned(value: Value, outputs: Vec<Value>) -> Returned {
    Returned {
        value: Some(value),
        outputs,
    }
}

/// `string` and a new line, to standard error (`file` empty) or appended to `file`.
fn print(string: &str, file: &str) -> Result<(), String> {
    if file.is_empty() {
        eprintln!("{string}");
        return Ok(());
    }
    let mut f = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(file)
        .map_err(|e| format!("cannot open `{file}` to print to it: {e}"))?;
    writeln!(f, "{string}").map_err(|e| format!("cannot print to `{file}`: {e}"))
}

/// The lines of `file` (LF or CR-LF), without their ends.
fn file_lines(file: &str) -> Result<Vec<String>, String> {
    let bytes = std::fs::read(file).map_err(|e| format!("cannot read `{file}`: {e}"))?;
    let text = String::from_utf8_lossy(&bytes);
    Ok(text
        .lines()
        .map(|l| l.strip_suffix('\r').unwrap_or(l).to_string())
        .collect())
}

/// Line `number` (from 1) and `endOfFile = false`, or "" and `true` past the last line.
fn read_line(file: &str, number: i64) -> Result<Returned, String> {
    let lines = file_lines(file)?;
    let line = usize::try_from(number)
        .ok()
        .and_then(|n| n.checked_sub(1))
        .and_then(|k| lines.get(k));
    Ok(match line {
        Some(l) => returned(Value::String(l.clone()), vec![Value::Boolean(false)]),
        None => returned(Value::String(String::new()), vec![Value::Boolean(true)]),
    })
}

/// The first `count` lines of `file` as a vector (the output's declared size, which
/// `Streams.readFile` takes from `countLines`).
fn read_file(file: &str, count: i64) -> Result<Returned, String> {
    let count = usize::try_from(count).map_err(|_| format!("cannot read {count} lines"))?;
    let lines = file_lines(file)?;
    if lines.len() < count {
        return Err(format!(
            "`{file}` has {} lines, {count} were to be read",
            lines.len()
        ));
    }
    let elements = lines.into_iter().take(count).map(Value::String).collect();
    let array = super::Array::new(vec![count], elements)
        .ok_or_else(|| format!("cannot make a vector of {count} lines"))?;
    Ok(Returned {
        value: None,
        outputs: vec![Value::Array(array)],
    })
}
