//! The simulation an `LsmMpi` object drives: world state, interaction groups, outputs, and the
//! time step in ESyS's order (Parallel/LatticeMaster.cpp `runOneStep`; dossier §5.1):
//! `t += 1` -> pre-step runnables -> neighbour check and rebuild -> zero forces -> walls ->
//! body forces -> pair groups -> damping (each kind in group-name order) -> integrate -> savers ->
//! checkpoints -> post-step runnables. Runnables belong to the deck, so the front end calls
//! [`Simulation::begin_step`], runs pre-step runnables, calls [`Simulation::advance`], then
//! post-step runnables.

use crate::error::{Error, Result};
use crate::input::geo::Geometry;
use crate::integrate::{integrate, Spin};
use crate::interactions::body::Gravity;
use crate::interactions::damping::Damping;
use crate::interactions::lost::{self, LostPair, Place};
use crate::interactions::order::{CellOrder, EsysCells};
use crate::interactions::wall::WallGroup;
use crate::interactions::GroupSpec;
use crate::interactions::{PairGroup, Rebuild, TagFilter};
use crate::math::{Vec3, ESYS_PI};
use crate::model::domain::Domain;
use crate::model::particles::{tag_matches, ParticleData, Particles};
use crate::model::walls::Wall;
use crate::neighbour::Grid;
use crate::output::checkpoint::{Checkpointer, RestartCheckpointer, RestartView};
use crate::output::energy::{det_sum, work_on, Booked, Evaluated, Ledger};
use crate::output::flux::FluxPlanes;
use crate::output::fmt::fmt_e;
use crate::output::savers::{Saver, View};
use rayon::prelude::*;
use std::collections::HashMap;
use std::path::PathBuf;

/// `createInteractionGroupTagged` arguments: (tag1, mask1, and for pair groups (tag2, mask2)).
pub type GroupFilter = (i64, i64, Option<(i64, i64)>);

/// How many particle removals are warned one by one (the rest are summed at the end of run()).
const REMOVALS_WARNED: u64 = 10;

pub struct Simulation {
    /// `RotSphere` (true) or `NRotSphere` (false), from `initNeighbourSearch`.
    pub particle_type: Option<String>,
    pub grid_spacing: f64,
    pub skin: f64,
    pub dt: f64,
    pub num_steps: i64,
    pub t: i64,
    pub domain: Option<Domain>,
    pub p: Particles,
    pub walls: Vec<Wall>,
    pub pairs: Vec<PairGroup>,
    pub wall_groups: Vec<WallGroup>,
    /// Triangle meshes (`readMesh`, `createTriMesh`) and the laws acting through them.
    pub meshes: Vec<crate::model::mesh::Mesh>,
    pub mesh_groups: Vec<crate::interactions::mesh::MeshGroup>,
    /// Rigid sphere bodies (`createSphereBody`) and their laws.
    pub bodies: Vec<crate::model::bodies::SphereBody>,
    /// ESyS's 2D mode (`force2dComputations`): forces in x-y and moments about z only, discs'
    /// masses, stiffnesses per length (reference_data/esys/findings/mesh_2d.md §4).
    pub two_d: bool,
    /// 2D line meshes (`readMesh2D`) and their laws.
    pub line_meshes: Vec<crate::interactions::line_mesh::LineMesh>,
    pub line_groups: Vec<crate::interactions::line_mesh::LineMeshGroup>,
    pub body_groups: Vec<crate::interactions::sphere_body::SphereBodyGroup>,
    /// `addVectorTriangleSaveField` savers.
    pub tri_savers: Vec<crate::output::mesh::TriangleSaver>,
    /// `createConnections`: (id1, id2, tag) with id1 < id2, for the bonded groups made after
    /// (ESyS bonds exactly the connections made before the group, measured: helpers.md §4).
    pub connections: std::collections::BTreeSet<(i64, i64, i64)>,
    /// Interaction histories of a loaded checkpoint, given to the frictional groups at the
    /// start ([`Self::load_restart`]).
    restored: Option<Vec<crate::input::restart::SavedGroup>>,
    /// Names of the sphere bodies and meshes a checkpoint created: the deck may create its own
    /// of the same name afterwards, which replaces the loaded one.
    loaded: Vec<String>,
    /// The spheres' box when the run started ([`Self::initial_bounds`]).
    init_bounds: Option<(Vec3, Vec3)>,
    pub gravity: Vec<Gravity>,
    pub damping: Vec<Damping>,
    /// `createExclusion` calls: no effect between contact groups (as in ESyS); kept for the bonded
    /// groups to come, which ESyS does exclude.
    pub exclusions: Vec<(String, String)>,
    /// `BeginConnect` bonds of the .geo (id1, id2, tag), for the bonded groups to come.
    pub bonds: Vec<(i64, i64, i64)>,
    pub savers: Vec<Saver>,
    pub checkpoints: Vec<Checkpointer>,
    pub restarts: Vec<RestartCheckpointer>,
    pub workers: i64,
    pub mpi_dims: [i64; 3],
    /// Folder outputs are written to (the deck's working directory).
    pub out_dir: PathBuf,
    /// Every file the current `run()` created, removed again if it fails.
    pub created: Vec<PathBuf>,
    /// Files of `run()` calls that completed: never removed, whatever happens later.
    pub kept: Vec<PathBuf>,
    pub warnings: Vec<String>,
    /// `esys-rs check`: bind and validate everything, but create, truncate or delete no file.
    pub dry_run: bool,
    started: bool,
    /// Between `begin_step` and the end of `advance`'s integration.
    in_step: bool,
    grid: Option<Grid>,
    ids_at_rebuild: Vec<i64>,
    pub rebuilds: u64,
    /// Ids of all particles, to reject duplicates in O(1).
    /// (Before the first step, also each id's index: particles are only appended until then, so
    /// a deck setting velocities one by one does not scan the list each time.)
    ids: HashMap<i64, usize>,
    rebuild_pending: bool,
    /// Per particle: wrapped across a periodic boundary since the last rebuild.
    wrapped: Vec<bool>,
    /// ESyS's per-cell particle order, for its summation order.
    cell_order: CellOrder,
    pub deleted: u64,
    /// Neighbour rebuilds that removed particles; only the first [`REMOVALS_WARNED`] are warned
    /// one by one (a slope deck removes at hundreds of rebuilds), the rest at the run's end.
    removal_steps: u64,
    /// Particles that left the domain (ESyS's table widened to whole cells), in a deck without
    /// local damping. ESyS drops them from every listing and saver, but goes on moving them under
    /// gravity, damping and their interactions ([`Simulation::lost_pairs`]) while they are within
    /// one cell beyond the face, lists them again when they come back, and their displacement
    /// still triggers neighbour rebuilds ([`Simulation::keeps_lost`]; findings/lost_contacts/).
    lost: Particles,
    /// The interactions of the particles that left the domain, rebuilt at every neighbour
    /// rebuild ([`Simulation::refresh_lost_pairs`]; cost: each such particle against every
    /// particle, fine for the few a deck has at a time, a grid query if many sit in the layer).
    lost_pairs: Vec<LostPair>,
    /// Forces and moments the lost pairs put on lost particles this step (index into `lost`).
    lost_kicks: Vec<(usize, Vec3, Vec3)>,
    /// The energy budget, when the deck asked for it (`EnergyBudgetSaverPrms`).
    pub ledger: Option<Ledger>,
    /// Measurement planes (`FluxPlaneSaverPrms`).
    pub flux: Vec<FluxPlanes>,
    /// The forces of the next step were already evaluated (at the end of a run, to close the
    /// energy budget of the last state).
    forces_ready: bool,
    /// Force and moment before global damping, when the budget needs the damping's work.
    pre_damping: Vec<(Vec3, Vec3)>,
    /// Positions before integration, for the measurement planes' crossing test.
    prev_pos: Vec<Vec3>,
    /// The energy budget's view of the last force evaluation: (state, Ep/Ek, wall springs).
    evaluated: Option<(i64, [f64; 3], f64)>,
}

