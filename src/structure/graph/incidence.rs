//! The bipartite incidence structure of a system: reads the variable ids each equation
//! contains (pushed by the caller, or parsed from an ASCII matrix in tests) and returns rows
//! (equation -> variables, in preference order) and their transpose (variable -> equations).

/// Equation/variable incidence over integer ids. Row `e` lists the variables equation `e`
/// contains, in preference order: the caller puts first the variables the equation can be
/// solved for explicitly, and every algorithm here that has a choice takes the earliest one.
/// A variable should appear at most once per row; duplicates are tolerated but waste work.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Incidence {
    pub n_vars: usize,
    pub rows: Vec<Vec<u32>>,
}

impl Incidence {
    /// An incidence with `n_vars` variables and no equations yet.
    pub fn new(n_vars: usize) -> Self {
        Incidence {
            n_vars,
            rows: Vec::new(),
        }
    }

    /// Number of equations (rows).
    pub fn n_eqs(&self) -> usize {
        self.rows.len()
    }

    /// Appends an equation and returns its id. Panics if a variable id is out of range,
    /// since that is a bug in the caller, not a property of the model.
    pub fn push_row(&mut self, vars: Vec<u32>) -> u32 {
        for &v in &vars {
            assert!(
                (v as usize) < self.n_vars,
                "variable {v} out of range ({} variables)",
                self.n_vars
            );
        }
        self.rows.push(vars);
        (self.rows.len() - 1) as u32
    }

    /// Adds a variable and returns its id.
    pub fn push_var(&mut self) -> u32 {
        self.n_vars += 1;
        (self.n_vars - 1) as u32
    }

    /// Variable -> equations containing it, each list ascending by equation id.
    pub fn transpose(&self) -> Vec<Vec<u32>> {
        let mut cols = vec![Vec::new(); self.n_vars];
        for (e, row) in self.rows.iter().enumerate() {
            for &v in row {
                cols[v as usize].push(e as u32);
            }
        }
        cols
    }

    /// Parses an ASCII incidence matrix, e.g.
    ///
    /// ```text
    ///       x y z
    ///   e0  * . *
    ///   e1  . 1 2
    /// ```
    ///
    /// The first non-blank line names the variables (names are only for the reader); every
    /// further line is an equation label followed by one cell per variable: `.` absent,
    /// `*` present, or a digit `1`..`9` giving the preference rank. Digits come first in the
    /// row, by rank; `*` entries follow in column order. Panics on malformed input (it is a
    /// test and debugging helper).
    pub fn from_ascii(text: &str) -> Self {
        Self::from_ascii_named(text).0
    }

    /// As [`Incidence::from_ascii`], also returning the variable and equation names.
    pub fn from_ascii_named(text: &str) -> (Self, Vec<String>, Vec<String>) {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().expect("ASCII incidence needs a header line");
        let var_names: Vec<String> = header.split_whitespace().map(str::to_string).collect();
        let mut inc = Incidence::new(var_names.len());
        let mut eq_names = Vec::new();
        for line in lines {
            let mut cells = line.split_whitespace();
            eq_names.push(cells.next().unwrap().to_string());
            let cells: Vec<&str> = cells.collect();
            assert_eq!(
                cells.len(),
                var_names.len(),
                "row `{line}`: wrong cell count"
            );
            inc.push_row(parse_row(&cells, line));
        }
        (inc, var_names, eq_names)
    }
}

/// One ASCII row -> variable list in preference order (ranked digits, then `*`).
fn parse_row(cells: &[&str], line: &str) -> Vec<u32> {
    let mut ranked: Vec<(u32, u32)> = Vec::new();
    for (col, cell) in cells.iter().enumerate() {
        let rank = match *cell {
            "." => continue,
            "*" => 10,
            d => d
                .parse::<u32>()
                .ok()
                .filter(|r| (1..=9).contains(r))
                .unwrap_or_else(|| panic!("row `{line}`: bad cell `{d}`")),
        };
        ranked.push((rank, col as u32));
    }
    // Stable sort: equal ranks keep column order.
    ranked.sort_by_key(|&(rank, _)| rank);
    ranked.into_iter().map(|(_, col)| col).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ascii_rows_in_preference_order() {
        let inc = Incidence::from_ascii(
            "
                  x y z
              e0  * . *
              e1  . 2 1
              e2  * 1 .
            ",
        );
        assert_eq!(inc.n_vars, 3);
        assert_eq!(inc.rows, vec![vec![0, 2], vec![2, 1], vec![1, 0]]);
    }

    #[test]
    fn transpose_lists_equations_ascending() {
        let inc = Incidence::from_ascii(
            "
                  x y z
              e0  * . *
              e1  . * .
              e2  * * .
            ",
        );
        assert_eq!(inc.transpose(), vec![vec![0, 2], vec![1, 2], vec![0]]);
    }

    #[test]
    fn push_row_returns_ids() {
        let mut inc = Incidence::new(2);
        assert_eq!(inc.push_row(vec![1]), 0);
        assert_eq!(inc.push_row(vec![0, 1]), 1);
        assert_eq!(inc.push_var(), 2);
        assert_eq!(inc.n_eqs(), 2);
    }

    #[test]
    #[should_panic(expected = "out of range")]
    fn push_row_rejects_unknown_variable() {
        Incidence::new(1).push_row(vec![1]);
    }
}
