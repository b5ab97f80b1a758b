//! `hydrosim plot` and `simulate --plot`: a results table (a run's or a sweep's CSV) drawn
//! as a PNG or SVG figure with named axes, units and a legend. `table` reads the CSV,
//! `units` the units sidecar, `figure` decides what is shown, `draw` draws it with
//! plotters (`png` writes its bitmap compactly), `cli` holds the commands. Reads results
//! files; writes figures and sidecars.

pub mod cli;
pub mod draw;
pub mod figure;
mod png;
pub mod table;
pub mod units;

pub use draw::{Format, draw, format_of};
pub use figure::{Figure, Request, figure};
pub use table::Table;
pub use units::{Role, Units};
