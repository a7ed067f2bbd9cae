//! ESyS-Particle's random packers (`RandomBoxPacker`, `RandomSpherePacker`, `CubicBoxPacker`):
//! a close-packed seed lattice of random radii, then random insertion, each trial fitted to its
//! neighbours, until `maxInsertFails` trials have run since the last insertion.
//!
//! Everything here was measured on the installed ESyS 2.3.5 (no source read):
//! reference_data/esys/findings/packers.md §5 and §7. Exact to the bit: the generator (one
//! process-global mt19937, `u = next/2^32`, radius `minR + (maxR - minR) u`), the seed lattice
//! (its extent, loop order i-k-j, a radius drawn for every site, the box test, each coordinate's
//! arithmetic), the four draws of
//! a trial (z, y, x, then r), the neighbour grid (spacing 8 minR, a sphere in every cell it
//! overlaps), the candidates (the grid cell of the point, sorted by surface distance), the
//! nearest wall, and the move to the nearest neighbour's surface. The fitters' pre-checks, the
//! neighbour queries (up to three in a box, one in a ball), the 2D and bounding-sphere fitters
//! were traced (findings/packer_fitters.md, packer_fitters2.md), and the tangent-sphere solvers
//! ([`super::tangent`]) are ESyS's: every stored 3D list of ESyS's (boxes, periodic, ball, the
//! tutorial's sparse slope of 5167 spheres) is ESyS's bit for bit, and of the 2D lists 880 of
//! 881 discs (the 2D wall solver is a few ulp off in some generic fits). Periodic clones in wide
//! boxes are not traced.

use super::tangent::fit;
use crate::math::{v3, Vec3};
use crate::rng::Mt19937;

/// The region a packer fills.
#[derive(Clone, Copy, Debug)]
pub enum Region {
    /// A box; 2D when it has no thickness in z.
    Box { lo: Vec3, hi: Vec3 },
    /// A ball (`RandomSpherePacker`), in 3D or, with `flat`, the disc z = centre.z.
    Ball {
        centre: Vec3,
        radius: f64,
        flat: bool,
    },
}

/// A packer's arguments.
#[derive(Clone, Copy, Debug)]
pub struct PackSpec {
    pub min_r: f64,
    pub max_r: f64,
    /// Radius of the seed lattice's spacing (`cubicPackRadius`).
    pub cpr: f64,
    /// Trials since the last insertion that end the insertion, the last one's own insertion
    /// included (0: the lattice only).
    pub max_fails: u64,
    pub region: Region,
    /// Periodic axes (`circDimList`).
    pub circ: [bool; 3],
    pub tol: f64,
}

/// Units of work a packing may still do: each lattice site, insertion trial, neighbour-table
/// entry examined and grid cell allocated is one. `esys-rs check` hands the packer what is left
/// of its evaluation budget, so a box too big to pack quickly ends check with an error instead
/// of a hang; `run` gives `u64::MAX`. Shared (a cell) so that a grain hook calling back into the
/// deck can take its own cost from the same purse.
#[derive(Debug)]
pub struct Work(std::cell::Cell<u64>);

impl Work {
    pub fn new(units: u64) -> Work {
        Work(std::cell::Cell::new(units))
    }
    pub fn left(&self) -> u64 {
        self.0.get()
    }
    /// Take `n` units (as many as are left, if fewer).
    pub fn take(&self, n: u64) {
        self.0.set(self.0.get().saturating_sub(n));
    }
    /// One more unit, or `Err` once none is left.
    fn step(&self) -> Result<(), String> {
        if self.left() == 0 {
            return Err(out_of_work());
        }
        self.take(1);
        Ok(())
    }
}

/// What a fitted sphere becomes in the table: itself (the sphere packers), or the particles of
/// the grain a deck's grain generator makes inside it (`GrainRandomBoxPacker`; measured:
/// reference_data/esys/findings/grains.md). Later trials fit against those particles. The hook
/// gets the packer's generator: a deck's generator may pack with the same stream.
pub type GrainHook<'h> =
    dyn FnMut(&mut Mt19937, Vec3, f64) -> Result<Vec<(Vec3, f64)>, String> + 'h;

