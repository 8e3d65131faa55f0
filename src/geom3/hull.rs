//! Exact convex hulls in R³, coplanar facets merged.
//!
//! Incremental construction (Clarkson–Shor style, without conflict lists):
//! start from a tetrahedron of four non-coplanar points, add the others one by
//! one, delete the triangles that see the new point strictly (orientation
//! sign positive) and cone the horizon to it. With exact orientation signs
//! the visible set is always a topological disc and coplanar points are
//! handled by the strict test (a point in the plane of a facet and inside it
//! changes nothing). Adjacent coplanar triangles are merged into polygonal
//! facets at the end, and vertices that end up in the interior of a facet or
//! an edge are dropped. A float kernel's inconsistent signs can break the
//! disc property; the construction then reports [`HullError::Inconsistent`]
//! instead of looping or panicking.

use crate::exact::{Kernel3, Sign};
use std::collections::HashMap;

/// A point of kernel `K`.
pub type P3<K> = [<K as crate::exact::Kernel>::Coord; 3];

/// Why a hull could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HullError {
    /// Fewer than four points, or all points coplanar.
    Flat,
    /// The predicates contradicted each other (only in a float kernel).
    Inconsistent,
}

/// A facet: a convex polygon, its vertices counter-clockwise seen from outside.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HullFacet {
    /// Indices into [`Hull::points`], counter-clockwise seen from outside.
    pub vertices: Vec<usize>,
}

/// A convex polytope: input points, the hull's vertices and facets.
#[derive(Clone, Debug)]
pub struct Hull<K: Kernel3> {
    /// The input points (all of them; only [`Hull::vertices`] are hull vertices).
    pub points: Vec<P3<K>>,
    /// Indices of the points that are vertices of the hull.
    pub vertices: Vec<usize>,
    /// The facets.
    pub facets: Vec<HullFacet>,
}

#[derive(Clone, Debug)]
struct Tri {
    v: [usize; 3],
    alive: bool,
}

impl<K: Kernel3> Hull<K> {
    /// The convex hull of `points` (duplicates allowed).
    ///
    /// Complexity: O(n·T) orientation tests for n points and T triangles ever created (dead
    /// triangles are kept and skipped), at most O(n³); O(n·f) when few are replaced.
    ///
    /// ```
    /// use apart::exact::Exact;
    /// use apart::geom3::Hull;
    /// let mut cube = vec![];
    /// for x in [0, 2] { for y in [0, 2] { for z in [0, 2] { cube.push([x, y, z]); } } }
    /// cube.push([1, 1, 1]); // interior
    /// cube.push([1, 1, 2]); // in a facet
    /// let h = Hull::<Exact>::new(cube).unwrap();
    /// assert_eq!(h.facets.len(), 6);
    /// assert_eq!(h.vertices.len(), 8);
    /// assert!(h.facets.iter().all(|f| f.vertices.len() == 4));
    /// ```
    pub fn new(points: Vec<P3<K>>) -> Result<Hull<K>, HullError> {
        let n = points.len();
        if n < 4 {
            return Err(HullError::Flat);
        }
        // initial tetrahedron: p0, p1 distinct, p2 not collinear, p3 not coplanar
        let o = |a: usize, b: usize, c: usize, d: usize| {
            K::orient3d(&points[a], &points[b], &points[c], &points[d])
        };
        let i0 = 0;
        let i1 = match (1..n).find(|&i| !K::is_zero3(&K::dir_between(&points[i0], &points[i]))) {
            Some(i) => i,
            None => return Err(HullError::Flat),
        };
        let d01 = K::dir_between(&points[i0], &points[i1]);
        let i2 = match (1..n)
            .find(|&i| !K::is_zero3(&K::cross3(&d01, &K::dir_between(&points[i0], &points[i]))))
        {
            Some(i) => i,
            None => return Err(HullError::Flat),
        };
        let i3 = match (1..n).find(|&i| !o(i0, i1, i2, i).is_zero()) {
            Some(i) => i,
            None => return Err(HullError::Flat),
        };
        let mut tris: Vec<Tri> = Vec::new();
        // orient each face outward: the fourth point must be on the negative side
        let add_face = |tris: &mut Vec<Tri>, a: usize, b: usize, c: usize, inside: usize| {
            if o(a, b, c, inside) == Sign::Negative {
                tris.push(Tri {
                    v: [a, b, c],
                    alive: true,
                });
            } else {
                tris.push(Tri {
                    v: [a, c, b],
                    alive: true,
                });
            }
        };
        add_face(&mut tris, i0, i1, i2, i3);
        add_face(&mut tris, i0, i1, i3, i2);
        add_face(&mut tris, i0, i2, i3, i1);
        add_face(&mut tris, i1, i2, i3, i0);
        let mut on_hull = vec![false; n];
        for i in [i0, i1, i2, i3] {
            on_hull[i] = true;
        }
        for p in 0..n {
            if on_hull[p] {
                continue;
            }
            let visible: Vec<usize> = (0..tris.len())
                .filter(|&t| {
                    tris[t].alive
                        && o(tris[t].v[0], tris[t].v[1], tris[t].v[2], p) == Sign::Positive
                })
                .collect();
            if visible.is_empty() {
                continue;
            }
            // horizon: directed edges of visible triangles whose reverse is not in a visible triangle
            let mut vis_edges: HashMap<(usize, usize), ()> = HashMap::new();
            for &t in &visible {
                let v = tris[t].v;
                for k in 0..3 {
                    vis_edges.insert((v[k], v[(k + 1) % 3]), ());
                }
            }
            let horizon: Vec<(usize, usize)> = vis_edges
                .keys()
                .filter(|&&(a, b)| !vis_edges.contains_key(&(b, a)))
                .copied()
                .collect();
            // a disc has a horizon that is one cycle: as many edges as distinct start vertices
            let mut starts: Vec<usize> = horizon.iter().map(|e| e.0).collect();
            starts.sort_unstable();
            starts.dedup();
            if horizon.len() < 3 || starts.len() != horizon.len() {
                return Err(HullError::Inconsistent);
            }
            for &t in &visible {
                tris[t].alive = false;
            }
            for (a, b) in horizon {
                tris.push(Tri {
                    v: [a, b, p],
                    alive: true,
                });
            }
            on_hull[p] = true;
        }
        let live: Vec<[usize; 3]> = tris.iter().filter(|t| t.alive).map(|t| t.v).collect();
        merge_coplanar::<K>(points, live)
    }

