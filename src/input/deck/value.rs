//! Run-time values of the deck evaluator. Native `esys.lsm` objects are [`Value::Obj`]; the
//! conversion to and from the binding layer's values is in `interp/host.rs`.

use super::ast::{FuncDef, Stmt};
use crate::error::Source;
use crate::lsm::Obj;
use crate::math::Vec3;
use std::cell::RefCell;
use std::collections::HashMap;
use std::rc::Rc;
use std::sync::Arc;

pub type Dict = Rc<RefCell<HashMap<String, Value>>>;

#[derive(Clone)]
pub enum Value {
    None,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(Rc<str>),
    List(Rc<RefCell<Vec<Value>>>),
    Tuple(Rc<Vec<Value>>),
    /// `range(start, stop, step)`, never materialised unless asked (`list(range(n))`), so that
    /// `for i in range(10**9)` costs no memory, as in Python 3.
    Range(i64, i64, i64),
    /// Insertion-ordered, like Python 3.7+ dicts.
    Dict(Rc<RefCell<Vec<(Value, Value)>>>),
    /// A module's namespace seen as a dict (`globals()`): items read and written through it are
    /// the module's global names (decks build Runnables by name: `globals()[name] = ...`).
    Namespace(Dict),
    Func(Rc<Function>),
    /// A builtin function by qualified name (`len`, `math.sqrt`).
    Builtin(&'static str),
    /// A method bound to a native receiver (`sim.run`, `"x".format`, `lst.append`).
    NativeMethod(Box<Value>, Rc<str>),
    /// A method of a user class bound to an instance.
    Method(Box<Value>, Rc<Function>),
    Class(Rc<Class>),
    Instance(Rc<Instance>),
    Module(Rc<Module>),
    /// An `esys.lsm` class (constructor), e.g. `RotFrictionPrms`, `Vec3`, `Runnable`.
    ApiClass(&'static str),
    Vec3(Vec3),
    BBox(Vec3, Vec3),
    /// A native `esys.lsm` object: an `LsmMpi`, a particle, a `*Prms`.
    Obj(Obj),
    File(Rc<RefCell<FileObj>>),
}

pub struct Function {
    pub def: Rc<FuncDef>,
    pub defaults: Vec<Option<Value>>,
    pub globals: Dict,
    pub src: Arc<Source>,
}

/// `lambda` bodies are stored as a one-statement function.
pub fn lambda_def(
    name: &str,
    params: Vec<super::ast::Param>,
    body: super::ast::Expr,
) -> Rc<FuncDef> {
    let sp = body.sp();
    Rc::new(FuncDef {
        name: name.into(),
        params,
        body: vec![Stmt::Return(Some(body), sp)],
        sp,
    })
}

pub struct Class {
    pub name: String,
    pub bases: Vec<Value>,
    pub attrs: RefCell<HashMap<String, Value>>,
}

pub struct Instance {
    pub class: Rc<Class>,
    pub attrs: RefCell<HashMap<String, Value>>,
}

pub struct Module {
    pub name: String,
    pub dict: Dict,
}

pub struct FileObj {
    pub path: std::path::PathBuf,
    /// The open writer: a buffered file, or under `esys-rs check` a sink (check writes nothing).
    pub out: Option<Box<dyn std::io::Write>>,
    pub content: Option<String>,
    /// Where a flush that fails when the object is dropped (a file the deck never closed) is
    /// reported: the interpreter's first write error, shown when the deck ends.
    pub failed: Rc<RefCell<Option<crate::error::Error>>>,
}

impl Drop for FileObj {
    fn drop(&mut self) {
        if let Some(mut w) = self.out.take() {
            if let Err(e) = w.flush() {
                let mut failed = self.failed.borrow_mut();
                if failed.is_none() {
                    *failed = Some(crate::error::Error::write(&self.path, &e));
                }
            }
        }
    }
}

impl Class {
    pub fn lookup(&self, name: &str) -> Option<Value> {
        if let Some(v) = self.attrs.borrow().get(name) {
            return Some(v.clone());
        }
        for b in &self.bases {
            if let Value::Class(c) = b {
                if let Some(v) = c.lookup(name) {
                    return Some(v);
                }
            }
        }
        None
    }
    /// Whether the class derives from the `esys.lsm` class `api`.
    pub fn derives_from(&self, api: &str) -> bool {
        self.bases.iter().any(|b| match b {
            Value::ApiClass(n) => *n == api,
            Value::Class(c) => c.derives_from(api),
            _ => false,
        })
    }
}

impl Value {
    pub fn str(s: &str) -> Value {
        Value::Str(Rc::from(s))
    }
    pub fn list(v: Vec<Value>) -> Value {
        Value::List(Rc::new(RefCell::new(v)))
    }
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::None => "NoneType",
            Value::Bool(_) => "bool",
            Value::Int(_) => "int",
            Value::Float(_) => "float",
            Value::Str(_) => "str",
            Value::List(_) => "list",
            Value::Tuple(_) => "tuple",
            Value::Range(..) => "range",
            Value::Dict(_) | Value::Namespace(_) => "dict",
            Value::Func(_) | Value::Builtin(_) => "function",
            Value::NativeMethod(..) | Value::Method(..) => "method",
            Value::Class(_) | Value::ApiClass(_) => "class",
            Value::Instance(_) => "instance",
            Value::Module(_) => "module",
            Value::Vec3(_) => "Vec3",
            Value::BBox(..) => "BoundingBox",
            Value::Obj(o) => o.type_name(),
            Value::File(_) => "file",
        }
    }
    pub fn truthy(&self) -> bool {
        match self {
            Value::None => false,
            Value::Bool(b) => *b,
            Value::Int(i) => *i != 0,
            Value::Float(f) => *f != 0.0,
            Value::Str(s) => !s.is_empty(),
            Value::List(l) => !l.borrow().is_empty(),
            Value::Tuple(t) => !t.is_empty(),
            Value::Range(a, b, s) => range_len(*a, *b, *s) > 0,
            Value::Dict(d) => !d.borrow().is_empty(),
            _ => true,
        }
    }
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Int(i) => Some(*i as f64),
            Value::Float(f) => Some(*f),
            Value::Bool(b) => Some(*b as i64 as f64),
            _ => None,
        }
    }
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            Value::Int(i) => Some(*i),
            Value::Bool(b) => Some(*b as i64),
            _ => None,
        }
    }
    /// Elements of a list or tuple.
    pub fn seq(&self) -> Option<Vec<Value>> {
        match self {
            Value::List(l) => Some(l.borrow().clone()),
            Value::Tuple(t) => Some(t.as_ref().clone()),
            // a Python 2 deck's range() is a list; one too long to make is no sequence here
            Value::Range(a, b, s) => {
                let n = range_len(*a, *b, *s);
                (n <= super::limits::MAX_ITEMS as u128)
                    .then(|| (0..n).map(|k| Value::Int(range_item(*a, *s, k))).collect())
            }
            _ => None,
        }
    }
}

