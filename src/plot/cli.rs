//! `hydrosim plot RESULTS.csv --vars ... [--x VAR] -o FIG.png|svg`, and `simulate --plot
//! FIG.png [--plot-vars ...]`, which keeps a copy of the CSV as it is written and draws it
//! when the run ends. `simulate --out` also writes the units sidecar that `plot` reads.
//! Reads the arguments and results; writes the figure, the sidecar and stderr.

use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use super::{Request, Table, Units, draw, figure};
use crate::diagnostics::{ToolError, render_tool_error};
use crate::flat::FlatModel;

#[derive(clap::Args, Debug)]
pub struct PlotArgs {
    /// A CSV written by `hydrosim simulate` or `hydrosim sweep`.
    pub results: PathBuf,
    /// The columns to draw, comma-separated; one panel per unit.
    #[arg(long, value_delimiter = ',', required = true)]
    pub vars: Vec<String>,
    /// The x axis (default: `time`, or a sweep's first parameter).
    #[arg(long)]
    pub x: Option<String>,
    /// One curve per value of this column (default: a sweep's second parameter).
    #[arg(long)]
    pub by: Option<String>,
    /// The figure: `.png` or `.svg`.
    #[arg(short = 'o', long = "output", value_name = "FIG.png|svg")]
    pub output: PathBuf,
    /// Width and height in pixels.
    #[arg(long, default_value = "1200x800", value_parser = parse_size)]
    pub size: (u32, u32),
}

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{text}` is not WIDTHxHEIGHT (e.g. 1200x800)");
    let (w, h) = text.split_once('x').ok_or_else(bad)?;
    let (w, h): (u32, u32) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if !(100..=10_000).contains(&w) || !(100..=10_000).contains(&h) {
        return Err(format!("{text}: each side must be 100 to 10000 pixels"));
    }
    Ok((w, h))
}

/// `hydrosim plot`: 0 when the figure was written, 2 on bad input.
pub fn plot(args: &PlotArgs) -> u8 {
    let result = Table::read(&args.results).and_then(|table| {
        let units = Units::read_sidecar(&args.results).unwrap_or_else(default_units);
        let request = Request {
            vars: args.vars.clone(),
            x: args.x.clone(),
            by: args.by.clone(),
        };
        let title = args
            .results
            .file_name()
            .unwrap_or_default()
            .to_string_lossy();
        write_figure(&table, &units, &request, &title, &args.output, args.size)
    });
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprint!("{}", render_tool_error(&e));
            2
        }
    }
}

fn default_units() -> Units {
    let mut units = Units::default();
    units.add("time", "s", super::Role::Variable);
    units
}

fn write_figure(
    table: &Table,
    units: &Units,
    request: &Request,
    title: &str,
    output: &Path,
    size: (u32, u32),
) -> Result<(), ToolError> {
    super::format_of(output)?;
    let fig = figure(table, units, request, title)?;
    draw(&fig, output, size)?;
    let curves: usize = fig.panels.iter().map(|p| p.series.len()).sum();
    eprintln!("plot: wrote `{}` ({curves} curves)", output.display());
    Ok(())
}

/// `simulate --plot FIG.png [--plot-vars a,b]`.
#[derive(clap::Args, Debug, Default)]
pub struct SimulatePlotArgs {
    /// Also draw the results into this figure (`.png` or `.svg`).
    #[arg(long, value_name = "FIG.png|svg")]
    pub plot: Option<PathBuf>,
    /// The columns to draw (default: the first 8 result columns).
    #[arg(long = "plot-vars", value_delimiter = ',', requires = "plot")]
    pub plot_vars: Vec<String>,
}

/// The most columns `simulate --plot` draws without `--plot-vars`.
const DEFAULT_PLOT_COLUMNS: usize = 8;

/// A simulation's plot: the units of its model and a copy of the CSV as it is written.
pub struct SimulatePlot<'a> {
    args: &'a SimulatePlotArgs,
    units: Units,
    title: String,
    copy: Arc<Mutex<Vec<u8>>>,
}

impl SimulatePlotArgs {
    /// Before the run: the units of the model (written as the sidecar of `out`, if given).
    pub fn start(&self, flat: &FlatModel, out: Option<&Path>) -> SimulatePlot<'_> {
        let units = Units::of_model(flat);
        if let Some(path) = out
            && let Err(e) = units.write_sidecar(path)
        {
            eprintln!(
                "warning: cannot write the units sidecar of `{}`: {e}",
                path.display()
            );
        }
        SimulatePlot {
            args: self,
            units,
            title: flat.name.clone(),
            copy: Arc::default(),
        }
    }
}

impl SimulatePlot<'_> {
    /// The results writer, copying into memory when a figure is asked for.
    pub fn tee<'w>(&self, out: Box<dyn Write + 'w>) -> Box<dyn Write + 'w> {
        if self.args.plot.is_none() {
            return out;
        }
        Box::new(Tee {
            out,
            copy: self.copy.clone(),
        })
    }

    /// After the run (exit code `code`): draws the figure, also of a run that failed part-way
    /// (its rows so far). A plot error is exit code 2 if the run was clean.
    pub fn finish(&self, code: u8) -> u8 {
        let Some(output) = &self.args.plot else {
            return code;
        };
        let copy = self.copy.lock().map(|c| c.clone()).unwrap_or_default();
        let text = String::from_utf8_lossy(&copy).into_owned();
        if code != 0 && Table::parse(&text).is_err() {
            // The run wrote no rows; its error was reported.
            return code;
        }
        let result = Table::parse(&text)
            .map_err(|why| ToolError::new("E0610", format!("--plot: no results to draw: {why}")))
            .and_then(|table| {
                let vars = if self.args.plot_vars.is_empty() {
                    let all = table.names.iter().skip(1).take(DEFAULT_PLOT_COLUMNS);
                    all.cloned().collect()
                } else {
                    self.args.plot_vars.clone()
                };
                let request = Request {
                    vars,
                    ..Request::default()
                };
                write_figure(
                    &table,
                    &self.units,
                    &request,
                    &self.title,
                    output,
                    (1200, 800),
                )
            });
        match result {
            Ok(()) => code,
            Err(e) => {
                eprint!("{}", render_tool_error(&e));
                if code == 0 { 2 } else { code }
            }
        }
    }
}

struct Tee<'w> {
    out: Box<dyn Write + 'w>,
    copy: Arc<Mutex<Vec<u8>>>,
}

impl Write for Tee<'_> {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        let n = self.out.write(bytes)?;
        if let Ok(mut copy) = self.copy.lock() {
            copy.extend_from_slice(&bytes[..n]);
        }
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}
