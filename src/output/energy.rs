//! The energy budget by mechanism, kept by the engine every step (esys-rs extension
//! `EnergyBudgetSaverPrms`; the paper's §4.4 energy analysis, Figs. 10-12).
//!
//! Terms: potential `Ep = -sum m g.x` and kinetic `Ek` (translational, rotational) of the dynamic
//! particles; elastic energy in the normal, shear and rolling springs of the contacts and in the
//! wall springs; cumulative dissipation by sliding, rolling plasticity, contact dashpots and global
//! damping; the work done on the system by moving walls (and by the drive of non-dynamic particles);
//! the energy carried away by particles that left the domain; and the energy the explicit
//! integration itself creates or destroys, `E_num`. The budget
//!
//! `E0 = Ep + Ek + E_el + D_slip + D_roll + D_damp + D_global - E_num - W_walls + E_removed`
//!
//! holds to round-off at every step, because every term is booked from its own formula:
//! - the integrator `v' = v + F dt/m`, `x' = x + v' dt` changes `Ek` by exactly
//!   `F.v' dt - |F|^2 dt^2/(2m)` (and `M.w' dt - |M|^2 dt^2/(2I)`): the second part is booked as
//!   integration loss, the first as the work of each force on the step's displacement, for every
//!   force separately (contact, wall, damping; gravity's is `-dEp`);
//! - a contact's spring energy and dissipation come from the law (`ContactEnergy`); what its work
//!   on the particles does not account for, `W + dU + D`, is the energy the time discretisation
//!   created at that contact (mostly at contact onset and release, where the force jumps within a
//!   step). It is reported in `E_num` with the integration loss, so the size of the numerical error
//!   is visible next to the physical terms instead of hidden in one of them.
//!
//! Timing: a step's forces are evaluated on the state left by the previous step, so the budget of
//! the state after step `s` is complete right after the force evaluation of step `s + 1` (springs
//! evaluated on it, the work of step `s` booked after its integration); the saver writes it then,
//! labelled `s`, and the last state is evaluated once more when the run ends.

use crate::error::Result;
use crate::math::Vec3;
use crate::model::particles::Particles;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Deterministic parallel sum of `K` terms over `0..n`: fixed chunks, each summed in order, the
/// chunk sums then added in order, so any thread count gives the same bits.
pub fn det_sum<const K: usize>(n: usize, f: impl Fn(usize) -> [f64; K] + Sync) -> [f64; K] {
    const CHUNK: usize = 2048;
    let chunk = |c: usize| {
        let mut acc = [0.0; K];
        for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
            let v = f(i);
            for k in 0..K {
                acc[k] += v[k];
            }
        }
        acc
    };
    let nc = n.div_ceil(CHUNK);
    // the same chunks in the same order either way; waking threads costs more than a few chunks
    let parts: Vec<[f64; K]> = if nc <= 8 {
        (0..nc).map(chunk).collect()
    } else {
        (0..nc).into_par_iter().map(chunk).collect()
    };
    let mut acc = [0.0; K];
    for v in parts {
        for k in 0..K {
            acc[k] += v[k];
        }
    }
    acc
}

/// Work of forces and moments on the step's displacement, `sum F.v' dt + M.w' dt`, over dynamic
/// particles (and that on non-dynamic ones, which their drive absorbs).
pub fn work_on(p: &Particles, i: usize, f: &Vec3, m: &Vec3, dt: f64) -> (f64, f64) {
    let w = (f.dot(&p.vel[i]) + m.dot(&p.angvel[i])) * dt;
    if p.dynamic[i] {
        (w, 0.0)
    } else {
        (0.0, w)
    }
}

/// One row of the budget.
#[derive(Debug, Clone, Copy, Default)]
pub struct Budget {
    pub step: i64,
    pub ep: f64,
    pub ek_trans: f64,
    pub ek_rot: f64,
    pub el_normal: f64,
    pub el_shear: f64,
    pub el_rolling: f64,
    pub el_wall: f64,
    pub d_slip: f64,
    pub d_roll: f64,
    pub d_damp: f64,
    pub d_global: f64,
    pub w_walls: f64,
    pub e_removed: f64,
    pub e_num: f64,
    pub e0: f64,
}

