//! `hydrosim sweep`: the full grid of one or more parameters, each point a simulation run in
//! parallel, with measures of each run (means, integrals, extremes, final values, over the
//! whole run or the last periods of a periodic steady state) written as one CSV row per
//! point. `grid` reads the axes, `measure` the measures, `check` checks both against the
//! model, `window` takes the statistics from a run's rows, `run` runs the points (`once`:
//! on one model compiled with the swept parameters tunable, `groups`: which points share
//! one), `table` writes the table, `cli` is the command.
//! Reads a model through the driver; writes the table and its units sidecar.

pub mod check;
pub mod cli;
pub mod grid;
pub mod groups;
pub mod measure;
pub mod once;
pub mod run;
pub mod table;
pub mod window;

pub use crate::output::split_header;
pub use check::{check_axes, check_measures};
pub use grid::{Axis, grid, parse_axis};
pub use groups::Compilation;
pub use measure::{Kind, Measure, parse_measure};
pub use run::{Plan, PointResult, run_points};
