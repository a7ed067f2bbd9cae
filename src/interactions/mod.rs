//! Interactions: pair contact laws, wall laws, body forces and damping, and the group machinery
//! that applies them.
//!
//! A pair law is one file implementing [`PairLaw`] plus one row in the binding layer's table
//! ([`crate::lsm::interactions`]), where the ESyS `*Prms` name and keywords meet the Rust type;
//! the engine knows no ESyS names. Pair forces are computed in two passes so that
//! any thread count gives the same bits: pass 1 evaluates every contact in parallel into that
//! contact's own slot (also updating its history), pass 2 gathers, per particle, the slots of its
//! contacts in a fixed order (a CSR list built with the neighbour list). No atomics, no locks.

pub mod body;
pub mod damping;
pub mod dashpot;
pub mod elastic;
pub mod friction;
pub mod line_mesh;
pub mod lost;
pub mod mesh;
pub mod order;
pub mod rolling;
pub mod rot_friction;
pub mod sphere_body;
pub mod thermal;
pub mod vw_friction;
pub mod wall;

use crate::math::Vec3;
use crate::model::particles::{tag_matches, Particles};
use crate::neighbour::Candidate;
use rayon::prelude::*;

/// What a deck's interaction `*Prms` object becomes when it is added to a simulation
/// (`createInteractionGroup`): a pair group, a wall law, a body force or a damping.
pub enum GroupSpec {
    Pair(PairGroup),
    Wall {
        name: String,
        /// The ESyS class it came from, for messages.
        prms: &'static str,
        wall: String,
        normal_k: f64,
        law: wall::WallLaw,
    },
    Gravity(body::Gravity),
    Damping(damping::Damping),
    /// The elastic law of the sphere body of that name.
    SphereBody {
        name: String,
        body: String,
        normal_k: f64,
    },
    /// A triangle-mesh law on the mesh of that name.
    Mesh {
        name: String,
        mesh: String,
        normal_k: f64,
    },
}

/// Kinematics of one pair at the start of a step (x2, v2 are of the periodic image nearest p1).
pub struct PairKin {
    pub x1: Vec3,
    pub x2: Vec3,
    pub v1: Vec3,
    pub v2: Vec3,
    pub w1: Vec3,
    pub w2: Vec3,
    pub r1: f64,
    pub r2: f64,
    /// Inverse masses (0 for a non-dynamic particle), filled only for laws that ask
    /// ([`PairLaw::needs_mass`]); 0 otherwise.
    pub im1: f64,
    pub im2: f64,
}

/// One contact's energy terms from its last evaluation (the engine's energy budget,
/// [`crate::energy`]): elastic energy stored in the normal, shear and rolling springs, and what
/// this step dissipated by sliding, by rolling plasticity and in contact dashpots.
#[derive(Debug, Clone, Copy, Default)]
pub struct ContactEnergy {
    pub normal: f64,
    pub shear: f64,
    pub rolling: f64,
    pub slip: f64,
    pub roll_plastic: f64,
    pub damping: f64,
}

/// One pair interaction object: ESyS keeps one per candidate pair in the group, touching or not.
/// Laid out hot-first (`repr(C)`): deciding that a pair is apart reads only the first cache line.
#[derive(Debug, Clone)]
#[repr(C)]
pub struct Contact {
    pub i: u32,
    pub j: u32,
    pub touching: bool,
    pub slipping: bool,
    /// Periodic image offset added to `x_j` (zero unless the pair crosses a periodic boundary).
    pub shift: Vec3,
    /// Normal and shear stiffness of this pair after the law's radius scaling.
    pub k: f64,
    pub ks: f64,
    /// Normal force on p1 in the last evaluation.
    pub fn1: Vec3,
    /// Tangential (shear-spring) force on p1: the history that persists between steps.
    pub ft: Vec3,
    /// Moments on p1 and p2.
    pub m1: Vec3,
    pub m2: Vec3,
    /// Contact point (ESyS: on the centre line, at R2 from p2).
    pub pos: Vec3,
    /// Energy dissipated by sliding in the last step, as ESyS's `dissipated_energy` field defines
    /// it (`|Ft . ds|`).
    pub e_diss: f64,
    /// Rolling-resistance moment on p1 (history of the rolling spring; p2 gets the opposite).
    pub mr: Vec3,
    pub en: ContactEnergy,
    /// For a pair across a periodic boundary, p2's own copy of the interaction. ESyS computes such
    /// a pair on both sides, each with the partner's shifted ghost copy (`(x1 - L) - x2` and
    /// `x1 - (x2 + L)` round differently) and each with its own shear history; p1 takes its force
    /// from this contact, p2 from the twin.
    pub twin: Option<Box<Contact>>,
}

