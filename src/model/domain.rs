//! Spatial domain: bounding box and periodic ("circular") axes.
//!
//! ESyS implements only periodic x, through MPI ghost exchange, and only with >= 2 workers along x
//! (dossier §8.1). esys-rs accepts any axis: a pair across a periodic boundary is an ordinary pair
//! with an image shift of +-L on that axis, and positions are wrapped back into [min, max) when the
//! neighbour list is rebuilt — which is also when ESyS moves a crossing particle to the other side.

use crate::math::Vec3;

#[derive(Debug, Clone)]
pub struct Domain {
    pub min: Vec3,
    pub max: Vec3,
    pub periodic: [bool; 3],
}

impl Domain {
    pub fn size(&self) -> Vec3 {
        self.max - self.min
    }

    /// Wrap a position into the box along periodic axes.
    pub fn wrap(&self, p: &mut Vec3) {
        for k in 0..3 {
            if self.periodic[k] {
                let l = self.max[k] - self.min[k];
                if p[k] >= self.max[k] || p[k] < self.min[k] {
                    p[k] -= l * ((p[k] - self.min[k]) / l).floor();
                    if p[k] >= self.max[k] {
                        p[k] = self.min[k];
                    }
                }
            }
        }
    }

    /// Whether a position lies inside the box on the non-periodic axes.
    pub fn contains(&self, p: &Vec3) -> bool {
        (0..3).all(|k| self.periodic[k] || (p[k] >= self.min[k] && p[k] <= self.max[k]))
    }
}
