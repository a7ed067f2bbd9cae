//! Syntax tree of the Python subset that ESyS decks use. Every node keeps its byte span so the
//! evaluator can point at the exact expression that failed.

#[derive(Debug, Clone, Copy, Default)]
pub struct Sp {
    pub start: usize,
    pub end: usize,
}

#[derive(Debug, Clone)]
pub enum Expr {
    Name(String, Sp),
    Int(i64, Sp),
    Float(f64, Sp),
    Str(String, Sp),
    List(Vec<Expr>, Sp),
    Tuple(Vec<Expr>, Sp),
    Dict(Vec<(Expr, Expr)>, Sp),
    Attr(Box<Expr>, String, Sp),
    Subscript(Box<Expr>, Box<Expr>, Sp),
    Slice(Option<Box<Expr>>, Option<Box<Expr>>, Option<Box<Expr>>, Sp),
    Call(Box<Expr>, Vec<Arg>, Sp),
    Unary(&'static str, Box<Expr>, Sp),
    Binary(&'static str, Box<Expr>, Box<Expr>, Sp),
    /// Chained comparison `a < b <= c`.
    Compare(Box<Expr>, Vec<(&'static str, Expr)>, Sp),
    And(Box<Expr>, Box<Expr>, Sp),
    Or(Box<Expr>, Box<Expr>, Sp),
    IfExp(Box<Expr>, Box<Expr>, Box<Expr>, Sp),
    /// `[elt for target in iter if cond]`
    ListComp(Box<Expr>, Box<Expr>, Box<Expr>, Option<Box<Expr>>, Sp),
    Lambda(Vec<Param>, Box<Expr>, Sp),
}

impl Stmt {
    /// The statement's own expressions and the blocks nested in it.
    pub fn parts(&self) -> (Vec<&Expr>, Vec<&[Stmt]>) {
        use Stmt::*;
        match self {
            Expr(e) => (vec![e], vec![]),
            Assign(ts, v, _) => (ts.iter().chain([v]).collect(), vec![]),
            AugAssign(t, _, v, _) => (vec![t, v], vec![]),
            If(arms, other, _) => (
                arms.iter().map(|(c, _)| c).collect(),
                arms.iter()
                    .map(|(_, b)| b.as_slice())
                    .chain(other.as_deref())
                    .collect(),
            ),
            For(t, it, body, other, _) => (
                vec![t, it],
                [body.as_slice()]
                    .into_iter()
                    .chain(other.as_deref())
                    .collect(),
            ),
            While(c, body, _) => (vec![c], vec![body.as_slice()]),
            With(items, body, _) => (
                items
                    .iter()
                    .flat_map(|(e, t)| std::iter::once(e).chain(t.as_ref()))
                    .collect(),
                vec![body.as_slice()],
            ),
            Return(e, _) | Raise(e, _) => (e.iter().collect(), vec![]),
            Def(f) => (vec![], vec![f.body.as_slice()]),
            Class(_, bases, body, _) => (bases.iter().collect(), vec![body.as_slice()]),
            Print(es, _, _) | Del(es, _) => (es.iter().collect(), vec![]),
            Assert(a, b, _) => ([a].into_iter().chain(b.as_ref()).collect(), vec![]),
            Break(_) | Continue(_) | Pass | Import(..) | FromImport(..) | Global(_) => {
                (vec![], vec![])
            }
        }
    }
}

impl Expr {
    /// A comprehension whose span ends at `end` (its closing bracket).
    pub fn with_end(self, end: usize) -> Expr {
        match self {
            Expr::ListComp(a, b, c, d, s) => Expr::ListComp(
                a,
                b,
                c,
                d,
                Sp {
                    start: s.start,
                    end,
                },
            ),
            other => other,
        }
    }

    pub fn sp(&self) -> Sp {
        use Expr::*;
        match self {
            Name(_, s)
            | Int(_, s)
            | Float(_, s)
            | Str(_, s)
            | List(_, s)
            | Tuple(_, s)
            | Dict(_, s) => *s,
            Attr(_, _, s)
            | Subscript(_, _, s)
            | Slice(_, _, _, s)
            | Call(_, _, s)
            | Unary(_, _, s) => *s,
            Binary(_, _, _, s)
            | Compare(_, _, s)
            | And(_, _, s)
            | Or(_, _, s)
            | IfExp(_, _, _, s) => *s,
            ListComp(_, _, _, _, s) | Lambda(_, _, s) => *s,
        }
    }
}

#[derive(Debug, Clone)]
pub enum Arg {
    Pos(Expr),
    Kw(String, Expr, Sp),
    Star(Expr),
    StarStar(Expr),
}

#[derive(Debug, Clone)]
pub struct Param {
    pub name: String,
    pub default: Option<Expr>,
    /// `*args`
    pub star: bool,
    /// `**kwargs`
    pub starstar: bool,
}

#[derive(Debug, Clone)]
pub enum Stmt {
    Expr(Expr),
    /// `a = b = value`; each target may be a tuple/list for unpacking.
    Assign(Vec<Expr>, Expr, Sp),
    AugAssign(Expr, &'static str, Expr, Sp),
    If(Vec<(Expr, Vec<Stmt>)>, Option<Vec<Stmt>>, Sp),
    For(Expr, Expr, Vec<Stmt>, Option<Vec<Stmt>>, Sp),
    While(Expr, Vec<Stmt>, Sp),
    /// `with a as x, b as y:` (files only): each item's expression and optional target.
    With(Vec<(Expr, Option<Expr>)>, Vec<Stmt>, Sp),
    Break(Sp),
    Continue(Sp),
    Pass,
    Return(Option<Expr>, Sp),
    Def(std::rc::Rc<FuncDef>),
    Class(String, Vec<Expr>, Vec<Stmt>, Sp),
    /// `import a.b as c`: (dotted module, alias)
    Import(Vec<(String, Option<String>, Sp)>, Sp),
    /// `from m import a as b, *`
    FromImport(String, Vec<(String, Option<String>)>, Sp),
    /// Python 2 `print x, y` (trailing comma = no newline) and Python 3 `print(...)` both end here
    /// only in the Python 2 form; the call form is an ordinary call.
    Print(Vec<Expr>, bool, Sp),
    Global(Vec<String>),
    Del(Vec<Expr>, Sp),
    Assert(Expr, Option<Expr>, Sp),
    Raise(Option<Expr>, Sp),
}

#[derive(Debug)]
pub struct FuncDef {
    pub name: String,
    pub params: Vec<Param>,
    pub body: Vec<Stmt>,
    pub sp: Sp,
}

impl Expr {
    /// The direct sub-expressions (operands, items, arguments, lambda defaults and body).
    pub fn children(&self) -> Vec<&Expr> {
        use Expr::*;
        let mut out: Vec<&Expr> = Vec::new();
        match self {
            Name(..) | Int(..) | Float(..) | Str(..) => {}
            List(v, _) | Tuple(v, _) => out.extend(v.iter()),
            Dict(kv, _) => kv.iter().for_each(|(k, v)| out.extend([k, v])),
            Attr(a, _, _) | Unary(_, a, _) => out.push(a),
            Subscript(a, b, _) | Binary(_, a, b, _) | And(a, b, _) | Or(a, b, _) => {
                out.extend([&**a, &**b])
            }
            Slice(a, b, c, _) => out.extend([a, b, c].into_iter().flatten().map(|x| &**x)),
            Call(f, args, _) => {
                out.push(f);
                out.extend(args.iter().map(|a| match a {
                    Arg::Pos(e) | Arg::Kw(_, e, _) | Arg::Star(e) | Arg::StarStar(e) => e,
                }));
            }
            Compare(a, rest, _) => {
                out.push(a);
                out.extend(rest.iter().map(|(_, e)| e));
            }
            IfExp(a, b, c, _) => out.extend([&**a, &**b, &**c]),
            ListComp(a, b, c, d, _) => {
                out.extend([&**a, &**b, &**c]);
                out.extend(d.as_deref());
            }
            Lambda(ps, body, _) => {
                out.extend(ps.iter().filter_map(|p| p.default.as_ref()));
                out.push(body);
            }
        }
        out
    }

    /// Height of the tree (a leaf is 1), computed without recursion so that any tree can be
    /// measured.
    pub fn height(&self) -> usize {
        let mut best = 0;
        let mut todo = vec![(self, 1usize)];
        while let Some((e, h)) = todo.pop() {
            best = best.max(h);
            todo.extend(e.children().into_iter().map(|c| (c, h + 1)));
        }
        best
    }
}
