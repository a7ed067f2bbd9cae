//! ESyS's summation order. A particle's contact forces are added in the order its interaction
//! group stores the interactions, and floating-point addition is not associative, so matching
//! ESyS's numbers bit for bit in dense packings needs that order. Reconstructed from ESyS's
//! Precision=17 restart dumps (which list interactions in storage order):
//!
//! - a neighbour search creates pairs cell by cell on ESyS's grid (cell edge `gridSpacing`, origin
//!   the domain minimum padded symmetrically to whole cells on non-periodic axes), cells in
//!   lexicographic (x, y, z) order; within a cell particles go by ascending id; first the pairs
//!   inside the cell (i before j), then with the 13 forward neighbour cells, offsets in
//!   lexicographic order, home particle outer, neighbour particle inner;
//! - at a rebuild the interactions still "persistent" (`|D|^2 <= r0^2`) keep their places and the
//!   new ones are appended in creation order.
//!
//! So storage order is the order of (creation epoch, creation key). Across a periodic boundary
//! each side sees the partner's image in the cell next to its own (ESyS's ghost cells), so the key
//! is computed from each particle's side. This reproduces ESyS's forces for every particle of a
//! 5058-particle packing (3285 with 3 or more contacts), where sorting by partner id matches 73 %.

use crate::math::Vec3;
use crate::model::domain::Domain;

/// ESyS's neighbour grid, used only for the order keys.
#[derive(Debug, Clone, Copy)]
pub struct EsysCells {
    base: Vec3,
    cell: f64,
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
        for k in 0..3 {
            if !d.periodic[k] {
                let l = d.max[k] - d.min[k];
                let n = (l / gs).ceil();
                base[k] -= 0.5 * (n * gs - l);
            }
        }
        EsysCells { base, cell: gs }
    }

    fn cell_of(&self, x: &Vec3) -> [i64; 3] {
        let mut c = [0i64; 3];
        for k in 0..3 {
            c[k] = ((x[k] - self.base[k]) / self.cell).floor() as i64;
        }
        c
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

fn block(d: [i64; 3]) -> u8 {
    if d.iter().any(|v| v.abs() > 1) {
        return 14;
    }
    // forward offsets (> (0,0,0) lexicographically) in lexicographic order: 1..=13
    let idx = (d[0] + 1) * 9 + (d[1] + 1) * 3 + (d[2] + 1); // 0..26, (0,0,0) is 13
    (idx - 13) as u8
}

/// The key of a pair created at `epoch`, seen from the particle at `x_self` (id `id_self`) with its
/// partner's image at `x_other`.
pub fn key(
    cells: &EsysCells,
    epoch: u32,
    x_self: &Vec3,
    id_self: i64,
    x_other: &Vec3,
    id_other: i64,
) -> OrderKey {
    let (cs, co) = (cells.cell_of(x_self), cells.cell_of(x_other));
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
