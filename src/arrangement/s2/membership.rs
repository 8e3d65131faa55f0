//! The sets containing every vertex, edge and face (step 6 of the module docs), updated
//! incrementally along every circle, and interior test points of faces.

use super::geometry::{arc_midpoint, in_set, on_arc};
use super::{S2Arrangement, SphericalRegion};
use crate::exact::{Kernel3, Sign};
use std::collections::HashMap;

impl<K: Kernel3> S2Arrangement<K> {
    /// Sets containing every vertex, edge and face, updated incrementally along circles.
    pub(super) fn compute_membership(&mut self, on_circle: &[Vec<usize>]) {
        let nr = self.regions.len();
        let incident: Vec<Vec<u32>> = self
            .vertices
            .iter()
            .map(|v| {
                let mut r: Vec<u32> = v.incidence.iter().map(|x| x.0).collect();
                r.sort_unstable();
                r.dedup();
                r
            })
            .collect();
        let mut done = vec![false; self.vertices.len()];
        let mut member = vec![false; nr];
        let mut members: Vec<u32> = Vec::new();
        let direct = |regions: &[SphericalRegion<K::Dir>], d: &K::Dir| -> Vec<u32> {
            (0..regions.len() as u32)
                .filter(|&r| in_set::<K>(&regions[r as usize], d))
                .collect()
        };
        let collect = |member: &[bool], members: &mut Vec<u32>| -> Vec<u32> {
            members.retain(|&r| member[r as usize]);
            members.sort_unstable();
            members.dedup();
            members.clone()
        };
        let mut edge_from: HashMap<(usize, usize), usize> = HashMap::new();
        for (e, edge) in self.edges.iter().enumerate() {
            edge_from.insert((edge.circle, edge.from), e);
        }
        for (c, verts) in on_circle.iter().enumerate() {
            let m = verts.len();
            if m == 0 {
                continue;
            }
            let n = self.circles[c].clone();
            let covered = |k: usize| edge_from.contains_key(&(c, verts[k % m]));
            let start = (0..m)
                .find(|&k| covered(k) && !covered(k + m - 1))
                .unwrap_or(0);
            let mut have = false;
            for step in 0..=m {
                let k = start + step;
                let v = verts[k % m];
                if have {
                    for &r in &incident[v] {
                        member[r as usize] = false;
                    }
                    let inside = collect(&member, &mut members);
                    if done[v] {
                        if self.vertices[v].inside != inside {
                            self.consistent = false;
                        }
                    } else {
                        self.vertices[v].inside = inside;
                        done[v] = true;
                    }
                }
                if step == m {
                    break;
                }
                match edge_from.get(&(c, v)) {
                    Some(&e) => {
                        let to = self.edges[e].to;
                        let mid =
                            arc_midpoint::<K>(&n, &self.vertices[v].dir, &self.vertices[to].dir);
                        if !have {
                            for &r in &members {
                                member[r as usize] = false;
                            }
                            members = direct(&self.regions, &mid);
                            for &r in &members {
                                member[r as usize] = true;
                            }
                            have = true;
                        } else {
                            for &r in &incident[v] {
                                let now = in_set::<K>(&self.regions[r as usize], &mid);
                                member[r as usize] = now;
                                if now {
                                    members.push(r);
                                }
                            }
                        }
                        self.edges[e].inside = collect(&member, &mut members);
                    }
                    None => have = false,
                }
            }
        }
        for (v, d) in done.iter().enumerate() {
            if !d {
                self.vertices[v].inside = direct(&self.regions, &self.vertices[v].dir);
            }
        }
        // faces: an edge's sets plus the sets it bounds on the face's side
        let nh = 2 * self.edges.len();
        let mut any_half = vec![usize::MAX; self.true_faces.len()];
        for h in 0..nh {
            let tf = self.true_face_of[self.face_of[h]];
            if any_half[tf] == usize::MAX {
                any_half[tf] = h;
            }
        }
        for f in 0..self.true_faces.len() {
            let h = self.true_faces[f].boundary;
            let inside = if h == usize::MAX {
                // a face without real boundary: no arcs at all, or only virtual ones
                if any_half[f] != usize::MAX {
                    self.edges[any_half[f] / 2].inside.clone()
                } else {
                    // no edge at all: any direction that is not a vertex is in the face
                    direct(&self.regions, &self.probe_off_vertices())
                }
            } else {
                let e = &self.edges[h / 2];
                let left_positive = h.is_multiple_of(2);
                let mut inside = e.inside.clone();
                for &(r, pos) in &e.bounding {
                    if pos == left_positive {
                        inside.push(r);
                    }
                }
                inside.sort_unstable();
                inside.dedup();
                inside
            };
            self.true_faces[f].inside = inside;
        }
    }

