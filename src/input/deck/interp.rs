//! The deck evaluator: runs the parsed Python subset, binding `esys.lsm` calls through the
//! [`crate::api`] table onto a [`Simulation`]. Anything outside the subset is an error at its
//! `file:line:col`, never silently skipped.
//!
//! Whatever the deck, the evaluator ends with such an error rather than a panic, an abort or a
//! hang: recursion, nesting, sizes and (under `check`) evaluation steps are bounded by the
//! constants of [`super::limits`], integers overflow into an error (`super::arith`), and loops
//! and calls stop on Ctrl-C/SIGTERM with an error whose message starts with `interrupted by `.

use super::arith;
use super::ast::*;
use super::limits::{self, *};
use super::repr;
use super::value::*;
use crate::api;
use crate::error::{Error, Source, Span};
use crate::interactions::registry;
use crate::math::{v3, Vec3};
use crate::model::particles::ParticleData;
use crate::output::savers::{self, Format, Saver};
use crate::sim::Simulation;
use std::cell::RefCell;
use std::collections::HashMap;
use std::io::Write as _;
use std::path::PathBuf;
use std::rc::Rc;
use std::sync::Arc;

pub enum Ctl {
    Err(Error),
    Return(Value),
    Break,
    Continue,
    Exit(i32),
}

impl From<Error> for Ctl {
    fn from(e: Error) -> Ctl {
        Ctl::Err(e)
    }
}

type R<T> = std::result::Result<T, Ctl>;

struct Frame {
    locals: Option<HashMap<String, Value>>,
    globals: Dict,
    global_names: Vec<String>,
}

pub struct Interp {
    pub deck_dir: PathBuf,
    pub argv: Vec<String>,
    pub threads_note: Option<usize>,
    modules: HashMap<String, Rc<Module>>,
    src: Vec<Arc<Source>>,
    frames: Vec<Frame>,
    runnables: Vec<(Rc<RefCell<Simulation>>, Value, bool)>,
    pub sims: Vec<Rc<RefCell<Simulation>>>,
    /// Only check: parse and bind, do not run time steps.
    pub check_only: bool,
    pub progress: bool,
    pub ran: bool,
    /// Deck function calls in flight (limit [`MAX_CALL_DEPTH`]).
    call_depth: usize,
    /// Expression evaluations in flight, across calls (limit [`MAX_EVAL_DEPTH`]).
    eval_depth: usize,
    /// Loop iterations and calls so far (check's budget, [`CHECK_STEP_BUDGET`]).
    /// Evaluation work done under check (expressions, loop iterations, calls, items built or
    /// copied): a `Cell` so the size checks, which take `&self`, can charge it.
    steps: std::cell::Cell<u64>,
    /// Below this stack address a call or an expression is a RecursionError (see
    /// [`limits::stack_floor`]); 0 until the deck starts.
    stack_floor: usize,
    /// Files the deck opened for writing: flushed, with errors reported, when the deck ends.
    files: Vec<std::rc::Weak<RefCell<FileObj>>>,
    /// Files the deck created with `open()` before any `LsmMpi` existed to record them in its
    /// `created` list: the caller removes them too if the deck fails.
    pub created_early: Vec<PathBuf>,
    /// The last call or loop iteration evaluated (its source and span), so an internal error
    /// can say where in the deck it happened.
    last_step: Option<(Arc<Source>, Sp)>,
    /// Calls and loop iterations so far (for the periodic memory check).
    ticks: u64,
    /// Under check: the files the deck wrote, in memory.
    dry: super::dryfs::DryFiles,
    /// The first write error of a file dropped unclosed (see [`FileObj`]'s drop).
    write_failed: Rc<RefCell<Option<Error>>>,
}

fn sp_span(src: &Arc<Source>, s: Sp) -> Span {
    Span::new(src, s.start, s.end)
}

impl Interp {
    pub fn new(deck_dir: PathBuf, argv: Vec<String>) -> Interp {
        Interp {
            deck_dir,
            argv,
            threads_note: None,
            modules: HashMap::new(),
            src: Vec::new(),
            frames: Vec::new(),
            runnables: Vec::new(),
            sims: Vec::new(),
            check_only: false,
            progress: false,
            ran: false,
            call_depth: 0,
            eval_depth: 0,
            steps: std::cell::Cell::new(0),
            stack_floor: 0,
            files: Vec::new(),
            write_failed: Rc::new(RefCell::new(None)),
            dry: Default::default(),
            created_early: Vec::new(),
            last_step: None,
            ticks: 0,
        }
    }

    fn err(&self, s: Sp, msg: impl Into<String>) -> Ctl {
        Ctl::Err(Error::at(
            &sp_span(self.src.last().expect("a source is active"), s),
            msg,
        ))
    }

    /// One evaluation step (a loop iteration or a call): stop on Ctrl-C/SIGTERM, and under check
    /// after [`CHECK_STEP_BUDGET`] steps. The interrupt is an error whose message starts with
    /// `interrupted by ` so the caller can tell it from a deck error.
    fn tick(&mut self, sp: Sp) -> R<()> {
        self.ticks = self.ticks.wrapping_add(1);
        if self.ticks.is_multiple_of(limits::MEMORY_CHECK_EVERY) {
            self.memory_check(0, sp)?;
        }
        if let Some(src) = self.src.last() {
            // (the source is cloned only when it changes: a tick is on every loop iteration)
            match &mut self.last_step {
                Some((s, at)) if Arc::ptr_eq(s, src) => *at = sp,
                _ => self.last_step = Some((src.clone(), sp)),
            }
        }
        if let Some(sig) = crate::interrupt::requested() {
            return Err(self.err(sp, format!("interrupted by {sig}")));
        }
        self.charge(1, sp)
    }

    /// A `MemoryError` once the process has grown past [`limits::memory_limit_bytes`].
    /// `more` is what the operation about to run will allocate.
    fn memory_check(&self, more: u64, sp: Sp) -> R<()> {
        let limit = limits::memory_limit_bytes();
        match limits::resident_bytes().map(|u| u.saturating_add(more)) {
            Some(used) if used > limit => Err(self.err(
                sp,
                format!(
                    "MemoryError: the deck has grown esys-rs to {} MiB, more than the {} MiB it may use (3/4 of the machine's memory, or half of `ulimit -v`)",
                    used >> 20,
                    limit >> 20
                ),
            )),
            _ => Ok(()),
        }
    }

    /// Under check, count `n` units of evaluation work against [`CHECK_STEP_BUDGET`]: each
    /// expression, loop iteration and call is one, and building, copying or iterating over a
    /// sequence costs its length, so neither an endless loop nor a deep expression inside one
    /// nor a huge `sorted`/`join` can keep check busy for long.
    fn charge(&self, n: usize, sp: Sp) -> R<()> {
        if self.check_only {
            let used = self.steps.get().saturating_add(n as u64);
            self.steps.set(used);
            if used > CHECK_STEP_BUDGET {
                return Err(self.err(sp, format!("check stops after {CHECK_STEP_BUDGET} evaluation steps (expressions, loop iterations, calls and items built): this deck computes longer than check allows; use `esys-rs run`")));
            }
        }
        Ok(())
    }

    /// `file:line:col` of the last call or loop iteration evaluated.
    pub fn last_location(&self) -> Option<String> {
        self.last_step
            .as_ref()
            .map(|(src, sp)| sp_span(src, *sp).location())
    }

    /// A RecursionError once the stack is within [`STACK_MARGIN_BYTES`] of its end: whatever the
    /// count limits allow, the thread's stack must not overflow.
    fn check_stack(&self, sp: Sp) -> R<()> {
        if limits::stack_here() < self.stack_floor {
            return Err(self.err(sp, "RecursionError: maximum recursion depth exceeded (the deck's thread has no stack left for deeper calls and expressions)"));
        }
        Ok(())
    }

    /// `str(v)`, with a located error for a value too deep or too large to print.
    pub fn to_str(&self, v: &Value, sp: Sp) -> R<String> {
        repr::to_str(v).map_err(|m| self.err(sp, m))
    }

    /// `repr(v)`, likewise.
    pub fn repr(&self, v: &Value, sp: Sp) -> R<String> {
        repr::repr(v).map_err(|m| self.err(sp, m))
    }

    /// Write deck output to stdout; a closed pipe is an error, not a panic.
    fn print_out(&self, s: &str, sp: Sp) -> R<()> {
        let mut o = std::io::stdout().lock();
        o.write_all(s.as_bytes())
            .map_err(|e| self.err(sp, format!("cannot write to standard output: {e}")))
    }

    /// Run a deck file as `__main__`.
    pub fn run_main(&mut self, src: Arc<Source>) -> crate::error::Result<i32> {
        self.stack_floor = limits::stack_floor();
        let stmts = super::parse(&src)?;
        let globals: Dict = Rc::new(RefCell::new(HashMap::new()));
        globals
            .borrow_mut()
            .insert("__name__".into(), Value::str("__main__"));
        self.src.push(src);
        self.frames.push(Frame {
            locals: None,
            globals,
            global_names: vec![],
        });
        let mut r = self.exec_block(&stmts);
        let _ = std::io::stdout().flush();
        let closed = self.close_files();
        if matches!(r, Ok(()) | Err(Ctl::Exit(0))) {
            if let Err(e) = closed {
                r = Err(Ctl::Err(e));
            }
        }
        // the deck's values go without a recursive drop (see `dismantle`)
        for fr in self.frames.drain(..) {
            let globals = std::mem::take(&mut *fr.globals.borrow_mut());
            globals.into_values().for_each(dismantle);
        }
        for (_, m) in self.modules.drain() {
            let globals = std::mem::take(&mut *m.dict.borrow_mut());
            globals.into_values().for_each(dismantle);
        }
        match r {
            Ok(()) => Ok(0),
            Err(Ctl::Exit(c)) => Ok(c),
            Err(Ctl::Err(e)) => Err(e),
            Err(Ctl::Return(_)) => Ok(0),
            Err(Ctl::Break) | Err(Ctl::Continue) => {
                Err(Error::msg("'break' or 'continue' outside a loop"))
            }
        }
    }

    /// Flush and close every file the deck left open (Python closes them at exit); the first
    /// failure is reported with its path and the OS reason.
    fn close_files(&mut self) -> crate::error::Result<()> {
        let mut first = Ok(());
        for f in self.files.drain(..) {
            let Some(f) = f.upgrade() else { continue };
            let mut f = f.borrow_mut();
            if let Some(mut w) = f.out.take() {
                if let Err(e) = w.flush() {
                    if first.is_ok() {
                        first = Err(Error::write(&f.path, &e));
                    }
                }
            }
        }
        match self.write_failed.borrow_mut().take() {
            Some(e) => Err(e),
            None => first,
        }
    }

    // ---------------------------------------------------------------- statements

    fn exec_block(&mut self, b: &[Stmt]) -> R<()> {
        for s in b {
            self.exec(s)?;
        }
        Ok(())
    }

    fn exec(&mut self, s: &Stmt) -> R<()> {
        match s {
            Stmt::Expr(e) => {
                self.eval(e)?;
            }
            Stmt::Assign(targets, value, _) => {
                let v = self.eval(value)?;
                for t in targets {
                    self.assign(t, v.clone())?;
                }
            }
            Stmt::AugAssign(t, op, value, sp) => {
                let cur = self.eval(t)?;
                let rhs = self.eval(value)?;
                let v = if let (Value::List(l), "+") = (&cur, *op) {
                    let extra = self.iterate(&rhs, *sp)?;
                    self.check_items("this list", l.borrow().len() + extra.len(), *sp)?;
                    l.borrow_mut().extend(extra);
                    cur.clone()
                } else {
                    self.binop(op, cur, rhs, *sp)?
                };
                self.assign(t, v)?;
            }
            Stmt::If(arms, orelse, _) => {
                for (c, body) in arms {
                    if self.eval(c)?.truthy() {
                        return self.exec_block(body);
                    }
                }
                if let Some(b) = orelse {
                    self.exec_block(b)?;
                }
            }
            Stmt::For(target, iter, body, orelse, sp) => {
                let it = self.eval(iter)?;
                let broke = self.each_item(&it, *sp, &mut |s, v| {
                    s.assign(target, v)?;
                    match s.exec_block(body) {
                        Ok(()) | Err(Ctl::Continue) => Ok(true),
                        Err(Ctl::Break) => Ok(false),
                        Err(e) => Err(e),
                    }
                })?;
                if !broke {
                    if let Some(b) = orelse {
                        self.exec_block(b)?;
                    }
                }
            }
            Stmt::While(cond, body, sp) => {
                while self.eval(cond)?.truthy() {
                    self.tick(*sp)?;
                    match self.exec_block(body) {
                        Ok(()) | Err(Ctl::Continue) => {}
                        Err(Ctl::Break) => break,
                        Err(e) => return Err(e),
                    }
                }
            }
            Stmt::Break(_) => return Err(Ctl::Break),
            Stmt::Continue(_) => return Err(Ctl::Continue),
            Stmt::Pass => {}
            Stmt::Return(v, _) => {
                let v = match v {
                    Some(e) => self.eval(e)?,
                    None => Value::None,
                };
                return Err(Ctl::Return(v));
            }
            Stmt::Def(fd) => {
                let mut defaults = Vec::new();
                for p in &fd.params {
                    defaults.push(match &p.default {
                        Some(d) => Some(self.eval(d)?),
                        None => None,
                    });
                }
                let f = Function {
                    def: fd.clone(),
                    defaults,
                    globals: self.frame().globals.clone(),
                    src: self.src.last().unwrap().clone(),
                };
                self.store(&fd.name, Value::Func(Rc::new(f)));
            }
            Stmt::Class(name, bases, body, _) => {
                let mut bs = Vec::new();
                for b in bases {
                    bs.push(self.eval(b)?);
                }
                let globals = self.frame().globals.clone();
                self.frames.push(Frame {
                    locals: Some(HashMap::new()),
                    globals,
                    global_names: vec![],
                });
                let r = self.exec_block(body);
                let fr = self.frames.pop().unwrap();
                r?;
                let cls = Class {
                    name: name.clone(),
                    bases: bs,
                    attrs: RefCell::new(fr.locals.unwrap()),
                };
                self.store(name, Value::Class(Rc::new(cls)));
            }
            Stmt::Import(..) | Stmt::FromImport(..) => self.exec_import(s)?,
            Stmt::Print(items, newline, sp) => {
                let mut parts = Vec::new();
                for e in items {
                    let v = self.eval(e)?;
                    parts.push(self.to_str(&v, *sp)?);
                }
                let mut out = parts.join(" ");
                if *newline {
                    out.push('\n');
                } else {
                    out.push(' ');
                }
                self.print_out(&out, *sp)?;
            }
            Stmt::Global(names) => {
                self.frames
                    .last_mut()
                    .unwrap()
                    .global_names
                    .extend(names.iter().cloned());
            }
            Stmt::Del(targets, sp) => {
                for t in targets {
                    match t {
                        Expr::Name(n, _) => {
                            let fr = self.frames.last_mut().unwrap();
                            match &mut fr.locals {
                                Some(l) => {
                                    l.remove(n);
                                }
                                None => {
                                    fr.globals.borrow_mut().remove(n);
                                }
                            }
                        }
                        _ => {
                            return Err(self.err(
                                *sp,
                                "unsupported Python construct: 'del' of anything but a name",
                            ))
                        }
                    }
                }
            }
            Stmt::Assert(c, m, sp) => {
                if !self.eval(c)?.truthy() {
                    let msg = match m {
                        Some(e) => {
                            let v = self.eval(e)?;
                            self.to_str(&v, *sp)?
                        }
                        None => String::new(),
                    };
                    return Err(self.err(*sp, format!("AssertionError: {msg}")));
                }
            }
            Stmt::Raise(v, sp) => return self.exec_raise(v.as_ref(), *sp),
        }
        Ok(())
    }

