//! `.geo` mutators: the particle count, particle fields (NaN radii, huge ids), truncated lines,
//! the header's box, periodicity and version, and the connection section.

use super::lines::line_spans;
use super::{values, Ctx, Mutator};
use crate::rng::Rng;

pub const MUTATORS: &[Mutator] = &[
    super::m("geo_count", count, 6),
    super::m("geo_field", field, 8),
    super::m("geo_cut_line", cut_line, 3),
    super::m("geo_header", header, 4),
    super::m("geo_extra_particles", extra_particles, 2),
    super::m("geo_connection", connection, 3),
];

const COUNTS: &[&str] = &[
    "0",
    "-1",
    "1",
    "3",
    "1000000000",
    "4294967297",
    "9223372036854775807",
    "18446744073709551615",
    "99999999999999999999",
    "1e9",
    "nan",
    "",
    "2 2",
];

fn text_lines(d: &[u8]) -> Vec<(usize, usize, String)> {
    line_spans(d)
        .into_iter()
        .map(|(s, e)| {
            (
                s,
                e,
                String::from_utf8_lossy(&d[s..e]).trim_end().to_string(),
            )
        })
        .collect()
}

/// Replace line `i`'s text (keeping its newline).
fn set_line(d: &mut Vec<u8>, span: (usize, usize), text: &str) {
    let nl = d[span.0..span.1].ends_with(b"\n");
    let mut t = text.as_bytes().to_vec();
    if nl {
        t.push(b'\n');
    }
    d.splice(span.0..span.1, t);
}

/// The count line after `Simple` or `BeginConnect`.
fn count(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = text_lines(d);
    let heads: Vec<usize> = (0..l.len().saturating_sub(1))
        .filter(|&i| l[i].2 == "Simple" || l[i].2 == "BeginConnect")
        .map(|i| i + 1)
        .collect();
    if heads.is_empty() {
        return false;
    }
    let i = *rng.pick(&heads);
    let c = *rng.pick(COUNTS);
    set_line(d, (l[i].0, l[i].1), c);
    true
}

/// The particle lines: six or more numeric fields.
fn particle_lines(l: &[(usize, usize, String)]) -> Vec<usize> {
    (0..l.len())
        .filter(|&i| {
            let f: Vec<&str> = l[i].2.split_whitespace().collect();
            f.len() >= 6 && f.iter().all(|x| x.parse::<f64>().is_ok())
        })
        .collect()
}

/// One field of a particle line: NaN radius, huge id, negative tag, and so on.
fn field(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = text_lines(d);
    let ps = particle_lines(&l);
    if ps.is_empty() {
        return false;
    }
    let i = *rng.pick(&ps);
    let mut f: Vec<String> = l[i].2.split_whitespace().map(String::from).collect();
    // radius (index 3) gets most attention: NaN and zero radii reach the grid and the contacts
    let k = if rng.chance(1, 3) {
        3
    } else {
        rng.below(f.len())
    };
    f[k] = rng.pick(values::GEO_NUMBERS).to_string();
    set_line(d, (l[i].0, l[i].1), &f.join(" "));
    true
}

fn cut_line(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = text_lines(d);
    if l.is_empty() {
        return false;
    }
    let i = rng.below(l.len());
    let t = &l[i].2;
    let cut = rng.below(t.len() + 1);
    let t: String = t.chars().take(cut).collect();
    set_line(d, (l[i].0, l[i].1), &t);
    true
}

const HEADERS: &[&str] = &[
    "LSMGeometry 9.9",
    "LSMGeometry",
    "LSMGeometry 1.2 extra",
    "BoundingBox nan 0 0 1 1 1",
    "BoundingBox 1 1 1 -1 -1 -1",
    "BoundingBox -1e308 -1e308 -1e308 1e308 1e308 1e308",
    "BoundingBox -1e6 -1e6 -1e6 1e6 1e6 1e6",
    "BoundingBox 0 0 0 0 0 0",
    "BoundingBox 0 0",
    "PeriodicBoundaries 1 1 1",
    "PeriodicBoundaries 2 0 0",
    "PeriodicBoundaries -1 0 0",
    "PeriodicBoundaries 1 0",
    "Dimension 2D",
    "Dimension 4D",
    "Dimension",
    "BeginParticles",
    "EndParticles",
    "Simple",
    "Tagged",
];

/// A header line replaced (or a section keyword added) from [`HEADERS`].
fn header(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = text_lines(d);
    let h = *rng.pick(HEADERS);
    let key = h.split(' ').next().unwrap_or(h);
    match l.iter().find(|x| x.2.starts_with(key)) {
        Some(x) if rng.chance(3, 4) => set_line(d, (x.0, x.1), h),
        _ => {
            let at = l.get(rng.below(l.len() + 1)).map_or(d.len(), |x| x.0);
            d.splice(at..at, format!("{h}\n").into_bytes());
        }
    }
    true
}

/// Copies of a particle line (duplicate ids, more particles than the count says).
fn extra_particles(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = text_lines(d);
    let ps = particle_lines(&l);
    if ps.is_empty() {
        return false;
    }
    let i = *rng.pick(&ps);
    let copies = 1 + rng.below(50);
    let line = format!("{}\n", l[i].2).repeat(copies);
    d.splice(l[i].1..l[i].1, line.into_bytes());
    true
}

/// A bond line with ids that may not exist.
fn connection(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let l = text_lines(d);
    let Some(end) = l.iter().position(|x| x.2 == "EndConnect") else {
        return false;
    };
    let ids = [
        "0",
        "1",
        "-1",
        "99999999",
        "9223372036854775807",
        "nan",
        "0.5",
    ];
    let line = format!("{} {} {}\n", rng.pick(&ids), rng.pick(&ids), rng.pick(&ids));
    let at = l[end].0;
    d.splice(at..at, line.into_bytes());
    true
}
