//! `.geo` geometry files (ESyS `LSMGeometry` 1.1-1.3, as GenGeo writes them): reader and writer.
//!
//! The format is a whitespace-separated token stream; line breaks carry no meaning (ESyS reads it
//! with C++ `>>`, dossier §6.1):
//! `LSMGeometry V`, `BoundingBox x0 y0 z0 x1 y1 z1`, `PeriodicBoundaries b b b`, `Dimension 2D|3D`
//! (V >= 1.2), `GengeoVersion ver rev` (V = 1.3), `BeginParticles Simple N` + N x `x y z r id tag`,
//! `EndParticles`, optional `BeginConnect M` + M x `id1 id2 tag`, `EndConnect`.
//! Parsed with nom 8 over the token stream; every error names `file:line:col`, what was expected and
//! what was found. Mass is not stored in the file: ESyS gives unit density (`4/3 pi r^3`, or `pi r^2`
//! in 2D) until `setParticleDensity` is called (Parallel/GeometryReader.h, dossier §6.1).

use crate::error::{Error, Result, Source, Span};
use crate::math::{v3, Vec3};
use nom::bytes::complete::take_till1;
use nom::character::complete::multispace0;
use nom::{IResult, Parser};
use std::fmt::Write as _;
use std::path::Path;
use std::sync::Arc;

#[derive(Debug, Clone, PartialEq)]
pub struct GeoParticle {
    pub pos: Vec3,
    pub radius: f64,
    pub id: i64,
    pub tag: i64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct GeoBond {
    pub id1: i64,
    pub id2: i64,
    pub tag: i64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    /// "1.1", "1.2" or "1.3" as written in the file.
    pub version: String,
    pub bbox_min: Vec3,
    pub bbox_max: Vec3,
    pub periodic: [bool; 3],
    /// true for `Dimension 2D`.
    pub is_2d: bool,
    pub gengeo_version: Option<(String, String)>,
    pub particle_type: String,
    pub particles: Vec<GeoParticle>,
    pub bonds: Vec<GeoBond>,
}

impl Geometry {
    /// Unit-density mass ESyS gives a particle read from a .geo (Parallel/GeometryReader.h: M_PI).
    pub fn unit_mass(&self, r: f64) -> f64 {
        if self.is_2d {
            std::f64::consts::PI * r * r
        } else {
            4.0 / 3.0 * std::f64::consts::PI * r * r * r
        }
    }
}

/// A token of the stream with its byte offset.
struct Tok<'a> {
    text: &'a str,
    at: usize,
}

/// One whitespace-delimited token (nom): skip blanks, take up to the next blank.
fn token(i: &str) -> IResult<&str, &str> {
    let (i, _) = multispace0(i)?;
    take_till1(|c: char| c.is_whitespace()).parse(i)
}

struct Reader<'a> {
    src: &'a Arc<Source>,
    rest: &'a str,
}

impl<'a> Reader<'a> {
    fn offset(&self) -> usize {
        self.src.text.len() - self.rest.len()
    }

    fn next(&mut self, expected: &str) -> Result<Tok<'a>> {
        match token(self.rest) {
            Ok((rest, text)) => {
                let at = self.src.text.len() - rest.len() - text.len();
                self.rest = rest;
                Ok(Tok { text, at })
            }
            Err(_) => {
                let at = self.src.text.trim_end().len();
                Err(Error::at(
                    &Span::new(self.src, at, at),
                    format!("expected {expected}, found end of file"),
                ))
            }
        }
    }

    fn at_end(&self) -> bool {
        self.rest.trim().is_empty()
    }

    fn fail(&self, t: &Tok, expected: &str) -> Error {
        Error::at(
            &Span::new(self.src, t.at, t.at + t.text.len()),
            format!("expected {expected}, found '{}'", t.text),
        )
    }

    fn keyword(&mut self, kw: &str) -> Result<()> {
        let t = self.next(&format!("'{kw}'"))?;
        if t.text == kw {
            Ok(())
        } else {
            Err(self.fail(&t, &format!("'{kw}'")))
        }
    }

    fn float(&mut self, what: &str) -> Result<f64> {
        let t = self.next(what)?;
        match t.text.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(self.fail(&t, what)),
        }
    }

    fn int(&mut self, what: &str) -> Result<i64> {
        let t = self.next(what)?;
        t.text.parse::<i64>().map_err(|_| self.fail(&t, what))
    }

    fn flag(&mut self, what: &str) -> Result<bool> {
        let t = self.next(what)?;
        match t.text {
            "0" => Ok(false),
            "1" => Ok(true),
            _ => Err(self.fail(&t, what)),
        }
    }

    fn vec3(&mut self, what: &str) -> Result<Vec3> {
        Ok(v3(self.float(what)?, self.float(what)?, self.float(what)?))
    }
}

