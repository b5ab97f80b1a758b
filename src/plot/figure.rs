//! What a figure shows, decided from the table before anything is drawn: the x column, one
//! panel per unit (variables of one unit share an axis), one curve per variable, and for a
//! sweep one curve per value of the second parameter (characteristic curves over the first).
//! Axis labels carry the units. Reads the table and the units; changes nothing.

use super::table::Table;
use super::units::{Role, Units};
use crate::diagnostics::ToolError;

/// The columns asked for.
#[derive(Clone, Debug, Default)]
pub struct Request {
    pub vars: Vec<String>,
    /// Default: `time`, or a sweep's first parameter.
    pub x: Option<String>,
    /// One curve per value of this column (default: a sweep's second parameter).
    pub by: Option<String>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    pub y_label: String,
    pub series: Vec<Series>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub panels: Vec<Panel>,
    /// Mark the points (a sweep's points are few and each one a run).
    pub markers: bool,
}

/// `name [unit]`, or the name alone.
pub fn labelled(name: &str, units: &Units) -> String {
    match units.unit(name) {
        Some(u) => format!("{name} [{u}]"),
        None => name.to_string(),
    }
}

pub fn figure(
    table: &Table,
    units: &Units,
    request: &Request,
    title: &str,
) -> Result<Figure, ToolError> {
    let parameters = sweep_parameters(table, units);
    let x = match &request.x {
        Some(x) => x.clone(),
        None if table.is_sweep() => parameters
            .first()
            .cloned()
            .unwrap_or(table.names[1].clone()),
        None => "time".to_string(),
    };
    let xi = table
        .column_index(&x)
        .ok_or_else(|| table.unknown(&x, "--x"))?;
    let by = match &request.by {
        Some(b) => Some(b.clone()),
        None => parameters.into_iter().find(|p| *p != x),
    };
    let by = match by {
        Some(b) => Some((
            table
                .column_index(&b)
                .ok_or_else(|| table.unknown(&b, "--by"))?,
            b,
        )),
        None => None,
    };
    let mut panels: Vec<(Option<String>, Vec<String>, Vec<Series>)> = Vec::new();
    for var in &request.vars {
        let vi = table
            .column_index(var)
            .ok_or_else(|| table.unknown(var, "--vars"))?;
        let series = curves(table, units, xi, vi, by.as_ref());
        if series.iter().all(|s| s.points.is_empty()) {
            let message =
                format!("--vars: the column `{var}` has no numbers to plot against `{x}`");
            return Err(ToolError::new("E0611", message));
        }
        let unit = units.unit(var).map(str::to_string);
        match panels.iter_mut().find(|(u, _, _)| *u == unit) {
            Some((_, names, s)) => {
                names.push(var.clone());
                s.extend(series);
            }
            None => panels.push((unit, vec![var.clone()], series)),
        }
    }
    let panels = panels.into_iter().map(|(unit, names, series)| Panel {
        y_label: match unit {
            Some(u) => format!("{} [{u}]", names.join(", ")),
            None => names.join(", "),
        },
        series,
    });
    Ok(Figure {
        title: title.to_string(),
        x_label: labelled(&x, units),
        panels: panels.collect(),
        markers: table.is_sweep(),
    })
}

/// The parameters of a sweep's table, in column order: from the sidecar's roles.
fn sweep_parameters(table: &Table, units: &Units) -> Vec<String> {
    if !table.is_sweep() {
        return Vec::new();
    }
    (table.names.iter())
        .filter(|n| units.role(n) == Some(Role::Parameter))
        .cloned()
        .collect()
}

/// The curves of one variable: one, or one per value of the `by` column (in order of first
/// appearance), points sorted by x; failed sweep points and empty cells are left out.
fn curves(
    table: &Table,
    units: &Units,
    xi: usize,
    vi: usize,
    by: Option<&(usize, String)>,
) -> Vec<Series> {
    let var = &table.names[vi];
    // (value of the `by` column, points), in order of first appearance.
    type Group = (Option<f64>, Vec<(f64, f64)>);
    let mut groups: Vec<Group> = Vec::new();
    for (r, row) in table.rows.iter().enumerate() {
        let (Some(x), Some(y)) = (row[xi], row[vi]) else {
            continue;
        };
        if !table.row_ok(r) || !x.is_finite() || !y.is_finite() {
            continue;
        }
        let key = by.and_then(|(bi, _)| row[*bi]);
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, points)) => points.push((x, y)),
            None => groups.push((key, vec![(x, y)])),
        }
    }
    (groups.into_iter())
        .map(|(key, mut points)| {
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            let label = match (key, by) {
                (Some(k), Some((_, name))) => {
                    let unit = units
                        .unit(name)
                        .map(|u| format!(" {u}"))
                        .unwrap_or_default();
                    format!("{var}, {name} = {}{unit}", short_number(k))
                }
                _ => var.clone(),
            };
            Series { label, points }
        })
        .collect()
}

/// A number as a tick label or in a legend: at most 4 significant digits, exponent form
/// for very large and very small magnitudes.
pub fn short_number(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        let text = format!("{x:.3e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        format!("{mantissa}e{exponent}")
    } else {
        let digits = (3 - a.log10().floor() as i32).max(0) as usize;
        let text = format!("{x:.digits$}");
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_numbers() {
        assert_eq!(short_number(6.34e6), "6.34e6");
        assert_eq!(short_number(0.25), "0.25");
        assert_eq!(short_number(1234.5678), "1235");
        assert_eq!(short_number(-2e-5), "-2e-5");
        assert_eq!(short_number(3.0), "3");
    }

    #[test]
    fn a_sweep_plots_one_curve_per_value_of_the_second_parameter() {
        let csv = "point,dp,rho,q,status,error\n0,1,800,1,ok,\n1,1,900,2,ok,\n2,2,800,3,ok,\n3,2,900,4,failed,x\n";
        let table = Table::parse(csv).unwrap();
        let mut units = Units::default();
        units.add("dp", "Pa", Role::Parameter);
        units.add("rho", "kg/m3", Role::Parameter);
        units.add("q", "m3/s", Role::Measure);
        let request = Request {
            vars: vec!["q".into()],
            ..Request::default()
        };
        let f = figure(&table, &units, &request, "t").unwrap();
        assert_eq!(f.x_label, "dp [Pa]");
        assert_eq!(f.panels[0].y_label, "q [m3/s]");
        let s = &f.panels[0].series;
        assert_eq!(s[0].label, "q, rho = 800 kg/m3");
        assert_eq!(s[0].points, vec![(1.0, 1.0), (2.0, 3.0)]);
        // The failed point is left out.
        assert_eq!(s[1].points, vec![(1.0, 2.0)]);
    }
}