    /// `raise`: `SystemExit(code)` ends the deck with that status; anything else is an error.
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn exec_raise(&mut self, v: Option<&Expr>, sp: Sp) -> R<()> {
        let sp = &sp;
        let msg = match v {
            Some(e) => {
                if let Expr::Call(f, args, _) = e {
                    if let Expr::Name(n, _) = &**f {
                        if n == "SystemExit" {
                            let code = match args.first() {
                                Some(Arg::Pos(a)) => {
                                    let v = self.eval(a)?;
                                    match v {
                                        Value::Int(i) => i as i32,
                                        Value::None => 0,
                                        other => {
                                            eprintln!("{}", self.to_str(&other, *sp)?);
                                            1
                                        }
                                    }
                                }
                                _ => 0,
                            };
                            return Err(Ctl::Exit(code));
                        }
                        let parts: Vec<String> = args
                            .iter()
                            .filter_map(|a| if let Arg::Pos(x) = a { Some(x) } else { None })
                            .map(|x| self.eval(x).and_then(|v| self.to_str(&v, *sp)))
                            .collect::<R<_>>()?;
                        return Err(
                            self.err(*sp, format!("the deck raised {n}: {}", parts.join(", ")))
                        );
                    }
                }
                let v = self.eval(e)?;
                self.to_str(&v, *sp)?
            }
            None => "exception".into(),
        };
        Err(self.err(*sp, format!("the deck raised {msg}")))
    }

    /// `import m [as a]` and `from m import names`.
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn exec_import(&mut self, s: &Stmt) -> R<()> {
        match s {
            Stmt::Import(items, _) => {
                for (m, alias, sp) in items {
                    let module = self.import(m, *sp)?;
                    match alias {
                        Some(a) => self.store(a, Value::Module(module)),
                        None => {
                            let top = m.split('.').next().unwrap();
                            let v = Value::Module(self.import(top, *sp)?);
                            self.store(top, v);
                        }
                    }
                }
            }
            Stmt::FromImport(m, names, sp) => {
                if m == "__future__" {
                    return Ok(());
                }
                let module = self.import(m, *sp)?;
                for (n, alias) in names {
                    if n == "*" {
                        let all: Vec<(String, Value)> = module
                            .dict
                            .borrow()
                            .iter()
                            .filter(|(k, _)| !k.starts_with('_'))
                            .map(|(k, v)| (k.clone(), v.clone()))
                            .collect();
                        for (k, v) in all {
                            self.store(&k, v);
                        }
                    } else {
                        let v = module.dict.borrow().get(n).cloned();
                        let v = match v {
                            Some(v) => v,
                            None => match self.import(&format!("{m}.{n}"), *sp) {
                                Ok(sub) => Value::Module(sub),
                                Err(_) => {
                                    return Err(self
                                        .err(*sp, format!("cannot import name '{n}' from '{m}'")))
                                }
                            },
                        };
                        self.store(alias.as_ref().unwrap_or(n), v);
                    }
                }
            }
            _ => unreachable!("called for import statements"),
        }
        Ok(())
    }

    fn frame(&self) -> &Frame {
        self.frames.last().unwrap()
    }

    fn store(&mut self, name: &str, v: Value) {
        let fr = self.frames.last_mut().unwrap();
        let old = if fr.global_names.iter().any(|g| g == name) {
            fr.globals.borrow_mut().insert(name.into(), v)
        } else {
            match &mut fr.locals {
                Some(l) => l.insert(name.into(), v),
                None => fr.globals.borrow_mut().insert(name.into(), v),
            }
        };
        old.into_iter().for_each(dismantle);
    }

    /// Call `body` with each item of `it` (a range without materialising it), one evaluation
    /// step each; `body` returns `Ok(false)` to stop. Whether it stopped early (`break`).
    fn each_item(
        &mut self,
        it: &Value,
        sp: Sp,
        body: &mut dyn FnMut(&mut Self, Value) -> R<bool>,
    ) -> R<bool> {
        let mut next: Box<dyn FnMut(u128) -> Option<Value>> = match it {
            Value::Range(a, b, st) => {
                let (a, st, n) = (*a, *st, range_len(*a, *b, *st));
                Box::new(move |k| (k < n).then(|| Value::Int(range_item(a, st, k))))
            }
            other => {
                let items = self.iterate(other, sp)?;
                let mut items = items.into_iter();
                Box::new(move |_| items.next())
            }
        };
        let mut k = 0u128;
        while let Some(v) = next(k) {
            k += 1;
            self.tick(sp)?;
            if !body(self, v)? {
                return Ok(true);
            }
        }
        Ok(false)
    }

    fn check_items(&self, what: &str, n: usize, sp: Sp) -> R<()> {
        limits::check_items(what, n).map_err(|m| self.err(sp, m))?;
        // (a `Value` is 24 to 56 bytes; a large request is weighed against the memory left)
        if n >= 1 << 16 {
            self.memory_check(n as u64 * 32, sp)?;
        }
        Ok(())
    }

    /// [`Self::check_items`] for an operation that builds all `n` items anew (a copy, a
    /// repetition, a range made a list): its work is charged to check's budget too. (An append
    /// checks only the size: charging the whole list at each would make a loop quadratic.)
    fn check_built(&self, what: &str, n: usize, sp: Sp) -> R<()> {
        self.check_items(what, n, sp)?;
        self.charge(n.saturating_mul(limits::CHECK_ITEM_COST), sp)
    }

    fn check_str_len(&self, n: usize, sp: Sp) -> R<()> {
        limits::check_str_len(n).map_err(|m| self.err(sp, m))?;
        if n >= 1 << 20 {
            self.memory_check(n as u64, sp)?;
        }
        self.charge(n / 8, sp)
    }

    fn assign(&mut self, t: &Expr, v: Value) -> R<()> {
        match t {
            Expr::Name(n, _) => {
                self.store(n, v);
                Ok(())
            }
            Expr::Tuple(items, sp) | Expr::List(items, sp) => {
                let vals = self.iterate(&v, *sp)?;
                if vals.len() != items.len() {
                    return Err(self.err(
                        *sp,
                        format!(
                            "cannot unpack {} values into {} targets",
                            vals.len(),
                            items.len()
                        ),
                    ));
                }
                for (t, v) in items.iter().zip(vals) {
                    self.assign(t, v)?;
                }
                Ok(())
            }
            Expr::Attr(obj, name, sp) => {
                let o = self.eval(obj)?;
                match o {
                    Value::Instance(inst) => {
                        inst.attrs.borrow_mut().insert(name.clone(), v);
                        Ok(())
                    }
                    Value::Class(c) => {
                        c.attrs.borrow_mut().insert(name.clone(), v);
                        Ok(())
                    }
                    Value::Module(m) => {
                        m.dict.borrow_mut().insert(name.clone(), v);
                        Ok(())
                    }
                    other => Err(self.err(
                        *sp,
                        format!("cannot set attribute '{name}' on a {}", other.type_name()),
                    )),
                }
            }
            Expr::Subscript(obj, idx, sp) => {
                let o = self.eval(obj)?;
                let i = self.eval(idx)?;
                match o {
                    Value::List(l) => {
                        let n = l.borrow().len();
                        let k = self.index(&i, n, *sp)?;
                        l.borrow_mut()[k] = v;
                        Ok(())
                    }
                    Value::Dict(d) => {
                        let mut d = d.borrow_mut();
                        if let Some(e) = d.iter_mut().find(|(k, _)| values_eq(k, &i)) {
                            e.1 = v;
                        } else {
                            d.push((i, v));
                        }
                        Ok(())
                    }
                    other => Err(self.err(
                        *sp,
                        format!("a {} does not support item assignment", other.type_name()),
                    )),
                }
            }
            other => Err(self.err(other.sp(), "cannot assign to this expression")),
        }
    }

    // ---------------------------------------------------------------- imports

    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn import(&mut self, name: &str, sp: Sp) -> R<Rc<Module>> {
        if let Some(m) = self.modules.get(name) {
            return Ok(m.clone());
        }
        let dict: Dict = Rc::new(RefCell::new(HashMap::new()));
        let known = match name {
            "esys" => true,
            "esys.lsm" | "esys.lsm.util" | "esys.lsm.geometry" => {
                for c in api::module_classes(name) {
                    dict.borrow_mut().insert(c.into(), Value::ApiClass(c));
                }
                if name == "esys.lsm" {
                    dict.borrow_mut().insert(
                        "util".into(),
                        Value::Module(self.import("esys.lsm.util", sp)?),
                    );
                    dict.borrow_mut().insert(
                        "geometry".into(),
                        Value::Module(self.import("esys.lsm.geometry", sp)?),
                    );
                }
                true
            }
            "math" => {
                for f in MATH_FUNCS {
                    dict.borrow_mut().insert(f[5..].into(), Value::Builtin(f));
                }
                dict.borrow_mut()
                    .insert("pi".into(), Value::Float(std::f64::consts::PI));
                dict.borrow_mut()
                    .insert("e".into(), Value::Float(std::f64::consts::E));
                dict.borrow_mut()
                    .insert("inf".into(), Value::Float(f64::INFINITY));
                true
            }
            "sys" => {
                let argv: Vec<Value> = self.argv.iter().map(|a| Value::str(a)).collect();
                dict.borrow_mut().insert("argv".into(), Value::list(argv));
                dict.borrow_mut()
                    .insert("exit".into(), Value::Builtin("sys.exit"));
                true
            }
            _ => false,
        };
        if name == "esys" {
            let lsm = self.import("esys.lsm", sp)?;
            dict.borrow_mut().insert("lsm".into(), Value::Module(lsm));
        }
        if known {
            let m = Rc::new(Module {
                name: name.into(),
                dict,
            });
            self.modules.insert(name.into(), m.clone());
            return Ok(m);
        }
        // the deck's own helper module, from its folder
        let path = self.deck_dir.join(format!("{}.py", name.replace('.', "/")));
        if !path.exists() {
            return Err(self.err(
                sp,
                format!(
                    "cannot import '{name}': esys-rs provides esys.lsm, esys.lsm.util, esys.lsm.geometry, math and sys, and no '{}' exists beside the deck",
                    path.file_name().unwrap().to_string_lossy()
                ),
            ));
        }
        let src = Source::read(&path)?;
        let stmts = super::parse(&src)?;
        dict.borrow_mut()
            .insert("__name__".into(), Value::str(name));
        let m = Rc::new(Module {
            name: name.into(),
            dict: dict.clone(),
        });
        self.modules.insert(name.into(), m.clone());
        self.src.push(src);
        self.frames.push(Frame {
            locals: None,
            globals: dict,
            global_names: vec![],
        });
        let r = self.exec_block(&stmts);
        self.frames.pop();
        self.src.pop();
        r?;
        Ok(m)
    }

    // ---------------------------------------------------------------- expressions

    fn lookup(&self, n: &str, sp: Sp) -> R<Value> {
        let fr = self.frame();
        if let Some(l) = &fr.locals {
            if let Some(v) = l.get(n) {
                return Ok(v.clone());
            }
        }
        if let Some(v) = fr.globals.borrow().get(n) {
            return Ok(v.clone());
        }
        match n {
            "None" => return Ok(Value::None),
            "True" => return Ok(Value::Bool(true)),
            "False" => return Ok(Value::Bool(false)),
            _ => {}
        }
        if let Some(b) = BUILTINS.iter().find(|b| **b == n) {
            return Ok(Value::Builtin(b));
        }
        Err(self.err(sp, format!("name '{n}' is not defined")))
    }

    /// Evaluate `e`, counted against [`MAX_EVAL_DEPTH`] so the evaluator's stack stays bounded.
    fn eval(&mut self, e: &Expr) -> R<Value> {
        if self.eval_depth >= MAX_EVAL_DEPTH {
            return Err(self.err(e.sp(), format!("RecursionError: maximum recursion depth exceeded (esys-rs evaluates at most {MAX_EVAL_DEPTH} nested expressions and calls)")));
        }
        self.check_stack(e.sp())?;
        self.charge(1, e.sp())?;
        self.eval_depth += 1;
        let r = self.eval_inner(e);
        self.eval_depth -= 1;
        r
    }

