//! The builtin functions of the deck language (`print`, `range`, `len`, ...) and `math`.

use super::*;

impl Interp {
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    pub(super) fn builtin(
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
        if let Some(r) = self.stdlib(name, &pos, &kw, sp) {
            return r;
        }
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
                    Value::Namespace(d) => d.borrow().len(),
                    Value::Vec3(_) => 3,
                    Value::List(l) => l.borrow().len(),
                    Value::Tuple(t) => t.len(),
                    Value::Obj(o) if lsm::items_of(o).is_some() => {
                        lsm::items_of(o).map_or(0, |v| v.len())
                    }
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
                    "sorted" => Ok(Value::list(self.sort_with(items, &kw, sp)?)),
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
            // Python 2's map and filter (lists), any and all
            "map" | "filter" => {
                if pos.len() < 2 || !kw.is_empty() {
                    return Err(self.err(sp, format!("{name}() takes a function and an iterable")));
                }
                let f = pos[0].clone();
                let seqs: Vec<Vec<Value>> = pos[1..]
                    .iter()
                    .map(|v| self.iterate(v, sp))
                    .collect::<R<_>>()?;
                let n = seqs.iter().map(|s| s.len()).min().unwrap_or(0);
                let mut out = Vec::with_capacity(n);
                for k in 0..n {
                    let args: Vec<Value> = seqs.iter().map(|s| s[k].clone()).collect();
                    if name == "map" {
                        out.push(self.call(f.clone(), args, vec![], sp)?);
                        continue;
                    }
                    let keep = match f {
                        Value::None => args[0].truthy(),
                        _ => self.call(f.clone(), args.clone(), vec![], sp)?.truthy(),
                    };
                    if keep {
                        out.push(args[0].clone());
                    }
                }
                Ok(Value::list(out))
            }
            "any" | "all" => {
                let items = self.iterate(&one(self)?, sp)?;
                let want = name == "any";
                Ok(Value::Bool(
                    items.iter().any(|v| v.truthy() == want) == want,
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
            "globals" => Ok(Value::Namespace(self.frame().globals.clone())),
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
}

pub(super) const BUILTINS: &[&str] = &[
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
    "map",
    "filter",
    "any",
    "all",
    "dict",
    "isinstance",
    "hasattr",
    "pow",
    "divmod",
    "globals",
    "open",
];

pub(super) const MATH_FUNCS: &[&str] = &[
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
