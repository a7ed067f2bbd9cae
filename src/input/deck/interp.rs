//! The deck evaluator: runs the parsed Python subset, calling `esys.lsm` through the binding
//! layer ([`crate::lsm`]; the conversion of values and the [`crate::lsm::Host`] side are in
//! `host.rs`). Anything outside the subset is an error at its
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
use crate::error::{Error, Source, Span};
use crate::lsm::{self, LsmMpi};
use std::cell::RefCell;
use std::collections::HashMap;
use std::io::Write as _;
use std::path::PathBuf;
use std::rc::Rc;
use std::sync::Arc;

mod builtins;
mod files;
mod format;
mod host;
mod methods;
mod scan;
mod stdlib;

use builtins::{BUILTINS, MATH_FUNCS};

/// The attribute of an instance of a deck class derived from an `esys.lsm` class (other than
/// `Runnable`) that holds the base object its `Base.__init__(self, ...)` built.
const API_BASE: &str = "__esys_base__";
pub use format::py_float;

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
    /// The deck's `LsmMpi` objects, in creation order.
    pub sims: Vec<Rc<LsmMpi>>,
    /// The `esys.lsm` call in flight, for the bindings' [`lsm::Host`] questions.
    lsm_call: host::LsmCall,
    /// Every source parsed (the deck and its helper modules), for check's scan of the calls a
    /// run would make later ([`Self::scan_unrun_calls`]).
    parsed: Vec<(Arc<Source>, Rc<Vec<Stmt>>)>,
    /// Python's `random` (seed 0 until the deck seeds it).
    rng: crate::rng::Mt19937,
    /// When the deck started (`time.clock`).
    started_at: std::time::Instant,
    /// Only check: parse and bind, do not run time steps.
    pub check_only: bool,
    pub progress: bool,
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
            lsm_call: host::LsmCall::default(),
            parsed: Vec::new(),
            rng: crate::rng::python_seeded(0),
            started_at: std::time::Instant::now(),
            sims: Vec::new(),
            check_only: false,
            progress: false,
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

    /// What is left of check's budget in units of a binding's work ([`CHECK_WORK_PER_STEP`] to
    /// a step; `u64::MAX` under `run`).
    pub(super) fn budget_left(&self) -> u64 {
        if self.check_only {
            CHECK_STEP_BUDGET
                .saturating_sub(self.steps.get())
                .saturating_mul(CHECK_WORK_PER_STEP)
        } else {
            u64::MAX
        }
    }

    /// Count `n` units of a binding's work ([`CHECK_WORK_PER_STEP`] to a step) against check's
    /// budget (the next step past the
    /// budget ends the deck).
    pub(super) fn charge_work(&self, n: u64) {
        if self.check_only {
            let steps = n.div_ceil(CHECK_WORK_PER_STEP);
            self.steps.set(self.steps.get().saturating_add(steps));
        }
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
        let stmts = Rc::new(super::parse(&src)?);
        self.parsed.push((src.clone(), stmts.clone()));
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
        if r.is_ok() && self.check_only {
            r = self.scan_unrun_calls();
        }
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
            Stmt::With(items, body, sp) => self.exec_with(items, body, *sp)?,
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
                    Value::Namespace(d) => {
                        let Value::Str(name) = i else {
                            return Err(self.err(*sp, "a global's name must be a string"));
                        };
                        d.borrow_mut().insert(name.to_string(), v);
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

    /// `with open(...) as f:`: the deck language's context managers are files, closed (and
    /// flushed) when the block ends, however it ends.
    fn exec_with(&mut self, items: &[(Expr, Option<Expr>)], body: &[Stmt], sp: Sp) -> R<()> {
        let mut files = Vec::new();
        let mut r = self
            .enter_with(items, &mut files)
            .and_then(|()| self.exec_block(body));
        for f in files.into_iter().rev() {
            let close = Value::NativeMethod(Box::new(Value::File(f)), Rc::from("close"));
            let closed = self.call(close, vec![], vec![], sp);
            if let (Ok(()), Err(e)) = (&r, closed) {
                r = Err(e);
            }
        }
        r
    }

    /// Open a `with` statement's items in order, each file into `files` as soon as it is open.
    fn enter_with(
        &mut self,
        items: &[(Expr, Option<Expr>)],
        files: &mut Vec<Rc<RefCell<FileObj>>>,
    ) -> R<()> {
        for (e, target) in items {
            let v = self.eval(e)?;
            let Value::File(f) = &v else {
                return Err(self.err(
                    e.sp(),
                    format!(
                        "'with' takes a file (open(...)) in the deck language, found {}",
                        v.type_name()
                    ),
                ));
            };
            files.push(f.clone());
            if let Some(t) = target {
                self.assign(t, v.clone())?;
            }
        }
        Ok(())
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
            "esys.lsm.vis" => {
                dict.borrow_mut().insert(
                    "povray".into(),
                    Value::Module(self.import("esys.lsm.vis.povray", sp)?),
                );
                true
            }
            "esys.lsm"
            | "esys.lsm.util"
            | "esys.lsm.geometry"
            | "esys.lsm.vis.povray"
            | "esys.lsm.geometry.SingleParticleGrainGen" => {
                for c in lsm::module_names(name) {
                    dict.borrow_mut().insert(c.into(), Value::ApiClass(c));
                }
                if name == "esys.lsm.util" {
                    let info = self.import(stdlib::INSTALL_INFO, sp)?;
                    dict.borrow_mut()
                        .insert("InstallInfo".into(), Value::Module(info));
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
            m if stdlib::is_stdlib(m) => {
                stdlib::fill(m, &dict);
                if m == "os" {
                    dict.borrow_mut()
                        .insert("path".into(), Value::Module(self.import("os.path", sp)?));
                }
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
        if !path.exists() && matches!(name.split('.').next(), Some("numpy" | "scipy")) {
            return Err(self.err(
                sp,
                format!("cannot import '{name}': esys-rs's built-in deck reader has no {}; decks that need it will run on the CPython front end (esys.lsm as a Python module), which is not built yet", name.split('.').next().unwrap_or(name)),
            ));
        }
        if !path.exists() {
            return Err(self.err(
                sp,
                format!(
                    "cannot import '{name}': esys-rs provides esys.lsm, esys.lsm.util, esys.lsm.geometry, math, sys, os, os.path, shutil, time and random, and no '{}' exists beside the deck",
                    path.file_name().unwrap().to_string_lossy()
                ),
            ));
        }
        let src = Source::read(&path)?;
        let stmts = Rc::new(super::parse(&src)?);
        self.parsed.push((src.clone(), stmts.clone()));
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
            // the base of new-style classes (`class Loader(object):`), with nothing in it
            "object" => {
                return Ok(Value::Class(Rc::new(Class {
                    name: "object".into(),
                    bases: Vec::new(),
                    attrs: RefCell::new(HashMap::new()),
                })))
            }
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
        // without a condition the list has one item per item of the range: too many is known
        // now, not after minutes of work (a generator expression is evaluated as this list)
        if let (Value::Range(a, b, st), None) = (&it, cond) {
            let n = range_len(*a, *b, *st);
            self.check_items(
                "this comprehension (or generator expression)",
                n.min(usize::MAX as u128) as usize,
                *sp,
            )?;
        }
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
            Value::Dict(_) | Value::Namespace(_) => {
                let found = match o {
                    Value::Dict(d) => d
                        .borrow()
                        .iter()
                        .find(|(k, _)| values_eq(k, &i))
                        .map(|(_, v)| v.clone()),
                    Value::Namespace(d) => match &i {
                        Value::Str(k) => d.borrow().get(&**k).cloned(),
                        _ => None,
                    },
                    _ => None,
                };
                found.ok_or_else(|| match self.repr(&i, sp) {
                    Ok(k) => self.err(sp, format!("KeyError: {k}")),
                    Err(e) => e,
                })
            }
            Value::Obj(x) if lsm::items_of(x).is_some() => {
                let items = lsm::items_of(x).unwrap_or_default();
                let k = self.index(&i, items.len(), sp)?;
                Ok(host::from_val(items[k].clone()))
            }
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
            Value::Namespace(d) => d.borrow().len(),
            _ => 0,
        };
        self.charge(copied.saturating_mul(limits::CHECK_ITEM_COST), sp)?;
        match v {
            Value::List(l) => Ok(l.borrow().clone()),
            Value::Tuple(t) => Ok(t.as_ref().clone()),
            Value::Str(s) => Ok(s.chars().map(|c| Value::str(&c.to_string())).collect()),
            Value::Dict(d) => Ok(d.borrow().iter().map(|(k, _)| k.clone()).collect()),
            Value::Namespace(d) => Ok(namespace_pairs(d).into_iter().map(|(k, _)| k).collect()),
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
            Value::Obj(o) => match lsm::items_of(o) {
                Some(items) => Ok(items.into_iter().map(host::from_val).collect()),
                None => Err(self.err(sp, format!("a {} is not iterable", v.type_name()))),
            },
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
                    Value::Namespace(d) => match a {
                        Value::Str(k) => d.borrow().contains_key(&**k),
                        _ => false,
                    },
                    Value::Range(lo, hi, st) => {
                        let x = match a {
                            Value::Float(f) => {
                                arith::float_to_int(*f).ok().filter(|&i| i as f64 == *f)
                            }
                            other => other.as_i64(),
                        };
                        x.is_some_and(|x| range_contains(*lo, *hi, *st, x))
                    }
                    Value::Obj(o) => lsm::items_of(o)
                        .unwrap_or_default()
                        .into_iter()
                        .any(|x| values_eq(&host::from_val(x), a)),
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
                    // a method of the esys.lsm base class the instance's __init__ built
                    None if inst.attrs.borrow().contains_key(API_BASE) => {
                        let base = inst.attrs.borrow()[API_BASE].clone();
                        Ok(Value::NativeMethod(Box::new(base), Rc::from(name)))
                    }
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
            Value::ApiClass(c) if lsm::class_attr(c, name).is_some() => Ok(host::from_val(
                lsm::class_attr(c, name).unwrap_or(lsm::Val::None),
            )),
            Value::ApiClass(_) if name == "__init__" => {
                Ok(Value::NativeMethod(Box::new(o.clone()), Rc::from(name)))
            }
            // an LsmMpi method esys-rs lacks is an error where it is named
            Value::Obj(lsm::Obj::Sim(m)) => {
                lsm::method_check(&lsm::Val::Obj(lsm::Obj::Sim(m.clone())), name)
                    .map_err(|e| self.err(sp, e))?;
                Ok(Value::NativeMethod(Box::new(o.clone()), Rc::from(name)))
            }
            Value::Str(_)
            | Value::List(_)
            | Value::Dict(_)
            | Value::Namespace(_)
            | Value::Vec3(_)
            | Value::BBox(..)
            | Value::Obj(_)
            | Value::File(_)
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
                self.lsm_call(None, name, pos, kw, sp, &arg_sp, args)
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
        (Value::Obj(x), Value::Obj(y)) => lsm::obj_eq(x, y),
        _ => match (a.as_f64(), b.as_f64()) {
            (Some(x), Some(y)) => x == y,
            _ => false,
        },
    }
}