impl Simulation {
    pub fn new(workers: i64, mpi_dims: [i64; 3]) -> Simulation {
        Simulation {
            particle_type: None,
            grid_spacing: 0.0,
            skin: 0.0,
            dt: 0.0,
            num_steps: 0,
            t: 0,
            domain: None,
            p: Particles::default(),
            walls: Vec::new(),
            pairs: Vec::new(),
            wall_groups: Vec::new(),
            meshes: Vec::new(),
            mesh_groups: Vec::new(),
            bodies: Vec::new(),
            two_d: false,
            line_meshes: Vec::new(),
            line_groups: Vec::new(),
            body_groups: Vec::new(),
            tri_savers: Vec::new(),
            connections: Default::default(),
            init_bounds: None,
            restored: None,
            loaded: Vec::new(),
            gravity: Vec::new(),
            damping: Vec::new(),
            exclusions: Vec::new(),
            bonds: Vec::new(),
            savers: Vec::new(),
            checkpoints: Vec::new(),
            restarts: Vec::new(),
            workers,
            mpi_dims,
            out_dir: PathBuf::from("."),
            created: Vec::new(),
            kept: Vec::new(),
            warnings: Vec::new(),
            dry_run: false,
            started: false,
            in_step: false,
            grid: None,
            ids_at_rebuild: Vec::new(),
            rebuilds: 0,
            ids: HashMap::new(),
            rebuild_pending: false,
            wrapped: Vec::new(),
            cell_order: CellOrder::default(),
            deleted: 0,
            removal_steps: 0,
            lost: Particles::default(),
            lost_pairs: Vec::new(),
            lost_kicks: Vec::new(),
            ledger: None,
            flux: Vec::new(),
            forces_ready: false,
            pre_damping: Vec::new(),
            prev_pos: Vec::new(),
            evaluated: None,
        }
    }

    /// How this simulation's particle type turns.
    fn spin(&self) -> Spin {
        match self.particle_type.as_deref() {
            Some("NRotSphere") => Spin::None,
            // measured: ESyS integrates both alike (the vi_friction deck with either type gives
            // the same files, byte for byte)
            Some("RotSphereVi" | "RotThermalSphere") => Spin::Trapezoid,
            _ => Spin::Euler,
        }
    }

    pub fn rotational(&self) -> bool {
        self.particle_type.as_deref() != Some("NRotSphere")
    }

    /// `I = f m r^2`: 0.4 for spheres, 0.5 for ESyS's RotSphereVi and RotThermalSphere
    /// (measured: reference_data/esys/findings/thermal.md §1).
    pub fn inertia_factor(&self) -> f64 {
        match self.particle_type.as_deref() {
            Some("RotSphereVi" | "RotThermalSphere") => 0.5,
            _ => 0.4,
        }
    }

    pub fn warn(&mut self, msg: String) {
        eprintln!("esys-rs: warning: {msg}");
        self.warnings.push(msg);
    }

    fn index_of(&self, id: i64) -> Option<usize> {
        if self.started {
            self.p.id.binary_search(&id).ok()
        } else {
            self.ids.get(&id).copied()
        }
    }

    pub fn add_particle(&mut self, d: &ParticleData) -> std::result::Result<(), String> {
        if let Some(dom) = &self.domain {
            if !dom.contains(&d.pos) {
                return Err(format!(
                    "particle {} at ({}, {}, {}) lies outside the spatial domain ({}, {}, {})-({}, {}, {})",
                    d.id, d.pos.x, d.pos.y, d.pos.z, dom.min.x, dom.min.y, dom.min.z, dom.max.x, dom.max.y, dom.max.z
                ));
            }
        }
        self.insert_particle(d)
    }

    /// Add a particle wherever it is (a checkpoint's particle may be in ESyS's margin around the
    /// domain), after the checks every particle needs.
    fn insert_particle(&mut self, d: &ParticleData) -> std::result::Result<(), String> {
        if !d.pos.iter().all(|x| x.is_finite()) {
            return Err(format!(
                "particle {} has a non-finite position ({}, {}, {})",
                d.id, d.pos.x, d.pos.y, d.pos.z
            ));
        }
        if !(d.radius.is_finite() && d.radius > 0.0) {
            return Err(format!(
                "particle {} has radius {}; radii must be > 0",
                d.id, d.radius
            ));
        }
        if self.ids.contains_key(&d.id) {
            return Err(format!("a particle with id {} exists already", d.id));
        }
        self.ids.insert(d.id, self.p.len());
        self.p.push(d);
        let f = self.inertia_factor();
        if f != 0.4 && !self.two_d {
            let k = self.p.len() - 1;
            self.p.inertia[k] = f * d.mass * d.radius * d.radius;
        }
        self.started_guard();
        Ok(())
    }

    fn started_guard(&mut self) {
        if self.started {
            self.sort_and_rebuild();
        }
    }

    /// `readGeometry`: particles and bonds from a .geo, unit-density masses; the file's box and
    /// periodicity become the domain unless `setSpatialDomain` came first.
    pub fn read_geometry(&mut self, g: &Geometry) -> std::result::Result<(), String> {
        if g.is_2d && !self.two_d {
            self.warn("a 2D geometry (Dimension 2D) read without force2dComputations(True): ESyS computes it in 3D".into());
        }
        if self.domain.is_none() {
            self.domain = Some(Domain {
                min: g.bbox_min,
                max: g.bbox_max,
                periodic: g.periodic,
            });
        }
        for gp in &g.particles {
            let mut d = ParticleData::new(gp.id, gp.pos, gp.radius, g.unit_mass(gp.radius));
            d.tag = gp.tag;
            self.add_particle(&d)?;
        }
        self.bonds
            .extend(g.bonds.iter().map(|b| (b.id1, b.id2, b.tag)));
        Ok(())
    }

    /// `setParticleDensity(tag, mask, rho)`: `m = 4/3 rho pi r^3` with ESyS's pi = 3.141592654,
    /// `I = 0.4 m r^2` (Model/RotParticle.cpp `setDensity`; 0.5 m r^2 for the thermal spheres;
    /// a RotSphereVi's or RotThermalSphere's inertia unchanged).
    pub fn set_density(&mut self, tag: i64, mask: i64, rho: f64) {
        let f = self.inertia_factor();
        for i in 0..self.p.len() {
            if tag_matches(self.p.tag[i], tag, mask) {
                let r = self.p.radius[i];
                if self.two_d {
                    // discs: m = rho pi r^2, left to right (measured), I = m r^2 / 2
                    self.p.mass[i] = rho * ESYS_PI * r * r;
                    self.p.inertia[i] = 0.5 * self.p.mass[i] * r * r;
                } else {
                    self.p.mass[i] = 4.0 / 3.0 * rho * ESYS_PI * r * r * r;
                    // a RotSphereVi or RotThermalSphere keeps the inertia of the mass it was
                    // made with (measured: vi_friction, thermal_friction; findings/thermal.md §6)
                    if self.spin() != Spin::Trapezoid {
                        self.p.inertia[i] = f * self.p.mass[i] * r * r;
                    }
                }
            }
        }
    }

    pub fn for_tag(&mut self, tag: i64, f: impl Fn(&mut Particles, usize)) {
        for i in 0..self.p.len() {
            if self.p.tag[i] == tag {
                f(&mut self.p, i);
            }
        }
    }

    pub fn with_particle(
        &mut self,
        id: i64,
        f: impl FnOnce(&mut Particles, usize),
    ) -> std::result::Result<(), String> {
        let i = self
            .index_of(id)
            .ok_or_else(|| format!("no particle with id {id}"))?;
        f(&mut self.p, i);
        Ok(())
    }

    /// `applyForceToWall(interactionName, force)`: servo the wall of that wall interaction group
    /// ([`WallGroup::servo`]).
    pub fn apply_force_to_wall(
        &mut self,
        group: &str,
        force: Vec3,
    ) -> std::result::Result<(), String> {
        let g = self
            .wall_groups
            .iter()
            .find(|g| g.name == group)
            .ok_or_else(|| format!("no wall interaction group named '{group}'"))?;
        g.servo(&self.p, &mut self.walls, force);
        Ok(())
    }

    /// Of the particles `among`, the one whose centre is nearest `pt` (the first of equals).
    pub fn nearest(&self, among: impl Iterator<Item = usize>, pt: Vec3) -> Option<usize> {
        among.min_by(|&i, &j| {
            (self.p.pos[i] - pt)
                .norm()
                .total_cmp(&(self.p.pos[j] - pt).norm())
        })
    }

