//! Time-series plots on HTML canvases, drawn with plotters' canvas backend.

use moorlab_page::plots::{pixel_scale, Plot, Tint, TEXT_CSS_PX, TITLE_CSS_PX};
use plotters::coord::types::RangedCoordf64;
pub use plotters::prelude::RGBColor;
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use web_sys::HtmlCanvasElement;

/// One curve: its legend label, values and colour, and its own times when
/// they are not the plot's (a reference run's).
pub struct Curve<'a> {
    pub label: String,
    pub values: &'a [f64],
    pub colour: RGBColor,
    pub times: Option<&'a [f64]>,
}

/// Where the plotting area lies, so the page can map the pointer to a time
/// (canvas pixels), and the size of its text (canvas pixels).
#[derive(Clone, Copy, Debug, Default, serde::Serialize)]
pub struct Geometry {
    pub left: f64,
    pub right: f64,
    pub t0: f64,
    pub t1: f64,
    pub text_px: f64,
}

/// Gives `canvas` as many pixels as its box on the screen has CSS pixels
/// times [`pixel_scale`] (a hidden one keeps its size), and returns that
/// scale: the text is then its CSS size on any screen and at any width.
fn fit_canvas(canvas: &HtmlCanvasElement) -> u32 {
    let dpr = web_sys::window().map_or(1.0, |w| w.device_pixel_ratio());
    let scale = pixel_scale(dpr);
    let (w, h) = (canvas.client_width(), canvas.client_height());
    if w > 0 && h > 0 {
        let (w, h) = (w as u32 * scale, h as u32 * scale);
        if canvas.width() != w || canvas.height() != h {
            canvas.set_width(w);
            canvas.set_height(h);
        }
    }
    scale
}

pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
];

/// Indices of at most ~2·`buckets` samples that keep each bucket's minimum
/// and maximum, so peaks survive the thinning.
fn thin(values: &[f64], buckets: usize) -> Vec<usize> {
    if values.len() <= 2 * buckets {
        return (0..values.len()).collect();
    }
    let size = values.len().div_ceil(buckets);
    let mut out = Vec::with_capacity(2 * buckets + 1);
    for start in (0..values.len()).step_by(size) {
        let end = (start + size).min(values.len());
        let (mut lo, mut hi) = (start, start);
        for i in start..end {
            if values[i] < values[lo] {
                lo = i;
            }
            if values[i] > values[hi] {
                hi = i;
            }
        }
        out.push(lo.min(hi));
        if lo != hi {
            out.push(lo.max(hi));
        }
    }
    out
}

/// The pinned run's colour.
const REFERENCE: RGBColor = RGBColor(150, 150, 150);

/// A plot's curves as plotters draws them.
fn curves<'a>(plot: &'a Plot) -> Vec<Curve<'a>> {
    plot.series
        .iter()
        .map(|s| Curve {
            label: s.label.clone(),
            values: &s.values,
            colour: match s.tint {
                Tint::Palette(k) => PALETTE[k % PALETTE.len()],
                Tint::Reference => REFERENCE,
            },
            times: s.xs,
        })
        .collect()
}

/// Draws a plot against time over the window `window` (s;
/// [`moorlab_page::scene::plot_window`]).
pub fn draw_time(
    canvas: HtmlCanvasElement,
    plot: &Plot,
    window: (f64, f64),
) -> Result<Geometry, String> {
    draw(
        canvas,
        &plot.title,
        plot.unit,
        &plot.xs,
        &curves(plot),
        window,
    )
}

/// Draws a plot against a value, its points marked.
pub fn draw_value(canvas: HtmlCanvasElement, plot: &Plot) -> Result<Geometry, String> {
    let axis = XAxis {
        label: &plot.x_label,
        range: plot.range,
        markers: true,
        per_unit: 1.0,
    };
    draw_xy(
        canvas,
        &plot.title,
        axis,
        plot.unit,
        &plot.xs,
        &curves(plot),
    )
}

/// Draws `curves` against `time` (s) on `canvas`, y in `unit`, over the
/// time window `window` (s; [`moorlab_page::scene::plot_window`]).
fn draw(
    canvas: HtmlCanvasElement,
    title: &str,
    unit: &str,
    time: &[f64],
    curves: &[Curve],
    window: (f64, f64),
) -> Result<Geometry, String> {
    let within = |xs: &[f64]| {
        let from = xs.partition_point(|&t| t < window.0);
        from..xs.partition_point(|&t| t <= window.1).max(from)
    };
    let shown: Vec<Curve> = curves
        .iter()
        .map(|c| {
            let xs = c.times.unwrap_or(time);
            let xs = &xs[..xs.len().min(c.values.len())];
            let r = within(xs);
            Curve {
                label: c.label.clone(),
                values: &c.values[r.clone()],
                colour: c.colour,
                times: Some(&xs[r]),
            }
        })
        .collect();
    let (label, per_unit) = moorlab_page::scene::time_axis(window);
    let axis = XAxis {
        label,
        range: window,
        markers: false,
        per_unit,
    };
    draw_xy(canvas, title, axis, unit, &time[within(time)], &shown)
}

