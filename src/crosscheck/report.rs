//! The cross-checker's report: one self-contained HTML page (inline SVG plots, one colour per
//! code, tables, pass/fail per check, versions, commands, timings), a Markdown summary and
//! `summary.json`.
//!
//! Every string printed comes from data (the case, stored references, a reused run's files):
//! each is escaped for the format it lands in, [`esc`] for HTML and [`md`] for Markdown.

use super::Summary;
use crate::analysis::laws;
use crate::analysis::svg::{Plot, Series};
use std::fmt::Write as _;
use std::path::Path;

/// The HTML entity of `c`, for the characters HTML (and Markdown, which passes HTML through)
/// acts on.
fn entity(c: char) -> Option<&'static str> {
    Some(match c {
        '&' => "&amp;",
        '<' => "&lt;",
        '>' => "&gt;",
        '"' => "&quot;",
        '\'' => "&#39;",
        _ => return None,
    })
}

/// Text for HTML element content and quoted attribute values.
pub(crate) fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match entity(c) {
            Some(e) => o.push_str(e),
            None => o.push(c),
        }
    }
    o
}

/// Text for one Markdown table cell or list item: HTML-escaped (Markdown passes HTML through),
/// the characters Markdown and its tables act on backslash-escaped, line breaks made spaces.
pub(crate) fn md(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        if let Some(e) = entity(c) {
            o.push_str(e);
            continue;
        }
        match c {
            '\\' | '`' | '*' | '_' | '[' | ']' | '|' | '#' | '!' => {
                o.push('\\');
                o.push(c);
            }
            c if c.is_control() => o.push(' '),
            c => o.push(c),
        }
    }
    o
}

fn num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.abs() >= 1e-3 && v.abs() < 1e4 {
        format!("{v:.4}")
    } else {
        format!("{v:.4e}")
    }
}

/// A timing, or "n/a" when it was not recorded.
fn opt(v: f64, f: &str) -> String {
    if !v.is_finite() {
        return "n/a".into();
    }
    if f == "{:.2}" {
        format!("{v:.2}")
    } else {
        format!("{v:.3e}")
    }
}

fn plots(s: &Summary) -> Vec<String> {
    let mut keys: Vec<String> = Vec::new();
    for c in s.codes.values() {
        for k in c.full.series.keys() {
            if !keys.contains(k) {
                keys.push(k.clone());
            }
        }
    }
    let mut out = Vec::new();
    for k in keys {
        let xlabel = if k.starts_with("final profile") {
            "x (m)"
        } else if s.kind == "column" {
            "T = t / sqrt(Hi/g)"
        } else {
            "t (s)"
        };
        let mut p = Plot::new(&k, xlabel, &k);
        for (name, c) in &s.codes {
            if let Some(v) = c.full.series.get(&k) {
                p.series.push(Series::line(name.clone(), v.clone()));
            }
        }
        out.push(p.render());
    }
    out
}

