//! Particle id pairs and tagged connections: `ParticleIdPair`, `ParticleIdPairSet`,
//! `ParticleIdPairVector` (esys.lsm) and `TaggedIdConnection` (esys.lsm.geometry), the lists that
//! bond builders and neighbour finders hand around. Behaviour measured on the installed ESyS
//! (reference_data/esys/findings/helpers.md): a pair keeps its ids in ascending order
//! (`ParticleIdPair(3, 1)` is `(1, 3)`, indexable, of length 2, equal and hashed by value); a set
//! is ordered and free of repeats, and has only `union`, `intersection` and `difference`; a vector
//! keeps insertion order, is indexed by an int (no slices) and has `append` and `clear`; neither
//! converts a tuple into a pair. A connection keeps its ids as given, with tag 0 by default.

use super::sig::{opt, req, Args, Def, Ty::*};
use super::{native, Class, Host, LsmError, Method, Native, Obj, Ret, Val};
use crate::sig;
use std::cell::RefCell;
use std::collections::BTreeSet;
use std::rc::Rc;

/// A `ParticleIdPair`: the smaller id first.
pub struct IdPair(pub i64, pub i64);

impl IdPair {
    fn new(a: i64, b: i64) -> IdPair {
        IdPair(a.min(b), a.max(b))
    }
}

fn pair_val(p: (i64, i64)) -> Val {
    Val::Obj(Obj::Native(Rc::new(IdPair(p.0, p.1))))
}

impl Native for IdPair {
    fn class(&self) -> &'static str {
        "ParticleIdPair"
    }
    fn call(
        &self,
        _: &str,
        _: &[Val],
        _: &[(String, Val)],
        _: Option<&mut dyn Host>,
    ) -> Option<Ret> {
        None
    }
    fn items(&self) -> Option<Vec<Val>> {
        Some(vec![Val::Int(self.0), Val::Int(self.1)])
    }
    fn key(&self) -> Option<Vec<i64>> {
        Some(vec![self.0, self.1])
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}

/// The pairs of an iterable of `ParticleIdPair`s (ESyS converts nothing else).
fn pairs_of(v: &Val, what: &str) -> Result<Vec<(i64, i64)>, LsmError> {
    let items = match v {
        Val::None => return Ok(Vec::new()),
        Val::Obj(o) => super::items_of(o),
        other => other.items().map(<[Val]>::to_vec),
    }
    .ok_or_else(|| {
        LsmError::arg(
            0,
            format!(
                "{what}: expected an iterable of ParticleIdPair, found {}",
                v.type_name()
            ),
        )
    })?;
    items
        .iter()
        .map(|x| {
            native::<IdPair>(x).map(|p| (p.0, p.1)).ok_or_else(|| {
                LsmError::arg(
                    0,
                    format!(
                        "TypeError: {what}: no conversion of a {} into a ParticleIdPair",
                        x.type_name()
                    ),
                )
            })
        })
        .collect()
}

/// A `ParticleIdPairSet`.
pub struct IdPairSet(pub BTreeSet<(i64, i64)>);

fn set_val(s: BTreeSet<(i64, i64)>) -> Ret {
    Ok(Val::Obj(Obj::Native(Rc::new(IdPairSet(s)))))
}

fn other_set(a: &Args) -> Result<&IdPairSet, LsmError> {
    native::<IdPairSet>(a.get("set")).ok_or_else(|| {
        LsmError::arg(
            0,
            format!(
                "expected a ParticleIdPairSet, found {}",
                a.get("set").type_name()
            ),
        )
    })
}

const SET_METHODS: &[Method<IdPairSet>] = &[
    Method {
        sig: sig!("union"[req("set", Any)]),
        body: |s, a, _| set_val(s.0.union(&other_set(a)?.0).copied().collect()),
    },
    Method {
        sig: sig!("intersection"[req("set", Any)]),
        body: |s, a, _| set_val(s.0.intersection(&other_set(a)?.0).copied().collect()),
    },
    Method {
        sig: sig!("difference"[req("set", Any)]),
        body: |s, a, _| set_val(s.0.difference(&other_set(a)?.0).copied().collect()),
    },
];

