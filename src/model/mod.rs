//! The world: one subdomain of particles (plus, later, ghosts), walls, and the spatial domain.

pub mod bodies;
pub mod domain;
pub mod mesh;
pub mod packing;
pub mod particles;
pub mod tangent;
pub mod walls;
