//! Measurement planes (esys-rs extension `FluxPlaneSaverPrms`; the paper's §4.6-4.7, eqs. 13-16,
//! Figs. 17-19): at fixed positions along a direction `normal` (the run-out), record for every
//! sampling interval the mass, translational and rotational kinetic energy and linear momentum of
//! the particles that crossed each plane, the flow height there, and the same split into `layers`
//! equal parts of the flow depth.
//!
//! A particle crosses plane `s` in a step when `(x - s.n)` changes sign between the positions
//! before and after the integration; a crossing along `+normal` counts +1 (its mass, energy and
//! momentum are added), one back counts -1 (subtracted), so the sums are the net transport through
//! the section. Values are taken after the step. The flow height at a plane is the highest particle
//! top `x.up + r - base` among particles within `band` of the plane (default: twice the largest
//! radius), measured at the start of each interval; a crossing particle falls in layer
//! `floor(L (x.up - base)/h)` (clamped to `0..L`) of that height.

use crate::error::Result;
use crate::math::Vec3;
use crate::model::particles::{tag_matches, Particles};
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Copy, Default)]
struct Acc {
    n: i64,
    mass: f64,
    ek_trans: f64,
    ek_rot: f64,
    p: Vec3,
}

impl Acc {
    fn add(&mut self, sign: f64, m: f64, ekt: f64, ekr: f64, mv: Vec3) {
        self.n += sign as i64;
        self.mass += sign * m;
        self.ek_trans += sign * ekt;
        self.ek_rot += sign * ekr;
        self.p += mv * sign;
    }
}

#[derive(Debug, Clone)]
pub struct FluxPlanes {
    pub file_name: String,
    pub positions: Vec<f64>,
    pub normal: Vec3,
    pub up: Vec3,
    pub base: f64,
    pub layers: usize,
    pub band: Option<f64>,
    pub tag: Option<(i64, i64)>,
    pub begin: i64,
    pub end: i64,
    pub incr: i64,
    /// Per plane: the whole section, then its layers.
    acc: Vec<Vec<Acc>>,
    heights: Vec<f64>,
    started: bool,
    rows: String,
    layer_rows: String,
}

