//! Signatures of the `esys.lsm` surface — ESyS-Particle 2.3.5's keywords, their positional order
//! and defaults (dossier §3, checked against the installed module) — and the binding of a call's
//! arguments against them ([`bind`] -> [`Args`]).
//!
//! ESyS's boost.python overloads that are prefixes of one another are written as one parameter
//! list with defaults; `Def::Warn` marks a default ESyS announces with its "by default scales
//! elastic stiffness" warning.

use super::Val;
use crate::math::Vec3;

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
#[derive(Debug, Clone, Copy)]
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

/// `sig!("name" [params] | [params] ...)`: a signature with one or more overloads.
#[macro_export]
macro_rules! sig {
    ($name:literal $( [ $($p:expr),* ] )|+ ) => {
        $crate::lsm::sig::Sig { name: $name, overloads: &[ $( &[ $($p),* ] ),+ ] }
    };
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

/// Arguments bound to one overload of a [`Sig`], in its parameter order.
pub struct Args {
    pub sig: &'static Sig,
    pub params: &'static [P],
    pub vals: Vec<Val>,
    /// Parameters the caller left to their defaults.
    pub omitted: Vec<bool>,
}

/// A binding failure: message, and which argument (index into the call's arguments) to point at.
pub struct BindError {
    pub msg: String,
    pub arg: Option<usize>,
}

impl Args {
    fn idx(&self, name: &str) -> usize {
        self.params
            .iter()
            .position(|p| p.name == name)
            .unwrap_or_else(|| panic!("signature {} has no parameter {name}", self.sig.name))
    }
    /// The class or method these arguments were bound for.
    pub fn name(&self) -> &'static str {
        self.sig.name
    }
    pub fn has(&self, name: &str) -> bool {
        self.params.iter().any(|p| p.name == name)
    }
    pub fn get(&self, name: &str) -> &Val {
        &self.vals[self.idx(name)]
    }
    pub fn f64(&self, name: &str) -> f64 {
        self.get(name).as_f64().expect("bound as a number")
    }
    pub fn i64(&self, name: &str) -> i64 {
        self.get(name).as_i64().expect("bound as an int")
    }
    pub fn bool(&self, name: &str) -> bool {
        self.get(name).truthy()
    }
    pub fn string(&self, name: &str) -> String {
        match self.get(name) {
            Val::Str(s) => s.to_string(),
            _ => String::new(),
        }
    }
    pub fn vec3(&self, name: &str) -> Vec3 {
        match self.get(name) {
            Val::Vec3(v) => *v,
            _ => Vec3::zeros(),
        }
    }
    /// The items of a list/tuple parameter (none if it was omitted).
    pub fn seq(&self, name: &str) -> Option<&[Val]> {
        self.get(name).items()
    }
    pub fn omitted(&self, name: &str) -> bool {
        self.omitted[self.idx(name)]
    }
}

fn type_ok(ty: Ty, v: &Val) -> bool {
    match ty {
        Ty::Str => matches!(v, Val::Str(_)),
        Ty::Float => matches!(v, Val::Int(_) | Val::Float(_)),
        Ty::Int => matches!(v, Val::Int(_)),
        Ty::Bool => matches!(v, Val::Bool(_) | Val::Int(_)),
        Ty::Vec3 => matches!(v, Val::Vec3(_)),
        Ty::BBox => matches!(v, Val::BBox(..)),
        Ty::Seq => v.items().is_some(),
        Ty::Names => matches!(v, Val::Str(_)) || v.items().is_some(),
        Ty::Any => true,
    }
}

fn ty_name(ty: Ty) -> &'static str {
    match ty {
        Ty::Str => "a string",
        Ty::Float => "a number",
        Ty::Int => "an int",
        Ty::Bool => "a bool",
        Ty::Vec3 => "a Vec3",
        Ty::BBox => "a BoundingBox",
        Ty::Seq => "a list",
        Ty::Names => "a name or a list of names",
        Ty::Any => "a value",
    }
}