/// Write report.html, report.md and summary.json in `out`.
pub fn write(s: &Summary, out: &Path) -> Result<(), String> {
    let w = |name: &str, text: &str| {
        std::fs::write(out.join(name), text)
            .map_err(|e| format!("{}: {e}", out.join(name).display()))
    };
    w(
        "summary.json",
        &(serde_json::to_string_pretty(s).map_err(|e| e.to_string())? + "\n"),
    )?;
    let passed = s.checks.iter().filter(|c| c.pass).count();
    let all = s.checks.len();
    // the union of scalar metric names
    let mut mkeys: Vec<String> = Vec::new();
    for c in s.codes.values() {
        for k in c.metrics.keys() {
            if !mkeys.contains(k) {
                mkeys.push(k.clone());
            }
        }
    }
    // ---- Markdown ----
    let mut doc = format!(
        "# Cross-check: {}\n\n{}\n\n**{passed} of {all} checks pass.**\n\n| code | version | source | wall s | particle-steps/s | command |\n|---|---|---|---|---|---|\n",
        md(&s.case),
        md(&s.description)
    );
    for (n, c) in &s.codes {
        let _ = writeln!(
            doc,
            "| {} | {} | {} | {:.2} | {:.3e} | <code>{}</code> |",
            md(n),
            md(&c.version),
            md(&c.source),
            c.wall_s,
            c.particle_steps_per_s,
            md(&c.command)
        );
    }
    doc.push_str("\n| metric |");
    for n in s.codes.keys() {
        let _ = write!(doc, " {} |", md(n));
    }
    doc.push_str("\n|---|");
    for _ in s.codes.keys() {
        doc.push_str("---|");
    }
    doc.push('\n');
    for k in &mkeys {
        let _ = write!(doc, "| {} |", md(k));
        for c in s.codes.values() {
            let _ = write!(
                doc,
                " {} |",
                c.metrics.get(k).map_or("".into(), |v| num(*v))
            );
        }
        doc.push('\n');
    }
    doc.push_str("\n| check | codes | value | tolerance | result |\n|---|---|---|---|---|\n");
    for c in &s.checks {
        let _ = writeln!(
            doc,
            "| {} | {} | {:.3e} | {:.1e} | {} |",
            md(&c.metric),
            md(&c.codes.join(" vs ")),
            c.value,
            c.tolerance,
            if c.pass { "pass" } else { "**FAIL**" }
        );
    }
    doc.push_str("\nNamed differences and notes:\n\n");
    for n in &s.notes {
        let _ = writeln!(doc, "- {}", md(n));
    }
    w("report.md", &doc)?;
    // ---- HTML ----
    let mut h = String::from("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>esys-rs cross-check</title><style>body{font-family:sans-serif;margin:20px;max-width:1400px} table{border-collapse:collapse;margin:8px 0} td,th{border:1px solid #bbb;padding:3px 8px;font-size:13px} .pass{background:#d8f5d8} .fail{background:#f8d0d0} code{font-size:12px} svg{margin:4px;border:1px solid #eee}</style></head><body>");
    let _ = write!(
        h,
        "<h1>Cross-check: {}</h1><p>{}</p><p><b>{passed} of {all} checks pass.</b></p>",
        esc(&s.case),
        esc(&s.description)
    );
    h.push_str("<h2>Codes</h2><table><tr><th>code</th><th>version</th><th>source</th><th>wall s</th><th>particle-steps/s</th><th>command</th></tr>");
    for (n, c) in &s.codes {
        let _ = write!(h, "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td><code>{}</code></td></tr>", esc(n), esc(&c.version), esc(&c.source), opt(c.wall_s, "{:.2}"), opt(c.particle_steps_per_s, "{:.3e}"), esc(&c.command));
    }
    h.push_str("</table><h2>Metrics</h2><table><tr><th>metric</th>");
    for n in s.codes.keys() {
        let _ = write!(h, "<th>{}</th>", esc(n));
    }
    h.push_str("</tr>");
    for k in &mkeys {
        let _ = write!(h, "<tr><td>{}</td>", esc(k));
        for c in s.codes.values() {
            let _ = write!(
                h,
                "<td>{}</td>",
                c.metrics.get(k).map_or("".into(), |v| num(*v))
            );
        }
        h.push_str("</tr>");
    }
    h.push_str("</table><h2>Checks</h2><table><tr><th>check</th><th>codes</th><th>value</th><th>tolerance</th><th>result</th></tr>");
    for c in &s.checks {
        let _ = write!(
            h,
            "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{:.3e}</td><td>{:.1e}</td><td>{}</td></tr>",
            if c.pass { "pass" } else { "fail" },
            esc(&c.metric),
            esc(&c.codes.join(" vs ")),
            c.value,
            c.tolerance,
            if c.pass { "pass" } else { "FAIL" }
        );
    }
    h.push_str("</table><h2>Named differences and notes</h2><ul>");
    for n in &s.notes {
        let _ = write!(h, "<li>{}</li>", esc(n));
    }
    h.push_str("</ul><h2>Curves</h2><div>");
    for svg in plots(s) {
        h.push_str(&svg);
    }
    if s.kind == "column" {
        // where the run-outs sit against the experimental laws (Lube 2005, Lajeunesse 2005)
        let mut p = Plot::new(
            "Run-out against the experimental laws",
            "a = Hi / Li",
            "(Lf - Li) / Li",
        );
        let grid: Vec<f64> = (1..=60).map(|k| 0.1 * k as f64).collect();
        p.series.extend(laws::runout_series(&grid));
        for (n, c) in &s.codes {
            if let (Some(r), Some(a)) = (
                c.metrics.get("runout_normalised"),
                c.metrics.get("aspect_ratio"),
            ) {
                p.series.push(Series::scatter(n.clone(), vec![(*a, *r)]));
            }
        }
        h.push_str(&p.render());
    }
    h.push_str("</div></body></html>\n");
    w("report.html", &h)?;
    Ok(())
}
