//! Partitioning with infinitesimal rigid motions (Wilson et al. 1995, Section 6).
//!
//! A twist `dX = (v, ω)` moves a subassembly `S` relative to the rest of the assembly; the
//! point-plane contact constraints between `S` and the rest ([`crate::contact`]) allow it or
//! not. `S` is *locally free* when some nonzero twist satisfies every constraint across the
//! cut: it can move a small distance (a necessary condition for removal along any path).
//! Each locally free split comes with an exact witness twist and a kind: *separating* when a
//! contact across breaks (a row of an alternative that holds is strictly positive; such a
//! witness is chosen whenever one exists), *sliding* when every contact across is kept.
//!
//! [`Infinitesimal`] is the planner: [`Infinitesimal::locally_free`] lists every locally free
//! split of a subassembly (up to a cap, then counts them) by the exact branch-and-prune search
//! over the parts described in `src/plan/infinitesimal/search.rs`, and
//! [`Infinitesimal::first_free`] stops at the first. It also implements
//! [`Ndbg`]: its cells are witness twists whose blocking graphs show every locally free
//! subassembly, so [`crate::plan::partition_one`], [`crate::plan::partition_all`],
//! [`crate::plan::disassemble`] and [`crate::plan::and_or_graph`] run on infinitesimal motions
//! unchanged. The arrangement method of the paper, one blocking graph per ray of the
//! arrangement on S⁵, is [`crate::plan::InfinitesimalNdbg`]; the two are cross-checked in the
//! tests.
//!
//! **Why the search has an entry point of its own.** `locally_free` and `first_free` are not a
//! second way of enumerating cells: the search walks the subassemblies themselves, part by
//! part, and answers questions a cell enumeration cannot answer as cheaply. It *counts* the
//! splits beyond the cap (a node all of whose completions are free counts `2^k` at once;
//! [`crate::plan::partition_all`] can only list), gives each split its own best witness
//! (separating whenever possible) from the leaf that found it, and in `first_free` mode stops
//! at the first free leaf, where the [`Ndbg`] interface must first collect a covering set of
//! twists for the whole subassembly. Both report failure as the [`Ndbg`] visit does: a node
//! budget that ran out before an answer is [`InfinitesimalError::Budget`], an arithmetic limit
//! is [`InfinitesimalError::Kernel`] or [`InfinitesimalError::Numerical`].
//!
//! Every computation runs on a [`RowKernel`]: the exact kernels are the oracle, the float
//! kernels see rounded rows ([`RowKernel::seen_rows`]), in twist coordinates fitted to the
//! model (`src/plan/infinitesimal/frame.rs`: about its centre, lengths in units of its size,
//! so that a model far from the origin, or very large or small, is not drowned in rounding
//! error); [`ContactRows::check_twist`] re-checks any answer exactly on the model's rows.

mod cone;
mod error;
mod frame;
mod ndbg;
mod rays;
mod search;

pub use cone::EngineStats;
pub use error::InfinitesimalError;
use error::engine_error;
pub use rays::{DEFAULT_MAX_LINES, InfinitesimalNdbg, RayCell, RaysError};

#[cfg(doc)]
use crate::blocking::Ndbg;
use crate::blocking::PartSet;
use crate::contact::model::primitive_ints;
use crate::contact::{ContactModel, ContactRows};
use crate::exact::row_kernel::{RowNum, RowTask};
use crate::exact::{RowKernel, RowSet, Sign};
use cone::{Engine, EngineError, Group};
use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;
use search::{Mode, RawOutput, SearchTask, Spec, engine_bits};
use std::cell::RefCell;
use std::fmt;
use std::marker::PhantomData;

use frame::Frame;

/// Whether a witness breaks a contact or keeps them all.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MotionKind {
    /// Some contact across the split breaks (a strictly positive row).
    Separating,
    /// Every row across the split stays zero (a peg sliding in its hole, a shaft spinning).
    Sliding,
}

impl MotionKind {
    /// `"separating"` or `"sliding"`.
    pub fn name(self) -> &'static str {
        match self {
            MotionKind::Separating => "separating",
            MotionKind::Sliding => "sliding",
        }
    }

    fn of(separating: bool) -> MotionKind {
        if separating {
            MotionKind::Separating
        } else {
            MotionKind::Sliding
        }
    }
}

/// A locally free split with its witness.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FreeSplit {
    /// The side that moves (never the subassembly's first part).
    pub moving: PartSet,
    /// The other side.
    pub rest: PartSet,
    /// The witness twist of `moving` relative to `rest`, a primitive integer vector (exact for
    /// the exact kernels; the exact value of the kernel's answer otherwise).
    pub twist: Vec<BigInt>,
    /// Separating (chosen when possible) or sliding, as the kernel found it.
    pub kind: MotionKind,
}

