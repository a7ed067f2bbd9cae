//! Tangent-sphere solvers of the random packers: the sphere (or disc) touching three or four given
//! objects, each a sphere (touched from outside), a plane or line, or a bounding sphere (touched
//! from inside), computed as ESyS-Particle's own solvers compute them, operation for operation:
//! `Sphere3D::FillIn` (four spheres), `Sphere3D::FillInWP` (three spheres and a plane),
//! `Sphere2D::FillIn` (three discs) and `Sphere2D::FillInWP` (two discs and a line), each fitted
//! black box to the library through its exported functions (reference_data/esys/findings/
//! fillin3.md, fillin5.md, fillin6.md, fillin9.md). The first three are bit-identical to ESyS's on
//! every oracle vector and probe; the last on every exactly representable probe and 89 % of
//! generic fits, a few ulp off otherwise. A bounding sphere (C, R) touched from inside,
//! `|x - C| = R - r`, is the sphere of radius `-R` (ESyS passes it so to FillIn).

/// The disc touching the discs `s` (centres in the plane), computed as ESyS's
/// `Sphere2D::FillIn(p1, p2, p3, r1, r2, r3)` computes it, so that its packings keep ESyS's
/// bits (the order of every operation was fitted to the library's outputs, black box:
/// 1064 of 1064 oracle vectors and 4500 probes bit-identical, fillin3.md §1, §3). Circles 2
/// and 3 minus circle 1 give the rows `d_j.x = e_j + w_j r` (d_j = p_j - p_1); Cramer's rule
/// with undivided numerators gives `x = (N0 + N1 r)/D`; the radius is the smallest positive
/// root of circle 3's equation `|x|^2 + (|p3|^2 - 2 p3.x) = (r + r3)^2`, written in N0, N1, D.
/// None where the discriminant is negative or NaN (collinear centres: D = 0) or no root is
/// positive, as in the library (fillin.md §3: its success agrees on 1200 of 1200 vectors).
fn fill_in_2d(s: [([f64; 2], f64); 3]) -> Option<([f64; 2], f64)> {
    let [(p1, r1), (p2, r2), (p3, r3)] = s;
    let norm2 = |p: [f64; 2]| p[0] * p[0] + p[1] * p[1];
    let dot2 = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let (n1, n2, n3) = (norm2(p1), norm2(p2), norm2(p3));
    let (a, c) = (
        [p2[0] - p1[0], p2[1] - p1[1]],
        [p3[0] - p1[0], p3[1] - p1[1]],
    );
    // the radius terms are taken from |p_j|^2 before |p_1|^2 is: for equal radii the rhs is
    // exactly (|p_j|^2 - |p_1|^2)/2 (fillin3.md §3: 200 of 200 against 153 for the next order)
    let e0 = 0.5 * ((n2 - (r2 * r2 - r1 * r1)) - n1);
    let f0 = 0.5 * ((n3 - (r3 * r3 - r1 * r1)) - n1);
    let (e1, f1) = (r1 - r2, r1 - r3);
    let d = a[0] * c[1] - a[1] * c[0];
    let dd = d * d;
    let n0 = [e0 * c[1] - a[1] * f0, a[0] * f0 - e0 * c[0]];
    let nr = [e1 * c[1] - a[1] * f1, a[0] * f1 - e1 * c[0]];
    // the library divides |N1|^2 by D^2 per component but |N0|^2 as a sum (fillin3.md §3:
    // 600 of 600 on exact-input probes, against 578 for a summed |N1|^2)
    let qa = nr[0] * nr[0] / dd + nr[1] * nr[1] / dd - 1.0;
    let qb = 2.0 * dot2(n0, nr) / dd - 2.0 * dot2(p3, nr) / d - 2.0 * r3;
    let qc = dot2(n0, n0) / dd + (n3 - 2.0 * dot2(p3, n0) / d) - r3 * r3;
    let r = esys_root(qa, qb, qc)?;
    Some(([n0[0] / d + nr[0] * r / d, n0[1] / d + nr[1] * r / d], r))
}

