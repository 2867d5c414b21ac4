//! Statistics, tables and figures of the experiments (SVG and PNG through plotters).

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;
use std::path::Path;

use master::{Error, Result};

/// Mean, sample standard deviation and standard error of per-trial values.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Stat {
    pub mean: f64,
    pub std: f64,
    pub sem: f64,
    pub per_trial: Vec<f64>,
}

impl Stat {
    pub fn of(values: &[f64]) -> Stat {
        let n = values.len() as f64;
        let mean = if values.is_empty() {
            f64::NAN
        } else {
            values.iter().sum::<f64>() / n
        };
        let std = if values.len() < 2 {
            0.0
        } else {
            (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
        };
        Stat {
            mean,
            std,
            sem: if values.is_empty() {
                f64::NAN
            } else {
                std / n.sqrt()
            },
            per_trial: values.to_vec(),
        }
    }
}

/// One bar of a grouped bar chart.
pub struct Bar<'a> {
    pub series: &'a str,
    pub stat: &'a Stat,
    /// The paper's value, drawn as a marker.
    pub paper: Option<f64>,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(127, 127, 127),
];

fn plot_err<E: std::error::Error + Send + Sync + 'static>(
    path: &Path,
) -> impl Fn(DrawingAreaErrorKind<E>) -> Error + '_ {
    move |e| Error::system(format!("drawing {}: {e}", path.display()))
}

/// Registers the embedded DejaVu Sans as plotters' "sans-serif" (once per process): the figures'
/// text then needs no system font, fontconfig or FreeType.
fn register_fonts() -> Result<()> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, dejavu::sans::regular())
            .is_ok()
            && plotters::style::register_font("sans-serif", FontStyle::Bold, dejavu::sans::bold())
                .is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(Error::system(
            "the embedded DejaVu Sans font could not be parsed",
        ))
    }
}

/// Draws into `base.svg` and `base.png`.
fn both(
    base: &Path,
    size: (u32, u32),
    draw: impl Fn(&DrawingArea<SVGBackend, Shift>) -> Result<()>,
    draw_png: impl Fn(&DrawingArea<BitMapBackend, Shift>) -> Result<()>,
) -> Result<()> {
    register_fonts()?;
    let svg = base.with_extension("svg");
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err(&svg))?;
        draw(&root)?;
        root.present().map_err(plot_err(&svg))?;
    }
    let png = base.with_extension("png");
    let root = BitMapBackend::new(&png, size).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err(&png))?;
    draw_png(&root)?;
    root.present().map_err(plot_err(&png))?;
    Ok(())
}

