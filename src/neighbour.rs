//! Neighbour search: a counting-sort linked-cell grid giving Verlet candidate pairs.
//!
//! A pair (i, j), i < j in id order, is a candidate when `|x_i - x_j| <= r_i + r_j + skin`, ESyS's
//! rule with `skin = verletDist` (ntable.hpp, dossier §5.3). The list is rebuilt when any particle
//! has moved more than `skin/2` since the last rebuild, which guarantees no contact is missed in
//! between. Periodic axes wrap the cell stencil; a pair found through the wrap carries the image
//! shift that must be added to `x_j`. Cells are at least `2 r_max + skin` wide, so the 27-cell
//! stencil is complete even where a deck's `gridSpacing` is too small (ESyS would silently miss
//! contacts there; `esys-rs check` warns).

use crate::math::Vec3;
use crate::model::domain::Domain;

#[derive(Debug, Clone, Copy)]
pub struct Candidate {
    pub i: u32,
    pub j: u32,
    /// Added to `x_j` to get the image of j nearest to i.
    pub shift: [i8; 3],
}

pub struct Grid {
    origin: Vec3,
    cell: Vec3,
    n: [usize; 3],
    periodic: [bool; 3],
    len: Vec3,
}

impl Grid {
    /// `n_particles` bounds the cell count: a domain of metres with a `gridSpacing` of
    /// micrometres (a units slip) would ask for 10^18 cells. Cells larger than asked for are
    /// still correct (the stencil only needs cells at least `min_cell` wide, and candidates are
    /// sorted by (i, j) below), so the grid coarsens until it has at most
    /// `max(8 n_particles, 4096)` cells.
    pub fn new(domain: &Domain, grid_spacing: f64, min_cell: f64, n_particles: usize) -> Grid {
        let len = domain.size();
        let max_cells = (8 * n_particles).max(4096) as f64;
        let mut want = grid_spacing.max(min_cell).max(1e-300);
        loop {
            let g = Grid::with_cell(domain, len, want);
            let cells = g.n.iter().map(|&k| k as f64).product::<f64>();
            if cells <= max_cells {
                return g;
            }
            // grow the cell by the cube root of the excess (and at least 1 %) until it fits
            want *= (cells / max_cells).cbrt().max(1.01);
        }
    }

    fn with_cell(domain: &Domain, len: Vec3, want: f64) -> Grid {
        let mut n = [1usize; 3];
        let mut cell = Vec3::zeros();
        for k in 0..3 {
            let l = len[k].max(0.0);
            n[k] = if domain.periodic[k] {
                ((l / want).floor() as usize).max(1)
            } else {
                ((l / want).ceil() as usize).max(1)
            };
            n[k] = n[k].min(1 << 20);
            cell[k] = if domain.periodic[k] {
                l / n[k] as f64
            } else {
                want.max(l / n[k] as f64)
            };
        }
        Grid {
            origin: domain.min,
            cell,
            n,
            periodic: domain.periodic,
            len,
        }
    }

    fn coord(&self, p: &Vec3) -> [usize; 3] {
        let mut c = [0usize; 3];
        for k in 0..3 {
            let f = ((p[k] - self.origin[k]) / self.cell[k]).floor();
            let f = if f.is_finite() { f as i64 } else { 0 };
            c[k] = f.clamp(0, self.n[k] as i64 - 1) as usize;
        }
        c
    }

    /// Candidate pairs for the given positions and radii (positions already wrapped).
    pub fn pairs(&self, pos: &[Vec3], radius: &[f64], skin: f64) -> Vec<Candidate> {
        let ncell = self.n[0] * self.n[1] * self.n[2];
        let idx = |c: [usize; 3]| (c[2] * self.n[1] + c[1]) * self.n[0] + c[0];
        // counting sort of particle indices by cell
        let cells: Vec<usize> = pos.iter().map(|p| idx(self.coord(p))).collect();
        let mut start = vec![0usize; ncell + 1];
        for &c in &cells {
            start[c + 1] += 1;
        }
        for k in 0..ncell {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let mut sorted = vec![0u32; pos.len()];
        for (i, &c) in cells.iter().enumerate() {
            sorted[fill[c]] = i as u32;
            fill[c] += 1;
        }
        let mut out = Vec::new();
        let mut seen_offsets: Vec<([usize; 3], [i8; 3])> = Vec::with_capacity(27);
        for cz in 0..self.n[2] {
            for cy in 0..self.n[1] {
                for cx in 0..self.n[0] {
                    let c = [cx, cy, cz];
                    let here = &sorted[start[idx(c)]..start[idx(c) + 1]];
                    if here.is_empty() {
                        continue;
                    }
                    seen_offsets.clear();
                    for dz in -1i64..=1 {
                        for dy in -1i64..=1 {
                            for dx in -1i64..=1 {
                                let d = [dx, dy, dz];
                                let mut nc = [0usize; 3];
                                let mut shift = [0i8; 3];
                                let mut ok = true;
                                for k in 0..3 {
                                    let v = c[k] as i64 + d[k];
                                    let n = self.n[k] as i64;
                                    if v < 0 || v >= n {
                                        if !self.periodic[k] {
                                            ok = false;
                                            break;
                                        }
                                        shift[k] = if v < 0 { -1 } else { 1 };
                                        nc[k] = v.rem_euclid(n) as usize;
                                    } else {
                                        nc[k] = v as usize;
                                    }
                                }
                                // With fewer than 3 cells on a periodic axis two offsets can name the
                                // same (cell, image); visit each once.
                                if !ok || seen_offsets.contains(&(nc, shift)) {
                                    continue;
                                }
                                seen_offsets.push((nc, shift));
                                let there = &sorted[start[idx(nc)]..start[idx(nc) + 1]];
                                let sv = Vec3::new(
                                    shift[0] as f64 * self.len.x,
                                    shift[1] as f64 * self.len.y,
                                    shift[2] as f64 * self.len.z,
                                );
                                for &i in here {
                                    let pi = pos[i as usize];
                                    let ri = radius[i as usize];
                                    for &j in there {
                                        if j <= i {
                                            continue;
                                        }
                                        let cut = ri + radius[j as usize] + skin;
                                        let dvec = pi - (pos[j as usize] + sv);
                                        if dvec.norm_squared() <= cut * cut {
                                            out.push(Candidate { i, j, shift });
                                        }
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        // A fixed order (by i, then j) makes everything downstream independent of the cell layout.
        out.sort_unstable_by_key(|c| (c.i, c.j, c.shift));
        out
    }

    pub fn shift_vec(&self, s: [i8; 3]) -> Vec3 {
        Vec3::new(
            s[0] as f64 * self.len.x,
            s[1] as f64 * self.len.y,
            s[2] as f64 * self.len.z,
        )
    }
}
