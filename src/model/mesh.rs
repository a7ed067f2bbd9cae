//! Triangle meshes (ESyS `readMesh`, `createTriMesh`): nodes with ids, triangles over node ids,
//! and the unique edges between them; moved by `translateMeshBy` / `moveSingleMeshNodeBy`.
//! Each triangle keeps the reaction force of the last step (the `force` triangle field).
//! Measured against ESyS: reference_data/esys/findings/mesh_2d.md §1.

use crate::math::Vec3;
use std::collections::HashMap;

#[derive(Debug, Clone)]
pub struct Triangle {
    pub id: i64,
    pub tag: i64,
    /// Node indices (into [`Mesh::nodes`]) in the file's order.
    pub nodes: [usize; 3],
}

/// An edge: `a` is the node with the smaller id (ESyS measures the edge from it: the
/// arithmetic, and so the bits, depend on the direction), with the triangles it borders.
#[derive(Debug, Clone)]
pub struct Edge {
    pub a: usize,
    pub b: usize,
    pub tris: Vec<usize>,
}

#[derive(Debug, Clone)]
pub struct Mesh {
    pub name: String,
    pub node_ids: Vec<i64>,
    pub nodes: Vec<Vec3>,
    pub tris: Vec<Triangle>,
    pub edges: Vec<Edge>,
    /// Per node, the triangles that use it.
    pub node_tris: Vec<Vec<usize>>,
    /// Per triangle: the force on it in the last step (minus the forces it gave particles).
    pub force: Vec<Vec3>,
    /// Per triangle, its unit normal as of its last change of shape: translating a mesh
    /// keeps it (ESyS moves the triangles without recomputing their normals; recomputing
    /// them from the moved nodes changes their last bits, measured in the mesh_hopper case).
    normals: Vec<Vec3>,
    index: HashMap<i64, usize>,
}

impl Mesh {
    /// A mesh from its nodes `(id, position)` and triangles `(id, tag, node ids)`.
    pub fn new(
        name: String,
        nodes: &[(i64, Vec3)],
        tris: &[(i64, i64, [i64; 3])],
    ) -> Result<Mesh, String> {
        let mut index = HashMap::new();
        for (k, (id, _)) in nodes.iter().enumerate() {
            if index.insert(*id, k).is_some() {
                return Err(format!("node id {id} appears twice"));
            }
        }
        let mut out = Mesh {
            name,
            node_ids: nodes.iter().map(|n| n.0).collect(),
            nodes: nodes.iter().map(|n| n.1).collect(),
            tris: Vec::with_capacity(tris.len()),
            edges: Vec::new(),
            node_tris: vec![Vec::new(); nodes.len()],
            force: vec![Vec3::zeros(); tris.len()],
            normals: Vec::new(),
            index,
        };
        let mut edge_at: HashMap<(usize, usize), usize> = HashMap::new();
        for (t, &(id, tag, ids)) in tris.iter().enumerate() {
            let mut n = [0usize; 3];
            for k in 0..3 {
                n[k] = out.node(ids[k]).ok_or_else(|| {
                    format!(
                        "triangle {id} uses node {}, which the mesh does not have",
                        ids[k]
                    )
                })?;
            }
            if n[0] == n[1] || n[1] == n[2] || n[0] == n[2] {
                return Err(format!("triangle {id} uses a node twice"));
            }
            for k in 0..3 {
                out.node_tris[n[k]].push(t);
                let (p, q) = (n[k], n[(k + 1) % 3]);
                let (a, b) = if out.node_ids[p] < out.node_ids[q] {
                    (p, q)
                } else {
                    (q, p)
                };
                let e = *edge_at.entry((a, b)).or_insert_with(|| {
                    out.edges.push(Edge {
                        a,
                        b,
                        tris: Vec::new(),
                    });
                    out.edges.len() - 1
                });
                out.edges[e].tris.push(t);
            }
            out.tris.push(Triangle { id, tag, nodes: n });
        }
        out.normals = (0..out.tris.len())
            .map(|t| out.computed_normal(t))
            .collect();
        Ok(out)
    }

    /// `translateMeshBy`: every node moves; the triangles keep their normals.
    pub fn translate(&mut self, d: Vec3) {
        self.nodes.iter_mut().for_each(|n| *n += d);
    }

    /// `moveSingleMeshNodeBy`: the node moves and the triangles using it get new normals.
    pub fn move_node(&mut self, k: usize, d: Vec3) {
        self.nodes[k] += d;
        for t in self.node_tris[k].clone() {
            self.normals[t] = self.computed_normal(t);
        }
    }

    pub fn node(&self, id: i64) -> Option<usize> {
        self.index.get(&id).copied()
    }

    pub fn corners(&self, t: usize) -> [Vec3; 3] {
        let n = self.tris[t].nodes;
        [self.nodes[n[0]], self.nodes[n[1]], self.nodes[n[2]]]
    }

    /// The unit normal of triangle `t`, `(P2 - P0) x (P1 - P0)` normalised by division: the front
    /// is the side from which its nodes run clockwise (measured).
    pub fn normal(&self, t: usize) -> Vec3 {
        self.normals[t]
    }

    fn computed_normal(&self, t: usize) -> Vec3 {
        let [p0, p1, p2] = self.corners(t);
        let c = (p2 - p0).cross(&(p1 - p0));
        c / c.dot(&c).sqrt()
    }

    /// Whether the projection of `x` onto the plane of triangle `t` lies inside it (its
    /// boundary counts as inside).
    pub fn projects_inside(&self, t: usize, x: &Vec3) -> bool {
        let [p0, p1, p2] = self.corners(t);
        let n = (p1 - p0).cross(&(p2 - p0));
        // the point is on the inner side of each edge (same turn as the triangle)
        [(p0, p1), (p1, p2), (p2, p0)]
            .iter()
            .all(|(a, b)| (*b - *a).cross(&(*x - *a)).dot(&n) >= 0.0)
    }
}