/// A packed sphere, in generation order (ESyS's ids 0..N-1).
#[derive(Clone, Copy, Debug)]
pub struct Packed {
    pub pos: Vec3,
    pub r: f64,
}

/// Limits that keep a packer finite: cells of the neighbour grid, spheres in all.
pub const MAX_CELLS: f64 = 5.0e7;
pub const MAX_SPHERES: usize = 20_000_000;
/// Most sites a seed lattice may visit (each one draws a radius).
pub const MAX_SITES: f64 = 2.0e7;

/// Sites counted by ESyS's lattice loops: `n` while `len > cpr (t0 + step n)` (packers.md §7.2).
pub fn lattice_count(len: f64, cpr: f64, t0: f64, step: f64) -> usize {
    let mut n = 0;
    while len > cpr * (t0 + step * n as f64) && n < MAX_SPHERES {
        n += 1;
    }
    n
}

/// A lattice of `sites` sites is one esys-rs packs.
fn check_sites(sites: f64) -> Result<(), String> {
    if sites > MAX_SITES {
        return Err(format!(
            "the seed lattice would have {sites:.3e} sites; esys-rs packs at most {MAX_SITES:.0e}"
        ));
    }
    Ok(())
}

/// boost's `uniform_real<double>(0, 1)` on a 32-bit engine: `next / 2^32`, redrawn at 1.
fn u01(g: &mut Mt19937) -> f64 {
    loop {
        let u = g.next_u32() as f64 / 4_294_967_296.0;
        if u < 1.0 {
            return u;
        }
    }
}

fn norm(d: Vec3) -> f64 {
    (d.x * d.x + d.y * d.y + d.z * d.z).sqrt()
}

/// The neighbour table: a regular grid over the box, spacing 8 minR (at least one cell per
/// axis), each sphere registered in every cell its bounding cube touches; indices outside the
/// box are clamped to the edge cells.
struct Grid {
    lo: Vec3,
    spacing: f64,
    dims: [usize; 3],
    cells: Vec<Vec<u32>>,
}

/// The error of a packing that has used up its [`Work`].
fn out_of_work() -> String {
    "packing this box takes more work than `esys-rs check` allows (check validates a deck without running it); use `esys-rs run`".into()
}

impl Grid {
    fn new(lo: Vec3, hi: Vec3, spacing: f64, work: &Work) -> Result<Grid, String> {
        let dims: [usize; 3] =
            std::array::from_fn(|k| ((hi[k] - lo[k]) / spacing).floor().max(1.0) as usize);
        let total = dims.iter().map(|&d| d as f64).product::<f64>();
        if !total.is_finite() || total > MAX_CELLS {
            return Err(format!("the packer's neighbour grid would have {total:.3e} cells (the box is {:.3e} times minRadius wide); esys-rs packs at most {MAX_CELLS:.0e}", (hi - lo).max() / (spacing / 8.0)));
        }
        if total > work.left() as f64 {
            return Err(out_of_work());
        }
        work.take(total as u64);
        Ok(Grid {
            lo,
            spacing,
            dims,
            cells: vec![Vec::new(); total as usize],
        })
    }
    fn idx(&self, x: f64, k: usize) -> usize {
        let i = ((x - self.lo[k]) / self.spacing).floor();
        i.clamp(0.0, (self.dims[k] - 1) as f64) as usize
    }
    fn range(&self, p: Vec3, r: f64) -> [(usize, usize); 3] {
        std::array::from_fn(|k| (self.idx(p[k] - r, k), self.idx(p[k] + r, k)))
    }
    fn cell(&self, i: usize, j: usize, k: usize) -> usize {
        (i * self.dims[1] + j) * self.dims[2] + k
    }
    /// Register entry `id` in every cell its bounding cube touches; returns how many.
    fn insert(&mut self, p: Vec3, r: f64, id: u32) -> usize {
        let [a, b, c] = self.range(p, r);
        for i in a.0..=a.1 {
            for j in b.0..=b.1 {
                for k in c.0..=c.1 {
                    let n = self.cell(i, j, k);
                    self.cells[n].push(id);
                }
            }
        }
        (a.1 - a.0 + 1) * (b.1 - b.0 + 1) * (c.1 - c.0 + 1)
    }
    /// Entries registered in the cells within `r` of `p`, each once, in cell then insertion
    /// order.
    fn query(&self, p: Vec3, r: f64, seen: &mut [u32]) -> Vec<u32> {
        let [a, b, c] = self.range(p, r);
        let mut out = Vec::new();
        for i in a.0..=a.1 {
            for j in b.0..=b.1 {
                for k in c.0..=c.1 {
                    for &e in &self.cells[self.cell(i, j, k)] {
                        if seen[e as usize] != u32::MAX {
                            continue;
                        }
                        seen[e as usize] = 0;
                        out.push(e);
                    }
                }
            }
        }
        for &e in &out {
            seen[e as usize] = u32::MAX;
        }
        out
    }
}