fn draw_bars<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    path: &Path,
    title: &str,
    y_label: &str,
    groups: &[(&str, Vec<Bar>)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| {
        Error::system(format!("drawing {}: {e}", path.display()))
    };
    let mut series: Vec<&str> = Vec::new();
    for (_, bars) in groups {
        for b in bars {
            if !series.contains(&b.series) {
                series.push(b.series);
            }
        }
    }
    let top = groups
        .iter()
        .flat_map(|(_, bars)| bars.iter())
        .map(|b| (b.stat.mean + b.stat.std).max(b.paper.unwrap_or(0.0)))
        .filter(|v| v.is_finite())
        .fold(1.0f64, f64::max)
        * 1.15;
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(0f64..groups.len() as f64, 0f64..top)
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_desc(y_label)
        .draw()
        .map_err(err)?;
    let width = 0.8 / series.len().max(1) as f64;
    for (g, (_, bars)) in groups.iter().enumerate() {
        for b in bars {
            let k = series.iter().position(|s| *s == b.series).unwrap();
            let x0 = g as f64 + 0.1 + k as f64 * width;
            let x1 = x0 + width * 0.9;
            let color = PALETTE[k % PALETTE.len()];
            let m = if b.stat.mean.is_finite() {
                b.stat.mean
            } else {
                0.0
            };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, 0.0), (x1, m)],
                    color.filled(),
                )))
                .map_err(err)?;
            let xc = (x0 + x1) / 2.0;
            let lo = (m - b.stat.std).max(0.0);
            let hi = m + b.stat.std;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(xc, lo), (xc, hi)],
                    BLACK.stroke_width(2),
                )))
                .map_err(err)?;
            for y in [lo, hi] {
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![(xc - width * 0.2, y), (xc + width * 0.2, y)],
                        BLACK.stroke_width(2),
                    )))
                    .map_err(err)?;
            }
            if let Some(p) = b.paper {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(
                        (xc, p),
                        8,
                        RED.filled(),
                    )))
                    .map_err(err)?;
            }
        }
    }
    // Legend: one swatch per series, then the paper's marker.
    for (k, s) in series.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(0.0, 0.0), (0.0, 0.0)],
                color.filled(),
            )))
            .map_err(err)?
            .label(*s)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 12, y + 5)], color.filled()));
    }
    chart
        .draw_series(std::iter::once(TriangleMarker::new(
            (0.0, -1.0),
            0,
            RED.filled(),
        )))
        .map_err(err)?
        .label("paper")
        .legend(|(x, y)| TriangleMarker::new((x + 6, y), 6, RED.filled()));
    draw_legend(&mut chart).map_err(err)?;
    for (g, (name, _)) in groups.iter().enumerate() {
        let (px, py) = chart.backend_coord(&(g as f64 + 0.5, 0.0));
        root.draw(&Text::new(
            name.to_string(),
            (px - 6 * name.len() as i32 / 2, py + 10),
            ("sans-serif", 18).into_font(),
        ))
        .map_err(err)?;
    }
    Ok(())
}

/// Grouped bar chart (mean ± std, the paper's value as a red marker) as `base.svg` and `base.png`.
pub fn bar_chart(
    base: &Path,
    title: &str,
    y_label: &str,
    groups: &[(&str, Vec<Bar>)],
) -> Result<()> {
    both(
        base,
        (900, 520),
        |r| draw_bars(r, base, title, y_label, groups),
        |r| draw_bars(r, base, title, y_label, groups),
    )
}

/// What a trace plot shows of the arena.
pub struct ArenaPlot<'a> {
    pub half_side: f64,
    pub goals: &'a [(f64, f64)],
    pub goal_radius: f64,
    /// Axis-aligned boxes (centre x, centre y, half x, half y).
    pub boxes: &'a [(f64, f64, f64, f64)],
}

