//! Deck parser: tokens -> [`ast`](super::ast), by recursive descent following Python's grammar
//! (precedence from lowest: lambda, if-else, or, and, not, comparisons, `|`, `^`, `&`, shifts,
//! `+ -`, `* / // %`, unary, `**`, primaries). Constructs outside the subset ESyS decks use are rejected with
//! an error naming the construct, never skipped.

use super::ast::*;
use super::lexer::{Tok, Token};
use super::limits::MAX_EXPR_DEPTH;
use crate::error::{Error, Result, Source};
use std::rc::Rc;
use std::sync::Arc;

pub struct Parser<'a> {
    toks: &'a [Token],
    pos: usize,
    src: &'a Arc<Source>,
    /// Recursive descents in flight (`expr`, unary operators, `not`), bounded by
    /// [`MAX_EXPR_DEPTH`] so that no input can overflow the parser's stack.
    depth: usize,
}

const UNSUPPORTED: &[(&str, &str)] = &[
    ("try", "'try'/'except' blocks"),
    ("yield", "generators ('yield')"),
    ("async", "'async'"),
    ("await", "'await'"),
    ("nonlocal", "'nonlocal'"),
    ("exec", "'exec'"),
];

fn sp(a: usize, b: usize) -> Sp {
    Sp { start: a, end: b }
}

impl<'a> Parser<'a> {
    pub fn new(toks: &'a [Token], src: &'a Arc<Source>) -> Self {
        Parser {
            toks,
            pos: 0,
            src,
            depth: 0,
        }
    }

    fn peek(&self) -> &Tok {
        &self.toks[self.pos].tok
    }
    fn peek_at(&self, k: usize) -> &Tok {
        &self.toks[(self.pos + k).min(self.toks.len() - 1)].tok
    }
    fn start(&self) -> usize {
        self.toks[self.pos].start
    }
    fn prev_end(&self) -> usize {
        if self.pos == 0 {
            0
        } else {
            self.toks[self.pos - 1].end
        }
    }
    fn bump(&mut self) -> Token {
        let t = self.toks[self.pos].clone();
        if self.pos < self.toks.len() - 1 {
            self.pos += 1;
        }
        t
    }
    fn is_op(&self, op: &str) -> bool {
        matches!(self.peek(), Tok::Op(o) if *o == op)
    }
    fn is_kw(&self, kw: &str) -> bool {
        matches!(self.peek(), Tok::Name(n) if n == kw)
    }
    fn eat_op(&mut self, op: &str) -> bool {
        if self.is_op(op) {
            self.bump();
            true
        } else {
            false
        }
    }
    fn eat_kw(&mut self, kw: &str) -> bool {
        if self.is_kw(kw) {
            self.bump();
            true
        } else {
            false
        }
    }
    fn describe(t: &Tok) -> String {
        match t {
            Tok::Name(n) => format!("'{n}'"),
            Tok::Int(i) => format!("'{i}'"),
            Tok::Float(f) => format!("'{f}'"),
            Tok::Str(_) => "a string".into(),
            Tok::Op(o) => format!("'{o}'"),
            Tok::Newline => "end of line".into(),
            Tok::Indent => "an indented block".into(),
            Tok::Dedent => "end of the indented block".into(),
            Tok::Eof => "end of file".into(),
        }
    }
    fn err_here(&self, msg: String) -> Error {
        let t = &self.toks[self.pos];
        Error::at(&super::span(self.src, t.start, t.end.max(t.start + 1)), msg)
    }

    fn too_deep(&self) -> Error {
        self.err_here(format!(
            "expression nested too deeply: esys-rs allows {MAX_EXPR_DEPTH} levels (CPython's compiler stops at a few thousand); split it into several statements"
        ))
    }