/// A surface a sphere may be fitted against: a box face (point, inward normal) or the inside of
/// the bounding ball.
#[derive(Clone, Copy)]
enum Bound {
    Plane(Vec3, Vec3),
    Ball(Vec3, f64),
}

/// The packer at work: spheres so far, and the table of them and their periodic clones.
struct Packer<'a, 'h> {
    s: PackSpec,
    grain: &'a mut GrainHook<'h>,
    /// A lattice of equal spheres, radius minR, no draws (CubicBoxPacker, GougeConfig's pads).
    fixed: bool,
    /// Whether the box's y faces are fitting planes (not inside GougeConfig, measured).
    y_planes: bool,
    lo: Vec3,
    hi: Vec3,
    two_d: bool,
    g: &'a mut Mt19937,
    grid: Grid,
    /// Table entries: spheres and clones (position, radius).
    entries: Vec<(Vec3, f64)>,
    seen: Vec<u32>,
    out: Vec<Packed>,
    /// Work left: the table's queries take from it, sites and trials test it.
    work: &'a Work,
}

impl Packer<'_, '_> {
    fn radius(&mut self) -> f64 {
        if self.fixed {
            return self.s.min_r;
        }
        self.s.min_r + (self.s.max_r - self.s.min_r) * u01(self.g)
    }

    /// The axes a sphere must fit along (a box's non-periodic axes; z not in 2D).
    fn walled(&self, k: usize) -> bool {
        !(self.s.circ[k] || self.two_d && k == 2)
    }

    /// ESyS's fit test: inside the region to within `tol`.
    fn inside(&self, c: Vec3, r: f64) -> bool {
        match self.s.region {
            Region::Box { .. } => (0..3).all(|k| {
                if self.walled(k) {
                    c[k] - r >= self.lo[k] - self.s.tol && c[k] + r <= self.hi[k] + self.s.tol
                } else if self.s.circ[k] {
                    // a periodic axis: the centre in the box (traced: 327 fits with the centre
                    // outside [0, Lx] all invalid, straddling spheres valid)
                    c[k] >= self.lo[k] && c[k] <= self.hi[k]
                } else {
                    true
                }
            }),
            Region::Ball { centre, radius, .. } => norm(c - centre) + r <= radius + self.s.tol,
        }
    }

    fn neighbours(&mut self, p: Vec3, r: f64) -> Vec<u32> {
        let near = self.grid.query(p, r, &mut self.seen);
        self.work.take(near.len() as u64);
        near
    }

    /// No sphere of the table overlaps `(c, r)` by more than `tol`.
    fn free(&mut self, c: Vec3, r: f64) -> bool {
        let near = self.neighbours(c, r + self.s.tol);
        near.iter().all(|&e| {
            let (q, rq) = self.entries[e as usize];
            norm(c - q) >= r + rq - self.s.tol
        })
    }

