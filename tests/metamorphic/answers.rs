//! The planners' answers in a canonical form, how a transform maps them, and their
//! comparison.
//!
//! A split is named by its *side*: the set of part names on the side without the *anchor*
//! part (a name chosen by the test and mapped by renamings), so a split is identified
//! whatever the order of the parts (the planners report the side without their first part).
//! When the planner's moving side holds the anchor, its motion is reversed (directions and
//! twists negated).

use super::transforms::{Sim2, Sim3};
use super::{Check, fail};
use apart::blocking::{Ndbg, PartSet};
use apart::contact::ContactRows;
use apart::exact::{Exact, IntVec3, Kernel, Kernel3, Sign};
use apart::geom2::Assembly2;
use apart::geom3::Assembly3;
use apart::plan::{
    AndOrLimits, FreeCell3, FreeDirections, Infinitesimal, MotionKind, SearchOptions,
    TranslationNdbg2, TranslationNdbg3, and_or_graph, disassemble, partition_all,
};
use num_bigint::{BigInt, BigUint};
use num_traits::Zero;
use std::collections::{BTreeMap, BTreeSet};

/// A split, by the names on its side without the anchor.
pub type Side = BTreeSet<String>;

/// A renaming of parts (identity for geometric transforms).
pub type Names<'a> = &'a dyn Fn(&str) -> String;

/// The names of a part set.
pub fn names_of(names: &[String], s: &PartSet) -> Side {
    s.iter().map(|i| names[i].clone()).collect()
}

fn side_and_flip(names: &[String], moving: &PartSet, rest: &PartSet, anchor: &str) -> (Side, bool) {
    let m = names_of(names, moving);
    if m.contains(anchor) {
        (names_of(names, rest), true)
    } else {
        (m, false)
    }
}

fn map_side(s: &Side, names: Names) -> Side {
    s.iter().map(|n| names(n)).collect()
}

fn neg<const N: usize>(v: &[BigInt; N]) -> [BigInt; N] {
    std::array::from_fn(|i| -&v[i])
}

// ---------------------------------------------------------------------------------------
// planar translation

/// A free direction set element of S¹: a direction, a closed arc counter-clockwise, the circle.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Dir2 {
    /// One direction.
    At([BigInt; 2]),
    /// A closed arc from → to, counter-clockwise.
    Arc([BigInt; 2], [BigInt; 2]),
    /// Every direction.
    Circle,
}

impl Dir2 {
    fn neg(&self) -> Dir2 {
        match self {
            Dir2::At(d) => Dir2::At(neg(d)),
            Dir2::Arc(a, b) => Dir2::Arc(neg(a), neg(b)),
            Dir2::Circle => Dir2::Circle,
        }
    }
}

/// Every split of a planar assembly with its exact free directions.
pub type Translation2 = BTreeMap<Side, BTreeSet<Dir2>>;

/// The single-translation answer of a planar assembly (exact kernel: machine integers when
/// the grid fits them, big integers otherwise), splits by side.
pub fn translation2(asm: &Assembly2, anchor: &str) -> Translation2 {
    apart::with_exact_kernel!(asm.fits_exact_i64(), translation2_k, asm, anchor)
}

fn translation2_k<K: Kernel>(asm: &Assembly2, anchor: &str) -> Translation2 {
    let ndbg = TranslationNdbg2::<K>::new(asm).expect("exact coordinates");
    let names = asm.names();
    let found = partition_all(&ndbg, &PartSet::full(names.len()), 100_000).unwrap();
    assert!(!found.truncated, "more than 100000 splits");
    let mut out = Translation2::new();
    for s in &found.splits {
        let free = ndbg.free_set(&s.moving, &s.rest);
        let (side, flip) = side_and_flip(&names, &s.moving, &s.rest, anchor);
        let dirs = ndbg
            .describe(&free)
            .iter()
            .map(|d| {
                let d = match d {
                    FreeDirections::At(v) => Dir2::At(v.clone()),
                    FreeDirections::Arc { from, to } => Dir2::Arc(from.clone(), to.clone()),
                    FreeDirections::Circle => Dir2::Circle,
                };
                if flip { d.neg() } else { d }
            })
            .collect();
        out.insert(side, dirs);
    }
    out
}

