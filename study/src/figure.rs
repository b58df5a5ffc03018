//! Line-chart figures as SVG files (plotters, SVG backend only).
//!
//! A [`Figure`] is a stack of [`Panel`]s sharing one x axis (the bottom panel carries the x
//! tick labels and the x label), each with its own y axis, grid and legend. Series colour `i`
//! is the same in every panel ([`PALETTE`], Okabe-Ito without yellow: colour-blind safe and
//! readable in print). Non-finite samples, and non-positive ones on a log axis, break a line
//! into segments; lines are clipped to the plotting area. Text is written as SVG `<text>`
//! elements in the viewer's `sans-serif` font: without a font feature plotters only
//! estimates text widths (from the byte length), which the layout uses.
//!
//! The coordinates, the log scale, the tick positions and the grid are plotters' own
//! (`RangedCoordf64`, `LogCoord`); this module adds what plotters lacks: the automatic range,
//! one label format per axis, clipping, line breaks at gaps and staircase lines.
//!
//! The output depends only on the input: the same figure gives a byte-identical file.

use std::path::Path;

use anyhow::{Context, Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::combinators::WithKeyPoints;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::data::float::pretty_print_float;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Straight lines between samples.
    Line,
    /// A staircase: each value holds until the next sample (for mode flags).
    Step,
    /// A marker at each sample, no line.
    Points,
}

/// One data series: `x[i]`, `y[i]` pairs, in the caller's units.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text; empty for none.
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub style: Style,
}

/// One chart of a figure: its own y axis over the figure's shared x axis.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Panel {
    /// The y axis label, with units (e.g. `"F_z [N]"`).
    pub y_label: String,
    pub series: Vec<Series>,
    /// Logarithmic y axis (non-positive samples are left out).
    pub log_y: bool,
    /// Fixed y range `(lo, hi)`; `None` fits the data with a 5 % margin.
    pub y_range: Option<(f64, f64)>,
}

/// A figure: a title and panels stacked vertically over a shared x axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub title: String,
    /// The x axis label, with units (e.g. `"t [s]"`).
    pub x_label: String,
    pub panels: Vec<Panel>,
    /// Logarithmic x axis (non-positive samples are left out).
    pub log_x: bool,
    /// Fixed x range `(lo, hi)`; `None` fits all panels' data with a 5 % margin.
    pub x_range: Option<(f64, f64)>,
    /// Width of the figure in SVG pixels (300 to 10000).
    pub width: u32,
    /// Height of each panel in SVG pixels (100 to 10000); the title and the x axis add to it.
    pub panel_height: u32,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            title: String::new(),
            x_label: String::new(),
            panels: Vec::new(),
            log_x: false,
            x_range: None,
            width: 800,
            panel_height: 220,
        }
    }
}

/// The series colours: series `i` is drawn in `PALETTE[i % PALETTE.len()]`.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0x00, 0x72, 0xB2), // blue
    RGBColor(0xD5, 0x5E, 0x00), // vermillion
    RGBColor(0x00, 0x9E, 0x73), // bluish green
    RGBColor(0xCC, 0x79, 0xA7), // reddish purple
    RGBColor(0xE6, 0x9F, 0x00), // orange
    RGBColor(0x56, 0xB4, 0xE9), // sky blue
];

const FONT: &str = "sans-serif";
const TITLE_SIZE: u32 = 20;
const TICK_SIZE: u32 = 14;
const DESC_SIZE: u32 = 15;
const TITLE_HEIGHT: u32 = 34;
const X_AXIS_HEIGHT: u32 = 48;
const LINE_WIDTH: u32 = 2;
const MARKER_RADIUS: u32 = 3;

/// Draws `fig` to an SVG file at `path` (overwritten). Errors name the figure's title and
/// what is wrong: no panels, x and y of different lengths, a panel with nothing to plot, an
/// invalid fixed range or size, an unwritable path.
pub fn draw_svg(fig: &Figure, path: &Path) -> Result<()> {
    let svg = render_svg(fig)?;
    std::fs::write(path, svg)
        .with_context(|| format!("figure '{}': cannot write {}", fig.title, path.display()))
}

/// Draws `fig` to an SVG document in memory; [`draw_svg`] without the file.
pub fn render_svg(fig: &Figure) -> Result<String> {
    let layout = Layout::new(fig).map_err(|e| anyhow!("figure '{}': {e}", fig.title))?;
    let mut svg = String::new();
    draw(fig, &layout, &mut svg)
        .with_context(|| format!("figure '{}': drawing failed", fig.title))?;
    Ok(svg)
}

/// The validated geometry of a figure: the shared x axis and one y axis a panel.
struct Layout {
    x: Axis,
    y: Vec<Axis>,
    height: u32,
}