/// The smallest positive root of `qa r^2 + qb r + qc = 0` as both of ESyS's FillIn solvers take
/// it, `(-qb -+ sqrt(qb^2 - 4 qa qc)) / (2 qa)` (fillin2.md: 400 of 400 against 242 for the
/// stable variant); none where the discriminant is negative or NaN or no root is positive
/// (finite too: qa = 0 exactly would give an infinite radius, no sphere for a packer).
fn esys_root(qa: f64, qb: f64, qc: f64) -> Option<f64> {
    let disc = qb * qb - 4.0 * qa * qc;
    if disc.is_nan() || disc < 0.0 {
        return None;
    }
    let root = disc.sqrt();
    [(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)]
        .into_iter()
        .filter(|r| *r > 0.0 && r.is_finite())
        .min_by(f64::total_cmp)
}

/// The sphere touching four spheres, computed as ESyS's `Sphere3D::FillIn(p1..p4, r1..r4)`
/// computes it, operation for operation (fitted black box to the library: 977 of 977 fits and
/// 1200 of 1200 fit/no-fit decisions of the oracle vectors bit-identical; findings/fillin5.md).
/// Circles 2-4 minus circle 1 give rows `a_j . x = e0_j + e1_j r` (a_j = p_j - p_1,
/// `e0_j = ((r1^2 - r_j^2) - |p1|^2 + |p_j|^2)/2`, `e1_j = r1 - r_j`); each centre coordinate k
/// is solved on its own by eliminating the next axis u = k+1 (rows scaled to the common factor
/// c2 c3 c4 of their u-coefficients) and then the axis w = k+2 by cross-multiplying, which
/// gives `x_k = N0/D + (N1/D) r`; the radius is the smallest positive root of the fourth
/// sphere's equation. A zero D (any coordinate of some a_j exactly 0 makes one: the library's
/// exact-zero failure, fillin.md §3) gives no sphere.
fn fill_in_3d(s: [([f64; 3], f64); 4]) -> Option<([f64; 3], f64)> {
    let n2 = |p: [f64; 3]| p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    let (p1, r1) = s[0];
    let n1 = n2(p1);
    let a: [[f64; 3]; 3] = std::array::from_fn(|j| std::array::from_fn(|i| s[j + 1].0[i] - p1[i]));
    let e0: [f64; 3] = std::array::from_fn(|j| {
        let (pj, rj) = s[j + 1];
        0.5 * (((r1 * r1 - rj * rj) - n1) + n2(pj))
    });
    let e1: [f64; 3] = std::array::from_fn(|j| r1 - s[j + 1].1);
    let (mut x0, mut x1) = ([0.0; 3], [0.0; 3]);
    for k in 0..3 {
        let (u, w) = ((k + 1) % 3, (k + 2) % 3);
        let (c2, c3, c4) = (a[0][u], a[1][u], a[2][u]);
        let (f2, f3, f4) = (c3 * c4, c2 * c4, c2 * c3);
        let e3w = a[1][w] * f3 - a[0][w] * f2;
        let e4w = a[2][w] * f4 - a[0][w] * f2;
        let e3k = a[1][k] * f3 - a[0][k] * f2;
        let e4k = a[2][k] * f4 - a[0][k] * f2;
        let d = e3k * e4w - e4k * e3w;
        if d == 0.0 || !d.is_finite() {
            return None;
        }
        // the right-hand side joins last: each b_j times the second stage's factor, then its
        // row's scale (fillin5.md: 600 of 600 against 18 of 300 for scaling b_j first)
        let num = |b: [f64; 3]| {
            (((b[1] * e4w) * f3 - (b[0] * e4w) * f2) - (b[2] * e3w) * f4) + (b[0] * e3w) * f2
        };
        x0[k] = num(e0) / d;
        x1[k] = num(e1) / d;
    }
    let (p4, r4) = s[3];
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let qa = dot(x1, x1) - 1.0;
    let qb = 2.0 * dot(x0, x1) - 2.0 * dot(p4, x1) - 2.0 * r4;
    let qc = ((dot(x0, x0) + n2(p4)) - 2.0 * dot(p4, x0)) - r4 * r4;
    // four spheres with a common tangent plane: qa is zero up to rounding and the radius is
    // rounding noise, which ESyS's particleIsValid refused in 8 of 8 traced calls (packer_
    // fitters2.md §2); on inputs a rounding away from ESyS's, the noise is another one, so no
    // sphere (the 5167-sphere slope list parts at sphere 4597 without this)
    if qa.abs() < 1e-12 {
        return None;
    }
    let r = esys_root(qa, qb, qc)?;
    Some((std::array::from_fn(|k| x0[k] + x1[k] * r), r))
}