    fn valid(&mut self, c: Vec3, r: f64) -> bool {
        (self.s.min_r..=self.s.max_r).contains(&r) && self.inside(c, r) && self.free(c, r)
    }

    fn table(&mut self, p: Vec3, r: f64) {
        let id = self.entries.len() as u32;
        self.entries.push((p, r));
        self.seen.push(u32::MAX);
        let cells = self.grid.insert(p, r, id);
        self.work.take(cells as u64);
    }

    /// Keep a sphere: in the output, and its grain's particles in the table, with their clones.
    fn add(&mut self, c: Vec3, r: f64) -> Result<(), String> {
        self.out.push(Packed { pos: c, r });
        for (p, rp) in (self.grain)(self.g, c, r)? {
            self.entry(p, rp);
        }
        Ok(())
    }

    /// A table entry and its clones across periodic faces within the border width
    /// 4 max(maxR, cpr) (measured).
    fn entry(&mut self, c: Vec3, r: f64) {
        self.table(c, r);
        let border = 4.0 * self.s.max_r.max(self.s.cpr);
        let circ = self.s.circ;
        for k in (0..3).filter(|&k| circ[k]) {
            let l = self.hi[k] - self.lo[k];
            let mut shift = Vec3::zeros();
            if c[k] - self.lo[k] < border {
                shift[k] = l;
                self.table(c + shift, r);
            }
            if self.hi[k] - c[k] < border {
                shift[k] = -l;
                self.table(c + shift, r);
            }
        }
    }

    fn count(&self, len: f64, t0: f64, step: f64) -> usize {
        lattice_count(len, self.s.cpr, t0, step)
    }

    /// The seed lattice (HCP; packers.md §7.2 and §9, bit-exact): columns i along x outermost,
    /// rows k along z, layers j along y; a radius drawn for every site, kept if it fits. The
    /// coordinates are ESyS's arithmetic to the bit (found over 4329 sites of 60 boxes):
    /// x = (x0 + cpr) + (2i + k%2 + j%2) cpr, y = (y0 + cpr) + (j sqrt(8/3)) cpr,
    /// z = (z0 + cpr) + ((k + (j%2)/3) sqrt(3)) cpr.
    fn lattice(&mut self) -> Result<(), String> {
        let cpr = self.s.cpr;
        let (x0, y0, z0) = (self.lo.x, self.lo.y, self.lo.z);
        let l = self.hi - self.lo;
        let (s3, s83) = (3.0f64.sqrt(), (8.0f64 / 3.0).sqrt());
        let x = |i: usize, shift: usize| (x0 + cpr) + (2 * i + shift) as f64 * cpr;
        if self.two_d {
            let nk = 1 + self.count(l.y / s3, 1.5, 1.0);
            let ni = self.count(l.x, 1.25, 2.0);
            check_sites(ni as f64 * nk as f64)?;
            for i in 0..ni {
                for k in 0..nk {
                    let y = (y0 + cpr) + (k as f64 * s3) * cpr;
                    self.site(v3(x(i, k % 2), y, z0))?;
                }
            }
            return Ok(());
        }
        let nk = 1 + self.count(l.z / s3, 1.5, 1.0);
        let nj = 1 + self.count(l.y / s83, 1.5, 1.0);
        // the x count's offset: 3.25 with several layers and rows, 1.25 with one layer of
        // several rows, -0.75 with one row (measured; GougeConfig's findings §2.9)
        let t0 = match (nj > 1, nk > 1) {
            (true, true) => 3.25,
            (false, true) => 1.25,
            _ => -0.75,
        };
        let ni = self.count(l.x, t0, 2.0);
        check_sites(ni as f64 * nk as f64 * nj as f64)?;
        for i in 0..ni {
            for k in 0..nk {
                for j in 0..nj {
                    let layer = if j % 2 == 1 { 1.0 / 3.0 } else { 0.0 };
                    let z = (z0 + cpr) + ((k as f64 + layer) * s3) * cpr;
                    let y = (y0 + cpr) + (j as f64 * s83) * cpr;
                    self.site(v3(x(i, k % 2 + j % 2), y, z))?;
                }
            }
        }
        Ok(())
    }