    /// Run one recursive descent, counted against [`MAX_EXPR_DEPTH`].
    fn nested(&mut self, f: fn(&mut Self) -> Result<Expr>) -> Result<Expr> {
        if self.depth >= MAX_EXPR_DEPTH {
            return Err(self.too_deep());
        }
        self.depth += 1;
        let r = f(self);
        self.depth -= 1;
        r
    }

    /// A left-deep chain (`a + b + c`, `a.b.c`, `f()()`) grows its tree without recursing in the
    /// parser, but the evaluator and the tree's drop recurse on it: keep its height, `h` (of
    /// `left`, measured on first use), within [`MAX_EXPR_DEPTH`] as it grows by `right`.
    fn grow(&self, h: &mut Option<usize>, left: &Expr, right: Option<&Expr>) -> Result<()> {
        let hl = h.unwrap_or_else(|| left.height());
        let hn = hl.max(right.map_or(0, Expr::height)) + 1;
        if hn > MAX_EXPR_DEPTH {
            return Err(self.too_deep());
        }
        *h = Some(hn);
        Ok(())
    }
    fn expected(&self, what: &str) -> Error {
        self.err_here(format!(
            "expected {what}, found {}",
            Self::describe(self.peek())
        ))
    }
    fn expect_op(&mut self, op: &str) -> Result<()> {
        if self.eat_op(op) {
            Ok(())
        } else {
            Err(self.expected(&format!("'{op}'")))
        }
    }
    fn expect_name(&mut self) -> Result<String> {
        match self.peek().clone() {
            Tok::Name(n) if !is_keyword(&n) => {
                self.bump();
                Ok(n)
            }
            _ => Err(self.expected("a name")),
        }
    }

    pub fn parse_module(&mut self) -> Result<Vec<Stmt>> {
        let mut out = Vec::new();
        while !matches!(self.peek(), Tok::Eof) {
            if matches!(self.peek(), Tok::Newline) {
                self.bump();
                continue;
            }
            if matches!(self.peek(), Tok::Indent) {
                return Err(self.err_here("unexpected indent".into()));
            }
            self.statement(&mut out)?;
        }
        Ok(out)
    }

    fn block(&mut self) -> Result<Vec<Stmt>> {
        self.expect_op(":")?;
        let mut out = Vec::new();
        if !matches!(self.peek(), Tok::Newline) {
            // one-line suite: `if x: y = 1; z = 2`
            self.simple_statements(&mut out)?;
            return Ok(out);
        }
        self.bump();
        if !matches!(self.peek(), Tok::Indent) {
            return Err(self.expected("an indented block"));
        }
        self.bump();
        while !matches!(self.peek(), Tok::Dedent | Tok::Eof) {
            if matches!(self.peek(), Tok::Newline) {
                self.bump();
                continue;
            }
            self.statement(&mut out)?;
        }
        if matches!(self.peek(), Tok::Dedent) {
            self.bump();
        }
        Ok(out)
    }