fn draw_trace<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    path: &Path,
    title: &str,
    arena: &ArenaPlot,
    trace: &[(f64, f64)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| {
        Error::system(format!("drawing {}: {e}", path.display()))
    };
    let h = arena.half_side;
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(30)
        .y_label_area_size(40)
        .build_cartesian_2d(-h..h, -h..h)
        .map_err(err)?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .draw()
        .map_err(err)?;
    chart
        .draw_series(arena.boxes.iter().map(|&(x, y, hx, hy)| {
            Rectangle::new(
                [(x - hx, y - hy), (x + hx, y + hy)],
                RGBColor(120, 120, 120).filled(),
            )
        }))
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            trace.iter().copied(),
            RGBColor(31, 119, 180).stroke_width(1),
        ))
        .map_err(err)?;
    let r_px = {
        let (a, _) = chart.backend_coord(&(0.0, 0.0));
        let (b, _) = chart.backend_coord(&(arena.goal_radius, 0.0));
        (b - a).max(3)
    };
    for (i, &(gx, gy)) in arena.goals.iter().enumerate() {
        chart
            .draw_series(std::iter::once(Circle::new((gx, gy), r_px, BLACK.filled())))
            .map_err(err)?;
        chart
            .draw_series(std::iter::once(Text::new(
                format!("{i}"),
                (gx + arena.goal_radius * 1.2, gy + arena.goal_radius * 1.2),
                ("sans-serif", 18).into_font(),
            )))
            .map_err(err)?;
    }
    if let Some(&start) = trace.first() {
        chart
            .draw_series(std::iter::once(TriangleMarker::new(
                start,
                7,
                GREEN.filled(),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// Robot trace in the arena with the goals (as the paper's Fig. 3) as `base.svg` and `base.png`.
pub fn trace_plot(base: &Path, title: &str, arena: &ArenaPlot, trace: &[(f64, f64)]) -> Result<()> {
    both(
        base,
        (560, 560),
        |r| draw_trace(r, base, title, arena, trace),
        |r| draw_trace(r, base, title, arena, trace),
    )
}

/// A time series (e.g. a controller's model parameter) with a vertical line at `mark`.
pub fn series_plot(
    base: &Path,
    title: &str,
    y_label: &str,
    series: &[(f64, f64)],
    mark: Option<f64>,
) -> Result<()> {
    both(
        base,
        (900, 360),
        |r| draw_series(r, base, title, y_label, series, mark),
        |r| draw_series(r, base, title, y_label, series, mark),
    )
}

/// Bars on the left, a time series on the right (the paper's Fig. 1 layout).
pub fn bars_and_series(
    base: &Path,
    bars: (&str, &str, &[(&str, Vec<Bar>)]),
    series: (&str, &str, &[(f64, f64)], Option<f64>),
) -> Result<()> {
    fn draw<DB: DrawingBackend>(
        root: &DrawingArea<DB, Shift>,
        base: &Path,
        bars: (&str, &str, &[(&str, Vec<Bar>)]),
        series: (&str, &str, &[(f64, f64)], Option<f64>),
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (left, right) = root.split_horizontally(420);
        draw_bars(&left, base, bars.0, bars.1, bars.2)?;
        draw_series(&right, base, series.0, series.1, series.2, series.3)
    }
    both(
        base,
        (1300, 420),
        |r| draw(r, base, bars, series),
        |r| draw(r, base, bars, series),
    )
}

fn draw_series<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    path: &Path,
    title: &str,
    y_label: &str,
    series: &[(f64, f64)],
    mark: Option<f64>,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| {
        Error::system(format!("drawing {}: {e}", path.display()))
    };
    let (t0, t1) = (
        series.first().map_or(0.0, |p| p.0),
        series.last().map_or(1.0, |p| p.0),
    );
    let lo = series.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = series.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let pad = ((hi - lo) * 0.1).max(1e-6);
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(t0..t1.max(t0 + 1e-9), (lo - pad)..(hi + pad))
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(y_label)
        .draw()
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            series.iter().copied(),
            RGBColor(31, 119, 180),
        ))
        .map_err(err)?;
    if let Some(m) = mark {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(m, lo - pad), (m, hi + pad)],
                RED.stroke_width(2),
            )))
            .map_err(err)?;
    }
    Ok(())
}

/// Lines over categorical x values (one per series: mean with a standard-error bar at each x) as
/// `base.svg` and `base.png`; `x` is the axis name and the labels of its values.
pub fn line_chart(
    base: &Path,
    title: &str,
    x: (&str, &[String]),
    y_label: &str,
    lines: &[(String, Vec<(f64, f64)>)],
) -> Result<()> {
    both(
        base,
        (900, 520),
        |r| draw_lines(r, base, title, x, y_label, lines),
        |r| draw_lines(r, base, title, x, y_label, lines),
    )
}

