//! Regression tests of the 3D planner and its S² arrangement: bugs found by the oracle of
//! the `props3d` property tests, each test naming the case it came from.

use apart::arrangement::{S2Arrangement, SphericalRegion};
use apart::blocking::{Ndbg, PartSet};
use apart::exact::{Exact, IntVec3, Kernel3};
use apart::families::{GridBox, box_stack, cube_slab, parts_from_boxes};
use apart::geom3::Assembly3;
use apart::plan::{FreeCell3, TranslationNdbg3, partition_all, partition_one};
use num_bigint::BigInt;
use num_traits::Zero;
use std::collections::BTreeSet;

fn ndbg(parts: Vec<apart::geom3::PartInput3>) -> TranslationNdbg3<Exact> {
    TranslationNdbg3::<Exact>::new(&Assembly3::new(None, parts).unwrap()).unwrap()
}

fn splits(ndbg: &TranslationNdbg3<Exact>) -> BTreeSet<Vec<usize>> {
    let n = ndbg.part_count();
    partition_all(ndbg, &PartSet::full(n), usize::MAX)
        .unwrap()
        .splits
        .iter()
        .map(|s| s.moving.to_vec())
        .collect()
}

fn free_cells(ndbg: &TranslationNdbg3<Exact>, moving: &[usize]) -> Vec<FreeCell3> {
    let n = ndbg.part_count();
    let m = PartSet::from_indices(n, moving.iter().copied());
    let rest = PartSet::full(n).difference(&m);
    ndbg.describe(&ndbg.free_set(&m, &rest))
}

fn ints(v: [i64; 3]) -> [BigInt; 3] {
    v.map(BigInt::from)
}

fn dir(v: [i64; 3]) -> IntVec3 {
    Exact::from_ints3(v)
}

/// Origin: `structured_families_match_the_oracle`, `box_stack(4)`: part `S1`, between `S0`
/// and `S2` of the same footprint, slides out along the whole equator — a circle of its
/// arcs without any vertex of the subassembly's arrangement — while the cones of the pairs
/// that do not touch (`S0`–`S2`) have vertices off the equator. The planner visited only
/// those vertices and missed the split `{S1} | {S0, S2}`.
#[test]
fn sandwiched_box_slides_out_along_its_equator() {
    let ndbg = ndbg(box_stack(3));
    let expected: BTreeSet<Vec<usize>> = [vec![1], vec![2], vec![1, 2]].into_iter().collect();
    assert_eq!(splits(&ndbg), expected);
    let all = partition_all(&ndbg, &PartSet::full(3), usize::MAX).unwrap();
    let s1 = all
        .splits
        .iter()
        .find(|s| s.moving.to_vec() == [1])
        .unwrap();
    let d = ndbg.cell_motion(s1.cell, s1.reversed);
    assert!(
        d[2].is_zero() && !(d[0].is_zero() && d[1].is_zero()),
        "{d:?}"
    );
}

/// Origin: `structured_families_match_the_oracle`, the enclosed cube: a cube inside a closed
/// shell of six boxes is blocked by six open hemispheres, whose union is the whole sphere and
/// has no boundary at all. Without arcs the planner visited the sphere with an empty DBG and
/// reported the interlocked assembly as partitionable.
#[test]
fn enclosed_cube_is_interlocked() {
    let b = GridBox::new;
    let layout = vec![
        vec![
            b([0, 0, 0], [3, 3, 1]),
            b([0, 0, 2], [3, 3, 3]),
            b([0, 0, 1], [1, 3, 2]),
            b([2, 0, 1], [3, 3, 2]),
            b([1, 0, 1], [2, 1, 2]),
            b([1, 2, 1], [2, 3, 2]),
        ],
        vec![b([1, 1, 1], [2, 2, 2])],
    ];
    let ndbg = ndbg(parts_from_boxes(&layout, "E"));
    assert!(splits(&ndbg).is_empty());
    assert!(partition_one(&ndbg, &PartSet::full(2)).unwrap().is_none());
    assert!(free_cells(&ndbg, &[1]).is_empty());
}

/// Origin: `structured_families_match_the_oracle`, `cube_slab(2)`, split
/// `{C0_1, C1_0} | {C0_0, C1_1}` (the two diagonals): the blocked set is the union of four open
/// hemispheres, free only at the poles. Its arrangement has no arc, two isolated vertices and
/// one face; the face's sets were evaluated at `+z`, which is one of the free poles, so the
/// face was reported free (and `+z` was its "interior").
#[test]
fn tight_poles_are_not_a_free_face() {
    let ndbg = ndbg(cube_slab(2));
    let cells: BTreeSet<String> = free_cells(&ndbg, &[1, 2])
        .iter()
        .map(|c| format!("{c:?}"))
        .collect();
    let expected: BTreeSet<String> = [
        FreeCell3::At(ints([0, 0, 1])),
        FreeCell3::At(ints([0, 0, -1])),
    ]
    .iter()
    .map(|c| format!("{c:?}"))
    .collect();
    assert_eq!(cells, expected);
    // the arrangement of that set on its own
    let cross = SphericalRegion {
        label: 0,
        regions: vec![
            vec![dir([1, 0, 0])],
            vec![dir([-1, 0, 0])],
            vec![dir([0, 1, 0])],
            vec![dir([0, -1, 0])],
        ],
    };
    let arr = S2Arrangement::<Exact>::new(vec![cross]);
    assert_eq!(arr.true_faces.len(), 1);
    assert_eq!(arr.true_faces[0].inside, vec![0]);
    let p = arr.face_interior(0);
    assert!(arr.vertices.iter().all(|v| v.dir != p), "{p:?} is a vertex");
}