/// A planar translation answer mapped by a renaming and a similarity (a reflection
/// reverses the orientation of arcs).
pub fn map_translation2(a: &Translation2, names: Names, sim: &Sim2) -> Translation2 {
    a.iter()
        .map(|(side, dirs)| {
            let dirs = dirs
                .iter()
                .map(|d| match d {
                    Dir2::At(v) => Dir2::At(sim.direction(v)),
                    Dir2::Arc(f, t) if sim.reflects => {
                        Dir2::Arc(sim.direction(t), sim.direction(f))
                    }
                    Dir2::Arc(f, t) => Dir2::Arc(sim.direction(f), sim.direction(t)),
                    Dir2::Circle => Dir2::Circle,
                })
                .collect();
            (map_side(side, names), dirs)
        })
        .collect()
}

/// Equality of two answers, with the first difference in the message.
pub fn same<K: Ord + std::fmt::Debug, V: PartialEq + std::fmt::Debug>(
    what: &str,
    want: &BTreeMap<K, V>,
    got: &BTreeMap<K, V>,
) -> Check {
    if want == got {
        return Ok(());
    }
    for (k, v) in want {
        match got.get(k) {
            None => {
                return Err(fail(format!(
                    "{what}: split {k:?} is missing (expected {v:?})"
                )));
            }
            Some(g) if g != v => {
                return Err(fail(format!(
                    "{what}: split {k:?}: expected {v:?}, got {g:?}"
                )));
            }
            _ => {}
        }
    }
    let extra: Vec<&K> = got.keys().filter(|k| !want.contains_key(k)).collect();
    Err(fail(format!("{what}: unexpected splits {extra:?}")))
}

// ---------------------------------------------------------------------------------------
// spatial translation

type D3 = [BigInt; 3];

/// The free set of a split on S², canonical: isolated free directions, whole free circles
/// (normals with their first nonzero coordinate positive), free arcs not bounding a free
/// face (merged where they continue each other on one circle, counter-clockwise about the
/// canonical normal), the number of free faces with a direction inside each, and the
/// blocking regions (open convex cones `{d : h·d > 0}`, by their normals `h`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Free3 {
    /// Isolated free directions.
    pub points: BTreeSet<D3>,
    /// Whole free great circles.
    pub circles: BTreeSet<D3>,
    /// Free arcs `(normal, from, to)`.
    pub arcs: BTreeSet<(D3, D3, D3)>,
    /// A direction inside each free face.
    pub faces: Vec<D3>,
    /// The blocking regions.
    pub blocking: Vec<Vec<D3>>,
}

fn positive_first(v: &D3) -> bool {
    v.iter()
        .find(|x| !x.is_zero())
        .is_none_or(|x| x.sign() == num_bigint::Sign::Plus)
}

