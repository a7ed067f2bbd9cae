//! ESyS's summation order. A particle's contact forces are added in the order its interaction
//! group stores the interactions, and floating-point addition is not associative, so matching
//! ESyS's numbers bit for bit in dense packings needs that order. Reconstructed from ESyS's
//! Precision=17 restart dumps (which list interactions in storage order):
//!
//! - a neighbour search creates pairs cell by cell on ESyS's grid (cell edge `gridSpacing`, origin
//!   the domain minimum padded symmetrically to whole cells on non-periodic axes), cells in
//!   lexicographic (x, y, z) order; first the pairs inside the cell (i before j), then with the 13
//!   forward neighbour cells, offsets in lexicographic order, home particle outer, neighbour
//!   particle inner — each cell's particles in the order of its list ([`CellOrder`]): by id at the
//!   start, a particle moving to a cell of the same MPI worker inserted by id, one arriving from
//!   another worker (across a subdomain or a periodic boundary) appended at the end;
//! - at a rebuild the interactions still "persistent" (`|D|^2 <= r0^2`) keep their places and the
//!   new ones are appended in creation order.
//!
//! So storage order is the order of (creation epoch, creation key). Across a periodic boundary
//! each side sees the partner's image in the cell next to its own (ESyS's ghost cells), so the key
//! is computed from each particle's side. This reproduces ESyS's forces for every particle of a
//! 5058-particle packing (3285 with 3 or more contacts), where sorting by partner id matches 73 %.

use crate::math::Vec3;
use crate::model::domain::Domain;
use std::collections::HashMap;

/// ESyS's neighbour grid, used only for the order keys.
#[derive(Debug, Clone, Copy)]
pub struct EsysCells {
    base: Vec3,
    cell: f64,
    /// number of cells per axis
    n: [i64; 3],
}

impl EsysCells {
    pub fn new(d: &Domain, grid_spacing: f64) -> EsysCells {
        let mut gs = grid_spacing;
        // circular x: ESyS shrinks the cell so that a whole number fits (SubLattice.hpp, §8.1)
        if d.periodic[0] {
            let l = d.max.x - d.min.x;
            let n = (l / gs).floor().max(1.0);
            if (l / gs - n).abs() > 1e-12 {
                gs = l / n;
            }
        }
        let mut base = d.min;
        let mut n = [1i64; 3];
        for k in 0..3 {
            let l = d.max[k] - d.min[k];
            let cells = if d.periodic[k] {
                (l / gs).round()
            } else {
                (l / gs).ceil()
            };
            if !d.periodic[k] {
                base[k] -= 0.5 * (cells * gs - l);
            }
            n[k] = (cells as i64).max(1);
        }
        EsysCells { base, cell: gs, n }
    }

    /// Whether ESyS keeps a particle at `x` at a neighbour rebuild: inside its grid on every
    /// non-periodic axis, i.e. the domain widened to whole cells. The cell count is
    /// `ceil(length / gridSpacing)` in floating point, so a domain of six 3 mm cells from -4 to
    /// 14 mm ((0.014 + 0.004) / 0.003 = 6.000000000000001) gets seven and a 1.5 mm margin on
    /// each side, while -4 to 8 mm (exactly 4.0) gets none (measured with single spheres leaving such a domain through each
    /// face: lost at x = -5.55 and 15.51 mm, y = -5.55 mm, z = -4.00 and 8.11 mm, each at the
    /// first rebuild past the bound; reference_data/esys/findings/removal_experiment).
    pub fn in_table(&self, x: &Vec3, periodic: [bool; 3]) -> bool {
        (0..3).all(|k| {
            let hi = self.base[k] + self.n[k] as f64 * self.cell;
            periodic[k] || (x[k] >= self.base[k] && x[k] <= hi)
        })
    }

    /// Whether `x` lies in the table with its layer of one cell beyond each non-periodic face: a
    /// particle that left the domain stays in ESyS's table (unlisted, but moving and meeting
    /// neighbours) until it leaves this layer too (measured: a particle thrown up through
    /// z = 20 of a -20..20 domain in 2.5 cells comes back from an apex of 22.4, not from 22.6;
    /// reference_data/esys/findings/lost_contacts/).
    pub fn in_layer(&self, x: &Vec3, periodic: [bool; 3]) -> bool {
        (0..3).all(|k| {
            let lo = self.base[k] - self.cell;
            let hi = self.base[k] + (self.n[k] + 1) as f64 * self.cell;
            periodic[k] || (x[k] >= lo && x[k] <= hi)
        })
    }