impl Layout {
    fn new(fig: &Figure) -> Result<Layout, String> {
        if fig.panels.is_empty() {
            return Err("no panels".into());
        }
        if !(300..=10_000).contains(&fig.width) {
            return Err(format!("width {} outside 300..=10000", fig.width));
        }
        if !(100..=10_000).contains(&fig.panel_height) {
            return Err(format!(
                "panel height {} outside 100..=10000",
                fig.panel_height
            ));
        }
        if fig.panels.len() > 100 {
            return Err(format!("{} panels (at most 100)", fig.panels.len()));
        }
        for (i, p) in fig.panels.iter().enumerate() {
            for (j, s) in p.series.iter().enumerate() {
                if s.x.len() != s.y.len() {
                    return Err(format!(
                        "{}, series {j} '{}': x has {} values but y has {}",
                        panel_name(i, p),
                        s.label,
                        s.x.len(),
                        s.y.len()
                    ));
                }
            }
        }
        let ok = |v: f64, log: bool| v.is_finite() && (!log || v > 0.0);
        let plottable = |x: f64, y: f64, log_y: bool| ok(x, fig.log_x) && ok(y, log_y);

        let x_range = match fig.x_range {
            Some(r) => fixed_range(r, fig.log_x).map_err(|e| format!("x range: {e}"))?,
            None => {
                let mut ext = Extent::default();
                for p in &fig.panels {
                    for s in &p.series {
                        for (&x, &y) in s.x.iter().zip(&s.y) {
                            if plottable(x, y, p.log_y) {
                                ext.add(x);
                            }
                        }
                    }
                }
                // No x at all means some panel has nothing to plot: name it below.
                match ext.get() {
                    Some((lo, hi)) => auto_range(lo, hi, fig.log_x)
                        .ok_or_else(|| format!("x data [{lo}, {hi}] give no usable axis range"))?,
                    None => (0.0, 1.0),
                }
            }
        };
        // At most this many labelled ticks (plotters' tick counts are upper bounds): a label
        // every 80 pixels across, every 40 up.
        let x = Axis::new(x_range, fig.log_x, (fig.width / 80).clamp(3, 12) as usize);

        let y_ticks = (fig.panel_height / 40).clamp(3, 10) as usize;
        let mut y = Vec::with_capacity(fig.panels.len());
        for (i, p) in fig.panels.iter().enumerate() {
            let mut ext = Extent::default();
            let mut any = false;
            for s in &p.series {
                for (&xv, &yv) in s.x.iter().zip(&s.y) {
                    if plottable(xv, yv, p.log_y) {
                        any = true;
                        if x.contains(xv) {
                            ext.add(yv);
                        }
                    }
                }
            }
            let positive = if p.log_y || fig.log_x {
                " positive"
            } else {
                ""
            };
            if !any {
                return Err(format!(
                    "{}: no finite{positive} data to plot",
                    panel_name(i, p)
                ));
            }
            let range = match p.y_range {
                Some(r) => fixed_range(r, p.log_y)
                    .map_err(|e| format!("{}: y range: {e}", panel_name(i, p)))?,
                None => {
                    let (lo, hi) = ext.get().ok_or_else(|| {
                        format!(
                            "{}: no finite{positive} data within the x range",
                            panel_name(i, p)
                        )
                    })?;
                    auto_range(lo, hi, p.log_y).ok_or_else(|| {
                        format!(
                            "{}: y data [{lo}, {hi}] give no usable axis range",
                            panel_name(i, p)
                        )
                    })?
                }
            };
            y.push(Axis::new(range, p.log_y, y_ticks));
        }
        let height = TITLE_HEIGHT + fig.panel_height * fig.panels.len() as u32 + X_AXIS_HEIGHT;
        Ok(Layout { x, y, height })
    }
}

fn panel_name(i: usize, p: &Panel) -> String {
    format!("panel {i} '{}'", p.y_label)
}

/// Checks a caller's fixed range.
fn fixed_range((lo, hi): (f64, f64), log: bool) -> Result<(f64, f64), String> {
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(format!("({lo}, {hi}) is not a finite range with lo < hi"));
    }
    if log && lo <= 0.0 {
        return Err(format!("({lo}, {hi}) is not positive on a log axis"));
    }
    if !usable(lo, hi, log) {
        return Err(format!(
            "({lo}, {hi}) is too wide or too narrow an axis range"
        ));
    }
    Ok((lo, hi))
}

/// Whether plotters can draw an axis over `lo < hi` (positive on a log axis): its width (in
/// log10 space on a log axis) is finite, not lost in rounding and not subnormal (plotters'
/// linear tick generator never returns on a range of infinite width, as from -1.1e308 to
/// 1.1e308, and gives one tick on a subnormal one).
fn usable(lo: f64, hi: f64, log: bool) -> bool {
    let (a, b) = if log {
        (lo.log10(), hi.log10())
    } else {
        (lo, hi)
    };
    let (w, width) = (b - a, hi - lo);
    lo < hi
        && (!log || lo > 0.0)
        && w.is_finite()
        && w > 1e-12 * a.abs().max(b.abs())
        && width.is_finite()
        && width > 1e-290
}

/// The smallest and largest value seen.
#[derive(Default)]
struct Extent(Option<(f64, f64)>);

impl Extent {
    fn add(&mut self, v: f64) {
        self.0 = Some(match self.0 {
            Some((lo, hi)) => (lo.min(v), hi.max(v)),
            None => (v, v),
        });
    }
    fn get(&self) -> Option<(f64, f64)> {
        self.0
    }
}

/// The axis range for data in `[lo, hi]`: a 5 % margin each side (in log10 space on a log
/// axis); a constant gets +-10 % of its value (+-1 at zero; a factor 2 on a log axis).
/// Plotters has no automatic range. `None` when the range is not [`usable`].
fn auto_range(lo: f64, hi: f64, log: bool) -> Option<(f64, f64)> {
    let (a, b) = if log {
        (lo.log10(), hi.log10())
    } else {
        (lo, hi)
    };
    let scale = a.abs().max(b.abs());
    let (a, b) = if b - a <= 1e-9 * scale || b == a {
        let mid = a / 2.0 + b / 2.0;
        let half = if log {
            std::f64::consts::LOG10_2
        } else if scale == 0.0 {
            1.0
        } else {
            0.1 * scale
        };
        (mid - half, mid + half)
    } else {
        let m = 0.05 * b - 0.05 * a;
        (a - m, b + m)
    };
    let (lo, hi) = if log {
        (10f64.powf(a), 10f64.powf(b))
    } else {
        (a, b)
    };
    usable(lo, hi, log).then_some((lo, hi))
}

/// Light grid lines per labelled tick that the mesh may draw on a linear axis (plotters asks
/// its tick generator for this many times the labels).
const LIGHT_LINES: usize = 5;

/// How an axis labels its ticks.
#[derive(Clone, Copy, Debug)]
enum TickFormat {
    /// Ticks `k * step` on a linear scale, all with the same notation and decimals: plotters'
    /// own formatters write each label on its own (one axis could show `0.5` next to `1`, or
    /// `1e4` next to `12000`, and `RangedCoordf64`'s never uses scientific notation).
    Linear {
        step: f64,
        sci: bool,
        decimals: usize,
    },
    /// `m * 10^e` ticks on a log scale, each by plotters' `pretty_print_float` (plain from
    /// 0.001 to the thousands, else `me<e>`: 1e-4, 0.001, 0.01, ..., 1000, 1e4).
    Pretty,
}

/// One axis of the figure (linear or log10): its range, its ticks as chosen by plotters'
/// tick generators, and how their labels are written. Plotters maps and draws it (as
/// `RangedCoordf64` or `LogCoord`, see [`Axis::linear`] and [`Axis::logarithmic`]); the
/// axis's own transform serves the clipping, which plotters does not do.
#[derive(Clone, Debug)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    /// The labelled ticks (bold grid lines).
    bold: Vec<f64>,
    /// The light grid lines of a log axis (a linear axis leaves them to plotters' mesh).
    light: Vec<f64>,
    /// How many labelled ticks the axis asks plotters for.
    target: usize,
    format: TickFormat,
}

