//! `esys.lsm.geometry`'s gouge generator: `GougeConfigPrms` and `GougeConfig`. A fault gouge
//! between two driving blocks: along y, a lattice pad, a random block, a gouge layer of grains,
//! a random block and a pad, packed in that order into one neighbour table.
//!
//! Measured on the installed ESyS 2.3.5 (reference_data/esys/findings/gouge.md; no source
//! read): the layout (the domain snapped to the lattice of the largest radius R, the layer
//! boundaries rounded to its layers), the sub-packings and their arguments, the order of the
//! draws, the tags, the connections, and `write()`'s file; the lattice phases are ESyS's to the
//! bit. The random fill runs the box packers' fitters in the shared table, whose geometry was
//! traced (findings/gouge_table.md): the stored packed gouge and its file are ESyS's to the
//! bit, and 8 of 8 further seeds end with ESyS's counts. Flat (2D) and periodic boxes are not
//! measured and are refused.

use super::collections::grain_collection;
use super::geometry::{Sphere, Spheres};
use super::grains::{gen_radius, pack_with_grains, PackPrms};
use super::packers::{bbox, circ};
use super::pairs::connection;
use super::sig::{opt, req, Args, Def, Ty::*};
use super::{Class, Host, LsmError, Method, Obj, Ret, Val};
use crate::math::{v3, Vec3};
use crate::model::packing::{self, lattice_count, Layer, PackSpec, Region};
use crate::sig;
use std::cell::RefCell;
use std::fmt::Write as _;
use std::rc::Rc;

const G: &str = "esys.lsm.geometry";

/// `GougeConfigPrms(bBox, padRadius, rndBlockPrms, rndGougePrms, maxInsertFails, ...)`.
pub struct GougePrms {
    lo: Vec3,
    hi: Vec3,
    pad: f64,
    /// block size, min and max radius
    block: (f64, f64, f64),
    /// gouge size, grain generator, connection tag
    gouge: (f64, Val, i64),
    fails: u64,
    circ: [bool; 3],
    tol: f64,
    conn_tol: f64,
    block_tag: i64,
}

impl GougePrms {
    /// The smallest and largest particle radius: the pad's, the blocks' and the generator's
    /// particles' (measured).
    fn radii(&self, host: &mut dyn Host) -> Result<(f64, f64), LsmError> {
        let gmin = gen_radius(&self.gouge.1, "getMinParticleRadius", host)?;
        let gmax = gen_radius(&self.gouge.1, "getMaxParticleRadius", host)?;
        Ok((
            self.pad.min(self.block.1).min(gmin),
            self.pad.max(self.block.2).max(gmax),
        ))
    }
}

const PRMS_METHODS: &[Method<GougePrms>] = &[
    Method {
        sig: sig!("getMinParticleRadius" []),
        body: |p, _, h| Ok(Val::Float(p.radii(h)?.0)),
    },
    Method {
        sig: sig!("getMaxParticleRadius" []),
        body: |p, _, h| Ok(Val::Float(p.radii(h)?.1)),
    },
    Method {
        sig: sig!("is2d" []),
        body: |p, _, _| Ok(Val::Bool(p.hi.z - p.lo.z == 0.0)),
    },
];

native!(GougePrms, |s| "GougeConfigPrms", PRMS_METHODS);

/// The layout of a gouge: its domain and its sub-packings (gouge.md §2), in ESyS's arithmetic.
struct Plan {
    lo: Vec3,
    hi: Vec3,
    /// X' - R + tol, for `write()`'s box and its particle filter
    write_x: f64,
    /// The neighbour table's top corner (its bottom is `lo`): the lattice's sphere extent
    table_hi: Vec3,
    /// (kind, box) in packing order; kind 0 pad, 1 block, 2 gouge
    boxes: Vec<(u8, Vec3, Vec3)>,
}

