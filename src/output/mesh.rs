//! The triangle field saver (`addVectorTriangleSaveField(TriangleVectorFieldSaverPrms(...))`):
//! as ESyS 2.3.5 writes it (measured, reference_data/esys/findings/mesh_2d.md §3): only the
//! `RAW` format writes, one file `<fileName>.<k>.dat` per save (k counts the saves), one line
//! `id fx fy fz` per triangle in id order, `%g`; the field is `force`, the reaction on each
//! triangle in the last step (zero before the first).

use super::fmt::g6;
use super::Schedule;
use crate::error::Result;
use crate::model::mesh::Mesh;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone)]
pub struct TriangleSaver {
    pub mesh: String,
    pub file_name: String,
    pub when: Schedule,
    count: u64,
}

impl TriangleSaver {
    pub fn new(mesh: String, file_name: String, when: Schedule) -> TriangleSaver {
        TriangleSaver {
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
            text.push_str(&format!(
                "{} {} {} {}\n",
                m.tris[t].id,
                g6(f.x),
                g6(f.y),
                g6(f.z)
            ));
        }
        let path = dir.join(format!("{}.{}.dat", self.file_name, self.count));
        self.count += 1;
        super::write_whole(&path, text.as_bytes(), created)
    }
}
