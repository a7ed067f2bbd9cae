//! Deck mutators: deep nesting, known-bad snippets, keyword-argument values, string contents,
//! huge counts and swapped names, inserted with the indentation of the line they land on so that
//! most mutants still parse and reach the evaluator.

use super::lines::{insert_point, line_spans, number_spans};
use super::{values, Ctx, Mutator};
use crate::rng::Rng;

pub const MUTATORS: &[Mutator] = &[
    super::m("nesting", nesting, 3),
    super::m("snippet", snippet, 8),
    super::m("kwarg_value", kwarg_value, 6),
    super::m("string_value", string_value, 3),
    super::m("huge_count", huge_count, 3),
    super::m("swap_name", swap_name, 2),
];

const DEPTHS: &[usize] = &[50, 200, 500, 1_000, 3_000, 10_000, 100_000];

/// Snippets known to have crashed, hung or leaked files in esys-rs or in interpreters like it.
const SNIPPETS: &[&str] = &[
    "def _r(n):\n    return _r(n + 1)\n_r(0)",
    "def _r(n):\n    return 1 + _r(n)\nprint(_r(0))",
    "while True:\n    pass",
    "while 1:\n    _x = 1",
    "for _i in range(10**12):\n    pass",
    "_s = '%.99999f' % 1",
    "_s = '%.65536f' % 1.5",
    "_s = '{:.65536f}'.format(1.0)",
    "_s = '{:>1000000000}'.format(1)",
    "_s = '%*d' % (10**9, 1)",
    "_s = round(1.5, 65536)",
    "_s = round(1.5, -10**12)",
    "_s = 'a' * 10**11",
    "_s = 'ab' * -1",
    "_s = [0] * 10**10",
    "_s = [[0] * 10**5] * 10**5",
    "_s = range(10**12)",
    "_s = list(range(10**10))",
    "_s = len(range(2**64))",
    "_s = 'x'\nfor _i in range(64):\n    _s = _s + _s",
    "_a = [1]\n_a.append(_a)\nprint(_a)",
    "_d = {}\n_d['k'] = _d\nprint(_d)",
    "_l = []\nfor _i in range(100000):\n    _l = [_l]\nprint(_l)",
    "_x = (-9223372036854775807 - 1) // -1",
    "_x = (-9223372036854775807 - 1) % -1",
    "_x = -(-9223372036854775807 - 1)",
    "_x = abs(-9223372036854775807 - 1)",
    "_x = 9223372036854775807 + 1",
    "_x = 3037000500 * 3037000500",
    "_x = 2 ** 64",
    "_x = 10 ** 10 ** 10",
    "_x = 1 << 100000",
    "_x = 1 << -1",
    "_x = 2 ** -1",
    "_x = 1 / 0",
    "_x = 1 // 0",
    "_x = 1 % 0",
    "_x = 0.0 ** -1",
    "_x = int('9' * 5000)",
    "_x = int(float('nan'))",
    "_x = int(float('inf'))",
    "_x = int(1e308 * 10)",
    "_x = chr(-1)",
    "_x = chr(10**12)",
    "_x = '%c' % 10**9",
    "_x = '{0[999999999999]}'.format([])",
    "_x = [1, 2][10**20]",
    "_x = [1, 2][-10**20]",
    "_x = 'abc'[10**20:]",
    "_x = 'abc'[::0]",
    "_x = 'abc'[2**63:]",
    "_x = sys.argv[10**12]",
    "_x = math.factorial(100000)",
    "_x = math.sqrt(-1)",
    "_x = math.log(0)",
    "_x = math.exp(1000)",
    "_x = '\\N{bogus}'",
    "_x = '''never closed",
    "_x = \"\\x\"",
    "_x = b'\\xff'.decode()",
    "class _C(_C):\n    pass",
    "class _A:\n    def __getattr__(self, n):\n        return self.x\nprint(_A().y)",
    "class _B:\n    def __repr__(self):\n        return repr(self)\nprint(_B())",
    "import os\nos.system('touch pwned')",
    "import numpy",
    "exec('1')",
    "eval('1 +')",
    "open('fuzz_written.txt', 'w').write('x')",
    "_f = open('fuzz_append.txt', 'a')\n_f.write('x')\n_f.close()",
    "open('/tmp/esys_fuzz_abs.txt', 'w')",
    "open('deck.py', 'w')",
    "open('.', 'r').read()",
    "open('', 'r')",
    "print(open('in.geo').read()[10**12])",
    "raise SystemExit(10**30)",
    "raise SystemExit('stop')",
    "sys.exit(256)",
    "sys.exit(-1)",
    "sim.run()\nsim.run()",
    "sim.setNumTimeSteps(10**12)",
    "sim.setNumTimeSteps(-1)",
    "sim.setTimeStepSize(0)",
    "sim.setTimeStepSize(float('nan'))",
    "sim.initNeighbourSearch(particleType=\"RotSphere\", gridSpacing=1e-9, verletDist=1e-10)",
    "sim.initNeighbourSearch(particleType=\"RotSphere\", gridSpacing=float('nan'), verletDist=0.0)",
    "sim.setSpatialDomain(BoundingBox(Vec3(-1e6, -1e6, -1e6), Vec3(1e6, 1e6, 1e6)))",
    "sim.setSpatialDomain(BoundingBox(Vec3(1, 1, 1), Vec3(-1, -1, -1)))",
    "sim.setSpatialDomain(BoundingBox(Vec3(0, 0, 0), Vec3(float('inf'), 1, 1)))",
    "sim.readGeometry('missing.geo')",
    "sim.readGeometry('deck.py')",
    "sim.readGeometry('/dev/zero')",
    "sim.createParticle(RotSphere(id=-1, posn=Vec3(0, 0, 0), radius=-1.0, mass=0.0))",
    "sim.createParticle(RotSphere(id=2**63, posn=Vec3(float('nan'), 0, 0), radius=1e308, mass=1.0))",
    "for _i in range(10**7):\n    sim.createParticle(NRotSphere(id=_i, posn=Vec3(0, 0, 0), radius=1e-3, mass=1.0))",
    "sim.createFieldSaver(FluxPlaneSaverPrms(fileName=\"flux.csv\", positions=[0.0], beginTimeStep=0, endTimeStep=10, timeStepIncr=1, layers=10**12))",
    "sim.createFieldSaver(FluxPlaneSaverPrms(fileName=\"flux.csv\", positions=[0.0] * 10**7, beginTimeStep=0, endTimeStep=10, timeStepIncr=1, layers=1))",
    "sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName=\"e_kin\", fileName=\"fz.dat\", fileFormat=\"SUM\", beginTimeStep=0, endTimeStep=2**63, timeStepIncr=1))",
    "sim.createFieldSaver(ParticleScalarFieldSaverPrms(fieldName=\"e_kin\", fileName=\"fz.dat\", fileFormat=\"SUM\", beginTimeStep=0, endTimeStep=10, timeStepIncr=0))",
    "sim.createFieldSaver(ParticleVectorFieldSaverPrms(fieldName=\"position\", fileName=\"../fz\", fileFormat=\"RAW_WITH_ID\", beginTimeStep=0, endTimeStep=10, timeStepIncr=1))",
    "sim.createCheckPointer(CheckPointPrms(fileNamePrefix=\"snap\", beginTimeStep=0, endTimeStep=10**12, timeStepIncr=1))",
    "sim.createInteractionGroup(GravityPrms(name=\"g\", acceleration=Vec3(float('nan'), 0, 0)))",
    "sim.createInteractionGroup(RotDampingPrms(name=\"rd\", viscosity=1e300, maxIterations=10**12))",
    "sim.setParticleDensity(tag=1, mask=-1, Density=float('inf'))",
    "sim.setParticleVelocity(10**12, Vec3(0, 0, 0))",
    "sim.setParticleVelocity(-1, Vec3(1e308, 1e308, 1e308))",
    "sim.createWall(name=\"w\", posn=Vec3(0, 0, 0), normal=Vec3(0, 0, 0))",
    "sim.createExclusion(\"a\", \"a\")",
    "print(sim.getParticleList()[10**9])",
    "print(*[1] * 10**6)",
    "_g = (x for x in range(10**12))\nprint(sum(_g))",
    "print(sorted(range(10**7)))",
    "print('x'.join(['y'] * 10**7))",
    "_t = (1,) * 10**9",
    "print({i: i for i in range(10**7)})",
    "lambda: (yield)",
    "global _x\n_x = 1",
    "del sim\nsim.run()",
    "assert False, 'x' * 10**6",
];

