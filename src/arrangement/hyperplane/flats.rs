//! The lattice of flats of a central arrangement and its rays, by a canonical
//! depth-first search over restrictions.
//!
//! A *flat* is an intersection of hyperplanes; it is identified by its zero set
//! `Z(X) = {j : H_j ⊇ X}`. The rays of the arrangement (its minimal faces above the
//! lineality space `L`) lie on the flats of dimension `dim L + 1`, two per flat.
//!
//! # Method
//!
//! Every flat `X` is represented by the restriction of the arrangement to it: for every
//! hyperplane not containing `X`, its linear form restricted to `X`, in coordinates of
//! `X` (the original coordinates minus the pivot coordinates eliminated on the way).
//! Restricted forms that are parallel define the same hyperplane of `X`, so the
//! *classes* of parallel restricted forms are exactly the flats covered by `X`
//! (`Y = X ∩ H_C`, `Z(Y) = Z(X) ∪ C`), found by hashing primitive forms — repeated,
//! opposite and dependent rows (four contacts on one face) collapse here for free.
//!
//! Each flat has a canonical chain `R^d = X_0 ⊃ X_1 ⊃ … ⊃ X_t = Y` with
//! `X_{s+1} = X_s ∩ H_{i_s}`, `i_s = min(Z(Y) ∖ Z(X_s))`; the indices increase, and `Y` is
//! the canonical child of `X` through class `C` iff `min C` exceeds the last index of the
//! chain of `X`. So the search visits every flat exactly once, and the work is
//! `O(#flats · m · d)` arithmetic operations — output-sensitive, where enumerating
//! `(d−1)`-subsets of rows costs `O(m^(d−1))` determinants whatever the answer.
//!
//! Arithmetic: going from `X` to `Y = X ∩ {h = 0}` with pivot coordinate `p` (`h_p ≠ 0`),
//! a form `r` becomes `|h_p|·r_q − sgn(h_p)·r_p·h_q` (`q ≠ p`), a *positive* multiple of the
//! restriction, then is divided by its gcd. On a flat of codimension `t` the primitive
//! forms are the primitive directions of the vectors of `(t+1)`-minors of the rows, so
//! with every `k`-minor below `2^h_k` (Hadamard) every product stays below
//! `2^(2·h_(d−1)+1)`: the exact kernels pick the integer width from that bound.
//! The sign of a ray on a hyperplane is the orientation of its restricted form against
//! the class representative — no determinant is ever evaluated.
//!
//! Paper: Wilson et al. 1995, Section 6 (the arrangement on S⁵ of the point-plane
//! contact constraints; its vertices are the rays found here).

use super::signs::{BitSet, SignVector};
use crate::exact::Sign;
use crate::exact::num::{minor_bits, norms_sq};
use crate::exact::row_kernel::{RowNum, RowTask};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::collections::HashMap;

/// A flat of dimension `dim L + 1` and one of its two rays.
#[derive(Clone, Debug)]
pub(crate) struct RayFlat {
    /// The sign vector (over hyperplanes) of one of the two rays; the other is its negative.
    pub signs: SignVector,
    /// Where its canonical chain (hyperplanes whose intersection is the flat) starts in
    /// [`Lattice::chains`], and its length.
    pub chain: (usize, usize),
}

/// A flat with its upper covers, for the face enumeration.
#[derive(Clone, Debug)]
pub(crate) struct Flat {
    /// The hyperplanes containing the flat.
    pub zero: BitSet,
    /// Its dimension.
    pub dim: usize,
    /// Flats `W` covering this flat `V`, each with the sign vector `τ` (over hyperplanes,
    /// nonzero exactly on `Z(V) ∖ Z(W)`) of the points of `W` on one side of `V`.
    pub upper: Vec<(usize, SignVector)>,
}