/// Origin: `structured_families_match_the_oracle`, `box_stack(4)`: the free set of `S1` (the
/// whole equator) was reported as the arc "(1, 0, 0) → (1, 0, 0)": a whole circle whose only
/// vertex is virtual became a true edge from that virtual vertex to itself, against
/// [`apart::arrangement::TrueEdge`]'s contract (ends are true vertices, `None` for a circle
/// without any).
#[test]
fn whole_free_circle_is_a_circle() {
    let ndbg = ndbg(box_stack(3));
    let cells = free_cells(&ndbg, &[1]);
    assert_eq!(cells.len(), 1, "{cells:?}");
    match &cells[0] {
        FreeCell3::Circle { normal } => {
            assert!(normal[0].is_zero() && normal[1].is_zero() && !normal[2].is_zero())
        }
        c => panic!("expected the equator, got {c:?}"),
    }
    // two open hemispheres, one set: the equator is a crack without true vertices
    let slab = SphericalRegion {
        label: 0,
        regions: vec![vec![dir([0, 0, 1])], vec![dir([0, 0, -1])]],
    };
    let arr = S2Arrangement::<Exact>::new(vec![slab]);
    assert_eq!(arr.cell_counts(), (0, 1, 2));
    assert_eq!(arr.true_edges[0].ends, None);
}

/// Origin: `box_assemblies_match_the_oracle`, `BoxGridParams { k: 2, parts: 2, boxes: 5,
/// empty_percent: 0 }`, seed 766497870930975908 (the layout below): each part can leave only
/// along one direction, `+z` and `−z`, two isolated points. The arrangement joins every
/// component to the hub `+z` by a great-circle arc, and none exists from the antipode `−z`:
/// the exact arrangement flagged itself inconsistent.
#[test]
fn antipodal_tight_directions_are_consistent() {
    let b = GridBox::new;
    let layout = vec![
        vec![
            b([0, 0, 1], [1, 1, 2]),
            b([0, 1, 0], [1, 2, 2]),
            b([1, 0, 0], [2, 1, 2]),
        ],
        vec![b([0, 0, 0], [1, 1, 1]), b([1, 1, 0], [2, 2, 2])],
    ];
    let ndbg = ndbg(parts_from_boxes(&layout, "P"));
    assert!(ndbg.arrangement.consistent);
    assert_eq!(ndbg.arrangement.cell_counts(), (2, 0, 1));
    let expected: BTreeSet<Vec<usize>> = [vec![1]].into_iter().collect();
    assert_eq!(splits(&ndbg), expected);
    let cells = free_cells(&ndbg, &[1]);
    assert_eq!(cells, vec![FreeCell3::At(ints([0, 0, -1]))]);
}

/// Origin: `rotated_box_assemblies_match_the_oracle`, `BoxGridParams { k: 3, parts: 3,
/// boxes: 7, empty_percent: 0 }`, seed 10084341353808168228, rotated by the quaternion
/// (−2, 2, 0, −2): a pair of parts blocked on both sides of a great circle (two opposite open
/// hemispheres: the circle itself is a crack, free) whose circle runs through the midpoint of
/// an edge and through that edge's normal. `face_interior` walked from the midpoint along that
/// very circle and stopped on the crack arc, a point outside the face it was to describe.
#[test]
fn face_interior_does_not_stop_on_a_crack_it_walks_along() {
    use apart::exact::Exact;
    use apart::families::{BoxGridParams, random_box_assembly, transform_parts};
    use apart::geom3::Assembly3;
    use num_rational::BigRational;
    let p = BoxGridParams {
        k: 3,
        parts: 3,
        boxes: 7,
        empty_percent: 0,
    };
    let zero = BigRational::from_integer(0.into());
    let parts = transform_parts(
        &random_box_assembly(&p, 10084341353808168228),
        [-2, 2, 0, -2],
        &[zero.clone(), zero.clone(), zero],
    );
    let asm = Assembly3::new(None, parts).unwrap();
    let ndbg = apart::plan::TranslationNdbg3::<Exact>::new(&asm).unwrap();
    assert_eq!(ndbg.arrangement.sanity_check(), Ok(()));
}
