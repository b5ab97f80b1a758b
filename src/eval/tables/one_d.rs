//! A 1-D table (`CombiTable1Ds`, `CombiTable1Dv`): the first column is the abscissa, the
//! chosen columns are interpolated. Reads the matrix and options; changes nothing.

use super::hermite::{self, Segment};
use super::{Extrapolation, Matrix, Place, Smoothness, check_abscissae, outside, place, wrap};

/// A 1-D table, ready to interpolate.
#[derive(Clone, Debug, PartialEq)]
pub struct Table1D {
    x: Vec<f64>,
    /// The ordinates of each chosen column, in the order of `columns`.
    y: Vec<Vec<f64>>,
    /// The spline slopes at the points, per chosen column (empty unless a spline).
    slopes: Vec<Vec<f64>>,
    smoothness: Smoothness,
    extrapolation: Extrapolation,
}

impl Table1D {
    /// Checks the matrix (at least one row, abscissae strictly increasing, columns in range).
    pub fn new(
        m: &Matrix,
        columns: &[i64],
        smoothness: Smoothness,
        extrapolation: Extrapolation,
    ) -> Result<Table1D, String> {
        if m.rows < 1 || m.cols < 2 {
            return Err(format!(
                "the table matrix ({} x {}) needs at least 1 row and 2 columns",
                m.rows, m.cols
            ));
        }
        let x = m.column(0);
        check_abscissae(&x, "abscissae (first column)", true)?;
        let y = chosen_columns(m, columns)?;
        let slopes = if smoothness.is_spline() && x.len() > 1 {
            y.iter()
                .map(|c| hermite::slopes(smoothness, &x, c))
                .collect()
        } else {
            Vec::new()
        };
        Ok(Table1D {
            x,
            y,
            slopes,
            smoothness,
            extrapolation,
        })
    }

    pub fn minimum_abscissa(&self) -> f64 {
        self.x[0]
    }

    pub fn maximum_abscissa(&self) -> f64 {
        self.x[self.x.len() - 1]
    }

    /// The value of chosen column `icol` (1-based, an index into `columns`) at `u`.
    pub fn value(&self, icol: i64, u: f64) -> Result<f64, String> {
        self.value_and_slope(icol, u).map(|(y, _)| y)
    }

    /// The derivative `dy/du * der_u` at `u`.
    pub fn derivative(&self, icol: i64, u: f64, der_u: f64) -> Result<f64, String> {
        self.value_and_slope(icol, u).map(|(_, s)| s * der_u)
    }

    fn value_and_slope(&self, icol: i64, u: f64) -> Result<(f64, f64), String> {
        let c = column_index(icol, self.y.len())?;
        let (x, y) = (&self.x, &self.y[c]);
        let n = x.len();
        if n == 1 {
            return Ok((y[0], 0.0));
        }
        let (lo, hi) = (x[0], x[n - 1]);
        match (place(x, u), self.extrapolation) {
            (Place::Inside, _) => Ok(self.inside(c, u)),
            (_, Extrapolation::Periodic) => Ok(self.inside(c, wrap(u, lo, hi))),
            (_, Extrapolation::NoExtrapolation) => Err(outside("the abscissa u", u, lo, hi)),
            (Place::Left, Extrapolation::HoldLastPoint) => Ok((y[0], 0.0)),
            (_, Extrapolation::HoldLastPoint) => Ok((y[n - 1], 0.0)),
            (Place::Left, _) => Ok(self.continued(c, 0, u)),
            (_, _) => Ok(self.continued(c, n - 1, u)),
        }
    }

    /// Inside `[x0, xn]`: the interval's linear, constant or cubic piece.
    fn inside(&self, c: usize, u: f64) -> (f64, f64) {
        let (x, y) = (&self.x, &self.y[c]);
        let i = interval(x, u);
        let (x0, x1, y0, y1) = (x[i], x[i + 1], y[i], y[i + 1]);
        match self.smoothness {
            Smoothness::LinearSegments => {
                let s = (y1 - y0) / (x1 - x0);
                (y0 + s * (u - x0), s)
            }
            Smoothness::ConstantSegments => (if u >= x1 { y1 } else { y0 }, 0.0),
            _ => {
                let s = &self.slopes[c];
                let (s0, s1) = (s[i], s[i + 1]);
                Segment {
                    x0,
                    x1,
                    y0,
                    y1,
                    s0,
                    s1,
                }
                .eval(u)
            }
        }
    }

    /// `LastTwoPoints` beyond end point `k`: the line through the two end points (a spline
    /// continues with its slope at the end point).
    fn continued(&self, c: usize, k: usize, u: f64) -> (f64, f64) {
        let (x, y) = (&self.x, &self.y[c]);
        let slope = if self.smoothness.is_spline() {
            self.slopes[c][k]
        } else {
            let j = if k == 0 { 1 } else { k - 1 };
            (y[j] - y[k]) / (x[j] - x[k])
        };
        (y[k] + slope * (u - x[k]), slope)
    }
}

/// The interval `i` with `x[i] <= u < x[i+1]` (the last interval for `u = x[n-1]`).
pub(super) fn interval(x: &[f64], u: f64) -> usize {
    let n = x.len();
    let i = x.partition_point(|&xi| xi <= u);
    i.clamp(1, n - 1) - 1
}

/// The ordinates of the chosen columns (1-based column numbers of the matrix, >= 2).
pub(super) fn chosen_columns(m: &Matrix, columns: &[i64]) -> Result<Vec<Vec<f64>>, String> {
    columns
        .iter()
        .map(|&c| {
            if c < 2 || c as usize > m.cols {
                Err(format!(
                    "the column number {c} is out of range for the table matrix ({} x {}): \
                     2 to {} expected",
                    m.rows, m.cols, m.cols
                ))
            } else {
                Ok(m.column(c as usize - 1))
            }
        })
        .collect()
}

/// A 1-based index into the chosen columns, checked.
pub(super) fn column_index(icol: i64, count: usize) -> Result<usize, String> {
    if icol < 1 || icol as usize > count {
        return Err(format!(
            "the output index {icol} is out of range: the table interpolates {count} column(s)"
        ));
    }
    Ok(icol as usize - 1)
}
