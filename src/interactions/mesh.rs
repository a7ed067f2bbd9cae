//! Particle-triangle-mesh interactions: ESyS `NRotElasticTriMeshPrms` (measured bit for bit,
//! reference_data/esys/findings/mesh_2d.md §2).
//!
//! Stiffness `k = K R` (radius-scaled, without the pi of the elastic wall). Three kinds of
//! contact add up, frictionless and without moment:
//! - face: `d = (x - P0).n`; if `x` projects inside the triangle (boundary included) and
//!   `d < R`, `F = n (K R (R - d))` — one-sided, and it keeps pushing a centre behind the plane;
//! - edge (from its smaller node id A to B, `u = (B - A)/|B - A|`): `t = (x - A).u`,
//!   `D = (x - A) - u t`; if `0 <= t <= |B - A|`, `|D| < R` and `x` projects inside none of the
//!   edge's triangles, `F = (D/|D|) (K R (R - |D|))`;
//! - vertex: `D = x - V`; if `|D| < R`, the same radial force, with no exclusion at all.
//!
//! The face/edge choice is made at force time; which particles a mesh can touch is fixed at the
//! neighbour rebuild: those with `|d| < R + verletDist` from a triangle's plane (strict).
//! Each triangle books the reaction of the forces it (and its edges and corners) gave.

use crate::math::Vec3;
use crate::model::mesh::Mesh;
use crate::model::particles::Particles;

#[derive(Debug, Clone)]
struct Candidate {
    particle: u32,
    tris: Vec<u32>,
    edges: Vec<u32>,
    nodes: Vec<u32>,
}

#[derive(Debug, Clone)]
pub struct MeshGroup {
    pub name: String,
    pub mesh: usize,
    pub normal_k: f64,
    /// Per candidate particle: its index, its candidate triangles, and the edges and corners
    /// of those (the contacts to test at each step, fixed at the rebuild).
    candidates: Vec<Candidate>,
}

impl MeshGroup {
    pub fn new(name: String, mesh: usize, normal_k: f64) -> MeshGroup {
        MeshGroup {
            name,
            mesh,
            normal_k,
            candidates: Vec::new(),
        }
    }

    pub fn rebuild(&mut self, p: &Particles, meshes: &[Mesh], skin: f64) {
        let m = &meshes[self.mesh];
        let planes: Vec<(Vec3, Vec3)> = (0..m.tris.len())
            .map(|t| (m.corners(t)[0], m.normal(t)))
            .collect();
        let edges_of = |tris: &[u32]| -> Vec<u32> {
            (0..m.edges.len() as u32)
                .filter(|&e| {
                    m.edges[e as usize]
                        .tris
                        .iter()
                        .any(|t| tris.contains(&(*t as u32)))
                })
                .collect()
        };
        let nodes_of = |tris: &[u32]| -> Vec<u32> {
            (0..m.nodes.len() as u32)
                .filter(|&v| {
                    m.node_tris[v as usize]
                        .iter()
                        .any(|t| tris.contains(&(*t as u32)))
                })
                .collect()
        };
        self.candidates = (0..p.len())
            .filter_map(|i| {
                let tris: Vec<u32> = planes
                    .iter()
                    .enumerate()
                    .filter(|(_, (p0, n))| (p.pos[i] - p0).dot(n).abs() < p.radius[i] + skin)
                    .map(|(t, _)| t as u32)
                    .collect();
                (!tris.is_empty()).then(|| Candidate {
                    particle: i as u32,
                    edges: edges_of(&tris),
                    nodes: nodes_of(&tris),
                    tris,
                })
            })
            .collect();
    }

    pub fn apply(&self, p: &mut Particles, meshes: &mut [Mesh]) {
        let m = &mut meshes[self.mesh];
        let k_n = self.normal_k;
        let mut f_tri: Vec<(usize, Vec3)> = Vec::new();
        for c in &self.candidates {
            let i = c.particle as usize;
            let (x, r) = (p.pos[i], p.radius[i]);
            f_tri.clear();
            for &t in &c.tris {
                let t = t as usize;
                let n = m.normal(t);
                let d = (x - m.corners(t)[0]).dot(&n);
                if d < r && m.projects_inside(t, &x) {
                    f_tri.push((t, n * (k_n * r * (r - d))));
                }
            }
            let radial = |d: Vec3| {
                let dist = d.norm();
                (dist < r).then(|| d / dist * (k_n * r * (r - dist)))
            };
            for &e in &c.edges {
                let e = &m.edges[e as usize];
                let (a, b) = (m.nodes[e.a], m.nodes[e.b]);
                let len = (b - a).norm();
                let u = (b - a) / len;
                let xa = x - a;
                let t = xa.dot(&u);
                if !(0.0..=len).contains(&t) || e.tris.iter().any(|&tr| m.projects_inside(tr, &x)) {
                    continue;
                }
                if let Some(f) = radial(xa - u * t) {
                    f_tri.push((e.tris[0], f));
                }
            }
            for &v in &c.nodes {
                if let Some(f) = radial(x - m.nodes[v as usize]) {
                    f_tri.push((m.node_tris[v as usize][0], f));
                }
            }
            for &(t, f) in &f_tri {
                p.force[i] += f;
                m.force[t] -= f;
            }
        }
    }
}
