//! 2D line meshes (ESyS `readMesh2D`) and `NRotElasticLinMeshPrms(name, meshName, normalK)`,
//! measured (reference_data/esys/findings/mesh_2d.md §4): a segment from node0 to node1 has the
//! normal `n = (-dy, dx)/L` (to the left); a particle of radius `R` whose projection falls on the
//! segment, at signed distance `d = (x - P0).n` with `|d| < R`, gets `F = n K (R - |d|)` — along
//! the normal whichever side it is on, unscaled. Beyond the segment's ends nothing (ESyS's
//! end-point contacts are not measured yet).

use crate::math::Vec3;
use crate::model::particles::Particles;

#[derive(Debug, Clone)]
pub struct LineMesh {
    pub name: String,
    /// Segments as (start, end) points.
    pub segments: Vec<(Vec3, Vec3)>,
}

#[derive(Debug, Clone)]
pub struct LineMeshGroup {
    pub name: String,
    pub mesh: usize,
    pub normal_k: f64,
}

impl LineMeshGroup {
    pub fn apply(&self, p: &mut Particles, meshes: &[LineMesh]) {
        for &(a, b) in &meshes[self.mesh].segments {
            let (dx, dy) = (b.x - a.x, b.y - a.y);
            let len = (dx * dx + dy * dy).sqrt();
            let n = Vec3::new(-dy / len, dx / len, 0.0);
            let u = Vec3::new(dx / len, dy / len, 0.0);
            for i in 0..p.len() {
                let (x, r) = (p.pos[i], p.radius[i]);
                // the particle's own z counts (a 2D deck's particle may move off z = 0)
                let rel = x - a;
                let t = rel.dot(&u);
                let dist = (rel - u * t).norm();
                if (0.0..=len).contains(&t) && dist < r {
                    p.force[i] += n * (self.normal_k * (r - dist));
                }
            }
        }
    }
}
