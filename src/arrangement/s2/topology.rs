//! The combinatorial half of the arrangement (the faces of step 5 and the true cells of step 4): faces of the
//! refined arrangement from the rotation system (a half-edge structure, `next` = clockwise
//! neighbour of the twin), Euler's relation, and the true cells — faces merged across
//! virtual edges, edges merged through vertices that are not true ones. No geometry here.

use super::{S2Edge, S2Vertex, TrueEdge, TrueFace};
use std::collections::HashMap;

pub(super) struct UnionFind(Vec<usize>);

impl UnionFind {
    pub(super) fn new(n: usize) -> UnionFind {
        UnionFind((0..n).collect())
    }
    pub(super) fn find(&mut self, x: usize) -> usize {
        let mut r = x;
        while self.0[r] != r {
            r = self.0[r];
        }
        let mut y = x;
        while self.0[y] != r {
            let n = self.0[y];
            self.0[y] = r;
            y = n;
        }
        r
    }
    pub(super) fn union(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.0[ra] = rb;
        }
    }
}

/// The origin vertex of half-edge `h` (`2e` runs along edge `e`, `2e + 1` against it).
pub(super) fn origin(edges: &[S2Edge], h: usize) -> usize {
    if h.is_multiple_of(2) {
        edges[h / 2].from
    } else {
        edges[h / 2].to
    }
}

/// The faces of the refined arrangement.
pub(super) struct Faces {
    /// `next` half-edge around its face.
    pub next: Vec<usize>,
    /// Face of each half-edge.
    pub face_of: Vec<usize>,
    /// Number of faces.
    pub count: usize,
    /// Whether every face walk closed and Euler's relation holds.
    pub consistent: bool,
}

/// Step 5: faces by walking `next`, given the outgoing half-edges of every vertex in
/// counter-clockwise order (`rotation`).
pub(super) fn faces(edges: &[S2Edge], rotation: &[Vec<usize>]) -> Faces {
    let nh = 2 * edges.len();
    let out = rotation;
    let origin = |h: usize| origin(edges, h);
    let mut consistent = true;
    let mut position = vec![0usize; nh];
    for list in out {
        for (i, &h) in list.iter().enumerate() {
            position[h] = i;
        }
    }
    let mut next = vec![usize::MAX; nh];
    for h in 0..nh {
        let twin = h ^ 1;
        let v = origin(twin);
        let list = &out[v];
        let p = position[twin];
        next[h] = list[(p + list.len() - 1) % list.len()];
    }
    let mut face_of = vec![usize::MAX; nh];
    let mut refined_faces = 0usize;
    for h in 0..nh {
        if face_of[h] != usize::MAX {
            continue;
        }
        let mut x = h;
        let mut steps = 0;
        while face_of[x] == usize::MAX {
            face_of[x] = refined_faces;
            x = next[x];
            steps += 1;
            if steps > nh {
                consistent = false;
                break;
            }
        }
        refined_faces += 1;
    }
    if nh == 0 {
        refined_faces = 1;
    }
    let used_vertices = out.iter().filter(|l| !l.is_empty()).count();
    if nh > 0 && used_vertices as i64 - edges.len() as i64 + refined_faces as i64 != 2 {
        consistent = false;
    }
    Faces {
        next,
        face_of,
        count: refined_faces,
        consistent,
    }
}

/// The true cells.
pub(super) struct TrueCells {
    /// True face of each refined face.
    pub true_face_of: Vec<usize>,
    /// The true edges.
    pub true_edges: Vec<TrueEdge>,
    /// The true faces.
    pub true_faces: Vec<TrueFace>,
}

/// The true cells (step 4): faces merged across virtual edges, edges merged through vertices that are not
/// true ones.
pub(super) fn true_cells<D>(
    edges: &[S2Edge],
    vertices: &[S2Vertex<D>],
    circle_edges: &[Vec<usize>],
    faces: &Faces,
) -> TrueCells {
    let nh = 2 * edges.len();
    let (face_of, refined_faces) = (&faces.face_of, faces.count);
    let mut fu = UnionFind::new(refined_faces);
    for (e, edge) in edges.iter().enumerate() {
        if !edge.real {
            fu.union(face_of[2 * e], face_of[2 * e + 1]);
        }
    }
    let mut first_real = vec![usize::MAX; refined_faces];
    for h in 0..nh {
        if edges[h / 2].real && first_real[face_of[h]] == usize::MAX {
            first_real[face_of[h]] = h;
        }
    }
    let mut true_face_of = vec![usize::MAX; refined_faces];
    let mut root_face = vec![usize::MAX; refined_faces];
    let mut true_faces: Vec<TrueFace> = Vec::new();
    for f in 0..refined_faces {
        let r = fu.find(f);
        if root_face[r] == usize::MAX {
            root_face[r] = true_faces.len();
            true_faces.push(TrueFace {
                boundary: usize::MAX,
                inside: Vec::new(),
            });
        }
        let tf = root_face[r];
        true_face_of[f] = tf;
        if true_faces[tf].boundary == usize::MAX {
            true_faces[tf].boundary = first_real[f];
        }
    }
    let mut true_edges: Vec<TrueEdge> = Vec::new();
    for (c, list) in circle_edges.iter().enumerate() {
        let real: Vec<usize> = list.iter().copied().filter(|&e| edges[e].real).collect();
        if real.is_empty() {
            continue;
        }
        let is_true = |v: usize| vertices[v].real;
        let mut used = vec![false; real.len()];
        let pos_of: HashMap<usize, usize> = real
            .iter()
            .enumerate()
            .map(|(i, &e)| (edges[e].from, i))
            .collect();
        let ends_at: std::collections::HashSet<usize> = real
            .iter()
            .filter(|&&e| edges[e].from != edges[e].to)
            .map(|&e| edges[e].to)
            .collect();
        let starts: Vec<usize> = (0..real.len())
            .filter(|&i| is_true(edges[real[i]].from) || !ends_at.contains(&edges[real[i]].from))
            .collect();
        for &s in &starts {
            if used[s] {
                continue;
            }
            let mut pieces = Vec::new();
            let mut i = s;
            loop {
                used[i] = true;
                pieces.push(real[i]);
                let to = edges[real[i]].to;
                if is_true(to) {
                    break;
                }
                match pos_of.get(&to) {
                    Some(&j) if !used[j] => i = j,
                    _ => break,
                }
            }
            let (from, to) = (edges[pieces[0]].from, edges[pieces[pieces.len() - 1]].to);
            // a chain closing on itself through no true vertex is a whole circle
            let ends = if from == to && !is_true(from) {
                None
            } else {
                Some((from, to))
            };
            true_edges.push(TrueEdge {
                circle: c,
                pieces,
                ends,
            });
        }
        let rest: Vec<usize> = (0..real.len())
            .filter(|&i| !used[i])
            .map(|i| real[i])
            .collect();
        if !rest.is_empty() {
            true_edges.push(TrueEdge {
                circle: c,
                pieces: rest,
                ends: None,
            });
        }
    }
    TrueCells {
        true_face_of,
        true_edges,
        true_faces,
    }
}
