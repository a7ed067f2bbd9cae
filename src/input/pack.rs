//! Column packings for the collapse study (`esys-rs pack-column`): a fixed rough floor and a loose
//! column of spheres with radii uniform in `[r_min, r_max]`, written as a `.geo` in ESyS's frame
//! (X' periodic out-of-plane width, Y' up, Z' run-out; tag 1 floor, tag 2 column), to be settled by
//! the deck behind walls A and B (`esys_scripts/column_collapse/collapse.py`).
//!
//! - Floor: one layer on a square grid of pitch `2 r_max` in X'-Z', each sphere resting on Y' = 0
//!   (centre at its radius) and shifted at random within its cell, so the surface is rough at the
//!   grain scale, like the paper's floor of fixed particles of the same size distribution.
//! - Column: random sequential addition (uniform random centres, a sphere is kept when it
//!   overlaps nothing, the X' direction periodic) in `[0, W] x [2 r_max, 2 r_max + h0] x [0, li]`,
//!   until `max_fails` consecutive attempts fail, in a box tall enough for the loose RSA fraction
//!   (which jams near 0.3); then only the spheres below `hi phi_settled / phi_rsa` are kept, with
//!   `phi_rsa` the fraction reached, so the column settles to about `hi`.
//!
//! A SplitMix64 generator keeps the packing a pure function of the seed.

use crate::input::geo::{GeoParticle, Geometry};
use crate::math::Vec3;

/// SplitMix64 (Steele, Lea, Flood 2014): small, fast and good enough for placing spheres.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.uniform()
    }
}

#[derive(Debug, Clone)]
pub struct ColumnSpec {
    /// Column length Li (Z') and wanted settled height Hi (Y'), out-of-plane width W (X').
    pub li: f64,
    pub hi: f64,
    pub width: f64,
    /// Floor length along Z' (from the back wall).
    pub floor_length: f64,
    pub r_min: f64,
    pub r_max: f64,
    /// Solid fraction expected after settling (1 - porosity; 0.55 measured with collapse.py's
    /// settling, the paper's n = 0.43 would be 0.57).
    pub phi_settled: f64,
    pub max_fails: usize,
    pub seed: u64,
}

impl ColumnSpec {
    /// A spec with the packer's standard settling fraction and insertion patience.
    pub fn new(
        li: f64,
        hi: f64,
        width: f64,
        floor_length: f64,
        r_min: f64,
        r_max: f64,
        seed: u64,
    ) -> ColumnSpec {
        ColumnSpec {
            li,
            hi,
            width,
            floor_length,
            r_min,
            r_max,
            phi_settled: 0.55,
            max_fails: 4000,
            seed,
        }
    }

    pub fn floor_top(&self) -> f64 {
        2.0 * self.r_max
    }

