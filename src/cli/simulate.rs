//! `hydrosim simulate` and `hydrosim flatten --emit blt` on the command line: argument
//! types, output file handling, the run statistics, and the run controls: `--timeout`,
//! Ctrl-C (ends the run cleanly, the CSV flushed) and a progress bar on a terminal's stderr.
//! Reads the arguments; writes the output file, stdout and stderr.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

use hydrosim::diagnostics::Report;
use hydrosim::pipeline::{LibraryOptions, RunArgs, SimulateOptions, SimulationOutcome};

#[derive(clap::Args)]
pub struct SimulateArgs {
    /// A `.mo` file, or the full name of a class on the library path.
    pub target: String,
    /// The class to simulate when the file defines several.
    #[arg(long)]
    pub model: Option<String>,
    #[command(flatten)]
    pub run: RunArgs,
    /// Write the CSV here (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Result columns by glob pattern, comma-separated: `--vars 'x,vol.*'` (default: all).
    #[arg(long, value_delimiter = ',')]
    pub vars: Vec<String>,
    /// Print run statistics to standard error.
    #[arg(long)]
    pub stats: bool,
    /// Wall-clock limit in s: the run stops there, keeping the rows so far (exit code 1).
    #[arg(long, value_name = "SECONDS", value_parser = controls::parse_timeout)]
    pub timeout: Option<std::time::Duration>,
    #[command(flatten)]
    pub plot: hydrosim::plot::cli::SimulatePlotArgs,
}

pub fn simulate(args: &SimulateArgs, library: &LibraryOptions) -> u8 {
    let mut report = Report::new();
    let clock = std::time::Instant::now();
    let flat = report.flatten(&args.target, args.model.as_deref(), library);
    let flatten_wall = clock.elapsed();
    let Some(flat) = flat else {
        eprint!("{}", report.render());
        return 1;
    };
    let plot = args.plot.start(&flat, args.out.as_deref());
    let out: Box<dyn Write> = match &args.out {
        Some(path) => match File::create(path) {
            Ok(f) => Box::new(BufWriter::new(f)),
            Err(e) => {
                eprintln!("error: cannot create `{}`: {e}", path.display());
                return 2;
            }
        },
        None => Box::new(BufWriter::new(io::stdout().lock())),
    };
    let mut out = plot.tee(out);
    let options = SimulateOptions {
        vars: args.vars.clone(),
        deadline: args
            .timeout
            .and_then(|d| std::time::Instant::now().checked_add(d)),
        interrupt: controls::ctrl_c_flag(),
        progress: controls::progress_bar(),
        ..args.run.options()
    };
    let outcome = report.simulate(flat, &options, &mut out);
    let _ = out.flush();
    eprint!("{}", report.render());
    let Some(outcome) = outcome else {
        return plot.finish(1);
    };
    for m in &outcome.messages {
        eprintln!("warning: {m}");
    }
    if args.stats || outcome.failure.is_some() {
        print_stats(&outcome, flatten_wall);
    }
    // A failure was rendered with the other diagnostics above.
    plot.finish(u8::from(outcome.failure.is_some()))
}

fn print_stats(o: &SimulationOutcome, flatten_wall: std::time::Duration) {
    let s = &o.stats;
    let partial = if o.failure.is_some() {
        " (partial)"
    } else {
        ""
    };
    eprintln!(
        "run: t = {} .. {}{partial}, {} rows x {} columns",
        o.options.start, s.end_time, s.rows, o.columns
    );
    eprintln!(
        "steps: {} ({} rejected), Newton iterations {} ({} failed), LU setups {}",
        s.steps, s.rejected_steps, s.nonlinear_iterations, s.nonlinear_failures, s.linear_setups
    );
    eprintln!(
        "evaluations: rhs {}, jvp {}, jacobian {}, roots {}",
        s.rhs_evals, s.jvp_evals, s.jac_evals, s.root_evals
    );
    eprintln!(
        "events: {} time, {} state; {} solver restarts",
        s.time_events, s.state_events, s.restarts
    );
    eprintln!(
        "step size: {:.3e} .. {:.3e} s chosen by the error control",
        s.h_min, s.h_max
    );
    let ms = |d: std::time::Duration| d.as_secs_f64() * 1e3;
    eprintln!(
        "wall: flatten {:.3} ms, analyse {:.3} ms, compile {:.3} ms, integrate {:.3} ms (with writing results)",
        ms(flatten_wall),
        ms(o.analyse_wall),
        ms(o.compile_wall),
        ms(s.wall)
    );
    if let Some(m) = &s.terminated {
        eprintln!("terminated: {m}");
    }
}

