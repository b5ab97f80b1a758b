//! The run settings `simulate` and `sweep` share on the command line (start, stop,
//! interval, tolerance, method, backend, `--set`), as one clap argument group that becomes
//! [`SimulateOptions`]. Reads the arguments only.

use super::simulate::SimulateOptions;
use crate::solve::Method;

/// `--method`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum MethodArg {
    /// Variable-order BDF (default).
    Bdf,
    /// Singly diagonally implicit Runge-Kutta, order 3/4: cheap restarts after events.
    Esdirk34,
    /// TR-BDF2, order 2, one-step.
    TrBdf2,
}

impl MethodArg {
    pub fn method(self) -> Method {
        match self {
            MethodArg::Bdf => Method::Bdf,
            MethodArg::Esdirk34 => Method::Esdirk34,
            MethodArg::TrBdf2 => Method::TrBdf2,
        }
    }
}

/// `--backend`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum BackendArg {
    /// The tape interpreter: portable, the reference.
    Tape,
    /// The tapes compiled to native code by Cranelift in the background while the run
    /// starts on the interpreter (default: ready at once, faster once attached).
    Jit,
    /// The native code compiled before the run starts.
    JitSync,
}

#[derive(clap::Args, Clone, Debug)]
pub struct RunArgs {
    /// Start time in s (default: the model's experiment annotation, else 0).
    #[arg(long)]
    pub start: Option<f64>,
    /// Stop time in s (default: experiment annotation, else start + 1).
    #[arg(long)]
    pub stop: Option<f64>,
    /// Output interval in s (default: experiment annotation, else 1/500 of the run).
    #[arg(long)]
    pub interval: Option<f64>,
    /// Relative and absolute tolerance (default: experiment annotation, else 1e-6).
    #[arg(long)]
    pub tolerance: Option<f64>,
    #[arg(long, value_enum, default_value_t = MethodArg::Bdf)]
    pub method: MethodArg,
    /// How the equations are evaluated (the same results either way).
    #[arg(long, value_enum, default_value_t = BackendArg::Jit)]
    pub backend: BackendArg,
    /// Override a parameter: `--set m=25` (repeatable; in a sweep, for every point).
    #[arg(long = "set", value_name = "NAME=VALUE", value_parser = parse_set)]
    pub sets: Vec<(String, f64)>,
}

impl RunArgs {
    /// The options of a run with these settings; the rest as [`SimulateOptions::default`].
    pub fn options(&self) -> SimulateOptions {
        SimulateOptions {
            start: self.start,
            stop: self.stop,
            interval: self.interval,
            tolerance: self.tolerance,
            method: self.method.method(),
            backend: match self.backend {
                BackendArg::Tape => crate::jit::Backend::Tape,
                BackendArg::Jit => crate::jit::Backend::Jit,
                BackendArg::JitSync => crate::jit::Backend::JitSync,
            },
            sets: self.sets.clone(),
            ..SimulateOptions::default()
        }
    }
}

fn parse_set(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text.split_once('=').ok_or("expected NAME=VALUE")?;
    let value: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("`{value}` is not a number"))?;
    Ok((name.trim().to_string(), value))
}