fn plan(p: &GougePrms, r: f64) -> Result<Plan, String> {
    let (s3, s83) = (3.0f64.sqrt(), (8.0f64 / 3.0).sqrt());
    let l = p.hi - p.lo;
    let nk = 1 + lattice_count(l.z / s3, r, 1.5, 1.0);
    let nj = 1 + lattice_count(l.y / s83, r, 1.5, 1.0);
    let ni = lattice_count(l.x, r, if nk > 1 && nj > 1 { 3.25 } else { -0.75 }, 2.0);
    let xm = (((p.lo.x + r) + 2.0 * r * (ni as f64 - 1.0)) + r) + r + r;
    let zm = ((p.lo.z + r) + ((nk as f64 - 1.0) + 1.0 / 3.0) * s3 * r) + r;
    let lo = p.lo.map(|x| (x + r) - r);
    let u = s83 * r;
    let b = |n: i64| ((lo.y + r) + n as f64 * u) + r;
    let top = nj as i64 - 1;
    let c = 0.5 * (lo.y + b(top));
    let (glo, ghi) = (c - p.gouge.0 / 2.0, c + p.gouge.0 / 2.0);
    let bsize = p.block.0;
    if 2.0 * bsize + p.gouge.0 > b(top) - lo.y {
        return Err(format!(
            "RuntimeError: Roughness size plus gouge size is greater than block size: 2*{bsize} + {} > {}",
            p.gouge.0,
            b(top) - lo.y
        ));
    }
    let f = |y: f64| ((y - lo.y) / u + 0.5).floor() as i64 - 1;
    let (n1, n2, n3, n4) = (
        f(glo - bsize).max(0),
        f(glo),
        f(ghi),
        f(ghi + bsize).min(top),
    );
    let box_y = |y0: f64, y1: f64| (v3(lo.x, y0, lo.z), v3(xm, y1, zm));
    let mut boxes = Vec::new();
    if p.pad < (glo - bsize) - lo.y {
        // a pad one layer high has the extent of a one-layer lattice (measured)
        let (a, mut z) = box_y(lo.y, b(n1));
        if n1 == 0 {
            z.x = xm + r;
            z.z = zm - r / s3;
        }
        boxes.push((0, a, z));
    }
    let (a, z) = box_y(b(n4), b(top));
    boxes.push((0, a, z));
    if bsize > 0.0 {
        let (a, z) = box_y(b(n1) - p.pad, b(n2));
        boxes.push((1, a, z));
        let (a, z) = box_y(b(n3), b(n4) + p.pad);
        boxes.push((1, a, z));
    }
    if p.gouge.0 > 0.0 {
        let (a, z) = box_y(b(n2) - p.block.2, b(n3) + p.block.2);
        boxes.push((2, a, z));
    }
    // the table's box, traced at CircularNeighbourTable's constructor (findings/gouge_table.md
    // §2): x to X' - R (18 of 20 boxes to the bit, the others 1 ulp low), y to B(N), z to the
    // top row's top in this grouping (20 of 20; `zm`'s grouping differs in the last bit)
    let h = s3 * r;
    let table_z = ((lo.z + r) + ((nk as f64 - 1.0) * h + h / 3.0)) + r;
    Ok(Plan {
        lo,
        hi: v3(xm, b(top), zm),
        write_x: xm - r + p.tol,
        table_hi: v3(xm - r, b(top), table_z),
        boxes,
    })
}

/// A generated gouge: particles in order, which sub-packing each came from, and the grains.
#[derive(Default)]
struct Made {
    spheres: Vec<Sphere>,
    /// per particle: 0 pad, 1 block, 2 gouge
    kind: Vec<u8>,
    /// grains as (id, indices into `spheres`)
    grains: Vec<(i64, Vec<usize>)>,
    write_x: f64,
    domain: (Vec3, Vec3),
}

/// A `GougeConfig`.
pub struct Gouge {
    prms: Rc<dyn super::Native>,
    made: RefCell<Made>,
}

impl Gouge {
    fn prms(&self) -> &GougePrms {
        self.prms
            .as_any()
            .downcast_ref::<GougePrms>()
            .expect("made from a GougeConfigPrms")
    }