/// `flatten --emit blt`.
pub fn blt(report: &mut Report, flat: &hydrosim::flat::FlatModel) -> Option<String> {
    let analysis = report.analyse(flat)?;
    Some(hydrosim::structure::emit_blt(&analysis, flat))
}

/// The run controls: `--timeout`, Ctrl-C and the progress bar; they reach the solver through
/// `SimulateOptions { deadline, interrupt, progress }`.
mod controls {
    use std::io;
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::{Arc, Mutex};
    use std::time::{Duration, Instant};

    use hydrosim::solve::Progress;
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

    /// `--timeout SECONDS`.
    pub fn parse_timeout(text: &str) -> Result<Duration, String> {
        let secs: f64 = text
            .trim()
            .parse()
            .map_err(|_| format!("`{text}` is not a number"))?;
        Duration::try_from_secs_f64(secs).map_err(|_| format!("`{text}` is not a duration in s"))
    }

    /// A flag that Ctrl-C sets; a second Ctrl-C ends the process at once (exit code 130).
    /// `None` if the handler cannot be installed (the run is then not interruptible).
    pub fn ctrl_c_flag() -> Option<Arc<AtomicBool>> {
        let flag = Arc::new(AtomicBool::new(false));
        let seen = flag.clone();
        let handler = move || {
            if seen.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
        };
        ctrlc::set_handler(handler).ok().map(|()| flag)
    }

    /// A progress bar on stderr if it is a terminal; it appears once the run has lasted a second.
    pub fn progress_bar() -> Option<Arc<dyn Progress>> {
        use std::io::IsTerminal;
        if !io::stderr().is_terminal() {
            return None;
        }
        let bar = ProgressBar::with_draw_target(Some(BAR_STEPS), ProgressDrawTarget::hidden());
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {msg}  [{elapsed}]") {
            bar.set_style(style);
        }
        let state = BarState {
            last: Instant::now(),
            shown: false,
        };
        Some(Arc::new(Bar {
            bar,
            started: Instant::now(),
            state: Mutex::new(state),
        }))
    }

    const BAR_STEPS: u64 = 1000;

    /// Simulated time over stop time, redrawn at most every 50 ms.
    struct Bar {
        bar: ProgressBar,
        started: Instant,
        state: Mutex<BarState>,
    }

    struct BarState {
        last: Instant,
        shown: bool,
    }

    impl Progress for Bar {
        fn update(&self, start: f64, t: f64, stop: f64) {
            let Ok(mut state) = self.state.lock() else {
                return;
            };
            let now = Instant::now();
            if now.duration_since(state.last) < Duration::from_millis(50) {
                return;
            }
            state.last = now;
            if !state.shown {
                if now.duration_since(self.started) < Duration::from_secs(1) {
                    return;
                }
                self.bar.set_draw_target(ProgressDrawTarget::stderr());
                state.shown = true;
            }
            let fraction = ((t - start) / (stop - start)).clamp(0.0, 1.0);
            self.bar.set_position((fraction * BAR_STEPS as f64) as u64);
            self.bar.set_message(format!("t = {t:.6} / {stop} s"));
        }

        fn finish(&self, _t: f64) {
            self.bar.finish_and_clear();
        }
    }
}
