//! `repr()` and `str()` of deck values, as CPython prints them.
//!
//! A list or dict can contain itself (`a = [1]; a.append(a)`): CPython prints the inner
//! occurrence as `[...]` (`{...}` for a dict), and so does this. Nesting deeper than
//! [`MAX_VALUE_DEPTH`] is CPython's RecursionError, and a text longer than [`MAX_STR_BYTES`] a
//! MemoryError, so printing never overflows the stack or exhausts memory.

use super::interp::py_float;
use super::limits::{string_too_long, MAX_STR_BYTES, MAX_VALUE_DEPTH};
use super::value::Value;
use crate::output::fmt::g6;

/// `str(v)`: a string as itself, anything else as its repr.
pub fn to_str(v: &Value) -> Result<String, String> {
    match v {
        Value::Str(s) => Ok(s.to_string()),
        _ => repr(v),
    }
}

/// `repr(v)`.
pub fn repr(v: &Value) -> Result<String, String> {
    let mut r = Repr {
        out: String::new(),
        open: Vec::new(),
    };
    r.value(v)?;
    Ok(r.out)
}

struct Repr {
    out: String,
    /// The containers being printed, outermost first (their addresses), to spot a cycle.
    open: Vec<*const ()>,
}

impl Repr {
    fn push(&mut self, s: &str) -> Result<(), String> {
        if self.out.len() + s.len() > MAX_STR_BYTES {
            return Err(string_too_long(self.out.len() + s.len()));
        }
        self.out.push_str(s);
        Ok(())
    }

    fn value(&mut self, v: &Value) -> Result<(), String> {
        match v {
            Value::List(l) => {
                // a self-containing list borrows itself again, immutably: allowed
                let items = l.borrow();
                self.container(l.as_ptr() as *const (), "[", "]", |r| r.items(&items))
            }
            Value::Tuple(t) => {
                let t = t.clone();
                self.container(std::ptr::null(), "(", ")", |r| {
                    r.items(&t)?;
                    if t.len() == 1 {
                        r.push(",")?;
                    }
                    Ok(())
                })
            }
            Value::Namespace(d) => {
                let pairs = super::value::namespace_pairs(d);
                let pairs = Value::Dict(std::rc::Rc::new(std::cell::RefCell::new(pairs)));
                self.value(&pairs)
            }
            Value::Dict(d) => {
                let items = d.borrow();
                self.container(d.as_ptr() as *const (), "{", "}", |r| {
                    for (k, (key, x)) in items.iter().enumerate() {
                        if k > 0 {
                            r.push(", ")?;
                        }
                        r.value(key)?;
                        r.push(": ")?;
                        r.value(x)?;
                    }
                    Ok(())
                })
            }
            other => {
                let s = scalar(other);
                self.push(&s)
            }
        }
    }

    fn items(&mut self, items: &[Value]) -> Result<(), String> {
        for (k, x) in items.iter().enumerate() {
            // printing 10^7 items takes seconds: hear Ctrl-C now and then
            if k % 65536 == 65535 {
                if let Some(sig) = crate::interrupt::requested() {
                    return Err(format!("interrupted by {sig}"));
                }
            }
            if k > 0 {
                self.push(", ")?;
            }
            self.value(x)?;
        }
        Ok(())
    }

    /// A bracketed container at address `at` (null: a tuple, which cannot contain itself).
    fn container(
        &mut self,
        at: *const (),
        open: &str,
        close: &str,
        body: impl FnOnce(&mut Self) -> Result<(), String>,
    ) -> Result<(), String> {
        if !at.is_null() && self.open.contains(&at) {
            return self.push(&format!("{open}...{close}"));
        }
        if self.open.len() >= MAX_VALUE_DEPTH {
            return Err(format!("RecursionError: maximum recursion depth exceeded while getting the repr of an object (esys-rs prints at most {MAX_VALUE_DEPTH} nested lists, tuples and dicts)"));
        }
        self.open.push(at);
        self.push(open)?;
        body(self)?;
        self.push(close)?;
        self.open.pop();
        Ok(())
    }
}

/// The repr of a value that holds no other values.
fn scalar(v: &Value) -> String {
    match v {
        Value::None => "None".into(),
        Value::Bool(b) => if *b { "True" } else { "False" }.into(),
        Value::Int(i) => i.to_string(),
        Value::Float(f) => py_float(*f),
        Value::Str(s) => format!("'{s}'"),
        Value::Range(a, b, 1) => format!("range({a}, {b})"),
        Value::Range(a, b, s) => format!("range({a}, {b}, {s})"),
        // ESyS's Vec3 prints as C++ `<<` does: "x y z"
        Value::Vec3(a) => format!("{} {} {}", g6(a.x), g6(a.y), g6(a.z)),
        Value::BBox(a, b) => format!(
            "{} {} {} {} {} {}",
            g6(a.x),
            g6(a.y),
            g6(a.z),
            g6(b.x),
            g6(b.y),
            g6(b.z)
        ),
        Value::Class(c) => format!("<class '{}'>", c.name),
        Value::Instance(i) => format!("<{} object>", i.class.name),
        Value::Module(m) => format!("<module '{}'>", m.name),
        Value::ApiClass(n) => format!("<class 'esys.lsm.{n}'>"),
        Value::Func(f) => format!("<function {}>", f.def.name),
        other => format!("<{} object>", other.type_name()),
    }
}