    fn statement(&mut self, out: &mut Vec<Stmt>) -> Result<()> {
        let s0 = self.start();
        if matches!(self.peek(), Tok::Indent) {
            return Err(self.err_here(
                "unexpected indent: this line is indented more than the block it is in".into(),
            ));
        }
        if let Tok::Name(n) = self.peek().clone() {
            for (kw, what) in UNSUPPORTED {
                if n == *kw {
                    return Err(self.err_here(format!(
                        "unsupported Python construct: {what} are not part of the deck language esys-rs runs"
                    )));
                }
            }
            match n.as_str() {
                "if" => {
                    self.bump();
                    let mut arms = vec![(self.expr()?, self.block()?)];
                    let mut orelse = None;
                    loop {
                        if self.eat_kw("elif") {
                            arms.push((self.expr()?, self.block()?));
                        } else if self.eat_kw("else") {
                            orelse = Some(self.block()?);
                            break;
                        } else {
                            break;
                        }
                    }
                    out.push(Stmt::If(arms, orelse, sp(s0, self.prev_end())));
                    return Ok(());
                }
                "for" => {
                    self.bump();
                    let target = self.target_list()?;
                    if !self.eat_kw("in") {
                        return Err(self.expected("'in'"));
                    }
                    let iter = self.expr_list()?;
                    let body = self.block()?;
                    let orelse = if self.eat_kw("else") {
                        Some(self.block()?)
                    } else {
                        None
                    };
                    out.push(Stmt::For(
                        target,
                        iter,
                        body,
                        orelse,
                        sp(s0, self.prev_end()),
                    ));
                    return Ok(());
                }
                "with" => {
                    self.bump();
                    let mut items = Vec::new();
                    loop {
                        let e = self.expr()?;
                        let target = if self.eat_kw("as") {
                            Some(self.expr()?)
                        } else {
                            None
                        };
                        items.push((e, target));
                        if !self.eat_op(",") {
                            break;
                        }
                    }
                    let body = self.block()?;
                    out.push(Stmt::With(items, body, sp(s0, self.prev_end())));
                    return Ok(());
                }
                "while" => {
                    self.bump();
                    let cond = self.expr()?;
                    let body = self.block()?;
                    if self.is_kw("else") {
                        return Err(
                            self.err_here("unsupported Python construct: 'while ... else'".into())
                        );
                    }
                    out.push(Stmt::While(cond, body, sp(s0, self.prev_end())));
                    return Ok(());
                }
                "def" => {
                    self.bump();
                    let name = self.expect_name()?;
                    self.expect_op("(")?;
                    let params = self.params(")")?;
                    self.expect_op(")")?;
                    if self.eat_op("->") {
                        self.expr()?;
                    }
                    let body = self.block()?;
                    out.push(Stmt::Def(Rc::new(FuncDef {
                        name,
                        params,
                        body,
                        sp: sp(s0, self.prev_end()),
                    })));
                    return Ok(());
                }
                "class" => {
                    self.bump();
                    let name = self.expect_name()?;
                    let mut bases = Vec::new();
                    if self.eat_op("(") {
                        while !self.is_op(")") {
                            bases.push(self.expr()?);
                            if !self.eat_op(",") {
                                break;
                            }
                        }
                        self.expect_op(")")?;
                    }
                    let body = self.block()?;
                    out.push(Stmt::Class(name, bases, body, sp(s0, self.prev_end())));
                    return Ok(());
                }
                _ => {}
            }
        }
        if self.is_op("@") {
            return Err(self.err_here("unsupported Python construct: decorators ('@')".into()));
        }
        self.simple_statements(out)
    }

    fn simple_statements(&mut self, out: &mut Vec<Stmt>) -> Result<()> {
        loop {
            out.push(self.simple_statement()?);
            if self.eat_op(";") {
                if matches!(self.peek(), Tok::Newline | Tok::Eof) {
                    break;
                }
                continue;
            }
            break;
        }
        match self.peek() {
            Tok::Newline => {
                self.bump();
                Ok(())
            }
            Tok::Eof | Tok::Dedent => Ok(()),
            _ => Err(self.expected("end of line")),
        }
    }