    fn generate(&self, host: &mut dyn Host) -> Result<(), LsmError> {
        let p = self.prms();
        let err = |m: String| LsmError::call(format!("GougeConfig.generate(): {m}"));
        if p.hi.z - p.lo.z == 0.0 || p.circ.iter().any(|&c| c) {
            return Err(err("a flat (2D) or periodic gouge is part of ESyS-Particle 2.3.5 but not implemented in esys-rs yet: its layout there is not measured".into()));
        }
        let (min_r, r) = p.radii(host)?;
        let min_g = gen_radius(&p.gouge.1, "getMinGrainRadius", host)?;
        let max_g = gen_radius(&p.gouge.1, "getMaxGrainRadius", host)?;
        let plan = plan(p, r).map_err(err)?;
        let spec = |min_r: f64, max_r: f64, cpr: f64, lo: Vec3, hi: Vec3| PackSpec {
            min_r,
            max_r,
            cpr,
            max_fails: p.fails,
            region: Region::Box { lo, hi },
            circ: p.circ,
            tol: p.tol,
        };
        let layers: Vec<Layer> = plan
            .boxes
            .iter()
            .map(|&(k, lo, hi)| match k {
                0 => Layer {
                    spec: spec(p.pad, p.pad, p.pad, lo, hi),
                    fixed: true,
                    grains: false,
                },
                1 => Layer {
                    spec: spec(p.block.1, p.block.2, p.block.2, lo, hi),
                    fixed: false,
                    grains: false,
                },
                _ => Layer {
                    spec: spec(min_g, max_g, max_g, lo, hi),
                    fixed: false,
                    grains: true,
                },
            })
            .collect();
        // one table for all layers over the lattice's extent, its cells 4 min_r wide, indices
        // clamped to its box (traced: 594 of 594 inserts, 2763 of 2763 queries of the "packed"
        // deck; findings/gouge_table.md §1)
        let table = (plan.lo, plan.table_hi);
        let (packed, grains) = pack_with_grains(&p.gouge.1, host, |g, hook, work| {
            packing::pack_layers(table, min_r, &layers, g, hook, work)
        })?;
        let packed = packed.map_err(err)?;
        let mut m = Made {
            write_x: plan.write_x,
            domain: (plan.lo, plan.hi),
            ..Made::default()
        };
        for (layer, spheres) in layers.iter().zip(&packed) {
            if layer.grains {
                continue;
            }
            let kind = if layer.fixed { 0 } else { 1 };
            for s in spheres {
                m.kind.push(kind);
                m.spheres.push(Sphere {
                    id: 0,
                    tag: 0,
                    pos: s.pos,
                    radius: s.r,
                    mass: s.r * s.r * s.r,
                });
            }
        }
        for (k, parts) in grains.into_iter().enumerate() {
            let first = m.spheres.len();
            m.kind.extend(std::iter::repeat_n(2, parts.len()));
            m.spheres.extend(parts);
            m.grains
                .push((k as i64 + 1, (first..m.spheres.len()).collect()));
        }
        for (i, s) in m.spheres.iter_mut().enumerate() {
            s.id = i as i64;
        }
        *self.made.borrow_mut() = m;
        Ok(())
    }

    /// The spheres' extent, `(0,0,0)-(0,0,0)` before `generate()` (measured).
    fn bbox(&self) -> Val {
        let m = self.made.borrow();
        if m.spheres.is_empty() {
            return Val::BBox(Vec3::zeros(), Vec3::zeros());
        }
        let inf = Vec3::repeat(f64::MAX);
        let (lo, hi) = m.spheres.iter().fold((inf, -inf), |(lo, hi), s| {
            let r = Vec3::repeat(s.radius);
            (lo.inf(&(s.pos - r)), hi.sup(&(s.pos + r)))
        });
        Val::BBox(lo, hi)
    }