    fn site(&mut self, p: Vec3) -> Result<(), String> {
        self.work.step()?;
        let r = self.radius();
        if self.inside(p, r) && self.free(p, r) && self.out.len() < MAX_SPHERES {
            self.add(p, r)?;
        }
        Ok(())
    }

    /// The bounding surfaces: box faces on walled axes, or the ball.
    fn bounds(&self) -> Vec<Bound> {
        match self.s.region {
            Region::Ball { centre, radius, .. } => vec![Bound::Ball(centre, radius)],
            Region::Box { .. } => {
                let mut v = Vec::new();
                for k in (0..3).filter(|&k| self.walled(k) && (k != 1 || self.y_planes)) {
                    let mut n = Vec3::zeros();
                    n[k] = 1.0;
                    v.push(Bound::Plane(self.lo, n));
                    v.push(Bound::Plane(self.hi, -n));
                }
                v
            }
        }
    }

    /// The distance from `p` to a bound (`Plane3D::sep` for a face; inside the ball, to its
    /// surface).
    fn bound_dist(&self, b: Bound, p: Vec3) -> f64 {
        match b {
            Bound::Plane(q, n) => (p - q).dot(&n).abs(),
            Bound::Ball(c, r) => r - norm(p - c),
        }
    }

    /// The bound nearest to `p` (the first of equals), and its distance.
    fn nearest_bound(&self, bounds: &[Bound], p: Vec3) -> Option<(Bound, f64)> {
        let dist = |b: &Bound| self.bound_dist(*b, p);
        bounds
            .iter()
            .fold(None, |best: Option<(Bound, f64)>, b| match best {
                Some((_, d)) if d <= dist(b) => best,
                _ => Some((*b, dist(b))),
            })
    }

    /// The insertion trials.
    fn insert(&mut self) -> Result<(), String> {
        let bounds = self.bounds();
        let (lo, l) = (self.lo, self.hi - self.lo);
        // trials since the last insertion, this one included: the fill ends when it reaches
        // maxInsertFails, even on an insertion (traced: GougeConfig's lower block ended on its
        // insertion after 49 failed trials; 20 of 20 standalone counts with maxInsertFails 3,
        // 12 of 20 with a reset on every insertion; findings/gouge_table.md §3)
        let mut fails = 0;
        while fails < self.s.max_fails && self.out.len() < MAX_SPHERES {
            fails += 1;
            self.work.step()?;
            // the point's components are drawn z, y, x (packers.md §5.3)
            let uz = u01(self.g);
            let uy = u01(self.g);
            let ux = u01(self.g);
            let p = v3(lo.x + l.x * ux, lo.y + l.y * uy, lo.z + l.z * uz);
            let r = self.radius();
            // RandomSpherePacker tries points outside the ball too (traced: 5199 of 11038
            // MoveToSurfaceFitter calls of sphere seed 1 had the drawn point outside)
            if let Some((c, rc)) = self.trial(&bounds, p, r) {
                self.add(c, rc)?;
                if fails < self.s.max_fails {
                    fails = 0;
                }
            }
        }
        Ok(())
    }