/// The result of the search.
#[derive(Clone, Debug)]
pub(crate) struct Lattice {
    /// The number type the search ran on.
    pub number_type: &'static str,
    /// For each input row: its hyperplane and its orientation, `None` for a zero row.
    pub row_map: Vec<Option<(usize, Sign)>>,
    /// For each hyperplane: its representative input row (the first one).
    pub hyperplane_rep: Vec<usize>,
    /// Dimension of the lineality space `L` (the bottom flat).
    pub lineality: usize,
    /// The ray flats.
    pub rays: Vec<RayFlat>,
    /// The chains of the ray flats, one after the other.
    pub chains: Vec<usize>,
    /// Number of flats of each dimension `0..=d`.
    pub flat_counts: Vec<u64>,
    /// All flats with their upper covers (only when requested), the bottom one last.
    pub flats: Vec<Flat>,
    /// False when the search stopped at its bound on the number of rays, or (with the flats)
    /// on the number of faces (the other fields then describe a part of the lattice only).
    pub complete: bool,
    /// A lower bound on the number of faces, from the flats visited: a flat in which `c ≥ 1`
    /// distinct hyperplanes are left contains at least `2c` faces of its own dimension (the
    /// regions of a central arrangement of `c` hyperplanes), and distinct flats have distinct
    /// faces; the bottom flat is one more face.
    pub faces_lower_bound: u64,
}

/// The search as a [`RowTask`].
pub(crate) struct LatticeTask {
    /// The dimension `d`.
    pub dimension: usize,
    /// Whether to keep all flats and their covers (for the faces).
    pub want_flats: bool,
    /// Stop after this many ray flats (at least one is always found).
    pub max_rays: usize,
    /// With `want_flats`: stop as soon as the flats visited prove that the arrangement has
    /// more faces than this (see [`Lattice::complete`]).
    pub max_faces: usize,
}

impl RowTask for LatticeTask {
    type Output = Lattice;
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        if self.dimension < 2 {
            return 1;
        }
        2 * minor_bits(&norms_sq(rows), self.dimension - 1) + 1
    }
    fn run<N: RowNum>(self, rows: Vec<Vec<N>>, _scales: &[BigRational]) -> Lattice {
        lattice(
            rows,
            self.dimension,
            self.want_flats,
            self.max_rays,
            self.max_faces,
        )
    }
}

struct Search {
    m: usize,
    want_flats: bool,
    max_rays: usize,
    /// Stop when `faces` exceeds it (only when the flats are kept: face enumeration).
    max_faces: u64,
    /// The lower bound of [`Lattice::faces_lower_bound`] so far.
    faces: u64,
    aborted: bool,
    rays: Vec<RayFlat>,
    chains: Vec<usize>,
    counts: Vec<u64>,
    flats: Vec<Flat>,
    covers: Vec<(BitSet, usize, SignVector)>,
    bottom: Option<(BitSet, usize)>,
}

/// The restriction of the arrangement to a flat: the hyperplanes not containing it
/// (increasing) and their restricted forms, `dim` entries each, one after the other.
struct Node<N> {
    ids: Vec<usize>,
    data: Vec<N>,
    dim: usize,
}

impl<N> Node<N> {
    fn row(&self, k: usize) -> &[N] {
        &self.data[k * self.dim..(k + 1) * self.dim]
    }
}