    fn simple_statement(&mut self) -> Result<Stmt> {
        let s0 = self.start();
        if let Tok::Name(n) = self.peek().clone() {
            match n.as_str() {
                "pass" => {
                    self.bump();
                    return Ok(Stmt::Pass);
                }
                "break" => {
                    self.bump();
                    return Ok(Stmt::Break(sp(s0, self.prev_end())));
                }
                "continue" => {
                    self.bump();
                    return Ok(Stmt::Continue(sp(s0, self.prev_end())));
                }
                "return" => {
                    self.bump();
                    let v = if self.at_stmt_end() {
                        None
                    } else {
                        Some(self.expr_list()?)
                    };
                    return Ok(Stmt::Return(v, sp(s0, self.prev_end())));
                }
                "global" => {
                    self.bump();
                    let mut names = vec![self.expect_name()?];
                    while self.eat_op(",") {
                        names.push(self.expect_name()?);
                    }
                    return Ok(Stmt::Global(names));
                }
                "del" => {
                    self.bump();
                    let mut t = vec![self.expr()?];
                    while self.eat_op(",") {
                        t.push(self.expr()?);
                    }
                    return Ok(Stmt::Del(t, sp(s0, self.prev_end())));
                }
                "assert" => {
                    self.bump();
                    let c = self.expr()?;
                    let m = if self.eat_op(",") {
                        Some(self.expr()?)
                    } else {
                        None
                    };
                    return Ok(Stmt::Assert(c, m, sp(s0, self.prev_end())));
                }
                "raise" => {
                    self.bump();
                    let v = if self.at_stmt_end() {
                        None
                    } else {
                        Some(self.expr()?)
                    };
                    return Ok(Stmt::Raise(v, sp(s0, self.prev_end())));
                }
                "import" => {
                    self.bump();
                    let mut items = Vec::new();
                    loop {
                        let a = self.start();
                        let m = self.dotted_name()?;
                        let alias = if self.eat_kw("as") {
                            Some(self.expect_name()?)
                        } else {
                            None
                        };
                        items.push((m, alias, sp(a, self.prev_end())));
                        if !self.eat_op(",") {
                            break;
                        }
                    }
                    return Ok(Stmt::Import(items, sp(s0, self.prev_end())));
                }
                "from" => {
                    self.bump();
                    if self.is_op(".") {
                        return Err(
                            self.err_here("unsupported Python construct: relative imports".into())
                        );
                    }
                    let m = self.dotted_name()?;
                    if !self.eat_kw("import") {
                        return Err(self.expected("'import'"));
                    }
                    let mut names = Vec::new();
                    if self.eat_op("*") {
                        names.push(("*".to_string(), None));
                    } else {
                        let paren = self.eat_op("(");
                        loop {
                            let n = self.expect_name()?;
                            let alias = if self.eat_kw("as") {
                                Some(self.expect_name()?)
                            } else {
                                None
                            };
                            names.push((n, alias));
                            if !self.eat_op(",") || (paren && self.is_op(")")) {
                                break;
                            }
                        }
                        if paren {
                            self.expect_op(")")?;
                        }
                    }
                    return Ok(Stmt::FromImport(m, names, sp(s0, self.prev_end())));
                }
                "print" if !matches!(self.peek_at(1), Tok::Op("(" | "=" | "." | "[")) => {
                    // Python 2 print statement
                    self.bump();
                    if self.is_op(">>") {
                        return Err(self.err_here(
                            "unsupported Python construct: 'print >>file' redirection".into(),
                        ));
                    }
                    let mut items = Vec::new();
                    let mut trailing = false;
                    while !self.at_stmt_end() {
                        items.push(self.expr()?);
                        trailing = false;
                        if self.eat_op(",") {
                            trailing = true;
                        } else {
                            break;
                        }
                    }
                    return Ok(Stmt::Print(items, !trailing, sp(s0, self.prev_end())));
                }
                _ => {}
            }
        }
        let first = self.expr_list_star()?;
        if let Tok::Op(op) = self.peek().clone() {
            if op.len() >= 2 && op.ends_with('=') && !matches!(op, "==" | "!=" | "<=" | ">=") {
                self.bump();
                check_target(&first, self.src)?;
                let value = self.expr_list()?;
                let bop: &'static str = &op[..op.len() - 1];
                return Ok(Stmt::AugAssign(first, bop, value, sp(s0, self.prev_end())));
            }
        }
        if self.is_op("=") {
            let mut targets = vec![first];
            let mut value;
            loop {
                self.bump();
                value = self.expr_list_star()?;
                if self.is_op("=") {
                    targets.push(value);
                } else {
                    break;
                }
            }
            for t in &targets {
                check_target(t, self.src)?;
            }
            return Ok(Stmt::Assign(targets, value, sp(s0, self.prev_end())));
        }
        Ok(Stmt::Expr(first))
    }

