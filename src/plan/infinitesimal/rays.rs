//! The NDBG of infinitesimal rigid motions on the arrangement of S⁵ (S² in the plane): one
//! blocking graph per ray of the central arrangement of all contact rows, and one for the
//! lineality space.
//!
//! Wilson et al. 1995, Section 6: the hyperplanes `{r · dX = 0}` of all point-plane rows cut
//! the sphere of twists into faces of dimensions 0 … 5, each with one blocking graph (an arc
//! `i → j` when the face's twists move `i` out of the allowed set of `i` relative to `j`; the
//! allowed set of `j` relative to `i` is its negative). Allowed sets are closed (unions of
//! closed cones, one per `any_of` alternative), so the blocking graph of a face contains the
//! graph of every face in its closure: a subassembly free on some face is free on a face of
//! minimal dimension in that face's closure, a *ray* (a face of dimension `dim L + 1`) or the
//! lineality space `L` itself (where every row vanishes and nothing blocks). So the rays and
//! `L` suffice, and the full face lattice (`apart arrangement --faces`) is the cross-check.
//!
//! **Subassemblies.** A subassembly's NDBG is built from the rows between its own parts, a
//! coarser arrangement. We visit the rays of the *full* arrangement, with the graphs
//! restricted to the subassembly: every face of the coarse arrangement is a union of faces of
//! the fine one, and a face `F ≠ L` of the fine arrangement has a fine ray in its closure
//! whose signs, on every row, are those of `F` or zero, so its restricted graph is contained
//! in `F`'s. Hence every subassembly free in the coarse arrangement is free at a fine ray or
//! at `L` (rays of the coarse arrangement need not be rays of the fine one — a coarse
//! arrangement may have a larger lineality space — but that is not needed).
//!
//! Distinct blocking graphs are kept once (most rays share their graph with others), with a
//! representative ray each; a visit also skips restricted graphs already visited.
//!
//! Complexity: the rays of the arrangement (`O(c⁵)` for `c` rows in general position, see
//! `proofs/hyperplane_arrangement_counts.md`) at about 1 µs each, plus `O(rows)` per ray for
//! its graph: the paper's `O(m·c⁵)`. Exact, and the method of the paper, but only practical
//! for moderate models; [`crate::plan::Infinitesimal`] is the fast path.

use super::{CutCone, Infinitesimal, InfinitesimalError};
use crate::arrangement::hyperplane::{Arrangement, ArrangementError, Options, SignVector};
use crate::blocking::{Dbg, Ndbg, PartSet};
use crate::contact::ContactRows;
use crate::contact::model::primitive_ints;
use crate::exact::lp::{Constraint, feasible};
use crate::exact::{RowKernel, Sign};
use num_bigint::BigInt;
use std::collections::{HashMap, HashSet};
use std::convert::Infallible;
use std::ops::ControlFlow;

/// Default bound on the lines (pairs of opposite rays) of [`InfinitesimalNdbg::new`].
pub const DEFAULT_MAX_LINES: usize = 1_000_000;

/// A cell of the ray NDBG: a distinct blocking graph (index), or the lineality space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RayCell {
    /// The `k`-th distinct blocking graph, shown at a ray.
    Ray(u32),
    /// The lineality space (no arc).
    Lineality,
}

/// The ray NDBG of a contact model on kernel `K`.
#[derive(Debug)]
pub struct InfinitesimalNdbg<K: RowKernel> {
    planner: Infinitesimal<K>,
    /// Number of rays of the arrangement.
    pub rays: usize,
    /// Dimension of the lineality space of all rows.
    pub lineality: usize,
    lineality_twist: Option<Vec<BigInt>>,
    /// Distinct blocking graphs: blocked ordered pairs `(i, j)` and a representative ray's
    /// sign vector.
    graphs: Vec<(Vec<(u32, u32)>, SignVector)>,
    /// Distinct hyperplanes of the arrangement.
    pub hyperplanes: usize,
}

