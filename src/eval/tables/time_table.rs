//! A time table (`CombiTimeTable`): the first column is time, shifted by `shiftTime`; the
//! output is zero before `startTime`. A time given twice is a jump: before the event at it
//! the value is the left limit, after it the right one (the caller's next event time says
//! which). Time events fall at the start time and at the table's points (all of them, or
//! only the jumps). Reads the matrix and options; changes nothing.

use super::hermite::{self, Segment};
use super::one_d::{chosen_columns, column_index, interval};
use super::{Extrapolation, Matrix, Smoothness, check_abscissae, outside};

/// Which table points are time events (`Modelica.Blocks.Types.TimeEvents`, its literals).
#[allow(clippy::enum_variant_names)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimeEvents {
    Always,
    AtDiscontinuities,
    NoTimeEvents,
}

impl TimeEvents {
    pub fn from_ordinal(k: i64) -> Result<TimeEvents, String> {
        Ok(match k {
            1 => TimeEvents::Always,
            2 => TimeEvents::AtDiscontinuities,
            3 => TimeEvents::NoTimeEvents,
            _ => return Err(format!("unknown time-event option {k} (1 to 3 expected)")),
        })
    }
}

/// The options of a time table besides its matrix.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeOptions {
    pub smoothness: Smoothness,
    pub extrapolation: Extrapolation,
    pub start_time: f64,
    pub shift_time: f64,
    pub time_events: TimeEvents,
}

/// A time table, ready to interpolate.
#[derive(Clone, Debug, PartialEq)]
pub struct TimeTable {
    x: Vec<f64>,
    y: Vec<Vec<f64>>,
    slopes: Vec<Vec<f64>>,
    options: TimeOptions,
    /// The table times (unshifted) that are events, increasing, without repeats.
    events: Vec<f64>,
}

impl TimeTable {
    pub fn new(m: &Matrix, columns: &[i64], options: TimeOptions) -> Result<TimeTable, String> {
        if m.rows < 1 || m.cols < 2 {
            return Err(format!(
                "the time table matrix ({} x {}) needs at least 1 row and 2 columns",
                m.rows, m.cols
            ));
        }
        let x = m.column(0);
        let spline = options.smoothness.is_spline();
        check_abscissae(&x, "times (first column)", spline)?;
        let y = chosen_columns(m, columns)?;
        let slopes = if spline && x.len() > 1 {
            y.iter()
                .map(|c| hermite::slopes(options.smoothness, &x, c))
                .collect()
        } else {
            Vec::new()
        };
        let events = event_points(&x, options.time_events);
        Ok(TimeTable {
            x,
            y,
            slopes,
            options,
            events,
        })
    }

    pub fn minimum_time(&self) -> f64 {
        self.x[0]
    }

    pub fn maximum_time(&self) -> f64 {
        self.x[self.x.len() - 1]
    }

    /// Column `icol` at time `t`; `next_event` is the caller's next time event (at or after
    /// it, the left limit is taken).
    pub fn value(&self, icol: i64, t: f64, next_event: f64) -> Result<f64, String> {
        self.value_and_slope(icol, t, next_event).map(|(y, _)| y)
    }

    /// `dy/dt * der_t` at time `t`.
    pub fn derivative(
        &self,
        icol: i64,
        t: f64,
        next_event: f64,
        der_t: f64,
    ) -> Result<f64, String> {
        self.value_and_slope(icol, t, next_event)
            .map(|(_, s)| s * der_t)
    }

    /// The first time event after `t` (`f64::MAX` if there is none).
    pub fn next_event(&self, t: f64) -> f64 {
        let o = &self.options;
        if t < o.start_time {
            return o.start_time;
        }
        let tau = t - o.shift_time;
        let (lo, hi) = (self.minimum_time(), self.maximum_time());
        if o.extrapolation != Extrapolation::Periodic || hi <= lo {
            let p = self.events.iter().find(|&&p| p > tau);
            return p.map_or(f64::MAX, |p| p + o.shift_time);
        }
        let period = hi - lo;
        let j = ((tau - lo) / period).floor();
        for k in [j, j + 1.0] {
            let in_period = self.events.iter().filter(|&&p| p < hi);
            if let Some(p) = in_period.map(|p| p + k * period).find(|&p| p > tau) {
                return p + o.shift_time;
            }
        }
        f64::MAX
    }

