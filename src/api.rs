//! The `esys.lsm` surface: ESyS-Particle 2.3.5's class names, constructor and method keywords,
//! their positional order and defaults (dossier §3, checked against the installed module).
//!
//! This is the one table every front end shares: the deck evaluator binds calls through it today,
//! a Python module can generate its signatures from it later. Interaction `*Prms` rows live in
//! [`crate::interactions::registry`] (one row per law, next to its builder) and are found through
//! [`class`] like the rest. ESyS's boost.python overloads that are prefixes of one another are
//! written as one parameter list with defaults; `Def::Warn` marks a default ESyS announces with its
//! "by default scales elastic stiffness" warning.

/// Argument types, as boost.python converts them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    Str,
    /// A float; ints are accepted (boost converts them).
    Float,
    Int,
    Bool,
    Vec3,
    BBox,
    /// A list or tuple.
    Seq,
    /// A wall name or a list/tuple of names.
    Names,
    /// Anything (objects checked by the callee).
    Any,
}

#[derive(Debug, Clone, Copy)]
pub enum Def {
    Required,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(&'static str),
    /// Omitted means "not given" (e.g. an optional id list).
    Absent,
    /// Default that ESyS announces with a warning on stderr.
    Warn(bool),
}

#[derive(Debug, Clone, Copy)]
pub struct P {
    pub name: &'static str,
    pub ty: Ty,
    pub def: Def,
}

/// A callable: constructor or method, with one or more overloads tried in order.
#[derive(Debug)]
pub struct Sig {
    pub name: &'static str,
    pub overloads: &'static [&'static [P]],
}

pub const fn req(name: &'static str, ty: Ty) -> P {
    P {
        name,
        ty,
        def: Def::Required,
    }
}
pub const fn opt(name: &'static str, ty: Ty, def: Def) -> P {
    P { name, ty, def }
}

use Ty::*;

macro_rules! sig {
    ($name:literal $( [ $($p:expr),* ] )|+ ) => {
        Sig { name: $name, overloads: &[ $( &[ $($p),* ] ),+ ] }
    };
}

const FS: &[P] = &[
    req("fieldName", Str),
    req("fileName", Str),
    req("fileFormat", Str),
    req("beginTimeStep", Int),
    req("endTimeStep", Int),
    req("timeStepIncr", Int),
];
const TFS: &[P] = &[
    req("fieldName", Str),
    req("fileName", Str),
    req("fileFormat", Str),
    req("beginTimeStep", Int),
    req("endTimeStep", Int),
    req("timeStepIncr", Int),
    req("tag", Int),
    req("mask", Int),
];
const IFS: &[P] = &[
    req("interactionName", Str),
    req("fieldName", Str),
    req("fileName", Str),
    req("fileFormat", Str),
    req("beginTimeStep", Int),
    req("endTimeStep", Int),
    req("timeStepIncr", Int),
];
const WFS: &[P] = &[
    req("wallName", Names),
    req("fieldName", Str),
    req("fileName", Str),
    req("fileFormat", Str),
    req("beginTimeStep", Int),
    req("endTimeStep", Int),
    req("timeStepIncr", Int),
];
const PARTICLE: &[P] = &[
    req("id", Int),
    req("posn", Vec3),
    req("radius", Float),
    req("mass", Float),
];