fn draw_lines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    path: &Path,
    title: &str,
    x: (&str, &[String]),
    y_label: &str,
    lines: &[(String, Vec<(f64, f64)>)],
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| {
        Error::system(format!("drawing {}: {e}", path.display()))
    };
    let labels = x.1;
    let top = lines
        .iter()
        .flat_map(|(_, v)| v.iter())
        .map(|(m, s)| m + s)
        .filter(|v| v.is_finite())
        .fold(1.0f64, f64::max)
        * 1.15;
    let n = labels.len().max(1);
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(-0.5f64..n as f64 - 0.5, 0f64..top)
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_labels(n)
        .x_label_formatter(&|v| {
            let i = v.round();
            if (v - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < labels.len() {
                labels[i as usize].clone()
            } else {
                String::new()
            }
        })
        .x_desc(x.0)
        .y_desc(y_label)
        .draw()
        .map_err(err)?;
    for (j, (name, pts)) in lines.iter().enumerate() {
        let color = PALETTE[j % PALETTE.len()];
        let xy: Vec<(f64, f64)> = pts
            .iter()
            .enumerate()
            .filter(|(_, p)| p.0.is_finite())
            .map(|(i, p)| (i as f64, p.0))
            .collect();
        chart
            .draw_series(LineSeries::new(xy.clone(), color.stroke_width(2)))
            .map_err(err)?
            .label(name.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 14, y)], color.stroke_width(2))
            });
        chart
            .draw_series(xy.iter().map(|&p| Circle::new(p, 4, color.filled())))
            .map_err(err)?;
        for (i, &(m, s)) in pts.iter().enumerate() {
            if m.is_finite() && s.is_finite() && s > 0.0 {
                let xc = i as f64;
                chart
                    .draw_series(std::iter::once(PathElement::new(
                        vec![(xc, (m - s).max(0.0)), (xc, m + s)],
                        color.stroke_width(1),
                    )))
                    .map_err(err)?;
            }
        }
    }
    draw_legend(&mut chart).map_err(err)?;
    Ok(())
}

/// The series' legend: upper right, on a translucent white box.
fn draw_legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()
}

/// One heat map per panel (values `m[x][y]`, annotated with the numbers) over two categorical
/// axes, side by side, as `base.svg` and `base.png`.
pub fn heat_maps(
    base: &Path,
    title: &str,
    x: (&str, &[String]),
    y: (&str, &[String]),
    panels: &[(String, Vec<Vec<f64>>)],
) -> Result<()> {
    let cols = panels.len().clamp(1, 3);
    let rows = panels.len().div_ceil(cols).max(1);
    let size = (cols as u32 * 380, rows as u32 * 340 + 40);
    both(
        base,
        size,
        |r| draw_heat(r, base, title, x, y, panels, cols),
        |r| draw_heat(r, base, title, x, y, panels, cols),
    )
}

fn draw_heat<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    path: &Path,
    title: &str,
    x: (&str, &[String]),
    y: (&str, &[String]),
    panels: &[(String, Vec<Vec<f64>>)],
    cols: usize,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| {
        Error::system(format!("drawing {}: {e}", path.display()))
    };
    let root = root.titled(title, ("sans-serif", 22)).map_err(err)?;
    let rows = panels.len().div_ceil(cols).max(1);
    let areas = root.split_evenly((rows, cols));
    let (nx, ny) = (x.1.len().max(1), y.1.len().max(1));
    for ((name, m), area) in panels.iter().zip(areas.iter()) {
        let finite = m.iter().flatten().copied().filter(|v| v.is_finite());
        let hi = finite.clone().fold(f64::NEG_INFINITY, f64::max);
        let lo = finite.fold(f64::INFINITY, f64::min);
        let span = if hi > lo { hi - lo } else { 1.0 };
        let mut chart = ChartBuilder::on(area)
            .caption(name, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0f64..nx as f64, 0f64..ny as f64)
            .map_err(err)?;
        let lab = |labels: &[String], v: f64| {
            let i = (v - 0.5).round();
            if (v - 0.5 - i).abs() < 1e-6 && i >= 0.0 && (i as usize) < labels.len() {
                labels[i as usize].clone()
            } else {
                String::new()
            }
        };
        let (xl, yl) = (x.1, y.1);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(2 * nx + 1)
            .y_labels(2 * ny + 1)
            .x_label_formatter(&|v| lab(xl, *v))
            .y_label_formatter(&|v| lab(yl, *v))
            .x_desc(x.0)
            .y_desc(y.0)
            .draw()
            .map_err(err)?;
        for (i, col) in m.iter().enumerate() {
            for (j, &v) in col.iter().enumerate() {
                let t = if v.is_finite() { (v - lo) / span } else { 0.0 };
                // White (low) to dark blue (high).
                let c = RGBColor(
                    (255.0 - 224.0 * t) as u8,
                    (255.0 - 136.0 * t) as u8,
                    (255.0 - 75.0 * t) as u8,
                );
                let (x0, y0) = (i as f64, j as f64);
                chart
                    .draw_series(std::iter::once(Rectangle::new(
                        [(x0, y0), (x0 + 1.0, y0 + 1.0)],
                        c.filled(),
                    )))
                    .map_err(err)?;
                let text_color = if t > 0.6 { WHITE } else { BLACK };
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("{v:.1}"),
                        (x0 + 0.38, y0 + 0.58),
                        ("sans-serif", 15).into_font().color(&text_color),
                    )))
                    .map_err(err)?;
            }
        }
    }
    Ok(())
}