impl Axis {
    /// An axis over a usable range (see [`usable`]) with at most about `target` labelled
    /// ticks.
    fn new((lo, hi): (f64, f64), log: bool, target: usize) -> Axis {
        let (target, bold, light, format) = if log {
            log_ticks(lo, hi, target)
        } else {
            let (n, bold, format) = linear_ticks(lo, hi, target);
            (n, bold, Vec::new(), format)
        };
        Axis {
            lo,
            hi,
            log,
            bold,
            light,
            target,
            format,
        }
    }

    /// The linear coordinate for plotters; its mesh asks it for the same ticks as
    /// [`Axis::new`] did.
    fn linear(&self) -> RangedCoordf64 {
        (self.lo..self.hi).into()
    }

    /// The log coordinate for plotters, bound to this axis's ticks.
    fn logarithmic(&self) -> WithKeyPoints<LogCoord<f64>> {
        (self.lo..self.hi)
            .log_scale()
            .with_key_points(self.bold.clone())
            .with_light_points(self.light.iter().copied())
    }

    fn forward(&self, v: f64) -> f64 {
        if self.log { v.log10() } else { v }
    }

    /// `v` as a fraction of the axis: 0 at `lo`, 1 at `hi` (in log10 space on a log axis, so
    /// that clipping there keeps a line straight on the screen).
    fn normalize(&self, v: f64) -> f64 {
        let (a, b) = (self.forward(self.lo), self.forward(self.hi));
        (self.forward(v) - a) / (b - a)
    }

    /// The inverse of [`Axis::normalize`].
    fn denormalize(&self, t: f64) -> f64 {
        let (a, b) = (self.forward(self.lo), self.forward(self.hi));
        let v = a + t * (b - a);
        if self.log { 10f64.powf(v) } else { v }
    }

    fn contains(&self, v: f64) -> bool {
        (-CLIP_EPS..=1.0 + CLIP_EPS).contains(&self.normalize(v))
    }

    fn label(&self, v: f64) -> String {
        match self.format {
            TickFormat::Linear {
                step,
                sci,
                decimals: d,
            } => {
                // Snapped to its multiple of the step (`+ 0.0` makes -0 plain 0).
                let v = (v / step).round() * step + 0.0;
                if !sci {
                    format!("{v:.d$}")
                } else if v == 0.0 {
                    "0".into()
                } else {
                    format!("{v:.d$e}")
                }
            }
            TickFormat::Pretty => pretty_print_float(v, true),
        }
    }
}

/// Plotters' linear ticks for at most about `target` labels, the count asked for and their
/// format: plotters keeps under the count by taking the coarser step, which can leave a
/// single tick (0.5 on 0.05..0.95 for 3), so the count grows until there are two.
fn linear_ticks(lo: f64, hi: f64, target: usize) -> (usize, Vec<f64>, TickFormat) {
    let coord = RangedCoordf64::from(lo..hi);
    let mut n = target;
    loop {
        let ticks = coord.key_points(n);
        if ticks.len() >= 2 || n >= 4 * target {
            let format = linear_format(&ticks, hi - lo);
            return (n, ticks, format);
        }
        n += 1;
    }
}

/// The label format of linear ticks (plotters' steps are 1, 2 or 5 times a power of ten):
/// as many decimals as the step needs, scientific beyond 1e5 or below 1e-3.
fn linear_format(ticks: &[f64], span: f64) -> TickFormat {
    let step = ticks
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|d| *d > 0.0)
        .fold(span, f64::min);
    let max_abs = ticks.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let sci = max_abs >= 1e5 || (max_abs > 0.0 && max_abs < 1e-3);
    let decimals = if sci {
        exponent(max_abs) - exponent(step)
    } else {
        -exponent(step)
    };
    TickFormat::Linear {
        step,
        sci,
        decimals: decimals.clamp(0, 12) as usize,
    }
}

/// `floor(log10(|v|))`, robust to rounding at exact powers of ten; 0 for 0 and non-finite.
fn exponent(v: f64) -> i32 {
    let e = (v.abs().log10() + 1e-9).floor();
    if e.is_finite() { e as i32 } else { 0 }
}

/// The ticks of a log axis: plotters' `LogCoord` ticks (powers of ten, every k-th one on a
/// long axis) when they are three or more. They start at the first power of ten inside the
/// axis and step by whole decades, so an axis spanning less than about three decades gets
/// two, one or none: then 1, 2 and 5 times the powers of ten when those are three or more
/// (and not many more than asked), else plotters' two powers of ten, else plotters' linear
/// ticks (nearly even on an axis that spans less than a decade).
fn log_ticks(lo: f64, hi: f64, target: usize) -> (usize, Vec<f64>, Vec<f64>, TickFormat) {
    // Rounding in plotters' ln() can drop a power of ten at an end of the axis (0.001 on
    // 0.001..1): it places the ticks of a range wider by a negligible 1e-12.
    let coord: LogCoord<f64> = (lo * (1.0 - 1e-12)..hi * (1.0 + 1e-12)).log_scale().into();
    // Plotters can give a power of ten twice (as 10 times the decade below and as itself).
    let ticks = |n: usize| {
        let mut t = coord.key_points(n);
        t.dedup_by(|a, b| (*a - *b).abs() <= 1e-9 * b.abs());
        t
    };
    // Ten times the labels lets plotters add 2..9 times each decade as light lines.
    let decades = ticks(target);
    if decades.len() >= 3 {
        return (target, decades, ticks(10 * target), TickFormat::Pretty);
    }
    let times = |ms: &[u8]| {
        let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        (d0..=d1)
            .flat_map(|d| ms.iter().map(move |&m| f64::from(m) * 10f64.powi(d)))
            .filter(|v| (lo..=hi).contains(v))
            .collect::<Vec<_>>()
    };
    let bold = times(&[1, 2, 5]);
    if (3..=target + 2).contains(&bold.len()) {
        let light = times(&[1, 2, 3, 4, 5, 6, 7, 8, 9]);
        return (target, bold, light, TickFormat::Pretty);
    }
    if decades.len() == 2 {
        return (target, decades, ticks(10 * target), TickFormat::Pretty);
    }
    let (n, bold, format) = linear_ticks(lo, hi, target);
    let light = RangedCoordf64::from(lo..hi).key_points(LIGHT_LINES * n);
    (n, bold, light, format)
}