fn allowed(c: &crate::contact::PairConstraint, signs: &SignVector, s: Sign) -> bool {
    c.alternatives
        .iter()
        .any(|alt| alt.iter().all(|&r| !(signs.get(r) * s).is_negative()))
}

impl<K: RowKernel> InfinitesimalNdbg<K> {
    /// Builds the arrangement of all rows and the blocking graph of every ray.
    ///
    /// Errors: the kernel cannot represent the rows. The enumeration of the rays cannot be
    /// bounded in advance (it is output-sensitive: about 1 µs per ray), so this is for models
    /// whose arrangement is known to be moderate.
    ///
    /// ```
    /// use apart::blocking::PartSet;
    /// use apart::io::contact::contact_model_from_json;
    /// use apart::exact::Exact;
    /// use apart::plan::{InfinitesimalNdbg, partition_all};
    /// let doc = serde_json::from_str(r#"{"dimension": 2, "parts": ["floor", "box"], "contacts": [
    ///   {"parts": ["box", "floor"], "polygon": [[0,0],[1,0]], "normal": [0,1]}]}"#).unwrap();
    /// let m = contact_model_from_json(&doc).unwrap();
    /// let ndbg = InfinitesimalNdbg::<Exact>::new(m.rows()).unwrap();
    /// // two planes of R^3 through the line of vx: four rays above that lineality space
    /// assert_eq!((ndbg.rays, ndbg.lineality), (4, 1));
    /// let Ok(all) = partition_all(&ndbg, &PartSet::full(2), 10);
    /// assert_eq!(all.splits.len(), 1);
    /// ```
    pub fn new(rows: ContactRows) -> Result<InfinitesimalNdbg<K>, RaysError> {
        Self::with_limit(rows, DEFAULT_MAX_LINES)
    }

    /// [`InfinitesimalNdbg::new`], refusing ([`RaysError::TooManyRays`]) arrangements with
    /// more than `max_lines` lines (each gives two rays; memory is about 1–2 kB per ray on
    /// 300-row models), so that an arrangement too large for this method fails early
    /// instead of exhausting memory: use the search method for those.
    pub fn with_limit(
        rows: ContactRows,
        max_lines: usize,
    ) -> Result<InfinitesimalNdbg<K>, RaysError> {
        let options = Options {
            max_faces: max_lines,
            ..Options::rays()
        };
        let arr = Arrangement::build::<K>(&rows.rows, &options).map_err(|e| match e {
            ArrangementError::Kernel(k) => RaysError::Planner(InfinitesimalError::Kernel(k)),
            ArrangementError::TooManyFaces { limit } => RaysError::TooManyRays { limit },
        })?;
        let mut index: HashMap<Vec<(u32, u32)>, usize> = HashMap::new();
        let mut graphs = Vec::new();
        for ray in arr.rays() {
            let mut arcs = Vec::new();
            for c in &rows.constraints {
                let [a, b] = c.parts;
                if !allowed(c, &ray.signs, Sign::Positive) {
                    arcs.push((a as u32, b as u32));
                }
                if !allowed(c, &ray.signs, Sign::Negative) {
                    arcs.push((b as u32, a as u32));
                }
            }
            arcs.sort_unstable();
            arcs.dedup();
            if !index.contains_key(&arcs) {
                index.insert(arcs.clone(), graphs.len());
                graphs.push((arcs, ray.signs.clone()));
            }
        }
        let lineality = arr.lineality_dimension();
        let lineality_twist = arr.lineality_basis().first().map(|v| primitive_ints(v));
        Ok(InfinitesimalNdbg {
            rays: arr.rays().len(),
            lineality,
            lineality_twist,
            hyperplanes: arr.hyperplanes().len(),
            graphs,
            planner: Infinitesimal::new(rows).map_err(RaysError::Planner)?,
        })
    }

    /// Number of distinct blocking graphs over the rays.
    pub fn distinct_graphs(&self) -> usize {
        self.graphs.len()
    }

    /// The planner on the same rows (for witnesses).
    pub fn planner(&self) -> &Infinitesimal<K> {
        &self.planner
    }
}