/// All locally free splits of a subassembly.
#[derive(Clone, Debug)]
pub struct LocallyFree {
    /// The splits listed (at most the cap), in the order found.
    pub splits: Vec<FreeSplit>,
    /// Whether the cap stopped the listing.
    pub truncated: bool,
    /// The exact number of locally free splits, when the search finished within its budget.
    pub count: Option<BigUint>,
    /// The number counted: the exact count, or a lower bound when the budget ran out.
    pub counted: BigUint,
    /// Search nodes visited.
    pub nodes: u64,
    /// LPs, eliminations, certificates and evaluations.
    pub stats: EngineStats,
    /// The number type the kernel ran on.
    pub number_type: &'static str,
}

/// The first locally free split of a subassembly ([`Infinitesimal::first_free`]).
#[derive(Clone, Debug)]
pub struct FirstFree {
    /// The split found, `None` when the subassembly has no locally free split.
    pub split: Option<FreeSplit>,
    /// Search nodes visited.
    pub nodes: u64,
}

/// Options of the search.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SearchOptions {
    /// List at most this many splits.
    pub cap: usize,
    /// Count the splits beyond the cap.
    pub count: bool,
    /// Stop after this many search nodes (the count is then a lower bound).
    pub node_budget: u64,
    /// Check every LP answer with the independent certificate checker.
    pub verify_certificates: bool,
}

impl Default for SearchOptions {
    fn default() -> SearchOptions {
        SearchOptions {
            cap: 10_000,
            count: true,
            node_budget: 5_000_000,
            verify_certificates: false,
        }
    }
}

/// A covering twist and the arcs `(i, j)` (`i` blocked by `j`) of its blocking graph.
pub type Cover = (Vec<BigInt>, Vec<(usize, usize)>);

/// A witness cell of the NDBG: the index of a twist collected by a visit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TwistCell(pub u32);

/// The cut of a split as a free set: the witness (if the cut is not `{0}`) and what it does.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CutCone {
    /// The best witness twist and its kind, `None` when only the zero twist is allowed.
    pub witness: Option<(Vec<BigInt>, MotionKind)>,
    /// Number of constraints across the split.
    pub across: usize,
    /// A float kernel's failure, if any (the witness is then `None`).
    pub error: Option<InfinitesimalError>,
}

/// The infinitesimal planner of a contact model on kernel `K`.
pub struct Infinitesimal<K: RowKernel> {
    rows: ContactRows,
    /// The twist frame the kernel computes in (the identity for the exact kernels).
    frame: Frame,
    /// The rows in that frame, then the candidate twists.
    task_rows: RowSet,
    /// Options of the searches run by the [`Ndbg`] interface.
    pub ndbg_options: SearchOptions,
    /// The twists of the [`TwistCell`]s handed out by the visits so far, indexed by the cell.
    ///
    /// A cell is a small `Copy` handle (as on every motion space), while the twist it names
    /// is found by the visit; [`Ndbg::cell_motion`] later turns the handle back into the
    /// twist. The list grows during a visit, which takes `&self` because the visitor holds
    /// the NDBG too (partitioning and sequencing ask it for part counts and motions while a
    /// visit runs), hence a `RefCell`: borrowed mutably only to push a twist, never across a
    /// call of the visitor. It makes the planner `!Sync`; nothing shares one across threads.
    covers: RefCell<Vec<Vec<BigInt>>>,
    _kernel: PhantomData<K>,
}

impl<K: RowKernel> fmt::Debug for Infinitesimal<K> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Infinitesimal")
            .field("kernel", &K::NAME)
            .field("parts", &self.rows.parts.len())
            .field("rows", &self.rows.rows.len())
            .finish()
    }
}

/// The candidate twists tried before any LP, in the coordinates of `frame`: translations
/// along the axes, the suggested motions, rotations about the axes through the frame's centre
/// (each in both senses).
fn candidates(rows: &ContactRows, frame: &Frame) -> Vec<Vec<BigRational>> {
    let d = rows.twist_dimension();
    let t = if d == 3 { 2 } else { 3 };
    let unit = |k: usize, s: i64| {
        let mut v = vec![BigRational::from_integer(0.into()); d];
        v[k] = BigRational::from_integer(s.into());
        v
    };
    let mut c = Vec::new();
    for k in 0..t {
        c.push(unit(k, 1));
        c.push(unit(k, -1));
    }
    for s in &rows.suggestions {
        let v: Vec<BigRational> = s
            .twist
            .iter()
            .map(|x| BigRational::from_integer(x.clone()))
            .collect();
        let v = frame.twist_in(&v);
        c.push(v.iter().map(|x| -x).collect());
        c.push(v);
    }
    for k in t..d {
        c.push(unit(k, 1));
        c.push(unit(k, -1));
    }
    c
}