/// Read a `.geo` file from disk.
pub fn read_geo(path: &Path) -> Result<Geometry> {
    let src = Source::read(path)?;
    parse_geo(&src)
}

/// Parse `.geo` text.
pub fn parse_geo(src: &Arc<Source>) -> Result<Geometry> {
    let mut r = Reader {
        src,
        rest: &src.text,
    };
    let magic = r.next("'LSMGeometry'")?;
    let version = if magic.text == "LSMGeometry" {
        let v = r.next("a version number 1.1, 1.2 or 1.3")?;
        match v.text {
            "1.1" | "1.2" | "1.3" => v.text.to_string(),
            _ => return Err(r.fail(&v, "a version number 1.1, 1.2 or 1.3")),
        }
    } else if magic.text.starts_with("ESyS") {
        // ESyS treats a file-type token "ESyS..." as version 1.2 (GeometryInfo.cpp, dossier §6.1).
        "1.2".to_string()
    } else {
        return Err(r.fail(&magic, "'LSMGeometry' (an ESyS geometry file)"));
    };
    r.keyword("BoundingBox")?;
    let bbox_min = r.vec3("a number (bounding box minimum)")?;
    let bbox_max = r.vec3("a number (bounding box maximum)")?;
    for k in 0..3 {
        let (lo, hi, axis) = (bbox_min[k], bbox_max[k], ["x", "y", "z"][k]);
        let bad = if !(lo.is_finite() && hi.is_finite()) {
            Some(format!(
                "expected a finite bounding box, found {lo} .. {hi} on axis {axis}"
            ))
        } else if hi < lo {
            Some(format!(
                "expected a bounding box with max >= min, found max {hi} < min {lo} on axis {axis}"
            ))
        } else {
            None
        };
        if let Some(msg) = bad {
            let at = r.offset();
            return Err(Error::at(&Span::new(src, at, at), msg));
        }
    }
    r.keyword("PeriodicBoundaries")?;
    let periodic = [
        r.flag("0 or 1 (periodic flag)")?,
        r.flag("0 or 1 (periodic flag)")?,
        r.flag("0 or 1 (periodic flag)")?,
    ];
    let mut is_2d = false;
    if version != "1.1" {
        r.keyword("Dimension")?;
        let d = r.next("'2D' or '3D'")?;
        is_2d = match d.text {
            "2D" | "2d" => true,
            "3D" | "3d" => false,
            _ => return Err(r.fail(&d, "'2D' or '3D'")),
        };
    }
    let mut gengeo_version = None;
    if version == "1.3" {
        r.keyword("GengeoVersion")?;
        let a = r.next("a GenGeo version")?.text.to_string();
        let b = r.next("a GenGeo revision")?.text.to_string();
        gengeo_version = Some((a, b));
    }
    r.keyword("BeginParticles")?;
    let ptype = r.next("a particle type ('Simple')")?;
    if ptype.text != "Simple" {
        return Err(r.fail(&ptype, "particle type 'Simple'"));
    }
    let count_tok = r.next("the number of particles")?;
    let n: usize = count_tok
        .text
        .parse()
        .map_err(|_| r.fail(&count_tok, "the number of particles"))?;
    // The count is the file's word, not a promise: reserve no more than the rest of the file can
    // hold (a particle line has 6 fields, at least 12 bytes), so a corrupt count cannot allocate.
    let cap = n.min(r.rest.len() / 12);
    let mut particles = Vec::with_capacity(cap);
    let mut seen = std::collections::HashMap::with_capacity(cap);
    for _ in 0..n {
        let start = r.offset();
        let pos = r.vec3("a number (particle position)")?;
        let radius = r.float("a number (particle radius)")?;
        let id_tok = r.next("an integer particle id")?;
        let id: i64 = id_tok
            .text
            .parse()
            .map_err(|_| r.fail(&id_tok, "an integer particle id"))?;
        let tag = r.int("an integer particle tag")?;
        if !(radius.is_finite() && radius > 0.0) {
            return Err(Error::at(
                &Span::new(src, start, r.offset()),
                format!("expected a positive particle radius, found {radius}"),
            ));
        }
        if !pos.iter().all(|x| x.is_finite()) {
            return Err(Error::at(
                &Span::new(src, start, r.offset()),
                format!(
                    "expected a finite particle position, found ({}, {}, {})",
                    pos.x, pos.y, pos.z
                ),
            ));
        }
        if seen.insert(id, ()).is_some() {
            return Err(r.fail(&id_tok, "a particle id not used before"));
        }
        particles.push(GeoParticle {
            pos,
            radius,
            id,
            tag,
        });
    }
    r.keyword("EndParticles")?;
    let mut bonds = Vec::new();
    if !r.at_end() {
        r.keyword("BeginConnect")?;
        let m_tok = r.next("the number of bonds")?;
        let m: usize = m_tok
            .text
            .parse()
            .map_err(|_| r.fail(&m_tok, "the number of bonds"))?;
        for _ in 0..m {
            let a = r.next("a particle id")?;
            let id1: i64 = a
                .text
                .parse()
                .map_err(|_| r.fail(&a, "an integer particle id"))?;
            if !seen.contains_key(&id1) {
                return Err(r.fail(&a, "the id of a particle in the file"));
            }
            let b = r.next("a particle id")?;
            let id2: i64 = b
                .text
                .parse()
                .map_err(|_| r.fail(&b, "an integer particle id"))?;
            if !seen.contains_key(&id2) {
                return Err(r.fail(&b, "the id of a particle in the file"));
            }
            let tag = r.int("an integer bond tag")?;
            bonds.push(GeoBond { id1, id2, tag });
        }
        r.keyword("EndConnect")?;
    }
    if !r.at_end() {
        let t = r.next("end of file")?;
        return Err(r.fail(&t, "end of file"));
    }
    Ok(Geometry {
        version,
        bbox_min,
        bbox_max,
        periodic,
        is_2d,
        gengeo_version,
        particle_type: "Simple".into(),
        particles,
        bonds,
    })
}

