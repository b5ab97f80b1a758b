//! Drawing a [`Figure`] with plotters, to PNG (bitmap backend) or SVG: panels stacked one
//! above the other, each with its curves, labelled axes and a legend. Text is drawn with
//! the DejaVu Sans font embedded in the binary (assets/fonts/), so no system font library
//! is needed. A PNG is drawn into memory and written by `png.rs` (small files). Reads the
//! figure; writes the image file.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::figure::{Figure, Panel, short_number};
use crate::diagnostics::ToolError;

static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Colours of the curves, in order (Tableau 10: distinct, readable on white).
const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The font is ours and valid (the tests draw with it).
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// The image format, from the file's extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Png,
    Svg,
}

pub fn format_of(path: &Path) -> Result<Format, ToolError> {
    let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase());
    match ext.as_deref() {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        _ => Err(ToolError::new(
            "E0612",
            format!("`{}`: a figure is written as .png or .svg", path.display()),
        )),
    }
}

/// Draws the figure into `path` (`size` in pixels, each panel an equal share of the height).
pub fn draw(figure: &Figure, path: &Path, size: (u32, u32)) -> Result<(), ToolError> {
    register_font();
    let failed =
        |e: String| ToolError::new("E0612", format!("cannot draw `{}`: {e}", path.display()));
    let format = format_of(path)?;
    if let Some(dir) = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty() && !d.is_dir())
    {
        return Err(failed(format!(
            "the directory `{}` does not exist",
            dir.display()
        )));
    }
    match format {
        Format::Png => {
            let mut rgb = vec![0u8; 3 * size.0 as usize * size.1 as usize];
            let drawn = {
                let root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
                render(figure, &root).and_then(|()| root.present().map_err(|e| e.to_string()))
            };
            drawn.and_then(|()| super::png::write_png(path, size, &rgb))
        }
        Format::Svg => {
            let root = SVGBackend::new(path, size).into_drawing_area();
            render(figure, &root).and_then(|()| root.present().map_err(|e| e.to_string()))
        }
    }
    .map_err(failed)
}

fn render<DB: DrawingBackend>(
    figure: &Figure,
    root: &DrawingArea<DB, Shift>,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let root = root
        .titled(&figure.title, ("sans-serif", 24))
        .map_err(|e| e.to_string())?;
    let areas = root.split_evenly((figure.panels.len().max(1), 1));
    let mut colour = 0;
    for (panel, area) in figure.panels.iter().zip(&areas) {
        panel_chart(figure, panel, area, &mut colour).map_err(|e| e.to_string())?;
    }
    Ok(())
}

type Drawn<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn panel_chart<DB: DrawingBackend>(
    figure: &Figure,
    panel: &Panel,
    area: &DrawingArea<DB, Shift>,
    colour: &mut usize,
) -> Drawn<DB> {
    let points = || panel.series.iter().flat_map(|s| s.points.iter());
    // Marked points get room at the ends, so the first and last marks are whole.
    let x_pad = if figure.markers { 0.02 } else { 0.0 };
    let (x0, x1) = padded(points().map(|p| p.0), x_pad);
    let (y0, y1) = padded(points().map(|p| p.1), 0.05);
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(84)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let (x_tick, y_tick) = (tick_format(x0, x1), tick_format(y0, y1));
    chart
        .configure_mesh()
        .x_desc(figure.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 18))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    for series in &panel.series {
        let c = COLOURS[*colour % COLOURS.len()];
        *colour += 1;
        let line = ShapeStyle::from(c).stroke_width(2);
        chart
            .draw_series(LineSeries::new(series.points.iter().copied(), line))?
            .label(series.label.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
        if figure.markers {
            let marks = series.points.iter().map(|&p| Circle::new(p, 4, c.filled()));
            chart.draw_series(marks)?;
        }
    }
    chart
        .configure_series_labels()
        .position(legend_corner(panel, (x0, x1), (y0, y1)))
        .label_font(("sans-serif", 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
}

/// The corner of the panel with the fewest points near it, for the legend.
fn legend_corner(panel: &Panel, (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> SeriesLabelPosition {
    let corners = [
        (SeriesLabelPosition::UpperRight, true, true),
        (SeriesLabelPosition::UpperLeft, false, true),
        (SeriesLabelPosition::LowerRight, true, false),
        (SeriesLabelPosition::LowerLeft, false, false),
    ];
    let near = |right: bool, upper: bool| {
        let points = panel.series.iter().flat_map(|s| s.points.iter());
        points
            .filter(|(x, y)| {
                let (fx, fy) = ((x - x0) / (x1 - x0), (y - y0) / (y1 - y0));
                (if right { fx > 0.6 } else { fx < 0.4 })
                    && (if upper { fy > 0.6 } else { fy < 0.4 })
            })
            .count()
    };
    // The first of the least crowded corners (upper right when all are equal).
    let counts: Vec<usize> = corners.iter().map(|&(_, r, u)| near(r, u)).collect();
    let best = (0..corners.len()).min_by_key(|&i| counts[i]).unwrap_or(0);
    corners[best].0.clone()
}

/// Tick labels of one axis, all in one form: plain numbers, or for an axis reaching 1e5 or
/// staying below 1e-3 the mantissa times a common power of 1000 (`90e3`, `100e3`).
fn tick_format(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    let m = lo.abs().max(hi.abs());
    let exponent = if (1e-3..1e5).contains(&m) || m == 0.0 {
        0
    } else {
        (m.log10() / 3.0).floor() as i32 * 3
    };
    move |v: &f64| {
        if exponent == 0 || *v == 0.0 {
            return short_number(*v);
        }
        let mantissa = v / 10f64.powi(exponent);
        format!(
            "{}e{exponent}",
            short_number((mantissa * 1e3).round() / 1e3)
        )
    }
}

/// The range of the values, widened by `pad` of its width on each side; a single value
/// gets a range around it.
fn padded(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(lo.abs()) {
        let half = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
        return (lo - half, hi + half);
    }
    let margin = pad * (hi - lo);
    (lo - margin, hi + margin)
}