/// Drop `v` without recursion. A deck can nest containers a million deep (`a = [a]` in a
/// loop), and Rust's drop of such a value recurses once per level, beyond any stack: take apart
/// every container this is the last owner of, iteratively (CPython's "trashcan" does the same).
pub fn dismantle(v: Value) {
    let mut todo = vec![v];
    while let Some(v) = todo.pop() {
        match v {
            Value::List(l) => {
                if let Ok(cell) = Rc::try_unwrap(l) {
                    todo.extend(cell.into_inner());
                }
            }
            Value::Tuple(t) => {
                if let Ok(items) = Rc::try_unwrap(t) {
                    todo.extend(items);
                }
            }
            Value::Dict(d) => {
                if let Ok(cell) = Rc::try_unwrap(d) {
                    todo.extend(cell.into_inner().into_iter().flat_map(|(k, x)| [k, x]));
                }
            }
            Value::Instance(i) => {
                if let Ok(inst) = Rc::try_unwrap(i) {
                    todo.extend(inst.attrs.into_inner().into_values());
                }
            }
            Value::NativeMethod(recv, _) | Value::Method(recv, _) => todo.push(*recv),
            _ => {}
        }
    }
}

/// Items of `range(a, b, s)` (`s != 0`), computed wide so that no bounds overflow.
pub fn range_len(a: i64, b: i64, s: i64) -> u128 {
    let (a, b, s) = (a as i128, b as i128, s as i128);
    let n = if s > 0 {
        (b - a + s - 1).div_euclid(s)
    } else {
        (a - b - s - 1).div_euclid(-s)
    };
    n.max(0) as u128
}

/// Item `k` of `range(a, b, s)` (`k` below its length, so the result fits in an i64).
pub fn range_item(a: i64, s: i64, k: u128) -> i64 {
    (a as i128 + s as i128 * k as i128) as i64
}

/// Whether `x` is an item of `range(a, b, s)`.
pub fn range_contains(a: i64, b: i64, s: i64, x: i64) -> bool {
    let d = x as i128 - a as i128;
    d % s as i128 == 0 && d / s as i128 >= 0 && ((d / s as i128) as u128) < range_len(a, b, s)
}

/// A namespace's items as dict pairs, by name (a `HashMap` keeps no insertion order; Python
/// would list them in definition order).
pub fn namespace_pairs(d: &Dict) -> Vec<(Value, Value)> {
    let mut v: Vec<(Value, Value)> = d
        .borrow()
        .iter()
        .map(|(k, v)| (Value::str(k), v.clone()))
        .collect();
    v.sort_by(|a, b| match (&a.0, &b.0) {
        (Value::Str(x), Value::Str(y)) => x.cmp(y),
        _ => std::cmp::Ordering::Equal,
    });
    v
}
