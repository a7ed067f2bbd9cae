//! Mutators. Each is a function that changes the input in place and says whether it could; a
//! mutant is one to four of them applied in turn, chosen by weight from the grammar's table. The
//! generic ones work on bytes and lines; the per-grammar ones know enough of a deck, a `.geo` or a
//! TOML case to get past the lexer and reach the evaluator, the reader or the cross-checker.

// Every mutator has the one signature of `Op`, so those that only edit in place still take a Vec.
#![allow(clippy::ptr_arg)]

mod bytes;
mod deck;
mod geo;
mod lines;
mod toml;
pub mod values;

use crate::rng::Rng;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Grammar {
    Deck,
    Geo,
    Toml,
}

/// What a mutator may borrow from: the other seeds, for splicing.
pub struct Ctx<'a> {
    pub donors: &'a [&'a [u8]],
}

pub type Op = fn(&mut Rng, &mut Vec<u8>, &Ctx) -> bool;

/// A mutator, its name (logged with each mutant) and its weight in the draw.
pub struct Mutator {
    pub name: &'static str,
    pub op: Op,
    pub weight: u32,
}

const fn m(name: &'static str, op: Op, weight: u32) -> Mutator {
    Mutator { name, op, weight }
}

/// Byte- and line-level mutators, shared by every grammar.
const GENERIC: &[Mutator] = &[
    m("flip_bit", bytes::flip_bit, 2),
    m("insert_byte", bytes::insert_byte, 2),
    m("delete_bytes", bytes::delete_bytes, 2),
    m("truncate", bytes::truncate, 1),
    m("non_utf8", bytes::non_utf8, 1),
    m("multibyte", bytes::multibyte, 2),
    m("line_endings", bytes::line_endings, 1),
    m("tabs", bytes::tabs, 1),
    m("dup_line", lines::dup_line, 2),
    m("delete_line", lines::delete_line, 3),
    m("swap_lines", lines::swap_lines, 2),
    m("splice_line", lines::splice_line, 2),
    m("number", lines::number, 6),
];

pub fn table(g: Grammar) -> Vec<&'static Mutator> {
    let own: &[Mutator] = match g {
        Grammar::Deck => deck::MUTATORS,
        Grammar::Geo => geo::MUTATORS,
        Grammar::Toml => toml::MUTATORS,
    };
    GENERIC.iter().chain(own).collect()
}

/// Apply one to four mutators to `data`; the names of those that applied, in order.
pub fn mutate(rng: &mut Rng, data: &mut Vec<u8>, g: Grammar, ctx: &Ctx) -> Vec<&'static str> {
    let t = table(g);
    let total: u32 = t.iter().map(|m| m.weight).sum();
    let n = 1 + rng.below(4) * rng.below(2); // mostly one, so a mutant stays close to its seed
    let mut applied = Vec::new();
    for _ in 0..n * 3 {
        if applied.len() == n {
            break;
        }
        let mut w = rng.below(total as usize) as u32;
        let chosen = t
            .iter()
            .find(|m| {
                if w < m.weight {
                    return true;
                }
                w -= m.weight;
                false
            })
            .expect("weights sum to total");
        if (chosen.op)(rng, data, ctx) {
            applied.push(chosen.name);
        }
    }
    applied
}

#[cfg(test)]
mod tests {
    use super::*;

    const DECK: &[u8] = b"sim = LsmMpi(numWorkerProcesses=1, mpiDimList=[1, 1, 1])\nsim.setNumTimeSteps(300)\nx = 'a'\n";

    fn mutant(seed: u64, g: Grammar) -> (Vec<u8>, Vec<&'static str>) {
        let mut rng = Rng::for_iteration(seed, 3);
        let mut d = DECK.to_vec();
        let donors: Vec<&[u8]> = vec![DECK];
        let ops = mutate(&mut rng, &mut d, g, &Ctx { donors: &donors });
        (d, ops)
    }

    #[test]
    fn same_seed_same_mutant() {
        for seed in 0..200 {
            assert_eq!(mutant(seed, Grammar::Deck), mutant(seed, Grammar::Deck));
        }
    }

    #[test]
    fn every_mutator_survives_odd_inputs() {
        let inputs: [&[u8]; 5] = [
            b"",
            b"\n",
            b"(",
            b"LSMGeometry 1.2\nSimple\n",
            b"a = [\"x\"]\n[",
        ];
        for m in table(Grammar::Deck)
            .iter()
            .chain(&table(Grammar::Geo))
            .chain(&table(Grammar::Toml))
        {
            for (i, input) in inputs.iter().enumerate() {
                let mut rng = Rng::new(i as u64);
                let mut d = input.to_vec();
                (m.op)(&mut rng, &mut d, &Ctx { donors: &[] });
            }
        }
    }
}