/// Nesting the parser and evaluator recurse on.
fn nest(rng: &mut Rng) -> String {
    let n = *rng.pick(DEPTHS);
    match rng.below(9) {
        0 => format!("{}1{}", "(".repeat(n), ")".repeat(n)),
        1 => format!("{}{}", "[".repeat(n), "]".repeat(n)),
        2 => format!("1{}", " + 1".repeat(n)),
        3 => format!("{}1", "-".repeat(n)),
        4 => format!("{}1", "not ".repeat(n)),
        5 => format!("{}1{}", "{'a': ".repeat(n), "}".repeat(n)),
        6 => format!("{}0{}", "abs(".repeat(n), ")".repeat(n)),
        7 => format!("1{}", " if 1 else 1".repeat(n)),
        _ => "(".repeat(n),
    }
}

/// The leading white space of the line starting at `at`.
fn indent_at(d: &[u8], at: usize) -> Vec<u8> {
    d[at..]
        .iter()
        .take_while(|&&b| b == b' ' || b == b'\t')
        .copied()
        .collect()
}

/// Insert `text`'s lines at a line start, each with that line's indentation.
fn insert_lines(rng: &mut Rng, d: &mut Vec<u8>, text: &str) {
    let at = insert_point(rng, d);
    let ind = indent_at(d, at);
    let mut ins = Vec::new();
    for l in text.split('\n') {
        ins.extend_from_slice(&ind);
        ins.extend_from_slice(l.as_bytes());
        ins.push(b'\n');
    }
    d.splice(at..at, ins);
}