    pub fn cell_of(&self, x: &Vec3) -> [i64; 3] {
        let mut c = [0i64; 3];
        for k in 0..3 {
            c[k] = ((x[k] - self.base[k]) / self.cell).floor() as i64;
        }
        c
    }
}

/// The MPI worker (its coordinates in the deck's `mpiDimList` grid) that owns grid cell `c`.
fn worker_of(cells: &EsysCells, workers: [i64; 3], c: &[i64; 3]) -> [i64; 3] {
    let mut w = [0i64; 3];
    for k in 0..3 {
        let p = workers[k].max(1);
        let ck = c[k].clamp(0, cells.n[k] - 1);
        w[k] = ck * p / cells.n[k];
    }
    w
}

/// A particle's move at a rebuild: (id, old cell if it had one, new cell).
type Move = (i64, Option<[i64; 3]>, [i64; 3]);

/// The order of particles in each of ESyS's cells, kept from one neighbour rebuild to the next.
#[derive(Debug, Clone, Default)]
pub struct CellOrder {
    lists: HashMap<[i64; 3], Vec<i64>>,
    /// The particle store's own order per cell (what `getParticleList` shows): a particle
    /// moving into a cell is appended to it.
    store: HashMap<[i64; 3], Vec<i64>>,
    cell_of: HashMap<i64, [i64; 3]>,
    rank: HashMap<i64, u32>,
}

impl CellOrder {
    /// The cell particle `id` was binned into at the last neighbour rebuild.
    pub fn cell(&self, id: i64) -> Option<[i64; 3]> {
        self.cell_of.get(&id).copied()
    }

    /// Re-bin the particles (ids with their positions) as ESyS's rebuild does; `workers` is the
    /// deck's `mpiDimList`, which decides whether a move crosses into another worker's cells.
    pub fn update(&mut self, cells: &EsysCells, workers: [i64; 3], ids: &[i64], pos: &[Vec3]) {
        let worker = |c: &[i64; 3]| worker_of(cells, workers, c);
        let present: std::collections::HashSet<i64> = ids.iter().copied().collect();
        // particles that are gone (left the domain)
        let gone: Vec<i64> = self
            .cell_of
            .keys()
            .filter(|id| !present.contains(id))
            .copied()
            .collect();
        for id in gone {
            if let Some(c) = self.cell_of.remove(&id) {
                if let Some(l) = self.lists.get_mut(&c) {
                    l.retain(|&x| x != id);
                }
                if let Some(l) = self.store.get_mut(&c) {
                    l.retain(|&x| x != id);
                }
            }
        }
        let mut moves: Vec<Move> = Vec::new();
        for (&id, x) in ids.iter().zip(pos) {
            let c = cells.cell_of(x);
            match self.cell_of.get(&id) {
                Some(old) if *old == c => {}
                old => moves.push((id, old.copied(), c)),
            }
        }
        moves.sort_by_key(|m| m.0);
        for (id, old, _) in &moves {
            if let Some(o) = old {
                if let Some(l) = self.lists.get_mut(o) {
                    l.retain(|x| x != id);
                }
            }
        }
        // arrivals are appended in the order they were stored before (the place of the old
        // cell in the storage order, then the place in it), new particles last by id
        let mut arrivals: Vec<_> = moves
            .iter()
            .map(|(id, old, new)| {
                let at = old.map(|o| {
                    let k = self
                        .store
                        .get(&o)
                        .and_then(|l| l.iter().position(|x| x == id));
                    (worker(&o), [o[2], o[1], o[0]], k.unwrap_or(usize::MAX))
                });
                (at.is_none(), at, *id, *new)
            })
            .collect();
        for (id, old, _) in &moves {
            if let Some(o) = old {
                if let Some(l) = self.store.get_mut(o) {
                    // the last particle of the cell takes the leaver's place (measured)
                    if let Some(k) = l.iter().position(|x| x == id) {
                        l.swap_remove(k);
                    }
                }
            }
        }
        arrivals.sort();
        for (_, _, id, new) in arrivals {
            self.store.entry(new).or_default().push(id);
        }
        for (id, old, new) in moves {
            let l = self.lists.entry(new).or_default();
            let foreign = old.is_some_and(|o| worker(&o) != worker(&new));
            if foreign {
                l.push(id);
            } else {
                let at = l.iter().position(|&x| x > id).unwrap_or(l.len());
                l.insert(at, id);
            }
            self.cell_of.insert(id, new);
        }
        self.rank.clear();
        for l in self.lists.values() {
            for (k, &id) in l.iter().enumerate() {
                self.rank.insert(id, k as u32);
            }
        }
    }