/// Tolerance of the clipping and range tests, as a fraction of the axis.
const CLIP_EPS: f64 = 1e-9;

/// The polylines of a `Line` or `Step` series inside the plotting area, in data coordinates.
/// Plotters does not clip lines to the plotting area: it moves points outside it onto the
/// edge, which bends the line (plotters issues #429 and #622), so the lines are clipped here.
fn polylines(s: &Series, x: &Axis, y: &Axis) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    for run in runs(s, x, y) {
        let run = if s.style == Style::Step {
            staircase(&run)
        } else {
            run
        };
        for part in clip_polyline(&run) {
            if part.len() >= 2 {
                out.push(
                    part.into_iter()
                        .map(|(u, v)| (x.denormalize(u), y.denormalize(v)))
                        .collect(),
                );
            }
        }
    }
    out
}

/// The maximal runs of consecutive plottable samples, normalized to the unit square: a
/// non-finite sample, or a non-positive one on a log axis, breaks the line (plotters would
/// map it to the start of the axis and draw the line there and back).
fn runs(s: &Series, x: &Axis, y: &Axis) -> Vec<Vec<(f64, f64)>> {
    let ok = |v: f64, a: &Axis| v.is_finite() && (!a.log || v > 0.0);
    let mut out = Vec::new();
    let mut cur = Vec::new();
    for (&xv, &yv) in s.x.iter().zip(&s.y) {
        if ok(xv, x) && ok(yv, y) {
            cur.push((x.normalize(xv), y.normalize(yv)));
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

/// `(x0, y0), (x1, y0), (x1, y1), ...`: each value holds until the next sample (plotters has
/// no staircase line series in 0.3).
fn staircase(run: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(2 * run.len());
    for (i, &p) in run.iter().enumerate() {
        if i > 0 {
            out.push((p.0, run[i - 1].1));
        }
        out.push(p);
    }
    out
}

/// Clips a polyline to the unit square: the parts inside, in order.
fn clip_polyline(pts: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    if pts.len() == 1 && inside_unit(pts[0]) {
        return vec![vec![pts[0]]];
    }
    for w in pts.windows(2) {
        match clip_segment(w[0], w[1]) {
            None => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
            }
            Some((a, b, entered, left)) => {
                if entered && !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
                if cur.is_empty() {
                    cur.push(a);
                }
                cur.push(b);
                if left {
                    out.push(std::mem::take(&mut cur));
                }
            }
        }
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

fn inside_unit((u, v): (f64, f64)) -> bool {
    let r = -CLIP_EPS..=1.0 + CLIP_EPS;
    r.contains(&u) && r.contains(&v)
}

/// Liang-Barsky clipping of the segment `p -> q` to the unit square: the visible part and
/// whether it starts after `p` (entered) or ends before `q` (left).
#[allow(clippy::type_complexity)]
fn clip_segment(p: (f64, f64), q: (f64, f64)) -> Option<((f64, f64), (f64, f64), bool, bool)> {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let (lo, hi) = (-CLIP_EPS, 1.0 + CLIP_EPS);
    for (d, dist) in [
        (-dx, p.0 - lo),
        (dx, hi - p.0),
        (-dy, p.1 - lo),
        (dy, hi - p.1),
    ] {
        if d == 0.0 {
            if dist < 0.0 {
                return None;
            }
        } else {
            let t = dist / d;
            if d < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| (p.0 + t * dx, p.1 + t * dy);
    let a = if t0 > 0.0 { at(t0) } else { p };
    let b = if t1 < 1.0 { at(t1) } else { q };
    Some((a, b, t0 > 0.0, t1 < 1.0))
}

/// The samples of a `Points` series inside the plotting area, in data coordinates.
fn points(s: &Series, x: &Axis, y: &Axis) -> Vec<(f64, f64)> {
    runs(s, x, y)
        .into_iter()
        .flatten()
        .filter(|&p| inside_unit(p))
        .map(|(u, v)| (x.denormalize(u), y.denormalize(v)))
        .collect()
}

/// Draws the figure into `svg`.
fn draw(fig: &Figure, layout: &Layout, svg: &mut String) -> Result<()> {
    let root = SVGBackend::with_string(svg, (fig.width, layout.height)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title_area, body) = root.split_vertically(TITLE_HEIGHT);
    if !fig.title.is_empty() {
        let style = TextStyle::from((FONT, TITLE_SIZE).into_font())
            .pos(Pos::new(HPos::Center, VPos::Center));
        title_area.draw_text(
            &fig.title,
            &style,
            (fig.width as i32 / 2, TITLE_HEIGHT as i32 / 2),
        )?;
    }

    // One y label area width for all panels, so that their x axes line up.
    let tick_font = TextStyle::from((FONT, TICK_SIZE).into_font());
    let mut widest = 0;
    for axis in &layout.y {
        for &v in &axis.bold {
            widest = widest.max(root.estimate_text_size(&axis.label(v), &tick_font)?.0);
        }
    }
    let y_area = widest
        + 14
        + if fig.panels.iter().any(|p| !p.y_label.is_empty()) {
            DESC_SIZE + 12
        } else {
            0
        };

    let breaks: Vec<i32> = (1..fig.panels.len())
        .map(|i| (i as u32 * fig.panel_height) as i32)
        .collect();
    let areas = body.split_by_breakpoints::<i32, i32, &[i32], &[i32]>(&[], &breaks);
    let last = fig.panels.len() - 1;
    for (i, ((panel, y), area)) in fig.panels.iter().zip(&layout.y).zip(&areas).enumerate() {
        let p = PanelDraw {
            fig,
            panel,
            x: &layout.x,
            y,
            bottom: i == last,
            y_area,
            tick_font: &tick_font,
        };
        // Plotters' linear and log coordinates are different types: one instance each.
        match (layout.x.log, y.log) {
            (false, false) => p.draw(area, layout.x.linear(), y.linear()),
            (false, true) => p.draw(area, layout.x.linear(), y.logarithmic()),
            (true, false) => p.draw(area, layout.x.logarithmic(), y.linear()),
            (true, true) => p.draw(area, layout.x.logarithmic(), y.logarithmic()),
        }?;
    }
    root.present()?;
    Ok(())
}

/// What drawing one panel needs besides its plotters coordinates.
struct PanelDraw<'a> {
    fig: &'a Figure,
    panel: &'a Panel,
    x: &'a Axis,
    y: &'a Axis,
    /// The bottom panel carries the x tick labels and the x label.
    bottom: bool,
    y_area: u32,
    tick_font: &'a TextStyle<'a>,
}

impl PanelDraw<'_> {
    /// Draws the panel in `area` over the coordinates `xc` and `yc` (those of `self.x` and
    /// `self.y`).
    fn draw<X, Y>(&self, area: &DrawingArea<SVGBackend<'_>, Shift>, xc: X, yc: Y) -> Result<()>
    where
        X: Ranged<ValueType = f64> + ValueFormatter<f64>,
        Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
    {
        let (x, y) = (self.x, self.y);
        let mut chart = ChartBuilder::on(area)
            .margin_top(8)
            .margin_left(8)
            .margin_right(24)
            .x_label_area_size(if self.bottom { X_AXIS_HEIGHT } else { 0 })
            .y_label_area_size(self.y_area)
            .build_cartesian_2d(xc, yc)?;
        let x_label = |v: &f64| x.label(*v);
        let y_label = |v: &f64| y.label(*v);
        let mut mesh = chart.configure_mesh();
        mesh.x_labels(x.target)
            .y_labels(y.target)
            .max_light_lines(LIGHT_LINES)
            .x_label_formatter(&x_label)
            .y_label_formatter(&y_label)
            .label_style(self.tick_font.clone())
            .axis_desc_style((FONT, DESC_SIZE))
            .light_line_style(RGBColor(0xEE, 0xEE, 0xEE))
            .bold_line_style(RGBColor(0xCC, 0xCC, 0xCC));
        if self.bottom && !self.fig.x_label.is_empty() {
            mesh.x_desc(self.fig.x_label.as_str());
        }
        if !self.panel.y_label.is_empty() {
            mesh.y_desc(self.panel.y_label.as_str());
        }
        mesh.draw()?;
        chart.plotting_area().draw(&Rectangle::new(
            [(x.lo, y.hi), (x.hi, y.lo)],
            BLACK.stroke_width(1),
        ))?;

        let series = &self.panel.series;
        let legend = series.len() > 1 || series.iter().any(|s| !s.label.is_empty());
        for (j, s) in series.iter().enumerate() {
            let colour = PALETTE[j % PALETTE.len()];
            let anno = if s.style == Style::Points {
                let anno = chart.draw_series(
                    points(s, x, y)
                        .into_iter()
                        .map(|p| Circle::new(p, MARKER_RADIUS, colour.filled())),
                )?;
                anno.legend(move |(px, py)| {
                    Circle::new((px + 8, py), MARKER_RADIUS, colour.filled())
                });
                anno
            } else {
                let anno = chart.draw_series(
                    polylines(s, x, y)
                        .into_iter()
                        .map(|line| PathElement::new(line, colour.stroke_width(LINE_WIDTH))),
                )?;
                // A filled bar, not a line: polylines in a series colour are its data only.
                anno.legend(move |(px, py)| {
                    Rectangle::new([(px, py - 1), (px + 16, py + 1)], colour.filled())
                });
                anno
            };
            if legend {
                anno.label(if s.label.is_empty() {
                    format!("series {}", j + 1)
                } else {
                    s.label.clone()
                });
            }
        }
        if legend {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font(self.tick_font.clone())
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(0x88, 0x88, 0x88))
                .draw()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(label: &str, x: Vec<f64>, y: Vec<f64>) -> Series {
        Series {
            label: label.into(),
            x,
            y,
            style: Style::Line,
        }
    }

    fn panel(y_label: &str, series: Vec<Series>) -> Panel {
        Panel {
            y_label: y_label.into(),
            series,
            ..Panel::default()
        }
    }

    fn figure(panels: Vec<Panel>) -> Figure {
        Figure {
            title: "Test figure".into(),
            x_label: "t [s]".into(),
            panels,
            ..Figure::default()
        }
    }

    fn ramp(n: usize) -> (Vec<f64>, Vec<f64>) {
        let x: Vec<f64> = (0..n).map(|i| i as f64 * 0.1).collect();
        let y = x.iter().map(|t| t.sin()).collect();
        (x, y)
    }

    /// Draws to a temporary file and reads it back.
    fn draw_to_string(fig: &Figure) -> String {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("fig.svg");
        draw_svg(fig, &path).unwrap();
        std::fs::read_to_string(&path).unwrap()
    }

    fn colour(j: usize) -> String {
        let RGBColor(r, g, b) = PALETTE[j];
        format!("#{r:02X}{g:02X}{b:02X}")
    }

    /// The vertex counts of the polylines drawn in series colour `j`, in document order.
    fn series_polylines(svg: &str, j: usize) -> Vec<usize> {
        let doc = roxmltree::Document::parse(svg).unwrap();
        doc.descendants()
            .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(&colour(j)))
            .map(|n| n.attribute("points").unwrap().split_whitespace().count())
            .collect()
    }

    fn texts(svg: &str) -> Vec<String> {
        let doc = roxmltree::Document::parse(svg).unwrap();
        doc.descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or("").trim().to_string())
            .collect()
    }

    /// The SVG is well-formed XML (even with markup characters in the text) and carries the
    /// title, both axis labels and the legend labels as text.
    #[test]
    fn svg_parses_and_contains_the_texts() {
        let (x, y) = ramp(50);
        let y2: Vec<f64> = y.iter().map(|v| v * 2.0).collect();
        let mut fig = figure(vec![
            panel(
                "F_z [N]",
                vec![
                    line("measured", x.clone(), y),
                    line("desired", x.clone(), y2),
                ],
            ),
            panel("delta [m]", vec![line("", x.clone(), x.clone())]),
        ]);
        fig.title = "Force & <mode> tracking".into();
        let svg = draw_to_string(&fig);
        let t = texts(&svg);
        for want in [
            "Force & <mode> tracking",
            "t [s]",
            "F_z [N]",
            "delta [m]",
            "measured",
            "desired",
        ] {
            assert!(t.iter().any(|s| s == want), "no text {want:?} in {t:?}");
        }
        // The single unlabelled series gets no legend: exactly two legend labels.
        assert!(!t.iter().any(|s| s.starts_with("series ")), "{t:?}");
    }

    /// Each series draws its own polyline in its own colour, so the polylines grow with the
    /// number of series (grid and axes are in other colours).
    #[test]
    fn polylines_grow_with_series() {
        let (x, y) = ramp(20);
        let count = |n: usize| {
            let series = (0..n)
                .map(|k| line("", x.clone(), y.iter().map(|v| v + k as f64).collect()))
                .collect();
            let svg = draw_to_string(&figure(vec![panel("y", series)]));
            (0..PALETTE.len())
                .map(|j| series_polylines(&svg, j).len())
                .collect::<Vec<_>>()
        };
        assert_eq!(count(1), vec![1, 0, 0, 0, 0, 0]);
        assert_eq!(count(3), vec![1, 1, 1, 0, 0, 0]);
        // Colour i in every panel: the second panel's first series is colour 0 again.
        let svg = draw_to_string(&figure(vec![
            panel("a", vec![line("", x.clone(), y.clone())]),
            panel("b", vec![line("", x.clone(), y.clone())]),
        ]));
        assert_eq!(series_polylines(&svg, 0), vec![20, 20]);
    }

    /// NaN and infinity break a line into segments instead of failing.
    #[test]
    fn non_finite_values_split_a_line() {
        let x = vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let y = vec![1.0, 2.0, f64::NAN, 3.0, 4.0, f64::INFINITY, 5.0];
        let svg = draw_to_string(&figure(vec![panel("y", vec![line("", x, y)])]));
        // The lone last sample is a segment of one point: not drawn.
        assert_eq!(series_polylines(&svg, 0), vec![2, 2]);
    }

    /// A step series has 2n - 1 vertices for n samples (a line has n).
    #[test]
    fn step_doubles_the_vertices() {
        let x = vec![0.0, 1.0, 2.0, 3.0, 4.0];
        let y = vec![0.0, 1.0, 1.0, 0.0, 1.0];
        let mut s = line("mode", x, y);
        let svg = draw_to_string(&figure(vec![panel("flag", vec![s.clone()])]));
        assert_eq!(series_polylines(&svg, 0), vec![5]);
        s.style = Style::Step;
        let svg = draw_to_string(&figure(vec![panel("flag", vec![s])]));
        assert_eq!(series_polylines(&svg, 0), vec![9]);
        assert_eq!(
            staircase(&[(0.0, 0.0), (1.0, 1.0), (2.0, 0.5)]),
            vec![(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (2.0, 1.0), (2.0, 0.5)]
        );
    }

    /// Log axes leave out non-positive samples (splitting the line there) and label decades.
    #[test]
    fn log_axes_ignore_non_positive_points() {
        let x = vec![-1.0, 0.0, 1.0, 10.0, 100.0, 1000.0];
        let y = vec![1e-3, 1e-2, 0.0, 1e-1, 1.0, 10.0];
        let mut fig = figure(vec![Panel {
            log_y: true,
            ..panel("error [m]", vec![line("", x, y)])
        }]);
        fig.log_x = true;
        let svg = draw_to_string(&fig);
        // (1, 0) is dropped on the log y axis; (-1, ..) and (0, ..) on the log x axis.
        assert_eq!(series_polylines(&svg, 0), vec![3]);
        let t = texts(&svg);
        assert!(t.iter().any(|s| s == "100"), "{t:?}");
        assert!(t.iter().any(|s| s == "0.1"), "{t:?}");
    }

    /// Points style draws one marker a sample and no line.
    #[test]
    fn points_draw_markers() {
        let (x, y) = ramp(7);
        let mut s = line("samples", x, y);
        s.style = Style::Points;
        let svg = draw_to_string(&figure(vec![panel("y", vec![s])]));
        assert!(series_polylines(&svg, 0).is_empty());
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let circles = doc
            .descendants()
            .filter(|n| n.has_tag_name("circle") && n.attribute("fill") == Some(&colour(0)))
            .count();
        assert_eq!(circles, 7 + 1, "seven samples and the legend marker");
    }

    /// A fixed range clips the line at the frame: the part outside is not drawn.
    #[test]
    fn fixed_ranges_clip() {
        let x = vec![0.0, 1.0, 2.0, 3.0];
        let y = vec![0.0, 10.0, 0.0, 0.5];
        let p = Panel {
            y_range: Some((-1.0, 5.0)),
            ..panel("y", vec![line("", x, y)])
        };
        let mut fig = figure(vec![p]);
        fig.x_range = Some((0.0, 3.0));
        let svg = draw_to_string(&fig);
        // Up to y = 5 on the way to the peak, then from y = 5 back down to the end.
        assert_eq!(series_polylines(&svg, 0), vec![2, 3]);
        // Out through the top and back: two parts, each ending or starting on the edge.
        let parts = clip_polyline(&[(0.5, 0.5), (0.5, 2.0), (0.5, 0.25)]);
        assert_eq!(parts.len(), 2);
        assert_eq!((parts[0].len(), parts[1].len()), (2, 2));
        assert!((parts[0][1].1 - 1.0).abs() < 1e-6 && (parts[1][0].1 - 1.0).abs() < 1e-6);
        assert_eq!((parts[0][0], parts[1][1]), ((0.5, 0.5), (0.5, 0.25)));
        // Entirely outside: nothing.
        assert!(clip_polyline(&[(-1.0, 0.5), (-0.5, 2.0)]).is_empty());
    }

    /// The frames plotters draws around the plotting areas (black rectangles), as
    /// `[left, top, right, bottom]` in pixels, and the polylines in series colour `j`.
    #[allow(clippy::type_complexity)]
    fn frames_and_lines(svg: &str, j: usize) -> (Vec<[f64; 4]>, Vec<Vec<(f64, f64)>>) {
        let doc = roxmltree::Document::parse(svg).unwrap();
        let num = |n: &roxmltree::Node, a: &str| n.attribute(a).unwrap().parse::<f64>().unwrap();
        let frames = doc
            .descendants()
            .filter(|n| n.has_tag_name("rect") && n.attribute("stroke") == Some("#000000"))
            .map(|n| {
                let (x, y) = (num(&n, "x"), num(&n, "y"));
                [x, y, x + num(&n, "width"), y + num(&n, "height")]
            })
            .collect();
        let lines = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline") && n.attribute("stroke") == Some(&colour(j)))
            .map(|n| {
                n.attribute("points")
                    .unwrap()
                    .split_whitespace()
                    .map(|p| {
                        let (x, y) = p.split_once(',').unwrap();
                        (x.parse().unwrap(), y.parse().unwrap())
                    })
                    .collect()
            })
            .collect();
        (frames, lines)
    }

    /// A line that leaves the plotting area ends where it crosses the frame on the screen (not
    /// where plotters would move its next vertex onto the edge), on linear and log axes.
    #[test]
    fn clipped_lines_end_on_the_frame() {
        // y = x from 1 to 1000 under a y axis up to 10: it leaves through the top at x = 10.
        let s = line("", vec![1.0, 1000.0], vec![1.0, 1000.0]);
        for (log_x, log_y) in [(false, false), (true, false), (false, true), (true, true)] {
            let p = Panel {
                log_y,
                y_range: Some((1.0, 10.0)),
                ..panel("y", vec![s.clone()])
            };
            let mut fig = figure(vec![p]);
            fig.log_x = log_x;
            fig.x_range = Some((1.0, 1000.0));
            let (frames, lines) = frames_and_lines(&draw_to_string(&fig), 0);
            let ctx = format!("log x {log_x}, log y {log_y}: {frames:?} {lines:?}");
            assert_eq!((frames.len(), lines.len()), (1, 1), "{ctx}");
            let ([left, top, right, bottom], line) = (frames[0], &lines[0]);
            // Straight on the screen: at 1/3 of the width when the y axis is log (y = 10 is
            // a third of the way to 1000 in log10), else at 9/999.
            let frac = if log_y { 1.0 / 3.0 } else { 9.0 / 999.0 };
            let want = [(left, bottom), (left + frac * (right - left), top)];
            assert_eq!(line.len(), 2, "{ctx}");
            for (got, want) in line.iter().zip(want) {
                assert!(
                    (got.0 - want.0).abs() <= 1.5 && (got.1 - want.1).abs() <= 1.5,
                    "{ctx}"
                );
            }
        }
    }

    /// A constant series still gets a range of non-zero width around its value.
    #[test]
    fn constant_series_gets_a_visible_range() {
        assert_eq!(auto_range(0.0, 0.0, false), Some((-1.0, 1.0)));
        let (lo, hi) = auto_range(5.0, 5.0, false).unwrap();
        assert!((lo - 4.5).abs() < 1e-12 && (hi - 5.5).abs() < 1e-12);
        let (lo, hi) = auto_range(1e-3, 1e-3, true).unwrap();
        assert!((lo - 5e-4).abs() < 1e-12 && (hi - 2e-3).abs() < 1e-12);
        let (lo, hi) = auto_range(0.0, 10.0, false).unwrap();
        assert!((lo + 0.5).abs() < 1e-12 && (hi - 10.5).abs() < 1e-12);
        let svg = draw_to_string(&figure(vec![panel(
            "n",
            vec![line("", vec![0.0, 1.0], vec![3.0, 3.0])],
        )]));
        assert_eq!(series_polylines(&svg, 0), vec![2]);
    }

    /// The labels of an axis's ticks.
    fn labels(range: (f64, f64), log: bool, target: usize) -> Vec<String> {
        let a = Axis::new(range, log, target);
        a.bold.iter().map(|&v| a.label(v)).collect()
    }

    /// On every axis, plotters' ticks lie inside the range, ascending, at least two and about
    /// as many as asked; their labels are distinct, short and round; log ticks are powers of
    /// ten when the axis spans three decades or more, else 1, 2 or 5 times a power of ten (or
    /// round linear values when no power of ten is near).
    #[test]
    fn ticks_lie_inside_and_read_well() {
        let mut cases = vec![
            ((-0.05, 1.05), false),
            ((0.0, 4e-4), false),
            ((-2500.0, 12000.0), false),
            ((0.05, 0.95), false),
            ((-1.5e7, 3.0e7), false),
            ((0.24, 0.31), false),
            ((1e-6, 1e2), true),
            ((0.95e-4, 3.2e-4), true),
            ((0.9, 11.0), true),
            ((0.03, 0.08), true),
            ((0.11, 9.9), true),
            ((0.5, 60.0), true),
            ((2e-3, 3e5), true),
            ((1e-30, 1e30), true),
        ];
        // Ranges the auto range makes of data from 1e-12 to 1e12 wide, at several offsets.
        for e in -12..=12 {
            let w = 10f64.powi(e);
            for off in [0.0, -0.3, 7.0, -1234.5] {
                let lo = off * w;
                cases.push((auto_range(lo, lo + w * 1.7, false).unwrap(), false));
            }
            cases.push((auto_range(w, w * 3.3, true).unwrap(), true));
            cases.push((auto_range(w, w * 1e3, true).unwrap(), true));
        }
        for ((lo, hi), log) in cases {
            for target in [3, 4, 8, 10] {
                let a = Axis::new((lo, hi), log, target);
                let ctx = format!("{lo}..{hi} log {log} target {target}: {:?}", a.bold);
                let t = &a.bold;
                assert!(t.len() >= 2 && t.len() <= target + 2, "{ctx}");
                assert!(t.windows(2).all(|w| w[0] < w[1]), "{ctx}");
                let slack = 1e-9 * (hi - lo);
                assert!(
                    t.iter().all(|&v| v >= lo - slack && v <= hi + slack),
                    "{ctx}"
                );
                let l = labels((lo, hi), log, target);
                for (i, s) in l.iter().enumerate() {
                    assert!(s.len() <= 10, "{ctx}: long label {s:?}");
                    assert!(!l[..i].contains(s), "{ctx}: repeated label {s:?}");
                    // The label reads back as the tick, to its rounding.
                    let v: f64 = s.parse().unwrap();
                    let tol = if log { 1e-6 * t[i] } else { 1e-6 * (hi - lo) };
                    assert!((v - t[i]).abs() <= tol, "{ctx}: {s:?} for {}", t[i]);
                }
                if log {
                    let decades = (hi / lo).log10();
                    let mantissa = |v: f64| v / 10f64.powi(exponent(v));
                    let round = |m: f64| (m - m.round()).abs() < 1e-9;
                    if decades >= 3.0 {
                        assert!(t.iter().all(|&v| (mantissa(v) - 1.0).abs() < 1e-9), "{ctx}");
                    } else if t.iter().all(|&v| round(mantissa(v))) {
                        // 1 to 9 times a power of ten.
                    } else {
                        // Linear ticks: one step between all of them.
                        let step = t[1] - t[0];
                        assert!(
                            t.windows(2)
                                .all(|w| (w[1] - w[0] - step).abs() < 1e-9 * step)
                        );
                    }
                }
            }
        }
    }

    /// Examples of the labels: decimals the step needs, scientific notation for tiny and huge
    /// values, plotters' plain-or-scientific powers of ten on log axes.
    #[test]
    fn tick_label_examples() {
        assert_eq!(
            labels((-0.05, 1.05), false, 6),
            ["0.0", "0.2", "0.4", "0.6", "0.8", "1.0"]
        );
        assert_eq!(
            labels((0.0, 4e-4), false, 5),
            ["0", "1e-4", "2e-4", "3e-4", "4e-4"]
        );
        assert_eq!(labels((0.05, 0.95), false, 5), ["0.2", "0.4", "0.6", "0.8"]);
        assert_eq!(
            labels((-2500.0, 12000.0), false, 8),
            [
                "-2000", "0", "2000", "4000", "6000", "8000", "10000", "12000"
            ]
        );
        assert_eq!(labels((-1.5e7, 3.0e7), false, 4), ["0", "2e7"]);
        assert_eq!(labels((1e-3, 1.5), true, 8), ["0.001", "0.01", "0.1", "1"]);
        assert_eq!(
            labels((1e-6, 1e2), true, 4),
            ["1e-6", "1e-4", "0.01", "1", "100"]
        );
        assert_eq!(labels((0.95e-4, 3.2e-4), true, 4), ["1e-4", "2e-4", "3e-4"]);
        assert_eq!(labels((0.9, 11.0), true, 4), ["1", "2", "5", "10"]);
        assert_eq!(labels((0.5, 60.0), true, 4), ["1", "10"]);
        assert_eq!(
            labels((0.5, 60.0), true, 6),
            ["0.5", "1", "2", "5", "10", "20", "50"]
        );
        assert_eq!(labels((0.03, 0.08), true, 4), ["0.04", "0.06", "0.08"]);
    }

    /// Each invalid input gives an error naming the figure and the problem.
    #[test]
    fn errors_name_the_problem() {
        let err = |fig: &Figure, path: &Path| format!("{:#}", draw_svg(fig, path).unwrap_err());
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("e.svg");

        let e = err(&figure(vec![]), &path);
        assert!(e.contains("Test figure") && e.contains("no panels"), "{e}");

        let e = err(
            &figure(vec![panel(
                "F [N]",
                vec![line("f", vec![0.0, 1.0], vec![1.0])],
            )]),
            &path,
        );
        assert!(
            e.contains("Test figure")
                && e.contains("'F [N]'")
                && e.contains("x has 2 values but y has 1"),
            "{e}"
        );

        let (x, y) = ramp(5);
        let good = panel("ok", vec![line("", x, y)]);
        let nan = panel(
            "n [-]",
            vec![line("", vec![0.0, 1.0], vec![f64::NAN, f64::NAN])],
        );
        let e = err(&figure(vec![good.clone(), nan]), &path);
        assert!(
            e.contains("panel 1 'n [-]'") && e.contains("no finite data"),
            "{e}"
        );

        let neg = Panel {
            log_y: true,
            ..panel("err", vec![line("", vec![0.0, 1.0], vec![-1.0, 0.0])])
        };
        let e = err(&figure(vec![neg]), &path);
        assert!(e.contains("no finite positive data"), "{e}");

        let bad_range = Panel {
            y_range: Some((1.0, 1.0)),
            ..good.clone()
        };
        let e = err(&figure(vec![bad_range]), &path);
        assert!(e.contains("y range"), "{e}");

        let e = err(
            &figure(vec![good.clone()]),
            &dir.path().join("missing/fig.svg"),
        );
        assert!(
            e.contains("Test figure") && e.contains("cannot write"),
            "{e}"
        );
        assert!(!path.exists(), "no file is written for an invalid figure");

        let mut small = figure(vec![good]);
        small.width = 10;
        let e = err(&small, &path);
        assert!(e.contains("width 10"), "{e}");
    }

    /// Extreme and degenerate inputs give a figure or an error, never a panic.
    #[test]
    fn extreme_inputs_do_not_panic() {
        let cases: Vec<(Vec<f64>, Vec<f64>)> = vec![
            (vec![0.0, 1.0], vec![-1e308, 1e308]),
            (vec![-1e308, 1e308], vec![0.0, 1.0]),
            (vec![0.0, 1.0], vec![5e-324, 1e-323]),
            (vec![0.0, 1.0], vec![1e9, 1e9 + 1e-7]),
            (vec![2.0, 2.0, 2.0], vec![1.0, 2.0, 3.0]),
            (vec![1.0], vec![1.0]),
            (vec![f64::NEG_INFINITY, 0.0, 1.0], vec![0.0, f64::NAN, 1.0]),
        ];
        for (x, y) in cases {
            for (log_x, log_y) in [(false, false), (true, true)] {
                for style in [Style::Line, Style::Step, Style::Points] {
                    let s = Series {
                        label: "s".into(),
                        x: x.clone(),
                        y: y.clone(),
                        style,
                    };
                    let p = Panel {
                        log_y,
                        ..panel("y", vec![s, line("", vec![], vec![])])
                    };
                    let mut fig = figure(vec![p]);
                    fig.log_x = log_x;
                    if let Ok(svg) = render_svg(&fig) {
                        roxmltree::Document::parse(&svg).unwrap();
                    }
                }
            }
        }
        // Data entirely outside a fixed x range: an error, not an empty panel.
        let mut fig = figure(vec![panel(
            "y",
            vec![line("", vec![0.0, 1.0], vec![0.0, 1.0])],
        )]);
        fig.x_range = Some((5.0, 6.0));
        let e = format!("{:#}", render_svg(&fig).unwrap_err());
        assert!(e.contains("within the x range"), "{e}");
    }

    /// The same figure gives a byte-identical file.
    #[test]
    fn deterministic() {
        let (x, y) = ramp(200);
        let mut step = line(
            "mode",
            x.clone(),
            y.iter().map(|v| (*v > 0.0) as u8 as f64).collect(),
        );
        step.style = Style::Step;
        let fig = figure(vec![
            panel(
                "F [N]",
                vec![line("a", x.clone(), y.clone()), line("b", x, y)],
            ),
            panel("mode", vec![step]),
        ]);
        let a = draw_to_string(&fig);
        let b = draw_to_string(&fig);
        assert!(!a.is_empty());
        assert_eq!(a.as_bytes(), b.as_bytes());
    }
}