impl FluxPlanes {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        file_name: String,
        positions: Vec<f64>,
        normal: Vec3,
        up: Vec3,
        base: f64,
        layers: usize,
        band: Option<f64>,
        tag: Option<(i64, i64)>,
        begin: i64,
        end: i64,
        incr: i64,
    ) -> FluxPlanes {
        let np = positions.len();
        let layers = layers.max(1);
        FluxPlanes {
            file_name,
            positions,
            normal: normal.normalize(),
            up: up.normalize(),
            base,
            layers,
            band,
            tag,
            begin,
            end,
            incr: incr.max(1),
            acc: vec![vec![Acc::default(); layers + 1]; np],
            heights: vec![0.0; np],
            started: false,
            rows: String::new(),
            layer_rows: String::new(),
        }
    }

    fn selected(&self, p: &Particles, i: usize) -> bool {
        p.dynamic[i] && self.tag.is_none_or(|(t, m)| tag_matches(p.tag[i], t, m))
    }

    fn measure_heights(&mut self, p: &Particles) {
        let rmax = (0..p.len())
            .filter(|&i| self.selected(p, i))
            .map(|i| p.radius[i])
            .fold(0.0, f64::max);
        let band = self.band.unwrap_or(2.0 * rmax);
        for (k, s) in self.positions.iter().enumerate() {
            self.heights[k] = (0..p.len())
                .filter(|&i| self.selected(p, i) && (p.pos[i].dot(&self.normal) - s).abs() <= band)
                .map(|i| p.pos[i].dot(&self.up) + p.radius[i] - self.base)
                .fold(0.0, f64::max);
        }
    }

    /// After the integration of step `t`: book the crossings of this step; at the end of an
    /// interval, write its row and start the next.
    pub fn step(&mut self, t: i64, prev: &[Vec3], p: &Particles) {
        if t <= self.begin || t > self.end {
            if t == self.begin || !self.started {
                self.measure_heights(p);
                self.started = true;
            }
            return;
        }
        if !self.started {
            self.measure_heights(p);
            self.started = true;
        }
        let n = self.normal;
        let (lo, hi) = self
            .positions
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &s| {
                (a.min(s), b.max(s))
            });
        // one pass, in index order; a step moves a particle far less than the planes' spacing, so
        // the quick range test rejects almost every particle
        let mut crossings: Vec<(usize, usize, f64)> = Vec::new();
        for (i, x0) in prev.iter().enumerate().take(p.len()) {
            let (a0, b0) = (x0.dot(&n), p.pos[i].dot(&n));
            if a0.max(b0) < lo || a0.min(b0) >= hi || !self.selected(p, i) {
                continue;
            }
            for (k, s) in self.positions.iter().enumerate() {
                let (a, b) = (a0 - s, b0 - s);
                if a < 0.0 && b >= 0.0 {
                    crossings.push((i, k, 1.0));
                } else if a >= 0.0 && b < 0.0 {
                    crossings.push((i, k, -1.0));
                }
            }
        }
        for (i, k, sign) in crossings {
            let m = p.mass[i];
            let ekt = 0.5 * m * p.vel[i].norm_squared();
            let ekr = 0.5 * p.inertia[i] * p.angvel[i].norm_squared();
            let mv = p.vel[i] * m;
            let h = self.heights[k];
            let z = p.pos[i].dot(&self.up) - self.base;
            let layer = if h > 0.0 {
                ((z / h * self.layers as f64).floor().max(0.0) as usize).min(self.layers - 1)
            } else {
                0
            };
            self.acc[k][0].add(sign, m, ekt, ekr, mv);
            self.acc[k][1 + layer].add(sign, m, ekt, ekr, mv);
        }
        if (t - self.begin) % self.incr == 0 {
            self.emit(t);
            self.measure_heights(p);
        }
    }

    fn emit(&mut self, t: i64) {
        use std::fmt::Write;
        for (k, s) in self.positions.iter().enumerate() {
            let h = self.heights[k];
            let a = self.acc[k][0];
            let _ = writeln!(
                self.rows,
                "{t},{k},{s:.9e},{h:.9e},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}",
                a.n, a.mass, a.ek_trans, a.ek_rot, a.p.x, a.p.y, a.p.z
            );
            for l in 0..self.layers {
                let a = self.acc[k][1 + l];
                let (lo, hi) = (
                    h * l as f64 / self.layers as f64,
                    h * (l + 1) as f64 / self.layers as f64,
                );
                let _ = writeln!(
                    self.layer_rows,
                    "{t},{k},{l},{lo:.9e},{hi:.9e},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}",
                    a.n, a.mass, a.ek_trans, a.ek_rot, a.p.x, a.p.y, a.p.z
                );
            }
            for a in self.acc[k].iter_mut() {
                *a = Acc::default();
            }
        }
    }

    /// The layers file: `NAME_layers.EXT` next to `NAME.EXT`.
    pub fn layers_file(&self) -> String {
        match self.file_name.rsplit_once('.') {
            Some((stem, ext)) => format!("{stem}_layers.{ext}"),
            None => format!("{}_layers", self.file_name),
        }
    }

    /// Write both files (at the end of the run: a failed run leaves none). Columns: step of the
    /// interval's end, plane index, plane position, flow height, net crossings, mass, Ek_trans,
    /// Ek_rot, momentum (deck frame); the interval is `timeStepIncr` steps.
    pub fn write(&self, dir: &Path, dt: f64, created: &mut Vec<PathBuf>) -> Result<()> {
        let head = format!(
            "# interval_s={:.9e}\nstep,plane,position,height,n_cross,mass,ek_trans,ek_rot,px,py,pz\n",
            self.incr as f64 * dt
        );
        let lhead = format!(
            "# interval_s={:.9e}\nstep,plane,layer,z_lo,z_hi,n_cross,mass,ek_trans,ek_rot,px,py,pz\n",
            self.incr as f64 * dt
        );
        for (name, h, body) in [
            (self.file_name.clone(), head, &self.rows),
            (self.layers_file(), lhead, &self.layer_rows),
        ] {
            let path = dir.join(name);
            super::write_whole(&path, format!("{h}{body}").as_bytes(), created)?;
        }
        Ok(())
    }
}