impl Budget {
    pub fn elastic(&self) -> f64 {
        self.el_normal + self.el_shear + self.el_rolling + self.el_wall
    }
    pub fn dissipated(&self) -> f64 {
        self.d_slip + self.d_roll + self.d_damp + self.d_global
    }
    /// `Ep + Ek + E_el + D - E_num - W_walls + E_removed - E0`.
    pub fn closure(&self) -> f64 {
        self.ep + self.ek_trans + self.ek_rot + self.elastic() + self.dissipated()
            - self.e_num
            - self.w_walls
            + self.e_removed
            - self.e0
    }
    /// The name of the first NaN or infinite term (a blow-up the positions may not show yet).
    pub fn non_finite(&self) -> Option<&'static str> {
        [
            (self.ep, "Ep"),
            (self.ek_trans, "Ek_trans"),
            (self.ek_rot, "Ek_rot"),
            (self.el_normal, "E_el_normal"),
            (self.el_shear, "E_el_shear"),
            (self.el_rolling, "E_el_rolling"),
            (self.el_wall, "E_el_wall"),
            (self.d_slip, "D_slip"),
            (self.d_roll, "D_rolling"),
            (self.d_damp, "D_contact_damping"),
            (self.d_global, "D_global_damping"),
            (self.w_walls, "W_walls"),
            (self.e_removed, "E_removed"),
            (self.e_num, "E_numerical"),
        ]
        .into_iter()
        .find(|(v, _)| !v.is_finite())
        .map(|(_, n)| n)
    }
    pub const HEADER: &'static str = "step,t,Ep,Ek_trans,Ek_rot,E_el_normal,E_el_shear,E_el_rolling,E_el_wall,D_slip,D_rolling,D_contact_damping,D_global_damping,W_walls,E_removed,E_numerical,E0,closure_rel";
}

/// What the engine hands the ledger once per force evaluation and once per integration.
#[derive(Debug, Clone, Copy, Default)]
pub struct Evaluated {
    /// Spring energies after this evaluation: normal, shear, rolling, walls.
    pub el: [f64; 4],
    /// Dissipated in this evaluation: slip, rolling plasticity, contact dashpots.
    pub d: [f64; 3],
}

#[derive(Debug, Clone, Copy, Default)]
pub struct Booked {
    /// Work of contact and wall forces on dynamic particles.
    pub w_contacts: f64,
    /// Their work on non-dynamic particles (absorbed by whatever drives those).
    pub w_driven: f64,
    /// Work of the global damping forces (negative: it is dissipation).
    pub w_damping: f64,
    /// Work the wall springs did on moving walls, `-F_on_particle . dx_wall`.
    pub w_on_walls: f64,
    /// The integrator's `|F|^2 dt^2/(2m) + |M|^2 dt^2/(2I)`.
    pub integration_loss: f64,
}

pub struct Ledger {
    pub file_name: String,
    pub when: super::Schedule,
    pub rows: Vec<Budget>,
    /// The running budget (cumulative terms, last state's stores).
    cur: Budget,
    started: bool,
    prev_el: f64,
    pending: Booked,
    /// Largest |closure|/E0 seen over all steps (not only the saved ones).
    pub max_closure_rel: f64,
}

impl Ledger {
    pub fn new(file_name: String, begin: i64, end: i64, incr: i64) -> Ledger {
        Ledger {
            file_name,
            when: super::Schedule::new(begin, end, incr),
            rows: Vec::new(),
            cur: Budget::default(),
            started: false,
            prev_el: 0.0,
            pending: Booked::default(),
            max_closure_rel: 0.0,
        }
    }

    fn due(&self, s: i64) -> bool {
        self.when.due(s)
    }

    /// Book the work of a step (after its integration).
    pub fn book(&mut self, b: Booked) {
        let p = &mut self.pending;
        p.w_contacts += b.w_contacts;
        p.w_driven += b.w_driven;
        p.w_damping += b.w_damping;
        p.w_on_walls += b.w_on_walls;
        p.integration_loss += b.integration_loss;
    }