impl Contact {
    pub fn new(i: u32, j: u32, shift: Vec3, k: f64, ks: f64, pos: Vec3) -> Contact {
        Contact {
            i,
            j,
            shift,
            k,
            ks,
            fn1: Vec3::zeros(),
            ft: Vec3::zeros(),
            m1: Vec3::zeros(),
            m2: Vec3::zeros(),
            pos,
            touching: false,
            slipping: false,
            e_diss: 0.0,
            mr: Vec3::zeros(),
            en: ContactEnergy::default(),
            twin: None,
        }
    }

    /// Total force on p1 (ESyS's interaction `force` field); p2 receives the opposite.
    pub fn force_on_1(&self) -> Vec3 {
        self.fn1 + self.ft
    }

    /// The spheres have parted: [`Contact::clear`], but with `keep_force` the last normal force
    /// stays for the savers (ESyS's NRotElastic, [`PairLaw::keeps_last_force`]). A pair apart
    /// already is left untouched, so apart pairs stay write-free.
    pub fn part(&mut self, keep_force: bool) {
        if !self.touching {
            return;
        }
        let last = self.fn1;
        self.clear();
        if keep_force {
            self.fn1 = last;
        }
    }

    pub fn clear(&mut self) {
        if !self.touching {
            // already cleared: apart pairs are the common case, keep them write-free
            return;
        }
        self.fn1 = Vec3::zeros();
        self.ft = Vec3::zeros();
        self.m1 = Vec3::zeros();
        self.m2 = Vec3::zeros();
        self.touching = false;
        self.slipping = false;
        self.e_diss = 0.0;
        self.mr = Vec3::zeros();
        self.en = ContactEnergy::default();
    }
}

/// A pair contact law.
pub trait PairLaw: Send + Sync {
    /// (normal, shear) stiffness of a pair of radii r1, r2.
    fn stiffness(&self, r1: f64, r2: f64) -> (f64, f64);
    /// Update `c` (forces, moments, history) for one step of length dt.
    fn eval(&self, c: &mut Contact, k: &PairKin, dt: f64);
    /// Elastic energy stored in the contact.
    fn potential_energy(&self, c: &Contact) -> f64;
    /// Whether the law needs rotational particles (`RotSphere`).
    fn rotational(&self) -> bool;
    /// Whether a new interaction starts with ESyS's contact-point formula (friction laws) rather
    /// than at the origin (ESyS's elastic and dashpot interactions; measured in their RAW files).
    fn initial_contact_point(&self) -> bool {
        true
    }
    /// Whether the law can act on a pair that is not in contact (a dashpot with cutoff > 1).
    fn reaches_apart(&self) -> bool {
        false
    }
    /// The interaction's `count` field: 1 while it touches.
    fn count(&self, c: &Contact) -> f64 {
        c.touching as i64 as f64
    }
    /// The interaction `force` field: ESyS's friction laws save the force on p1, its elastic and
    /// dashpot laws the force on p2 (measured: opposite signs in RAW_WITH_ID files).
    fn force_field(&self, c: &Contact) -> Vec3 {
        c.force_on_1()
    }
    /// Elastic energy in the (normal, shear, rolling) springs after the last evaluation. The
    /// default fits the laws whose `fn1` and `ft` are pure spring forces.
    fn energies(&self, c: &Contact) -> [f64; 3] {
        if !c.touching {
            return [0.0; 3];
        }
        let es = if c.ks > 0.0 {
            0.5 * c.ft.norm_squared() / c.ks
        } else {
            0.0
        };
        let en = if c.k > 0.0 {
            0.5 * c.fn1.norm_squared() / c.k
        } else {
            0.0
        };
        [en, es, 0.0]
    }
    /// Whether the saved `force` and `potential_energy` of a parted pair stay those of its
    /// last contact (ESyS's elastic law) rather than zero; the force is not applied either way.
    fn keeps_last_force(&self) -> bool {
        false
    }
    /// Whether `eval` reads the inverse masses of [`PairKin`] (contact damping).
    fn needs_mass(&self) -> bool {
        false
    }
    /// Whether the group keeps its surviving interactions in their places at a neighbour rebuild
    /// (new ones appended), as ESyS's friction-type groups do. The laws without history (elastic,
    /// dashpot) are listed afresh in creation order at every rebuild instead (measured bitwise:
    /// the per-particle summation order, findings/ulp_probe).
    fn keeps_places(&self) -> bool {
        true
    }
}