impl<K: RowKernel> Infinitesimal<K> {
    /// The planner of compiled contact rows.
    ///
    /// The exact kernels compute on the rows as given; the float kernels in a frame fitted to
    /// the model (`src/plan/infinitesimal/frame.rs`: twists about a centre of the model,
    /// lengths in units of its size), so that where a model is placed and how large it is
    /// does not decide what rounding does to its rows. Witness twists are reported about the
    /// origin either way.
    ///
    /// Errors: the kernel cannot represent a row (float kernels, entries beyond `2^500`).
    pub fn new(rows: ContactRows) -> Result<Infinitesimal<K>, InfinitesimalError> {
        let frame = if K::EXACT {
            Frame::identity(rows.twist_dimension())
        } else {
            Frame::fit(&rows)
        };
        let mut all = frame.rows_of(&rows);
        all.extend(candidates(&rows, &frame));
        let task_rows = RowSet::new(rows.twist_dimension(), all).expect("twist rows");
        K::seen_rows(&task_rows)?;
        Ok(Infinitesimal {
            rows,
            frame,
            task_rows,
            ndbg_options: SearchOptions::default(),
            covers: RefCell::new(Vec::new()),
            _kernel: PhantomData,
        })
    }

    /// The planner of a contact model.
    ///
    /// ```
    /// use apart::blocking::PartSet;
    /// use apart::io::contact::contact_model_from_json;
    /// use apart::exact::Exact;
    /// use apart::plan::{Infinitesimal, MotionKind, SearchOptions};
    /// // a block on a table: it lifts off (separating) and slides (sliding)
    /// let doc = serde_json::from_str(r#"{"dimension": 3, "parts": ["table", "block"], "contacts": [
    ///   {"parts": ["block", "table"], "polygon": [[0,0,0],[1,0,0],[1,1,0],[0,1,0]], "normal": [0,0,1]}]}"#).unwrap();
    /// let p = Infinitesimal::<Exact>::from_model(&contact_model_from_json(&doc).unwrap()).unwrap();
    /// let all = p.locally_free(&PartSet::full(2), &SearchOptions::default(), &mut |_, _| {}).unwrap();
    /// assert_eq!(all.splits.len(), 1);
    /// assert_eq!(all.splits[0].kind, MotionKind::Separating);
    /// assert_eq!(all.splits[0].twist, vec![0.into(), 0.into(), 1.into(), 0.into(), 0.into(), 0.into()]);
    /// ```
    pub fn from_model(model: &ContactModel) -> Result<Infinitesimal<K>, InfinitesimalError> {
        Infinitesimal::new(model.rows())
    }

    /// The compiled contact rows.
    pub fn contact_rows(&self) -> &ContactRows {
        &self.rows
    }

    fn search(
        &self,
        sub: &PartSet,
        mode: Mode,
        opts: &SearchOptions,
        progress: &mut dyn FnMut(u64, usize),
    ) -> Result<RawOutput, InfinitesimalError> {
        let spec = Spec {
            sub: sub.to_vec(),
            parts: self.rows.part_count(),
            constraints: &self.rows.constraints,
            mode,
            cap: opts.cap,
            count: opts.count,
            node_budget: opts.node_budget,
            verify: opts.verify_certificates,
        };
        let task = SearchTask {
            spec,
            d: self.rows.twist_dimension(),
            model_rows: self.rows.rows.len(),
            progress,
        };
        K::run_rows(&self.task_rows, task)?.map_err(engine_error::<K>)
    }

    fn split_of(
        &self,
        sub: &PartSet,
        moving: &[usize],
        twist: &[BigRational],
        sep: bool,
    ) -> FreeSplit {
        let moving = PartSet::from_indices(self.rows.part_count(), moving.iter().copied());
        FreeSplit {
            rest: sub.difference(&moving),
            moving,
            twist: primitive_ints(&self.frame.twist_out(twist)),
            kind: MotionKind::of(sep),
        }
    }