    /// A wall group removed between steps: the energy of its springs leaves with it, as work
    /// done on the system by whatever removed it.
    pub fn wall_removed(&mut self, u: f64) {
        self.cur.w_walls -= u;
        self.prev_el -= u;
    }

    /// Particles removed from the simulation (left the domain): their energy leaves the budget.
    pub fn removed(&mut self, e: f64) {
        self.cur.e_removed += e;
    }

    /// Potential and kinetic energy (translational, rotational) of the dynamic particles.
    pub fn mechanical(p: &Particles, g: Vec3) -> [f64; 3] {
        det_sum(p.len(), |i| {
            if !p.dynamic[i] {
                return [0.0; 3];
            }
            let m = p.mass[i];
            [
                -m * g.dot(&p.pos[i]),
                0.5 * m * p.vel[i].norm_squared(),
                0.5 * p.inertia[i] * p.angvel[i].norm_squared(),
            ]
        })
    }

    /// Close the budget of the state after step `s`: `mech` from [`Ledger::mechanical`] on that
    /// state, `ev` from the force evaluation on it (call before booking the work of the step that
    /// starts from it).
    pub fn evaluate(&mut self, s: i64, mech: [f64; 3], ev: Evaluated) {
        let [ep, ekt, ekr] = mech;
        let el: f64 = ev.el.iter().sum();
        let d: f64 = ev.d.iter().sum();
        let b = std::mem::take(&mut self.pending);
        let c = &mut self.cur;
        c.step = s;
        c.ep = ep;
        c.ek_trans = ekt;
        c.ek_rot = ekr;
        c.el_normal = ev.el[0];
        c.el_shear = ev.el[1];
        c.el_rolling = ev.el[2];
        c.el_wall = ev.el[3];
        if !self.started {
            self.started = true;
            c.e0 = ep + ekt + ekr + el;
            self.prev_el = el;
        }
        c.d_slip += ev.d[0];
        c.d_roll += ev.d[1];
        c.d_damp += ev.d[2];
        c.d_global -= b.w_damping;
        // the drive of walls and non-dynamic particles puts in what the springs take from them
        c.w_walls += -b.w_on_walls - b.w_driven;
        // what the springs' work and stores do not account for, and the integrator's loss
        c.e_num += (b.w_contacts + b.w_driven + b.w_on_walls) + (el - self.prev_el) + d
            - b.integration_loss;
        self.prev_el = el;
        let rel = if c.e0 != 0.0 {
            (c.closure() / c.e0).abs()
        } else {
            c.closure().abs()
        };
        self.max_closure_rel = self.max_closure_rel.max(rel);
        let row = *c;
        if self.due(s) {
            self.rows.push(row);
        }
    }

    /// At the end of the run: keep the last state's row even when it is not on the saving grid.
    pub fn keep_last(&mut self) {
        if self.started && self.rows.last().is_none_or(|r| r.step != self.cur.step) {
            self.rows.push(self.cur);
        }
    }

    pub fn last(&self) -> &Budget {
        &self.cur
    }

    /// Write the saved rows (once, at the end of the run: a failed run leaves no file).
    pub fn write(&self, dir: &Path, dt: f64, created: &mut Vec<PathBuf>) -> Result<()> {
        let path = dir.join(&self.file_name);
        let mut out = String::with_capacity(200 * (self.rows.len() + 1));
        out.push_str(Budget::HEADER);
        out.push('\n');
        for b in &self.rows {
            let rel = if b.e0 != 0.0 {
                b.closure() / b.e0
            } else {
                b.closure()
            };
            out.push_str(&format!(
                "{},{:.9e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.12e},{:.3e}\n",
                b.step,
                b.step as f64 * dt,
                b.ep,
                b.ek_trans,
                b.ek_rot,
                b.el_normal,
                b.el_shear,
                b.el_rolling,
                b.el_wall,
                b.d_slip,
                b.d_roll,
                b.d_damp,
                b.d_global,
                b.w_walls,
                b.e_removed,
                b.e_num,
                b.e0,
                rel
            ));
        }
        super::write_whole(&path, out.as_bytes(), created)
    }
}