    /// Connections: pad and block particles closer than `r1 + r2 + connectionTol` (strictly),
    /// sorted by ids, with blockConnTag; then each grain's own pairs with its connTag.
    fn connections(&self) -> Vec<(i64, i64, i64)> {
        let (m, p) = (self.made.borrow(), self.prms());
        let near = |a: &Sphere, b: &Sphere| {
            let d = a.pos - b.pos;
            (d.x * d.x + d.y * d.y + d.z * d.z).sqrt() < a.radius + b.radius + p.conn_tol
        };
        let blocks: Vec<&Sphere> = (0..m.spheres.len())
            .filter(|&i| m.kind[i] < 2)
            .map(|i| &m.spheres[i])
            .collect();
        let mut out = Vec::new();
        for (k, a) in blocks.iter().enumerate() {
            for b in &blocks[k + 1..] {
                if near(a, b) {
                    out.push((a.id.min(b.id), a.id.max(b.id), p.block_tag));
                }
            }
        }
        out.sort();
        for (_, members) in &m.grains {
            for (k, &i) in members.iter().enumerate() {
                for &j in &members[k + 1..] {
                    let (a, b) = (&m.spheres[i], &m.spheres[j]);
                    if near(a, b) {
                        out.push((a.id.min(b.id), a.id.max(b.id), p.gouge.2));
                    }
                }
            }
        }
        out
    }

    fn tag_kind(&self, kind: u8, tag: i64) {
        let mut m = self.made.borrow_mut();
        let Made {
            spheres, kind: k, ..
        } = &mut *m;
        for (s, _) in spheres.iter_mut().zip(k.iter()).filter(|(_, &k)| k == kind) {
            s.tag = tag;
        }
    }

    /// `write(fileName)`: the "LSMGeometry 1.2" file ESyS writes, particles whose centre lies
    /// beyond X' - R + tol left out and every connection tagged 0, as ESyS does (gouge.md §6).
    fn geo_text(&self) -> String {
        let (m, p) = (self.made.borrow(), self.prms());
        let (lo, hi) = m.domain;
        let g6 = |x: f64| crate::output::fmt::fmt_g(x, 6);
        let g12 = |x: f64| crate::output::fmt::fmt_g(x, 12);
        let kept: Vec<&Sphere> = m.spheres.iter().filter(|s| s.pos.x <= m.write_x).collect();
        let mut t = String::from("LSMGeometry 1.2\n");
        let _ = writeln!(
            t,
            "BoundingBox {} {} {} {} {} {}",
            g6(lo.x),
            g6(lo.y),
            g6(lo.z),
            g6(m.write_x),
            g6(hi.y + p.tol),
            g6(hi.z + p.tol)
        );
        t.push_str("PeriodicBoundaries 0 0 0\nDimension 3D\nBeginParticles\nSimple\n");
        let _ = writeln!(t, "{}", kept.len());
        for s in kept {
            let _ = writeln!(
                t,
                "{} {} {} {} {} {}",
                g12(s.pos.x),
                g12(s.pos.y),
                g12(s.pos.z),
                g12(s.radius),
                s.id,
                s.tag
            );
        }
        let conns = self.connections();
        let _ = writeln!(t, "EndParticles\nBeginConnect\n{}", conns.len());
        // every connection with tag 0, whatever getConnectionList says (measured)
        for (a, b, _) in conns {
            let _ = writeln!(t, "{a} {b} 0");
        }
        t.push_str("EndConnect");
        t
    }

