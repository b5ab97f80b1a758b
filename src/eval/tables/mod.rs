//! The Modelica Standard Library's table look-ups (`ModelicaStandardTables`), natively in Rust.
//!
//! Reads tables given in the model (a matrix, the columns to interpolate, the smoothness
//! and extrapolation options, for time tables the start and shift times and the time-event
//! option) and computes what the MSL's C functions compute: interpolated values, their exact
//! derivatives, the abscissa range and a time table's next time event. Changes nothing;
//! tables live in a process-wide [`store`], addressed by the integer handle that stands for
//! the MSL's external object. `external` maps the C functions' names onto these.
//!
//! The interpolation follows the documentation of `Modelica.Blocks.Tables.CombiTable1Dv`,
//! `CombiTable2Ds` and `Modelica.Blocks.Sources.CombiTimeTable`: linear segments, constant
//! segments (the value of the previous abscissa point), cubic Hermite splines whose slopes
//! are Akima's (1970), Fritsch-Butland's (1984) or Steffen's (1990); extrapolation holding the
//! last point, continuing the last two points (a spline continues with its end slope),
//! periodic, or an error naming the value.

pub(crate) mod external;
mod hermite;
pub(crate) mod object;
mod one_d;
pub(crate) mod store;
mod time_table;
mod two_d;

#[cfg(test)]
mod tests;

pub use one_d::Table1D;
pub use time_table::TimeTable;
pub use two_d::Table2D;

/// How table points are joined (`Modelica.Blocks.Types.Smoothness`, in its order).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Smoothness {
    LinearSegments,
    ContinuousDerivative,
    ConstantSegments,
    MonotoneContinuousDerivative1,
    MonotoneContinuousDerivative2,
}

impl Smoothness {
    /// The enumeration's ordinal as the C functions receive it (1-based).
    pub fn from_ordinal(k: i64) -> Result<Smoothness, String> {
        Ok(match k {
            1 => Smoothness::LinearSegments,
            2 => Smoothness::ContinuousDerivative,
            3 => Smoothness::ConstantSegments,
            4 => Smoothness::MonotoneContinuousDerivative1,
            5 => Smoothness::MonotoneContinuousDerivative2,
            6 => return Err("smoothness ModifiedContinuousDerivative is not supported yet".into()),
            _ => return Err(format!("unknown smoothness {k} (1 to 5 expected)")),
        })
    }

    fn is_spline(self) -> bool {
        !matches!(
            self,
            Smoothness::LinearSegments | Smoothness::ConstantSegments
        )
    }
}

/// What happens outside the abscissa range (`Modelica.Blocks.Types.Extrapolation`, its
/// literals).
#[allow(clippy::enum_variant_names)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Extrapolation {
    HoldLastPoint,
    LastTwoPoints,
    Periodic,
    NoExtrapolation,
}

impl Extrapolation {
    pub fn from_ordinal(k: i64) -> Result<Extrapolation, String> {
        Ok(match k {
            1 => Extrapolation::HoldLastPoint,
            2 => Extrapolation::LastTwoPoints,
            3 => Extrapolation::Periodic,
            4 => Extrapolation::NoExtrapolation,
            _ => return Err(format!("unknown extrapolation {k} (1 to 4 expected)")),
        })
    }
}

/// A table matrix, row by row, as the model gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrix {
    pub rows: usize,
    pub cols: usize,
    pub data: Vec<f64>,
}

impl Matrix {
    pub fn new(rows: usize, cols: usize, data: Vec<f64>) -> Matrix {
        Matrix { rows, cols, data }
    }

    /// Element (i, j), 0-based.
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.cols + j]
    }

    /// Column j, 0-based.
    pub fn column(&self, j: usize) -> Vec<f64> {
        (0..self.rows).map(|i| self.at(i, j)).collect()
    }
}

/// Where `u` lies relative to the abscissae `x` (at least one point).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Place {
    Left,
    Inside,
    Right,
}

fn place(x: &[f64], u: f64) -> Place {
    if u < x[0] {
        Place::Left
    } else if u > x[x.len() - 1] {
        Place::Right
    } else {
        Place::Inside
    }
}

/// `u` moved into `[x0, x1)` by whole periods `x1 - x0`.
fn wrap(u: f64, x0: f64, x1: f64) -> f64 {
    let period = x1 - x0;
    if period <= 0.0 {
        return x0;
    }
    let w = u - period * ((u - x0) / period).floor();
    if w >= x1 { x0 } else { w.max(x0) }
}

/// The error of `NoExtrapolation` outside the range.
fn outside(what: &str, u: f64, lo: f64, hi: f64) -> String {
    format!(
        "extrapolation error: {what} = {u} is outside the table's range [{lo}, {hi}] \
         (extrapolation = NoExtrapolation)"
    )
}

/// Checks that abscissae increase (strictly, or allowing repeats for jumps).
fn check_abscissae(x: &[f64], what: &str, strict: bool) -> Result<(), String> {
    for (k, w) in x.windows(2).enumerate() {
        let bad = if strict { w[0] >= w[1] } else { w[0] > w[1] };
        if bad || w[0].is_nan() || w[1].is_nan() {
            let order = if strict {
                "strictly increasing"
            } else {
                "increasing"
            };
            return Err(format!(
                "the {what} must be {order}, but entry {} (= {}) is followed by {} (= {})",
                k + 1,
                w[0],
                k + 2,
                w[1]
            ));
        }
    }
    Ok(())
}
