//! `*Prms` objects: the parameter classes of field savers and checkpointers (their signatures
//! are here; what they become is in [`super::savers`]), and the one constructor every `*Prms`
//! class shares, interaction laws included ([`super::interactions`]). ESyS's Prms objects are
//! plain records: built, passed to an `LsmMpi` method, and read back with `getX()` getters.

use super::sig::{opt, req, Args, Def, Sig, Ty::*, P};
use super::{Class, Host, Obj, Ret, Val};
use crate::sig;
use std::rc::Rc;

/// A `*Prms` object: the class it was built from and its arguments in signature order.
pub struct Prms {
    pub class: &'static str,
    pub args: Args,
}

impl Prms {
    /// `getFileNamePrefix()` and the like: the argument of that name, if the class has one.
    pub fn getter(&self, name: &str) -> Option<Val> {
        let k = name.strip_prefix("get")?;
        let mut c = k.chars();
        let key = c.next()?.to_lowercase().collect::<String>() + c.as_str();
        self.args.has(&key).then(|| self.args.get(&key).clone())
    }
}

/// The constructor of every `*Prms` class: keep the bound arguments. An omitted `scaling` that
/// ESyS announces (`Def::Warn`) prints ESyS's warning, word for word.
pub fn make(a: &Args, _: &mut dyn Host) -> Ret {
    let name = a.name();
    for p in a.params {
        if matches!(p.def, Def::Warn(_)) && a.omitted(p.name) {
            eprintln!(
                "--- WARNING --- ESyS-Particle 2.0 by default scales elastic stiffness according to particle dimensions. To disable scaling set \"scaling=False\" in the {name} argument list"
            );
        }
    }
    Ok(Val::Obj(Obj::Prms(Rc::new(Prms {
        class: name,
        args: Args {
            sig: a.sig,
            params: a.params,
            vals: a.vals.clone(),
            omitted: a.omitted.clone(),
        },
    }))))
}

/// A field saver's parameters: those before the common ones, the common ones (field, file,
/// format, schedule), then those after.
macro_rules! saver_params {
    ([$($pre:expr),*], [$($post:expr),*]) => {
        &[
            $($pre,)*
            req("fieldName", Str),
            req("fileName", Str),
            req("fileFormat", Str),
            req("beginTimeStep", Int),
            req("endTimeStep", Int),
            req("timeStepIncr", Int),
            $($post,)*
        ]
    };
}

const FS: &[P] = saver_params!([], []);
const TFS: &[P] = saver_params!([], [req("tag", Int), req("mask", Int)]);
const IFS: &[P] = saver_params!([req("interactionName", Str)], []);
const TIFS: &[P] = saver_params!(
    [req("interactionName", Str)],
    [req("tag", Int), req("mask", Int)]
);
const MFS: &[P] = saver_params!([req("meshName", Str)], []);
const WFS: &[P] = saver_params!([req("wallName", Names)], []);

/// A `*Prms` class of `esys.lsm` with the shared constructor.
macro_rules! prms {
    ($sig:expr $(,)?) => {
        Class {
            module: "esys.lsm",
            sig: $sig,
            new: make,
        }
    };
}

/// One with a shared parameter list.
macro_rules! with {
    ($name:literal, $params:expr) => {
        prms!(Sig {
            name: $name,
            overloads: &[$params],
        })
    };
}

pub const CLASSES: &[Class] = &[
    with!("ParticleScalarFieldSaverPrms", FS),
    with!("ParticleVectorFieldSaverPrms", FS),
    with!("TaggedParticleScalarFieldSaverPrms", TFS),
    with!("TaggedParticleVectorFieldSaverPrms", TFS),
    with!("InteractionScalarFieldSaverPrms", IFS),
    with!("InteractionVectorFieldSaverPrms", IFS),
    with!("CheckedInteractionScalarFieldSaverPrms", IFS),
    with!("CheckedInteractionVectorFieldSaverPrms", IFS),
    with!("TaggedInteractionScalarFieldSaverPrms", TIFS),
    // the base classes: constructible records that no saver takes (as in ESyS)
    with!("FieldSaverPrms", FS),
    with!("ParticleFieldSaverPrms", FS),
    with!("InteractionFieldSaverPrms", IFS),
    with!("WallVectorFieldSaverPrms", WFS),
    with!("WallFieldSaverPrms", WFS),
    with!("TriangleVectorFieldSaverPrms", MFS),
    with!("TriangleScalarFieldSaverPrms", MFS),
    // esys-rs extensions (not in ESyS 2.3.5): the energy budget and the measurement planes
    prms!(
        sig!("EnergyBudgetSaverPrms" [req("fileName", Str), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int)]),
    ),
    prms!(
        sig!("FluxPlaneSaverPrms" [req("fileName", Str), req("positions", Seq), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int), opt("normal", Vec3, Def::Absent), opt("up", Vec3, Def::Absent), opt("base", Float, Def::Float(0.0)), opt("layers", Int, Def::Int(5)), opt("band", Float, Def::Float(0.0)), opt("tag", Int, Def::Absent), opt("mask", Int, Def::Int(-1))]),
    ),
    // a saver's trigger (savers::Trigger)
    prms!(
        sig!("MaxTriggerPrms" [req("on_value", Float), req("off_value", Float), req("buffer_size", Int), req("tail_size", Int)])
    ),
    // the base class of the interaction Prms: constructible, taken by no group (as in ESyS)
    prms!(sig!("InteractionPrms" [])),
    // mesh build parameters of the bonded mesh laws (which are not implemented yet)
    prms!(sig!("MeshTagBuildPrms" [req("tag", Int), req("mask", Int)])),
    prms!(sig!("MeshGapBuildPrms"[req("maxDistance", Float)])),
    prms!(
        sig!("CheckPointPrms" [req("fileNamePrefix", Str), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int)]),
    ),
    prms!(
        sig!("RestartCheckPointPrms" [req("fileNamePrefix", Str), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int), opt("Precision", Int, Def::Int(12))]),
    ),
];
