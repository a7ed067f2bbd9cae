//! The triangle field savers (`addVectorTriangleSaveField(TriangleVectorFieldSaverPrms(...))`,
//! `addScalarTriangleSaveField(TriangleScalarFieldSaverPrms(...))`): as ESyS 2.3.5 writes them
//! (measured, reference_data/esys/findings/mesh_2d.md §3): only the `RAW` format writes, one
//! file `<fileName>.<k>.dat` per save (k counts the saves), one line `id value` per triangle in
//! id order, `%g`. The vector field is `force`, the reaction on each triangle in the last step
//! (zero before the first); the scalar field is `pressure`, `F . n / (0.5 (P1 - P0) . (P2 - P0))`
//! with ESyS's normal n: a dot product where the area's cross product belongs (measured on two
//! right triangles: the one with P1 - P0 perpendicular to P2 - P0 reads -inf under load and
//! -nan without, the other F.n / 7.2e-5 for an area of 9.6e-5).

use super::fmt::g6;
use super::Schedule;
use crate::error::Result;
use crate::model::mesh::Mesh;
use std::path::{Path, PathBuf};

/// What a triangle saver writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TriField {
    Force,
    Pressure,
}

#[derive(Debug, Clone)]
pub struct TriangleSaver {
    pub field: TriField,
    pub mesh: String,
    pub file_name: String,
    pub when: Schedule,
    count: u64,
}

impl TriangleSaver {
    pub fn new(field: TriField, mesh: String, file_name: String, when: Schedule) -> TriangleSaver {
        TriangleSaver {
            field,
            mesh,
            file_name,
            when,
            count: 0,
        }
    }

    pub fn save(&mut self, m: &Mesh, dir: &Path, created: &mut Vec<PathBuf>) -> Result<()> {
        let mut order: Vec<usize> = (0..m.tris.len()).collect();
        order.sort_by_key(|&t| m.tris[t].id);
        let mut text = String::new();
        for t in order {
            let f = m.force[t];
            let line = match self.field {
                TriField::Force => format!("{} {} {}", g6(f.x), g6(f.y), g6(f.z)),
                TriField::Pressure => g6(pressure(m, t, f)),
            };
            text.push_str(&format!("{} {line}\n", m.tris[t].id));
        }
        let path = dir.join(format!("{}.{}.dat", self.file_name, self.count));
        self.count += 1;
        super::write_whole(&path, text.as_bytes(), created)
    }
}

/// ESyS's triangle `pressure` (see the module header).
fn pressure(m: &Mesh, t: usize, f: crate::math::Vec3) -> f64 {
    let [a, b, c] = m.tris[t].nodes.map(|k| m.nodes[k]);
    f.dot(&m.normal(t)) / (0.5 * (b - a).dot(&(c - a)))
}