/// Normal repulsion of the linear laws: ESyS's `F = D k (dist - r0)/dist` on p2, contact point
/// `x2 + (R2/r0) D` (Model/ElasticInteraction.cpp, dossier §4.1). Returns `None` when apart
/// (touching iff `dist^2 < r0^2`, strictly).
#[inline]
pub fn linear_normal(k: &PairKin, stiff: f64) -> Option<(Vec3, Vec3, Vec3, f64)> {
    let d = k.x1 - k.x2;
    let dist2 = d.norm_squared();
    let r0 = k.r1 + k.r2;
    if dist2 >= r0 * r0 {
        return None;
    }
    let dist = dist2.sqrt();
    let f_on_2 = d * (stiff * (dist - r0) / dist);
    let pos = k.x2 + d * (k.r2 / r0);
    Some((f_on_2, pos, d, dist2))
}

/// The incremental shear spring with a Coulomb cap shared by ESyS's friction laws: add the
/// tangential part of the relative displacement `ds` (its component along `d` removed) times
/// `ks` to `Ft`; if `|Ft| > mu_test |Fn|`, rescale it to `mu_cap |Fn|` and record the slip and the
/// energy it dissipated, `|Ft . ds|` (Model/FrictionInteraction.cpp, RotFricInteraction.cpp).
#[inline]
pub fn shear_spring(
    c: &mut Contact,
    mut ds: Vec3,
    d: &Vec3,
    dist2: f64,
    fn_abs: f64,
    mu_test: f64,
    mu_cap: f64,
) {
    ds -= d * (ds.dot(d) / dist2);
    c.ft += ds * c.ks;
    let ft_abs = c.ft.norm();
    if ft_abs > mu_test * fn_abs {
        let cap = mu_cap * fn_abs;
        c.ft *= cap / ft_abs;
        c.slipping = true;
        c.e_diss = c.ft.dot(&ds).abs();
        // Coulomb work for the energy budget: the capped force times the slip length
        // (|Ft_trial| - |Ft|)/ks, i.e. the part of this step's displacement the spring did not take
        c.en.slip = cap * (ft_abs - cap) / c.ks;
    } else {
        c.slipping = false;
        c.e_diss = 0.0;
        c.en.slip = 0.0;
    }
}

/// The tangential step of ESyS's rotational friction law, shared by `RotFriction` and the rolling
/// law: the contact point's velocity on each sphere `vp_i = v_i + w_i x (pos - x_i)`, the shear
/// spring on `ds = (vp2 - vp1) dt`, and the moments of the shear force about the two centres.
/// Returns (vp1, vp2).
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn rot_friction_shear(
    c: &mut Contact,
    k: &PairKin,
    d: &Vec3,
    dist2: f64,
    fn_abs: f64,
    mu_static: f64,
    mu_dynamic: f64,
    dt: f64,
) -> (Vec3, Vec3) {
    let pos = c.pos;
    let vp1 = k.v1 + k.w1.cross(&(pos - k.x1));
    let vp2 = k.v2 + k.w2.cross(&(pos - k.x2));
    shear_spring(c, (vp2 - vp1) * dt, d, dist2, fn_abs, mu_static, mu_dynamic);
    c.m1 = (pos - k.x1).cross(&c.ft);
    c.m2 = (pos - k.x2).cross(&(-c.ft));
    (vp1, vp2)
}

/// The force on p2 as ESyS's elastic and dashpot laws save it: `-F_on_1`, but `+0` for a pair
/// that has no force (never touched, or reset), where negating would print `-0` (measured: ESyS
/// writes `0 0 0` for such pairs in RAW_WITH_ID files, findings/ulp_probe).
pub fn saved_force_on_2(c: &Contact) -> Vec3 {
    let f = c.force_on_1();
    if f == Vec3::zeros() {
        Vec3::zeros()
    } else {
        -f
    }
}