    fn eval_inner(&mut self, e: &Expr) -> R<Value> {
        Ok(match e {
            Expr::Name(n, sp) => self.lookup(n, *sp)?,
            Expr::Int(i, _) => Value::Int(*i),
            Expr::Float(f, _) => Value::Float(*f),
            Expr::Str(s, _) => Value::str(s),
            Expr::List(items, sp) => {
                self.charge(items.len() * limits::CHECK_ITEM_COST, *sp)?;
                let v = items.iter().map(|x| self.eval(x)).collect::<R<Vec<_>>>()?;
                Value::list(v)
            }
            Expr::Tuple(items, sp) => {
                self.charge(items.len() * limits::CHECK_ITEM_COST, *sp)?;
                let v = items.iter().map(|x| self.eval(x)).collect::<R<Vec<_>>>()?;
                Value::Tuple(Rc::new(v))
            }
            Expr::Dict(items, sp) => {
                self.charge(items.len() * limits::CHECK_ITEM_COST, *sp)?;
                let mut v = Vec::new();
                for (k, x) in items {
                    v.push((self.eval(k)?, self.eval(x)?));
                }
                Value::Dict(Rc::new(RefCell::new(v)))
            }
            Expr::Attr(obj, name, sp) => {
                let o = self.eval(obj)?;
                self.getattr(o, name, *sp)?
            }
            Expr::Subscript(obj, idx, sp) => {
                let o = self.eval(obj)?;
                if let Expr::Slice(lo, hi, step, _) = &**idx {
                    let lo = lo.as_ref().map(|x| self.eval(x)).transpose()?;
                    let hi = hi.as_ref().map(|x| self.eval(x)).transpose()?;
                    let st = step.as_ref().map(|x| self.eval(x)).transpose()?;
                    return self.slice(o, lo, hi, st, *sp);
                }
                let i = self.eval(idx)?;
                self.subscript(o, i, *sp)?
            }
            Expr::Slice(_, _, _, sp) => {
                return Err(self.err(*sp, "a slice is only allowed inside [...]"))
            }
            Expr::Call(f, args, sp) => self.eval_call(f, args, *sp)?,
            Expr::Unary(op, x, sp) => {
                let v = self.eval(x)?;
                match (*op, v) {
                    ("not", v) => Value::Bool(!v.truthy()),
                    ("-", Value::Int(i)) => {
                        Value::Int(arith::int_neg(i).map_err(|m| self.err(*sp, m))?)
                    }
                    ("-", Value::Float(f)) => Value::Float(-f),
                    ("-", Value::Bool(b)) => Value::Int(-(b as i64)),
                    ("-", Value::Vec3(a)) => Value::Vec3(-a),
                    ("+", v @ (Value::Int(_) | Value::Float(_))) => v,
                    ("~", Value::Int(i)) => Value::Int(!i),
                    (op, v) => {
                        return Err(self.err(
                            *sp,
                            format!("bad operand type for unary {op}: {}", v.type_name()),
                        ))
                    }
                }
            }
            Expr::Binary(op, a, b, sp) => {
                let x = self.eval(a)?;
                let y = self.eval(b)?;
                self.binop(op, x, y, *sp)?
            }
            Expr::Compare(first, rest, sp) => {
                let mut left = self.eval(first)?;
                for (op, e) in rest {
                    let right = self.eval(e)?;
                    if !self.compare(op, &left, &right, *sp)? {
                        return Ok(Value::Bool(false));
                    }
                    left = right;
                }
                Value::Bool(true)
            }
            Expr::And(a, b, _) => {
                let x = self.eval(a)?;
                if !x.truthy() {
                    x
                } else {
                    self.eval(b)?
                }
            }
            Expr::Or(a, b, _) => {
                let x = self.eval(a)?;
                if x.truthy() {
                    x
                } else {
                    self.eval(b)?
                }
            }
            Expr::IfExp(c, a, b, _) => {
                if self.eval(c)?.truthy() {
                    self.eval(a)?
                } else {
                    self.eval(b)?
                }
            }
            Expr::ListComp(elt, target, iter, cond, sp) => {
                self.list_comp(elt, target, iter, cond.as_deref(), *sp)?
            }
            Expr::Lambda(params, body, _) => self.lambda(params, body)?,
        })
    }

    /// A call: the callee, then the arguments left to right (`*seq` and `**dict` spread).
    fn eval_call(&mut self, f: &Expr, args: &Vec<Arg>, sp: Sp) -> R<Value> {
        let sp = &sp;
        let fv = self.eval(f)?;
        let mut pos = Vec::new();
        let mut kw = Vec::new();
        for a in args {
            match a {
                Arg::Pos(x) => pos.push(self.eval(x)?),
                Arg::Kw(n, x, _) => kw.push((n.clone(), self.eval(x)?)),
                Arg::Star(x) => {
                    let v = self.eval(x)?;
                    pos.extend(self.iterate(&v, *sp)?);
                }
                Arg::StarStar(x) => {
                    let v = self.eval(x)?;
                    match v {
                        Value::Dict(d) => {
                            for (k, v) in d.borrow().iter() {
                                kw.push((self.to_str(k, *sp)?, v.clone()));
                            }
                        }
                        _ => return Err(self.err(*sp, "** needs a dict")),
                    }
                }
            }
        }
        self.call_at(fv, pos, kw, *sp, Some(args))
    }

    /// `[elt for target in iter if cond]`.
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn list_comp(
        &mut self,
        elt: &Expr,
        target: &Expr,
        iter: &Expr,
        cond: Option<&Expr>,
        sp: Sp,
    ) -> R<Value> {
        let sp = &sp;
        let it = self.eval(iter)?;
        let mut out = Vec::new();
        self.each_item(&it, *sp, &mut |s, v| {
            s.assign(target, v)?;
            if let Some(c) = cond {
                if !s.eval(c)?.truthy() {
                    return Ok(true);
                }
            }
            s.check_items("this list comprehension", out.len() + 1, *sp)?;
            out.push(s.eval(elt)?);
            Ok(true)
        })?;
        Ok(Value::list(out))
    }

    /// `lambda params: body`, its defaults evaluated now.
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn lambda(&mut self, params: &[Param], body: &Expr) -> R<Value> {
        let def = lambda_def("<lambda>", params.to_vec(), body.clone());
        let mut defaults = Vec::new();
        for p in &def.params {
            defaults.push(match &p.default {
                Some(d) => Some(self.eval(d)?),
                None => None,
            });
        }
        Ok(Value::Func(Rc::new(Function {
            def,
            defaults,
            globals: self.frame().globals.clone(),
            src: self.src.last().unwrap().clone(),
        })))
    }

    fn index(&self, i: &Value, n: usize, sp: Sp) -> R<usize> {
        let Some(k) = i.as_i64() else {
            return Err(self.err(
                sp,
                format!("indices must be integers, found {}", i.type_name()),
            ));
        };
        let k2 = if k < 0 { k + n as i64 } else { k };
        if k2 < 0 || k2 as usize >= n {
            return Err(self.err(sp, format!("index {k} out of range (length {n})")));
        }
        Ok(k2 as usize)
    }

    fn subscript(&mut self, o: Value, i: Value, sp: Sp) -> R<Value> {
        match &o {
            Value::List(l) => {
                let l = l.borrow();
                let k = self.index(&i, l.len(), sp)?;
                Ok(l[k].clone())
            }
            Value::Tuple(t) => {
                let k = self.index(&i, t.len(), sp)?;
                Ok(t[k].clone())
            }
            Value::Str(s) => {
                let c: Vec<char> = s.chars().collect();
                let k = self.index(&i, c.len(), sp)?;
                Ok(Value::str(&c[k].to_string()))
            }
            Value::Vec3(v) => {
                let k = self.index(&i, 3, sp)?;
                Ok(Value::Float(v[k]))
            }
            Value::Range(a, b, st) => {
                let n = range_len(*a, *b, *st);
                let n = usize::try_from(n)
                    .map_err(|_| self.err(sp, "OverflowError: range too large to index"))?;
                let k = self.index(&i, n, sp)?;
                Ok(Value::Int(range_item(*a, *st, k as u128)))
            }
            Value::Dict(d) => d
                .borrow()
                .iter()
                .find(|(k, _)| values_eq(k, &i))
                .map(|(_, v)| v.clone())
                .ok_or_else(|| match self.repr(&i, sp) {
                    Ok(k) => self.err(sp, format!("KeyError: {k}")),
                    Err(e) => e,
                }),
            _ => Err(self.err(sp, format!("a {} is not subscriptable", o.type_name()))),
        }
    }

    fn slice(
        &mut self,
        o: Value,
        lo: Option<Value>,
        hi: Option<Value>,
        st: Option<Value>,
        sp: Sp,
    ) -> R<Value> {
        let items: Vec<Value> = match &o {
            Value::List(l) => l.borrow().clone(),
            Value::Tuple(t) => t.as_ref().clone(),
            Value::Str(s) => s.chars().map(|c| Value::str(&c.to_string())).collect(),
            Value::Range(..) => self.iterate(&o, sp)?,
            _ => return Err(self.err(sp, format!("a {} cannot be sliced", o.type_name()))),
        };
        let n = items.len() as i64;
        let step = match st {
            None | Some(Value::None) => 1,
            Some(v) => v.as_i64().ok_or_else(|| {
                self.err(
                    sp,
                    format!(
                        "slice indices must be integers or None, found {}",
                        v.type_name()
                    ),
                )
            })?,
        };
        if step == 0 {
            return Err(self.err(sp, "slice step cannot be zero"));
        }
        let norm = |v: Option<Value>, d: i64| -> i64 {
            match v.and_then(|x| x.as_i64()) {
                Some(k) if k < 0 => (k + n).max(if step > 0 { 0 } else { -1 }),
                Some(k) => k.min(if step > 0 { n } else { n - 1 }),
                None => d,
            }
        };
        let (a, b) = if step > 0 {
            (norm(lo, 0), norm(hi, n))
        } else {
            (norm(lo, n - 1), norm(hi, -1))
        };
        let mut out = Vec::new();
        let mut k = a;
        while (step > 0 && k < b) || (step < 0 && k > b) {
            out.push(items[k as usize].clone());
            // a step beyond the bounds ends the slice (an overflowing add would wrap into them)
            let Some(next) = k.checked_add(step) else {
                break;
            };
            k = next;
        }
        Ok(match o {
            Value::List(_) | Value::Range(..) => Value::list(out),
            Value::Tuple(_) => Value::Tuple(Rc::new(out)),
            _ => Value::str(
                &out.iter()
                    .map(|v| self.to_str(v, sp))
                    .collect::<R<String>>()?,
            ),
        })
    }

    pub fn iterate(&mut self, v: &Value, sp: Sp) -> R<Vec<Value>> {
        // copying a container's items is check work (a range is charged when it is built)
        let copied = match v {
            Value::List(l) => l.borrow().len(),
            Value::Tuple(t) => t.len(),
            Value::Str(s) => s.len(),
            Value::Dict(d) => d.borrow().len(),
            _ => 0,
        };
        self.charge(copied.saturating_mul(limits::CHECK_ITEM_COST), sp)?;
        match v {
            Value::List(l) => Ok(l.borrow().clone()),
            Value::Tuple(t) => Ok(t.as_ref().clone()),
            Value::Str(s) => Ok(s.chars().map(|c| Value::str(&c.to_string())).collect()),
            Value::Dict(d) => Ok(d.borrow().iter().map(|(k, _)| k.clone()).collect()),
            Value::Range(a, b, st) => {
                let n = range_len(*a, *b, *st);
                self.check_built(
                    "the list made from this range",
                    n.min(usize::MAX as u128) as usize,
                    sp,
                )?;
                Ok((0..n).map(|k| Value::Int(range_item(*a, *st, k))).collect())
            }
            Value::Vec3(a) => Ok(vec![
                Value::Float(a.x),
                Value::Float(a.y),
                Value::Float(a.z),
            ]),
            _ => Err(self.err(sp, format!("a {} is not iterable", v.type_name()))),
        }
    }

    fn compare(&self, op: &str, a: &Value, b: &Value, sp: Sp) -> R<bool> {
        use std::cmp::Ordering;
        match op {
            "==" => Ok(values_eq(a, b)),
            "!=" => Ok(!values_eq(a, b)),
            "is" => Ok(matches!((a, b), (Value::None, Value::None))
                || values_eq(a, b) && matches!(a, Value::Bool(_) | Value::None)),
            "is not" => Ok(!(matches!((a, b), (Value::None, Value::None))
                || values_eq(a, b) && matches!(a, Value::Bool(_) | Value::None))),
            "in" | "not in" => {
                let found = match b {
                    Value::Str(s) => match a {
                        Value::Str(x) => s.contains(&**x),
                        _ => false,
                    },
                    Value::Dict(d) => d.borrow().iter().any(|(k, _)| values_eq(k, a)),
                    Value::Range(lo, hi, st) => {
                        let x = match a {
                            Value::Float(f) => {
                                arith::float_to_int(*f).ok().filter(|&i| i as f64 == *f)
                            }
                            other => other.as_i64(),
                        };
                        x.is_some_and(|x| range_contains(*lo, *hi, *st, x))
                    }
                    other => other
                        .seq()
                        .map(|s| s.iter().any(|x| values_eq(x, a)))
                        .unwrap_or(false),
                };
                Ok(if op == "in" { found } else { !found })
            }
            _ => {
                let Some(o) = order(a, b) else {
                    return Err(self.err(
                        sp,
                        format!(
                            "'{op}' not supported between {} and {}",
                            a.type_name(),
                            b.type_name()
                        ),
                    ));
                };
                Ok(match op {
                    "<" => o == Ordering::Less,
                    ">" => o == Ordering::Greater,
                    "<=" => o != Ordering::Greater,
                    ">=" => o != Ordering::Less,
                    _ => unreachable!(),
                })
            }
        }
    }

    fn binop(&mut self, op: &str, a: Value, b: Value, sp: Sp) -> R<Value> {
        use Value::*;
        let bad = |s: &Self, a: &Value, b: &Value| {
            s.err(
                sp,
                format!(
                    "unsupported operand types for {op}: {} and {}",
                    a.type_name(),
                    b.type_name()
                ),
            )
        };
        let num = |r: Option<std::result::Result<Value, String>>| match r {
            Some(r) => r.map_err(|m| self.err(sp, m)),
            Option::None => Err(bad(self, &a, &b)),
        };
        Ok(match (op, &a, &b) {
            ("%", Str(f), _) => Value::str(&self.percent_format(f, &b, sp)?),
            ("+", Str(x), Str(y)) => {
                self.check_str_len(x.len() + y.len(), sp)?;
                Value::str(&format!("{x}{y}"))
            }
            ("*", Str(x), Int(n)) | ("*", Int(n), Str(x)) => {
                let n = (*n).max(0) as usize;
                self.check_str_len(x.len().saturating_mul(n), sp)?;
                Value::str(&x.repeat(n))
            }
            ("+", List(x), List(y)) => {
                self.check_built("this list", x.borrow().len() + y.borrow().len(), sp)?;
                let mut v = x.borrow().clone();
                v.extend(y.borrow().iter().cloned());
                Value::list(v)
            }
            ("+", Tuple(x), Tuple(y)) => {
                self.check_built("this tuple", x.len() + y.len(), sp)?;
                let mut v = x.as_ref().clone();
                v.extend(y.iter().cloned());
                Tuple(Rc::new(v))
            }
            ("*", List(x), Int(n)) | ("*", Int(n), List(x)) => {
                let n = (*n).max(0) as usize;
                let base = x.borrow().clone();
                self.check_built("this list", base.len().saturating_mul(n), sp)?;
                let mut v = Vec::with_capacity(base.len() * n);
                for _ in 0..n {
                    v.extend(base.iter().cloned());
                }
                Value::list(v)
            }
            ("+", Vec3(x), Vec3(y)) => Vec3(x + y),
            ("-", Vec3(x), Vec3(y)) => Vec3(x - y),
            ("*", Vec3(x), _) if b.as_f64().is_some() => Vec3(x * b.as_f64().unwrap()),
            ("*", _, Vec3(y)) if a.as_f64().is_some() => Vec3(y * a.as_f64().unwrap()),
            ("/", Vec3(x), _) if b.as_f64().is_some() => Vec3(x / b.as_f64().unwrap()),
            _ => {
                let (ia, ib) = (
                    a.as_i64().filter(|_| !matches!(a, Float(_))),
                    b.as_i64().filter(|_| !matches!(b, Float(_))),
                );
                if let (Some(x), Some(y)) = (ia, ib) {
                    num(arith::int_binop(op, x, y))?
                } else if let (Some(x), Some(y)) = (a.as_f64(), b.as_f64()) {
                    num(arith::float_binop(op, x, y))?
                } else {
                    return Err(bad(self, &a, &b));
                }
            }
        })
    }

    // ---------------------------------------------------------------- strings