/// Bind positional and keyword arguments to the first overload of `sig` that accepts them.
pub fn bind(sig: &'static Sig, pos: &[Val], kw: &[(String, Val)]) -> Result<Args, BindError> {
    let mut first_err: Option<BindError> = None;
    for params in sig.overloads {
        match bind_one(sig, params, pos, kw) {
            Ok(a) => return Ok(a),
            Err(e) => {
                if first_err.is_none() {
                    first_err = Some(e);
                }
            }
        }
    }
    let mut e = first_err.expect("a signature has at least one overload");
    if sig.overloads.len() > 1 {
        e.msg
            .push_str(&format!("; accepted forms: {}", describe(sig)));
    }
    Err(e)
}

/// Place positional and keyword arguments into the parameter slots of one overload.
fn place(
    sig: &Sig,
    params: &'static [P],
    pos: &[Val],
    kw: &[(String, Val)],
) -> Result<Vec<Option<Val>>, BindError> {
    let n = params.len();
    if pos.len() > n {
        return Err(BindError {
            msg: format!(
                "{}() takes at most {} arguments, {} given ({})",
                sig.name,
                n,
                pos.len(),
                describe(sig)
            ),
            arg: Some(n),
        });
    }
    let mut vals: Vec<Option<Val>> = vec![None; n];
    for (k, v) in pos.iter().enumerate() {
        vals[k] = Some(v.clone());
    }
    for (ki, (name, v)) in kw.iter().enumerate() {
        let Some(k) = params.iter().position(|p| p.name == name) else {
            let valid: Vec<&str> = params.iter().map(|p| p.name).collect();
            return Err(BindError {
                msg: format!(
                    "{}() got an unexpected keyword argument '{}'; valid keywords: {}",
                    sig.name,
                    name,
                    valid.join(", ")
                ),
                arg: Some(pos.len() + ki),
            });
        };
        if vals[k].is_some() {
            return Err(BindError {
                msg: format!("{}() got multiple values for argument '{}'", sig.name, name),
                arg: Some(pos.len() + ki),
            });
        }
        vals[k] = Some(v.clone());
    }
    Ok(vals)
}

fn bind_one(
    sig: &'static Sig,
    params: &'static [P],
    pos: &[Val],
    kw: &[(String, Val)],
) -> Result<Args, BindError> {
    let mut vals = place(sig, params, pos, kw)?;
    let n = params.len();
    let mut out = Vec::with_capacity(n);
    let mut omitted = Vec::with_capacity(n);
    for (k, p) in params.iter().enumerate() {
        match vals[k].take() {
            Some(v) => {
                if !type_ok(p.ty, &v) {
                    let argi = if k < pos.len() {
                        k
                    } else {
                        pos.len() + kw.iter().position(|(nm, _)| nm == p.name).unwrap_or(0)
                    };
                    return Err(BindError {
                        msg: format!(
                            "{}() argument '{}': expected {}, found {}",
                            sig.name,
                            p.name,
                            ty_name(p.ty),
                            v.type_name()
                        ),
                        arg: Some(argi),
                    });
                }
                let v = match (p.ty, v) {
                    (Ty::Float, Val::Int(i)) => Val::Float(i as f64),
                    (Ty::Bool, Val::Int(i)) => Val::Bool(i != 0),
                    (_, v) => v,
                };
                out.push(v);
                omitted.push(false);
            }
            None => {
                let d = match p.def {
                    Def::Required => {
                        return Err(BindError {
                            msg: format!(
                                "{}() missing required argument '{}' ({})",
                                sig.name,
                                p.name,
                                describe(sig)
                            ),
                            arg: None,
                        })
                    }
                    Def::Bool(b) | Def::Warn(b) => Val::Bool(b),
                    Def::Int(i) => Val::Int(i),
                    Def::Float(f) => Val::Float(f),
                    Def::Str(s) => Val::str(s),
                    Def::Absent => Val::None,
                };
                out.push(d);
                omitted.push(true);
            }
        }
    }
    Ok(Args {
        sig,
        params,
        vals: out,
        omitted,
    })
}
