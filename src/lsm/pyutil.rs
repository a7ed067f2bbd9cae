//! The pure-Python helpers of `esys.lsm.util` that decks call: `getLogger()` and
//! `PathSearcher`. Measured on the installed ESyS (reference_data/esys/findings/helpers.md §2):
//! `getLogger()` takes no argument and is Python's logger `esys.lsm.util` with no handler of its
//! own, so warnings and worse reach standard error as the bare message (Python's last-resort
//! handler) and debug and info are dropped, unless `setLevel` lowers the threshold;
//! `PathSearcher(pathString=$PATH, pathDelimiter=':')` finds `dir/name` in the first directory
//! holding it. (`Process` and `ThreadedWriter` run shell command lines, which esys-rs does not do
//! from a deck, as it refuses `os.system`.)

use super::sig::{opt, req, Def, Ty::*};
use super::{Class, Host, LsmError, Method, Obj, Ret, Val};
use crate::sig;
use std::cell::Cell;
use std::rc::Rc;

/// The `esys.lsm.util` logger: its level (0, NOTSET, means the root's WARNING = 30).
pub struct Logger(Cell<i64>);

impl Logger {
    fn effective(&self) -> i64 {
        if self.0.get() == 0 {
            30
        } else {
            self.0.get()
        }
    }
}

/// Log `msg` at `level`: to standard error if the level is enabled. Arguments for `%` are not
/// taken (esys-rs's bindings do not format Python strings): the deck formats the message first.
fn log(l: &Logger, a: &super::Args, level: i64) -> Ret {
    if a.seq("args").is_some_and(|x| !x.is_empty()) {
        return Err(LsmError::call(
            "logger calls with %-arguments are not supported by esys-rs yet; format the message first ('x = %d' % x)",
        ));
    }
    if level >= l.effective() {
        let msg = match a.get("msg") {
            Val::Str(s) => s.to_string(),
            v => {
                return Err(LsmError::arg(
                    0,
                    format!(
                        "esys-rs's logger takes a message string, found {}",
                        v.type_name()
                    ),
                ))
            }
        };
        eprintln!("{msg}");
    }
    Ok(Val::None)
}

macro_rules! level {
    ($name:literal, $level:expr) => {
        Method {
            sig: sig!($name [req("msg", Any), opt("args", Seq, Def::Absent)]),
            body: |l, a, _| log(l, a, $level),
        }
    };
}

const LOGGER_METHODS: &[Method<Logger>] = &[
    level!("debug", 10),
    level!("info", 20),
    level!("warning", 30),
    level!("warn", 30),
    level!("error", 40),
    level!("exception", 40),
    level!("critical", 50),
    Method {
        sig: sig!("setLevel"[req("level", Int)]),
        body: |l, a, _| {
            l.0.set(a.i64("level"));
            Ok(Val::None)
        },
    },
    Method {
        sig: sig!("getEffectiveLevel" []),
        body: |l, _, _| Ok(Val::Int(l.effective())),
    },
    Method {
        sig: sig!("isEnabledFor"[req("level", Int)]),
        body: |l, a, _| Ok(Val::Bool(a.i64("level") >= l.effective())),
    },
];

native!(Logger, |s| "Logger", LOGGER_METHODS);

thread_local! {
    /// Python's loggers are one per name: every `getLogger()` is the same object.
    static LOGGER: Rc<Logger> = Rc::new(Logger(Cell::new(0)));
}

/// A `PathSearcher`: its directories.
pub struct PathSearcher(Vec<String>);

impl PathSearcher {
    fn find(&self, name: &str) -> String {
        self.0
            .iter()
            .map(|d| format!("{d}/{name}"))
            .find(|p| std::path::Path::new(p).exists())
            .unwrap_or_default()
    }
}

const SEARCH_METHODS: &[Method<PathSearcher>] = &[
    Method {
        sig: sig!("find"[req("fileName", Str)]),
        body: |p, a, _| Ok(Val::str(&p.find(&a.string("fileName")))),
    },
    Method {
        sig: sig!("which"[req("fileName", Str)]),
        body: |p, a, _| {
            let n = a.string("fileName");
            let f = p.find(&n);
            Ok(Val::str(if f.is_empty() { &n } else { &f }))
        },
    },
    Method {
        sig: sig!("contains"[req("fileName", Str)]),
        body: |p, a, _| Ok(Val::Bool(!p.find(&a.string("fileName")).is_empty())),
    },
];

native!(PathSearcher, |s| "PathSearcher", SEARCH_METHODS);

fn path_searcher(a: &super::Args, _: &mut dyn Host) -> Ret {
    let path = match a.get("pathString") {
        Val::Str(s) => s.to_string(),
        _ => std::env::var("PATH").unwrap_or_default(),
    };
    let delim = a.string("pathDelimiter");
    if delim.is_empty() {
        return Err(LsmError::arg(1, "ValueError: empty separator"));
    }
    Ok(Val::Obj(Obj::Native(Rc::new(PathSearcher(
        path.split(delim.as_str()).map(str::to_string).collect(),
    )))))
}

pub const CLASSES: &[Class] = &[
    Class {
        module: "esys.lsm.util",
        sig: sig!("getLogger" []),
        new: |_, _| Ok(Val::Obj(Obj::Native(LOGGER.with(|l| l.clone())))),
    },
    Class {
        module: "esys.lsm.util",
        sig: sig!("PathSearcher" [opt("pathString", Any, Def::Absent), opt("pathDelimiter", Str, Def::Str(":"))]),
        new: path_searcher,
    },
];
