//! The statistics of result variables over a window at the end of a run, taken from the CSV
//! rows as the simulation writes them (a [`std::io::Write`] that reads its own input): the
//! integral by the trapezoidal rule (exact for a sampled periodic signal over whole periods),
//! minimum, maximum and final value. A window that starts between two rows starts at the
//! linear interpolation. Reads the rows; changes nothing.

use crate::output::split_header;
use std::io;

use super::measure::Kind;

/// Integral, extremes and last value of one variable from `from` on.
#[derive(Clone, Debug)]
struct Stats {
    integral: f64,
    min: f64,
    max: f64,
    last: f64,
    previous: Option<(f64, f64)>,
}

impl Stats {
    fn new() -> Stats {
        Stats {
            integral: 0.0,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            last: f64::NAN,
            previous: None,
        }
    }

    fn add(&mut self, from: f64, t: f64, v: f64) {
        if let Some((tp, vp)) = self.previous
            && t > from
        {
            let (a, va) = if tp < from {
                (from, vp + (v - vp) * (from - tp) / (t - tp))
            } else {
                (tp, vp)
            };
            self.extremes(va);
            self.integral += 0.5 * (va + v) * (t - a);
        }
        if t >= from {
            self.extremes(v);
            self.last = v;
        }
        self.previous = Some((t, v));
    }

    fn extremes(&mut self, v: f64) {
        self.min = self.min.min(v);
        self.max = self.max.max(v);
    }
}

/// Reads the CSV a run writes and keeps the statistics of the named columns.
pub struct WindowReader {
    from: f64,
    wanted: Vec<String>,
    /// Per wanted name, its column in the rows (known once the header is read).
    columns: Vec<usize>,
    stats: Vec<Stats>,
    pending: Vec<u8>,
    header_read: bool,
    first_time: Option<f64>,
    last_time: f64,
    bad_row: Option<String>,
}

impl WindowReader {
    /// Statistics of `wanted` over `t >= from` (`f64::NEG_INFINITY`: the whole run).
    pub fn new(from: f64, wanted: Vec<String>) -> WindowReader {
        WindowReader {
            from,
            stats: vec![Stats::new(); wanted.len()],
            columns: Vec::new(),
            wanted,
            pending: Vec::new(),
            header_read: false,
            first_time: None,
            last_time: f64::NAN,
            bad_row: None,
        }
    }

    /// `kind` of the wanted variable `index`; NaN when no row fell in the window.
    pub fn value(&self, index: usize, kind: Kind) -> f64 {
        let s = &self.stats[index];
        let start = self.first_time.map_or(f64::NAN, |t| t.max(self.from));
        let span = self.last_time - start;
        match kind {
            Kind::Integral => s.integral,
            Kind::Mean if span > 0.0 => s.integral / span,
            Kind::Mean => s.last,
            Kind::Min => s.min,
            Kind::Max => s.max,
            Kind::Final => s.last,
        }
    }

    /// A row that could not be read (a bug upstream: the CSV is hydrosim's own).
    pub fn bad_row(&self) -> Option<&str> {
        self.bad_row.as_deref()
    }

    fn line(&mut self, line: &str) {
        if !self.header_read {
            self.header_read = true;
            let names = split_header(line);
            self.columns = (self.wanted.iter())
                .map(|w| names.iter().position(|n| n == w).unwrap_or(usize::MAX))
                .collect();
            return;
        }
        let values: Result<Vec<f64>, _> = line.split(',').map(str::parse::<f64>).collect();
        let Ok(values) = values else {
            self.bad_row.get_or_insert_with(|| line.to_string());
            return;
        };
        let t = values[0];
        self.first_time.get_or_insert(t);
        if t >= self.from {
            self.last_time = t;
        }
        for (k, &c) in self.columns.iter().enumerate() {
            let v = values.get(c).copied().unwrap_or(f64::NAN);
            self.stats[k].add(self.from, t, v);
        }
    }
}

impl io::Write for WindowReader {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        self.pending.extend_from_slice(bytes);
        while let Some(end) = self.pending.iter().position(|&b| b == b'\n') {
            let line: Vec<u8> = self.pending.drain(..=end).collect();
            let text = String::from_utf8_lossy(&line[..end]).into_owned();
            self.line(text.trim_end_matches('\r'));
        }
        Ok(bytes.len())
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn read(from: f64, csv: &str) -> WindowReader {
        let mut r = WindowReader::new(from, vec!["x".into()]);
        r.write_all(csv.as_bytes()).unwrap();
        r
    }

    #[test]
    fn whole_run_statistics_of_a_ramp() {
        let r = read(f64::NEG_INFINITY, "time,y,x\n0,9,0\n1,9,1\n2,9,2\n");
        assert_eq!(r.value(0, Kind::Integral), 2.0);
        assert_eq!(r.value(0, Kind::Mean), 1.0);
        assert_eq!((r.value(0, Kind::Min), r.value(0, Kind::Max)), (0.0, 2.0));
        assert_eq!(r.value(0, Kind::Final), 2.0);
    }

    #[test]
    fn a_window_between_rows_starts_at_the_interpolated_value() {
        // x = t on 0..2, window from 0.5: integral of t over 0.5..2 = 1.875.
        let r = read(0.5, "time,x\n0,0\n1,1\n2,2\n");
        assert_eq!(r.value(0, Kind::Integral), 1.875);
        assert_eq!(r.value(0, Kind::Mean), 1.25);
        assert_eq!(r.value(0, Kind::Min), 0.5);
    }

    #[test]
    fn quoted_header_names() {
        assert_eq!(
            split_header("time,\"p[1,2]\",q"),
            vec!["time", "p[1,2]", "q"]
        );
    }
}
