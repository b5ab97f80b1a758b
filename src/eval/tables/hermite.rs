//! Cubic Hermite interpolation between table points, and the point slopes of the three
//! spline kinds. Reads abscissae and ordinates; changes nothing.

use super::Smoothness;

/// The slope at every point for a spline smoothness (at least two points, strictly
/// increasing abscissae). Two points give the straight line.
pub(super) fn slopes(kind: Smoothness, x: &[f64], y: &[f64]) -> Vec<f64> {
    let m: Vec<f64> = x
        .windows(2)
        .zip(y.windows(2))
        .map(|(xs, ys)| (ys[1] - ys[0]) / (xs[1] - xs[0]))
        .collect();
    if m.len() == 1 {
        return vec![m[0], m[0]];
    }
    match kind {
        Smoothness::MonotoneContinuousDerivative1 => fritsch_butland(x, &m),
        Smoothness::MonotoneContinuousDerivative2 => steffen(x, &m),
        _ => akima(&m),
    }
}

/// Akima (1970): the slope at point i weights the neighbouring secants by the change of
/// the secants beyond them; two secants are added at each end by linear continuation of
/// the secants (`m[-1] = 2 m[0] - m[1]`, `m[-2] = 3 m[0] - 2 m[1]`).
fn akima(m: &[f64]) -> Vec<f64> {
    let n = m.len();
    let mut d = Vec::with_capacity(n + 4);
    d.push(3.0 * m[0] - 2.0 * m[1]);
    d.push(2.0 * m[0] - m[1]);
    d.extend_from_slice(m);
    d.push(2.0 * m[n - 1] - m[n - 2]);
    d.push(3.0 * m[n - 1] - 2.0 * m[n - 2]);
    (0..=n)
        .map(|i| {
            // Secants left and right of point i are d[i + 1] and d[i + 2].
            let w_left = (d[i + 3] - d[i + 2]).abs();
            let w_right = (d[i + 1] - d[i]).abs();
            if w_left + w_right > 0.0 {
                (w_left * d[i + 1] + w_right * d[i + 2]) / (w_left + w_right)
            } else {
                0.5 * (d[i + 1] + d[i + 2])
            }
        })
        .collect()
}

/// Fritsch and Butland (1984): zero at a local extremum, else a weighted harmonic mean of
/// the two secants; the end points take their secant.
fn fritsch_butland(x: &[f64], m: &[f64]) -> Vec<f64> {
    let n = m.len();
    let mut s = vec![m[0]];
    for i in 1..n {
        let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
        s.push(if m[i - 1] * m[i] <= 0.0 {
            0.0
        } else {
            3.0 * (h0 + h1) / ((h0 + 2.0 * h1) / m[i - 1] + (h1 + 2.0 * h0) / m[i])
        });
    }
    s.push(m[n - 1]);
    s
}

/// Steffen (1990): the slope of the parabola through three points, limited to keep the
/// interpolant monotone; the end points take their secant.
fn steffen(x: &[f64], m: &[f64]) -> Vec<f64> {
    let n = m.len();
    let mut s = vec![m[0]];
    for i in 1..n {
        let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
        let p = (m[i - 1] * h1 + m[i] * h0) / (h0 + h1);
        let limit = m[i - 1].abs().min(m[i].abs()).min(0.5 * p.abs());
        s.push((m[i - 1].signum() + m[i].signum()) * limit);
    }
    s.push(m[n - 1]);
    s
}

/// One interval of a cubic Hermite spline: ends `(x0, y0, s0)` and `(x1, y1, s1)`.
pub(super) struct Segment {
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
    pub s0: f64,
    pub s1: f64,
}

impl Segment {
    /// The cubic's value and slope at `u`.
    pub(super) fn eval(&self, u: f64) -> (f64, f64) {
        let h = self.x1 - self.x0;
        let t = (u - self.x0) / h;
        let (t2, t3) = (t * t, t * t * t);
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        let y = h00 * self.y0 + h10 * h * self.s0 + h01 * self.y1 + h11 * h * self.s1;
        let d00 = (6.0 * t2 - 6.0 * t) / h;
        let d10 = 3.0 * t2 - 4.0 * t + 1.0;
        let d01 = (-6.0 * t2 + 6.0 * t) / h;
        let d11 = 3.0 * t2 - 2.0 * t;
        let dy = d00 * self.y0 + d10 * self.s0 + d01 * self.y1 + d11 * self.s1;
        (y, dy)
    }
}