/// Elastic energy of a touching linear contact: `Fn^2/(2k) + Ft^2/(2ks)` (ESyS's
/// `potential_energy` field; the shear term vanishes for laws without a shear spring).
pub fn spring_energy(c: &Contact) -> f64 {
    if !c.touching {
        return 0.0;
    }
    let es = if c.ks > 0.0 {
        0.5 * c.ft.norm_squared() / c.ks
    } else {
        0.0
    };
    0.5 * c.fn1.norm_squared() / c.k + es
}

/// The normal part shared by the linear laws: set `c`'s normal force on p1, contact point and
/// touching flag from [`linear_normal`], or clear `c` when apart. Returns the normal force on p2,
/// `D` and `|D|^2` for the shear part.
#[inline]
pub fn linear_contact(c: &mut Contact, k: &PairKin) -> Option<(Vec3, Vec3, f64)> {
    match linear_normal(k, c.k) {
        Some((f_on_2, pos, d, dist2)) => {
            c.fn1 = -f_on_2;
            c.pos = pos;
            c.touching = true;
            Some((f_on_2, d, dist2))
        }
        None => {
            c.clear();
            None
        }
    }
}

/// Which pairs a group acts on: all, or ESyS's tagged rule (tags sorted ascending on both sides,
/// `(t1&m1)==(tag1&m1) && (t2&m2)==(tag2&m2)`, pis/pi_storage_ne_t.hpp, dossier §3.1).
#[derive(Debug, Clone)]
pub struct TagFilter {
    pub tag1: i64,
    pub mask1: i64,
    pub tag2: i64,
    pub mask2: i64,
}

impl TagFilter {
    pub fn new(tag1: i64, mask1: i64, tag2: i64, mask2: i64) -> TagFilter {
        if tag1 <= tag2 {
            TagFilter {
                tag1,
                mask1,
                tag2,
                mask2,
            }
        } else {
            TagFilter {
                tag1: tag2,
                mask1: mask2,
                tag2: tag1,
                mask2: mask1,
            }
        }
    }
    pub fn accepts(&self, a: i64, b: i64) -> bool {
        let (t1, t2) = if a <= b { (a, b) } else { (b, a) };
        tag_matches(t1, self.tag1, self.mask1) && tag_matches(t2, self.tag2, self.mask2)
    }
}

/// The laws a pair group can hold (static dispatch: one monomorphic loop per law).
#[derive(Debug, Clone)]
pub enum Law {
    Elastic(elastic::Elastic),
    NRotFriction(friction::NRotFriction),
    RotFriction(rot_friction::RotFriction),
    RollingFriction(rolling::RollingFriction),
    LinearDashpot(dashpot::LinearDashpot),
    VWFriction(vw_friction::VWFriction),
    Thermal(thermal::Thermal),
}

impl Law {
    /// The law as ESyS's 2D mode (`force2dComputations`) computes it (dossier §8.3): NRotElastic
    /// scaled per contact length, `K/(R1+R2)` (measured); RotFriction and RotElastic unscaled.
    pub fn to_2d(&mut self) {
        match self {
            Law::Elastic(e) => {
                e.scaling = match e.scaling {
                    elastic::ElasticScaling::MeanArea => elastic::ElasticScaling::PerLength,
                    elastic::ElasticScaling::MeanRadius => elastic::ElasticScaling::None,
                    s => s,
                }
            }
            Law::RotFriction(f) => f.two_d = true,
            // measured: in 2D NRotFriction's normal and shear springs are unscaled
            Law::NRotFriction(f) => f.scaling = false,
            _ => {}
        }
    }
}

macro_rules! with_law {
    ($law:expr, $l:ident => $body:expr) => {
        match $law {
            Law::Elastic($l) => $body,
            Law::NRotFriction($l) => $body,
            Law::RotFriction($l) => $body,
            Law::RollingFriction($l) => $body,
            Law::LinearDashpot($l) => $body,
            Law::VWFriction($l) => $body,
            Law::Thermal($l) => $body,
        }
    };
}