    /// printf-style `%` formatting (`%d %i %f %e %g %s %r %x %%` with flags, width, precision).
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn percent_format(&self, f: &str, args: &Value, sp: Sp) -> R<String> {
        let items: Vec<Value> = match args {
            Value::Tuple(t) => t.as_ref().clone(),
            other => vec![other.clone()],
        };
        let mut it = items.into_iter();
        let mut out = String::new();
        let cs: Vec<char> = f.chars().collect();
        let mut k = 0;
        while k < cs.len() {
            if cs[k] != '%' {
                out.push(cs[k]);
                k += 1;
                continue;
            }
            k += 1;
            let mut flags = String::new();
            while k < cs.len() && "-+ 0#".contains(cs[k]) {
                flags.push(cs[k]);
                k += 1;
            }
            let w = self.format_number(&cs, &mut k, "width", sp)?;
            let mut prec: Option<usize> = None;
            if k < cs.len() && cs[k] == '.' {
                k += 1;
                prec = Some(self.format_number(&cs, &mut k, "precision", sp)?);
            }
            let Some(&conv) = cs.get(k) else {
                return Err(self.err(sp, "incomplete format"));
            };
            k += 1;
            if conv == '%' {
                out.push('%');
                continue;
            }
            let v = it
                .next()
                .ok_or_else(|| self.err(sp, "not enough arguments for format string"))?;
            let num = |s: &Self| {
                v.as_f64().ok_or_else(|| {
                    s.err(
                        sp,
                        format!(
                            "%{conv} format: a number is required, not {}",
                            v.type_name()
                        ),
                    )
                })
            };
            let body = match conv {
                'd' | 'i' | 'u' => {
                    let i = match &v {
                        Value::Int(i) => *i,
                        _ => arith::float_to_int(num(self)?).map_err(|m| self.err(sp, m))?,
                    };
                    if flags.contains('+') && i >= 0 {
                        format!("+{i}")
                    } else {
                        i.to_string()
                    }
                }
                'x' => {
                    let i = match &v {
                        Value::Int(i) => *i,
                        _ => arith::float_to_int(num(self)?).map_err(|m| self.err(sp, m))?,
                    };
                    // Python prints the sign and the magnitude: '%x' % -255 is '-ff'
                    let mag = format!("{:x}", i.unsigned_abs());
                    if i < 0 {
                        format!("-{mag}")
                    } else {
                        mag
                    }
                }
                'f' | 'F' => {
                    let s = format!("{:.*}", prec.unwrap_or(6), num(self)?);
                    if flags.contains('+') && !s.starts_with('-') {
                        format!("+{s}")
                    } else {
                        s
                    }
                }
                'e' | 'E' => {
                    let s = crate::output::fmt::fmt_e(num(self)?, prec.unwrap_or(6));
                    if conv == 'E' {
                        s.to_uppercase()
                    } else {
                        s
                    }
                }
                'g' | 'G' => crate::output::fmt::fmt_g(num(self)?, prec.unwrap_or(6)),
                's' => {
                    let s = self.to_str(&v, sp)?;
                    match prec {
                        Some(p) => s.chars().take(p).collect(),
                        None => s,
                    }
                }
                'r' => self.repr(&v, sp)?,
                c => return Err(self.err(sp, format!("unsupported format character '{c}'"))),
            };
            let len = body.chars().count();
            if len < w {
                if flags.contains('-') {
                    out.push_str(&body);
                    out.push_str(&" ".repeat(w - len));
                } else if flags.contains('0') && conv != 's' {
                    let (sign, digits) = if body.starts_with(['-', '+']) {
                        body.split_at(1)
                    } else {
                        ("", body.as_str())
                    };
                    out.push_str(sign);
                    out.push_str(&"0".repeat(w - len));
                    out.push_str(digits);
                } else {
                    out.push_str(&" ".repeat(w - len));
                    out.push_str(&body);
                }
            } else {
                out.push_str(&body);
            }
            self.check_str_len(out.len(), sp)?;
        }
        if it.next().is_some() {
            return Err(self.err(sp, "not all arguments converted during string formatting"));
        }
        Ok(out)
    }

    /// The digits of a `%` field's width or precision at `cs[*k..]` (none: 0), at most
    /// [`MAX_FORMAT_WIDTH`]: `'%.65536f'` would otherwise build a 64 KiB string per value, and
    /// `'%999999999d'` a gigabyte.
    fn format_number(&self, cs: &[char], k: &mut usize, what: &str, sp: Sp) -> R<usize> {
        let start = *k;
        while *k < cs.len() && cs[*k].is_ascii_digit() {
            *k += 1;
        }
        let digits: String = cs[start..*k].iter().collect();
        match digits.parse::<usize>() {
            Err(_) if digits.is_empty() => Ok(0),
            Ok(n) if n <= MAX_FORMAT_WIDTH => Ok(n),
            _ => Err(self.err(
                sp,
                format!("format {what} {digits} is too large: esys-rs allows at most {MAX_FORMAT_WIDTH}"),
            )),
        }
    }

    /// `str.format`: `{}`, `{0}`, `{name}`, with `:spec` of the printf kinds.
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn str_format(&self, f: &str, pos: &[Value], kw: &[(String, Value)], sp: Sp) -> R<String> {
        let mut out = String::new();
        let cs: Vec<char> = f.chars().collect();
        let mut k = 0;
        let mut auto = 0;
        while k < cs.len() {
            match cs[k] {
                '{' if cs.get(k + 1) == Some(&'{') => {
                    out.push('{');
                    k += 2;
                }
                '}' if cs.get(k + 1) == Some(&'}') => {
                    out.push('}');
                    k += 2;
                }
                '{' => {
                    let end = cs[k..]
                        .iter()
                        .position(|&c| c == '}')
                        .ok_or_else(|| self.err(sp, "unmatched '{' in format string"))?
                        + k;
                    let field: String = cs[k + 1..end].iter().collect();
                    let (name, spec) = field.split_once(':').unwrap_or((&field, ""));
                    let v = if name.is_empty() {
                        auto += 1;
                        pos.get(auto - 1).cloned()
                    } else if let Ok(i) = name.parse::<usize>() {
                        pos.get(i).cloned()
                    } else {
                        kw.iter().find(|(n, _)| n == name).map(|(_, v)| v.clone())
                    }
                    .ok_or_else(|| {
                        self.err(
                            sp,
                            format!("format field '{{{field}}}' has no matching argument"),
                        )
                    })?;
                    if spec.is_empty() {
                        out.push_str(&self.to_str(&v, sp)?);
                    } else {
                        let pf = format!("%{}", spec.replace('>', ""));
                        out.push_str(&self.percent_format(&pf, &v, sp)?);
                    }
                    k = end + 1;
                    self.check_str_len(out.len(), sp)?;
                }
                c => {
                    out.push(c);
                    k += 1;
                }
            }
        }
        Ok(out)
    }

    // ---------------------------------------------------------------- attributes and calls

    fn getattr(&mut self, o: Value, name: &str, sp: Sp) -> R<Value> {
        match &o {
            Value::Module(m) => {
                if let Some(v) = m.dict.borrow().get(name) {
                    return Ok(v.clone());
                }
                if m.name.starts_with("esys") {
                    let what = format!("{}.{name}", m.name);
                    let in_esys = crate::census::has(&m.name, name);
                    return Err(self.err(sp, crate::census::missing(&what, in_esys)));
                }
                Err(self.err(
                    sp,
                    format!("module '{}' has no attribute '{}'", m.name, name),
                ))
            }
            Value::Instance(inst) => {
                if let Some(v) = inst.attrs.borrow().get(name) {
                    return Ok(v.clone());
                }
                match inst.class.lookup(name) {
                    Some(Value::Func(f)) => Ok(Value::Method(Box::new(o.clone()), f)),
                    Some(v) => Ok(v),
                    None => Err(self.err(
                        sp,
                        format!("'{}' object has no attribute '{}'", inst.class.name, name),
                    )),
                }
            }
            Value::Class(c) => c.lookup(name).ok_or_else(|| {
                self.err(
                    sp,
                    format!("class '{}' has no attribute '{}'", c.name, name),
                )
            }),
            Value::ApiClass("Runnable") if name == "__init__" => {
                Ok(Value::NativeMethod(Box::new(o.clone()), Rc::from(name)))
            }
            Value::Sim(_) => {
                if api::lsmmpi_method(name).is_none() {
                    let in_esys = crate::census::has_method("LsmMpi", name);
                    let what = format!("LsmMpi.{name}()");
                    return Err(self.err(sp, crate::census::missing(&what, in_esys)));
                }
                Ok(Value::NativeMethod(Box::new(o.clone()), Rc::from(name)))
            }
            Value::Str(_)
            | Value::List(_)
            | Value::Dict(_)
            | Value::Vec3(_)
            | Value::BBox(..)
            | Value::Particle(..)
            | Value::File(_)
            | Value::Prms(_)
            | Value::Tuple(_) => Ok(Value::NativeMethod(Box::new(o.clone()), Rc::from(name))),
            _ => Err(self.err(
                sp,
                format!("a {} has no attribute '{}'", o.type_name(), name),
            )),
        }
    }

    pub fn call(
        &mut self,
        f: Value,
        pos: Vec<Value>,
        kw: Vec<(String, Value)>,
        sp: Sp,
    ) -> R<Value> {
        self.call_at(f, pos, kw, sp, None)
    }

    fn call_at(
        &mut self,
        f: Value,
        pos: Vec<Value>,
        kw: Vec<(String, Value)>,
        sp: Sp,
        args: Option<&Vec<Arg>>,
    ) -> R<Value> {
        // point binding errors at the offending argument where we can
        let arg_sp = |k: Option<usize>| -> Sp {
            match (k, args) {
                (Some(k), Some(a)) if k < a.len() => match &a[k] {
                    Arg::Pos(e) | Arg::Star(e) | Arg::StarStar(e) => e.sp(),
                    Arg::Kw(_, _, s) => *s,
                },
                _ => sp,
            }
        };
        match f {
            Value::Func(func) => self.call_function(&func, None, pos, kw, sp),
            Value::Method(recv, func) => self.call_function(&func, Some(*recv), pos, kw, sp),
            Value::Class(c) => {
                let inst = Value::Instance(Rc::new(Instance {
                    class: c.clone(),
                    attrs: RefCell::new(HashMap::new()),
                }));
                if let Some(Value::Func(init)) = c.lookup("__init__") {
                    self.call_function(&init, Some(inst.clone()), pos, kw, sp)?;
                }
                Ok(inst)
            }
            Value::Builtin(name) => self.builtin(name, pos, kw, sp),
            Value::ApiClass(name) => {
                if name == "Runnable" {
                    return Ok(Value::None);
                }
                let Some((_, sig)) = api::class(name) else {
                    return Err(self.err(sp, format!("{name} is part of ESyS-Particle 2.3.5 but not implemented in esys-rs yet")));
                };
                let a = bind(sig, &pos, &kw).map_err(|e| self.err(arg_sp(e.arg), e.msg))?;
                self.construct(name, a, sp)
            }
            Value::NativeMethod(recv, name) => {
                self.native_method(*recv, &name, pos, kw, sp, &arg_sp, args)
            }
            other => Err(self.err(sp, format!("a {} is not callable", other.type_name()))),
        }
    }

