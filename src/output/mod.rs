//! Results: reads rows from the integrator and writes them as CSV as they come (so a run
//! that fails keeps everything computed so far), with the columns the user selected.

mod csv;
mod select;

pub use csv::{CsvSink, quote, split_header};
pub use select::{matches_glob, select_columns};
