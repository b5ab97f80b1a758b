//! Units of result columns, for axis labels: taken from the model's `unit` attributes and
//! kept beside a results file in a small sidecar, `NAME.units.csv` next to `NAME.csv`, with
//! one row `name,unit,role` per column (role: variable, parameter or measure). `simulate
//! --out` and `sweep --out` write it; `plot` reads it when it is there. Reads the flat model
//! or the sidecar; writes only the sidecar.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::flat::{FlatModel, Variability};
use crate::output::quote;

/// What a column of a results table is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Variable,
    Parameter,
    Measure,
}

impl Role {
    fn word(self) -> &'static str {
        match self {
            Role::Variable => "variable",
            Role::Parameter => "parameter",
            Role::Measure => "measure",
        }
    }

    fn from_word(word: &str) -> Option<Role> {
        [Role::Variable, Role::Parameter, Role::Measure]
            .into_iter()
            .find(|r| r.word() == word)
    }
}

/// Unit and role of each named column (in the order added; lookups by name).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Units {
    entries: Vec<(String, String, Role)>,
    index: BTreeMap<String, usize>,
}

impl Units {
    pub fn add(&mut self, name: &str, unit: &str, role: Role) {
        let entry = (name.to_string(), unit.to_string(), role);
        match self.index.get(name) {
            Some(&i) => self.entries[i] = entry,
            None => {
                self.index.insert(name.to_string(), self.entries.len());
                self.entries.push(entry);
            }
        }
    }

    /// Every variable and parameter of the model, with its unit (empty if none), and `time`.
    pub fn of_model(flat: &FlatModel) -> Units {
        let mut units = Units::default();
        units.add("time", "s", Role::Variable);
        for v in &flat.variables {
            let role = match v.variability {
                Variability::Parameter | Variability::Constant => Role::Parameter,
                _ => Role::Variable,
            };
            units.add(&v.name, v.attributes.unit.as_deref().unwrap_or(""), role);
        }
        units
    }

    /// The unit of a column; `None` if unknown or dimensionless.
    pub fn unit(&self, name: &str) -> Option<&str> {
        let (_, unit, _) = &self.entries[*self.index.get(name)?];
        Some(unit.as_str()).filter(|u| !u.is_empty())
    }

    pub fn role(&self, name: &str) -> Option<Role> {
        self.index.get(name).map(|&i| self.entries[i].2)
    }

    /// Only the named columns (the sidecar of a table lists its own columns).
    pub fn restricted_to(&self, names: &[String]) -> Units {
        let mut out = Units::default();
        for name in names {
            if let Some(&i) = self.index.get(name) {
                let (n, u, r) = &self.entries[i];
                out.add(n, u, *r);
            }
        }
        out
    }

    pub fn to_csv(&self) -> String {
        let mut out = String::from("name,unit,role\n");
        for (name, unit, role) in &self.entries {
            out.push_str(&format!(
                "{},{},{}\n",
                quote(name),
                quote(unit),
                role.word()
            ));
        }
        out
    }

    /// The sidecar's text; rows that are not `name,unit,role` are skipped.
    pub fn from_csv(text: &str) -> Units {
        let mut units = Units::default();
        for line in text.lines().skip(1) {
            let fields = crate::output::split_header(line);
            if let [name, unit, role] = &fields[..]
                && let Some(role) = Role::from_word(role)
            {
                units.add(name, unit, role);
            }
        }
        units
    }

    pub fn write_sidecar(&self, results: &Path) -> std::io::Result<()> {
        std::fs::write(sidecar_path(results), self.to_csv())
    }

    /// The sidecar of a results file, if there is one.
    pub fn read_sidecar(results: &Path) -> Option<Units> {
        let text = std::fs::read_to_string(sidecar_path(results)).ok()?;
        Some(Units::from_csv(&text))
    }
}

/// `runs/a.csv` -> `runs/a.units.csv`.
pub fn sidecar_path(results: &Path) -> PathBuf {
    let stem = results.file_stem().unwrap_or_default().to_string_lossy();
    results.with_file_name(format!("{stem}.units.csv"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sidecar_round_trips() {
        let mut u = Units::default();
        u.add("time", "s", Role::Variable);
        u.add("p[1,2]", "Pa", Role::Variable);
        u.add("dp", "Pa", Role::Parameter);
        u.add("n", "", Role::Measure);
        let back = Units::from_csv(&u.to_csv());
        assert_eq!(back, u);
        assert_eq!(back.unit("p[1,2]"), Some("Pa"));
        assert_eq!(back.unit("n"), None);
        assert_eq!(back.role("dp"), Some(Role::Parameter));
        assert_eq!(
            sidecar_path(Path::new("r/a.csv")),
            Path::new("r/a.units.csv")
        );
    }
}