    fn call_function(
        &mut self,
        f: &Rc<Function>,
        recv: Option<Value>,
        pos: Vec<Value>,
        kw: Vec<(String, Value)>,
        sp: Sp,
    ) -> R<Value> {
        let mut args: Vec<Value> = Vec::new();
        if let Some(r) = recv {
            args.push(r);
        }
        args.extend(pos);
        let mut locals = HashMap::new();
        let params = &f.def.params;
        let mut k = 0;
        for (pi, p) in params.iter().enumerate() {
            if p.star {
                locals.insert(
                    p.name.clone(),
                    Value::Tuple(Rc::new(args[k.min(args.len())..].to_vec())),
                );
                k = args.len();
                continue;
            }
            if p.starstar {
                continue;
            }
            if k < args.len() {
                locals.insert(p.name.clone(), args[k].clone());
                k += 1;
            } else if let Some((_, v)) = kw.iter().find(|(n, _)| *n == p.name) {
                locals.insert(p.name.clone(), v.clone());
            } else if let Some(Some(d)) = f.defaults.get(pi) {
                locals.insert(p.name.clone(), d.clone());
            } else {
                return Err(self.err(
                    sp,
                    format!("{}() missing required argument '{}'", f.def.name, p.name),
                ));
            }
        }
        if k < args.len() {
            return Err(self.err(
                sp,
                format!(
                    "{}() takes {} positional arguments but {} were given",
                    f.def.name,
                    params.len(),
                    args.len()
                ),
            ));
        }
        for (n, _) in &kw {
            if !params.iter().any(|p| &p.name == n) && !params.iter().any(|p| p.starstar) {
                return Err(self.err(
                    sp,
                    format!(
                        "{}() got an unexpected keyword argument '{}'",
                        f.def.name, n
                    ),
                ));
            }
        }
        self.check_stack(sp)?;
        if self.call_depth >= MAX_CALL_DEPTH {
            return Err(self.err(sp, format!("RecursionError: maximum recursion depth exceeded ({MAX_CALL_DEPTH} nested calls, as CPython's default limit)")));
        }
        self.tick(sp)?;
        self.src.push(f.src.clone());
        self.frames.push(Frame {
            locals: Some(locals),
            globals: f.globals.clone(),
            global_names: vec![],
        });
        self.call_depth += 1;
        let r = self.exec_block(&f.def.body);
        self.call_depth -= 1;
        if let Some(fr) = self.frames.pop() {
            fr.locals
                .into_iter()
                .flatten()
                .for_each(|(_, v)| dismantle(v));
        }
        self.src.pop();
        match r {
            Ok(()) => Ok(Value::None),
            Err(Ctl::Return(v)) => Ok(v),
            Err(e) => Err(e),
        }
    }

    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn construct(&mut self, name: &'static str, a: Args, sp: Sp) -> R<Value> {
        Ok(match name {
            "Vec3" => Value::Vec3(v3(a.f64("x"), a.f64("y"), a.f64("z"))),
            "BoundingBox" => Value::BBox(a.vec3("minPt"), a.vec3("maxPt")),
            "LsmMpi" => {
                let dims = a.get("mpiDimList").seq().unwrap_or_default();
                let d: Vec<i64> = dims.iter().map(|v| v.as_i64().unwrap_or(0)).collect();
                if d.len() != 3 {
                    return Err(self.err(
                        sp,
                        format!(
                            "LsmMpi(): mpiDimList must have 3 entries, found {}",
                            d.len()
                        ),
                    ));
                }
                // the worker grid scales cell indices (an overflow beyond this); 0 is ESyS's
                // "choose for me"
                if let Some(bad) = d.iter().find(|&&k| !(0..=MAX_MPI_DIM).contains(&k)) {
                    return Err(self.err(
                        sp,
                        format!(
                            "LsmMpi(): mpiDimList entries must be 0 to {MAX_MPI_DIM}, found {bad}"
                        ),
                    ));
                }
                let sim = Rc::new(RefCell::new(Simulation::new(
                    a.i64("numWorkerProcesses"),
                    [d[0], d[1], d[2]],
                )));
                sim.borrow_mut().out_dir =
                    std::env::current_dir().unwrap_or_else(|_| PathBuf::from("."));
                sim.borrow_mut().dry_run = self.check_only;
                self.sims.push(sim.clone());
                Value::Sim(sim)
            }
            "RotSphere" | "NRotSphere" => {
                let mut d =
                    ParticleData::new(a.i64("id"), a.vec3("posn"), a.f64("radius"), a.f64("mass"));
                d.tag = -1; // ESyS's default tag for these objects
                Value::Particle(Rc::new(RefCell::new(d)), name == "RotSphere")
            }
            _ => {
                for p in a.params {
                    if matches!(p.def, api::Def::Warn(_)) && a.omitted(p.name) {
                        eprintln!(
                            "--- WARNING --- ESyS-Particle 2.0 by default scales elastic stiffness according to particle dimensions. To disable scaling set \"scaling=False\" in the {name} argument list"
                        );
                    }
                }
                Value::Prms(Rc::new(Prms {
                    class: name,
                    args: a,
                }))
            }
        })
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn native_method(
        &mut self,
        recv: Value,
        name: &str,
        pos: Vec<Value>,
        kw: Vec<(String, Value)>,
        sp: Sp,
        arg_sp: &dyn Fn(Option<usize>) -> Sp,
        call_args: Option<&Vec<Arg>>,
    ) -> R<Value> {
        let nargs = |s: &Self, n: usize| -> R<()> {
            if pos.len() != n || !kw.is_empty() {
                Err(s.err(sp, format!("{name}() takes {n} argument(s)")))
            } else {
                Ok(())
            }
        };
        match &recv {
            Value::ApiClass("Runnable") => Ok(Value::None),
            Value::Sim(sim) => {
                let sig = api::lsmmpi_method(name).expect("checked in getattr");
                let a = bind(sig, &pos, &kw).map_err(|e| self.err(arg_sp(e.arg), e.msg))?;
                self.sim_method(sim.clone(), name, a, sp, arg_sp, call_args)
            }
            Value::Str(s) => match name {
                "format" => Ok(Value::str(&self.str_format(s, &pos, &kw, sp)?)),
                "join" => {
                    nargs(self, 1)?;
                    let items = self.iterate(&pos[0], sp)?;
                    // the length first (strings without copying them), so a million copies of
                    // a long string fail before they are made, with the size they would have
                    let mut total = s.len().saturating_mul(items.len().saturating_sub(1));
                    for v in &items {
                        total = total.saturating_add(match v {
                            Value::Str(x) => x.len(),
                            _ => self.to_str(v, sp)?.len(),
                        });
                    }
                    self.check_str_len(total, sp)?;
                    let mut out = String::with_capacity(total);
                    for (k, v) in items.iter().enumerate() {
                        if k > 0 {
                            out.push_str(s);
                        }
                        out.push_str(&self.to_str(v, sp)?);
                    }
                    Ok(Value::str(&out))
                }
                "split" => {
                    let parts: Vec<Value> = match pos.first() {
                        Some(Value::Str(d)) if d.is_empty() => {
                            return Err(self.err(sp, "ValueError: empty separator"))
                        }
                        Some(Value::Str(d)) => s.split(&**d).map(Value::str).collect(),
                        _ => s.split_whitespace().map(Value::str).collect(),
                    };
                    Ok(Value::list(parts))
                }
                "strip" => Ok(Value::str(s.trim())),
                "rstrip" => Ok(Value::str(s.trim_end())),
                "lstrip" => Ok(Value::str(s.trim_start())),
                "upper" => Ok(Value::str(&s.to_uppercase())),
                "lower" => Ok(Value::str(&s.to_lowercase())),
                "startswith" | "endswith" | "replace" | "find" => {
                    let a: Vec<String> =
                        pos.iter().map(|v| self.to_str(v, sp)).collect::<R<_>>()?;
                    if a.is_empty() {
                        return Err(self.err(sp, format!("{name}() needs an argument")));
                    }
                    if name == "replace" {
                        // the result grows by the difference at every match
                        let new = a.get(1).map_or(0, |x| x.len());
                        let grow = new.saturating_sub(a[0].len());
                        let n = if a[0].is_empty() {
                            s.chars().count() + 1
                        } else {
                            s.matches(a[0].as_str()).count()
                        };
                        self.check_str_len(s.len().saturating_add(grow.saturating_mul(n)), sp)?;
                    }
                    Ok(match name {
                        "startswith" => Value::Bool(s.starts_with(&a[0])),
                        "endswith" => Value::Bool(s.ends_with(&a[0])),
                        // Python counts characters, not UTF-8 bytes
                        "find" => Value::Int(
                            s.find(&a[0])
                                .map(|i| s[..i].chars().count() as i64)
                                .unwrap_or(-1),
                        ),
                        _ => Value::str(
                            &s.replace(&a[0], a.get(1).map(|x| x.as_str()).unwrap_or("")),
                        ),
                    })
                }
                _ => Err(self.err(
                    sp,
                    format!("str has no method '{name}' in the deck language"),
                )),
            },
            Value::List(l) => match name {
                "append" => {
                    nargs(self, 1)?;
                    self.check_items("this list", l.borrow().len() + 1, sp)?;
                    l.borrow_mut().push(pos[0].clone());
                    Ok(Value::None)
                }
                "extend" => {
                    nargs(self, 1)?;
                    let items = self.iterate(&pos[0], sp)?;
                    self.check_items("this list", l.borrow().len() + items.len(), sp)?;
                    l.borrow_mut().extend(items);
                    Ok(Value::None)
                }
                "pop" => {
                    let n = l.borrow().len();
                    if n == 0 {
                        return Err(self.err(sp, "pop from empty list"));
                    }
                    let k = match pos.first() {
                        Some(i) => self.index(i, n, sp)?,
                        None => n - 1,
                    };
                    Ok(l.borrow_mut().remove(k))
                }
                "insert" => {
                    nargs(self, 2)?;
                    let n = l.borrow().len() as i64;
                    self.check_items("this list", n as usize + 1, sp)?;
                    let k = pos[0].as_i64().unwrap_or(0).clamp(0, n) as usize;
                    l.borrow_mut().insert(k, pos[1].clone());
                    Ok(Value::None)
                }
                "index" => {
                    nargs(self, 1)?;
                    l.borrow()
                        .iter()
                        .position(|x| values_eq(x, &pos[0]))
                        .map(|i| Value::Int(i as i64))
                        .ok_or_else(|| self.err(sp, "value is not in list"))
                }
                "sort" => {
                    let mut v = l.borrow().clone();
                    self.sort_values(&mut v, sp)?;
                    *l.borrow_mut() = v;
                    Ok(Value::None)
                }
                "reverse" => {
                    l.borrow_mut().reverse();
                    Ok(Value::None)
                }
                "count" => {
                    nargs(self, 1)?;
                    Ok(Value::Int(
                        l.borrow().iter().filter(|x| values_eq(x, &pos[0])).count() as i64,
                    ))
                }
                _ => Err(self.err(
                    sp,
                    format!("list has no method '{name}' in the deck language"),
                )),
            },
            Value::Dict(d) => match name {
                "keys" => Ok(Value::list(
                    d.borrow().iter().map(|(k, _)| k.clone()).collect(),
                )),
                "values" => Ok(Value::list(
                    d.borrow().iter().map(|(_, v)| v.clone()).collect(),
                )),
                "items" => Ok(Value::list(
                    d.borrow()
                        .iter()
                        .map(|(k, v)| Value::Tuple(Rc::new(vec![k.clone(), v.clone()])))
                        .collect(),
                )),
                "get" => Ok(d
                    .borrow()
                    .iter()
                    .find(|(k, _)| pos.first().is_some_and(|p| values_eq(k, p)))
                    .map(|(_, v)| v.clone())
                    .unwrap_or(pos.get(1).cloned().unwrap_or(Value::None))),
                _ => Err(self.err(
                    sp,
                    format!("dict has no method '{name}' in the deck language"),
                )),
            },
            Value::Vec3(a) => match name {
                "dot" | "cross" => {
                    nargs(self, 1)?;
                    let Value::Vec3(b) = &pos[0] else {
                        return Err(self.err(sp, format!("Vec3.{name}() needs a Vec3")));
                    };
                    Ok(if name == "dot" {
                        Value::Float(a.dot(b))
                    } else {
                        Value::Vec3(a.cross(b))
                    })
                }
                "norm" => Ok(Value::Float(a.norm())),
                "toList" => Ok(Value::list(vec![
                    Value::Float(a.x),
                    Value::Float(a.y),
                    Value::Float(a.z),
                ])),
                "toTuple" => Ok(Value::Tuple(Rc::new(vec![
                    Value::Float(a.x),
                    Value::Float(a.y),
                    Value::Float(a.z),
                ]))),
                _ => Err(self.err(
                    sp,
                    format!(
                        "Vec3 has no method '{name}' (ESyS's Vec3 is indexed: v[0], v[1], v[2])"
                    ),
                )),
            },
            Value::BBox(lo, hi) => match name {
                "getMinPt" => Ok(Value::Vec3(*lo)),
                "getMaxPt" => Ok(Value::Vec3(*hi)),
                _ => Err(self.err(sp, format!("BoundingBox has no method '{name}'"))),
            },
            Value::Particle(pd, rot) => {
                let pd = pd.clone();
                let d = pd.borrow().clone();
                Ok(match name {
                    "getId" => Value::Int(d.id),
                    "getTag" => Value::Int(d.tag),
                    "setTag" => {
                        nargs(self, 1)?;
                        pd.borrow_mut().tag = pos[0]
                            .as_i64()
                            .ok_or_else(|| self.err(sp, "setTag() needs an int"))?;
                        Value::None
                    }
                    "getPosn" | "getPosition" => Value::Vec3(d.pos),
                    "getInitialPosn" | "getInitialPosition" => Value::Vec3(d.init_pos),
                    "getVelocity" | "getLinearVelocity" => Value::Vec3(d.vel),
                    "getAngularVelocity" if *rot => Value::Vec3(d.angvel),
                    "getMass" => Value::Float(d.mass),
                    "getRad" | "getRadius" => Value::Float(d.radius),
                    "getForce" if !*rot => Value::Vec3(d.force),
                    _ => {
                        let class = if *rot { "RotSphere" } else { "NRotSphere" };
                        let in_esys = crate::census::has_method(class, name);
                        let what = format!("{class}.{name}()");
                        return Err(self.err(sp, crate::census::missing(&what, in_esys)));
                    }
                })
            }
            Value::File(f) => match name {
                "write" => {
                    nargs(self, 1)?;
                    let s = self.to_str(&pos[0], sp)?;
                    let mut f = f.borrow_mut();
                    let path = f.path.clone();
                    let w = f
                        .out
                        .as_mut()
                        .ok_or_else(|| self.err(sp, "file is not open for writing"))?;
                    w.write_all(s.as_bytes())
                        .map_err(|e| Ctl::Err(Error::write(&path, &e)))?;
                    Ok(Value::None)
                }
                "read" => Ok(Value::str(f.borrow().content.as_deref().unwrap_or(""))),
                "readlines" => Ok(Value::list(
                    f.borrow()
                        .content
                        .as_deref()
                        .unwrap_or("")
                        .split_inclusive('\n')
                        .map(Value::str)
                        .collect(),
                )),
                "close" | "flush" => {
                    let mut f = f.borrow_mut();
                    let path = f.path.clone();
                    if let Some(w) = f.out.as_mut() {
                        // a full disk shows here (BufWriter's drop would swallow it)
                        w.flush().map_err(|e| Ctl::Err(Error::write(&path, &e)))?;
                    }
                    if name == "close" {
                        f.out = None;
                    }
                    Ok(Value::None)
                }
                _ => Err(self.err(
                    sp,
                    format!("file has no method '{name}' in the deck language"),
                )),
            },
            Value::Prms(p) => {
                // getters such as getFileNamePrefix / getName
                let key = name.strip_prefix("get").map(|k| {
                    let mut c = k.chars();
                    c.next()
                        .map(|f| f.to_lowercase().collect::<String>() + c.as_str())
                        .unwrap_or_default()
                });
                if let Some(k) = key {
                    if p.args.has(&k) {
                        return Ok(p.args.get(&k).clone());
                    }
                }
                Err(self.err(sp, format!("{} has no method '{name}'", p.class)))
            }
            _ => Err(self.err(sp, format!("a {} has no method '{name}'", recv.type_name()))),
        }
    }

    /// Python's `list.sort()`: stable, by `<` alone (a NaN is only not less than anything), an
    /// error for values `<` is not defined between. A bottom-up merge sort of its own: Rust's
    /// sort may panic when the comparison is not a total order, and a NaN makes it none.
    fn sort_values(&self, v: &mut Vec<Value>, sp: Sp) -> R<()> {
        let lt = |a: &Value, b: &Value| match order(a, b) {
            Some(o) => Some(o == std::cmp::Ordering::Less),
            None if a.as_f64().is_some() && b.as_f64().is_some() => Some(false),
            None => None,
        };
        let n = v.len();
        let mut width = 1;
        while width < n {
            // a pass over 10^7 items takes a fraction of a second: Ctrl-C is heard between passes
            if let Some(sig) = crate::interrupt::requested() {
                return Err(self.err(sp, format!("interrupted by {sig}")));
            }
            let mut merged = Vec::with_capacity(n);
            for lo in (0..n).step_by(2 * width) {
                let (mid, hi) = ((lo + width).min(n), (lo + 2 * width).min(n));
                let (mut i, mut j) = (lo, mid);
                while i < mid && j < hi {
                    // the right run's item goes first only if strictly less: stable
                    let right = lt(&v[j], &v[i]).ok_or_else(|| {
                        self.err(sp, "cannot sort values that do not compare ('<' is not defined between them)")
                    })?;
                    let k = if right { &mut j } else { &mut i };
                    merged.push(v[*k].clone());
                    *k += 1;
                }
                merged.extend_from_slice(&v[i..mid]);
                merged.extend_from_slice(&v[j..hi]);
            }
            *v = merged;
            width *= 2;
        }
        Ok(())
    }

    // ---------------------------------------------------------------- builtins

    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn builtin(
        &mut self,
        name: &'static str,
        pos: Vec<Value>,
        kw: Vec<(String, Value)>,
        sp: Sp,
    ) -> R<Value> {
        let num = |s: &Self, v: &Value| {
            v.as_f64().ok_or_else(|| {
                s.err(
                    sp,
                    format!("{name}(): a number is required, found {}", v.type_name()),
                )
            })
        };
        let one = |s: &Self| -> R<Value> {
            pos.first()
                .cloned()
                .ok_or_else(|| s.err(sp, format!("{name}() needs an argument")))
        };
        if let Some(m) = name.strip_prefix("math.") {
            let x = num(self, &one(self)?)?;
            let y = pos.get(1).map(|v| num(self, v)).transpose()?;
            let r = match m {
                "sqrt" => {
                    if x < 0.0 {
                        return Err(self.err(sp, "math domain error: sqrt of a negative number"));
                    }
                    x.sqrt()
                }
                "sin" => x.sin(),
                "cos" => x.cos(),
                "tan" => x.tan(),
                "asin" => x.asin(),
                "acos" => x.acos(),
                "atan" => x.atan(),
                "atan2" => x.atan2(y.unwrap_or(1.0)),
                "exp" => x.exp(),
                "log" => match y {
                    Some(b) => x.ln() / b.ln(),
                    None => x.ln(),
                },
                "log10" => x.log10(),
                "fabs" => x.abs(),
                "pow" => x.powf(y.unwrap_or(1.0)),
                "hypot" => x.hypot(y.unwrap_or(0.0)),
                "radians" => x.to_radians(),
                "degrees" => x.to_degrees(),
                "floor" | "ceil" => {
                    let r = if m == "floor" { x.floor() } else { x.ceil() };
                    return Ok(Value::Int(
                        arith::float_to_int(r).map_err(|e| self.err(sp, e))?,
                    ));
                }
                _ => unreachable!("listed in MATH_FUNCS"),
            };
            return Ok(Value::Float(r));
        }
        match name {
            "print" => {
                let kwarg = |k: &str, d: &str| -> R<String> {
                    match kw.iter().find(|(n, _)| n == k) {
                        Some((_, v)) => self.to_str(v, sp),
                        None => Ok(d.into()),
                    }
                };
                let (sep, end) = (kwarg("sep", " ")?, kwarg("end", "\n")?);
                let s: Vec<String> = pos.iter().map(|v| self.to_str(v, sp)).collect::<R<_>>()?;
                self.print_out(&format!("{}{}", s.join(&sep), end), sp)?;
                Ok(Value::None)
            }
            "sys.exit" => {
                let code = match pos.first() {
                    Some(Value::Int(i)) => *i as i32,
                    Some(Value::None) | None => 0,
                    Some(other) => {
                        eprintln!("{}", self.to_str(other, sp)?);
                        1
                    }
                };
                Err(Ctl::Exit(code))
            }
            "range" => {
                let ints: Vec<i64> = pos
                    .iter()
                    .map(|v| {
                        v.as_i64()
                            .ok_or_else(|| self.err(sp, "range() needs integers"))
                    })
                    .collect::<R<_>>()?;
                let (a, b, s) = match ints.as_slice() {
                    [b] => (0, *b, 1),
                    [a, b] => (*a, *b, 1),
                    [a, b, s] => (*a, *b, *s),
                    _ => return Err(self.err(sp, "range() takes 1 to 3 arguments")),
                };
                if s == 0 {
                    return Err(self.err(sp, "range() step must not be zero"));
                }
                Ok(Value::Range(a, b, s))
            }
            "len" => {
                let v = one(self)?;
                Ok(Value::Int(match &v {
                    Value::Str(s) => s.chars().count(),
                    Value::Dict(d) => d.borrow().len(),
                    Value::Vec3(_) => 3,
                    Value::List(l) => l.borrow().len(),
                    Value::Tuple(t) => t.len(),
                    // CPython: OverflowError beyond sys.maxsize
                    Value::Range(a, b, s) => usize::try_from(range_len(*a, *b, *s))
                        .ok()
                        .filter(|&n| n <= i64::MAX as usize)
                        .ok_or_else(|| {
                            self.err(
                                sp,
                                "OverflowError: this range has more than 2**63 - 1 items",
                            )
                        })?,
                    other => {
                        return Err(self.err(sp, format!("a {} has no len()", other.type_name())))
                    }
                } as i64))
            }
            "int" => {
                let v = one(self)?;
                Ok(Value::Int(match &v {
                    Value::Str(s) => s
                        .trim()
                        .parse::<i64>()
                        .map_err(|_| self.err(sp, int_literal_error(s)))?,
                    Value::Int(i) => *i,
                    other => arith::float_to_int(num(self, other)?).map_err(|m| self.err(sp, m))?,
                }))
            }
            "float" => {
                let v = one(self)?;
                Ok(Value::Float(match &v {
                    Value::Str(s) => s.trim().parse::<f64>().map_err(|_| {
                        self.err(sp, format!("could not convert string to float: '{s}'"))
                    })?,
                    other => num(self, other)?,
                }))
            }
            "str" => Ok(Value::str(&match pos.first() {
                Some(v) => self.to_str(v, sp)?,
                None => String::new(),
            })),
            "repr" => Ok(Value::str(&self.repr(&one(self)?, sp)?)),
            "bool" => Ok(Value::Bool(pos.first().is_some_and(|v| v.truthy()))),
            "abs" => Ok(match one(self)? {
                Value::Int(i) => Value::Int(arith::int_abs(i).map_err(|m| self.err(sp, m))?),
                v => Value::Float(num(self, &v)?.abs()),
            }),
            "round" => {
                let x = num(self, &one(self)?)?;
                match pos.get(1).and_then(|v| v.as_i64()) {
                    // Python rounds the exact binary value: round(2.675, 2) is 2.67. Rust's
                    // fixed-point formatting is exact too, so go through it.
                    // Beyond 400 decimals (below the smallest subnormal, 4.9e-324) every float
                    // is already exact: CPython returns x, and formatting 65536 digits is waste.
                    Some(nd) if nd > 400 => Ok(Value::Float(x)),
                    Some(nd) if nd >= 0 => Ok(Value::Float(
                        format!("{:.*}", nd as usize, x).parse().unwrap_or(x),
                    )),
                    // 10**309 and beyond is inf in a float: every finite x rounds to zero
                    Some(nd) if nd < -308 => Ok(Value::Float(if x.is_finite() {
                        0.0f64.copysign(x)
                    } else {
                        x
                    })),
                    Some(nd) => {
                        let f = 10f64.powi((-nd) as i32);
                        Ok(Value::Float((x / f).round_ties_even() * f))
                    }
                    None => Ok(Value::Int(
                        arith::float_to_int(x.round_ties_even()).map_err(|m| self.err(sp, m))?,
                    )),
                }
            }
            "min" | "max" | "sum" | "sorted" | "list" | "tuple" | "reversed" | "enumerate" => {
                let items = if pos.len() == 1 {
                    self.iterate(&pos[0], sp)?
                } else {
                    pos.clone()
                };
                match name {
                    "list" => Ok(Value::list(items)),
                    "tuple" => Ok(Value::Tuple(Rc::new(items))),
                    "reversed" => Ok(Value::list(items.into_iter().rev().collect())),
                    "enumerate" => Ok(Value::list(
                        items
                            .into_iter()
                            .enumerate()
                            .map(|(i, v)| Value::Tuple(Rc::new(vec![Value::Int(i as i64), v])))
                            .collect(),
                    )),
                    "sorted" => {
                        let mut v = items;
                        self.sort_values(&mut v, sp)?;
                        Ok(Value::list(v))
                    }
                    "sum" => {
                        let mut acc = Value::Int(0);
                        for v in items {
                            acc = self.binop("+", acc, v, sp)?;
                        }
                        Ok(acc)
                    }
                    _ => {
                        let mut best: Option<Value> = None;
                        for v in items {
                            best = Some(match best {
                                None => v,
                                Some(b) => {
                                    let less = self.compare("<", &v, &b, sp)?;
                                    if (name == "min") == less {
                                        v
                                    } else {
                                        b
                                    }
                                }
                            });
                        }
                        best.ok_or_else(|| self.err(sp, format!("{name}() of an empty sequence")))
                    }
                }
            }
            "zip" => {
                let seqs: Vec<Vec<Value>> =
                    pos.iter().map(|v| self.iterate(v, sp)).collect::<R<_>>()?;
                let n = seqs.iter().map(|s| s.len()).min().unwrap_or(0);
                Ok(Value::list(
                    (0..n)
                        .map(|k| Value::Tuple(Rc::new(seqs.iter().map(|s| s[k].clone()).collect())))
                        .collect(),
                ))
            }
            "dict" => Ok(Value::Dict(Rc::new(RefCell::new(
                kw.into_iter().map(|(k, v)| (Value::str(&k), v)).collect(),
            )))),
            // hasattr(obj, name): lets one deck use esys-rs extensions and still run in ESyS
            // (`hasattr(esys.lsm, "RollingFrictionPrms")` is False there)
            "hasattr" => {
                let o = one(self)?;
                let n = match pos.get(1) {
                    Some(v) => self.to_str(v, sp)?,
                    None => String::new(),
                };
                Ok(Value::Bool(self.getattr(o, &n, sp).is_ok()))
            }
            "isinstance" => Ok(Value::Bool(match (pos.first(), pos.get(1)) {
                (Some(Value::Instance(i)), Some(Value::Class(c))) => {
                    Rc::ptr_eq(&i.class, c) || i.class.lookup("__never__").is_some()
                }
                (Some(v), Some(Value::Builtin(t))) => v.type_name() == *t,
                _ => false,
            })),
            // pow(x, y) is x ** y: an int for ints, as in Python
            "pow" => {
                let x = one(self)?;
                num(self, &x)?;
                let y = pos.get(1).cloned().unwrap_or(Value::Int(1));
                num(self, &y)?;
                self.binop("**", x, y, sp)
            }
            "divmod" => {
                let a = one(self)?;
                let b = pos.get(1).cloned().unwrap_or(Value::Int(1));
                let q = self.binop("//", a.clone(), b.clone(), sp)?;
                let r = self.binop("%", a, b, sp)?;
                Ok(Value::Tuple(Rc::new(vec![q, r])))
            }
            "open" => {
                let path = self.to_str(&one(self)?, sp)?;
                let mode = match pos
                    .get(1)
                    .or_else(|| kw.iter().find(|(k, _)| k == "mode").map(|(_, v)| v))
                {
                    Some(v) => self.to_str(v, sp)?,
                    None => "r".into(),
                };
                self.open_file(PathBuf::from(&path), &mode, sp)
            }
            _ => Err(self.err(
                sp,
                format!("builtin '{name}' is not available in the deck language"),
            )),
        }
    }

    /// `open(path, mode)`. Writing (`w`, `a`): under check nothing is created or truncated (what
    /// is written stays in memory, after the same checks the open would make); under
    /// run the file is recorded for removal on failure only if this open created it or
    /// truncated it (a pre-existing file opened for appending keeps its content). Reading takes
    /// at most [`MAX_STR_BYTES`].
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn open_file(&mut self, full: PathBuf, mode: &str, sp: Sp) -> R<Value> {
        let io = |e: std::io::Error| Ctl::Err(Error::io(&full, &e));
        if !(mode.starts_with('w') || mode.starts_with('a')) {
            if let Some(text) = self.dry.read(&full) {
                return Ok(self.file_obj(full, None, Some(text)));
            }
            let f = std::fs::File::open(&full).map_err(io)?;
            let mut text = String::new();
            std::io::Read::read_to_string(
                &mut std::io::Read::take(f, MAX_STR_BYTES as u64 + 1),
                &mut text,
            )
            .map_err(io)?;
            self.check_str_len(text.len(), sp)?;
            return Ok(self.file_obj(full, None, Some(text)));
        }
        let existed = full.exists();
        let out: Box<dyn std::io::Write> = if self.check_only {
            self.dry
                .open_write(&full, mode.starts_with('a'))
                .map_err(io)?
        } else {
            let f = std::fs::OpenOptions::new()
                .create(true)
                .write(true)
                .append(mode.starts_with('a'))
                .truncate(mode.starts_with('w'))
                .open(&full)
                .map_err(io)?;
            if !existed || mode.starts_with('w') {
                match self.sims.last() {
                    Some(sim) => sim.borrow_mut().created.push(full.clone()),
                    None => self.created_early.push(full.clone()),
                }
            }
            Box::new(std::io::BufWriter::new(f))
        };
        let f = self.file_obj(full, Some(out), None);
        if let Value::File(f) = &f {
            self.files.retain(|w| w.strong_count() > 0);
            self.files.push(Rc::downgrade(f));
        }
        Ok(f)
    }

    fn file_obj(
        &self,
        path: PathBuf,
        out: Option<Box<dyn std::io::Write>>,
        content: Option<String>,
    ) -> Value {
        Value::File(Rc::new(RefCell::new(FileObj {
            path,
            out,
            content,
            failed: self.write_failed.clone(),
        })))
    }

    // ---------------------------------------------------------------- LsmMpi

    fn sim_err(&self, sp: Sp, name: &str, msg: String) -> Ctl {
        self.err(sp, format!("{name}(): {msg}"))
    }

    #[allow(clippy::too_many_arguments)]
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    fn sim_method(
        &mut self,
        sim: Rc<RefCell<Simulation>>,
        name: &str,
        a: Args,
        sp: Sp,
        arg_sp: &dyn Fn(Option<usize>) -> Sp,
        call_args: Option<&Vec<Arg>>,
    ) -> R<Value> {
        let arg_expr = |k: usize| -> Option<&Expr> {
            match call_args?.get(k)? {
                Arg::Pos(e) | Arg::Kw(_, e, _) => Some(e),
                _ => None,
            }
        };
        match name {
            "initNeighbourSearch" | "initNeighborSearch" | "initVerletModel" => {
                let pt = a.string("particleType");
                if pt != "RotSphere" && pt != "NRotSphere" {
                    return Err(self.err(arg_sp(Some(0)), format!("{name}(): particleType must be \"RotSphere\" or \"NRotSphere\", found \"{pt}\" (esys-rs has no thermal or RotSphereVi particles)")));
                }
                let gs = a.f64("gridSpacing");
                let skin = a.f64("verletDist");
                if gs.is_nan() || gs <= 0.0 || skin.is_nan() || skin < 0.0 {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!(
                            "gridSpacing must be > 0 and verletDist >= 0, found {gs} and {skin}"
                        ),
                    ));
                }
                let mut s = sim.borrow_mut();
                s.particle_type = Some(pt);
                s.grid_spacing = gs;
                s.skin = skin;
                Ok(Value::None)
            }
            "setTimeStepSize" => {
                let dt = a.f64("dt");
                if !dt.is_finite() || dt <= 0.0 {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!("the time step must be a number > 0, found {dt}"),
                    ));
                }
                sim.borrow_mut().dt = dt;
                Ok(Value::None)
            }
            "getTimeStepSize" => Ok(Value::Float(sim.borrow().dt)),
            "setNumTimeSteps" => {
                let n = a.i64("numTimeSteps");
                if n < 0 {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!("the number of time steps must be >= 0, found {n}"),
                    ));
                }
                sim.borrow_mut().num_steps = n;
                Ok(Value::None)
            }
            "getNumTimeSteps" => Ok(Value::Int(sim.borrow().num_steps)),
            "getTimeStep" => Ok(Value::Int(sim.borrow().t)),
            "setSpatialDomain" => {
                let (lo, hi, circ) = if a.has("bBox") {
                    let Value::BBox(lo, hi) = a.get("bBox").clone() else {
                        unreachable!("bound as a BoundingBox")
                    };
                    (lo, hi, a.get("circDimList").seq())
                } else {
                    (a.vec3("minPt"), a.vec3("maxPt"), None)
                };
                let mut periodic = [false; 3];
                if let Some(c) = circ {
                    if c.len() != 3 {
                        return Err(self.sim_err(
                            sp,
                            name,
                            format!("circDimList must have 3 entries, found {}", c.len()),
                        ));
                    }
                    for k in 0..3 {
                        periodic[k] = c[k].truthy();
                    }
                }
                if (0..3).any(|k| hi[k] <= lo[k]) {
                    return Err(self.sim_err(
                        sp,
                        name,
                        "the box's maximum corner must exceed its minimum corner on every axis"
                            .into(),
                    ));
                }
                sim.borrow_mut().domain = Some(crate::model::domain::Domain {
                    min: lo,
                    max: hi,
                    periodic,
                });
                Ok(Value::None)
            }
            "readGeometry" => {
                let f = a.string("fileName");
                let path = PathBuf::from(&f);
                let g = crate::input::geo::read_geo(&path)?;
                if g.version == "1.3" {
                    sim.borrow_mut().warn(format!("{f}: LSMGeometry 1.3 files are rejected by the installed ESyS-Particle 2.3.5 (it reads 1.1 and 1.2)"));
                }
                sim.borrow_mut()
                    .read_geometry(&g)
                    .map_err(|m| self.sim_err(sp, name, format!("{f}: {m}")))?;
                Ok(Value::None)
            }
            "createParticle" => {
                let Value::Particle(pd, rot) = a.get("particle").clone() else {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!(
                            "expected a RotSphere or NRotSphere, found {}",
                            a.get("particle").type_name()
                        ),
                    ));
                };
                let is_rot = sim.borrow().rotational();
                if rot != is_rot {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!(
                            "a {} cannot be added to a simulation of {} particles",
                            if rot { "RotSphere" } else { "NRotSphere" },
                            if is_rot { "RotSphere" } else { "NRotSphere" }
                        ),
                    ));
                }
                let d = pd.borrow().clone();
                sim.borrow_mut()
                    .add_particle(&d)
                    .map_err(|m| self.sim_err(sp, name, m))?;
                Ok(Value::None)
            }
            "getNumParticles" => Ok(Value::Int(sim.borrow().p.len() as i64)),
            "getParticleList" => {
                let s = sim.borrow();
                let rot = s.rotational();
                // a set: a long idList against many particles stays linear
                let ids: Option<std::collections::HashSet<i64>> = a
                    .get("idList")
                    .seq()
                    .map(|l| l.iter().filter_map(|v| v.as_i64()).collect());
                let out: Vec<Value> = (0..s.p.len())
                    .filter(|&i| ids.as_ref().is_none_or(|l| l.contains(&s.p.id[i])))
                    .map(|i| Value::Particle(Rc::new(RefCell::new(s.p.get(i))), rot))
                    .collect();
                Ok(Value::list(out))
            }
            "getParticlePosn" => {
                let s = sim.borrow();
                let id = a.i64("id");
                let i =
                    s.p.id.iter().position(|&x| x == id).ok_or_else(|| {
                        self.sim_err(sp, name, format!("no particle with id {id}"))
                    })?;
                Ok(Value::Vec3(s.p.pos[i]))
            }
            "findClosestParticle" => {
                let s = sim.borrow();
                let pt = a.vec3("pt");
                let best = (0..s.p.len()).min_by(|&i, &j| {
                    (s.p.pos[i] - pt)
                        .norm()
                        .total_cmp(&(s.p.pos[j] - pt).norm())
                });
                Ok(best
                    .map(|i| Value::Int(s.p.id[i]))
                    .unwrap_or(Value::Int(-1)))
            }
            "setParticleDensity" => {
                let rho = a.f64("Density");
                if rho.is_nan() || rho <= 0.0 {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!("Density must be > 0, found {rho}"),
                    ));
                }
                sim.borrow_mut()
                    .set_density(a.i64("tag"), a.i64("mask"), rho);
                Ok(Value::None)
            }
            "setParticleNonDynamic" => {
                sim.borrow_mut().for_tag(a.i64("tag"), |p, i| {
                    p.dynamic[i] = false;
                    p.rotational[i] = false;
                });
                Ok(Value::None)
            }
            "setParticleNonRotational" => {
                sim.borrow_mut()
                    .for_tag(a.i64("tag"), |p, i| p.rotational[i] = false);
                Ok(Value::None)
            }
            "setParticleNonTranslational" => {
                sim.borrow_mut()
                    .for_tag(a.i64("tag"), |p, i| p.translational[i] = false);
                Ok(Value::None)
            }
            "setParticleVelocity" | "setParticleAngularVelocity" | "moveParticleTo" => {
                let key = match name {
                    "setParticleVelocity" => "Velocity",
                    "setParticleAngularVelocity" => "angularVelocity",
                    _ => "posn",
                };
                let v = a.vec3(key);
                let n = name.to_string();
                sim.borrow_mut()
                    .with_particle(a.i64("id"), |p, i| match n.as_str() {
                        "setParticleVelocity" => p.vel[i] = v,
                        "setParticleAngularVelocity" => p.angvel[i] = v,
                        _ => p.pos[i] = v,
                    })
                    .map_err(|m| self.sim_err(sp, name, m))?;
                Ok(Value::None)
            }
            "setTaggedParticleVelocity" => {
                let v = a.vec3("Velocity");
                sim.borrow_mut().for_tag(a.i64("tag"), |p, i| p.vel[i] = v);
                Ok(Value::None)
            }
            "moveTaggedParticlesBy" => {
                let d = a.vec3("displacement");
                sim.borrow_mut().for_tag(a.i64("tag"), |p, i| p.pos[i] += d);
                Ok(Value::None)
            }
            "tagParticleNearestTo" => {
                let mut s = sim.borrow_mut();
                let pt = a.vec3("Position");
                if let Some(i) = (0..s.p.len()).min_by(|&i, &j| {
                    (s.p.pos[i] - pt)
                        .norm()
                        .total_cmp(&(s.p.pos[j] - pt).norm())
                }) {
                    let (t, m) = (a.i64("tag"), a.i64("mask"));
                    s.p.tag[i] = (s.p.tag[i] & !m) | (t & m);
                }
                Ok(Value::None)
            }
            "createWall" => {
                let mut s = sim.borrow_mut();
                let nm = a.string("name");
                if s.wall_index(&nm).is_some() {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!("a wall named '{nm}' exists already"),
                    ));
                }
                let n = a.vec3("normal");
                if (n.norm() - 1.0).abs() > 1e-6 {
                    drop(s);
                    sim.borrow_mut().warn(format!("wall '{nm}': normal ({}, {}, {}) is not a unit vector; ESyS uses it as given, so its stiffness is scaled by |n| = {}", n.x, n.y, n.z, n.norm()));
                    s = sim.borrow_mut();
                }
                let pos = a.vec3("posn");
                s.walls.push(crate::model::walls::Wall {
                    name: nm,
                    pos,
                    normal: n,
                    vel: Vec3::zeros(),
                    init_pos: pos,
                    force: Vec3::zeros(),
                });
                Ok(Value::None)
            }
            "moveWallBy" | "setWallNormal" | "setVelocityOfWall" => {
                if name == "setVelocityOfWall" {
                    sim.borrow_mut().warn("setVelocityOfWall: real ESyS-Particle 2.3.5 hangs on this call for a wall made by createWall (measured); esys-rs moves the wall by velocity*dt every step".into());
                }
                let (wname, vkey) = match name {
                    "moveWallBy" => (a.string("wallName"), "d"),
                    "setWallNormal" => (a.string("wallName"), "norm"),
                    _ => (a.string("name"), "velocity"),
                };
                let v = a.vec3(vkey);
                let mut s = sim.borrow_mut();
                let wi = s
                    .wall_index(&wname)
                    .ok_or_else(|| self.sim_err(sp, name, format!("no wall named '{wname}'")))?;
                let w = &mut s.walls[wi];
                match name {
                    "moveWallBy" => w.pos += v,
                    "setWallNormal" => w.normal = v,
                    _ => w.vel = v,
                }
                Ok(Value::None)
            }
            "getWallPosition" | "getWallForce" => {
                let s = sim.borrow();
                // ESyS returns (0,0,0) for an unknown wall
                let v = s
                    .walls
                    .iter()
                    .find(|w| w.name == a.string("name"))
                    .map(|w| {
                        if name == "getWallForce" {
                            w.force
                        } else {
                            w.pos
                        }
                    })
                    .unwrap_or_else(Vec3::zeros);
                Ok(Value::Vec3(v))
            }
            "createInteractionGroup"
            | "createGravity"
            | "createDamping"
            | "createInteractionGroupTagged" => {
                let pv = a.get("prms").clone();
                let Value::Prms(p) = pv else {
                    return Err(self.err(
                        arg_sp(Some(0)),
                        format!(
                            "{name}(): expected an interaction *Prms object, found {}",
                            pv.type_name()
                        ),
                    ));
                };
                let Some(row) = registry::row(p.class) else {
                    return Err(self.err(
                        arg_sp(Some(0)),
                        format!(
                            "{name}(): a {} is not an interaction parameter object",
                            p.class
                        ),
                    ));
                };
                let spec = (row.build)(&p.args)
                    .map_err(|m| self.err(arg_sp(Some(0)), format!("{}: {m}", p.class)))?;
                let filter = if name == "createInteractionGroupTagged" {
                    if a.has("tag1") {
                        Some((
                            a.i64("tag1"),
                            a.i64("mask1"),
                            Some((a.i64("tag2"), a.i64("mask2"))),
                        ))
                    } else {
                        Some((a.i64("tag"), a.i64("mask"), None))
                    }
                } else {
                    None
                };
                sim.borrow_mut()
                    .add_group(spec, filter)
                    .map_err(|m| self.sim_err(sp, name, m))?;
                Ok(Value::None)
            }
            "removeInteractionGroup" => {
                sim.borrow_mut().remove_group(&a.string("name"));
                Ok(Value::None)
            }
            "createExclusion" => {
                let (g1, g2) = (a.string("interactionName1"), a.string("interactionName2"));
                let mut s = sim.borrow_mut();
                for g in [&g1, &g2] {
                    if !s.pairs.iter().any(|x| &x.name == g) {
                        return Err(self.sim_err(
                            sp,
                            name,
                            format!("no pair interaction group named '{g}'"),
                        ));
                    }
                }
                s.warn(format!(
                    "createExclusion('{g1}', '{g2}'): ESyS-Particle 2.3.5 excludes only pairs of bonded groups; between two contact groups it has no effect (measured: a touching pair acts in both), and esys-rs does the same"
                ));
                s.exclusions.push((g1, g2));
                Ok(Value::None)
            }
            "createFieldSaver" => {
                let pv = a.get("prms").clone();
                let Value::Prms(p) = pv else {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!("expected a *FieldSaverPrms, found {}", pv.type_name()),
                    ));
                };
                let a = &p.args;
                match p.class {
                    "EnergyBudgetSaverPrms" => {
                        let l = crate::output::energy::Ledger::new(
                            a.string("fileName"),
                            a.i64("beginTimeStep"),
                            a.i64("endTimeStep"),
                            a.i64("timeStepIncr"),
                        );
                        let mut s = sim.borrow_mut();
                        if s.ledger.is_some() {
                            return Err(self.err(
                                arg_sp(Some(0)),
                                "EnergyBudgetSaverPrms: a run keeps one energy budget; this deck creates a second",
                            ));
                        }
                        s.ledger = Some(l);
                        return Ok(Value::None);
                    }
                    "FluxPlaneSaverPrms" => {
                        let bad = |m: String| {
                            self.err(arg_sp(Some(0)), format!("FluxPlaneSaverPrms: {m}"))
                        };
                        let mut positions = Vec::new();
                        for v in a.get("positions").seq().unwrap_or_default() {
                            positions.push(v.as_f64().ok_or_else(|| {
                                bad(format!(
                                    "positions must be numbers, found {}",
                                    v.type_name()
                                ))
                            })?);
                        }
                        let vec_or = |k: &str, d: crate::math::Vec3| {
                            if a.omitted(k) {
                                d
                            } else {
                                a.vec3(k)
                            }
                        };
                        let normal = vec_or("normal", crate::math::Vec3::new(0.0, 0.0, 1.0));
                        let up = vec_or("up", crate::math::Vec3::new(0.0, 1.0, 0.0));
                        if normal.norm() == 0.0 || up.norm() == 0.0 {
                            return Err(bad("normal and up must be non-zero vectors".into()));
                        }
                        if a.i64("layers") < 1 || a.i64("timeStepIncr") < 1 {
                            return Err(bad("layers and timeStepIncr must be >= 1".into()));
                        }
                        // each position keeps layers + 1 accumulators, allocated now
                        let layers = a.i64("layers");
                        if layers > MAX_FLUX_LAYERS
                            || (layers as usize + 1).saturating_mul(positions.len()) > MAX_ITEMS
                        {
                            return Err(bad(format!(
                                "layers = {layers} with {} positions is more than esys-rs keeps (at most {MAX_FLUX_LAYERS} layers and {MAX_ITEMS} accumulators in all)",
                                positions.len()
                            )));
                        }
                        let band = a.f64("band");
                        let f = crate::output::flux::FluxPlanes::new(
                            a.string("fileName"),
                            positions,
                            normal,
                            up,
                            a.f64("base"),
                            a.i64("layers") as usize,
                            (band > 0.0).then_some(band),
                            (!a.omitted("tag")).then(|| (a.i64("tag"), a.i64("mask"))),
                            a.i64("beginTimeStep"),
                            a.i64("endTimeStep"),
                            a.i64("timeStepIncr"),
                        );
                        sim.borrow_mut().flux.push(f);
                        return Ok(Value::None);
                    }
                    _ => {}
                }
                let saver = self
                    .make_saver(&sim, &p)
                    .map_err(|m| self.err(arg_sp(Some(0)), format!("{}: {m}", p.class)))?;
                sim.borrow_mut().savers.push(saver);
                Ok(Value::None)
            }
            "createCheckPointer"
            | "createRestartCheckPointer"
            | "createCheckPointerWriteThroughMaster" => {
                let pv = a.get("prms").clone();
                let Value::Prms(p) = pv else {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!("expected CheckPointPrms, found {}", pv.type_name()),
                    ));
                };
                let (prefix, begin, end, incr) = (
                    p.args.string("fileNamePrefix"),
                    p.args.i64("beginTimeStep"),
                    p.args.i64("endTimeStep"),
                    p.args.i64("timeStepIncr"),
                );
                if incr <= 0 {
                    return Err(self.sim_err(
                        sp,
                        name,
                        format!("timeStepIncr must be > 0, found {incr}"),
                    ));
                }
                if name == "createRestartCheckPointer" {
                    let precision = if p.args.has("Precision") {
                        p.args.i64("Precision")
                    } else {
                        12
                    };
                    if !(1..=17).contains(&precision) {
                        return Err(self.sim_err(
                            sp,
                            name,
                            format!("Precision must be 1 to 17 digits, found {precision}"),
                        ));
                    }
                    let c = crate::output::checkpoint::RestartCheckpointer {
                        prefix,
                        begin,
                        end,
                        incr,
                        precision: precision as usize,
                    };
                    sim.borrow_mut().restarts.push(c);
                    return Ok(Value::None);
                }
                let c = crate::output::checkpoint::Checkpointer {
                    prefix,
                    begin,
                    end,
                    incr,
                };
                sim.borrow_mut().checkpoints.push(c);
                Ok(Value::None)
            }
            "addPreTimeStepRunnable" | "addPostTimeStepRunnable" => {
                if matches!(arg_expr(0), Some(Expr::Call(..))) {
                    sim.borrow_mut().warn(format!("{name}() is given a temporary Runnable: real ESyS crashes (segfault) unless the deck keeps a reference to it in a variable"));
                }
                let r = a.get("runnable").clone();
                let what = match &r {
                    Value::Instance(i) if !i.class.derives_from("Runnable") => Some(format!(
                        "an instance of {}, which does not derive from Runnable",
                        i.class.name
                    )),
                    Value::Instance(i) if i.class.lookup("run").is_none() => Some(format!(
                        "an instance of {}, which has no run(self) method",
                        i.class.name
                    )),
                    Value::Instance(_) => None,
                    other => Some(format!("a {}", other.type_name())),
                };
                if let Some(w) = what {
                    return Err(self.sim_err(sp, name, format!("expected an instance of a Runnable subclass with a run(self) method, found {w}")));
                }
                self.runnables
                    .push((sim.clone(), r, name == "addPreTimeStepRunnable"));
                Ok(Value::None)
            }
            "run" => {
                let n = sim.borrow().num_steps;
                self.run_steps(&sim, n, sp)?;
                Ok(Value::None)
            }
            "runTimeStep" => {
                let n = sim.borrow().t + 1;
                self.run_steps(&sim, n, sp)?;
                Ok(Value::None)
            }
            "exit" => {
                sim.borrow_mut().finish()?;
                Ok(Value::None)
            }
            "force2dComputations" => {
                Err(self.sim_err(sp, name, "2D mode is not supported by esys-rs yet".into()))
            }
            "setVerbosity"
            | "setVerbosityLevel"
            | "setTimingFileName"
            | "setSlaveTimingFileName"
            | "setConsoleFilename"
            | "setConsoleBuffered" => Ok(Value::None),
            "getLsmVersion" => Ok(Value::str("2.3.4")),
            "getNumWorkerProcesses" => Ok(Value::Int(sim.borrow().workers)),
            "getParticleType" => Ok(Value::str(
                sim.borrow().particle_type.as_deref().unwrap_or(""),
            )),
            other => Err(self.err(
                sp,
                crate::census::missing(&format!("LsmMpi.{other}()"), true),
            )),
        }
    }

    fn make_saver(
        &self,
        sim: &Rc<RefCell<Simulation>>,
        p: &Prms,
    ) -> std::result::Result<Saver, String> {
        let a = &p.args;
        let fmt_s = a.string("fileFormat");
        let format = Format::parse(&fmt_s).ok_or_else(|| format!("unknown fileFormat '{fmt_s}'; esys-rs writes SUM, MAX, RAW_SERIES, RAW, RAW2, RAW_WITH_ID, RAW_WITH_POS_ID, DX"))?;
        let field = a.string("fieldName");
        let tagged = if a.has("tag") {
            Some((a.i64("tag"), a.i64("mask")))
        } else {
            None
        };
        let check_field = |list: &[&str]| -> std::result::Result<(), String> {
            if list.contains(&field.as_str()) {
                Ok(())
            } else {
                Err(format!(
                    "unknown fieldName '{field}'; valid: {}",
                    list.join(", ")
                ))
            }
        };
        let source = match p.class {
            "ParticleScalarFieldSaverPrms" | "TaggedParticleScalarFieldSaverPrms" => {
                check_field(savers::PARTICLE_SCALARS)?;
                savers::Source::ParticleScalar {
                    field: field.clone(),
                    tag: tagged,
                }
            }
            "ParticleVectorFieldSaverPrms" | "TaggedParticleVectorFieldSaverPrms" => {
                check_field(savers::PARTICLE_VECTORS)?;
                savers::Source::ParticleVector {
                    field: field.clone(),
                    tag: tagged,
                }
            }
            "InteractionScalarFieldSaverPrms"
            | "CheckedInteractionScalarFieldSaverPrms"
            | "TaggedInteractionScalarFieldSaverPrms" => {
                check_field(savers::INTERACTION_SCALARS)?;
                self.check_group(sim, &a.string("interactionName"))?;
                savers::Source::InteractionScalar {
                    group: a.string("interactionName"),
                    field: field.clone(),
                }
            }
            "InteractionVectorFieldSaverPrms" | "CheckedInteractionVectorFieldSaverPrms" => {
                check_field(savers::INTERACTION_VECTORS)?;
                self.check_group(sim, &a.string("interactionName"))?;
                savers::Source::InteractionVector {
                    group: a.string("interactionName"),
                    field: field.clone(),
                }
            }
            "WallVectorFieldSaverPrms" | "WallFieldSaverPrms" => {
                check_field(savers::WALL_FIELDS)?;
                let walls: Vec<String> = match a.get("wallName") {
                    Value::Str(s) => vec![s.to_string()],
                    other => other
                        .seq()
                        .unwrap_or_default()
                        .iter()
                        .map(repr::to_str)
                        .collect::<std::result::Result<_, String>>()?,
                };
                for w in &walls {
                    if sim.borrow().wall_index(w).is_none() {
                        return Err(format!(
                            "no wall named '{w}' (create it with createWall first)"
                        ));
                    }
                }
                savers::Source::Wall {
                    walls,
                    field: field.clone(),
                }
            }
            other => return Err(format!("{other} is not a field saver parameter object")),
        };
        savers::check_format(&source, format)
            .map_err(|m| format!("fileFormat '{fmt_s}' for field '{field}': {m}"))?;
        if format == Format::Max && matches!(source, savers::Source::InteractionScalar { .. }) {
            sim.borrow_mut().warn(format!(
                "{}: real ESyS-Particle 2.3.5 crashes (segfault) on an interaction-scalar MAX saver (measured); esys-rs writes it",
                a.string("fileName")
            ));
        }
        let (b, e, i) = (
            a.i64("beginTimeStep"),
            a.i64("endTimeStep"),
            a.i64("timeStepIncr"),
        );
        if i <= 0 {
            return Err(format!("timeStepIncr must be > 0, found {i}"));
        }
        Ok(Saver::new(source, a.string("fileName"), format, b, e, i))
    }

    fn check_group(
        &self,
        sim: &Rc<RefCell<Simulation>>,
        g: &str,
    ) -> std::result::Result<(), String> {
        let s = sim.borrow();
        if s.pairs.iter().any(|x| x.name == g) {
            Ok(())
        } else {
            let names: Vec<&str> = s.pairs.iter().map(|x| x.name.as_str()).collect();
            Err(format!(
                "no pair interaction group named '{g}' (groups: {})",
                if names.is_empty() {
                    "none".to_string()
                } else {
                    names.join(", ")
                }
            ))
        }
    }

    /// The time loop, up to step `until`, with the deck's runnables between the engine's phases.
    fn run_steps(&mut self, sim: &Rc<RefCell<Simulation>>, until: i64, sp: Sp) -> R<()> {
        self.ran = true;
        if self.check_only {
            sim.borrow_mut()
                .start()
                .map_err(|e| self.err(sp, e.to_string()))?;
            return Ok(());
        }
        sim.borrow_mut().start()?;
        let start_t = sim.borrow().t;
        let total = (until - start_t).max(0) as u64;
        let bar = if self.progress && total > 0 {
            let b = indicatif::ProgressBar::new(total);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:40} {pos}/{len} steps  {per_sec}  ETA {eta}",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            Some(b)
        } else {
            None
        };
        let pre: Vec<Value> = self
            .runnables
            .iter()
            .filter(|(s, _, p)| Rc::ptr_eq(s, sim) && *p)
            .map(|(_, r, _)| r.clone())
            .collect();
        let post: Vec<Value> = self
            .runnables
            .iter()
            .filter(|(s, _, p)| Rc::ptr_eq(s, sim) && !*p)
            .map(|(_, r, _)| r.clone())
            .collect();
        while sim.borrow().t < until {
            sim.borrow_mut().begin_step()?;
            for r in &pre {
                self.call_run(r, sp)?;
            }
            sim.borrow_mut().advance()?;
            for r in &post {
                self.call_run(r, sp)?;
            }
            if let Some(b) = &bar {
                b.inc(1);
            }
        }
        if let Some(b) = bar {
            b.finish_and_clear();
        }
        sim.borrow_mut().finish()?;
        Ok(())
    }

    fn call_run(&mut self, r: &Value, sp: Sp) -> R<()> {
        let m = self.getattr(r.clone(), "run", sp)?;
        match self.call(m, vec![], vec![], sp) {
            Err(Ctl::Err(Error::At { span, msg })) => {
                let class = if let Value::Instance(i) = r {
                    i.class.name.clone()
                } else {
                    "Runnable".into()
                };
                let t = self.sims.iter().map(|s| s.borrow().t).max().unwrap_or(0);
                Err(Ctl::Err(Error::At {
                    span,
                    msg: format!("{msg} (in {class}.run() at time step {t})"),
                }))
            }
            other => other.map(|_| ()),
        }
    }
}