/// Writes a JSON value, pretty-printed.
pub fn write_json(path: &Path, value: &serde_json::Value) -> Result<()> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| Error::system(format!("{}: {e}", path.display())))?;
    std::fs::write(path, text + "\n").map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stat_uses_sample_std_and_standard_error() {
        let s = Stat::of(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(s.mean, 2.5);
        assert!((s.std - 1.2909944487358056).abs() < 1e-15);
        assert!((s.sem - s.std / 2.0).abs() < 1e-15);
        assert_eq!(Stat::of(&[5.0]).std, 0.0);
    }

    #[test]
    fn text_is_drawn_with_the_embedded_font() {
        register_fonts().unwrap();
        let (w, h) = (240u32, 48u32);
        let mut pixels = vec![255u8; (w * h * 3) as usize];
        let font = ("sans-serif", 28).into_font();
        {
            let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
            let (tw, th) = root
                .estimate_text_size("goals 25.8", &font.clone().into())
                .unwrap();
            // DejaVu Sans at 28 px: about 14 px per character, cap height above 15 px.
            assert!(
                (100..200).contains(&tw) && (15..40).contains(&th),
                "{tw} x {th}"
            );
            root.draw(&Text::new("goals 25.8", (4, 4), font.clone()))
                .unwrap();
            root.present().unwrap();
        }
        let dark = pixels.chunks(3).filter(|p| p[0] < 100).count();
        assert!(dark > 300, "only {dark} dark pixels: no glyphs drawn");
    }

    #[test]
    fn figures_are_written_as_svg_and_png() {
        let dir = tempfile::tempdir().unwrap();
        let a = Stat::of(&[20.0, 30.0]);
        let b = Stat::of(&[1.0, 2.0]);
        let base = dir.path().join("fig");
        bar_chart(
            &base,
            "t",
            "goals",
            &[(
                "normal",
                vec![
                    Bar {
                        series: "framework",
                        stat: &a,
                        paper: Some(25.8),
                    },
                    Bar {
                        series: "direct",
                        stat: &b,
                        paper: Some(1.8),
                    },
                ],
            )],
        )
        .unwrap();
        let svg = std::fs::read_to_string(base.with_extension("svg")).unwrap();
        assert!(svg.contains("framework") && svg.contains("paper"));
        assert!(std::fs::metadata(base.with_extension("png")).unwrap().len() > 1000);
        let goals = [(8.0, 8.0), (-8.0, 8.0)];
        let arena = ArenaPlot {
            half_side: 16.0,
            goals: &goals,
            goal_radius: 1.0,
            boxes: &[(0.0, 8.0, 1.0, 1.0)],
        };
        let t = dir.path().join("trace");
        trace_plot(&t, "trace", &arena, &[(0.0, 0.0), (1.0, 2.0), (3.0, 3.0)]).unwrap();
        assert!(std::fs::metadata(t.with_extension("png")).unwrap().len() > 1000);
    }
}
