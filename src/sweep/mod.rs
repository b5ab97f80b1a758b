//! `hydrosim sweep`: the full grid of one or more parameters, each point a simulation run in
//! parallel, with measures of each run (means, integrals, extremes, final values, over the
//! whole run or the last periods of a periodic steady state) written as one CSV row per
//! point. `grid` reads the axes, `measure` the measures, `window` takes the statistics from
//! a run's rows, `run` runs the points, `table` writes the table, `cli` is the command.
//! Reads a model through the driver; writes the table and its units sidecar.

pub mod cli;
pub mod grid;
pub mod measure;
pub mod run;
pub mod table;
pub mod window;

pub use crate::output::split_header;
pub use grid::{Axis, grid, parse_axis};
pub use measure::{Kind, Measure, parse_measure};
pub use run::{Plan, PointResult, RunOptions, check_axes, check_measures, run_points};
