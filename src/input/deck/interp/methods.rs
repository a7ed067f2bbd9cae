//! Methods of the deck language's own values: `str`, `list`, `dict`, files; `esys.lsm`
//! objects go to the binding layer (`host.rs`).

use super::*;

impl Interp {
    #[allow(clippy::too_many_arguments)]
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    pub(super) fn native_method(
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
            // `Base.__init__(self, args)` of an esys.lsm class a deck class derives from
            // (`RndGrainGen`): the base object, kept on the instance for its methods
            Value::ApiClass(c) => {
                let Some(Value::Instance(inst)) = pos.first().cloned() else {
                    return Err(self.err(sp, format!("{c}.__init__() needs the instance first")));
                };
                let shifted = |k: Option<usize>| arg_sp(k.map(|k| k + 1));
                let base = self.lsm_call(None, c, pos[1..].to_vec(), kw, sp, &shifted, None)?;
                inst.attrs.borrow_mut().insert(API_BASE.into(), base);
                Ok(Value::None)
            }
            Value::Obj(_) | Value::Vec3(_) | Value::BBox(..) => {
                self.lsm_call(Some(&recv), name, pos, kw, sp, arg_sp, call_args)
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
                    let v = l.borrow().clone();
                    let v = self.sort_with(v, &kw, sp)?;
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
            Value::Namespace(d) => match name {
                "get" => Ok(match pos.first() {
                    Some(Value::Str(k)) => d.borrow().get(&**k).cloned(),
                    _ => None,
                }
                .unwrap_or(pos.get(1).cloned().unwrap_or(Value::None))),
                _ => {
                    let pairs = Value::Dict(Rc::new(RefCell::new(namespace_pairs(d))));
                    self.native_method(pairs, name, pos, kw, sp, arg_sp, call_args)
                }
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
            _ => Err(self.err(sp, format!("a {} has no method '{name}'", recv.type_name()))),
        }
    }

    /// `sorted(items, key=f, reverse=b)` and `list.sort(key=f, reverse=b)`.
    pub(super) fn sort_with(
        &mut self,
        items: Vec<Value>,
        kw: &[(String, Value)],
        sp: Sp,
    ) -> R<Vec<Value>> {
        let (mut key, mut reverse) = (Value::None, false);
        for (k, v) in kw {
            match k.as_str() {
                "key" => key = v.clone(),
                "reverse" => reverse = v.truthy(),
                _ => {
                    return Err(self.err(
                        sp,
                        format!("sort() got an unexpected keyword argument '{k}'"),
                    ))
                }
            }
        }
        let mut keyed = Vec::with_capacity(items.len());
        for x in items {
            let k = match &key {
                Value::None => x.clone(),
                f => self.call(f.clone(), vec![x.clone()], vec![], sp)?,
            };
            keyed.push((k, x));
        }
        self.sort_keyed(&mut keyed, reverse, sp)?;
        Ok(keyed.into_iter().map(|(_, x)| x).collect())
    }

    /// Python's sort: stable, by `<` alone (a NaN is only not less than anything), an
    /// error for values `<` is not defined between. A bottom-up merge sort of its own: Rust's
    /// sort may panic when the comparison is not a total order, and a NaN makes it none.
    ///
    /// Sort (key, item) pairs by key, stably (with `reverse`, equal keys keep their order too, as
    /// in Python).
    fn sort_keyed(&self, v: &mut Vec<(Value, Value)>, reverse: bool, sp: Sp) -> R<()> {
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
                    // the right run's item goes first only if strictly before: stable
                    let (a, b) = if reverse {
                        (&v[i].0, &v[j].0)
                    } else {
                        (&v[j].0, &v[i].0)
                    };
                    let right = lt(a, b).ok_or_else(|| {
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
}