    /// Every value a usable packing needs, checked before anything is allocated or looped over
    /// (a NaN length used to make the insertion loop run forever: NaN centres overlap nothing).
    pub fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("li", self.li),
            ("hi", self.hi),
            ("width", self.width),
            ("floor_length", self.floor_length),
            ("r_min", self.r_min),
            ("r_max", self.r_max),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("{name} must be a finite length > 0 (m), found {v}"));
            }
        }
        if self.r_min > self.r_max {
            return Err(format!(
                "radii must satisfy 0 < r_min <= r_max, found r_min = {} and r_max = {}",
                self.r_min, self.r_max
            ));
        }
        if !(self.phi_settled > 0.0 && self.phi_settled <= MAX_SOLID_FRACTION) {
            return Err(format!(
                "the settled solid fraction must lie in (0, {MAX_SOLID_FRACTION}], found {}",
                self.phi_settled
            ));
        }
        if !(1..=MAX_FAILS).contains(&self.max_fails) {
            return Err(format!(
                "max_fails must lie in 1..={MAX_FAILS}, found {}",
                self.max_fails
            ));
        }
        if self.width < 2.0 * self.r_max || self.li < 2.0 * self.r_max || self.hi < 2.0 * self.r_max
        {
            return Err(format!(
                "the column ({} x {}) and the width {} must each hold at least one sphere of radius {}",
                self.li, self.hi, self.width, self.r_max
            ));
        }
        let (floor, col) = (self.floor_count(), self.column_estimate());
        if floor + col > MAX_PARTICLES as f64 {
            return Err(format!(
                "this packing would hold about {:.3e} particles ({floor:.3e} floor, {col:.3e} column), more than the limit of {MAX_PARTICLES:.0e}: check the units of the lengths (m) and radii",
                floor + col
            ));
        }
        Ok(())
    }

    /// Floor spheres: one per cell of pitch 2 r_max (exact).
    fn floor_count(&self) -> f64 {
        let pitch = 2.0 * self.r_max;
        (self.width / pitch).floor().max(1.0) * (self.floor_length / pitch).ceil()
    }

    /// Column spheres the insertion box can take at the RSA jamming fraction, with the mean
    /// sphere volume of radii uniform in [r_min, r_max] (E[r^3] = (b^4 - a^4) / (4 (b - a))).
    fn column_estimate(&self) -> f64 {
        let (a, b) = (self.r_min, self.r_max);
        let r3 = if b > a {
            (b.powi(4) - a.powi(4)) / (4.0 * (b - a))
        } else {
            a.powi(3)
        };
        let sphere = 4.0 / 3.0 * std::f64::consts::PI * r3;
        RSA_JAMMING * self.width * self.box_height() * self.li / sphere
    }

    /// Height of the insertion box: tall enough for the loose RSA fraction.
    fn box_height(&self) -> f64 {
        self.hi * self.phi_settled / PHI_RSA_GUESS
    }
}

/// Particles a packing may hold (floor and column): beyond it the lengths are almost surely in
/// the wrong unit, and the .geo alone would take gigabytes.
pub const MAX_PARTICLES: usize = 10_000_000;
/// Consecutive failed insertions allowed at most (the patience of the RSA).
const MAX_FAILS: usize = 1_000_000;
/// Densest packing of equal spheres, an upper bound for any settled fraction.
const MAX_SOLID_FRACTION: f64 = 0.7405;
/// The RSA fraction the insertion box is sized for, and the fraction it jams at (Torquato).
const PHI_RSA_GUESS: f64 = 0.25;
const RSA_JAMMING: f64 = 0.385;
/// Insertion attempts allowed per sphere the box can take (plus the final `max_fails`): RSA ends
/// on `max_fails` consecutive misses, which a jammed box reaches long before this.
const ATTEMPTS_PER_SPHERE: f64 = 1000.0;

/// Spheres kept so far in a uniform grid (cell >= 2 r_max), X' periodic.
struct Grid {
    cell: f64,
    n: [usize; 3],
    lo: Vec3,
    width: f64,
    cells: Vec<Vec<usize>>,
}

impl Grid {
    fn new(lo: Vec3, hi: Vec3, cell: f64, width: f64) -> Grid {
        let ext = hi - lo;
        let n = [
            ((ext.x / cell).floor() as usize).max(1),
            ((ext.y / cell).ceil() as usize).max(1),
            ((ext.z / cell).ceil() as usize).max(1),
        ];
        Grid {
            cell,
            n,
            lo,
            width,
            cells: vec![Vec::new(); n[0] * n[1] * n[2]],
        }
    }
    fn index(&self, p: &Vec3) -> [isize; 3] {
        let q = p - self.lo;
        [
            (q.x / (self.width / self.n[0] as f64)).floor() as isize,
            (q.y / self.cell).floor() as isize,
            (q.z / self.cell).floor() as isize,
        ]
    }
    fn insert(&mut self, p: &Vec3, k: usize) {
        let [a, b, c] = self.index(p);
        let a = a.rem_euclid(self.n[0] as isize) as usize;
        let b = (b.max(0) as usize).min(self.n[1] - 1);
        let c = (c.max(0) as usize).min(self.n[2] - 1);
        let i = (a * self.n[1] + b) * self.n[2] + c;
        self.cells[i].push(k);
    }
    /// Whether a sphere (p, r) overlaps any stored one.
    fn overlaps(&self, p: &Vec3, r: f64, all: &[GeoParticle]) -> bool {
        let [a, b, c] = self.index(p);
        for da in -1..=1 {
            let ai = (a + da).rem_euclid(self.n[0] as isize) as usize;
            for db in -1..=1 {
                let bi = b + db;
                if bi < 0 || bi >= self.n[1] as isize {
                    continue;
                }
                for dc in -1..=1 {
                    let ci = c + dc;
                    if ci < 0 || ci >= self.n[2] as isize {
                        continue;
                    }
                    let i = (ai * self.n[1] + bi as usize) * self.n[2] + ci as usize;
                    for &k in &self.cells[i] {
                        let q = &all[k];
                        let mut d = q.pos - p;
                        // nearest periodic image along X'
                        d.x -= self.width * (d.x / self.width).round();
                        let s = q.radius + r;
                        if d.norm_squared() < s * s {
                            return true;
                        }
                    }
                }
            }
        }
        false
    }
}