    /// Every locally free split of `sub` (listed up to `opts.cap`, then counted up to the
    /// node budget), each with a witness twist, separating whenever possible.
    ///
    /// # Arguments
    ///
    /// * `sub`: the subassembly to split (the first part stays fixed: each split is listed
    ///   once, `moving` being the side without it).
    /// * `opts`: the cap on the listing, whether to count beyond it, the node budget, and
    ///   whether to check every LP certificate ([`SearchOptions`]).
    /// * `progress`: called now and then with (nodes visited, splits found).
    ///
    /// # Returns
    ///
    /// [`LocallyFree`]: the splits listed, in the order found (empty when `sub` has no locally
    /// free split), whether the cap stopped the listing, the exact count when the search
    /// finished within its budget ([`LocallyFree::count`]; otherwise [`LocallyFree::counted`]
    /// is a lower bound), and what the search cost.
    ///
    /// # Errors
    ///
    /// [`InfinitesimalError::Budget`] when the node budget ran out before any split was found
    /// (whether one exists is then unknown; a budget stop after a split was found is part of
    /// the answer: [`LocallyFree::count`] is `None`, the listing may be short of the cap);
    /// [`InfinitesimalError::Kernel`], [`InfinitesimalError::Numerical`] or
    /// [`InfinitesimalError::Certificate`] when the kernel's arithmetic failed.
    ///
    /// # Example
    ///
    /// ```
    /// use apart::blocking::PartSet;
    /// use apart::contact::planar_contacts;
    /// use apart::exact::Exact;
    /// use apart::io::read_assembly2;
    /// use apart::plan::{Infinitesimal, InfinitesimalError, MotionKind, SearchOptions};
    /// // a box on a base: it lifts off (separating)
    /// let asm = read_assembly2(r#"{"parts": [
    ///   {"name": "base", "polygon": [[0,0],[4,0],[4,1],[0,1]]},
    ///   {"name": "box", "polygon": [[1,1],[3,1],[3,2],[1,2]]}]}"#).unwrap();
    /// let planner = Infinitesimal::<Exact>::from_model(&planar_contacts(&asm)).unwrap();
    /// let all = planner
    ///     .locally_free(&PartSet::full(2), &SearchOptions::default(), &mut |_, _| {})
    ///     .unwrap();
    /// assert_eq!(all.splits.len(), 1);
    /// assert_eq!(all.splits[0].moving.to_vec(), vec![1]);
    /// assert_eq!(all.splits[0].kind, MotionKind::Separating);
    /// assert_eq!(all.count, Some(1u32.into()));
    /// // with a budget of one node the search cannot decide
    /// let tight = SearchOptions { node_budget: 1, ..SearchOptions::default() };
    /// let e = planner.locally_free(&PartSet::full(2), &tight, &mut |_, _| {}).unwrap_err();
    /// assert!(matches!(e, InfinitesimalError::Budget { budget: 1 }));
    /// ```
    ///
    /// Complexity: see the search's module documentation.
    pub fn locally_free(
        &self,
        sub: &PartSet,
        opts: &SearchOptions,
        progress: &mut dyn FnMut(u64, usize),
    ) -> Result<LocallyFree, InfinitesimalError> {
        let raw = self.search(sub, Mode::All, opts, progress)?;
        // unfinished with nothing listed (and not for a cap of 0): only the budget stops that
        if raw.splits.is_empty() && !raw.finished && !raw.truncated {
            return Err(InfinitesimalError::Budget {
                budget: opts.node_budget,
            });
        }
        let splits = raw
            .splits
            .iter()
            .map(|s| self.split_of(sub, &s.moving, &s.twist, s.separating))
            .collect();
        let count = (raw.finished && (opts.count || !raw.truncated)).then(|| raw.counted.clone());
        Ok(LocallyFree {
            splits,
            truncated: raw.truncated,
            count,
            counted: raw.counted,
            nodes: raw.nodes,
            stats: raw.stats,
            number_type: raw.number_type,
        })
    }

