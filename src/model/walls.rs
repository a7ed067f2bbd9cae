//! Infinite planar walls (ESyS `createWall`): a point, a normal used as given, a velocity, and the
//! accumulated force the wall exerts on particles (ESyS's "Force" field, dossier §4.7).

use crate::math::Vec3;

#[derive(Debug, Clone)]
pub struct Wall {
    pub name: String,
    pub pos: Vec3,
    pub normal: Vec3,
    pub vel: Vec3,
    /// Position at creation, for bonded walls' spring extension.
    pub init_pos: Vec3,
    /// Sum of the forces this wall exerted on particles in the last step.
    pub force: Vec3,
}