fn nesting(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let n = nest(rng);
    let text = if rng.chance(1, 3) {
        format!("print({n})")
    } else {
        format!("_z = {n}")
    };
    insert_lines(rng, d, &text);
    true
}

fn snippet(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let s = *rng.pick(SNIPPETS);
    insert_lines(rng, d, s);
    true
}

/// The spans of keyword-argument values `name=VALUE` (not `==`), up to the `,` or `)` that ends
/// them at their own bracket depth.
fn kwarg_spans(d: &[u8]) -> Vec<(usize, usize)> {
    let mut v = Vec::new();
    for i in 1..d.len() {
        let is_kw = d[i] == b'='
            && (d[i - 1].is_ascii_alphanumeric() || d[i - 1] == b'_')
            && d.get(i + 1) != Some(&b'=');
        if is_kw {
            if let Some(e) = value_end(d, i + 1) {
                v.push((i + 1, e));
            }
        }
    }
    v
}

fn value_end(d: &[u8], s: usize) -> Option<usize> {
    let mut depth = 0i32;
    for (j, &b) in d.iter().enumerate().skip(s) {
        match b {
            b'(' | b'[' | b'{' => depth += 1,
            b')' | b']' | b'}' if depth == 0 => return Some(j),
            b')' | b']' | b'}' => depth -= 1,
            b',' if depth == 0 => return Some(j),
            b'\n' => return if depth == 0 { Some(j) } else { None },
            _ => {}
        }
    }
    None
}

fn kwarg_value(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let spans = kwarg_spans(d);
    if spans.is_empty() {
        return false;
    }
    // the span is drawn before the pool, as it always was, so a seed keeps making its mutants
    let (s, e) = *rng.pick(&spans);
    let v = if rng.chance(1, 3) {
        rng.pick(values::COUNTS)
    } else {
        rng.pick(values::KWARG_VALUES)
    };
    d.splice(s..e, v.bytes());
    true
}

/// The contents of one-line string literals (between matching quotes).
fn string_spans(d: &[u8]) -> Vec<(usize, usize)> {
    let mut v = Vec::new();
    for (s, e) in line_spans(d) {
        let mut i = s;
        while i < e {
            let q = d[i];
            if q == b'"' || q == b'\'' {
                let close = (i + 1..e).find(|&j| d[j] == q && d[j - 1] != b'\\');
                if let Some(c) = close {
                    v.push((i + 1, c));
                    i = c;
                }
            } else if q == b'#' {
                break;
            }
            i += 1;
        }
    }
    v
}

fn string_value(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let spans = string_spans(d);
    replace_one(rng, d, &spans, values::STRINGS)
}

/// Replace one of `spans` (drawn at random) with one of `pool`; false if there is none.
fn replace_one(rng: &mut Rng, d: &mut Vec<u8>, spans: &[(usize, usize)], pool: &[&str]) -> bool {
    if spans.is_empty() {
        return false;
    }
    let (s, e) = *rng.pick(spans);
    d.splice(s..e, rng.pick(pool).bytes());
    true
}

/// An integer literal made a huge (or negative) count.
fn huge_count(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let ints: Vec<(usize, usize)> = number_spans(d)
        .into_iter()
        .filter(|&(s, e)| d[s..e].iter().all(u8::is_ascii_digit))
        .collect();
    replace_one(rng, d, &ints, values::COUNTS)
}

/// One identifier made another of the deck's: type and arity errors deep in the evaluator.
fn swap_name(rng: &mut Rng, d: &mut Vec<u8>, _: &Ctx) -> bool {
    let mut ids = Vec::new();
    let mut i = 0;
    while i < d.len() {
        if d[i].is_ascii_alphabetic() || d[i] == b'_' {
            let s = i;
            while i < d.len() && (d[i].is_ascii_alphanumeric() || d[i] == b'_') {
                i += 1;
            }
            ids.push((s, i));
        } else {
            i += 1;
        }
    }
    if ids.len() < 2 {
        return false;
    }
    let (s, e) = *rng.pick(&ids);
    let (ds, de) = *rng.pick(&ids);
    let name = d[ds..de].to_vec();
    d.splice(s..e, name);
    true
}
