//! TOML case mutators: string values carrying newlines, quotes, `..` and shell payloads (they
//! reach generated inputs and paths), numbers at the edges, arrays resized, keys renamed or
//! dropped, values of the wrong type.

use super::lines::line_spans;
use super::{Ctx, Mutator};
use crate::rng::Rng;

pub const MUTATORS: &[Mutator] = &[
    super::m("toml_string", string, 6),
    super::m("toml_array", array, 4),
    super::m("toml_key", key, 3),
    super::m("toml_type", wrong_type, 3),
    super::m("toml_table", table, 2),
];

const STRINGS: &[&str] = &[
    "\"a\\nimport os\\nos.system('touch pwned')\"",
    "\"a\\rshell touch pwned\"",
    "\"a\\\"b\"",
    "\"a'b\"",
    "\"..\"",
    "\"../../../tmp/esys_fuzz_escape\"",
    "\"/tmp/esys_fuzz_abs\"",
    "\"\"",
    "\"$(touch pwned)\"",
    "\"<script>x</script>\"",
    "\"a b\"",
    "\"é€😀\"",
    "\"missing.geo\"",
    "\"two_normal.toml\"",
    "'''multi\nline'''",
    "\"\\u0000\"",
    "\"x\" ",
];

/// Lines `key = value` (outside tables' headers), as (line span, value start).
fn assignments(d: &[u8]) -> Vec<(usize, usize, usize)> {
    line_spans(d)
        .into_iter()
        .filter_map(|(s, e)| {
            let l = &d[s..e];
            if l.starts_with(b"#") || l.starts_with(b"[") {
                return None;
            }
            let eq = l.iter().position(|&b| b == b'=')?;
            Some((s, e, s + eq + 1))
        })
        .collect()
}

/// Replace an assignment's value (up to the end of its line) with `v`.
fn set_value(d: &mut Vec<u8>, (_, e, v0): (usize, usize, usize), v: &str) {
    let end = if d[..e].ends_with(b"\n") { e - 1 } else { e };
    d.splice(v0..end, format!(" {v}").into_bytes());
}

fn string(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let a: Vec<_> = assignments(d)
        .into_iter()
        .filter(|&(_, e, v)| d[v..e].contains(&b'"'))
        .collect();
    if a.is_empty() {
        return false;
    }
    let x = *rng.pick(&a);
    let v = *rng.pick(STRINGS);
    set_value(d, x, v);
    true
}

const ARRAYS: &[&str] = &[
    "[]",
    "[0]",
    "[0, 0, 0]",
    "[nan, nan, nan, nan]",
    "[1, 0, 1, 0]",
    "[-1e308, 1e308, -1e308, 1e308]",
    "[[0, 0.1, 0.0, 0.0]]",
    "[[9223372036854775807, 0.1, 0.0, 0.0]]",
    "[[-1, 0.1, 0.0, 0.0]]",
    "[[0]]",
    "[[0, nan, inf, -inf], [1, 1e308, 0, 0]]",
    "[[0, 0.1, 0.0, 0.0], [0, -0.1, 0.0, 0.0]]",
    "[\"esys-rs\", \"nope\"]",
    "[\"esys-rs\", \"esys-rs\"]",
    "[1, \"a\", true]",
];

fn array(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let a: Vec<_> = assignments(d)
        .into_iter()
        .filter(|&(_, e, v)| d[v..e].contains(&b'['))
        .collect();
    let Some(&x) = (!a.is_empty()).then(|| rng.pick(&a)) else {
        return false;
    };
    let v = *rng.pick(ARRAYS);
    set_value(d, x, v);
    true
}

/// A key renamed to a near miss, doubled, or one the cases know added with an odd value.
fn key(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let a = assignments(d);
    if a.is_empty() {
        return false;
    }
    let (s, e, _) = *rng.pick(&a);
    let line = d[s..e].to_vec();
    match rng.below(3) {
        0 => d.insert(s, b'x'),
        1 => {
            d.splice(e..e, line);
        }
        _ => {
            let keys = [
                "every = 0",
                "nsteps = 0",
                "dt = 0.0",
                "kn = -1",
                "rho = 0",
                "every = -1",
                "nsteps = 9223372036854775807",
                "geo = \"\"",
                "kind = \"nope\"",
                "analytic = \"nope\"",
            ];
            let ins = format!("{}\n", rng.pick(&keys));
            d.splice(e..e, ins.into_bytes());
        }
    }
    true
}

fn wrong_type(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let a = assignments(d);
    if a.is_empty() {
        return false;
    }
    let x = *rng.pick(&a);
    let v = [
        "\"1\"",
        "true",
        "[]",
        "{}",
        "{ a = 1 }",
        "1979-05-27",
        "0",
        "nan",
    ];
    let v = *rng.pick(&v);
    set_value(d, x, v);
    true
}

/// A table header dropped, doubled or renamed.
fn table(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let heads: Vec<(usize, usize)> = line_spans(d)
        .into_iter()
        .filter(|&(s, _)| d[s] == b'[')
        .collect();
    if heads.is_empty() {
        return false;
    }
    let (s, e) = *rng.pick(&heads);
    let new: &[u8] = match rng.below(4) {
        0 => b"",
        1 => b"[physics]\n",
        2 => b"[[initial]]\n",
        _ => b"[nope]\n",
    };
    d.splice(s..e, new.iter().copied());
    true
}