/// Write `.geo` text. Numbers use Rust's shortest round-trip form, so write -> read is exact.
pub fn write_geo(g: &Geometry) -> String {
    let mut s = String::with_capacity(64 * g.particles.len() + 256);
    let v = |s: &mut String, a: &Vec3| {
        let _ = write!(s, "{} {} {}", a.x, a.y, a.z);
    };
    let _ = writeln!(s, "LSMGeometry {}", g.version);
    s.push_str("BoundingBox ");
    v(&mut s, &g.bbox_min);
    s.push(' ');
    v(&mut s, &g.bbox_max);
    s.push('\n');
    let b = |x: bool| if x { 1 } else { 0 };
    let _ = writeln!(
        s,
        "PeriodicBoundaries {} {} {}",
        b(g.periodic[0]),
        b(g.periodic[1]),
        b(g.periodic[2])
    );
    if g.version != "1.1" {
        let _ = writeln!(s, "Dimension {}", if g.is_2d { "2D" } else { "3D" });
    }
    if let Some((a, r)) = &g.gengeo_version {
        let _ = writeln!(s, "GengeoVersion {a} {r}");
    }
    let _ = writeln!(
        s,
        "BeginParticles\n{}\n{}",
        g.particle_type,
        g.particles.len()
    );
    for p in &g.particles {
        v(&mut s, &p.pos);
        let _ = writeln!(s, " {} {} {}", p.radius, p.id, p.tag);
    }
    let _ = writeln!(s, "EndParticles\nBeginConnect\n{}", g.bonds.len());
    for c in &g.bonds {
        let _ = writeln!(s, "{} {} {}", c.id1, c.id2, c.tag);
    }
    s.push_str("EndConnect\n");
    s
}

#[cfg(test)]
#[allow(clippy::approx_constant)] // values printed by ESyS, not constants
mod tests {
    use super::*;

    const TINY: &str = "LSMGeometry 1.2\nBoundingBox -2 -2 -2 2 2 2\nPeriodicBoundaries 0 0 0\nDimension 3D\nBeginParticles\nSimple\n2\n0.0 0.0 0.0 0.5 0 1\n1.0 0.0 0.0 0.5 1 1\nEndParticles\nBeginConnect\n1\n0 1 0\nEndConnect\n";

    #[test]
    fn reads_tiny() {
        let g = parse_geo(&Source::new("t.geo", TINY)).unwrap();
        assert_eq!(g.particles.len(), 2);
        assert_eq!(
            g.bonds,
            vec![GeoBond {
                id1: 0,
                id2: 1,
                tag: 0
            }]
        );
        // ESyS unit mass for r = 0.5: 0.523598776 (dossier §3.1, [RUN]).
        assert!((g.unit_mass(0.5) - 0.523598776).abs() < 1e-9);
    }

    #[test]
    fn error_names_place() {
        let bad = TINY.replace("1.0 0.0 0.0 0.5 1 1", "1.0 oops 0.0 0.5 1 1");
        let e = parse_geo(&Source::new("t.geo", bad))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("t.geo:9:5: error: expected a number (particle position), found 'oops'"),
            "{e}"
        );
    }
}