const BUILTINS: &[&str] = &[
    "print",
    "range",
    "len",
    "int",
    "float",
    "str",
    "repr",
    "bool",
    "abs",
    "round",
    "min",
    "max",
    "sum",
    "sorted",
    "list",
    "tuple",
    "reversed",
    "enumerate",
    "zip",
    "dict",
    "isinstance",
    "hasattr",
    "pow",
    "divmod",
    "open",
];

const MATH_FUNCS: &[&str] = &[
    "math.sqrt",
    "math.sin",
    "math.cos",
    "math.tan",
    "math.asin",
    "math.acos",
    "math.atan",
    "math.atan2",
    "math.exp",
    "math.log",
    "math.log10",
    "math.fabs",
    "math.pow",
    "math.hypot",
    "math.radians",
    "math.degrees",
    "math.floor",
    "math.ceil",
];

/// Why `int(s)` failed: digits too many for 64 bits (CPython makes a big integer) or no number.
fn int_literal_error(s: &str) -> String {
    let t = s.trim();
    let digits = t.strip_prefix(['-', '+']).unwrap_or(t);
    if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) {
        format!("OverflowError: int('{t}') does not fit in 64 bits: esys-rs integers are 64-bit (Python's are unbounded)")
    } else {
        format!("invalid literal for int(): '{s}'")
    }
}