    /// `writeVtkXml(fileName)`: every particle as a point (radius, tag, id), every connection
    /// as a line cell with its tag.
    fn vtk_text(&self) -> String {
        let m = self.made.borrow();
        let g6 = |x: f64| crate::output::fmt::fmt_g(x, 6);
        let conns = self.connections();
        let mut t = String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n<UnstructuredGrid>\n");
        let _ = writeln!(t, "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n<Points>\n<DataArray NumberOfComponents=\"3\" type=\"Float32\" format=\"ascii\">", m.spheres.len(), conns.len());
        for s in &m.spheres {
            let _ = writeln!(t, "{} {} {}", g6(s.pos.x), g6(s.pos.y), g6(s.pos.z));
        }
        t.push_str("</DataArray>\n</Points>\n<PointData Scalars=\"radius\">\n<DataArray type=\"Float32\" Name=\"radius\" NumberOfComponents=\"1\" format=\"ascii\">\n");
        for s in &m.spheres {
            let _ = writeln!(t, "{}", g6(s.radius));
        }
        t.push_str("</DataArray>\n<DataArray type=\"Int32\" Name=\"particleTag\" NumberOfComponents=\"1\" format=\"ascii\">\n");
        for s in &m.spheres {
            let _ = writeln!(t, "{}", s.tag);
        }
        t.push_str("</DataArray>\n<DataArray type=\"Int32\" Name=\"Id\" NumberOfComponents=\"1\" format=\"ascii\">\n");
        for s in &m.spheres {
            let _ = writeln!(t, "{}", s.id);
        }
        t.push_str("</DataArray>\n</PointData>\n<Cells>\n<DataArray type=\"Int32\" NumberOfComponents=\"1\" Name=\"connectivity\" format=\"ascii\">\n");
        for (a, b, _) in &conns {
            let _ = writeln!(t, "{a} {b}");
        }
        t.push_str("</DataArray><DataArray type=\"Int32\" NumberOfComponents=\"1\" Name=\"offsets\" format=\"ascii\">\n");
        for k in 0..conns.len() {
            let _ = writeln!(t, "{}", 2 * (k + 1));
        }
        t.push_str("</DataArray>\n<DataArray type=\"UInt8\" NumberOfComponents=\"1\" Name=\"types\" format=\"ascii\">\n");
        for _ in &conns {
            t.push_str("3\n");
        }
        t.push_str("</DataArray>\n</Cells>\n<CellData>\n<DataArray type=\"Int32\" NumberOfComponents=\"1\" Name=\"bondTag\" format=\"ascii\">\n");
        for (_, _, tag) in &conns {
            let _ = writeln!(t, "{tag}");
        }
        t.push_str("</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
        t
    }
}

/// Write a file the deck asked for (nothing under `check`).
fn write_file(a: &Args, text: String, host: &mut dyn Host) -> Ret {
    if host.check_only() {
        return Ok(Val::None);
    }
    let path = std::path::PathBuf::from(a.string("fileName"));
    let mut created = Vec::new();
    crate::output::write_whole(&path, text.as_bytes(), &mut created).map_err(LsmError::Err)?;
    Ok(Val::None)
}

fn spheres_val(m: &Made) -> Val {
    Val::Obj(Obj::Spheres(Rc::new(RefCell::new(Spheres {
        class: "SimpleSphereCollection",
        items: m.spheres.clone(),
    }))))
}

const GOUGE_METHODS: &[Method<Gouge>] = &[
    Method {
        sig: sig!("generate" []),
        body: |g, _, h| g.generate(h).map(|_| Val::None),
    },
    Method {
        sig: sig!("getParticleCollection" []),
        body: |g, _, _| Ok(spheres_val(&g.made.borrow())),
    },
    Method {
        sig: sig!("getGrainCollection" []),
        body: |g, _, _| {
            let m = g.made.borrow();
            let grains: Vec<(i64, Vec<Sphere>)> = m
                .grains
                .iter()
                .map(|(id, ix)| (*id, ix.iter().map(|&i| m.spheres[i]).collect()))
                .collect();
            Ok(grain_collection(&grains))
        },
    },
    Method {
        sig: sig!("getConnectionList" []),
        body: |g, _, _| {
            Ok(Val::List(
                g.connections()
                    .into_iter()
                    .map(|(a, b, t)| connection(a, b, t))
                    .collect(),
            ))
        },
    },
    Method {
        sig: sig!("getNumParticles" []),
        body: |g, _, _| Ok(Val::Int(g.made.borrow().spheres.len() as i64)),
    },
    Method {
        sig: sig!("getNumGrains" []),
        body: |g, _, _| Ok(Val::Int(g.made.borrow().grains.len() as i64)),
    },
    Method {
        sig: sig!("getDomainBBox" []),
        body: |g, _, _| Ok(g.bbox()),
    },
    Method {
        sig: sig!("getDomainBoundingBox" []),
        body: |g, _, _| Ok(g.bbox()),
    },
    Method {
        sig: sig!("getParticleBBox" []),
        body: |g, _, _| Ok(g.bbox()),
    },
    Method {
        sig: sig!("getParticleBoundingBox" []),
        body: |g, _, _| Ok(g.bbox()),
    },
    Method {
        sig: sig!("getCircDimList" []),
        body: |g, _, _| Ok(Val::List(g.prms().circ.map(Val::Bool).to_vec())),
    },
    Method {
        sig: sig!("tagGougeParticles"[req("tag", Int)]),
        body: |g, a, _| {
            g.tag_kind(2, a.i64("tag"));
            Ok(Val::None)
        },
    },
    Method {
        sig: sig!("tagRndBlockParticles"[req("tag", Int)]),
        body: |g, a, _| {
            g.tag_kind(1, a.i64("tag"));
            Ok(Val::None)
        },
    },
    // over all particles, against the spheres' extent in y: low first, then high (measured)
    Method {
        sig: sig!("tagDrivingPlateParticles" [req("lowDrivingTag", Int), req("highDrivingTag", Int), req("distanceFromBBoxEdge", Float)]),
        body: |g, a, _| {
            let Val::BBox(lo, hi) = g.bbox() else {
                return Ok(Val::None);
            };
            let d = a.f64("distanceFromBBoxEdge");
            let mut m = g.made.borrow_mut();
            for s in m.spheres.iter_mut() {
                if s.pos.y - s.radius <= lo.y + d {
                    s.tag = a.i64("lowDrivingTag");
                }
                if s.pos.y + s.radius >= hi.y - d {
                    s.tag = a.i64("highDrivingTag");
                }
            }
            Ok(Val::None)
        },
    },
    Method {
        sig: sig!("write"[req("fileName", Str)]),
        body: |g, a, h| write_file(a, g.geo_text(), h),
    },
    Method {
        sig: sig!("writeVtkXml"[req("fileName", Str)]),
        body: |g, a, h| write_file(a, g.vtk_text(), h),
    },
];

native!(Gouge, |s| "GougeConfig", GOUGE_METHODS);

fn pack_prms<'v>(v: &'v Val, class: &str, k: usize) -> Result<&'v PackPrms, LsmError> {
    super::native::<PackPrms>(v)
        .filter(|p| p.class == class)
        .ok_or_else(|| {
            LsmError::arg(
                k,
                format!(
                    "GougeConfigPrms(): expected a {class}, found {}",
                    v.type_name()
                ),
            )
        })
}