/// The x axis of a plot: its label, its range, and whether each of few
/// points is marked (a sweep's cases).
struct XAxis<'a> {
    pub label: &'a str,
    pub range: (f64, f64),
    pub markers: bool,
    /// x per unit of the numbers shown (60: seconds shown as minutes).
    pub per_unit: f64,
}

/// An axis number: whole, or to one decimal.
fn tick(x: f64) -> String {
    if (x - x.round()).abs() < 1e-9 {
        format!("{x:.0}")
    } else {
        format!("{x:.1}")
    }
}

/// The values' range over every curve, padded by 8% (0 to 1 when none
/// is finite).
fn value_range(curves: &[Curve]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for c in curves {
        for &v in c.values.iter().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.08).max(1e-6 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// An x range in increasing order, a unit wide about a single value.
fn axis_range((a, b): (f64, f64)) -> (f64, f64) {
    let (a, b) = (a.min(b), a.max(b));
    if b > a {
        (a, b)
    } else {
        (a - 0.5, a + 0.5)
    }
}

/// One curve, thinned to 700 points, with its legend entry; each point
/// marked when asked and few (a sweep's cases).
fn draw_curve<DB: DrawingBackend>(
    chart: &mut ChartContext<DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    c: &Curve,
    time: &[f64],
    (markers, scale): (bool, u32),
) -> Result<(), String> {
    let (width, legend, radius) = (2 * scale, 16 * scale as i32, 3 * scale);
    let idx = thin(c.values, 700);
    let colour = c.colour;
    let xs = c.times.unwrap_or(time);
    let points = || {
        idx.iter()
            .filter(|&&i| i < xs.len())
            .map(|&i| (xs[i], c.values[i]))
            .filter(|p| p.1.is_finite())
    };
    chart
        .draw_series(LineSeries::new(points(), colour.stroke_width(width)))
        .map_err(|e| e.to_string())?
        .label(c.label.clone())
        .legend(move |(x, y)| {
            PathElement::new(vec![(x, y), (x + legend, y)], colour.stroke_width(width))
        });
    if markers && time.len() <= 200 {
        chart
            .draw_series(points().map(|p| Circle::new(p, radius, colour.filled())))
            .map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Draws `curves` against `xs` on `canvas` along `axis`, y in `unit`.
fn draw_xy(
    canvas: HtmlCanvasElement,
    plot_title: &str,
    axis: XAxis,
    unit: &str,
    xs: &[f64],
    curves: &[Curve],
) -> Result<Geometry, String> {
    let XAxis {
        label: x_label,
        range: x_range,
        markers,
        per_unit,
    } = axis;
    let time = xs;
    let scale = fit_canvas(&canvas);
    let (text, title) = (
        f64::from(TEXT_CSS_PX * scale),
        f64::from(TITLE_CSS_PX * scale),
    );
    let px = |v: u32| v * scale;
    let backend =
        CanvasBackend::with_canvas_object(canvas).ok_or("the plot canvas has no 2D context")?;
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let (lo, hi) = value_range(curves);
    let (t0, t1) = axis_range(x_range);
    let mut chart = ChartBuilder::on(&root)
        .margin(px(6))
        .margin_right(px(20))
        .caption(plot_title, ("sans-serif", title))
        .x_label_area_size(px(32))
        .y_label_area_size(px(86))
        .build_cartesian_2d(t0..t1, lo..hi)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(unit)
        .x_label_formatter(&|x| tick(x / per_unit))
        .x_labels(6)
        .y_labels(5)
        .label_style(("sans-serif", text))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| e.to_string())?;
    for c in curves {
        draw_curve(&mut chart, c, time, (markers, scale))?;
    }
    if curves.len() > 1 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(200, 200, 200))
            .label_font(("sans-serif", text))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| e.to_string())?;
    }
    root.present().map_err(|e| e.to_string())?;
    let (xr, _) = chart.plotting_area().get_pixel_range();
    Ok(Geometry {
        left: f64::from(xr.start),
        right: f64::from(xr.end),
        t0,
        t1,
        text_px: text,
    })
}