/// Runs the search on rows of type `N` (any scaling; zero rows allowed), stopping after
/// `max_rays` ray flats, or (with the flats) as soon as the flats visited prove more than
/// `max_faces` faces ([`Lattice::complete`] is then false): the work is then
/// `O(max_faces · m · d)` whatever the arrangement.
pub(crate) fn lattice<N: RowNum>(
    mut rows: Vec<Vec<N>>,
    d: usize,
    want_flats: bool,
    max_rays: usize,
    max_faces: usize,
) -> Lattice {
    let mut nonzero = Vec::new();
    for (i, r) in rows.iter_mut().enumerate() {
        if N::normalize(r) {
            nonzero.push(i);
        }
    }
    let refs: Vec<&[N]> = nonzero.iter().map(|&i| rows[i].as_slice()).collect();
    let classes = N::group_parallel(&refs);
    let mut row_map = vec![None; rows.len()];
    for (k, &i) in nonzero.iter().enumerate() {
        row_map[i] = Some((classes.class[k], classes.orientation[k]));
    }
    let hyperplane_rep: Vec<usize> = classes.reps.iter().map(|&k| nonzero[k]).collect();
    let m = hyperplane_rep.len();
    let mut search = Search {
        m,
        want_flats,
        max_rays: max_rays.max(1),
        max_faces: if want_flats {
            max_faces as u64
        } else {
            u64::MAX
        },
        faces: 1,
        aborted: false,
        rays: Vec::new(),
        chains: Vec::new(),
        counts: vec![0; d + 1],
        flats: Vec::new(),
        covers: Vec::new(),
        bottom: None,
    };
    let mut root = Node {
        ids: (0..m).collect(),
        data: Vec::with_capacity(m * d),
        dim: d,
    };
    for &i in &hyperplane_rep {
        root.data.extend_from_slice(&rows[i]);
    }
    // zero sets are kept only with the flats (an empty set otherwise: no allocation)
    let zero = BitSet::new(if want_flats { m } else { 0 });
    search.visit(zero, None, &mut Vec::new(), root);
    let Some((bottom_zero, lineality)) = search.bottom.take() else {
        // stopped by a bound before the first ray flat: an incomplete lattice
        debug_assert!(search.aborted);
        return Lattice {
            number_type: N::NAME,
            row_map,
            hyperplane_rep,
            lineality: 0,
            rays: Vec::new(),
            chains: Vec::new(),
            flat_counts: search.counts,
            flats: Vec::new(),
            complete: false,
            faces_lower_bound: search.faces,
        };
    };
    let mut flats = std::mem::take(&mut search.flats);
    if want_flats {
        if lineality < d {
            flats.push(Flat {
                zero: bottom_zero,
                dim: lineality,
                upper: Vec::new(),
            });
        }
        let index: HashMap<BitSet, usize> = flats
            .iter()
            .enumerate()
            .map(|(k, f)| (f.zero.clone(), k))
            .collect();
        for (lower, upper, tau) in std::mem::take(&mut search.covers) {
            // in exact arithmetic every cover's lower flat is a visited flat; a naive run
            // may produce inconsistent restrictions, which are dropped here
            if let Some(&v) = index.get(&lower)
                && flats[v].dim + 1 == flats[upper].dim
            {
                flats[v].upper.push((upper, tau));
            }
        }
    }
    Lattice {
        number_type: N::NAME,
        row_map,
        hyperplane_rep,
        lineality,
        rays: search.rays,
        chains: search.chains,
        flat_counts: search.counts,
        flats,
        complete: !search.aborted,
        faces_lower_bound: search.faces,
    }
}

impl Search {
    /// Counts `k` more faces in the lower bound; stops the search beyond `max_faces`.
    fn count_faces(&mut self, k: u64) {
        self.faces = self.faces.saturating_add(k);
        if self.faces > self.max_faces {
            self.aborted = true;
        }
    }

    fn flat_id(&mut self, zero: &BitSet, dim: usize) -> Option<usize> {
        if !self.want_flats {
            return None;
        }
        self.flats.push(Flat {
            zero: zero.clone(),
            dim,
            upper: Vec::new(),
        });
        Some(self.flats.len() - 1)
    }

    /// A flat all of whose restricted forms are parallel: it covers the bottom flat.
    /// `zero` is its zero set when flats are kept (otherwise unused).
    fn ray_flat(&mut self, zero: &BitSet, chain: &[usize], signs: SignVector, dim: usize) {
        if self.rays.len() >= self.max_rays {
            self.aborted = true;
            return;
        }
        // the flat holds its two rays (the regions of the one hyperplane left in it)
        self.count_faces(2);
        self.counts[dim] += 1;
        if self.bottom.is_none() {
            self.counts[dim - 1] += 1;
        }
        if self.want_flats {
            let mut all = zero.clone();
            for j in 0..self.m {
                if !signs.get(j).is_zero() {
                    all.insert(j);
                }
            }
            let id = self.flat_id(zero, dim).expect("flats are kept");
            self.covers.push((all.clone(), id, signs.clone()));
            if self.bottom.is_none() {
                self.bottom = Some((all, dim - 1));
            }
        } else if self.bottom.is_none() {
            self.bottom = Some((BitSet::new(0), dim - 1));
        }
        let start = self.chains.len();
        self.chains.extend_from_slice(chain);
        self.rays.push(RayFlat {
            signs,
            chain: (start, chain.len()),
        });
    }