impl Law {
    pub fn rotational(&self) -> bool {
        with_law!(self, l => l.rotational())
    }
    pub fn potential_energy(&self, c: &Contact) -> f64 {
        with_law!(self, l => l.potential_energy(c))
    }
    pub fn stiffness(&self, r1: f64, r2: f64) -> (f64, f64) {
        with_law!(self, l => l.stiffness(r1, r2))
    }
    pub fn initial_contact_point(&self) -> bool {
        with_law!(self, l => l.initial_contact_point())
    }
    pub fn force_field(&self, c: &Contact) -> Vec3 {
        with_law!(self, l => l.force_field(c))
    }
    pub fn keeps_places(&self) -> bool {
        with_law!(self, l => l.keeps_places())
    }
    pub fn reaches_apart(&self) -> bool {
        with_law!(self, l => l.reaches_apart())
    }
    pub fn energies(&self, c: &Contact) -> [f64; 3] {
        with_law!(self, l => l.energies(c))
    }
    pub fn needs_mass(&self) -> bool {
        with_law!(self, l => l.needs_mass())
    }
    pub fn keeps_last_force(&self) -> bool {
        with_law!(self, l => l.keeps_last_force())
    }
    pub fn count(&self, c: &Contact) -> f64 {
        with_law!(self, l => l.count(c))
    }
    /// A new interaction object of p1 at `x[0]` and p2 at `x[1]` (its image with `shift`): the
    /// law's stiffness of the pair, and ESyS's contact point at creation,
    /// x2 + (R2/r0)(x1 - x2), which savers print for pairs that have not touched yet (the
    /// elastic and dashpot laws start at the origin instead).
    pub fn new_contact(&self, ij: [u32; 2], shift: Vec3, x: [Vec3; 2], r: [f64; 2]) -> Contact {
        let (k, ks) = self.stiffness(r[0], r[1]);
        let r0 = r[0] + r[1];
        let pos = if self.initial_contact_point() {
            x[1] + (x[0] - x[1]) * (r[1] / r0)
        } else {
            Vec3::zeros()
        };
        Contact::new(ij[0], ij[1], shift, k, ks, pos)
    }
}

/// Evaluate one contact with p1 at `x1` and p2 at `x2` (one of them a periodic image).
#[inline]
fn eval_contact(law: &Law, c: &mut Contact, pp: &Particles, x1: Vec3, x2: Vec3, dt: f64) {
    let (i, j) = (c.i as usize, c.j as usize);
    let inv_mass = |k: usize| {
        if pp.dynamic[k] {
            1.0 / pp.mass[k]
        } else {
            0.0
        }
    };
    let load = |mass: bool| Motion {
        v: [pp.vel[i], pp.vel[j]],
        w: [pp.angvel[i], pp.angvel[j]],
        im: if mass {
            [inv_mass(i), inv_mass(j)]
        } else {
            [0.0; 2]
        },
    };
    eval_pair(law, c, [x1, x2], [pp.radius[i], pp.radius[j]], load, dt);
}

/// The velocities, spins and inverse masses (0 unless the law asks) of a pair's particles.
pub struct Motion {
    pub v: [Vec3; 2],
    pub w: [Vec3; 2],
    pub im: [f64; 2],
}

/// One pair's step: a pair apart is parted without loading its motion (most candidates are
/// apart; the test is the laws' own, `dist^2 < r0^2`, so no pair is treated differently), the
/// others evaluated by the law. `load(needs_mass)` gives the pair's motion.
#[inline]
pub fn eval_pair(
    law: &Law,
    c: &mut Contact,
    x: [Vec3; 2],
    r: [f64; 2],
    load: impl FnOnce(bool) -> Motion,
    dt: f64,
) {
    let r0 = r[0] + r[1];
    if (x[0] - x[1]).norm_squared() >= r0 * r0 && !law.reaches_apart() {
        c.part(law.keeps_last_force());
        return;
    }
    let m = load(law.needs_mass());
    let kin = PairKin {
        x1: x[0],
        x2: x[1],
        v1: m.v[0],
        v2: m.v[1],
        w1: m.w[0],
        w2: m.w[1],
        r1: r[0],
        r2: r[1],
        im1: m.im[0],
        im2: m.im[1],
    };
    with_law!(law, l => l.eval(c, &kin, dt));
}