    /// `tagParticleNearestTo(tag, mask, pt)`: ESyS looks only in the neighbour-grid cell that
    /// holds `pt` (cells as of the last rebuild), so nothing is tagged when that cell is empty,
    /// even beside a particle (measured, reference_data/esys/findings/particle_api.md §2). The nearest centre
    /// there gets `(old & !mask) | (tag & mask)`.
    pub fn tag_nearest_in_cell(&mut self, tag: i64, mask: i64, pt: Vec3) {
        let Some(dom) = &self.domain else { return };
        let cells = EsysCells::new(dom, self.grid_spacing);
        let home = cells.cell_of(&pt);
        let cell_of = |i: usize| {
            self.cell_order
                .cell(self.p.id[i])
                .unwrap_or_else(|| cells.cell_of(&self.p.pos[i]))
        };
        let best = self.nearest((0..self.p.len()).filter(|&i| cell_of(i) == home), pt);
        if let Some(i) = best {
            self.p.tag[i] = (self.p.tag[i] & !mask) | (tag & mask);
        }
    }

    /// The box of the spheres now, radius included (`getCurMinMaxPt`).
    pub fn bounds(&self) -> (Vec3, Vec3) {
        let inf = Vec3::repeat(f64::INFINITY);
        (0..self.p.len()).fold((inf, -inf), |(lo, hi), i| {
            let r = Vec3::repeat(self.p.radius[i]);
            (lo.inf(&(self.p.pos[i] - r)), hi.sup(&(self.p.pos[i] + r)))
        })
    }

    /// The box of the spheres as the run began (`getInitMinMaxPt`): ESyS takes the positions
    /// the particles were created at (a `setPosn` before `createParticle` counts, though
    /// `getInitialPosn` does not show it) and keeps that box as they move (measured).
    pub fn initial_bounds(&self) -> (Vec3, Vec3) {
        self.init_bounds.unwrap_or_else(|| self.bounds())
    }

    pub fn mesh_index(&self, name: &str) -> Option<usize> {
        self.meshes.iter().position(|m| m.name == name)
    }

    /// Particle indices in ESyS's storage order once the run has started (before that, by id):
    /// the order `getParticleList` and `visitParticlesWithId` give.
    pub fn storage_order(&self) -> Vec<usize> {
        let (Some(dom), true) = (&self.domain, self.started) else {
            return (0..self.p.len()).collect();
        };
        let cells = EsysCells::new(dom, self.grid_spacing);
        let mut seen = vec![false; self.p.len()];
        let mut out: Vec<usize> = self
            .cell_order
            .storage_order(&cells, self.mpi_dims)
            .into_iter()
            .filter_map(|id| self.index_of(id))
            .filter(|&i| !std::mem::replace(&mut seen[i], true))
            .collect();
        // (a particle added since the last rebuild has no cell yet: it comes last, by id)
        out.extend((0..self.p.len()).filter(|&i| !seen[i]));
        out
    }

    pub fn wall_index(&self, name: &str) -> Option<usize> {
        self.walls.iter().position(|w| w.name == name)
    }

    pub fn add_group(
        &mut self,
        spec: GroupSpec,
        filter: Option<GroupFilter>,
    ) -> std::result::Result<(), String> {
        let name = match &spec {
            GroupSpec::Pair(g) => g.name.clone(),
            GroupSpec::Wall { name, .. } => name.clone(),
            GroupSpec::Gravity(g) => g.name.clone(),
            GroupSpec::Damping(d) => d.name.clone(),
            GroupSpec::Mesh { name, .. } => name.clone(),
            GroupSpec::SphereBody { name, .. } => name.clone(),
        };
        if self.group_names().iter().any(|n| *n == name) {
            return Err(format!(
                "an interaction group named '{name}' exists already; group names must be unique"
            ));
        }
        match spec {
            GroupSpec::Pair(mut g) => {
                if g.law.rotational() && !self.rotational() {
                    return Err(format!("{} needs rotational particles; initNeighbourSearch was called with particleType \"NRotSphere\"", g.prms));
                }
                match filter {
                    // measured: ESyS 2.3.5 builds a tagged RotElastic group over all pairs
                    Some(_) if g.prms == "RotElasticPrms" => self.warn(format!(
                        "createInteractionGroupTagged: ESyS-Particle 2.3.5 ignores the tags of a RotElasticPrms group (measured: '{}' acts on every pair); esys-rs does the same",
                        g.name
                    )),
                    Some((t1, m1, Some((t2, m2)))) => {
                        g.filter = Some(TagFilter::new(t1, m1, t2, m2))
                    }
                    Some((_, _, None)) => {
                        return Err(format!(
                            "{} needs two tag/mask pairs in createInteractionGroupTagged",
                            g.prms
                        ))
                    }
                    None => {}
                }
                self.pairs.push(g);
                self.pairs.sort_by(|a, b| a.name.cmp(&b.name));
            }
            GroupSpec::Wall {
                name,
                prms,
                wall,
                normal_k,
                law,
            } => {
                let wi = self.wall_index(&wall).ok_or_else(|| {
                    let names: Vec<&str> = self.walls.iter().map(|w| w.name.as_str()).collect();
                    format!(
                        "{prms} '{name}' refers to wall '{wall}', which does not exist (walls: {})",
                        if names.is_empty() {
                            "none created yet".to_string()
                        } else {
                            names.join(", ")
                        }
                    )
                })?;
                let mut g = WallGroup::new(name, prms, wi, normal_k, law);
                if let Some((t, m, None)) = filter {
                    g.filter = Some((t, m));
                } else if filter.is_some() {
                    return Err(format!(
                        "{prms} takes one tag and mask in createInteractionGroupTagged"
                    ));
                }
                self.wall_groups.push(g);
                self.wall_groups.sort_by(|a, b| a.name.cmp(&b.name));
            }
            GroupSpec::Gravity(g) => {
                self.gravity.push(g);
                self.gravity.sort_by(|a, b| a.name.cmp(&b.name));
            }
            GroupSpec::SphereBody {
                name,
                body,
                normal_k,
            } => {
                if filter.is_some() {
                    return Err("a sphere-body interaction cannot be tagged".into());
                }
                let bi = self.bodies.iter().position(|b| b.name == body).ok_or_else(|| {
                    format!("NRotElasticSphereBodyPrms '{name}' refers to sphere body '{body}', which does not exist (make it with createSphereBody first)")
                })?;
                self.body_groups
                    .push(crate::interactions::sphere_body::SphereBodyGroup {
                        name,
                        body: bi,
                        normal_k,
                    });
            }
            GroupSpec::Mesh {
                name,
                mesh,
                normal_k,
            } if self.line_meshes.iter().any(|m| m.name == mesh) => {
                let mi = self
                    .line_meshes
                    .iter()
                    .position(|m| m.name == mesh)
                    .unwrap_or(0);
                self.line_groups
                    .push(crate::interactions::line_mesh::LineMeshGroup {
                        name,
                        mesh: mi,
                        normal_k,
                    });
            }
            GroupSpec::Mesh {
                name,
                mesh,
                normal_k,
            } => {
                if filter.is_some() {
                    return Err("a mesh interaction cannot be tagged".into());
                }
                let mi = self.mesh_index(&mesh).ok_or_else(|| {
                    format!("NRotElasticTriMeshPrms '{name}' refers to mesh '{mesh}', which does not exist (read it with readMesh or make it with createTriMesh first)")
                })?;
                self.mesh_groups
                    .push(crate::interactions::mesh::MeshGroup::new(
                        name, mi, normal_k,
                    ));
                self.started_guard();
            }
            GroupSpec::Damping(d) => {
                self.damping.push(d);
                // ESyS visits damping groups by kind, then by name (measured: the result does
                // not depend on creation order, and is not name order across kinds)
                self.damping
                    .sort_by(|a, b| (a.kind.rank(), &a.name).cmp(&(b.kind.rank(), &b.name)));
            }
        }
        if self.started {
            self.sort_and_rebuild();
        }
        Ok(())
    }

    pub fn group_names(&self) -> Vec<&str> {
        let mut v: Vec<&str> = self.pairs.iter().map(|g| g.name.as_str()).collect();
        v.extend(self.wall_groups.iter().map(|g| g.name.as_str()));
        v.extend(self.mesh_groups.iter().map(|g| g.name.as_str()));
        v.extend(self.body_groups.iter().map(|g| g.name.as_str()));
        v.extend(self.line_groups.iter().map(|g| g.name.as_str()));
        v.extend(self.gravity.iter().map(|g| g.name.as_str()));
        v.extend(self.damping.iter().map(|g| g.name.as_str()));
        v
    }