/// Python's ordering: numbers by value, strings lexicographically, lists and tuples element-wise.
/// `None` for values that do not compare, and for containers nested deeper than
/// [`MAX_VALUE_DEPTH`] (CPython's RecursionError), so a self-containing list cannot recurse
/// without end.
pub fn order(a: &Value, b: &Value) -> Option<std::cmp::Ordering> {
    order_at(a, b, 0)
}

fn order_at(a: &Value, b: &Value, depth: usize) -> Option<std::cmp::Ordering> {
    match (a, b) {
        (Value::Str(x), Value::Str(y)) => Some(x.cmp(y)),
        (Value::List(_), Value::List(_)) | (Value::Tuple(_), Value::Tuple(_)) => {
            if depth >= MAX_VALUE_DEPTH {
                return None;
            }
            let (x, y) = (a.seq()?, b.seq()?);
            for (p, q) in x.iter().zip(&y) {
                match order_at(p, q, depth + 1)? {
                    std::cmp::Ordering::Equal => continue,
                    o => return Some(o),
                }
            }
            Some(x.len().cmp(&y.len()))
        }
        _ => a.as_f64()?.partial_cmp(&b.as_f64()?),
    }
}

/// Python's `==`. A container is equal to itself without a look inside (CPython compares items
/// by identity first, so `a == a` holds for a list that contains itself); containers nested
/// deeper than [`MAX_VALUE_DEPTH`] compare unequal rather than recurse without end.
pub fn values_eq(a: &Value, b: &Value) -> bool {
    values_eq_at(a, b, 0)
}

