//! The grid of a sweep: `--param NAME=START:STOP:N` (N values from START to STOP, both
//! included) or `--param NAME=V1,V2,...` (the values listed), and the full grid of all axes,
//! the first axis varying slowest. Reads the argument text only.

use crate::diagnostics::ToolError;

/// The most points one sweep may have: a typo in N must not start a week of runs.
pub const MAX_POINTS: usize = 1_000_000;

/// One swept parameter and its values, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    pub name: String,
    pub values: Vec<f64>,
}

/// Parses `NAME=START:STOP:N` or `NAME=V1,V2,...`.
pub fn parse_axis(text: &str) -> Result<Axis, ToolError> {
    let bad = |why: &str| {
        ToolError::new("E0601", format!("--param `{text}`: {why}"))
            .with_note("write `--param NAME=START:STOP:N` (N values, both ends included) or `--param NAME=V1,V2,...`")
    };
    let (name, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected NAME=..."))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(bad("the parameter name is empty"));
    }
    let values = if range.contains(':') {
        linear_range(range).map_err(|why| bad(&why))?
    } else {
        listed_values(range).map_err(|why| bad(&why))?
    };
    Ok(Axis {
        name: name.to_string(),
        values,
    })
}

fn number(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(format!("`{}` is not a finite number", text.trim())),
    }
}

fn linear_range(range: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = range.split(':').collect();
    let [start, stop, n] = parts[..] else {
        return Err(format!(
            "`{range}` has {} parts; a range is START:STOP:N",
            parts.len()
        ));
    };
    let (start, stop) = (number(start)?, number(stop)?);
    let n: usize = n
        .trim()
        .parse()
        .map_err(|_| format!("the number of values `{}` is not a whole number", n.trim()))?;
    match n {
        0 => Err("the number of values is 0".into()),
        1 if start != stop => Err("one value from a range with START != STOP; use N >= 2".into()),
        _ if n > MAX_POINTS => Err(format!("{n} values; the limit is {MAX_POINTS}")),
        1 => Ok(vec![start]),
        // k/(n-1) computed each time (not accumulated): the last value is STOP exactly.
        _ => Ok((0..n)
            .map(|k| start + (stop - start) * (k as f64 / (n - 1) as f64))
            .collect()),
    }
}

fn listed_values(list: &str) -> Result<Vec<f64>, String> {
    if list.trim().is_empty() {
        return Err("no values".into());
    }
    list.split(',').map(number).collect()
}

/// Every point of the grid, as one value per axis; the first axis varies slowest.
pub fn grid(axes: &[Axis]) -> Result<Vec<Vec<f64>>, ToolError> {
    let total = axes
        .iter()
        .try_fold(1usize, |n, a| n.checked_mul(a.values.len()))
        .filter(|&n| n <= MAX_POINTS);
    let Some(total) = total else {
        return Err(ToolError::new(
            "E0601",
            format!("the grid has more than {MAX_POINTS} points"),
        ));
    };
    let mut points = Vec::with_capacity(total);
    for index in 0..total {
        let mut rest = index;
        let mut point = vec![0.0; axes.len()];
        for (k, axis) in axes.iter().enumerate().rev() {
            point[k] = axis.values[rest % axis.values.len()];
            rest /= axis.values.len();
        }
        points.push(point);
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_include_both_ends_and_lists_keep_their_order() {
        let a = parse_axis("dp = 0:1e5:5").unwrap();
        assert_eq!(a.name, "dp");
        assert_eq!(a.values, vec![0.0, 2.5e4, 5e4, 7.5e4, 1e5]);
        let b = parse_axis("k=3,1,2").unwrap();
        assert_eq!(b.values, vec![3.0, 1.0, 2.0]);
    }

    #[test]
    fn bad_ranges_are_errors_with_their_code() {
        for text in [
            "dp",
            "=1:2:3",
            "dp=1:2",
            "dp=a:2:3",
            "dp=1:2:0",
            "dp=1:2:x",
            "dp=",
            "dp=1:inf:2",
        ] {
            let e = parse_axis(text).unwrap_err();
            assert_eq!(e.code, "E0601", "{text}");
        }
    }

    #[test]
    fn the_grid_varies_the_first_axis_slowest() {
        let axes = [
            parse_axis("a=1,2").unwrap(),
            parse_axis("b=10,20,30").unwrap(),
        ];
        let g = grid(&axes).unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g[0], vec![1.0, 10.0]);
        assert_eq!(g[2], vec![1.0, 30.0]);
        assert_eq!(g[3], vec![2.0, 10.0]);
    }
}
