//! The result table of a run as the integration tests read it: the CSV header's names and
//! the rows, by column. Shared by the test files that simulate (included with `#[path]`);
//! each adds the views it needs in its own `impl` block.

#![allow(dead_code)]

pub struct Results {
    pub names: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl Results {
    /// The table of a CSV as hydrosim writes it: a header of names, then rows of numbers.
    pub fn from_csv(text: &str) -> Results {
        let mut lines = text.lines();
        let header = lines.next().expect("header");
        let names = header.split(',').map(str::to_string).collect();
        let rows = lines
            .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
            .collect();
        Results { names, rows }
    }

    /// Every value of column `name`, row by row.
    pub fn column(&self, name: &str) -> Vec<f64> {
        let i = self
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name}: {:?}", self.names));
        self.rows.iter().map(|r| r[i]).collect()
    }

    pub fn time(&self) -> Vec<f64> {
        self.column("time")
    }

    /// The row whose time is closest to `t`.
    pub fn row_at(&self, t: f64) -> usize {
        let time = self.time();
        (0..time.len())
            .min_by(|&a, &b| (time[a] - t).abs().total_cmp(&(time[b] - t).abs()))
            .unwrap()
    }

    /// The value of `name` in the last row.
    pub fn last(&self, name: &str) -> f64 {
        *self.column(name).last().expect("rows")
    }
}