/// Build the packing; returns the geometry and the RSA solid fraction reached in the column.
pub fn column(spec: &ColumnSpec) -> Result<(Geometry, f64), String> {
    let s = spec;
    s.validate()?;
    let mut rng = Rng::new(s.seed);
    let mut parts: Vec<GeoParticle> = Vec::new();
    let pitch = 2.0 * s.r_max;
    // floor: one sphere per grid cell, jittered inside it, resting on Y' = 0
    let nx = (s.width / pitch).floor().max(1.0) as usize;
    let px = s.width / nx as f64;
    let nz = (s.floor_length / pitch).ceil() as usize;
    for iz in 0..nz {
        for ix in 0..nx {
            let r = rng.range(s.r_min, s.r_max);
            let jx = (px - 2.0 * r).max(0.0);
            let jz = pitch - 2.0 * r;
            let x = ix as f64 * px + r + rng.uniform() * jx;
            let z = iz as f64 * pitch + r + rng.uniform() * jz;
            parts.push(GeoParticle {
                pos: Vec3::new(x, r, z),
                radius: r,
                id: parts.len() as i64,
                tag: 1,
            });
        }
    }
    let n_floor = parts.len();
    // column: RSA above the floor top, against a loose target height
    let h0 = s.box_height();
    let y0 = s.floor_top();
    let lo = Vec3::new(0.0, y0, 0.0);
    let hi = Vec3::new(s.width, y0 + h0, s.li);
    let mut grid = Grid::new(lo, hi, pitch, s.width);
    let mut fails = 0usize;
    let mut vol = 0.0;
    // a hard bound on the loop, whatever the RNG does: validated sizes keep it far away
    let max_attempts = (ATTEMPTS_PER_SPHERE * s.column_estimate()) as u64 + s.max_fails as u64;
    let mut attempts = 0u64;
    while fails < s.max_fails {
        attempts += 1;
        if attempts > max_attempts {
            return Err(format!(
                "the column packer gave up after {max_attempts} insertion attempts without jamming"
            ));
        }
        let r = rng.range(s.r_min, s.r_max);
        let p = Vec3::new(
            rng.range(0.0, s.width),
            rng.range(y0 + r, y0 + h0 - r),
            rng.range(r, s.li - r),
        );
        if grid.overlaps(&p, r, &parts[n_floor..]) {
            fails += 1;
            continue;
        }
        fails = 0;
        let k = parts.len() - n_floor;
        grid.insert(&p, k);
        vol += 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
        parts.push(GeoParticle {
            pos: p,
            radius: r,
            id: parts.len() as i64,
            tag: 2,
        });
    }
    let phi = vol / (s.width * h0 * s.li);
    let keep = y0 + (s.hi * s.phi_settled / phi).min(h0);
    parts.retain(|p| p.tag == 1 || p.pos.y + p.radius <= keep);
    for (k, p) in parts.iter_mut().enumerate() {
        p.id = k as i64;
    }
    let geo = Geometry {
        version: "1.2".into(),
        bbox_min: Vec3::new(0.0, 0.0, 0.0),
        bbox_max: Vec3::new(s.width, keep, s.floor_length),
        periodic: [true, false, false],
        is_2d: false,
        gengeo_version: None,
        particle_type: "Simple".into(),
        particles: parts,
        bonds: Vec::new(),
    };
    Ok((geo, phi))
}
