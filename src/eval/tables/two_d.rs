//! A 2-D table (`CombiTable2Ds`): `table[1, 2:end]` holds the `u2` grid, `table[2:end, 1]`
//! the `u1` grid, the rest the values. Bilinear or constant pieces; extrapolation per
//! direction as in 1-D. Reads the matrix and options; changes nothing.

use super::one_d::interval;
use super::{Extrapolation, Matrix, Place, Smoothness, check_abscissae, outside, place, wrap};

/// A 2-D table, ready to interpolate.
#[derive(Clone, Debug, PartialEq)]
pub struct Table2D {
    u1: Vec<f64>,
    u2: Vec<f64>,
    /// Values by (row of `u1`, column of `u2`), row by row.
    z: Vec<f64>,
    smoothness: Smoothness,
    extrapolation: Extrapolation,
}

/// The position along one grid direction: the interval and the fraction in it (outside
/// [0, 1] when extrapolating linearly).
struct Along {
    i: usize,
    t: f64,
    /// d t / d u (zero when the value is held constant in this direction).
    dt: f64,
}

impl Table2D {
    pub fn new(
        m: &Matrix,
        smoothness: Smoothness,
        extrapolation: Extrapolation,
    ) -> Result<Table2D, String> {
        if m.rows < 2 || m.cols < 2 {
            return Err(format!(
                "the 2-D table matrix ({} x {}) needs at least 2 rows and 2 columns",
                m.rows, m.cols
            ));
        }
        if smoothness.is_spline() {
            return Err(format!(
                "{smoothness:?} is not supported yet for 2-D tables"
            ));
        }
        let u1: Vec<f64> = (1..m.rows).map(|i| m.at(i, 0)).collect();
        let u2: Vec<f64> = (1..m.cols).map(|j| m.at(0, j)).collect();
        check_abscissae(&u1, "u1 grid (first column)", true)?;
        check_abscissae(&u2, "u2 grid (first row)", true)?;
        let z = (1..m.rows)
            .flat_map(|i| (1..m.cols).map(move |j| (i, j)))
            .map(|(i, j)| m.at(i, j))
            .collect();
        Ok(Table2D {
            u1,
            u2,
            z,
            smoothness,
            extrapolation,
        })
    }

    pub fn minimum_abscissa(&self) -> [f64; 2] {
        [self.u1[0], self.u2[0]]
    }

    pub fn maximum_abscissa(&self) -> [f64; 2] {
        [self.u1[self.u1.len() - 1], self.u2[self.u2.len() - 1]]
    }

    pub fn value(&self, u1: f64, u2: f64) -> Result<f64, String> {
        self.value_and_gradient(u1, u2).map(|(z, _)| z)
    }

    /// `dz/du1 * der_u1 + dz/du2 * der_u2`.
    pub fn derivative(&self, u1: f64, u2: f64, der_u1: f64, der_u2: f64) -> Result<f64, String> {
        let (_, [g1, g2]) = self.value_and_gradient(u1, u2)?;
        Ok(g1 * der_u1 + g2 * der_u2)
    }

    fn value_and_gradient(&self, u1: f64, u2: f64) -> Result<(f64, [f64; 2]), String> {
        let a = self.along(&self.u1, u1, "u1")?;
        let b = self.along(&self.u2, u2, "u2")?;
        let n2 = self.u2.len();
        let at = |i: usize, j: usize| self.z[i * n2 + j];
        let (i1, j1) = ((a.i + 1).min(self.u1.len() - 1), (b.i + 1).min(n2 - 1));
        let (z00, z01, z10, z11) = (at(a.i, b.i), at(a.i, j1), at(i1, b.i), at(i1, j1));
        let z = z00 * (1.0 - a.t) * (1.0 - b.t)
            + z10 * a.t * (1.0 - b.t)
            + z01 * (1.0 - a.t) * b.t
            + z11 * a.t * b.t;
        let dz_da = (z10 - z00) * (1.0 - b.t) + (z11 - z01) * b.t;
        let dz_db = (z01 - z00) * (1.0 - a.t) + (z11 - z10) * a.t;
        Ok((z, [dz_da * a.dt, dz_db * b.dt]))
    }

    /// Where `u` lies along `grid`, with this table's extrapolation and smoothness.
    fn along(&self, grid: &[f64], u: f64, name: &str) -> Result<Along, String> {
        let n = grid.len();
        if n == 1 {
            return Ok(Along {
                i: 0,
                t: 0.0,
                dt: 0.0,
            });
        }
        let (lo, hi) = (grid[0], grid[n - 1]);
        let (u, held) = match (place(grid, u), self.extrapolation) {
            (Place::Inside, _) => (u, false),
            (_, Extrapolation::Periodic) => (wrap(u, lo, hi), false),
            (_, Extrapolation::NoExtrapolation) => {
                return Err(outside(&format!("the abscissa {name}"), u, lo, hi));
            }
            (_, Extrapolation::HoldLastPoint) => (u.clamp(lo, hi), true),
            (_, Extrapolation::LastTwoPoints) => (u, false),
        };
        let i = if u < lo { 0 } else { interval(grid, u.min(hi)) };
        let h = grid[i + 1] - grid[i];
        if self.smoothness == Smoothness::ConstantSegments {
            let t = if u >= grid[i + 1] { 1.0 } else { 0.0 };
            return Ok(Along { i, t, dt: 0.0 });
        }
        let dt = if held { 0.0 } else { 1.0 / h };
        Ok(Along {
            i,
            t: (u - grid[i]) / h,
            dt,
        })
    }
}