    /// The particles' ids in ESyS's storage order (what `getParticleList` returns): worker by
    /// worker (MPI rank order, the last axis fastest), within a worker cell by cell with z most
    /// significant, then y, then x, and inside a cell in the cell's list order (measured).
    pub fn storage_order(&self, cells: &EsysCells, workers: [i64; 3]) -> Vec<i64> {
        let worker = |c: &[i64; 3]| worker_of(cells, workers, c);
        let mut keys: Vec<&[i64; 3]> = self.store.keys().collect();
        keys.sort_by_key(|c| (worker(c), c[2], c[1], c[0]));
        keys.into_iter()
            .flat_map(|c| self.store[c].iter().copied())
            .collect()
    }

    fn rank(&self, id: i64) -> i64 {
        self.rank.get(&id).map(|&r| r as i64).unwrap_or(id)
    }
}

/// Position of an interaction in ESyS's storage, as seen from one of its two particles.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord)]
pub struct OrderKey {
    epoch: u32,
    home: [i64; 3],
    /// 0 = pair inside the home cell, 1..=13 = forward neighbour offset (lexicographic), 14 = other
    block: u8,
    id_home: i64,
    id_other: i64,
}

impl OrderKey {
    /// The place of the `k`-th interaction of a loaded checkpoint: the file lists a group's
    /// interactions in storage order, and they come before any made later (epoch 0).
    pub fn loaded(k: usize) -> OrderKey {
        OrderKey {
            epoch: 0,
            home: [i64::MIN; 3],
            block: 0,
            id_home: k as i64,
            id_other: 0,
        }
    }
}

fn block(d: [i64; 3]) -> u8 {
    if d.iter().any(|v| v.abs() > 1) {
        return 14;
    }
    // forward offsets (> (0,0,0) lexicographically) in lexicographic order: 1..=13
    let idx = (d[0] + 1) * 9 + (d[1] + 1) * 3 + (d[2] + 1); // 0..26, (0,0,0) is 13
    (idx - 13) as u8
}

/// The key of a pair created at `epoch`, seen from the particle at `x_self` (id `id_self`) with its
/// partner's image at `x_other`. (`id_home`/`id_other` of the key hold list positions.)
pub fn key(
    cells: &EsysCells,
    order: &CellOrder,
    epoch: u32,
    x_self: &Vec3,
    id_self: i64,
    x_other: &Vec3,
    id_other: i64,
) -> OrderKey {
    let (cs, co) = (cells.cell_of(x_self), cells.cell_of(x_other));
    // positions in the cells' lists (a ghost image sits at its particle's place in its list)
    let (id_self, id_other) = (order.rank(id_self), order.rank(id_other));
    let (home, other, id_home, id_other) = if cs == co {
        (cs, co, id_self.min(id_other), id_self.max(id_other))
    } else if cs < co {
        (cs, co, id_self, id_other)
    } else {
        (co, cs, id_other, id_self)
    };
    let b = if home == other {
        0
    } else {
        block([other[0] - home[0], other[1] - home[1], other[2] - home[2]])
    };
    OrderKey {
        epoch,
        home,
        block: b,
        id_home,
        id_other,
    }
}

#[cfg(test)]
mod tests {
    use super::block;

    #[test]
    fn forward_offsets_in_lexicographic_order() {
        assert_eq!(block([0, 0, 1]), 1);
        assert_eq!(block([0, 1, -1]), 2);
        assert_eq!(block([1, -1, -1]), 5);
        assert_eq!(block([1, 1, 1]), 13);
    }
}
