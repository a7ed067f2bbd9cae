//! `esys.lsm.geometry`: particle packers and lattice blocks built inside a deck.

use super::sig::{opt, req, Def, Ty::*};
use super::Class;
use crate::sig;

pub const CLASSES: &[Class] = &[Class {
    module: "esys.lsm.geometry",
    sig: sig!("CubicBoxPacker" [req("radius", Float), req("bBox", BBox), opt("circDimList", Seq, Def::Absent), opt("tolerance", Float, Def::Float(0.001))]),
    new: super::prms::make,
}];