    fn at_stmt_end(&self) -> bool {
        matches!(self.peek(), Tok::Newline | Tok::Eof | Tok::Dedent) || self.is_op(";")
    }

    fn dotted_name(&mut self) -> Result<String> {
        let mut n = self.expect_name()?;
        while self.eat_op(".") {
            n.push('.');
            n.push_str(&self.expect_name()?);
        }
        Ok(n)
    }

    fn params(&mut self, close: &str) -> Result<Vec<Param>> {
        let mut ps = Vec::new();
        while !self.is_op(close) {
            let star = self.eat_op("*");
            let starstar = !star && self.eat_op("**");
            let name = self.expect_name()?;
            let default = if self.eat_op("=") {
                Some(self.expr()?)
            } else {
                None
            };
            ps.push(Param {
                name,
                default,
                star,
                starstar,
            });
            if !self.eat_op(",") {
                break;
            }
        }
        Ok(ps)
    }

    /// Targets of a `for`: `a`, `a, b`, `(a, b)`.
    fn target_list(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let first = self.bitor()?;
        if !self.is_op(",") {
            check_target(&first, self.src)?;
            return Ok(first);
        }
        let mut items = vec![first];
        while self.eat_op(",") {
            if self.is_kw("in") {
                break;
            }
            items.push(self.bitor()?);
        }
        let t = Expr::Tuple(items, sp(s0, self.prev_end()));
        check_target(&t, self.src)?;
        Ok(t)
    }

    /// `a, b, c` as a tuple (or a single expression).
    fn expr_list(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let first = self.expr()?;
        if !self.is_op(",") {
            return Ok(first);
        }
        let mut items = vec![first];
        while self.eat_op(",") {
            if self.at_stmt_end() || self.is_op("=") || self.is_op(")") || self.is_op(":") {
                break;
            }
            items.push(self.expr()?);
        }
        Ok(Expr::Tuple(items, sp(s0, self.prev_end())))
    }

    fn expr_list_star(&mut self) -> Result<Expr> {
        if self.is_op("*") {
            return Err(
                self.err_here("unsupported Python construct: starred assignment targets".into())
            );
        }
        self.expr_list()
    }

    pub fn expr(&mut self) -> Result<Expr> {
        self.nested(Self::expr_inner)
    }

    fn expr_inner(&mut self) -> Result<Expr> {
        let s0 = self.start();
        if self.eat_kw("lambda") {
            let params = self.params(":")?;
            self.expect_op(":")?;
            let body = self.expr()?;
            return Ok(Expr::Lambda(
                params,
                Box::new(body),
                sp(s0, self.prev_end()),
            ));
        }
        let e = self.or_test()?;
        if self.is_kw("if") {
            self.bump();
            let cond = self.or_test()?;
            if !self.eat_kw("else") {
                return Err(self.expected("'else' of the conditional expression"));
            }
            let other = self.expr()?;
            return Ok(Expr::IfExp(
                Box::new(cond),
                Box::new(e),
                Box::new(other),
                sp(s0, self.prev_end()),
            ));
        }
        Ok(e)
    }

    fn or_test(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let mut e = self.and_test()?;
        let mut h = None;
        while self.eat_kw("or") {
            let r = self.and_test()?;
            self.grow(&mut h, &e, Some(&r))?;
            e = Expr::Or(Box::new(e), Box::new(r), sp(s0, self.prev_end()));
        }
        Ok(e)
    }

    fn and_test(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let mut e = self.not_test()?;
        let mut h = None;
        while self.eat_kw("and") {
            let r = self.not_test()?;
            self.grow(&mut h, &e, Some(&r))?;
            e = Expr::And(Box::new(e), Box::new(r), sp(s0, self.prev_end()));
        }
        Ok(e)
    }

