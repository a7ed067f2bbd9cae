//! Minimal self-contained SVG line plots (axes with ticks, labels with units, legend), so reports
//! need no plotting runtime and embed inline in HTML.

use std::fmt::Write;

pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Draw markers only (scatter), no line.
    pub markers: bool,
    pub dashed: bool,
}

impl Series {
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            label: label.into(),
            points,
            markers: false,
            dashed: false,
        }
    }
    pub fn dashed(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            dashed: true,
            ..Series::line(label, points)
        }
    }
    pub fn scatter(label: impl Into<String>, points: Vec<(f64, f64)>) -> Series {
        Series {
            markers: true,
            ..Series::line(label, points)
        }
    }
}

pub struct Plot {
    pub title: String,
    pub xlabel: String,
    pub ylabel: String,
    pub series: Vec<Series>,
    /// Fixed axis ranges (otherwise from the data).
    pub xrange: Option<(f64, f64)>,
    pub yrange: Option<(f64, f64)>,
}

const COLOURS: &[&str] = &[
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
    "#7f7f7f", "#bcbd22",
];

/// A "nice" tick step for a range (1, 2 or 5 times a power of ten, about 5 ticks).
/// Ticks drawn per axis at most (about 5 are wanted).
const MAX_TICKS: usize = 50;

fn tick_step(span: f64) -> f64 {
    if span <= 0.0 || !span.is_finite() {
        return 1.0;
    }
    let raw = span / 5.0;
    let p = 10f64.powf(raw.log10().floor());
    let m = raw / p;
    let k = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    k * p
}

fn fmt_tick(v: f64, step: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if v.abs() >= 1e4 || v.abs() < 1e-3 {
        return format!("{v:.1e}");
    }
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    format!("{v:.decimals$}")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

impl Plot {
    pub fn new(title: &str, xlabel: &str, ylabel: &str) -> Plot {
        Plot {
            title: title.into(),
            xlabel: xlabel.into(),
            ylabel: ylabel.into(),
            series: Vec::new(),
            xrange: None,
            yrange: None,
        }
    }

    fn range(&self, pick: impl Fn(&(f64, f64)) -> f64) -> (f64, f64) {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for s in &self.series {
            for p in &s.points {
                let v = pick(p);
                if v.is_finite() {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
        if !lo.is_finite() {
            return (0.0, 1.0);
        }
        // a span below the rounding of the values themselves cannot be ticked (and would make
        // the tick loops step by less than the spacing of f64s there)
        if hi - lo < 1e-300 || hi - lo < 1e-12 * lo.abs().max(hi.abs()) {
            let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
            return (lo - d, hi + d);
        }
        (lo, hi)
    }

    pub fn render(&self) -> String {
        let (w, h) = (640.0, 400.0);
        let (l, r, t, b) = (78.0, 170.0, 34.0, 52.0);
        let (pw, ph) = (w - l - r, h - t - b);
        let (mut x0, mut x1) = self.xrange.unwrap_or_else(|| self.range(|p| p.0));
        let (mut y0, mut y1) = self.yrange.unwrap_or_else(|| self.range(|p| p.1));
        let (xs, ys) = (tick_step(x1 - x0), tick_step(y1 - y0));
        if self.xrange.is_none() {
            x0 = (x0 / xs).floor() * xs;
            x1 = (x1 / xs).ceil() * xs;
        }
        if self.yrange.is_none() {
            y0 = (y0 / ys).floor() * ys;
            y1 = (y1 / ys).ceil() * ys;
        }
        let sx = |x: f64| l + (x - x0) / (x1 - x0) * pw;
        let sy = |y: f64| t + ph - (y - y0) / (y1 - y0) * ph;
        let mut s = String::new();
        let _ = write!(
            s,
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="sans-serif" font-size="12">"#
        );
        let _ = write!(
            s,
            r##"<rect width="{w}" height="{h}" fill="white"/><text x="{}" y="20" text-anchor="middle" font-size="14">{}</text>"##,
            l + pw / 2.0,
            esc(&self.title)
        );
        // ticks and grid
        let mut v = (x0 / xs).ceil() * xs;
        // at most MAX_TICKS: a given range (xrange/yrange) need not match the tick step
        for _ in 0..MAX_TICKS {
            if v > x1 + xs * 1e-9 {
                break;
            }
            let x = sx(v);
            let _ = write!(
                s,
                r##"<line x1="{x:.1}" y1="{t}" x2="{x:.1}" y2="{:.1}" stroke="#e0e0e0"/><text x="{x:.1}" y="{:.1}" text-anchor="middle">{}</text>"##,
                t + ph,
                t + ph + 16.0,
                fmt_tick(v, xs)
            );
            v += xs;
        }
        let mut v = (y0 / ys).ceil() * ys;
        // at most MAX_TICKS: a given range (xrange/yrange) need not match the tick step
        for _ in 0..MAX_TICKS {
            if v > y1 + ys * 1e-9 {
                break;
            }
            let y = sy(v);
            let _ = write!(
                s,
                r##"<line x1="{l}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#e0e0e0"/><text x="{:.1}" y="{:.1}" text-anchor="end">{}</text>"##,
                l + pw,
                l - 6.0,
                y + 4.0,
                fmt_tick(v, ys)
            );
            v += ys;
        }
        let _ = write!(
            s,
            r##"<rect x="{l}" y="{t}" width="{pw}" height="{ph}" fill="none" stroke="black"/>"##
        );
        let _ = write!(
            s,
            r#"<text x="{:.1}" y="{:.1}" text-anchor="middle">{}</text>"#,
            l + pw / 2.0,
            h - 12.0,
            esc(&self.xlabel)
        );
        let _ = write!(
            s,
            r#"<text x="16" y="{:.1}" text-anchor="middle" transform="rotate(-90 16 {:.1})">{}</text>"#,
            t + ph / 2.0,
            t + ph / 2.0,
            esc(&self.ylabel)
        );
        let _ = write!(
            s,
            r#"<clipPath id="c"><rect x="{l}" y="{t}" width="{pw}" height="{ph}"/></clipPath><g clip-path="url(#c)">"#
        );
        for (k, se) in self.series.iter().enumerate() {
            let c = COLOURS[k % COLOURS.len()];
            if se.markers {
                for p in se
                    .points
                    .iter()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                {
                    let _ = write!(
                        s,
                        r#"<circle cx="{:.1}" cy="{:.1}" r="3" fill="{c}"/>"#,
                        sx(p.0),
                        sy(p.1)
                    );
                }
            } else {
                let pts: Vec<String> = se
                    .points
                    .iter()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .map(|p| format!("{:.1},{:.1}", sx(p.0), sy(p.1)))
                    .collect();
                let dash = if se.dashed {
                    r#" stroke-dasharray="6,4""#
                } else {
                    ""
                };
                let _ = write!(
                    s,
                    r#"<polyline points="{}" fill="none" stroke="{c}" stroke-width="1.6"{dash}/>"#,
                    pts.join(" ")
                );
            }
        }
        s.push_str("</g>");
        for (k, se) in self.series.iter().enumerate() {
            let c = COLOURS[k % COLOURS.len()];
            let y = t + 10.0 + 18.0 * k as f64;
            let x = l + pw + 12.0;
            let _ = write!(
                s,
                r#"<line x1="{x}" y1="{y}" x2="{}" y2="{y}" stroke="{c}" stroke-width="2"/><text x="{}" y="{}">{}</text>"#,
                x + 20.0,
                x + 26.0,
                y + 4.0,
                esc(&se.label)
            );
        }
        s.push_str("</svg>\n");
        s
    }
}