impl Free3 {
    /// From the planner's cells (any normals, arcs possibly cut into pieces).
    pub fn new(cells: Vec<FreeCell3>, blocking: Vec<Vec<D3>>) -> Free3 {
        let mut f = Free3 {
            points: BTreeSet::new(),
            circles: BTreeSet::new(),
            arcs: BTreeSet::new(),
            faces: Vec::new(),
            blocking,
        };
        let mut arcs: Vec<(D3, D3, D3)> = Vec::new();
        for c in cells {
            match c {
                FreeCell3::At(p) => {
                    f.points.insert(p);
                }
                FreeCell3::Circle { normal } => {
                    f.circles.insert(if positive_first(&normal) {
                        normal
                    } else {
                        neg(&normal)
                    });
                }
                FreeCell3::Arc { from, to, normal } => {
                    if positive_first(&normal) {
                        arcs.push((normal, from, to));
                    } else {
                        arcs.push((neg(&normal), to, from));
                    }
                }
                FreeCell3::Face { interior } => f.faces.push(interior),
            }
        }
        // merge arcs that continue each other on one circle
        loop {
            let mut merged = false;
            'outer: for i in 0..arcs.len() {
                for j in 0..arcs.len() {
                    if i != j && arcs[i].0 == arcs[j].0 && arcs[i].2 == arcs[j].1 {
                        let next = arcs.remove(j);
                        let i = if j < i { i - 1 } else { i };
                        arcs[i].2 = next.2;
                        merged = true;
                        break 'outer;
                    }
                }
            }
            if !merged {
                break;
            }
        }
        for (n, a, b) in arcs {
            if a == b {
                f.circles.insert(n);
            } else {
                f.arcs.insert((n, a, b));
            }
        }
        f
    }

    /// Whether `d` is free (in no blocking region).
    pub fn is_free(&self, d: &D3) -> bool {
        let d = IntVec3::from_big(d.clone());
        !self.blocking.iter().any(|r| {
            r.iter()
                .all(|h| IntVec3::from_big(h.clone()).dot_sign(&d) == Sign::Positive)
        })
    }

    /// The free set of the other side (every direction negated).
    fn antipodal(&self) -> Free3 {
        Free3 {
            points: self.points.iter().map(neg).collect(),
            circles: self.circles.clone(),
            arcs: self
                .arcs
                .iter()
                .map(|(n, a, b)| (n.clone(), neg(a), neg(b)))
                .collect(),
            faces: self.faces.iter().map(neg).collect(),
            blocking: self
                .blocking
                .iter()
                .map(|r| r.iter().map(neg).collect())
                .collect(),
        }
    }

    /// The free set mapped by a similarity: directions and region normals by the linear part
    /// (`M^{-T}` is a positive multiple of `M` for a similarity); an arc counter-clockwise
    /// about `n` maps to one counter-clockwise about `det R · M·n`.
    pub fn mapped(&self, sim: &Sim3) -> Free3 {
        let d = |v: &D3| sim.direction(v);
        let cells: Vec<FreeCell3> = self
            .points
            .iter()
            .map(|p| FreeCell3::At(d(p)))
            .chain(
                self.circles
                    .iter()
                    .map(|n| FreeCell3::Circle { normal: d(n) }),
            )
            .chain(self.arcs.iter().map(|(n, a, b)| {
                let n2 = d(n);
                FreeCell3::Arc {
                    from: d(a),
                    to: d(b),
                    normal: if sim.reflects { neg(&n2) } else { n2 },
                }
            }))
            .chain(
                self.faces
                    .iter()
                    .map(|f| FreeCell3::Face { interior: d(f) }),
            )
            .collect();
        let blocking = self
            .blocking
            .iter()
            .map(|r| r.iter().map(d).collect())
            .collect();
        Free3::new(cells, blocking)
    }

    /// Compares a mapped answer (`self`) with the computed one: equal points, circles and
    /// arcs, as many faces, and every face's inside direction free in the other.
    pub fn compare(&self, got: &Free3) -> Result<(), String> {
        if self.points != got.points {
            return Err(format!(
                "isolated directions: expected {:?}, got {:?}",
                self.points, got.points
            ));
        }
        if self.circles != got.circles {
            return Err(format!(
                "free circles: expected {:?}, got {:?}",
                self.circles, got.circles
            ));
        }
        if self.arcs != got.arcs {
            return Err(format!(
                "free arcs: expected {:?}, got {:?}",
                self.arcs, got.arcs
            ));
        }
        if self.faces.len() != got.faces.len() {
            return Err(format!(
                "free faces: expected {} ({:?}), got {} ({:?})",
                self.faces.len(),
                self.faces,
                got.faces.len(),
                got.faces
            ));
        }
        for f in &self.faces {
            if !got.is_free(f) {
                return Err(format!("the mapped face direction {f:?} is blocked"));
            }
        }
        for f in &got.faces {
            if !self.is_free(f) {
                return Err(format!(
                    "the face direction {f:?} is blocked in the mapped answer"
                ));
            }
        }
        Ok(())
    }
}

/// Every split of a polyhedral assembly with its free set.
pub type Translation3 = BTreeMap<Side, Free3>;

/// The single-translation answer of a polyhedral assembly.
pub fn translation3(asm: &Assembly3, anchor: &str) -> Translation3 {
    apart::with_exact_kernel!(asm.fits_exact_i64(), translation3_k, asm, anchor)
}

fn translation3_k<K: Kernel3<Dir = IntVec3>>(asm: &Assembly3, anchor: &str) -> Translation3 {
    let ndbg = TranslationNdbg3::<K>::new(asm).expect("exact coordinates");
    let names = asm.names();
    let found = partition_all(&ndbg, &PartSet::full(names.len()), 100_000).unwrap();
    assert!(!found.truncated, "more than 100000 splits");
    let mut out = Translation3::new();
    for s in &found.splits {
        let free = ndbg.free_set(&s.moving, &s.rest);
        let blocking = free
            .blocking
            .iter()
            .map(|r| r.iter().map(|h| h.to_big()).collect())
            .collect();
        let f = Free3::new(ndbg.describe(&free), blocking);
        let (side, flip) = side_and_flip(&names, &s.moving, &s.rest, anchor);
        out.insert(side, if flip { f.antipodal() } else { f });
    }
    out
}