    fn not_test(&mut self) -> Result<Expr> {
        let s0 = self.start();
        if self.eat_kw("not") {
            let e = self.nested(Self::not_test)?;
            return Ok(Expr::Unary("not", Box::new(e), sp(s0, self.prev_end())));
        }
        self.comparison()
    }

    fn comparison(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let first = self.bitor()?;
        let mut rest = Vec::new();
        loop {
            let op: &'static str = match self.peek() {
                Tok::Op(o @ ("<" | ">" | "==" | "!=" | "<=" | ">=" | "<>")) => {
                    let o: &'static str = if *o == "<>" { "!=" } else { o };
                    self.bump();
                    o
                }
                Tok::Name(n) if n == "in" => {
                    self.bump();
                    "in"
                }
                Tok::Name(n)
                    if n == "not" && matches!(self.peek_at(1), Tok::Name(m) if m == "in") =>
                {
                    self.bump();
                    self.bump();
                    "not in"
                }
                Tok::Name(n) if n == "is" => {
                    self.bump();
                    if self.eat_kw("not") {
                        "is not"
                    } else {
                        "is"
                    }
                }
                _ => break,
            };
            rest.push((op, self.bitor()?));
        }
        if rest.is_empty() {
            Ok(first)
        } else {
            Ok(Expr::Compare(
                Box::new(first),
                rest,
                sp(s0, self.prev_end()),
            ))
        }
    }

    fn binary_level(
        &mut self,
        ops: &[&'static str],
        next: fn(&mut Self) -> Result<Expr>,
    ) -> Result<Expr> {
        let s0 = self.start();
        let mut e = next(self)?;
        let mut h = None;
        'outer: loop {
            for op in ops {
                if self.is_op(op) {
                    self.bump();
                    let r = next(self)?;
                    self.grow(&mut h, &e, Some(&r))?;
                    e = Expr::Binary(op, Box::new(e), Box::new(r), sp(s0, self.prev_end()));
                    continue 'outer;
                }
            }
            return Ok(e);
        }
    }

    fn bitor(&mut self) -> Result<Expr> {
        self.binary_level(&["|"], Self::bitxor)
    }
    fn bitxor(&mut self) -> Result<Expr> {
        self.binary_level(&["^"], Self::bitand)
    }
    fn bitand(&mut self) -> Result<Expr> {
        self.binary_level(&["&"], Self::shift)
    }
    fn shift(&mut self) -> Result<Expr> {
        self.binary_level(&["<<", ">>"], Self::arith)
    }
    fn arith(&mut self) -> Result<Expr> {
        self.binary_level(&["+", "-"], Self::term)
    }
    fn term(&mut self) -> Result<Expr> {
        self.binary_level(&["*", "//", "/", "%"], Self::factor)
    }

    fn factor(&mut self) -> Result<Expr> {
        let s0 = self.start();
        for op in ["-", "+", "~"] {
            if self.eat_op(op) {
                let e = self.nested(Self::factor)?;
                let op: &'static str = match op {
                    "-" => "-",
                    "+" => "+",
                    _ => "~",
                };
                return Ok(Expr::Unary(op, Box::new(e), sp(s0, self.prev_end())));
            }
        }
        self.power()
    }

    fn power(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let base = self.primary()?;
        if self.eat_op("**") {
            let exp = self.nested(Self::factor)?;
            return Ok(Expr::Binary(
                "**",
                Box::new(base),
                Box::new(exp),
                sp(s0, self.prev_end()),
            ));
        }
        Ok(base)
    }

    fn primary(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let mut e = self.atom()?;
        let mut h = None;
        loop {
            if self.is_op(".") || self.is_op("(") || self.is_op("[") {
                // the arguments and index are measured when they are parsed (via `expr`)
                self.grow(&mut h, &e, None)?;
            }
            if self.eat_op(".") {
                let n = match self.peek().clone() {
                    Tok::Name(n) => {
                        self.bump();
                        n
                    }
                    _ => return Err(self.expected("an attribute name")),
                };
                e = Expr::Attr(Box::new(e), n, sp(s0, self.prev_end()));
            } else if self.eat_op("(") {
                let args = self.call_args()?;
                self.expect_op(")")?;
                e = Expr::Call(Box::new(e), args, sp(s0, self.prev_end()));
            } else if self.eat_op("[") {
                let idx = self.subscript()?;
                self.expect_op("]")?;
                e = Expr::Subscript(Box::new(e), Box::new(idx), sp(s0, self.prev_end()));
            } else {
                return Ok(e);
            }
        }
    }

    fn subscript(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let lo = if self.is_op(":") {
            None
        } else {
            Some(Box::new(self.expr()?))
        };
        if !self.eat_op(":") {
            let lo = lo.expect("an index expression was parsed");
            if self.is_op(",") {
                return Err(self.err_here(
                    "unsupported Python construct: multi-dimensional subscripts".into(),
                ));
            }
            return Ok(*lo);
        }
        let hi = if self.is_op("]") || self.is_op(":") {
            None
        } else {
            Some(Box::new(self.expr()?))
        };
        let step = if self.eat_op(":") && !self.is_op("]") {
            Some(Box::new(self.expr()?))
        } else {
            None
        };
        Ok(Expr::Slice(lo, hi, step, sp(s0, self.prev_end())))
    }

    /// The rest of a comprehension after `item for`: `target in iter [if cond]`. A generator
    /// expression is evaluated as a list comprehension (the deck language has no lazy
    /// generators; every use decks make of them consumes them whole).
    fn comprehension(&mut self, item: Expr, s0: usize) -> Result<Expr> {
        let target = self.target_list()?;
        if !self.eat_kw("in") {
            return Err(self.expected("'in'"));
        }
        let iter = self.or_test()?;
        let cond = if self.eat_kw("if") {
            Some(Box::new(self.or_test()?))
        } else {
            None
        };
        if self.is_kw("for") {
            return Err(self.err_here("unsupported Python construct: nested comprehensions".into()));
        }
        Ok(Expr::ListComp(
            Box::new(item),
            Box::new(target),
            Box::new(iter),
            cond,
            sp(s0, self.prev_end()),
        ))
    }

    fn call_args(&mut self) -> Result<Vec<Arg>> {
        let mut args = Vec::new();
        while !self.is_op(")") {
            let a0 = self.start();
            if self.eat_op("**") {
                args.push(Arg::StarStar(self.expr()?));
            } else if self.eat_op("*") {
                args.push(Arg::Star(self.expr()?));
            } else if matches!(self.peek(), Tok::Name(_)) && matches!(self.peek_at(1), Tok::Op("="))
            {
                let n = self.expect_name()?;
                self.bump();
                let v = self.expr()?;
                args.push(Arg::Kw(n, v, sp(a0, self.prev_end())));
            } else {
                let v = self.expr()?;
                // a generator expression as an argument is evaluated as the list it yields
                // (what `join`, `sum`, `sorted`, `min`, `max`, `list` and `tuple` take)
                let v = if self.eat_kw("for") {
                    self.comprehension(v, a0)?
                } else {
                    v
                };
                args.push(Arg::Pos(v));
            }
            if !self.eat_op(",") {
                break;
            }
        }
        Ok(args)
    }

    fn atom(&mut self) -> Result<Expr> {
        let s0 = self.start();
        let t = self.peek().clone();
        match t {
            Tok::Int(i) => {
                self.bump();
                Ok(Expr::Int(i, sp(s0, self.prev_end())))
            }
            Tok::Float(f) => {
                self.bump();
                Ok(Expr::Float(f, sp(s0, self.prev_end())))
            }
            Tok::Str(mut s) => {
                self.bump();
                // adjacent literals concatenate
                while let Tok::Str(more) = self.peek().clone() {
                    self.bump();
                    s.push_str(&more);
                }
                Ok(Expr::Str(s, sp(s0, self.prev_end())))
            }
            Tok::Name(n) => {
                if is_keyword(&n) && !matches!(n.as_str(), "None" | "True" | "False") {
                    for (kw, what) in UNSUPPORTED {
                        if n == *kw {
                            return Err(
                                self.err_here(format!("unsupported Python construct: {what}"))
                            );
                        }
                    }
                    return Err(self.expected("an expression"));
                }
                self.bump();
                Ok(Expr::Name(n, sp(s0, self.prev_end())))
            }
            Tok::Op("(") => {
                self.bump();
                if self.eat_op(")") {
                    return Ok(Expr::Tuple(vec![], sp(s0, self.prev_end())));
                }
                let first = self.expr()?;
                if self.eat_kw("for") {
                    let c = self.comprehension(first, s0)?;
                    self.expect_op(")")?;
                    return Ok(c.with_end(self.prev_end()));
                }
                if self.eat_op(")") {
                    return Ok(first);
                }
                let mut items = vec![first];
                while self.eat_op(",") {
                    if self.is_op(")") {
                        break;
                    }
                    items.push(self.expr()?);
                }
                self.expect_op(")")?;
                Ok(Expr::Tuple(items, sp(s0, self.prev_end())))
            }
            Tok::Op("[") => {
                self.bump();
                let mut items = Vec::new();
                if !self.is_op("]") {
                    let first = self.expr()?;
                    if self.eat_kw("for") {
                        let c = self.comprehension(first, s0)?;
                        self.expect_op("]")?;
                        return Ok(c.with_end(self.prev_end()));
                    }
                    items.push(first);
                    while self.eat_op(",") {
                        if self.is_op("]") {
                            break;
                        }
                        items.push(self.expr()?);
                    }
                }
                self.expect_op("]")?;
                Ok(Expr::List(items, sp(s0, self.prev_end())))
            }
            Tok::Op("{") => {
                self.bump();
                let mut items = Vec::new();
                while !self.is_op("}") {
                    let k = self.expr()?;
                    if !self.is_op(":") {
                        return Err(
                            self.err_here("unsupported Python construct: set literals".into())
                        );
                    }
                    self.bump();
                    let v = self.expr()?;
                    items.push((k, v));
                    if !self.eat_op(",") {
                        break;
                    }
                }
                self.expect_op("}")?;
                Ok(Expr::Dict(items, sp(s0, self.prev_end())))
            }
            _ => Err(self.expected("an expression")),
        }
    }
}

fn is_keyword(n: &str) -> bool {
    matches!(
        n,
        "and"
            | "as"
            | "assert"
            | "break"
            | "class"
            | "continue"
            | "def"
            | "del"
            | "elif"
            | "else"
            | "except"
            | "finally"
            | "for"
            | "from"
            | "global"
            | "if"
            | "import"
            | "in"
            | "is"
            | "lambda"
            | "not"
            | "or"
            | "pass"
            | "raise"
            | "return"
            | "try"
            | "while"
            | "with"
            | "yield"
            | "None"
            | "True"
            | "False"
            | "nonlocal"
            | "async"
            | "await"
    )
}

fn check_target(e: &Expr, src: &Arc<Source>) -> Result<()> {
    match e {
        Expr::Name(..) | Expr::Attr(..) | Expr::Subscript(..) => Ok(()),
        Expr::Tuple(items, _) | Expr::List(items, _) => {
            items.iter().try_for_each(|i| check_target(i, src))
        }
        other => {
            let s = other.sp();
            Err(Error::at(
                &super::span(src, s.start, s.end),
                "cannot assign to this expression".to_string(),
            ))
        }
    }
}