    /// The table entries near `p` by surface distance, nearest first, at most `n`.
    fn closest(&mut self, p: Vec3, r: f64, n: usize) -> Vec<(Vec3, f64, f64)> {
        let ball = matches!(self.s.region, Region::Ball { .. });
        // RandomSpherePacker asks once, over the cells within maxR + tol (traced: 11038 of
        // 11038 trials of sphere seed 1, also those that found fewer than 4)
        let first = if ball { self.s.max_r } else { 0.0 } + self.s.tol;
        let mut near = self.neighbours(p, first);
        // fewer than n in the point's cell: asked again over the cells within r + tol of the
        // point (traced: getUniqueNeighbourVector(P, tol), then (P, r + tol))
        if near.len() < n && !ball {
            near = self.neighbours(p, r + self.s.tol);
        }
        // still fewer: a third time over the cells within maxR + tol (traced on the sparse
        // slope deck: 173 of 224 trials, getUniqueNeighbourVector(P, maxRadius + tol))
        if near.len() < n && !ball {
            near = self.neighbours(p, self.s.max_r + self.s.tol);
        }
        let mut v: Vec<(Vec3, f64, f64)> = near
            .iter()
            .map(|&e| {
                let (q, rq) = self.entries[e as usize];
                (q, rq, norm(p - q) - rq)
            })
            .collect();
        v.sort_by(|a, b| a.2.total_cmp(&b.2));
        v.truncate(n);
        v
    }

    /// One trial at `p` with drawn radius `r`: the fitters in ESyS's order, the first valid
    /// result wins.
    fn trial(&mut self, bounds: &[Bound], p: Vec3, r: f64) -> Option<(Vec3, f64)> {
        // four neighbours are fetched in 2D too (traced), the disc fits use the first three
        let many = if self.two_d { 3 } else { 4 };
        let nb = self.closest(p, r, 4);
        // no neighbour in reach: the drawn sphere where it was drawn, if it fits (measured: a
        // sparse seed lattice, cubicPackRadius 2.2 against maxRadius 0.5, fills this way)
        let Some(&first) = nb.first() else {
            return self.valid(p, r).then_some((p, r));
        };
        // move to the surface of the nearest sphere if the point lies inside reach of it
        let d = p - first.0;
        let n = norm(d);
        let c = if n < first.1 + r {
            first.0 + (d / n) * (r + first.1)
        } else {
            p
        };
        if self.valid(c, r) {
            return Some((c, r));
        }
        // no bound at all (a box periodic on every walled axis): only four-sphere fits
        let (bound, bd) = match self.nearest_bound(bounds, p) {
            Some((b, d)) => (Some(b), d),
            None => (None, f64::INFINITY),
        };
        let full = nb.len() >= many;
        // the four-sphere fitter measures from the point moved onto the nearest sphere's
        // surface when it lies inside that sphere (traced: ThreeDSphereFitter calls
        // Plane3D::sep at c0 + (P - c0) (r0 / |P - c0|)), and fits iff the wall is farther
        // from there than the 4th neighbour's surface
        let x = if n < first.1 {
            first.0 + d * (first.1 / n)
        } else {
            p
        };
        // RandomSpherePacker's four-sphere fitter measures from a dummy plane (traced:
        // Plane3D::sep = 8.99e307 every time): it fits whenever there are four neighbours
        let bdx = match bound {
            Some(Bound::Ball(..)) | None => f64::INFINITY,
            Some(b) => self.bound_dist(b, x),
        };
        if full && bdx > norm(x - nb[many - 1].0) - nb[many - 1].1 {
            if let Some(f) = self.fit_spheres(&nb[..many]) {
                if self.valid(f.0, f.1) {
                    return Some(f);
                }
            }
        }
        if nb.len() >= many - 1 && (!full || bd < nb[many - 1].2) {
            if let Some(f) = bound.and_then(|b| self.fit_bound(&nb[..many - 1], b)) {
                if self.valid(f.0, f.1) {
                    return Some(f);
                }
            }
        }
        None
    }

    /// The sphere touching all of `nb` (4 in 3D, 3 discs in 2D). ESyS's 3D solver fails whenever
    /// a coordinate of some p_j - p_1 is exactly zero (packers.md §7.4), which keeps many seed
    /// lattice neighbours out of four-sphere fits: that failure is kept (in 3D only).
    fn fit_spheres(&self, nb: &[(Vec3, f64, f64)]) -> Option<(Vec3, f64)> {
        // 3D only: Sphere2D::FillIn has no such rule (fillin.md §3; traced: ESyS's disc 36 of
        // flat2d seed 1 fits three lattice discs with p3.y - p1.y = 0)
        if !self.two_d
            && nb[1..]
                .iter()
                .any(|q| (0..3).any(|k| q.0[k] - nb[0].0[k] == 0.0))
        {
            return None;
        }
        self.solve(nb, None)
    }

