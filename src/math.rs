//! Vector and quaternion types: the one file that names nalgebra, so a swap costs one file.

pub type Vec3 = nalgebra::Vector3<f64>;
/// Orientation quaternion, stored unnormalised between renormalisations like ESyS's `Quaternion`.
pub type Quat = nalgebra::Quaternion<f64>;

#[inline]
pub fn v3(x: f64, y: f64, z: f64) -> Vec3 {
    Vec3::new(x, y, z)
}

/// The value of pi ESyS hard-codes (3.141592654, not `M_PI`) in `setDensity` (Model/Particle.cpp,
/// dossier §3.1) and in the elastic wall stiffness `pi R K` (found bitwise: a sphere on a wall
/// matches ESyS's Precision=17 restart dumps only with this value).
#[allow(clippy::approx_constant)] // deliberately ESyS's truncated value, not std's PI
pub const ESYS_PI: f64 = 3.141592654;

/// The value of pi in ESyS's bonded-wall spring `pi R K` (3.1415926536, yet another truncation:
/// found bitwise on its Precision=17 restart dumps of a particle tied to a moving wall).
#[allow(clippy::approx_constant)]
pub const ESYS_PI_BONDED_WALL: f64 = 3.1415926536;
