//! `hydrosim sweep` on the command line: the arguments, the progress bar over points (on
//! stderr, only when it is a terminal), the table and its units sidecar, and a summary
//! with the points per second. Reads the arguments and the model; writes `--out`, its
//! sidecar and stderr.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::run::Plan;
use super::{check_axes, check_measures, grid, parse_axis, parse_measure, run_points, table};
use crate::diagnostics::Report;
use crate::diagnostics::{ToolError, render_tool_error};
use crate::pipeline::{LibraryOptions, RunArgs, SimulateOptions};

#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// A `.mo` file, or the full name of a class on the library path.
    pub target: String,
    /// The class to simulate when the file defines several.
    #[arg(long)]
    pub model: Option<String>,
    /// A swept parameter: `NAME=START:STOP:N` or `NAME=V1,V2,...` (repeatable: the full grid).
    #[arg(long = "param", value_name = "NAME=START:STOP:N", required = true)]
    pub params: Vec<String>,
    /// A measure of each run: `NAME=EXPR`, EXPR of mean(v), integral(v), min(v), max(v),
    /// final(v), numbers, + - * / (repeatable).
    #[arg(long = "measure", value_name = "NAME=EXPR")]
    pub measures: Vec<String>,
    /// Take the measures over the last `--periods` periods of this length in s.
    #[arg(long, value_name = "T")]
    pub periodic: Option<f64>,
    /// How many periods at the end of the run the measures cover (with --periodic).
    #[arg(long, value_name = "K", requires = "periodic", default_value_t = 1)]
    pub periods: u32,
    /// Points run at once (default: the number of cores).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u16).range(1..))]
    pub jobs: Option<u16>,
    /// The table: one CSV row per point.
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
    /// The settings of every point's run (`--interval`: the rows the measures are taken
    /// from; `--set`: values common to every point).
    #[command(flatten)]
    pub run: RunArgs,
    /// Wall-clock limit of one point in s: a point that takes longer fails.
    #[arg(long, value_name = "SECONDS")]
    pub timeout: Option<f64>,
    /// Leave out the wall-time column (the table is then the same bytes on every run).
    #[arg(long)]
    pub no_timing: bool,
}

/// Runs the sweep: 0 when the table was written (failed points are rows of it), 1 when the
/// model has errors, 2 on usage errors.
pub fn sweep(args: &SweepArgs, library: &LibraryOptions) -> u8 {
    let mut report = Report::new();
    let Some(flat) = report.flatten(&args.target, args.model.as_deref(), library) else {
        eprint!("{}", report.render());
        return 1;
    };
    let sources = std::mem::take(&mut report.sources);
    match plan(args, flat, sources).and_then(|plan| execute(args, &plan)) {
        Ok(()) => 0,
        Err(e) => {
            eprint!("{}", render_tool_error(&e));
            2
        }
    }
}

fn plan(
    args: &SweepArgs,
    flat: crate::flat::FlatModel,
    sources: crate::diagnostics::SourceMap,
) -> Result<Plan, ToolError> {
    let axes = args
        .params
        .iter()
        .map(|p| parse_axis(p))
        .collect::<Result<Vec<_>, _>>()?;
    let measures = (args.measures.iter())
        .map(|m| parse_measure(m))
        .collect::<Result<Vec<_>, _>>()?;
    check_axes(&flat, &axes)?;
    check_measures(&flat, &measures)?;
    let (run, timeout) = run_options(args)?;
    let mut plan = Plan {
        flat,
        sources,
        axes,
        measures,
        run,
        timeout,
        window_from: f64::NEG_INFINITY,
    };
    if let Some(period) = args.periodic {
        plan.window_from = window_start(&plan, period, args.periods)?;
    }
    Ok(plan)
}

/// The options of every point and the time limit of one.
fn run_options(args: &SweepArgs) -> Result<(SimulateOptions, Option<Duration>), ToolError> {
    let timeout =
        match args.timeout {
            None => None,
            Some(s) => Some(Duration::try_from_secs_f64(s).map_err(|_| {
                ToolError::new("E0605", format!("--timeout {s}: not a duration in s"))
            })?),
        };
    Ok((args.run.options(), timeout))
}

/// The window of `--periodic T --periods K`: the last K*T seconds of the run.
fn window_start(plan: &Plan, period: f64, periods: u32) -> Result<f64, ToolError> {
    let (start, stop) = plan.time_span();
    let length = period * f64::from(periods);
    if !(period > 0.0 && period.is_finite()) || periods == 0 {
        let message =
            format!("--periodic {period} --periods {periods}: the period must be > 0 s and K >= 1");
        return Err(ToolError::new("E0605", message));
    }
    if length > stop - start {
        let message = format!(
            "--periodic {period} --periods {periods}: the window of {length} s is longer than the run ({start} .. {stop} s)"
        );
        return Err(
            ToolError::new("E0605", message).with_note("give a longer --stop or fewer periods")
        );
    }
    Ok(stop - length)
}

fn execute(args: &SweepArgs, plan: &Plan) -> Result<(), ToolError> {
    let points = grid(&plan.axes)?;
    let jobs = args.jobs.map_or_else(default_jobs, usize::from);
    let bar = progress_bar(points.len());
    let clock = Instant::now();
    let (results, compilation) = run_points(plan, &points, jobs, &|| bar.inc(1));
    let wall = clock.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let text = table::csv(plan, &results, !args.no_timing);
    let write_error = |e: std::io::Error| {
        ToolError::new(
            "E0522",
            format!("cannot write `{}`: {e}", args.out.display()),
        )
    };
    std::fs::write(&args.out, text).map_err(write_error)?;
    table::units(plan)
        .write_sidecar(&args.out)
        .map_err(write_error)?;
    let failed = results.iter().filter(|r| r.error.is_some()).count();
    eprintln!(
        "sweep: {} points ({failed} failed) in {wall:.3} s on {jobs} threads: {:.2} points/s",
        results.len(),
        results.len() as f64 / wall.max(1e-9)
    );
    eprintln!("sweep: {}", compilation.describe());
    Ok(())
}

fn default_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, usize::from)
}

/// A bar over points on stderr if it is a terminal; hidden otherwise.
fn progress_bar(points: usize) -> ProgressBar {
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(points as u64), ProgressDrawTarget::stderr());
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} points  [{elapsed}, eta {eta}]")
    {
        bar.set_style(style);
    }
    bar
}