    fn fit_bound(&self, nb: &[(Vec3, f64, f64)], b: Bound) -> Option<(Vec3, f64)> {
        match b {
            Bound::Plane(q, n) => self.solve(nb, Some((q, n))),
            // the ball first, as the sphere (centre, -R), then the neighbours, through the
            // four-sphere solver with its exact-zero failure (traced: ThreeDSphereSphereFitter
            // calls Sphere3D::FillIn(centre, c0, c1, c2, -R, r0, r1, r2), 7014 of 7014)
            Bound::Ball(c, r) => {
                let mut all = vec![(c, -r, 0.0)];
                all.extend_from_slice(nb);
                self.fit_spheres(&all)
            }
        }
    }

    fn solve(&self, nb: &[(Vec3, f64, f64)], plane: Option<(Vec3, Vec3)>) -> Option<(Vec3, f64)> {
        if self.two_d {
            let s: Vec<([f64; 2], f64)> = nb.iter().map(|q| ([q.0.x, q.0.y], q.1)).collect();
            // ESyS's packer passes its wall's normal n as Sphere2D::FillInWP's line direction, so
            // the disc is fitted to the line through q ALONG n, the perpendicular wall through
            // the same corner (traced: 1263 of 1263 results)
            let (c, r) = fit::<2>(&s, plane.map(|(q, n)| ([q.x, q.y], [n.x, n.y])))?;
            Some((v3(c[0], c[1], self.lo.z), r))
        } else {
            let s: Vec<([f64; 3], f64)> = nb.iter().map(|q| (q.0.into(), q.1)).collect();
            let (c, r) = fit::<3>(&s, plane.map(|(q, n)| (q.into(), n.into())))?;
            Some((v3(c[0], c[1], c[2]), r))
        }
    }
}

/// Check a packer's arguments (what ESyS would accept, and what esys-rs can finish).
fn check(s: &PackSpec) -> Result<(Vec3, Vec3, bool), String> {
    let finite = [s.min_r, s.max_r, s.cpr, s.tol]
        .iter()
        .all(|x| x.is_finite());
    if !finite || s.min_r <= 0.0 || s.max_r < s.min_r || s.cpr <= 0.0 || s.tol < 0.0 {
        return Err(format!(
            "radii must be positive and finite with minRadius <= maxRadius, and the tolerance >= 0 (found minRadius {}, maxRadius {}, cubicPackRadius {}, tolerance {})",
            s.min_r, s.max_r, s.cpr, s.tol
        ));
    }
    let (lo, hi, two_d) = match s.region {
        Region::Box { lo, hi } => (lo, hi, hi.z == lo.z),
        Region::Ball {
            centre,
            radius,
            flat,
        } => {
            if !(radius > 0.0 && radius.is_finite()) {
                return Err(format!(
                    "the bounding sphere's radius must be positive, found {radius}"
                ));
            }
            let e = v3(radius, radius, if flat { 0.0 } else { radius });
            (centre - e, centre + e, flat)
        }
    };
    if (0..3)
        .any(|k| hi[k] < lo[k] || hi[k].is_nan() || lo[k].is_nan() || !(hi[k] - lo[k]).is_finite())
        || (0..2).any(|k| hi[k] == lo[k])
    {
        return Err(format!("the packing box must have finite extent in x and y, and maxPt >= minPt (found {lo:?} to {hi:?})"));
    }
    Ok((lo, hi, two_d))
}

/// Pack: the seed lattice, then insertion until `max_fails` trials ran since the last. The
/// generator is ESyS's global one, which the packing advances.
pub fn pack(s: &PackSpec, g: &mut Mt19937, work: &Work) -> Result<Vec<Packed>, String> {
    pack_grains(s, g, &mut |_, c, r| Ok(vec![(c, r)]), work)
}

