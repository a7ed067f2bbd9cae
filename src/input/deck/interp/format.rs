//! String formatting of the deck language: `%` (printf-style) and `str.format`, and the
//! float repr Python prints.

use super::*;

impl Interp {
    /// printf-style `%` formatting (`%d %i %f %e %g %s %r %x %%` with flags, width, precision).
    #[inline(never)] // keeps its large frame off the recursion path (see limits.rs)
    pub(super) fn percent_format(&self, f: &str, args: &Value, sp: Sp) -> R<String> {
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
    pub(super) fn str_format(
        &self,
        f: &str,
        pos: &[Value],
        kw: &[(String, Value)],
        sp: Sp,
    ) -> R<String> {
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