    pub fn remove_group(&mut self, name: &str) -> bool {
        let n = self.group_names().len();
        if let Some(l) = self.ledger.as_mut() {
            // a removed wall takes its springs' energy with it: work done on the system by
            // whoever removes it (the gate of a column collapse)
            for g in self.wall_groups.iter().filter(|g| g.name == name) {
                l.wall_removed(g.energy);
            }
        }
        self.pairs.retain(|g| g.name != name);
        self.wall_groups.retain(|g| g.name != name);
        self.mesh_groups.retain(|g| g.name != name);
        self.body_groups.retain(|g| g.name != name);
        self.line_groups.retain(|g| g.name != name);
        self.gravity.retain(|g| g.name != name);
        self.damping.retain(|g| g.name != name);
        n != self.group_names().len()
    }

    /// Checks before the first step; then the t = 0 outputs (ESyS saves fields at t = 0 before any
    /// force is computed, and forces a neighbour search).
    pub fn start(&mut self) -> Result<()> {
        if self.started {
            return Ok(());
        }
        if self.particle_type.is_none() {
            return Err(Error::msg("initNeighbourSearch(particleType, gridSpacing, verletDist) must be called before the simulation runs"));
        }
        if self.domain.is_none() {
            return Err(Error::msg(
                "no spatial domain: call setSpatialDomain(...) or readGeometry(...) before running",
            ));
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(Error::msg(
                "the time step size is not set: call setTimeStepSize(dt) with dt > 0",
            ));
        }
        if !(self.grid_spacing.is_finite() && self.grid_spacing > 0.0) {
            return Err(Error::msg(format!(
                "initNeighbourSearch: gridSpacing must be a finite number > 0, got {}",
                self.grid_spacing
            )));
        }
        if !(self.skin.is_finite() && self.skin >= 0.0) {
            return Err(Error::msg(format!(
                "initNeighbourSearch: verletDist must be a finite number >= 0, got {}",
                self.skin
            )));
        }
        self.domain_check()?;
        self.particle_check()?;
        self.restart_check()?;
        self.stability_check();
        self.esys_compat_warnings();
        self.started = true;
        self.init_bounds = Some(self.bounds());
        if self.two_d {
            // discs: I = m r^2 / 2 (the mass is the .geo's pi r^2 or setParticleDensity's)
            for i in 0..self.p.len() {
                let (m, r) = (self.p.mass[i], self.p.radius[i]);
                self.p.inertia[i] = 0.5 * m * r * r;
            }
            for g in self.pairs.iter_mut() {
                g.law.to_2d();
            }
            for g in self.wall_groups.iter_mut() {
                g.two_d = true;
            }
        }
        // ESyS order at t = 0: field savers (no interactions exist yet), neighbour search,
        // checkpoints. (Some decks with `createExclusion` make ESyS list candidate pairs in its
        // t = 0 interaction files; the rule is not determined yet, see the README.)
        self.sort_by_id();
        self.write_savers()?;
        self.sort_and_rebuild();
        if let Some(saved) = self.restored.take() {
            self.restore_interactions(&saved);
        }
        self.write_checkpoints()
    }

    /// `loadCheckPoint`: the particles, the time step and the walls' positions of a restart
    /// checkpoint (reference_data/esys/findings/restart.md). As in ESyS, dt and numTimeSteps stay
    /// the deck's, walls are matched by name (others are left alone), sphere bodies and meshes
    /// are replaced or created by name, and the frictional histories go to the deck's groups of
    /// the same kinds, which must exist already, in the same order. The particles are stored in
    /// id order: that is what continues ESyS's uninterrupted run bit for bit (ESyS itself does
    /// so only from a file in id order).
    pub fn load_restart(
        &mut self,
        r: crate::input::restart::Restart,
    ) -> std::result::Result<(), String> {
        if self.started {
            return Err("the simulation has run already: load the checkpoint before run()".into());
        }
        let dom = self.domain.clone().ok_or(
            "call setSpatialDomain(...) before loadCheckPoint (the checkpoint's grid must match)",
        )?;
        if dom.periodic.iter().any(|&p| p) || r.periodic.iter().any(|&p| p) {
            return Err(
                "loading a checkpoint of a periodic domain is not implemented in esys-rs yet"
                    .into(),
            );
        }
        let saved: Vec<&str> = self
            .pairs
            .iter()
            .filter_map(|g| crate::output::checkpoint::saved_block(&g.law))
            .collect();
        let file: Vec<&str> = r.groups.iter().map(|g| g.kind.as_str()).collect();
        if saved != file {
            return Err(format!("the checkpoint's interaction groups with saved state are [{}], the deck's [{}] (ESyS: \"number of dynamic interaction groups differ between snapshot and script!\"); create the same frictional groups, in the same order, before loadCheckPoint", file.join(", "), saved.join(", ")));
        }
        if !self.p.is_empty() {
            return Err(format!(
                "the deck has {} particles already; a checkpoint brings its own",
                self.p.len()
            ));
        }
        self.load_bodies_and_meshes(&r)?;
        let mut parts = r.particles;
        parts.sort_by_key(|x| x.data.id);
        for x in &parts {
            self.insert_particle(&x.data)?;
            let i = self.p.len() - 1;
            self.p.rebuild_pos[i] = x.old_pos;
            self.p.dynamic[i] = x.dynamic;
            self.p.rotational[i] = x.rotational && x.dynamic;
            if let Some(inertia) = x.inertia {
                self.p.inertia[i] = inertia;
            }
        }
        for w in &r.walls {
            if let Some(k) = self.wall_index(&w.name) {
                let wall = &mut self.walls[k];
                wall.pos = w.pos;
                wall.init_pos = w.init_pos;
                wall.normal = w.normal;
            }
        }
        self.t = r.t;
        self.restored = Some(r.groups);
        Ok(())
    }

    /// Whether `name` is a body or mesh a checkpoint created (forgotten once asked).
    pub fn take_loaded(&mut self, name: &str) -> bool {
        let before = self.loaded.len();
        self.loaded.retain(|n| n != name);
        self.loaded.len() != before
    }

    /// A checkpoint's sphere bodies and meshes replace the deck's of the same name, or are
    /// created (measured: a loaded run without `createSphereBody` or `readMesh` has them; one
    /// created after the load is the deck's own, at its deck position).
    fn load_bodies_and_meshes(
        &mut self,
        r: &crate::input::restart::Restart,
    ) -> std::result::Result<(), String> {
        for b in &r.bodies {
            let body = crate::model::bodies::SphereBody {
                name: b.name.clone(),
                pos: b.pos,
                init_pos: b.init_pos,
                radius: b.radius,
                force: Vec3::zeros(),
            };
            replace_or_add(&mut self.bodies, body, |x| x.name == b.name);
            self.loaded.push(b.name.clone());
        }
        for (name, (nodes, tris)) in &r.meshes {
            let mesh = crate::model::mesh::Mesh::new(name.clone(), nodes, tris)
                .map_err(|e| format!("the checkpoint's mesh '{name}': {e}"))?;
            replace_or_add(&mut self.meshes, mesh, |m| m.name == *name);
            self.loaded.push(name.clone());
        }
        for (name, m) in &r.line_meshes {
            let mesh = crate::interactions::line_mesh::LineMesh::new(
                name.clone(),
                m.tag,
                m.nodes.clone(),
                m.edges.clone(),
            );
            replace_or_add(&mut self.line_meshes, mesh, |l| l.name == *name);
            self.loaded.push(name.clone());
        }
        Ok(())
    }

    /// At the start of a loaded run: the checkpoint's interactions take their history, and the
    /// neighbour update the checkpoint write forced is still due (ESyS re-bins at the write and
    /// updates the interactions at the next step, as an uninterrupted run does).
    fn restore_interactions(&mut self, saved: &[crate::input::restart::SavedGroup]) {
        let mut k = 0;
        for g in self.pairs.iter_mut() {
            if crate::output::checkpoint::saved_block(&g.law).is_some() {
                g.restore(&saved[k].lines, &self.p.id);
                k += 1;
            }
        }
        self.rebuild_pending = true;
    }