/// The sphere touching three spheres and a plane, computed as ESyS's
/// `Sphere3D::FillInWP(p1, p2, p3, Q, N, r1, r2, r3)` computes it, operation for operation
/// (fitted black box to the library: 1200 of 1200 decisions and 521 of 521 fits of the oracle
/// vectors bit-identical, and every probe set, axis-aligned or not; findings/fillin6.md).
/// Everything is relative to the plane's point Q, with the unit normal turned towards sphere 1;
/// spheres 2 or 3 on the other side give no sphere (even where one exists). With r = n.x,
/// spheres 2 and 3 minus sphere 1 give two rows `(a_j - e1_j n).x = e0_j` (a_j = p_j - p_1,
/// `e0_j = ((|p_j|^2 - |p_1|^2) - r_j^2 + r_1^2)/2`, `e1_j = r1 - r_j`), solved by Cramer's
/// rule for x and y with z as the parameter: `x = V0 + V1 z`; z is the root of sphere 3's
/// equation that gives the smaller positive radius (the first on a tie: the smaller z), and the
/// radius returned is n.x. A zero 2 x 2 determinant gives no sphere: that is the library's
/// exact-zero failures (grain_fits.md §2) and its failure for equal spheres resting on an x or
/// y wall.
fn fill_in_wp_3d(
    s: [([f64; 3], f64); 3],
    q: [f64; 3],
    normal: [f64; 3],
) -> Option<([f64; 3], f64)> {
    let n2 = |p: [f64; 3]| (p[0] * p[0] + p[1] * p[1]) + p[2] * p[2];
    let dot = |a: [f64; 3], b: [f64; 3]| (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
    let len = n2(normal).sqrt();
    let mut n = normal.map(|c| c / len);
    let p: [[f64; 3]; 3] = s.map(|(c, _)| std::array::from_fn(|i| c[i] - q[i]));
    if dot(n, p[0]) < 0.0 {
        n = n.map(|c| -c);
    }
    if dot(n, p[1]) < 0.0 || dot(n, p[2]) < 0.0 {
        return None;
    }
    let (p1, r1) = (p[0], s[0].1);
    let n1 = n2(p1);
    let row = |j: usize| {
        let (pj, rj) = (p[j], s[j].1);
        let a: [f64; 3] = std::array::from_fn(|i| pj[i] - p1[i]);
        let e0 = 0.5 * (((n2(pj) - n1) - rj * rj) + r1 * r1);
        let e1 = r1 - rj;
        ([a[0] - e1 * n[0], a[1] - e1 * n[1]], e1 * n[2] - a[2], e0)
    };
    let ((a2, g2, e2), (a3, g3, e3)) = (row(1), row(2));
    let det = a2[0] * a3[1] - a3[0] * a2[1];
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let v0 = [
        (e2 * a3[1] - e3 * a2[1]) / det,
        (a2[0] * e3 - a3[0] * e2) / det,
        0.0,
    ];
    let v1 = [
        (g2 * a3[1] - g3 * a2[1]) / det,
        (a2[0] * g3 - a3[0] * g2) / det,
        1.0,
    ];
    let (rad0, rad1) = (dot(n, v0), dot(n, v1));
    // sphere 3: |x - p3|^2 = (r + r3)^2 as a quadratic in z
    let (p3, r3) = (p[2], s[2].1);
    let w: [f64; 3] = std::array::from_fn(|i| v0[i] - p3[i]);
    let sr = rad0 + r3;
    let qa = dot(v1, v1) - rad1 * rad1;
    let qb = 2.0 * dot(w, v1) - 2.0 * sr * rad1;
    let qc = (dot(v0, v0) + (n2(p3) - 2.0 * dot(p3, v0))) - sr * sr;
    // spheres of one radius on a z wall make the quadratic linear (fillin6.md)
    let z = smaller_radius(wall_roots(qa, qb, qc)?, rad0, rad1)?;
    let local: [f64; 3] = std::array::from_fn(|i| v0[i] + v1[i] * z);
    let r = dot(n, local);
    Some((std::array::from_fn(|i| q[i] + local[i]), r))
}

/// The disc touching two discs and a line, as ESyS's `Sphere2D::FillInWP(p1, p2, Q, D, r1, r2)`
/// computes it (fitted black box, findings/fillin9.md: bit-exact on every grid-valued probe of
/// axis lines and on 89 % of fits with generic doubles; decisions everywhere). The line runs
/// through Q along D; the arithmetic is relative to a point O = Q - 2 (|t1| + |t2|) D̂ behind Q
/// on the line (t_i the discs' coordinates along it), with the normal turned towards disc 1 (disc
/// 2 behind the line: no disc). The circle-difference row gives the centre on a line in the
/// free coordinate (x, or y where the row is nearly parallel to x); the quadratic is disc 1's;
/// the smaller positive radius is kept and the radius returned is n.(local centre).
fn fill_in_wp_2d(s: [([f64; 2], f64); 2], q: [f64; 2], d: [f64; 2]) -> Option<([f64; 2], f64)> {
    let dot = |a: [f64; 2], b: [f64; 2]| a[0] * b[0] + a[1] * b[1];
    let len = dot(d, d).sqrt();
    let dh = [d[0] / len, d[1] / len];
    let mut n = [dh[1], -dh[0]];
    let [(p1, r1), (p2, r2)] = s;
    let rel = |p: [f64; 2]| [p[0] - q[0], p[1] - q[1]];
    let t = |p: [f64; 2]| (p[0] - q[0]) * dh[0] + (p[1] - q[1]) * dh[1];
    let c = 2.0 * (t(p1).abs() + t(p2).abs());
    let o = [q[0] - c * dh[0], q[1] - c * dh[1]];
    if dot(n, rel(p1)) < 0.0 {
        n = [-n[0], -n[1]];
    }
    if dot(n, rel(p2)) < 0.0 {
        return None;
    }
    let (a1, a2) = ([p1[0] - o[0], p1[1] - o[1]], [p2[0] - o[0], p2[1] - o[1]]);
    let a = [a2[0] - a1[0], a2[1] - a1[1]];
    let e0 = 0.5 * (((dot(a2, a2) - dot(a1, a1)) - r2 * r2) + r1 * r1);
    let e1 = r1 - r2;
    let row = [a[0] - e1 * n[0], a[1] - e1 * n[1]];
    // measured: the exact cases with e0 == 0 fail
    if e0 == 0.0 {
        return None;
    }
    // a row (nearly) parallel to x takes y as the parameter (Sphere2D::NearZero, 1e-8)
    let y_free = (2.0 * row[1]).abs() < 1e-8;
    let (v0, v1) = if y_free {
        if row[0] == 0.0 {
            return None;
        }
        ([e0 / row[0], 0.0], [-row[1] / row[0], 1.0])
    } else {
        ([0.0, e0 / row[1]], [1.0, -row[0] / row[1]])
    };
    let (rad0, rad1) = (dot(n, v0), dot(n, v1));
    let sr = rad0 + r1;
    let qa = dot(v1, v1) - rad1 * rad1;
    let qb = 2.0 * (((dot(v0, v1) - a1[0] * v1[0]) - a1[1] * v1[1]) - sr * rad1);
    let qc = (dot(v0, v0) + (dot(a1, a1) - 2.0 * dot(a1, v0))) - sr * sr;
    let centre = |z: f64| {
        let local = [v0[0] + v1[0] * z, v0[1] + v1[1] * z];
        ([o[0] + local[0], o[1] + local[1]], dot(n, local))
    };
    // the linear case with y free returns its disc whatever its radius (measured)
    if qa == 0.0 && y_free {
        return (qb != 0.0).then(|| centre(-qc / qb));
    }
    let z = smaller_radius(wall_roots(qa, qb, qc)?, rad0, rad1)?;
    Some(centre(z))
}

/// The roots of the wall solvers' quadratic `qa z^2 + qb z + qc = 0` as ESyS takes them,
/// `(-qb -+ sqrt(qb^2 - 4 qa qc)) / (2 qa)`, or the one of the linear equation when `qa` is
/// exactly 0; none for a negative or NaN discriminant or `qa = qb = 0` (not measured).
fn wall_roots(qa: f64, qb: f64, qc: f64) -> Option<Vec<f64>> {
    if qa == 0.0 {
        return (qb != 0.0).then(|| vec![-qc / qb]);
    }
    let d = qb * qb - 4.0 * qa * qc;
    if d.is_nan() || d < 0.0 {
        return None;
    }
    let root = d.sqrt();
    Some(vec![(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)])
}

/// Of the roots `zs`, the one whose radius `rad0 + rad1 z` is the smallest positive (the first
/// on a tie: the library compares with `<`).
fn smaller_radius(zs: Vec<f64>, rad0: f64, rad1: f64) -> Option<f64> {
    let mut best: Option<(f64, f64)> = None;
    for z in zs {
        let r = rad0 + rad1 * z;
        if r > 0.0 && best.is_none_or(|(_, rb)| r < rb) {
            best = Some((z, r));
        }
    }
    best.map(|(z, _)| z)
}

/// The sphere touching the spheres `s[0..N]` or, with `plane` some, `s[0..N-1]` and the plane,
/// as ESyS's solvers take it: in 3D the plane through Q with normal N, in 2D the line through
/// Q along the direction D (`Sphere2D::FillInWP`'s argument). `N` is 3 in 3D and 2 in 2D (discs
/// in the plane z = const).
pub fn fit<const N: usize>(
    s: &[([f64; N], f64)],
    plane: Option<([f64; N], [f64; N])>,
) -> Option<([f64; N], f64)> {
    let n_spheres = if plane.is_some() { N } else { N + 1 };
    if s.len() < n_spheres {
        return None;
    }
    let two = |v: [f64; N]| [v[0], v[1]];
    let three = |v: [f64; N]| [v[0], v[1], v[2]];
    let (c, r): (Vec<f64>, f64) = match (N, plane) {
        (2, None) => {
            let disc = |i: usize| (two(s[i].0), s[i].1);
            let (c, r) = fill_in_2d([disc(0), disc(1), disc(2)])?;
            (c.to_vec(), r)
        }
        (2, Some((q, d))) => {
            let disc = |i: usize| (two(s[i].0), s[i].1);
            let (c, r) = fill_in_wp_2d([disc(0), disc(1)], two(q), two(d))?;
            (c.to_vec(), r)
        }
        (3, None) => {
            let ball = |i: usize| (three(s[i].0), s[i].1);
            let (c, r) = fill_in_3d([ball(0), ball(1), ball(2), ball(3)])?;
            (c.to_vec(), r)
        }
        (3, Some((q, n))) => {
            let ball = |i: usize| (three(s[i].0), s[i].1);
            let (c, r) = fill_in_wp_3d([ball(0), ball(1), ball(2)], three(q), three(n))?;
            (c.to_vec(), r)
        }
        // the packers fit in 2D and 3D only
        _ => return None,
    };
    Some((std::array::from_fn(|k| c[k]), r))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    #[test]
    fn four_spheres_touched_from_outside() {
        let s = [
            ([0.05, 0.02, 0.03], 0.5),
            ([1.1, 0.1, 0.01], 0.4),
            ([0.5, 1.0, 0.1], 0.45),
            ([0.4, 0.4, 0.9], 0.3),
        ];
        let (c, r) = fit::<3>(&s, None).unwrap();
        for (p, rp) in s {
            assert!((dist(c, p) - (r + rp)).abs() < 1e-12);
        }
        // ESyS's solver has no sphere where a coordinate of some p_j - p_1 is exactly 0
        let mut flat = s;
        flat[1].0[2] = flat[0].0[2];
        assert!(fit::<3>(&flat, None).is_none());
    }

    #[test]
    fn three_spheres_and_a_floor() {
        let s = [
            ([0.0, 0.0, 0.5], 0.5),
            ([1.0, 0.0, 0.5], 0.5),
            ([0.5, 0.9, 0.5], 0.5),
        ];
        let (c, r) = fit::<3>(&s, Some(([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]))).unwrap();
        assert!((c[2] - r).abs() < 1e-12);
        for (p, rp) in s {
            assert!((dist(c, p) - (r + rp)).abs() < 1e-12);
        }
    }

    #[test]
    fn a_mirrored_pair_beside_a_wall() {
        // two equal spheres mirrored about x = 0.5 and a wall x = 0 (d_2 along the normal: the
        // grain packer's two halves): the radius is (0.3 + 0.7) / 2 = 0.5, and of the two fits
        // of that radius ESyS keeps the one with the smaller z (its first root)
        let s = [
            ([0.3, 0.5, 2.0], 0.15),
            ([0.7, 0.5, 2.0], 0.15),
            ([0.8, 1.3, 2.3], 0.2),
        ];
        let (c, r) = fit::<3>(&s, Some(([0.0; 3], [1.0, 0.0, 0.0]))).unwrap();
        assert!((r - 0.5).abs() < 1e-14 && (c[0] - r).abs() < 1e-14);
        for (p, rp) in s {
            assert!((dist(c, p) - (r + rp)).abs() < 1e-12);
        }
        // the same spheres mirrored in z (z -> 4 - z) keep their smaller z, which is the
        // larger z of the original pair of fits
        let flip = s.map(|(p, r)| ([p[0], p[1], 4.0 - p[2]], r));
        let larger_z = 4.0
            - fit::<3>(&flip, Some(([0.0; 3], [1.0, 0.0, 0.0])))
                .unwrap()
                .0[2];
        assert!(c[2] < larger_z - 1e-3, "kept z {} against {larger_z}", c[2]);
    }

    /// A `float.hex` number as Python writes it (`-0x1.8p-3`, `0x0.0p+0`).
    fn hex_f64(t: &str) -> f64 {
        let (sign, t) = t.strip_prefix('-').map_or((1.0, t), |t| (-1.0, t));
        let t = t.strip_prefix("0x").expect("0x");
        let (mant, exp) = t.split_once('p').expect("p");
        let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
        let m = u64::from_str_radix(&format!("{int}{frac}"), 16).expect("hex digits");
        let e: i32 = exp.parse().expect("exponent");
        sign * m as f64 * 2f64.powi(e - 4 * frac.len() as i32)
    }

    /// Every line of an oracle vector file of ESyS's solver (fillin.md §6: `kind`, the inputs
    /// as `float.hex`, `ok`, then `cx cy cz r`): `solve` of the inputs must give ESyS's
    /// decision and, where it fits, its outputs `pick`ed from `cx cy cz r` bit for bit.
    /// Returns the fits.
    fn against_oracle(
        file: &str,
        inputs: usize,
        solve: impl Fn(&[f64]) -> Option<Vec<f64>>,
        pick: &[usize],
    ) -> usize {
        let path = format!(
            "{}/reference_data/esys/findings/fillin/{file}",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(path).expect(file);
        let mut fits = 0;
        for line in text.lines().filter(|l| !l.starts_with('#')) {
            let f: Vec<&str> = line.split_whitespace().collect();
            let v: Vec<f64> = f[1..=inputs].iter().map(|t| hex_f64(t)).collect();
            let got = solve(&v);
            assert_eq!(got.is_some(), f[inputs + 1] == "1", "{line}");
            if let Some(out) = got {
                let want: Vec<u64> = pick
                    .iter()
                    .map(|&k| hex_f64(f[inputs + 2 + k]).to_bits())
                    .collect();
                let out: Vec<u64> = out.iter().map(|x| x.to_bits()).collect();
                assert_eq!(out, want, "{line}");
                fits += 1;
            }
        }
        fits
    }

    #[test]
    fn sphere2d_fill_in_is_esys_bit_for_bit() {
        // inputs p1 p2 p3 (x y z) r1 r2 r3; the library leaves cz alone
        let fits = against_oracle(
            "fillin2d_vectors.txt",
            12,
            |v| {
                let s = [0, 3, 6].map(|i| ([v[i], v[i + 1]], v[9 + i / 3]));
                fit::<2>(&s, None).map(|(c, r)| vec![c[0], c[1], r])
            },
            &[0, 1, 3],
        );
        assert_eq!(fits, 1064);
    }

    #[test]
    fn sphere3d_fill_in_is_esys_bit_for_bit() {
        // inputs p1..p4 (x y z) r1..r4
        let fits = against_oracle(
            "fillin3d_vectors.txt",
            16,
            |v| {
                let s = [0, 3, 6, 9].map(|i| ([v[i], v[i + 1], v[i + 2]], v[12 + i / 3]));
                fit::<3>(&s, None).map(|(c, r)| vec![c[0], c[1], c[2], r])
            },
            &[0, 1, 2, 3],
        );
        assert_eq!(fits, 977);
    }

    #[test]
    fn sphere3d_fill_in_wp_is_esys_bit_for_bit() {
        // inputs p1 p2 p3 (x y z), the plane's point and normal, r1 r2 r3
        let fits = against_oracle(
            "fillinwp3d_vectors.txt",
            18,
            |v| {
                let s = [0, 3, 6].map(|i| ([v[i], v[i + 1], v[i + 2]], v[15 + i / 3]));
                let plane = ([v[9], v[10], v[11]], [v[12], v[13], v[14]]);
                fit::<3>(&s, Some(plane)).map(|(c, r)| vec![c[0], c[1], c[2], r])
            },
            &[0, 1, 2, 3],
        );
        assert_eq!(fits, 521);
    }

    #[test]
    fn sphere2d_fill_in_wp_is_esys_s_on_axis_lines() {
        // inputs p1 p2 Q D (x y z) r1 r2; kind A: lines along an axis (the packers' walls), G:
        // general directions. Every decision is ESyS's; on axis lines 408 of the 458 fits are
        // bit-equal and the rest differ by a few ulp (findings/fillin9.md: the rounding of the
        // shifted origin is not fully known), on general lines the recipe is not ESyS's.
        let path = format!(
            "{}/reference_data/esys/findings/fillin/fillinwp2d_vectors.txt",
            env!("CARGO_MANIFEST_DIR")
        );
        let text = std::fs::read_to_string(path).unwrap();
        let (mut decisions, mut cases, mut exact, mut worst) = (0, 0, 0, 0.0f64);
        for line in text.lines().filter(|l| !l.starts_with('#')) {
            let f: Vec<&str> = line.split_whitespace().collect();
            let v: Vec<f64> = f[1..=14].iter().map(|t| hex_f64(t)).collect();
            let s = [([v[0], v[1]], v[12]), ([v[3], v[4]], v[13])];
            let got = fill_in_wp_2d(s, [v[6], v[7]], [v[9], v[10]]);
            let ok = f[15] == "1";
            cases += 1;
            decisions += usize::from(got.is_some() == ok);
            if let (Some((c, r)), true, "A") = (got, ok, f[0]) {
                let want = [16, 17, 19].map(|k| hex_f64(f[k]));
                let d = (c[0] - want[0])
                    .abs()
                    .max((c[1] - want[1]).abs())
                    .max((r - want[2]).abs());
                worst = worst.max(d);
                exact += usize::from(d == 0.0);
            }
        }
        assert_eq!(decisions, cases, "decisions");
        assert_eq!(exact, 408, "bit-equal fits on axis lines");
        assert!(worst < 1e-9, "largest difference on axis lines {worst:e}");
    }

    #[test]
    fn the_smaller_of_two_radii() {
        // three equal spheres in a row's gap on a plane, and the circle case in 2D: the small
        // disc in the hole between three touching unit discs has r = 2/sqrt(3) - 1
        let s = [
            ([0.0, 0.0], 1.0),
            ([2.0, 0.0], 1.0),
            ([1.0, 3f64.sqrt()], 1.0),
        ];
        let (_, r) = fit::<2>(&s, None).unwrap();
        assert!((r - (2.0 / 3f64.sqrt() - 1.0)).abs() < 1e-14);
    }
}