/// Pack grains: each sphere fitted (radius in minR..maxR, the grain radii) is handed to
/// `grain`, whose particles fill the table. The grid's spacing stays 8 minR of the grains
/// (measured: with the particles' smaller minimum, ESyS's list is not reproduced).
/// Returns the fitted spheres in order.
pub fn pack_grains(
    s: &PackSpec,
    g: &mut Mt19937,
    grain: &mut GrainHook,
    work: &Work,
) -> Result<Vec<Packed>, String> {
    let (lo, hi, two_d) = check(s)?;
    let grid = Grid::new(lo, hi, 8.0 * s.min_r, work)?;
    let mut p = Packer {
        s: *s,
        grain,
        fixed: false,
        y_planes: true,
        lo,
        hi,
        two_d,
        g,
        grid,
        entries: Vec::new(),
        seen: Vec::new(),
        out: Vec::new(),
        work,
    };
    p.lattice()?;
    p.insert()?;
    Ok(p.out)
}

/// One sub-packing of a layered packing (GougeConfig): its arguments, and whether it is a
/// lattice of equal spheres (`fixed`) or packs the grains of the hook.
#[derive(Clone, Copy, Debug)]
pub struct Layer {
    pub spec: PackSpec,
    pub fixed: bool,
    pub grains: bool,
}

/// Several sub-packings in one neighbour table (GougeConfig, measured: reference_data/esys/
/// findings/gouge.md): each one's lattice sites and trials are tested against every sphere of
/// the earlier ones; the grid spans `table` (the caller's GougeConfig geometry) with cells
/// 4 `min_r` wide, `min_r` being getMinParticleRadius() (traced: findings/gouge_table.md §1);
/// no y face is a fitting plane. Returns each layer's fitted spheres.
pub fn pack_layers(
    table: (Vec3, Vec3),
    min_r: f64,
    layers: &[Layer],
    g: &mut Mt19937,
    grain: &mut GrainHook,
    work: &Work,
) -> Result<Vec<Vec<Packed>>, String> {
    if !(min_r > 0.0 && min_r.is_finite()) {
        return Err(format!(
            "the smallest radius must be positive, found {min_r}"
        ));
    }
    let use_grain = std::cell::Cell::new(false);
    let mut hook = |g: &mut Mt19937, c: Vec3, r: f64| {
        if use_grain.get() {
            grain(g, c, r)
        } else {
            Ok(vec![(c, r)])
        }
    };
    let Some(first) = layers.first() else {
        return Ok(Vec::new());
    };
    let mut p = Packer {
        s: first.spec,
        grain: &mut hook,
        fixed: false,
        y_planes: false,
        lo: table.0,
        hi: table.1,
        two_d: false,
        g,
        grid: Grid::new(table.0, table.1, 4.0 * min_r, work)?,
        entries: Vec::new(),
        seen: Vec::new(),
        out: Vec::new(),
        work,
    };
    let mut all = Vec::new();
    for l in layers {
        let (lo, hi, two_d) = check(&l.spec)?;
        (p.s, p.lo, p.hi, p.two_d, p.fixed) = (l.spec, lo, hi, two_d, l.fixed);
        use_grain.set(l.grains);
        p.lattice()?;
        if !l.fixed {
            p.insert()?;
        }
        all.push(std::mem::take(&mut p.out));
    }
    Ok(all)
}

/// `CubicBoxPacker(radius, ...)`: the seed lattice alone, every radius `radius` (measured: the
/// same HCP sites as the random packer, no draws).
pub fn lattice_only(
    radius: f64,
    lo: Vec3,
    hi: Vec3,
    circ: [bool; 3],
    tol: f64,
    work: &Work,
) -> Result<Vec<Packed>, String> {
    let s = PackSpec {
        min_r: radius,
        max_r: radius,
        cpr: radius,
        max_fails: 0,
        region: Region::Box { lo, hi },
        circ,
        tol,
    };
    pack(&s, &mut Mt19937::new(5489), work)
}