/// What a neighbour rebuild hands every pair group.
pub struct Rebuild<'a> {
    /// Candidate pairs (within `r1 + r2 + skin`), in (i, j) order.
    pub cands: &'a [Candidate],
    /// Image shift vector of a candidate's periodic offset.
    pub shifts: &'a dyn Fn([i8; 3]) -> Vec3,
    /// Ids of the particles at the previous rebuild (contacts index particles by position).
    pub old_ids: Option<&'a [i64]>,
    pub cells: &'a order::EsysCells,
    pub cell_order: &'a order::CellOrder,
    /// Per particle: wrapped across a periodic boundary since the previous rebuild.
    pub wrapped: &'a [bool],
    /// Count of rebuilds so far: the creation epoch of new interactions.
    pub epoch: u32,
}

/// A named group of pair interactions of one law.
#[derive(Debug, Clone)]
pub struct PairGroup {
    pub name: String,
    /// The ESyS Prms class it came from (for messages and checkpoints).
    pub prms: &'static str,
    pub law: Law,
    pub filter: Option<TagFilter>,
    pub contacts: Vec<Contact>,
    /// Per contact, its place in ESyS's storage seen from p1 and from p2 ([`order`]): the order in
    /// which each particle sums its contact forces. Kept apart from the contacts, which the time
    /// step streams through, because it is only read at rebuilds.
    order: Vec<[order::OrderKey; 2]>,
    /// Per contact, written by pass 1: bit 0 = touching on p1's side, bit 1 = on p2's side.
    touch: Vec<u8>,
    /// CSR: contacts of particle p are `adj[adj_start[p]..adj_start[p+1]]`, each `contact<<1 | side`.
    adj_start: Vec<u32>,
    adj: Vec<u32>,
}

/// Contacts smaller than this are evaluated serially: rayon's split cost beats the work.
const PAR_MIN: usize = 512;

impl PairGroup {
    pub fn new(name: String, prms: &'static str, law: Law, filter: Option<TagFilter>) -> PairGroup {
        PairGroup {
            name,
            prms,
            law,
            filter,
            contacts: Vec::new(),
            order: Vec::new(),
            touch: Vec::new(),
            adj_start: Vec::new(),
            adj: Vec::new(),
        }
    }

    /// Rebuild the contact list from new candidates. As in ESyS, an existing interaction survives
    /// a rebuild only while it is "persistent", `|D|^2 <= r0^2`; every other candidate pair gets a
    /// new interaction object (zero history, contact point from the creation formula). Measured: a
    /// pair resting at exactly `|D| = r0` keeps its creation-time contact point for the whole run,
    /// while a pair that has separated shows the point of its re-creation.
    pub fn rebuild(&mut self, r: &Rebuild, p: &Particles) {
        use std::collections::HashMap;
        let Rebuild {
            cands,
            shifts,
            old_ids,
            cells,
            cell_order,
            wrapped,
            epoch,
        } = *r;
        let mut old: HashMap<(i64, i64), (Contact, [order::OrderKey; 2])> =
            HashMap::with_capacity(self.contacts.len());
        if let Some(ids) = old_ids {
            for (c, o) in self.contacts.drain(..).zip(self.order.drain(..)) {
                old.insert((ids[c.i as usize], ids[c.j as usize]), (c, o));
            }
        }
        self.contacts.clear();
        self.order.clear();
        let keep_places = self.law.keeps_places();
        for cd in cands {
            let (i, j) = (cd.i as usize, cd.j as usize);
            if let Some(f) = &self.filter {
                if !f.accepts(p.tag[i], p.tag[j]) {
                    continue;
                }
            }
            let shift = shifts(cd.shift);
            let x2 = p.pos[j] + shift;
            let d2 = (p.pos[i] - x2).norm_squared();
            let r0 = p.radius[i] + p.radius[j];
            let fresh_keys = || {
                let (x1, x2i) = (p.pos[i], p.pos[j]);
                [
                    order::key(
                        cells,
                        cell_order,
                        epoch,
                        &x1,
                        p.id[i],
                        &(x2i + shift),
                        p.id[j],
                    ),
                    order::key(
                        cells,
                        cell_order,
                        epoch,
                        &x2i,
                        p.id[j],
                        &(x1 - shift),
                        p.id[i],
                    ),
                ]
            };
            let (c, keys) = match old.remove(&(p.id[i], p.id[j])) {
                Some((prev, keys)) if d2 <= r0 * r0 => {
                    let mut c = Contact {
                        i: cd.i,
                        j: cd.j,
                        shift,
                        ..prev
                    };
                    // A particle wrapped since: the pair may have started or stopped crossing.
                    // When it stops, the copy that goes on is that of the worker now holding
                    // both particles: p2's copy (the twin) if p1 is the one that moved.
                    match (shift != Vec3::zeros(), c.twin.take()) {
                        (true, None) => c.twin = Some(Box::new(c.clone())),
                        (true, Some(mut t)) => {
                            // indices move when particles are deleted or re-sorted: the twin
                            // must follow (it is evaluated and booked with its own i, j)
                            t.i = cd.i;
                            t.j = cd.j;
                            c.twin = Some(t)
                        }
                        (false, Some(t)) if wrapped.get(i).copied().unwrap_or(false) => {
                            c = Contact {
                                i: cd.i,
                                j: cd.j,
                                shift,
                                twin: None,
                                ..*t
                            };
                        }
                        (false, _) => {}
                    }
                    let keys = if keep_places { keys } else { fresh_keys() };
                    (c, keys)
                }
                _ => {
                    let mut c = self.law.new_contact(
                        [cd.i, cd.j],
                        shift,
                        [p.pos[i], x2],
                        [p.radius[i], p.radius[j]],
                    );
                    if shift != Vec3::zeros() {
                        let mut t = c.clone();
                        t.pos -= shift;
                        c.twin = Some(Box::new(t));
                    }
                    (c, fresh_keys())
                }
            };
            self.order.push(keys);
            self.contacts.push(c);
        }
        self.build_csr(p.len());
    }