    /// The hull of a solid axis-aligned box given by its eight corners, point `k` having the
    /// high coordinate on axis `t` iff bit `t` of `k` is set (`lo < hi` on every axis): its
    /// six facets are known, no predicate is evaluated.
    ///
    /// ```
    /// use apart::exact::{Exact, Kernel3, Sign};
    /// use apart::geom3::Hull;
    /// let corners: Vec<[i64; 3]> = (0..8).map(|k| [k & 1, k >> 1 & 1, k >> 2 & 1].map(|b| 3 * b as i64)).collect();
    /// let b = Hull::<Exact>::of_box(corners.clone());
    /// let h = Hull::<Exact>::new(corners).unwrap();
    /// assert_eq!(b.facets.len(), h.facets.len());
    /// for f in &b.facets {
    ///     // every facet is a supporting plane with the box behind it
    ///     let v = &f.vertices;
    ///     assert!(b.points.iter().all(|p| Exact::orient3d(&b.points[v[0]], &b.points[v[1]], &b.points[v[2]], p) != Sign::Positive));
    /// }
    /// ```
    pub fn of_box(points: Vec<P3<K>>) -> Hull<K> {
        debug_assert_eq!(points.len(), 8);
        let facets = [
            [0, 4, 6, 2],
            [1, 3, 7, 5],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 2, 3, 1],
            [4, 5, 7, 6],
        ]
        .iter()
        .map(|f| HullFacet {
            vertices: f.to_vec(),
        })
        .collect();
        Hull {
            points,
            vertices: (0..8).collect(),
            facets,
        }
    }

    /// The edges of the hull as pairs of point indices (each once, `a < b`).
    pub fn edges(&self) -> Vec<(usize, usize)> {
        let mut e: Vec<(usize, usize)> = Vec::new();
        for f in &self.facets {
            let m = f.vertices.len();
            for k in 0..m {
                let (a, b) = (f.vertices[k], f.vertices[(k + 1) % m]);
                e.push((a.min(b), a.max(b)));
            }
        }
        e.sort_unstable();
        e.dedup();
        e
    }

    /// The outward normal of a facet (a direction, not normalised).
    pub fn normal(&self, f: &HullFacet) -> K::Dir {
        let v = &f.vertices;
        let a = K::dir_between(&self.points[v[0]], &self.points[v[1]]);
        let b = K::dir_between(&self.points[v[0]], &self.points[v[2]]);
        K::cross3(&a, &b)
    }
}