/// Non-interaction classes: (module, signature).
pub const CLASSES: &[(&str, Sig)] = &[
    (
        "esys.lsm",
        sig!("LsmMpi" [req("numWorkerProcesses", Int), req("mpiDimList", Seq)]),
    ),
    (
        "esys.lsm",
        Sig {
            name: "RotSphere",
            overloads: &[PARTICLE],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "NRotSphere",
            overloads: &[PARTICLE],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "ParticleScalarFieldSaverPrms",
            overloads: &[FS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "ParticleVectorFieldSaverPrms",
            overloads: &[FS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "TaggedParticleScalarFieldSaverPrms",
            overloads: &[TFS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "TaggedParticleVectorFieldSaverPrms",
            overloads: &[TFS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "InteractionScalarFieldSaverPrms",
            overloads: &[IFS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "InteractionVectorFieldSaverPrms",
            overloads: &[IFS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "CheckedInteractionScalarFieldSaverPrms",
            overloads: &[IFS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "CheckedInteractionVectorFieldSaverPrms",
            overloads: &[IFS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "WallVectorFieldSaverPrms",
            overloads: &[WFS],
        },
    ),
    (
        "esys.lsm",
        Sig {
            name: "WallFieldSaverPrms",
            overloads: &[WFS],
        },
    ),
    // esys-rs extensions (not in ESyS 2.3.5): the energy budget and the measurement planes
    (
        "esys.lsm",
        sig!("EnergyBudgetSaverPrms" [req("fileName", Str), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int)]),
    ),
    (
        "esys.lsm",
        sig!("FluxPlaneSaverPrms" [req("fileName", Str), req("positions", Seq), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int), opt("normal", Vec3, Def::Absent), opt("up", Vec3, Def::Absent), opt("base", Float, Def::Float(0.0)), opt("layers", Int, Def::Int(5)), opt("band", Float, Def::Float(0.0)), opt("tag", Int, Def::Absent), opt("mask", Int, Def::Int(-1))]),
    ),
    (
        "esys.lsm",
        sig!("CheckPointPrms" [req("fileNamePrefix", Str), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int)]),
    ),
    (
        "esys.lsm",
        sig!("RestartCheckPointPrms" [req("fileNamePrefix", Str), req("beginTimeStep", Int), req("endTimeStep", Int), req("timeStepIncr", Int), opt("Precision", Int, Def::Int(12))]),
    ),
    (
        "esys.lsm.util",
        sig!("Vec3" [opt("x", Float, Def::Float(0.0)), opt("y", Float, Def::Float(0.0)), opt("z", Float, Def::Float(0.0))]),
    ),
    (
        "esys.lsm.util",
        sig!("BoundingBox" [req("minPt", Vec3), req("maxPt", Vec3)]),
    ),
    (
        "esys.lsm.geometry",
        sig!("CubicBoxPacker" [req("radius", Float), req("bBox", BBox), opt("circDimList", Seq, Def::Absent), opt("tolerance", Float, Def::Float(0.001))]),
    ),
];

/// `LsmMpi` methods.
pub const LSMMPI_METHODS: &[Sig] = &[
    sig!("initNeighbourSearch" [req("particleType", Str), req("gridSpacing", Float), req("verletDist", Float)]),
    sig!("initNeighborSearch" [req("particleType", Str), req("gridSpacing", Float), req("verletDist", Float)]),
    sig!("initVerletModel" [req("particleType", Str), req("gridSpacing", Float), req("verletDist", Float)]),
    sig!("setTimeStepSize"[req("dt", Float)]),
    sig!("getTimeStepSize" []),
    sig!("setNumTimeSteps"[req("numTimeSteps", Int)]),
    sig!("getNumTimeSteps" []),
    sig!("getTimeStep" []),
    sig!("setSpatialDomain" [req("bBox", BBox), opt("circDimList", Seq, Def::Absent)] | [req("minPt", Vec3), req("maxPt", Vec3)]),
    sig!("readGeometry"[req("fileName", Str)]),
    sig!("createParticle"[req("particle", Any)]),
    sig!("createParticles"[req("particleList", Any)]),
    sig!("getNumParticles" []),
    sig!("getParticleList"[opt("idList", Seq, Def::Absent)]),
    sig!("getParticlePosn"[req("id", Int)]),
    sig!("findClosestParticle"[req("pt", Vec3)]),
    sig!("setParticleDensity" [req("tag", Int), req("mask", Int), req("Density", Float)]),
    sig!("setParticleNonDynamic"[req("tag", Int)]),
    sig!("setParticleNonRotational"[req("tag", Int)]),
    sig!("setParticleNonTranslational"[req("tag", Int)]),
    sig!("setParticleVelocity" [req("id", Int), req("Velocity", Vec3)]),
    sig!("setParticleAngularVelocity" [req("id", Int), req("angularVelocity", Vec3)]),
    sig!("setTaggedParticleVelocity" [req("tag", Int), req("Velocity", Vec3)]),
    sig!("moveParticleTo" [req("id", Int), req("posn", Vec3)]),
    sig!("moveTaggedParticlesBy" [req("tag", Int), req("displacement", Vec3)]),
    sig!("tagParticleNearestTo" [req("tag", Int), req("mask", Int), req("Position", Vec3)]),
    sig!("createWall" [req("name", Str), req("posn", Vec3), req("normal", Vec3)]),
    sig!("moveWallBy" [req("wallName", Str), req("d", Vec3)]),
    sig!("setWallNormal" [req("wallName", Str), req("norm", Vec3)]),
    sig!("setVelocityOfWall" [req("name", Str), req("velocity", Vec3)]),
    sig!("getWallPosition"[req("name", Str)]),
    sig!("getWallForce"[req("name", Str)]),
    sig!("createInteractionGroup"[req("prms", Any)]),
    sig!("createGravity"[req("prms", Any)]),
    sig!("createDamping"[req("prms", Any)]),
    sig!("createInteractionGroupTagged" [req("prms", Any), req("tag1", Int), req("mask1", Int), req("tag2", Int), req("mask2", Int)] | [req("prms", Any), req("tag", Int), req("mask", Int)]),
    sig!("removeInteractionGroup"[req("name", Str)]),
    sig!("createExclusion" [req("interactionName1", Str), req("interactionName2", Str)]),
    sig!("createFieldSaver"[req("prms", Any)]),
    sig!("createCheckPointer"[req("prms", Any)]),
    sig!("createRestartCheckPointer"[req("prms", Any)]),
    sig!("createCheckPointerWriteThroughMaster"[req("prms", Any)]),
    sig!("addPreTimeStepRunnable"[req("runnable", Any)]),
    sig!("addPostTimeStepRunnable"[req("runnable", Any)]),
    sig!("run" []),
    sig!("runTimeStep" []),
    sig!("exit" []),
    sig!("force2dComputations"[opt("do2d", Bool, Def::Bool(true))]),
    sig!("setVerbosity"[req("verbose", Bool)]),
    sig!("setVerbosityLevel"[req("verbose", Int)]),
    sig!("setTimingFileName"[req("fileName", Str)]),
    sig!("setSlaveTimingFileName"[req("fileName", Str)]),
    sig!("setConsoleFilename"[req("fileName", Str)]),
    sig!("setConsoleBuffered"[req("bufferSize", Int)]),
    sig!("getLsmVersion" []),
    sig!("getNumWorkerProcesses" []),
    sig!("getParticleType" []),
];

/// A class signature by name (interaction Prms included) and the module that exports it.
pub fn class(name: &str) -> Option<(&'static str, &'static Sig)> {
    CLASSES
        .iter()
        .find(|(_, s)| s.name == name)
        .map(|(m, s)| (*m, s))
        .or_else(|| crate::interactions::registry::row(name).map(|r| ("esys.lsm", &r.sig)))
}

pub fn lsmmpi_method(name: &str) -> Option<&'static Sig> {
    LSMMPI_METHODS.iter().find(|s| s.name == name)
}

/// Every name a module exports, for `from M import *`: esys-rs's classes, and the rest of the
/// real module's names ([`crate::census`]) as placeholders.
pub fn module_classes(module: &str) -> Vec<&'static str> {
    let mut v: Vec<&'static str> = CLASSES
        .iter()
        .filter(|(m, _)| *m == module)
        .map(|(_, s)| s.name)
        .collect();
    if module == "esys.lsm" {
        v.extend(
            crate::interactions::registry::ROWS
                .iter()
                .map(|r| r.sig.name),
        );
        v.push("Runnable");
    }
    // every other name of the real module is there too, so that using it says "not implemented
    // in esys-rs yet" rather than "not defined" (calling one that has no signature says so)
    for n in crate::census::names(module) {
        if !v.contains(&n) {
            v.push(n);
        }
    }
    v
}

/// The keyword list of a signature's overloads, for error messages.
pub fn describe(sig: &Sig) -> String {
    sig.overloads
        .iter()
        .map(|o| {
            let ps: Vec<String> = o
                .iter()
                .map(|p| match p.def {
                    Def::Required => p.name.to_string(),
                    Def::Bool(b) | Def::Warn(b) => {
                        format!("{}={}", p.name, if b { "True" } else { "False" })
                    }
                    Def::Int(i) => format!("{}={}", p.name, i),
                    Def::Float(f) => format!("{}={}", p.name, f),
                    Def::Str(s) => format!("{}=\"{}\"", p.name, s),
                    Def::Absent => format!("{}=None", p.name),
                })
                .collect();
            format!("{}({})", sig.name, ps.join(", "))
        })
        .collect::<Vec<_>>()
        .join(" or ")
}
