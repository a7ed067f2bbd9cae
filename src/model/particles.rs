//! Particles as structure-of-arrays: one `Vec` per field, indexed by a dense particle index that is
//! sorted by ESyS id (savers write in id order, dossier §8.2). Ids are the user's, never indices.

use crate::math::{Quat, Vec3};

#[derive(Debug, Default, Clone)]
pub struct Particles {
    pub id: Vec<i64>,
    pub tag: Vec<i64>,
    pub pos: Vec<Vec3>,
    pub vel: Vec<Vec3>,
    pub angvel: Vec<Vec3>,
    pub quat: Vec<Quat>,
    pub force: Vec<Vec3>,
    pub moment: Vec<Vec3>,
    pub radius: Vec<f64>,
    pub mass: Vec<f64>,
    /// Scalar moment of inertia, 0.4 m r^2 for spheres (Model/RotParticle.cpp, dossier §5.2).
    pub inertia: Vec<f64>,
    /// The initial position, moved with the particle across periodic boundaries (so that the
    /// `displacement` is the unwrapped total).
    pub init_pos: Vec<Vec3>,
    /// What the periodic wraps added to `init_pos` (ESyS's circular shift: its checkpoints write
    /// the initial position without it, and it beside; measured in the tutorial's shear cell,
    /// reference_data/esys/findings/tutorial_rerun.md).
    pub circ_shift: Vec<Vec3>,
    /// Position at the last neighbour rebuild, for the Verlet skin test.
    pub rebuild_pos: Vec<Vec3>,
    /// Integrated at all (ESyS `setParticleNonDynamic` clears it).
    pub dynamic: Vec<bool>,
    pub rotational: Vec<bool>,
    pub translational: Vec<bool>,
    /// `RotThermalSphere` state (zero for other particles).
    pub thermal: Vec<Thermal>,
    /// `RotSphereVi`: the angular acceleration of the last step, for its trapezoidal spin
    /// update (none before the first step).
    pub prev_angacc: Vec<Option<Vec3>>,
    /// `RotSphereVi`'s half-step spin (`getAngularVelocityT`), which nothing else uses.
    pub spin_t: Vec<Vec3>,
}

/// A thermal particle's state (`RotThermalSphere`). Debian's ESyS 2.3.5 keeps these values but
/// uses none of them: temperatures never change and nothing expands (measured:
/// reference_data/esys/findings/thermal.md), so esys-rs only stores and saves them.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Thermal {
    pub temperature: f64,
    pub eq_temperature: f64,
    pub cp: f64,
    pub eq_radius: f64,
    pub expansion: [f64; 3],
}

/// One particle's values, used to add particles and to hand copies to the deck.
#[derive(Debug, Clone)]
pub struct ParticleData {
    pub id: i64,
    pub tag: i64,
    pub pos: Vec3,
    pub vel: Vec3,
    pub angvel: Vec3,
    pub quat: Quat,
    pub force: Vec3,
    pub moment: Vec3,
    pub radius: f64,
    pub mass: f64,
    pub init_pos: Vec3,
    pub circ_shift: Vec3,
    pub thermal: Thermal,
    /// `RotSphereVi`'s half-step spin.
    pub spin_t: Vec3,
}

impl ParticleData {
    pub fn new(id: i64, pos: Vec3, radius: f64, mass: f64) -> Self {
        ParticleData {
            id,
            tag: 0,
            pos,
            vel: Vec3::zeros(),
            angvel: Vec3::zeros(),
            quat: Quat::new(1.0, 0.0, 0.0, 0.0),
            force: Vec3::zeros(),
            moment: Vec3::zeros(),
            radius,
            mass,
            init_pos: pos,
            circ_shift: Vec3::zeros(),
            // a new particle's equilibrium radius is its radius (measured)
            thermal: Thermal {
                eq_radius: radius,
                ..Thermal::default()
            },
            spin_t: Vec3::zeros(),
        }
    }
}

impl Particles {
    pub fn len(&self) -> usize {
        self.id.len()
    }
    pub fn is_empty(&self) -> bool {
        self.id.is_empty()
    }

    pub fn push(&mut self, p: &ParticleData) {
        self.id.push(p.id);
        self.tag.push(p.tag);
        self.pos.push(p.pos);
        self.vel.push(p.vel);
        self.angvel.push(p.angvel);
        self.quat.push(p.quat);
        self.force.push(p.force);
        self.moment.push(p.moment);
        self.radius.push(p.radius);
        self.mass.push(p.mass);
        self.inertia.push(0.4 * p.mass * p.radius * p.radius);
        self.init_pos.push(p.init_pos);
        self.circ_shift.push(p.circ_shift);
        self.rebuild_pos.push(p.pos);
        self.dynamic.push(true);
        self.rotational.push(true);
        self.translational.push(true);
        self.thermal.push(p.thermal);
        self.prev_angacc.push(None);
        self.spin_t.push(p.spin_t);
    }

    pub fn get(&self, i: usize) -> ParticleData {
        ParticleData {
            id: self.id[i],
            tag: self.tag[i],
            pos: self.pos[i],
            vel: self.vel[i],
            angvel: self.angvel[i],
            quat: self.quat[i],
            force: self.force[i],
            moment: self.moment[i],
            radius: self.radius[i],
            mass: self.mass[i],
            init_pos: self.init_pos[i],
            circ_shift: self.circ_shift[i],
            thermal: self.thermal[i],
            spin_t: self.spin_t[i],
        }
    }

    /// Reorder every field by `order` (new index k holds old index order[k]).
    pub fn permute(&mut self, order: &[usize]) {
        fn p<T: Clone>(v: &mut Vec<T>, o: &[usize]) {
            *v = o.iter().map(|&i| v[i].clone()).collect();
        }
        p(&mut self.id, order);
        p(&mut self.tag, order);
        p(&mut self.pos, order);
        p(&mut self.vel, order);
        p(&mut self.angvel, order);
        p(&mut self.quat, order);
        p(&mut self.force, order);
        p(&mut self.moment, order);
        p(&mut self.radius, order);
        p(&mut self.mass, order);
        p(&mut self.inertia, order);
        p(&mut self.init_pos, order);
        p(&mut self.circ_shift, order);
        p(&mut self.rebuild_pos, order);
        p(&mut self.dynamic, order);
        p(&mut self.rotational, order);
        p(&mut self.translational, order);
        p(&mut self.thermal, order);
        p(&mut self.prev_angacc, order);
        p(&mut self.spin_t, order);
    }
}

/// ESyS tag selection for densities, tagged savers and walls: `(ptag & mask) == (tag & mask)`.
#[inline]
pub fn tag_matches(ptag: i64, tag: i64, mask: i64) -> bool {
    (ptag & mask) == (tag & mask)
}