    /// A direction that is not a vertex (for an arrangement without edges).
    pub(super) fn probe_off_vertices(&self) -> K::Dir {
        let keys: std::collections::HashSet<K::DirKey> =
            self.vertices.iter().map(|v| K::key3(&v.dir)).collect();
        [
            [0, 0, 1],
            [1, 0, 0],
            [0, 1, 0],
            [1, 2, 3],
            [-3, 1, 2],
            [2, -3, 1],
        ]
        .into_iter()
        .map(|v| K::from_ints3(v))
        .find(|d| !keys.contains(&K::key3(d)))
        .unwrap_or_else(|| K::from_ints3([5, 7, 11]))
    }

    /// A direction strictly inside a true face: from the midpoint of a boundary edge, towards
    /// the face, stopping halfway to the first arc met.
    pub fn face_interior(&self, f: usize) -> K::Dir {
        let h = self.true_faces[f].boundary;
        if h == usize::MAX {
            // no real arc at all: the face is the sphere minus isolated points
            return self.probe_off_vertices();
        }
        let e = &self.edges[h / 2];
        let n = &self.circles[e.circle];
        // the constructions reduced (primitive, on the exact kernels): the direction printed
        // does not depend on how its inputs were scaled
        let m = K::reduce3(&arc_midpoint::<K>(
            n,
            &self.vertices[e.from].dir,
            &self.vertices[e.to].dir,
        ));
        let side = if h.is_multiple_of(2) {
            n.clone()
        } else {
            K::neg3(n)
        };
        let g = K::reduce3(&K::cross3(&m, &side));
        let mut closest = side.clone();
        // strictly between m and the current closest point, on the way towards `side`
        let ahead = |p: &K::Dir, closest: &K::Dir| {
            K::det3(&g, &m, p) == Sign::Positive && K::det3(&g, p, closest) == Sign::Positive
        };
        for arc in self.arcs.iter().filter(|a| a.region.is_some()) {
            let nc = &self.circles[arc.circle];
            let x = K::cross3(&g, nc);
            if K::is_zero3(&x) {
                // the arc lies on the circle we walk along (a crack, say): it starts where we
                // would first meet it — one of its endpoints (it cannot contain m: m would be
                // a vertex)
                if let Some((s, t)) = arc.ends {
                    for p in [&self.vertices[s].dir, &self.vertices[t].dir] {
                        if ahead(p, &closest) {
                            closest = p.clone();
                        }
                    }
                }
                continue;
            }
            for p in [x.clone(), K::neg3(&x)] {
                let on = match arc.ends {
                    None => true,
                    Some((s, t)) => {
                        on_arc::<K>(nc, &self.vertices[s].dir, &self.vertices[t].dir, &p)
                    }
                };
                if on && ahead(&p, &closest) {
                    closest = p;
                }
            }
        }
        // an isolated boundary point on the way is a cell of its own: stop before it too
        for &(_, v) in &self.isolated {
            let p = &self.vertices[v].dir;
            if K::dot3(&g, p).is_zero() && ahead(p, &closest) {
                closest = p.clone();
            }
        }
        K::reduce3(&K::add3(&m, &K::reduce3(&closest)))
    }
}
