//! The `hydrosim` command line.

use clap::{Parser, Subcommand, ValueEnum};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use hydrosim::diagnostics::Report;
use hydrosim::diagnostics::catalogue;
use hydrosim::pipeline::LibraryOptions;
use hydrosim::syntax::printer;

mod simulate;

/// Exit code for a clean run.
const OK: u8 = 0;
/// Exit code when the model has errors.
const MODEL_ERROR: u8 = 1;
/// Exit code for usage errors: bad arguments, unreadable files (clap uses it too).
const USAGE_ERROR: u8 = 2;

#[derive(Parser)]
#[command(
    name = "hydrosim",
    version,
    about = "Modelica models of fluid power circuits: check, compile, simulate"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Check Modelica files: exit 0 when clean, 1 on model errors, 2 on usage errors.
    Check {
        /// The files to check.
        #[arg(required = true)]
        files: Vec<PathBuf>,
        #[command(flatten)]
        library: LibraryArgs,
    },
    /// Simulate a model and write its results as CSV.
    Simulate {
        #[command(flatten)]
        args: simulate::SimulateArgs,
        #[command(flatten)]
        library: LibraryArgs,
    },
    /// Simulate a model over a grid of parameter values, in parallel; one CSV row per point.
    Sweep {
        #[command(flatten)]
        args: hydrosim::sweep::cli::SweepArgs,
        #[command(flatten)]
        library: LibraryArgs,
    },
    /// Draw results (of `simulate` or `sweep`) as a PNG or SVG figure.
    Plot {
        #[command(flatten)]
        args: hydrosim::plot::cli::PlotArgs,
    },
    /// Instantiate a model and print it as one flat Modelica model.
    Flatten {
        /// A `.mo` file, or the full name of a class on the library path
        /// (`Examples.GasSpringMass`).
        target: String,
        /// The class to use when the file defines several.
        #[arg(long)]
        model: Option<String>,
        /// What to print: the flat model, or the sorted system (states, blocks, loops).
        #[arg(long, value_enum, default_value_t = FlatEmit::Flat)]
        emit: FlatEmit,
        #[command(flatten)]
        library: LibraryArgs,
    },
    /// Explain an error code (`hydrosim explain E0101`), or list them all with `--all`.
    Explain {
        /// The code, as printed in `error[E0101]`.
        #[arg(required_unless_present = "all")]
        code: Option<String>,
        /// Print the whole catalogue as Markdown.
        #[arg(long)]
        all: bool,
    },
    /// Write the Markdown documentation of a package (`hydrosim doc HydroSim -o docs/library.md`).
    Doc {
        /// The package, e.g. `HydroSim`.
        package: String,
        /// The file to write (default: standard output).
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// List the missing descriptions, units and documentation; exit 1 when any.
        #[arg(long)]
        check: bool,
        #[command(flatten)]
        library: LibraryArgs,
    },
    /// Parse one file and print it.
    Parse {
        file: PathBuf,
        /// What to print: the syntax tree, or the file as hydrosim prints it back.
        #[arg(long, value_enum, default_value_t = Emit::Ast)]
        emit: Emit,
    },
}

/// Where classes come from.
#[derive(clap::Args)]
struct LibraryArgs {
    /// A directory of top-level packages, searched before `MODELICAPATH` and the built-in
    /// library (repeatable).
    #[arg(long = "lib", value_name = "DIR")]
    lib_dirs: Vec<PathBuf>,
}

impl LibraryArgs {
    fn options(&self) -> LibraryOptions {
        LibraryOptions {
            lib_dirs: self.lib_dirs.clone(),
            modelicapath: std::env::var_os("MODELICAPATH"),
        }
    }
}

#[derive(Clone, Copy, ValueEnum)]
enum FlatEmit {
    Flat,
    Blt,
}

#[derive(Clone, Copy, ValueEnum)]
enum Emit {
    Ast,
    Source,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let code = match cli.command {
        Command::Check { files, library } => check(&files, &library),
        Command::Parse { file, emit } => parse(&file, emit),
        Command::Explain { code, all } => explain(code.as_deref(), all),
        Command::Flatten {
            target,
            model,
            emit,
            library,
        } => flatten(&target, model.as_deref(), emit, &library),
        Command::Simulate { args, library } => simulate::simulate(&args, &library.options()),
        Command::Doc {
            package,
            output,
            check,
            library,
        } => hydrosim::docgen::cli::run(&package, output.as_deref(), check, &library.options()),
        Command::Sweep { args, library } => hydrosim::sweep::cli::sweep(&args, &library.options()),
        Command::Plot { args } => hydrosim::plot::cli::plot(&args),
    };
    ExitCode::from(code)
}

fn check(files: &[PathBuf], library: &LibraryArgs) -> u8 {
    let mut report = Report::new();
    let (mut models, mut failed) = (0, 0);
    for path in files {
        match report.check_file(path, &library.options()) {
            Ok(checked) => {
                models += checked.models;
                failed += checked.failed;
            }
            Err(e) => {
                eprintln!("error: cannot read `{}`: {}", e.path, e.reason);
                return USAGE_ERROR;
            }
        }
    }
    eprint!("{}", report.render());
    let errors = report.error_count();
    let files_text = plural(files.len(), "file");
    let models_text = plural(models, "model");
    if errors == 0 {
        eprintln!("checked {files_text} ({models_text} instantiated): no errors");
        OK
    } else {
        eprintln!(
            "checked {files_text} ({models_text}, {failed} with errors): {}",
            plural(errors, "error")
        );
        MODEL_ERROR
    }
}

fn plural(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

fn flatten(target: &str, model: Option<&str>, emit: FlatEmit, library: &LibraryArgs) -> u8 {
    let mut report = Report::new();
    let flat = report.flatten(target, model, &library.options());
    let text = match (&flat, emit) {
        (Some(model), FlatEmit::Flat) => Some(hydrosim::flat::print(model)),
        (Some(model), FlatEmit::Blt) => simulate::blt(&mut report, model),
        (None, _) => None,
    };
    eprint!("{}", report.render());
    match text {
        Some(text) => {
            print!("{text}");
            OK
        }
        None => MODEL_ERROR,
    }
}

fn explain(code: Option<&str>, all: bool) -> u8 {
    if all {
        print!("{}", catalogue::catalogue_markdown());
        return OK;
    }
    let code = code.unwrap_or_default();
    match catalogue::explain(code) {
        Some(entry) => {
            print!("{}", catalogue::render_explanation(entry));
            OK
        }
        None => {
            let known: Vec<&str> = catalogue::CATALOGUE.iter().map(|e| e.code).collect();
            eprintln!(
                "error: no error code `{code}`; known codes: {}",
                known.join(", ")
            );
            USAGE_ERROR
        }
    }
}

fn parse(file: &Path, emit: Emit) -> u8 {
    let mut report = Report::new();
    let parsed = match report.parse_file(file) {
        Ok(parsed) => parsed,
        Err(e) => {
            eprintln!("error: cannot read `{}`: {}", e.path, e.reason);
            return USAGE_ERROR;
        }
    };
    eprint!("{}", report.render());
    match (parsed, emit) {
        (Some(def), Emit::Ast) => println!("{def:#?}"),
        (Some(def), Emit::Source) => print!("{}", printer::print(&def)),
        (None, _) => return MODEL_ERROR,
    }
    OK
}
