//! Vector and quaternion types: the one file that names nalgebra, so a swap costs one file.

pub type Vec3 = nalgebra::Vector3<f64>;
/// Orientation quaternion, stored unnormalised between renormalisations like ESyS's `Quaternion`.
pub type Quat = nalgebra::Quaternion<f64>;

#[inline]
pub fn v3(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3::new(x, y, z)
}

/// Value of pi that ESyS hard-codes in `setDensity` (Model/Particle.cpp, dossier §3.1): mass set by
/// `setParticleDensity` uses 3.141592654, not `M_PI`, so we must too to reproduce its masses.
pub const ESYS_DENSITY_PI: f64 = 3.141592654;