fn new_prms(a: &Args, _: &mut dyn Host) -> Ret {
    let (lo, hi) = bbox(a);
    let b = pack_prms(a.get("rndBlockPrms"), "ParticleRndPackPrms", 2)?;
    let g = pack_prms(a.get("rndGougePrms"), "GrainRndPackPrms", 3)?;
    Ok(Val::Obj(Obj::Native(Rc::new(GougePrms {
        lo,
        hi,
        pad: a.f64("padRadius"),
        block: (b.size, b.radii.0, b.radii.1),
        gouge: (g.size, g.gen.clone(), g.conn_tag),
        fails: a.i64("maxInsertFails").max(0) as u64,
        circ: circ(a)?,
        tol: a.f64("overlapTol"),
        conn_tol: a.f64("connectionTol"),
        block_tag: a.i64("blockConnTag"),
    }))))
}

fn new_gouge(a: &Args, _: &mut dyn Host) -> Ret {
    let Val::Obj(Obj::Native(n)) = a.get("prms") else {
        return Err(LsmError::arg(0, "GougeConfig() takes a GougeConfigPrms"));
    };
    if n.as_any().downcast_ref::<GougePrms>().is_none() {
        return Err(LsmError::arg(
            0,
            format!("GougeConfig() takes a GougeConfigPrms, found {}", n.class()),
        ));
    }
    Ok(Val::Obj(Obj::Native(Rc::new(Gouge {
        prms: n.clone(),
        made: RefCell::new(Made::default()),
    }))))
}

pub const CLASSES: &[Class] = &[
    Class {
        module: G,
        sig: sig!("GougeConfigPrms" [req("bBox", BBox), req("padRadius", Float), req("rndBlockPrms", Any), req("rndGougePrms", Any), req("maxInsertFails", Int), opt("circDimList", Seq, Def::Absent), opt("overlapTol", Float, Def::Float(0.001)), opt("connectionTol", Float, Def::Float(0.01)), opt("blockConnTag", Int, Def::Int(0))]),
        new: new_prms,
    },
    Class {
        module: G,
        sig: sig!("GougeConfig"[req("prms", Any)]),
        new: new_gouge,
    },
];