/// Why the ray NDBG could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RaysError {
    /// The planner could not be built (kernel).
    Planner(InfinitesimalError),
    /// The arrangement has more lines than the limit (its rays were not enumerated).
    TooManyRays {
        /// The limit.
        limit: usize,
    },
}

impl std::fmt::Display for RaysError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RaysError::Planner(e) => write!(f, "{e}"),
            RaysError::TooManyRays { limit } => write!(
                f,
                "the arrangement on the sphere of twists has more than {limit} lines (raise --max-rays, or use the search method)"
            ),
        }
    }
}

impl std::error::Error for RaysError {}

impl<K: RowKernel> Ndbg for InfinitesimalNdbg<K> {
    type Cell = RayCell;
    type FreeSet = CutCone;
    type Motion = Vec<BigInt>;
    /// The rays are enumerated when the NDBG is built: a visit cannot fail.
    type Error = Infallible;

    fn part_count(&self) -> usize {
        self.planner.contact_rows().part_count()
    }

    /// Rays, plus one for the lineality space when it is not `{0}`.
    fn cell_count(&self) -> usize {
        self.rays + usize::from(self.lineality > 0)
    }

    fn visit(
        &self,
        sub: &PartSet,
        visitor: &mut dyn FnMut(RayCell, &Dbg) -> ControlFlow<()>,
    ) -> Result<(), Infallible> {
        if sub.len() < 2 {
            return Ok(());
        }
        let parts = sub.to_vec();
        let mut local = vec![usize::MAX; self.part_count()];
        for (k, &p) in parts.iter().enumerate() {
            local[p] = k;
        }
        let mut seen: HashSet<Vec<(u32, u32)>> = HashSet::new();
        for (g, (arcs, _)) in self.graphs.iter().enumerate() {
            let restricted: Vec<(u32, u32)> = arcs
                .iter()
                .copied()
                .filter(|&(i, j)| sub.contains(i as usize) && sub.contains(j as usize))
                .collect();
            if !seen.insert(restricted.clone()) {
                continue;
            }
            let mut dbg = Dbg::new(parts.clone());
            for (i, j) in restricted {
                dbg.add_arc(local[i as usize], local[j as usize]);
            }
            if visitor(RayCell::Ray(g as u32), &dbg).is_break() {
                return Ok(());
            }
        }
        if self.lineality > 0 && seen.insert(Vec::new()) {
            let _ = visitor(RayCell::Lineality, &Dbg::new(parts));
        }
        Ok(())
    }

    fn free_set(&self, moving: &PartSet, rest: &PartSet) -> CutCone {
        self.planner.free_set(moving, rest)
    }

    fn free_set_is_empty(&self, free: &CutCone) -> bool {
        free.witness.is_none()
    }

    fn pick_motion(&self, free: &CutCone) -> Option<Vec<BigInt>> {
        free.witness.as_ref().map(|w| w.0.clone())
    }

    /// A twist of the cell: a point of the representative ray (an exact LP on its sign
    /// vector), or a lineality vector. The zero vector only if a float kernel's LP fails.
    fn cell_motion(&self, cell: RayCell, reversed: bool) -> Vec<BigInt> {
        let d = self.planner.contact_rows().twist_dimension();
        let t = match cell {
            RayCell::Lineality => self
                .lineality_twist
                .clone()
                .unwrap_or_else(|| vec![BigInt::from(0); d]),
            RayCell::Ray(g) => {
                let signs = &self.graphs[g as usize].1;
                let pattern: Vec<Constraint> = signs.iter().map(Constraint::of_sign).collect();
                match feasible::<K>(&self.planner.contact_rows().rows, &pattern) {
                    Ok(crate::exact::lp::LpAnswer::Feasible { point }) => primitive_ints(&point),
                    _ => vec![BigInt::from(0); d],
                }
            }
        };
        if reversed {
            t.iter().map(|x| -x).collect()
        } else {
            t
        }
    }
}