    /// The first locally free split of `sub` the search meets, if any.
    ///
    /// # Arguments
    ///
    /// * `sub`: the subassembly to split.
    /// * `opts`: the node budget and whether to check LP certificates ([`SearchOptions`]; the
    ///   cap and counting do not apply).
    /// * `progress`: called now and then with (nodes visited, splits found).
    ///
    /// # Returns
    ///
    /// [`FirstFree`]: the split (with its best witness, separating whenever possible; `None`
    /// when `sub` has no locally free split) and the nodes visited.
    ///
    /// # Errors
    ///
    /// [`InfinitesimalError::Budget`] when the node budget ran out before a split was found;
    /// [`InfinitesimalError::Kernel`], [`InfinitesimalError::Numerical`] or
    /// [`InfinitesimalError::Certificate`] when the kernel's arithmetic failed.
    ///
    /// # Example
    ///
    /// ```
    /// use apart::blocking::PartSet;
    /// use apart::contact::planar_contacts;
    /// use apart::exact::Exact;
    /// use apart::io::read_assembly2;
    /// use apart::plan::{Infinitesimal, SearchOptions};
    /// // two squares filling the window of a frame: neither moves, even a little
    /// let asm = read_assembly2(r#"{"parts": [
    ///   {"name": "frame", "polygons": [[[0,0],[6,0],[6,1],[0,1]], [[0,3],[6,3],[6,4],[0,4]],
    ///                                  [[0,1],[1,1],[1,3],[0,3]], [[5,1],[6,1],[6,3],[5,3]]]},
    ///   {"name": "left", "polygon": [[1,1],[3,1],[3,3],[1,3]]},
    ///   {"name": "right", "polygon": [[3,1],[5,1],[5,3],[3,3]]}]}"#).unwrap();
    /// let planner = Infinitesimal::<Exact>::from_model(&planar_contacts(&asm)).unwrap();
    /// let first = planner
    ///     .first_free(&PartSet::full(3), &SearchOptions::default(), &mut |_, _| {})
    ///     .unwrap();
    /// assert!(first.split.is_none());
    /// // without the right square, the left one slides out to the right
    /// let sub = PartSet::from_indices(3, [0, 1]);
    /// let first = planner.first_free(&sub, &SearchOptions::default(), &mut |_, _| {}).unwrap();
    /// assert_eq!(first.split.unwrap().moving.to_vec(), vec![1]);
    /// ```
    pub fn first_free(
        &self,
        sub: &PartSet,
        opts: &SearchOptions,
        progress: &mut dyn FnMut(u64, usize),
    ) -> Result<FirstFree, InfinitesimalError> {
        // a cap of 0 would stop the search at the first split without keeping it
        let opts = &SearchOptions {
            cap: opts.cap.max(1),
            ..opts.clone()
        };
        let raw = self.search(sub, Mode::First, opts, progress)?;
        if raw.splits.is_empty() && !raw.finished {
            return Err(InfinitesimalError::Budget {
                budget: opts.node_budget,
            });
        }
        let split = raw
            .splits
            .first()
            .map(|s| self.split_of(sub, &s.moving, &s.twist, s.separating));
        Ok(FirstFree {
            split,
            nodes: raw.nodes,
        })
    }

    /// The best witness of one split (separating when possible), `None` when only the zero
    /// twist moves `moving` relative to `rest` (contacts with other parts are ignored).
    pub fn witness(
        &self,
        moving: &PartSet,
        rest: &PartSet,
    ) -> Result<Option<(Vec<BigInt>, MotionKind)>, InfinitesimalError> {
        let groups = self.cut_groups(moving, rest);
        let task = WitnessTask {
            groups,
            constraints: &self.rows.constraints,
            d: self.rows.twist_dimension(),
            model_rows: self.rows.rows.len(),
        };
        let found = K::run_rows(&self.task_rows, task)?.map_err(engine_error::<K>)?;
        Ok(found.map(|(x, sep)| {
            (
                primitive_ints(&self.frame.twist_out(&x)),
                MotionKind::of(sep),
            )
        }))
    }

    /// The constraints across a split, oriented for `moving`.
    fn cut_groups(&self, moving: &PartSet, rest: &PartSet) -> Vec<Group> {
        self.rows
            .constraints
            .iter()
            .enumerate()
            .filter_map(|(k, c)| {
                let [a, b] = c.parts;
                if moving.contains(a) && rest.contains(b) {
                    Some((k as u32, Sign::Positive))
                } else if moving.contains(b) && rest.contains(a) {
                    Some((k as u32, Sign::Negative))
                } else {
                    None
                }
            })
            .collect()
    }
}

struct WitnessTask<'a> {
    groups: Vec<Group>,
    constraints: &'a [crate::contact::PairConstraint],
    d: usize,
    model_rows: usize,
}

impl RowTask for WitnessTask<'_> {
    type Output = Result<Option<(Vec<BigRational>, bool)>, EngineError>;
    fn required_bits(&self, rows: &[Vec<BigInt>]) -> u64 {
        engine_bits(rows, self.model_rows, self.d)
    }
    fn run<N: RowNum>(self, mut rows: Vec<Vec<N>>, _scales: &[BigRational]) -> Self::Output {
        let cands = rows.split_off(self.model_rows);
        let mut e = Engine::new(self.d, rows, cands, self.constraints, false);
        Ok(e.find(&self.groups, &[], true, true)?
            .map(|f| (f.x.iter().map(RowNum::to_rational).collect(), f.separating)))
    }
}
