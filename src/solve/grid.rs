//! Time bookkeeping for the driver: the output grid (which rows are still due) and the
//! chattering guard (recent event instants). Pure arithmetic on times; no solver, no model.

use std::collections::VecDeque;

/// Grid points `start + k*interval` for `k = 0..n`, then exactly `stop`. Computed from `k`,
/// never accumulated, so the times are reproducible and the last one is `stop` itself.
pub(crate) struct OutputGrid {
    start: f64,
    stop: f64,
    interval: f64,
    /// Index of the last point (the one at `stop`).
    last: usize,
    next: usize,
    /// Times closer than this are the same instant.
    pub tol: f64,
}

impl OutputGrid {
    pub fn new(start: f64, stop: f64, interval: f64) -> Self {
        let ratio = (stop - start) / interval;
        // an interval that divides the span up to rounding must not add a sliver point
        let last = if (ratio - ratio.round()).abs() <= 1e-9 * ratio.max(1.0) {
            ratio.round()
        } else {
            ratio.ceil()
        };
        let scale = start.abs().max(stop.abs()).max(stop - start);
        let tol = 1e-12 * scale;
        Self {
            start,
            stop,
            interval,
            last: last.max(1.0) as usize,
            next: 0,
            tol,
        }
    }

    fn time(&self, k: usize) -> f64 {
        if k >= self.last {
            self.stop
        } else {
            self.start + k as f64 * self.interval
        }
    }

    /// The next grid time not yet written.
    pub fn peek(&self) -> Option<f64> {
        (self.next <= self.last).then(|| self.time(self.next))
    }

    pub fn advance(&mut self) {
        self.next += 1;
    }

    /// Skips grid points at `t` (within `tol`): the event rows there stand for them.
    pub fn skip_at(&mut self, t: f64) {
        while let Some(g) = self.peek() {
            if (g - t).abs() > self.tol {
                break;
            }
            self.advance();
        }
    }
}

/// Counts events in a sliding time window.
pub(crate) struct ChatterGuard {
    max: usize,
    pub window: f64,
    recent: VecDeque<(f64, Vec<usize>)>,
}

impl ChatterGuard {
    pub fn new(max: usize, window: f64) -> Self {
        Self {
            max,
            window,
            recent: VecDeque::new(),
        }
    }

    /// Records an event; returns the number of events in the window and the roots involved
    /// when that is more than allowed.
    pub fn record(&mut self, t: f64, roots: &[usize]) -> Option<(usize, Vec<usize>)> {
        self.recent.push_back((t, roots.to_vec()));
        while let Some(&(t0, _)) = self.recent.front() {
            if t - t0 <= self.window {
                break;
            }
            self.recent.pop_front();
        }
        if self.recent.len() <= self.max {
            return None;
        }
        let mut all: Vec<usize> = self.recent.iter().flat_map(|(_, r)| r.clone()).collect();
        all.sort_unstable();
        all.dedup();
        Some((self.recent.len(), all))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all(mut g: OutputGrid) -> Vec<f64> {
        let mut v = vec![];
        while let Some(t) = g.peek() {
            v.push(t);
            g.advance();
        }
        v
    }

    #[test]
    fn grid_ends_exactly_at_stop() {
        let v = all(OutputGrid::new(0.0, 1.0, 0.1));
        assert_eq!(v.len(), 11);
        assert_eq!(v[3], 3.0 * 0.1);
        assert_eq!(*v.last().unwrap(), 1.0);
    }

    #[test]
    fn grid_with_uneven_interval_adds_stop() {
        let v = all(OutputGrid::new(0.0, 1.0, 0.3));
        assert_eq!(v, vec![0.0, 0.3, 0.6, 0.8999999999999999, 1.0]);
    }

    #[test]
    fn chatter_guard_trips_after_max_events() {
        let mut g = ChatterGuard::new(3, 1e-6);
        for i in 0..3 {
            assert!(g.record(1.0 + i as f64 * 1e-9, &[i]).is_none());
        }
        assert_eq!(g.record(1.0 + 3e-9, &[7]), Some((4, vec![0, 1, 2, 7])));
        // far later: the window has emptied
        assert!(g.record(2.0, &[0]).is_none());
    }
}