/// Merges adjacent coplanar triangles into polygons and drops non-vertices.
fn merge_coplanar<K: Kernel3>(
    points: Vec<P3<K>>,
    tris: Vec<[usize; 3]>,
) -> Result<Hull<K>, HullError> {
    let t = tris.len();
    let mut owner: HashMap<(usize, usize), usize> = HashMap::new();
    for (i, v) in tris.iter().enumerate() {
        for k in 0..3 {
            if owner.insert((v[k], v[(k + 1) % 3]), i).is_some() {
                return Err(HullError::Inconsistent);
            }
        }
    }
    // union-find over triangles sharing an edge and a plane
    let mut parent: Vec<usize> = (0..t).collect();
    fn find(p: &mut [usize], x: usize) -> usize {
        let mut r = x;
        while p[r] != r {
            r = p[r];
        }
        let mut y = x;
        while p[y] != r {
            let n = p[y];
            p[y] = r;
            y = n;
        }
        r
    }
    for (i, v) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            let Some(&j) = owner.get(&(b, a)) else {
                return Err(HullError::Inconsistent);
            };
            if j > i {
                // coplanar when j's third vertex lies in i's plane
                let w = tris[j]
                    .iter()
                    .copied()
                    .find(|&x| x != a && x != b)
                    .unwrap_or(a);
                if K::orient3d(&points[v[0]], &points[v[1]], &points[v[2]], &points[w]).is_zero() {
                    let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                    parent[ri] = rj;
                }
            }
        }
    }
    // boundary edges of each group form its polygon (one cycle for a convex facet)
    let mut groups: HashMap<usize, Vec<(usize, usize)>> = HashMap::new();
    for (i, v) in tris.iter().enumerate() {
        let r = find(&mut parent, i);
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            let j = owner[&(b, a)];
            if find(&mut parent, j) != r {
                groups.entry(r).or_default().push((a, b));
            }
        }
    }
    let mut keys: Vec<usize> = groups.keys().copied().collect();
    keys.sort_unstable();
    let mut facets = Vec::with_capacity(keys.len());
    for r in keys {
        let edges = &groups[&r];
        let next: HashMap<usize, usize> = edges.iter().copied().collect();
        if next.len() != edges.len() {
            return Err(HullError::Inconsistent);
        }
        let start = edges.iter().map(|e| e.0).min().unwrap_or(0);
        let mut cycle = vec![start];
        let mut cur = next[&start];
        while cur != start {
            if cycle.len() > edges.len() {
                return Err(HullError::Inconsistent);
            }
            cycle.push(cur);
            cur = match next.get(&cur) {
                Some(&c) => c,
                None => return Err(HullError::Inconsistent),
            };
        }
        if cycle.len() != edges.len() {
            return Err(HullError::Inconsistent);
        }
        facets.push(cycle);
    }
    // drop vertices where a facet's boundary goes straight on
    let mut facets: Vec<Vec<usize>> = facets
        .into_iter()
        .map(|cyc| {
            let m = cyc.len();
            (0..m)
                .filter(|&k| {
                    let (a, b, c) = (cyc[(k + m - 1) % m], cyc[k], cyc[(k + 1) % m]);
                    let u = K::dir_between(&points[a], &points[b]);
                    let w = K::dir_between(&points[b], &points[c]);
                    !K::is_zero3(&K::cross3(&u, &w))
                })
                .map(|k| cyc[k])
                .collect()
        })
        .collect();
    facets.retain(|f| f.len() >= 3);
    let mut vertices: Vec<usize> = facets.iter().flatten().copied().collect();
    vertices.sort_unstable();
    vertices.dedup();
    Ok(Hull {
        points,
        vertices,
        facets: facets
            .into_iter()
            .map(|vertices| HullFacet { vertices })
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{Exact, NaiveF64, RobustF64};

    #[test]
    fn octahedron_and_flat() {
        let oct = vec![
            [1, 0, 0],
            [-1, 0, 0],
            [0, 1, 0],
            [0, -1, 0],
            [0, 0, 1],
            [0, 0, -1],
            [0, 0, 0],
        ];
        let h = Hull::<Exact>::new(oct).unwrap();
        assert_eq!(
            (h.vertices.len(), h.facets.len(), h.edges().len()),
            (6, 8, 12)
        );
        let flat = vec![[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0], [2, 3, 0]];
        assert_eq!(Hull::<Exact>::new(flat).unwrap_err(), HullError::Flat);
        // many coplanar and collinear points on a box
        let mut pts = vec![];
        for x in 0..4 {
            for y in 0..3 {
                for z in 0..3 {
                    pts.push([x, y, z]);
                }
            }
        }
        let h = Hull::<Exact>::new(pts.clone()).unwrap();
        assert_eq!(
            (h.vertices.len(), h.facets.len(), h.edges().len()),
            (8, 6, 12)
        );
        let pf: Vec<[f64; 3]> = pts
            .iter()
            .map(|p| [p[0] as f64, p[1] as f64, p[2] as f64])
            .collect();
        let hr = Hull::<RobustF64>::new(pf.clone()).unwrap();
        assert_eq!(hr.facets.len(), 6);
        let hn = Hull::<NaiveF64>::new(pf).unwrap();
        assert_eq!(hn.facets.len(), 6);
        // facets are counter-clockwise from outside: normal · (vertex − interior point) > 0
        for f in &h.facets {
            let nrm = h.normal(f);
            let out = Exact::dir_between(&[1, 1, 1], &h.points[f.vertices[0]]);
            assert_eq!(Exact::dot3(&nrm, &out), Sign::Positive);
        }
    }
}
