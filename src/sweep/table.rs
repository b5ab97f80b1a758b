//! The sweep's result table: one CSV row per point, in grid order, with the parameter
//! values, the measures, `status` (`ok` or `failed`), the error of a failed point and the
//! point's wall time in seconds (left out with `--no-timing`, so two sweeps can be compared
//! byte for byte), and the units sidecar of its columns. Reads the results; writes text.

use super::measure::{Kind, Measure};
use super::run::{Plan, PointResult};
use crate::output::quote;
use crate::plot::units::{Role, Units};

/// The CSV text of the sweep.
pub fn csv(plan: &Plan, results: &[PointResult], timing: bool) -> String {
    let mut header = vec!["point".to_string()];
    header.extend(plan.axes.iter().map(|a| quote(&a.name)));
    header.extend(plan.measures.iter().map(|m| quote(&m.name)));
    header.extend(["status".to_string(), "error".to_string()]);
    if timing {
        header.push("wall_s".into());
    }
    let mut out = header.join(",") + "\n";
    for (index, r) in results.iter().enumerate() {
        let mut row = vec![index.to_string()];
        row.extend(r.values.iter().map(|x| format!("{x:?}")));
        if r.error.is_some() {
            row.extend(plan.measures.iter().map(|_| String::new()));
        } else {
            row.extend(r.measures.iter().map(|x| format!("{x:?}")));
        }
        let (status, error) = match &r.error {
            Some(e) => ("failed", quote(&e.replace(['\n', '\r'], " "))),
            None => ("ok", String::new()),
        };
        row.extend([status.to_string(), error]);
        if timing {
            row.push(format!("{:.6}", r.wall.as_secs_f64()));
        }
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

/// The units of the table's columns: parameters and measures of one call take the unit of
/// their variable (an integral's is multiplied by s).
pub fn units(plan: &Plan) -> Units {
    let model = Units::of_model(&plan.flat);
    let mut units = Units::default();
    for axis in &plan.axes {
        units.add(
            &axis.name,
            model.unit(&axis.name).unwrap_or(""),
            Role::Parameter,
        );
    }
    for m in &plan.measures {
        units.add(&m.name, &measure_unit(m, &model), Role::Measure);
    }
    if !plan.measures.is_empty() || !plan.axes.is_empty() {
        units.add("wall_s", "s", Role::Measure);
    }
    units
}

fn measure_unit(m: &Measure, model: &Units) -> String {
    let Some((kind, name)) = m.single_call() else {
        return String::new();
    };
    let unit = model.unit(name).unwrap_or("");
    match kind {
        Kind::Integral => integrated(unit),
        _ => unit.to_string(),
    }
}

/// The unit of the time integral: `m3/s` -> `m3`, `Pa` -> `Pa.s`, none -> `s`.
fn integrated(unit: &str) -> String {
    if unit.is_empty() {
        "s".into()
    } else if let Some(rate) = unit.strip_suffix("/s") {
        rate.to_string()
    } else {
        format!("{unit}.s")
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn integrals_multiply_the_unit_by_seconds() {
        assert_eq!(super::integrated("m3/s"), "m3");
        assert_eq!(super::integrated("W"), "W.s");
        assert_eq!(super::integrated(""), "s");
    }
}