    fn value_and_slope(&self, icol: i64, t: f64, next: f64) -> Result<(f64, f64), String> {
        let c = column_index(icol, self.y.len())?;
        if t < self.options.start_time {
            return Ok((0.0, 0.0));
        }
        let (x, y) = (&self.x, &self.y[c]);
        let n = x.len();
        if n == 1 {
            return Ok((y[0], 0.0));
        }
        let tau = t - self.options.shift_time;
        let left = t >= next;
        let (lo, hi) = (x[0], x[n - 1]);
        match self.options.extrapolation {
            _ if tau >= lo && tau <= hi => Ok(self.inside(c, tau, left)),
            Extrapolation::Periodic => Ok(self.periodic(c, tau, left)),
            Extrapolation::NoExtrapolation => Err(outside("the table time", tau, lo, hi)),
            Extrapolation::HoldLastPoint if tau < lo => Ok((y[0], 0.0)),
            Extrapolation::HoldLastPoint => Ok((y[n - 1], 0.0)),
            Extrapolation::LastTwoPoints => Ok(self.continued(c, tau)),
        }
    }

    /// Periodic: `tau` moved into the first period; the left limit at a period's end is
    /// the table's end from the left.
    fn periodic(&self, c: usize, tau: f64, left: bool) -> (f64, f64) {
        let (lo, hi) = (self.minimum_time(), self.maximum_time());
        let period = hi - lo;
        let mut w = tau - period * ((tau - lo) / period).floor();
        if w >= hi {
            w = lo;
        }
        if left && w <= lo {
            return self.inside(c, hi, true);
        }
        self.inside(c, w.max(lo), left)
    }

    fn inside(&self, c: usize, tau: f64, left: bool) -> (f64, f64) {
        let (x, y) = (&self.x, &self.y[c]);
        let n = x.len();
        let i = if left {
            x.partition_point(|&xi| xi < tau).clamp(1, n - 1) - 1
        } else {
            interval(x, tau)
        };
        let (x0, x1, y0, y1) = (x[i], x[i + 1], y[i], y[i + 1]);
        if x1 <= x0 {
            return (if left { y0 } else { y1 }, 0.0);
        }
        match self.options.smoothness {
            Smoothness::LinearSegments => {
                let s = (y1 - y0) / (x1 - x0);
                (y0 + s * (tau - x0), s)
            }
            Smoothness::ConstantSegments => (if !left && tau >= x1 { y1 } else { y0 }, 0.0),
            _ => {
                let (s0, s1) = (self.slopes[c][i], self.slopes[c][i + 1]);
                Segment {
                    x0,
                    x1,
                    y0,
                    y1,
                    s0,
                    s1,
                }
                .eval(tau)
            }
        }
    }

    /// `LastTwoPoints`: the line through the two end points (a spline's end slope); a jump
    /// at the end (two equal times) holds the value.
    fn continued(&self, c: usize, tau: f64) -> (f64, f64) {
        let (x, y) = (&self.x, &self.y[c]);
        let n = x.len();
        let (k, j) = if tau < x[0] { (0, 1) } else { (n - 1, n - 2) };
        let slope = if self.options.smoothness.is_spline() {
            self.slopes[c][k]
        } else if x[j] != x[k] {
            (y[j] - y[k]) / (x[j] - x[k])
        } else {
            0.0
        };
        (y[k] + slope * (tau - x[k]), slope)
    }
}

/// The table times that are events: every distinct time (`Always`), the repeated ones
/// (`AtDiscontinuities`) or none.
fn event_points(x: &[f64], kind: TimeEvents) -> Vec<f64> {
    let mut points: Vec<f64> = match kind {
        TimeEvents::Always => x.to_vec(),
        TimeEvents::AtDiscontinuities => x
            .windows(2)
            .filter(|w| w[0] == w[1])
            .map(|w| w[0])
            .collect(),
        TimeEvents::NoTimeEvents => Vec::new(),
    };
    points.dedup();
    points
}