    /// A restart checkpointer needs every state the deck has in a format known to be ESyS's:
    /// otherwise the checkpoint would load into a different simulation.
    fn restart_check(&self) -> Result<()> {
        if self.restarts.is_empty() {
            return Ok(());
        }
        let nyi = |what: &str| {
            Error::msg(format!("esys-rs cannot write a restart checkpoint (RestartCheckPointPrms) of a deck with {what} yet: that part of the format is not measured in ESyS-Particle 2.3.5"))
        };
        if let Some(t @ ("RotSphereVi" | "RotThermalSphere")) = self.particle_type.as_deref() {
            return Err(nyi(&format!("{t} particles")));
        }
        for g in &self.pairs {
            if let Some(why) = crate::output::checkpoint::unsaved_state(&g.law) {
                return Err(nyi(&format!("the interaction group '{}', {why}", g.name)));
            }
        }
        Ok(())
    }

    /// A finite box; a periodic axis needs a length > 0 (positions are wrapped modulo it).
    fn domain_check(&self) -> Result<()> {
        let d = self.domain.as_ref().expect("checked in start");
        for k in 0..3 {
            let (lo, hi) = (d.min[k], d.max[k]);
            let axis = ["x", "y", "z"][k];
            if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
                return Err(Error::msg(format!(
                    "the spatial domain on {axis} is {lo} .. {hi}: it must be finite with min <= max"
                )));
            }
            if d.periodic[k] && hi <= lo {
                return Err(Error::msg(format!(
                    "the spatial domain is periodic on {axis} but has length {}: a periodic axis needs a length > 0",
                    hi - lo
                )));
            }
        }
        Ok(())
    }

    /// Masses, radii and inertias must be finite and > 0 (a `setDensity(..., inf)` or a `.geo`
    /// radius of 1e308 would otherwise run on, writing inf and NaN into every output).
    fn particle_check(&self) -> Result<()> {
        let p = &self.p;
        for i in 0..p.len() {
            // mass and inertia matter only for particles that are integrated
            let n = if p.dynamic[i] { 3 } else { 1 };
            let checks = [
                (p.radius[i], "radius"),
                (p.mass[i], "mass"),
                (p.inertia[i], "moment of inertia"),
            ];
            for (v, what) in checks.into_iter().take(n) {
                if !(v.is_finite() && v > 0.0) {
                    return Err(Error::msg(format!(
                        "particle {} has {what} {v}: it must be a finite number > 0 (check the .geo radii and setDensity)",
                        p.id[i]
                    )));
                }
            }
        }
        Ok(())
    }

    /// Warn where real ESyS-Particle 2.3.5 would run this deck differently (dossier §8): esys-rs
    /// does the physically intended thing, ESyS silently does not.
    fn esys_compat_warnings(&mut self) {
        let dom = self.domain.clone().expect("checked in start");
        if dom.periodic[1] || dom.periodic[2] {
            self.warn("periodic y or z: real ESyS implements only periodic x and would run this deck non-periodic on those axes".into());
        }
        if dom.periodic[0] && self.mpi_dims[0] < 2 {
            self.warn(format!(
                "periodic x with {} worker(s) along x: real ESyS needs at least 2 (mpiDimList=[2,...]); with fewer it silently drops particles crossing x and computes no contacts across it",
                self.mpi_dims[0]
            ));
        }
        // a pair within 2 r_max + verletDist can then sit two cells apart, outside ESyS's search
        // stencil (dossier §5.3); whether a deck meets such a pair is its own matter: the
        // tutorial's bingle decks, warned here, collide in ESyS as in esys-rs
        // (findings/tutorial_rerun.md), hence "can"
        let rmax = self.p.radius.iter().cloned().fold(0.0, f64::max);
        if self.grid_spacing < 2.0 * rmax + self.skin {
            self.warn(format!(
                "gridSpacing {} is below 2*r_max + verletDist = {}: real ESyS can miss a contact between particles in cells that are not neighbours, which esys-rs, enlarging its cells, does not",
                self.grid_spacing,
                2.0 * rmax + self.skin
            ));
        }
    }

    /// Warn when dt is above the explicit stability limit `2 sqrt(m_min / k_max)` of a linear
    /// spring-mass pair (the critical step of central differences; ESyS does not check).
    fn stability_check(&mut self) {
        let Some(mmin) = self
            .p
            .mass
            .iter()
            .cloned()
            .filter(|m| *m > 0.0)
            .reduce(f64::min)
        else {
            return;
        };
        let rmax = self.p.radius.iter().cloned().fold(0.0, f64::max);
        let mut kmax: f64 = 0.0;
        for g in &self.pairs {
            let (k, ks) = g.law.stiffness(rmax, rmax);
            kmax = kmax.max(k).max(ks);
        }
        for g in &self.wall_groups {
            kmax = kmax.max(std::f64::consts::PI * rmax * g.normal_k);
        }
        if kmax > 0.0 {
            let limit = 2.0 * (mmin / kmax).sqrt();
            if self.dt > limit {
                self.warn(format!(
                    "time step {} is above the stability limit 2*sqrt(m_min/k_max) = {} (m_min = {}, k_max = {}); the run may blow up",
                    self.dt,
                    fmt_e(limit, 3),
                    fmt_e(mmin, 3),
                    fmt_e(kmax, 3)
                ));
            }
        }
    }

    fn sort_by_id(&mut self) {
        let mut order: Vec<usize> = (0..self.p.len()).collect();
        order.sort_by_key(|&i| self.p.id[i]);
        if order.iter().enumerate().any(|(k, &i)| k != i) {
            self.p.permute(&order);
        }
    }

    fn sort_and_rebuild(&mut self) {
        if self.p.id.windows(2).any(|w| w[0] > w[1]) {
            // indices move: carry contact history by id through the rebuild
            self.sort_by_id();
        }
        self.rebuild_neighbours();
    }

    /// Whether particles that leave the table go on moving (see [`Simulation::lost`]): yes, unless
    /// a local damping group is present (measured: deck_2d's rebuild steps after a disc fell
    /// out; particle_api with LinDampingPrms, every file ESyS's only so; lost_return and
    /// lost_return_undamped, a particle that comes back with or without damping); with local
    /// damping, no (particle_api as it is: an out-of-domain particle stays listed for 500 steps,
    /// no rebuild; findings/laws_stale.md §2).
    fn keeps_lost(&self) -> bool {
        !self.damping.iter().any(|d| {
            matches!(
                d.kind,
                crate::interactions::damping::DampingKind::Local { .. }
            )
        })
    }

    /// ESyS's rebuild rule: some particle moved more than skin/2 since the last rebuild; the
    /// particles that left the domain count too (see [`Simulation::lost`]).
    fn needs_rebuild(&self) -> bool {
        let lim = 0.25 * self.skin * self.skin;
        let moved = |p: &Particles| {
            p.pos
                .par_iter()
                .zip(&p.rebuild_pos)
                .with_min_len(4096)
                .any(|(a, b)| (a - b).norm_squared() > lim)
        };
        moved(&self.p) || moved(&self.lost)
    }

    /// Move the lost particles one step under gravity, their interactions and damping (measured:
    /// with damping the deck_2d rebuild steps are ESyS's, without it not; the interactions:
    /// findings/lost_contacts/).
    fn move_lost(&mut self, spin: Spin) {
        if self.lost.is_empty() {
            return;
        }
        self.lost.force.iter_mut().for_each(|f| *f = Vec3::zeros());
        self.lost.moment.iter_mut().for_each(|m| *m = Vec3::zeros());
        for g in self.gravity.iter().filter(|g| g.fluid.is_none()) {
            g.apply(&mut self.lost);
        }
        for (k, f, m) in self.lost_kicks.drain(..) {
            self.lost.force[k] += f;
            self.lost.moment[k] += m;
        }
        for d in &self.damping {
            d.apply(&mut self.lost, self.dt);
        }
        if self.two_d {
            flatten(&mut self.lost);
        }
        integrate(&mut self.lost, self.dt, spin);
    }

    /// Where a particle of a lost pair is now, by id.
    fn place(&self, id: i64) -> Option<Place> {
        let inside = self.p.id.binary_search(&id).ok();
        inside
            .map(Place::Inside)
            .or_else(|| self.lost.id.iter().position(|&x| x == id).map(Place::Lost))
    }

    /// At a rebuild that removes the particles marked `gone`: the touching interactions they
    /// have go on as lost pairs (ESyS's, findings/lost_contacts/).
    fn keep_lost_pairs(&mut self, gone: &[bool]) {
        let p = &self.p;
        for (gi, g) in self.pairs.iter().enumerate() {
            for c in &g.contacts {
                let (i, j) = (c.i as usize, c.j as usize);
                let r0 = p.radius[i] + p.radius[j];
                if (gone[i] || gone[j])
                    && c.twin.is_none()
                    && (p.pos[i] - p.pos[j]).norm_squared() <= r0 * r0
                {
                    self.lost_pairs.push(LostPair {
                        group: gi,
                        ids: [p.id[i], p.id[j]],
                        c: c.clone(),
                    });
                }
            }
        }
    }

    /// The lost pairs on the current state: forces on the particles inside now, on the lost ones
    /// at their move (after gravity, as the contacts of the particles inside).
    fn lost_pair_forces(&mut self, group: usize) {
        if self.lost_pairs.is_empty() {
            return;
        }
        let mut pairs = std::mem::take(&mut self.lost_pairs);
        for lp in pairs.iter_mut().filter(|lp| lp.group == group) {
            let (Some(a), Some(b)) = (self.place(lp.ids[0]), self.place(lp.ids[1])) else {
                continue;
            };
            let law = &self.pairs[group].law;
            if !lost::eval(law, lp, a, b, [&self.p, &self.lost], self.dt) {
                continue;
            }
            let c = &lp.c;
            for (place, fs, m) in [(a, [c.fn1, c.ft], c.m1), (b, [-c.fn1, -c.ft], c.m2)] {
                match place {
                    Place::Inside(i) => {
                        self.p.force[i] += fs[0];
                        self.p.force[i] += fs[1];
                        self.p.moment[i] += m;
                    }
                    Place::Lost(k) => self.lost_kicks.push((k, fs[0] + fs[1], m)),
                }
            }
        }
        self.lost_pairs = pairs;
    }

    /// At a rebuild, the particles that left the domain: deleted once they are beyond the
    /// table's layer of one cell, listed again once they are back in the table (both measured:
    /// findings/lost_contacts/).
    fn return_lost(&mut self, table: &EsysCells, periodic: [bool; 3]) {
        if self.lost.is_empty() {
            return;
        }
        let mut stay = Vec::new();
        let mut back = Vec::new();
        for k in 0..self.lost.len() {
            let x = self.lost.pos[k];
            if table.in_table(&x, periodic) {
                back.push(k);
            } else if table.in_layer(&x, periodic) {
                stay.push(k);
            }
        }
        if stay.len() == self.lost.len() {
            return;
        }
        for &k in &back {
            self.p.push(&self.lost.get(k));
            let i = self.p.len() - 1;
            self.p.dynamic[i] = self.lost.dynamic[k];
            self.p.translational[i] = self.lost.translational[k];
        }
        self.lost.permute(&stay);
        // (no wrap flag to carry: they are cleared after every rebuild)
        self.sort_by_id();
    }

    /// At a rebuild, after the particles that left were unlisted: the interactions of the
    /// particles that left, with every particle within `r1 + r2 + skin` (the candidate rule of
    /// [`Grid::pairs`]) that the group's tags accept. A pair that touched keeps its history (the
    /// survival rule of [`PairGroup::rebuild`]); the others start afresh.
    fn refresh_lost_pairs(&mut self) {
        if self.lost.is_empty() {
            self.lost_pairs.clear();
            return;
        }
        let old = std::mem::take(&mut self.lost_pairs);
        let (p, l) = (&self.p, &self.lost);
        let all = |place: Place| match place {
            Place::Inside(i) => (p.id[i], p.tag[i], p.pos[i], p.radius[i]),
            Place::Lost(k) => (l.id[k], l.tag[k], l.pos[k], l.radius[k]),
        };
        let mut cands: Vec<(Place, Place)> = Vec::new();
        let places: Vec<Place> = (0..p.len()).map(Place::Inside).collect();
        for k in 0..l.len() {
            let (_, _, xk, rk) = all(Place::Lost(k));
            let others = places
                .iter()
                .copied()
                .chain((k + 1..l.len()).map(Place::Lost));
            for o in others {
                let (_, _, xo, ro) = all(o);
                let cut = rk + ro + self.skin;
                if (xk - xo).norm_squared() <= cut * cut {
                    cands.push((Place::Lost(k), o));
                }
            }
        }
        let mut out = Vec::new();
        for (gi, g) in self.pairs.iter().enumerate() {
            for &(a, b) in &cands {
                let (ia, ta, xa, ra) = all(a);
                let (ib, tb, xb, rb) = all(b);
                // p1 is the smaller id, as in the candidate lists
                let ((i1, t1, x1, r1), (i2, t2, x2, r2)) = if ia < ib {
                    ((ia, ta, xa, ra), (ib, tb, xb, rb))
                } else {
                    ((ib, tb, xb, rb), (ia, ta, xa, ra))
                };
                if g.filter.as_ref().is_some_and(|f| !f.accepts(t1, t2)) {
                    continue;
                }
                let r0 = r1 + r2;
                let prev = old
                    .iter()
                    .find(|lp| lp.group == gi && lp.ids == [i1, i2])
                    .filter(|_| (x1 - x2).norm_squared() <= r0 * r0);
                let c = match prev {
                    Some(lp) => lp.c.clone(),
                    // (indices unused: lost pairs find their particles by id)
                    None => g.law.new_contact([0, 0], Vec3::zeros(), [x1, x2], [r1, r2]),
                };
                out.push(LostPair {
                    group: gi,
                    ids: [i1, i2],
                    c,
                });
            }
        }
        self.lost_pairs = out;
    }

    fn rebuild_neighbours(&mut self) {
        let dom = self.domain.clone().expect("checked in start");
        let table = EsysCells::new(&dom, self.grid_spacing);
        self.return_lost(&table, dom.periodic);
        // wrap periodic axes; unlist particles that left ESyS's neighbour table (ESyS drops them
        // from its listings and savers, silently)
        self.wrap_positions();
        let outside: Vec<usize> = (0..self.p.len())
            .filter(|&i| !table.in_table(&self.p.pos[i], dom.periodic))
            .collect();
        if !outside.is_empty() {
            self.removal_steps += 1;
            if self.removal_steps <= REMOVALS_WARNED {
                let ids: Vec<String> = outside
                    .iter()
                    .take(5)
                    .map(|&i| self.p.id[i].to_string())
                    .collect();
                let more = if self.removal_steps == REMOVALS_WARNED {
                    "; later removals are counted and reported once, at the end of run()"
                } else {
                    ""
                };
                self.warn(format!(
                    "at time step {}: {} particle(s) left the spatial domain (widened to whole grid cells, as ESyS's grid is) and were removed, as ESyS does (ids {}{}){more}",
                    self.t,
                    outside.len(),
                    ids.join(", "),
                    if outside.len() > 5 { ", ..." } else { "" }
                ));
            }
            self.deleted += outside.len() as u64;
            let g = self.gravity_vector();
            if let Some(l) = self.ledger.as_mut() {
                let p = &self.p;
                let e: f64 = outside
                    .iter()
                    .filter(|&&i| p.dynamic[i])
                    .map(|&i| {
                        let m = p.mass[i];
                        -m * g.dot(&p.pos[i])
                            + 0.5 * m * p.vel[i].norm_squared()
                            + 0.5 * p.inertia[i] * p.angvel[i].norm_squared()
                    })
                    .sum();
                l.removed(e);
            }
            let keep_lost = self.keeps_lost();
            for &i in &outside {
                self.ids.remove(&self.p.id[i]);
                if keep_lost {
                    self.lost.push(&self.p.get(i));
                    let k = self.lost.len() - 1;
                    self.lost.dynamic[k] = self.p.dynamic[i];
                    self.lost.translational[k] = self.p.translational[i];
                }
            }
            let mut gone = vec![false; self.p.len()];
            for &i in &outside {
                gone[i] = true;
            }
            if keep_lost {
                self.keep_lost_pairs(&gone);
            }
            let keep: Vec<usize> = (0..self.p.len()).filter(|&i| !gone[i]).collect();
            self.p.permute(&keep);
            self.wrapped = keep
                .iter()
                .map(|&i| self.wrapped.get(i).copied().unwrap_or(false))
                .collect();
        }
        self.refresh_lost_pairs();
        self.p.rebuild_pos.clone_from(&self.p.pos);
        self.lost.rebuild_pos.clone_from(&self.lost.pos);
        let rmax = self.p.radius.iter().cloned().fold(0.0, f64::max);
        let grid = Grid::new(
            &dom,
            self.grid_spacing,
            2.0 * rmax + self.skin,
            self.p.len(),
        );
        let cands = grid.pairs(&self.p.pos, &self.p.radius, self.skin);
        let old_ids = if self.ids_at_rebuild.is_empty() {
            None
        } else {
            Some(std::mem::take(&mut self.ids_at_rebuild))
        };
        // `createExclusion(A, B)` with A a dynamic (contact) group has no effect in ESyS 2.3.5:
        // measured, a touching pair is counted in both groups from the first step on. Only
        // bonded groups exclude, and esys-rs has none yet, so no pair is excluded here.
        let cells = EsysCells::new(&dom, self.grid_spacing);
        self.cell_order
            .update(&cells, self.mpi_dims, &self.p.id, &self.p.pos);
        let epoch = self.rebuilds as u32;
        let shifts = |s: [i8; 3]| grid.shift_vec(s);
        let r = Rebuild {
            cands: &cands,
            shifts: &shifts,
            old_ids: old_ids.as_deref(),
            cells: &cells,
            cell_order: &self.cell_order,
            wrapped: &self.wrapped,
            epoch,
        };
        for g in self.pairs.iter_mut() {
            g.rebuild(&r, &self.p);
        }
        for g in self.wall_groups.iter_mut() {
            g.rebuild(&self.p, &self.walls, self.grid_spacing);
        }
        for g in self.mesh_groups.iter_mut() {
            g.rebuild(&self.p, &self.meshes, self.skin);
        }
        self.ids_at_rebuild = self.p.id.clone();
        self.wrapped.clear();
        self.wrapped.resize(self.p.len(), false);
        self.grid = Some(grid);
        self.rebuilds += 1;
    }

    /// Move particles that crossed a periodic boundary to the other side. The `displacement`
    /// field stays the unwrapped total (measured in periodic runs), so the initial position
    /// moves with the particle; ESyS keeps that move apart as the circular shift, which its
    /// checkpoints write beside the unmoved initial position (tutorial_rerun.md).
    fn wrap_positions(&mut self) {
        let dom = self.domain.clone().expect("checked in start");
        self.wrapped.resize(self.p.len(), false);
        let p = &mut self.p;
        for (i, w) in self.wrapped.iter_mut().enumerate() {
            let before = p.pos[i];
            dom.wrap(&mut p.pos[i]);
            if p.pos[i] != before {
                let moved = p.pos[i] - before;
                p.init_pos[i] += moved;
                p.circ_shift[i] += moved;
                *w = true;
            }
        }
    }

    /// Step part 1: `t += 1` (pre-step runnables run after this). A pending Ctrl-C/SIGTERM stops
    /// the run here, between steps, so every output ends at the same complete step.
    pub fn begin_step(&mut self) -> Result<()> {
        self.start()?;
        if let Some(signal) = crate::interrupt::requested() {
            return Err(Error::Interrupted {
                step: Some(self.t as u64),
                signal: signal.into(),
            });
        }
        self.t += 1;
        self.in_step = true;
        Ok(())
    }

    /// Total gravitational acceleration (for the potential energy; buoyancy not counted).
    pub fn gravity_vector(&self) -> Vec3 {
        self.gravity
            .iter()
            .filter(|g| g.fluid.is_none())
            .fold(Vec3::zeros(), |a, g| a + g.g)
    }

    /// Neighbours and forces on the current state; with an energy budget, then closes the budget
    /// of that state (`state` = the number of steps done).
    fn compute_forces(&mut self, state: i64) {
        if self.rebuild_pending || self.needs_rebuild() {
            self.rebuild_pending = false;
            self.rebuild_neighbours();
        }
        if self.spin() != Spin::Trapezoid {
            return self.contact_forces(state);
        }
        // RotSphereVi: the contact laws see the spin half a step ahead, `w + a dt/2` with the
        // last step's angular acceleration (measured: vi_friction, every file equal to ESyS's
        // with it, not with `w`, `w - a dt/2` or the previous step's)
        let full = self.p.angvel.clone();
        let h = 0.5 * self.dt;
        for (w, a) in self.p.angvel.iter_mut().zip(&self.p.prev_angacc) {
            *w += a.unwrap_or_default() * h;
        }
        self.contact_forces(state);
        self.p.angvel = full;
    }

    /// The forces of every interaction on the current state.
    fn contact_forces(&mut self, state: i64) {
        // the lost pairs' kicks of this evaluation only (move_lost takes them)
        self.lost_kicks.clear();
        let track = self.ledger.is_some();
        let p = &mut self.p;
        p.force
            .par_iter_mut()
            .with_min_len(4096)
            .for_each(|f| *f = Vec3::zeros());
        p.moment
            .par_iter_mut()
            .with_min_len(4096)
            .for_each(|f| *f = Vec3::zeros());
        for w in self.walls.iter_mut() {
            w.force = Vec3::zeros();
        }
        for g in self.wall_groups.iter_mut() {
            g.track = track;
            g.apply(p, &mut self.walls);
        }
        for m in self.meshes.iter_mut() {
            m.force.iter_mut().for_each(|f| *f = Vec3::zeros());
        }
        for g in &self.mesh_groups {
            g.apply(p, &mut self.meshes);
        }
        for b in self.bodies.iter_mut() {
            b.force = Vec3::zeros();
        }
        for g in &self.body_groups {
            g.apply(p, &mut self.bodies);
        }
        for m in self.line_meshes.iter_mut() {
            m.force.iter_mut().for_each(|f| *f = Vec3::zeros());
        }
        for g in &self.line_groups {
            g.apply(p, &mut self.line_meshes);
        }
        for g in &self.gravity {
            g.apply(p);
        }
        for k in 0..self.pairs.len() {
            self.pairs[k].apply(&mut self.p, self.dt);
            self.lost_pair_forces(k);
        }
        let p = &mut self.p;
        if self.two_d {
            flatten(p);
        }
        if track && !self.damping.is_empty() {
            self.pre_damping.clear();
            self.pre_damping
                .extend(p.force.iter().zip(&p.moment).map(|(f, m)| (*f, *m)));
        }
        for d in &self.damping {
            d.apply(p, self.dt);
        }
        if self.two_d {
            flatten(p);
        }
        if track {
            let g = self.gravity_vector();
            let wall_el = self.wall_groups.iter().map(|g| g.energy).sum();
            self.evaluated = Some((state, Ledger::mechanical(&self.p, g), wall_el));
        }
    }

    /// One pass over the contacts for the energy budget: this evaluation's spring energies and
    /// dissipation, and the work of its forces on the displacement just integrated (if any).
    fn contact_tally(&self) -> ([f64; 2], Evaluated) {
        let mut w = [0.0; 2];
        let mut ev = Evaluated::default();
        for g in &self.pairs {
            let t = g.tally(&self.p, self.dt);
            w[0] += t[0];
            w[1] += t[1];
            for k in 0..3 {
                ev.el[k] += t[2 + k];
                ev.d[k] += t[5 + k];
            }
        }
        (w, ev)
    }

    /// Close the budget of the state whose forces were evaluated last.
    fn close_budget(&mut self, ev: Evaluated) {
        if let (Some((state, mech, wall_el)), Some(l)) =
            (self.evaluated.take(), self.ledger.as_mut())
        {
            let mut ev = ev;
            ev.el[3] = wall_el;
            l.evaluate(state, mech, ev);
        }
    }

    /// After integration: book the work every force did on the step's displacement and the
    /// integrator's own loss (see [`crate::output::energy`]).
    fn book_energy(&mut self, rot: bool) {
        if self.ledger.is_none() {
            return;
        }
        let (w, ev) = self.contact_tally();
        self.close_budget(ev);
        let Some(ledger) = self.ledger.as_mut() else {
            return;
        };
        let (p, dt) = (&self.p, self.dt);
        let mut b = Booked {
            w_contacts: w[0],
            w_driven: w[1],
            ..Booked::default()
        };
        for g in &self.wall_groups {
            let dw = self.walls[g.wall].vel * dt;
            for (i, f) in &g.last {
                let (a, d) = work_on(p, *i as usize, f, &Vec3::zeros(), dt);
                b.w_contacts += a;
                b.w_driven += d;
                b.w_on_walls -= f.dot(&dw);
            }
        }
        let damped = !self.pre_damping.is_empty() && !self.damping.is_empty();
        let pre = &self.pre_damping;
        let [wd, loss] = det_sum(p.len(), |i| {
            let mut wd = 0.0;
            if damped {
                let (f0, m0) = pre[i];
                wd = work_on(p, i, &(p.force[i] - f0), &(p.moment[i] - m0), dt).0;
            }
            let mut loss = 0.0;
            if p.dynamic[i] && p.translational[i] {
                loss += 0.5 * p.force[i].norm_squared() * dt * dt / p.mass[i];
            }
            if rot && p.dynamic[i] && p.rotational[i] {
                loss += 0.5 * p.moment[i].norm_squared() * dt * dt / p.inertia[i];
            }
            [wd, loss]
        });
        b.w_damping = wd;
        b.integration_loss = loss;
        ledger.book(b);
    }

    /// Step part 2: neighbours, forces, integration, outputs.
    pub fn advance(&mut self) -> Result<()> {
        if !self.forces_ready {
            self.compute_forces(self.t - 1);
        }
        self.forces_ready = false;
        let rot = self.particle_type.as_deref() != Some("NRotSphere");
        if !self.flux.is_empty() {
            self.prev_pos.clone_from(&self.p.pos);
        }
        let spin = self.spin();
        integrate(&mut self.p, self.dt, spin);
        self.move_lost(spin);
        for w in self.walls.iter_mut() {
            w.pos += w.vel * self.dt;
        }
        self.book_energy(rot);
        for f in self.flux.iter_mut() {
            f.step(self.t, &self.prev_pos, &self.p);
        }
        self.in_step = false;
        self.blow_up_check()?;
        self.write_savers()?;
        self.write_checkpoints()
    }

    /// Blow-up guard: a finite DEM step never moves a particle by more than its radius (the
    /// contact would be crossed in one step), and no state variable, force or energy is NaN or
    /// infinite (an infinite spin or energy is a blow-up even while positions still look fine).
    fn blow_up_check(&self) -> Result<()> {
        let p = &self.p;
        let dt = self.dt;
        let fin = |v: &Vec3| v.iter().all(|x| x.is_finite());
        let non_finite = |i: usize| -> Option<&'static str> {
            [
                (fin(&p.pos[i]), "position"),
                (fin(&p.vel[i]), "velocity"),
                (fin(&p.angvel[i]), "angular velocity"),
                (fin(&p.force[i]), "force"),
                (fin(&p.moment[i]), "moment"),
                (
                    p.quat[i].coords.iter().all(|x| x.is_finite()),
                    "orientation",
                ),
            ]
            .into_iter()
            .find(|(ok, _)| !ok)
            .map(|(_, what)| what)
        };
        // (position_first: the lowest such index whatever the thread count)
        let bad = (0..p.len())
            .into_par_iter()
            .with_min_len(4096)
            .position_first(|i| {
                non_finite(i).is_some() || (p.dynamic[i] && p.vel[i].norm() * dt > p.radius[i])
            });
        let why = match bad {
            Some(i) => match non_finite(i) {
                Some(what) => format!("particle {} has a non-finite {what} (NaN/inf)", p.id[i]),
                None => format!(
                    "particle {} moved {} in one step, more than its radius {}",
                    p.id[i],
                    fmt_e(p.vel[i].norm() * dt, 3),
                    fmt_e(p.radius[i], 3)
                ),
            },
            None => match self.ledger.as_ref().and_then(|l| l.last().non_finite()) {
                Some(term) => format!("the energy term {term} is non-finite (NaN/inf)"),
                None => return Ok(()),
            },
        };
        Err(Error::Run {
            step: self.t as u64,
            msg: format!(
                "{why}: the run blew up; is the time step {dt} too large for the stiffness?"
            ),
        })
    }

    fn write_savers(&mut self) -> Result<()> {
        if self.dry_run {
            return Ok(());
        }
        let t = self.t;
        let view = View {
            p: &self.p,
            pairs: &self.pairs,
            walls: &self.walls,
            rotational: self.rotational(),
            thermal: (self.inertia_factor() != 0.4).then_some(t),
        };
        for s in self.savers.iter_mut() {
            if s.due(t) {
                s.save(&view, &self.out_dir, &mut self.created)?;
            }
        }
        for s in self.tri_savers.iter_mut() {
            if s.when.due(t) {
                if let Some(m) = self.meshes.iter().find(|m| m.name == s.mesh) {
                    s.save(m, &self.out_dir, &mut self.created)?;
                }
            }
        }
        Ok(())
    }

    fn write_checkpoints(&mut self) -> Result<()> {
        if self.dry_run {
            return Ok(());
        }
        let t = self.t;
        let dom = self.domain.clone().expect("checked in start");
        let restart_due = self.restarts.iter().any(|c| c.due(t));
        if restart_due && t > 0 {
            // ESyS forces a neighbour search before a restart checkpoint (dossier §5.1, step 7):
            // the particles are re-binned now (the dump, and a snapshot of the same step, show
            // old position = position), but the interaction objects are only updated at the
            // next step (measured: a pair that just separated is still dumped as touching), so
            // the rebuild itself happens then. (at t = 0 that search is the initial build,
            // which has just happened)
            self.wrap_positions();
            self.p.rebuild_pos.clone_from(&self.p.pos);
            self.rebuild_pending = true;
        }
        for c in &self.checkpoints {
            if c.due(t) {
                c.write(
                    &self.out_dir,
                    t,
                    self.num_steps,
                    self.dt,
                    &dom,
                    &self.p,
                    self.rotational(),
                    &self.meshes,
                    &mut self.created,
                )?;
            }
        }
        if restart_due {
            let view = RestartView {
                num_steps: self.num_steps,
                dt: self.dt,
                t,
                domain: &dom,
                grid_spacing: self.grid_spacing,
                p: &self.p,
                rotational: self.rotational(),
                pairs: &self.pairs,
                walls: &self.walls,
                bodies: &self.bodies,
                meshes: &self.meshes,
                line_meshes: &self.line_meshes,
            };
            for c in &self.restarts {
                if c.due(t) {
                    c.write(&self.out_dir, &view, &mut self.created)?;
                }
            }
        }
        Ok(())
    }

    /// The end of a `run()`: flush the series, write the end-of-run files (energy budget,
    /// measurement planes). Its outputs are then complete and kept whatever the deck does next.
    pub fn finish(&mut self) -> Result<()> {
        if self.dry_run {
            return Ok(());
        }
        if self.removal_steps > REMOVALS_WARNED {
            self.warn(format!(
                "{} particle(s) left the spatial domain and were removed so far, at {} time steps ({REMOVALS_WARNED} of them warned above)",
                self.deleted, self.removal_steps
            ));
        }
        for s in self.savers.iter_mut() {
            s.flush()?;
        }
        if self.ledger.is_some() && self.started && !self.forces_ready {
            // close the budget of the last state: evaluate its forces now (the next step, if the
            // deck runs on, uses them instead of evaluating again)
            self.compute_forces(self.t);
            self.forces_ready = true;
            let (_, ev) = self.contact_tally();
            self.close_budget(ev);
        }
        if let Some(l) = self.ledger.as_mut() {
            l.keep_last();
            l.write(&self.out_dir, self.dt, &mut self.created)?;
        }
        for f in &self.flux {
            f.write(&self.out_dir, self.dt, &mut self.created)?;
        }
        self.kept.append(&mut self.created);
        Ok(())
    }

    /// After Ctrl-C/SIGTERM: the outputs up to the last complete step, flushed and written, left
    /// in place (the caller marks the run incomplete). A signal that arrived inside a pre-step
    /// runnable finds `t` already advanced: the last complete step is the one before.
    pub fn finish_interrupted(&mut self) -> Result<()> {
        if self.in_step {
            self.in_step = false;
            self.t -= 1;
        }
        self.finish()
    }

    /// Remove every file the failed `run()` wrote (files of completed runs stay).
    pub fn discard_outputs(&mut self) {
        for s in self.savers.iter_mut() {
            let _ = s.flush();
        }
        self.savers.clear();
        crate::output::remove_created(&self.created);
        self.created.clear();
    }
}

/// ESyS's 2D mode: no force along z and no moment about x or y (measured: a z velocity set on a
/// particle is kept, not damped, and never changed by a contact).
fn flatten(p: &mut Particles) {
    for f in p.force.iter_mut() {
        f.z = 0.0;
    }
    for m in p.moment.iter_mut() {
        m.x = 0.0;
        m.y = 0.0;
    }
}

/// Put `item` in place of the first element `same` picks, or at the end.
fn replace_or_add<T>(v: &mut Vec<T>, item: T, same: impl Fn(&T) -> bool) {
    match v.iter().position(same) {
        Some(k) => v[k] = item,
        None => v.push(item),
    }
}