/// Compares a spatial answer mapped by a renaming and a similarity with the computed one.
pub fn check_translation3(
    want: &Translation3,
    got: &Translation3,
    names: Names,
    sim: &Sim3,
) -> Check {
    let mapped: BTreeMap<Side, Free3> = want
        .iter()
        .map(|(s, f)| (map_side(s, names), f.mapped(sim)))
        .collect();
    let (a, b): (BTreeSet<&Side>, BTreeSet<&Side>) =
        (mapped.keys().collect(), got.keys().collect());
    if a != b {
        return Err(fail(format!("splits: expected {a:?}, got {b:?}")));
    }
    for (s, f) in &mapped {
        f.compare(&got[s])
            .map_err(|e| fail(format!("split {s:?}: {e}")))?;
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// infinitesimal motions

/// The locally free splits with their kinds and witness twists (of the side relative to the
/// rest), and the exact count. Models of more than [`MANY_PARTS`] parts are listed up to
/// [`FEW_SPLITS`] splits and not counted (`complete` is then false).
#[derive(Clone, Debug)]
pub struct Local {
    /// Kind and witness per split.
    pub splits: BTreeMap<Side, (MotionKind, Vec<BigInt>)>,
    /// The exact number of locally free splits.
    pub count: Option<BigUint>,
    /// Every split is listed and counted.
    pub complete: bool,
}

/// Beyond this many parts only the first [`FEW_SPLITS`] splits are listed (a grid of 40
/// cubes has too many locally free splits to list them all in a test).
pub const MANY_PARTS: usize = 12;

/// How many splits are listed for models of many parts.
pub const FEW_SPLITS: usize = 40;

impl Local {
    /// Kinds per split.
    pub fn kinds(&self) -> BTreeMap<Side, MotionKind> {
        self.splits
            .iter()
            .map(|(s, (k, _))| (s.clone(), *k))
            .collect()
    }
}

/// Every locally free split of a contact model's rows (exact search).
pub fn local(rows: &ContactRows, anchor: &str) -> Local {
    let planner = Infinitesimal::<Exact>::new(rows.clone()).expect("exact rows");
    let n = rows.part_count();
    let opts = if n > MANY_PARTS {
        SearchOptions {
            cap: FEW_SPLITS,
            count: false,
            ..SearchOptions::default()
        }
    } else {
        SearchOptions::default()
    };
    let r = planner
        .locally_free(&PartSet::full(n), &opts, &mut |_, _| {})
        .expect("the exact search answers");
    let mut splits = BTreeMap::new();
    for s in &r.splits {
        let (side, flip) = side_and_flip(&rows.parts, &s.moving, &s.rest, anchor);
        let twist = if flip {
            s.twist.iter().map(|x| -x).collect()
        } else {
            s.twist.clone()
        };
        splits.insert(side, (s.kind, twist));
    }
    Local {
        splits,
        complete: !r.truncated && r.count.is_some(),
        count: r.count,
    }
}

/// The kind of one split of a model (its best witness: separating when possible), `None`
/// when it is not locally free.
pub fn kind_of(planner: &Infinitesimal<Exact>, side: &Side) -> Option<MotionKind> {
    let rows = planner.contact_rows();
    let n = rows.part_count();
    let moving = PartSet::from_indices(n, (0..n).filter(|&i| side.contains(&rows.parts[i])));
    let rest = PartSet::full(n).difference(&moving);
    planner
        .witness(&moving, &rest)
        .expect("the exact witness search answers")
        .map(|(_, k)| k)
}

/// The kinds relation: the same locally free splits with the same kinds and count; for
/// answers that list only some splits, every split listed by one is locally free in the
/// other with the same kind.
pub fn check_kinds(
    want: (&Local, &ContactRows),
    got: (&Local, &ContactRows),
    names: Names,
    back: Names,
) -> Check {
    if !(want.0.complete && got.0.complete) {
        for (a, b, map) in [(want, got, names), (got, want, back)] {
            let planner = Infinitesimal::<Exact>::new(b.1.clone()).expect("exact rows");
            for (side, (kind, _)) in &a.0.splits {
                let s2 = map_side(side, map);
                let k2 = kind_of(&planner, &s2);
                ensure!(
                    k2 == Some(*kind),
                    "split {side:?} ({kind:?}) is {k2:?} as {s2:?} on the other side of the transform"
                );
            }
        }
        return Ok(());
    }
    let (want, got) = (want.0, got.0);
    let mapped: BTreeMap<Side, MotionKind> = want
        .kinds()
        .into_iter()
        .map(|(s, k)| (map_side(&s, names), k))
        .collect();
    same("locally free splits and kinds", &mapped, &got.kinds())?;
    ensure!(
        want.count == got.count,
        "split counts: expected {:?}, got {:?}",
        want.count,
        got.count
    );
    Ok(())
}

/// The witness relation: every witness twist of `want`, mapped, is allowed exactly on the
/// transformed model's rows for the mapped split, and separating iff its kind is.
pub fn check_witnesses(
    want: &Local,
    got_rows: &ContactRows,
    names: Names,
    twist: &dyn Fn(&[BigInt]) -> Vec<BigInt>,
) -> Check {
    for (side, (kind, tw)) in &want.splits {
        let side2 = map_side(side, names);
        let moving: Vec<bool> = got_rows.parts.iter().map(|p| side2.contains(p)).collect();
        let t2 = twist(tw);
        let c = got_rows.check_twist(&moving, &t2);
        ensure!(
            c.allowed,
            "split {side:?}: the witness {tw:?} ({kind:?}) maps to {t2:?}, which the transformed contacts forbid"
        );
        ensure!(
            c.separating == (*kind == MotionKind::Separating),
            "split {side:?}: the witness {tw:?} ({kind:?}) maps to {t2:?}, which is {} on the transformed contacts",
            if c.separating {
                "separating"
            } else {
                "sliding"
            }
        );
    }
    Ok(())
}

// ---------------------------------------------------------------------------------------
// sequencing

/// The AND/OR graph of all disassemblies, by names: its nodes, its hyperarcs (parent and
/// the unordered pair of children), the number of assembly trees, and whether the greedy
/// disassembly succeeds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Trees {
    /// The number of assembly trees.
    pub count: BigUint,
    /// The subassemblies.
    pub nodes: BTreeSet<Side>,
    /// The splits.
    pub hyperarcs: BTreeSet<(Side, BTreeSet<Side>)>,
    /// A full disassembly exists.
    pub sequence: bool,
}

/// The AND/OR graph of an NDBG.
pub fn trees<N: Ndbg>(ndbg: &N, names: &[String]) -> Trees {
    let all = PartSet::full(names.len());
    let g = and_or_graph(ndbg, &all, AndOrLimits::default(), &mut |_, _| {})
        .expect("a small AND/OR graph");
    Trees {
        count: g.count_trees(),
        nodes: g.nodes.iter().map(|s| names_of(names, s)).collect(),
        hyperarcs: g
            .hyperarcs
            .iter()
            .map(|h| {
                (
                    names_of(names, &g.nodes[h.parent]),
                    h.children
                        .iter()
                        .map(|&c| names_of(names, &g.nodes[c]))
                        .collect(),
                )
            })
            .collect(),
        sequence: disassemble(ndbg, &all).unwrap().is_ok(),
    }
}

/// The trees of a planar assembly under single translations.
pub fn trees2(asm: &Assembly2) -> Trees {
    fn on<K: Kernel>(asm: &Assembly2) -> Trees {
        trees(&TranslationNdbg2::<K>::new(asm).unwrap(), &asm.names())
    }
    apart::with_exact_kernel!(asm.fits_exact_i64(), on, asm)
}

/// The trees of a polyhedral assembly under single translations.
pub fn trees3(asm: &Assembly3) -> Trees {
    fn on<K: Kernel3<Dir = IntVec3>>(asm: &Assembly3) -> Trees {
        trees(&TranslationNdbg3::<K>::new(asm).unwrap(), &asm.names())
    }
    apart::with_exact_kernel!(asm.fits_exact_i64(), on, asm)
}

/// The trees relation: the same graph by names, the same count.
pub fn check_trees(want: &Trees, got: &Trees, names: Names) -> Check {
    let mapped = Trees {
        count: want.count.clone(),
        nodes: want.nodes.iter().map(|s| map_side(s, names)).collect(),
        hyperarcs: want
            .hyperarcs
            .iter()
            .map(|(p, c)| {
                (
                    map_side(p, names),
                    c.iter().map(|s| map_side(s, names)).collect(),
                )
            })
            .collect(),
        sequence: want.sequence,
    };
    ensure!(
        mapped.count == got.count,
        "assembly trees: expected {}, got {}",
        mapped.count,
        got.count
    );
    ensure!(
        mapped.sequence == got.sequence,
        "disassembly: expected {}, got {}",
        mapped.sequence,
        got.sequence
    );
    ensure!(
        mapped.nodes == got.nodes,
        "AND/OR nodes differ: expected {:?}, got {:?}",
        mapped.nodes,
        got.nodes
    );
    ensure!(mapped.hyperarcs == got.hyperarcs, "AND/OR hyperarcs differ");
    Ok(())
}