    /// Visits the flat with zero set `zero` (maintained only when flats are kept), reached by
    /// the canonical chain `chain` (last index `last`), with restriction `node`.
    fn visit<N: RowNum>(
        &mut self,
        zero: BitSet,
        last: Option<usize>,
        chain: &mut Vec<usize>,
        node: Node<N>,
    ) {
        if self.aborted {
            return;
        }
        let dim = node.dim;
        let n = node.ids.len();
        if n == 0 {
            // only the root without hyperplanes: R^d is the lineality space
            self.counts[dim] += 1;
            self.flat_id(&zero, dim);
            self.bottom = Some((zero, dim));
            return;
        }
        if dim == 1 {
            // restricted forms are scalars: one class, oriented by their signs
            let mut signs = SignVector::zero(self.m);
            for (k, &j) in node.ids.iter().enumerate() {
                signs.set(j, node.data[k].sign());
            }
            self.ray_flat(&zero, chain, signs, dim);
            return;
        }
        let refs: Vec<&[N]> = (0..n).map(|k| node.row(k)).collect();
        let classes = N::group_parallel(&refs);
        drop(refs);
        if classes.len() == 1 {
            let mut signs = SignVector::zero(self.m);
            for (k, &j) in node.ids.iter().enumerate() {
                signs.set(j, classes.orientation[k]);
            }
            self.ray_flat(&zero, chain, signs, dim);
            return;
        }
        // `nc ≥ 2` distinct hyperplanes of this flat cut it into at least `2·nc` regions
        self.count_faces(2 * classes.len() as u64);
        if self.aborted {
            return;
        }
        self.counts[dim] += 1;
        let id = self.flat_id(&zero, dim);
        // the rows of each class, contiguous
        let nc = classes.len();
        let mut start = vec![0usize; nc + 1];
        for &c in &classes.class {
            start[c + 1] += 1;
        }
        for c in 0..nc {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut by_class = vec![0usize; n];
        for (k, &c) in classes.class.iter().enumerate() {
            by_class[fill[c]] = k;
            fill[c] += 1;
        }
        for c in 0..nc {
            if self.aborted {
                return;
            }
            let members = &by_class[start[c]..start[c + 1]];
            let rep = classes.reps[c];
            let rep_j = node.ids[rep];
            let canonical = last.is_none_or(|l| rep_j > l);
            if !canonical && id.is_none() {
                continue;
            }
            let mut child_zero = if id.is_some() {
                zero.clone()
            } else {
                BitSet::new(0)
            };
            if let Some(id) = id {
                let mut tau = SignVector::zero(self.m);
                for &k in members {
                    child_zero.insert(node.ids[k]);
                    tau.set(node.ids[k], classes.orientation[k]);
                }
                self.covers.push((child_zero.clone(), id, tau));
            }
            if !canonical {
                continue;
            }
            let h = node.row(rep);
            let mut p = None;
            for (q, x) in h.iter().enumerate() {
                if !x.sign().is_zero() && p.is_none_or(|pp: usize| N::better_pivot(x, &h[pp])) {
                    p = Some(q);
                }
            }
            let p = p.expect("a normalised nonzero form has a nonzero entry");
            let a = h[p].abs();
            let negate = h[p].sign().is_negative();
            chain.push(rep_j);
            if dim == 2 {
                // the child is a line: its restricted forms are scalars, only their signs matter
                let q = 1 - p;
                let mut signs = SignVector::zero(self.m);
                for (k, &j) in node.ids.iter().enumerate() {
                    if classes.class[k] == c {
                        continue;
                    }
                    let r = node.row(k);
                    let b = if negate { r[p].neg() } else { r[p].clone() };
                    let s = a.mul(&r[q]).sub(&b.mul(&h[q])).sign();
                    if s.is_zero() {
                        // impossible in exact arithmetic
                        if id.is_some() {
                            child_zero.insert(j);
                        }
                    } else {
                        signs.set(j, s);
                    }
                }
                self.ray_flat(&child_zero, chain, signs, 1);
            } else {
                let cd = dim - 1;
                let mut child = Node {
                    ids: Vec::with_capacity(n - members.len()),
                    data: Vec::with_capacity((n - members.len()) * cd),
                    dim: cd,
                };
                for (k, &j) in node.ids.iter().enumerate() {
                    if classes.class[k] == c {
                        continue;
                    }
                    let r = node.row(k);
                    let b = if negate { r[p].neg() } else { r[p].clone() };
                    let at = child.data.len();
                    for q in (0..dim).filter(|&q| q != p) {
                        child.data.push(a.mul(&r[q]).sub(&b.mul(&h[q])));
                    }
                    if N::normalize(&mut child.data[at..]) {
                        child.ids.push(j);
                    } else {
                        // impossible in exact arithmetic (a form not parallel to h stays nonzero)
                        child.data.truncate(at);
                        if id.is_some() {
                            child_zero.insert(j);
                        }
                    }
                }
                self.visit(child_zero, Some(rep_j), chain, child);
            }
            chain.pop();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coordinate_planes() {
        let rows = vec![
            vec![1i64, 0, 0],
            vec![0, 1, 0],
            vec![0, 0, 2],
            vec![0, 0, -1],
        ];
        let l = lattice(rows, 3, true, usize::MAX, usize::MAX);
        assert_eq!(l.hyperplane_rep, vec![0, 1, 2]);
        assert_eq!(l.row_map[3], Some((2, Sign::Negative)));
        assert_eq!(l.lineality, 0);
        assert_eq!(l.rays.len(), 3);
        assert_eq!(l.flat_counts, vec![1, 3, 3, 1]);
        assert_eq!(l.flats.len(), 8);
        // the bottom (origin) is covered by the three lines
        assert_eq!(l.flats.last().unwrap().upper.len(), 3);
    }

    #[test]
    fn the_face_bound_stops_the_search_early() {
        // the coordinate hyperplanes of R^20: 2^20 flats, 3^20 faces
        let d = 20;
        let rows: Vec<Vec<i64>> = (0..d)
            .map(|i| (0..d).map(|j| i64::from(i == j)).collect())
            .collect();
        let l = lattice(rows.clone(), d, true, usize::MAX, 1000);
        assert!(!l.complete);
        assert!(l.flats.len() < 200, "{} flats visited", l.flats.len());
        // the bound is a lower bound: 3^4 = 81 faces in R^4, bound ≤ 81
        let r4: Vec<Vec<i64>> = (0..4)
            .map(|i| (0..4).map(|j| i64::from(i == j)).collect())
            .collect();
        let l = lattice(r4.clone(), 4, true, usize::MAX, 81);
        assert!(
            l.complete && l.faces_lower_bound <= 81,
            "{}",
            l.faces_lower_bound
        );
        // rays only: the face bound does not apply
        assert!(lattice(r4, 4, false, usize::MAX, 1).complete);
        // stopped before any ray: no panic, an incomplete lattice
        let r200: Vec<Vec<i64>> = (0..200)
            .map(|i| (0..200).map(|j| i64::from(i == j)).collect())
            .collect();
        let l = lattice(r200, 200, true, usize::MAX, 1000);
        assert!(!l.complete && l.rays.is_empty());
    }

    #[test]
    fn lineality_of_a_rank_deficient_set() {
        // three planes through the z-axis in R^3
        let rows = vec![vec![1i128, 0, 0], vec![0, 1, 0], vec![1, 1, 0]];
        let l = lattice(rows, 3, false, usize::MAX, usize::MAX);
        assert_eq!(l.lineality, 1);
        assert_eq!(l.rays.len(), 3);
        assert_eq!(l.flat_counts, vec![0, 1, 3, 1]);
        let empty: Vec<Vec<i64>> = vec![vec![0, 0]];
        let l = lattice(empty, 2, true, usize::MAX, usize::MAX);
        assert_eq!((l.lineality, l.rays.len(), l.flats.len()), (2, 0, 1));
    }
}
