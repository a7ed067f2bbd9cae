//! Inputs: `.geo` geometry files, Python decks, restart checkpoints (`loadCheckPoint`), mesh
//! files (`readMesh`), and the column packer that writes `.geo` files.

pub mod deck;
pub mod geo;
pub mod mesh;
pub mod pack;
pub mod restart;
pub mod tokens;