native!(
    IdPairSet,
    |s| "ParticleIdPairSet",
    SET_METHODS,
    Some(s.0.iter().map(|&p| pair_val(p)).collect())
);

/// A `ParticleIdPairVector`.
pub struct IdPairVector(pub RefCell<Vec<(i64, i64)>>);

const VECTOR_METHODS: &[Method<IdPairVector>] = &[
    Method {
        sig: sig!("append"[req("elem", Any)]),
        body: |v, a, _| {
            let p = native::<IdPair>(a.get("elem")).ok_or_else(|| {
                LsmError::arg(
                    0,
                    format!(
                        "append() takes a ParticleIdPair, found {}",
                        a.get("elem").type_name()
                    ),
                )
            })?;
            v.0.borrow_mut().push((p.0, p.1));
            Ok(Val::None)
        },
    },
    Method {
        sig: sig!("clear" []),
        body: |v, _, _| {
            v.0.borrow_mut().clear();
            Ok(Val::None)
        },
    },
];

native!(
    IdPairVector,
    |s| "ParticleIdPairVector",
    VECTOR_METHODS,
    Some(s.0.borrow().iter().map(|&p| pair_val(p)).collect())
);

/// A `TaggedIdConnection(id1, id2, tag=0)`: ids as given.
pub struct Connection {
    pub id1: i64,
    pub id2: i64,
    pub tag: i64,
}

const CONNECTION_METHODS: &[Method<Connection>] = &[
    Method {
        sig: sig!("getId1" []),
        body: |c, _, _| Ok(Val::Int(c.id1)),
    },
    Method {
        sig: sig!("getId2" []),
        body: |c, _, _| Ok(Val::Int(c.id2)),
    },
    Method {
        sig: sig!("getTag" []),
        body: |c, _, _| Ok(Val::Int(c.tag)),
    },
];

native!(Connection, |s| "TaggedIdConnection", CONNECTION_METHODS);

/// A new `TaggedIdConnection` value.
pub fn connection(id1: i64, id2: i64, tag: i64) -> Val {
    Val::Obj(Obj::Native(Rc::new(Connection { id1, id2, tag })))
}

fn new_connection(a: &Args, _: &mut dyn Host) -> Ret {
    if a.has("connection") {
        let c = native::<Connection>(a.get("connection")).ok_or_else(|| {
            LsmError::arg(
                0,
                format!(
                    "TaggedIdConnection() takes ids or a TaggedIdConnection, found {}",
                    a.get("connection").type_name()
                ),
            )
        })?;
        return Ok(connection(c.id1, c.id2, c.tag));
    }
    Ok(connection(a.i64("id1"), a.i64("id2"), a.i64("tag")))
}

pub const CLASSES: &[Class] = &[
    Class {
        module: "esys.lsm",
        sig: sig!("ParticleIdPair" [req("id1", Int), req("id2", Int)]),
        new: |a, _| {
            Ok(Val::Obj(Obj::Native(Rc::new(IdPair::new(
                a.i64("id1"),
                a.i64("id2"),
            )))))
        },
    },
    Class {
        module: "esys.lsm",
        sig: sig!("ParticleIdPairSet"[opt("iterable", Any, Def::Absent)]),
        new: |a, _| {
            set_val(
                pairs_of(a.get("iterable"), "ParticleIdPairSet()")?
                    .into_iter()
                    .collect(),
            )
        },
    },
    Class {
        module: "esys.lsm",
        sig: sig!("ParticleIdPairVector"[opt("iterable", Any, Def::Absent)]),
        new: |a, _| {
            let v = pairs_of(a.get("iterable"), "ParticleIdPairVector()")?;
            Ok(Val::Obj(Obj::Native(Rc::new(IdPairVector(RefCell::new(
                v,
            ))))))
        },
    },
    Class {
        module: "esys.lsm.geometry",
        sig: sig!("TaggedIdConnection" [req("id1", Int), req("id2", Int), opt("tag", Int, Def::Int(0))] | [req("connection", Any)]),
        new: new_connection,
    },
];