fn values_eq_at(a: &Value, b: &Value, depth: usize) -> bool {
    match (a, b) {
        (Value::None, Value::None) => true,
        (Value::Str(x), Value::Str(y)) => x == y,
        (Value::Vec3(x), Value::Vec3(y)) => x == y,
        (Value::List(x), Value::List(y)) if Rc::ptr_eq(x, y) => true,
        (Value::Tuple(x), Value::Tuple(y)) if Rc::ptr_eq(x, y) => true,
        (Value::Range(a0, a1, a2), Value::Range(b0, b1, b2)) => {
            let (n, m) = (range_len(*a0, *a1, *a2), range_len(*b0, *b1, *b2));
            n == m && (n == 0 || (a0 == b0 && (n == 1 || a2 == b2)))
        }
        (Value::List(_) | Value::Tuple(_), Value::List(_) | Value::Tuple(_)) => {
            if depth >= MAX_VALUE_DEPTH {
                return false;
            }
            let (x, y) = (a.seq().unwrap(), b.seq().unwrap());
            matches!(
                (a, b),
                (Value::List(_), Value::List(_)) | (Value::Tuple(_), Value::Tuple(_))
            ) && x.len() == y.len()
                && x.iter().zip(&y).all(|(p, q)| values_eq_at(p, q, depth + 1))
        }
        (Value::Dict(x), Value::Dict(y)) if Rc::ptr_eq(x, y) => true,
        _ => match (a.as_f64(), b.as_f64()) {
            (Some(x), Some(y)) => x == y,
            _ => false,
        },
    }
}

/// Python's `repr(float)`: shortest round-trip digits; scientific below 1e-4 or from 1e16.
pub fn py_float(f: f64) -> String {
    if f.is_nan() {
        return "nan".into();
    }
    if f.is_infinite() {
        return if f > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if f == 0.0 {
        return if f.is_sign_negative() {
            "-0.0".into()
        } else {
            "0.0".into()
        };
    }
    let sci = format!("{:e}", f);
    let (mant, exp) = sci.split_once('e').unwrap();
    let exp: i32 = exp.parse().unwrap();
    if !(-4..16).contains(&exp) {
        format!(
            "{}e{}{:02}",
            mant,
            if exp < 0 { '-' } else { '+' },
            exp.abs()
        )
    } else {
        let s = format!("{}", f);
        if s.contains('.') {
            s
        } else {
            format!("{s}.0")
        }
    }
}