    fn build_csr(&mut self, n: usize) {
        let mut start = vec![0u32; n + 1];
        for c in &self.contacts {
            start[c.i as usize + 1] += 1;
            start[c.j as usize + 1] += 1;
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let mut adj = vec![0u32; 2 * self.contacts.len()];
        for (ci, c) in self.contacts.iter().enumerate() {
            adj[fill[c.i as usize] as usize] = (ci as u32) << 1;
            fill[c.i as usize] += 1;
            adj[fill[c.j as usize] as usize] = ((ci as u32) << 1) | 1;
            fill[c.j as usize] += 1;
        }
        // each particle sums its contacts in ESyS's storage order
        for k in 0..n {
            let slice = &mut adj[start[k] as usize..start[k + 1] as usize];
            slice.sort_by_key(|&e| self.order[(e >> 1) as usize][(e & 1) as usize]);
        }
        self.adj_start = start;
        self.adj = adj;
    }

    /// Pass 1 and pass 2: evaluate all contacts, then add their forces and moments to particles.
    pub fn apply(&mut self, p: &mut Particles, dt: f64) {
        {
            let pp: &Particles = p;
            let law = &self.law;
            let run = |(c, touch): (&mut Contact, &mut u8)| {
                let (i, j) = (c.i as usize, c.j as usize);
                eval_contact(law, c, pp, pp.pos[i], pp.pos[j] + c.shift, dt);
                let mut t1 = c.touching;
                if let Some(t) = c.twin.as_deref_mut() {
                    eval_contact(law, t, pp, pp.pos[i] - t.shift, pp.pos[j], dt);
                    t1 = t.touching;
                }
                *touch = c.touching as u8 | (t1 as u8) << 1;
            };
            self.touch.resize(self.contacts.len(), 0);
            if self.contacts.len() >= PAR_MIN {
                self.contacts
                    .par_iter_mut()
                    .zip(self.touch.par_iter_mut())
                    .with_min_len(256)
                    .for_each(run);
            } else {
                self.contacts
                    .iter_mut()
                    .zip(self.touch.iter_mut())
                    .for_each(run);
            }
        }
        let contacts = &self.contacts;
        let touch = &self.touch;
        let adj_start = &self.adj_start;
        let adj = &self.adj;
        let gather = |(idx, (f, m)): (usize, (&mut Vec3, &mut Vec3))| {
            for &e in &adj[adj_start[idx] as usize..adj_start[idx + 1] as usize] {
                // like ESyS, only a touching interaction applies forces (and the bytes of `touch`
                // are cheaper to read than the contact)
                if touch[(e >> 1) as usize] & (1 << (e & 1)) == 0 {
                    continue;
                }
                let c = &contacts[(e >> 1) as usize];
                // ESyS applies the normal and the tangential force as two separate additions
                // (Fn first), which rounds differently from adding their sum.
                if e & 1 == 0 {
                    *f += c.fn1;
                    *f += c.ft;
                    *m += c.m1;
                } else {
                    let c = c.twin.as_deref().unwrap_or(c);
                    *f -= c.fn1;
                    *f -= c.ft;
                    *m += c.m2;
                }
            }
        };
        if p.len() >= PAR_MIN {
            p.force
                .par_iter_mut()
                .zip(p.moment.par_iter_mut())
                .enumerate()
                .with_min_len(256)
                .for_each(gather);
        } else {
            p.force
                .iter_mut()
                .zip(p.moment.iter_mut())
                .enumerate()
                .for_each(gather);
        }
    }

    /// The energy budget's view of this step (after integration): the work of the contact forces
    /// and moments on the step's displacement (on dynamic, on non-dynamic particles), the spring
    /// energies (normal, shear, rolling) and what the evaluation dissipated (slip, rolling
    /// plasticity, dashpots). A periodic pair's two copies each count half of its energies.
    pub fn tally(&self, p: &Particles, dt: f64) -> [f64; 8] {
        let law = &self.law;
        crate::output::energy::det_sum(self.contacts.len(), |e| {
            let c = &self.contacts[e];
            let t = c.twin.as_deref().unwrap_or(c);
            if !c.touching && !t.touching {
                return [0.0; 8];
            }
            let mut out = [0.0; 8];
            let mut add = |(a, b): (f64, f64)| {
                out[0] += a;
                out[1] += b;
            };
            if c.touching {
                add(crate::output::energy::work_on(
                    p,
                    c.i as usize,
                    &c.force_on_1(),
                    &c.m1,
                    dt,
                ));
            }
            if t.touching {
                add(crate::output::energy::work_on(
                    p,
                    t.j as usize,
                    &(-t.force_on_1()),
                    &t.m2,
                    dt,
                ));
            }
            let share = if c.twin.is_some() { 0.5 } else { 1.0 };
            for x in [c, t].iter().take(if c.twin.is_some() { 2 } else { 1 }) {
                let el = law.energies(x);
                let d = [x.en.slip, x.en.roll_plastic, x.en.damping];
                for k in 0..3 {
                    out[2 + k] += share * el[k];
                    out[5 + k] += share * d[k];
                }
            }
            out
        })
    }

    /// Give the interactions of a loaded checkpoint their history: each contact the file lists
    /// (by particle ids) takes its stiffnesses, flags and shear force, and the file's order
    /// becomes the storage order; contacts it does not list keep a fresh state and come after.
    pub fn restore(&mut self, saved: &[crate::input::restart::RestartFriction], ids: &[i64]) {
        use std::collections::HashMap;
        let at: HashMap<(i64, i64), usize> = saved
            .iter()
            .enumerate()
            .map(|(k, f)| ((f.id1.min(f.id2), f.id1.max(f.id2)), k))
            .collect();
        let mut extra = saved.len();
        for (c, keys) in self.contacts.iter_mut().zip(self.order.iter_mut()) {
            let (a, b) = (ids[c.i as usize], ids[c.j as usize]);
            let k = match at.get(&(a.min(b), a.max(b))) {
                Some(&k) => {
                    let f = &saved[k];
                    c.k = f.k;
                    c.ks = f.ks;
                    c.touching = f.touching;
                    c.slipping = f.slipping;
                    // the file's force is on its first particle
                    c.ft = if f.id1 == a { f.ft } else { -f.ft };
                    k
                }
                None => {
                    extra += 1;
                    extra - 1
                }
            };
            *keys = [order::OrderKey::loaded(k); 2];
        }
        self.build_csr(ids.len());
    }

    /// The contacts in ESyS's storage order (as its single worker lists them in savers).
    pub fn stored_contacts(&self) -> Vec<&Contact> {
        let mut idx: Vec<usize> = (0..self.contacts.len()).collect();
        idx.sort_by_key(|&k| self.order[k][0]);
        idx.into_iter().map(|k| &self.contacts[k]).collect()
    }
}
