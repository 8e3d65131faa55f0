//! Regression tests of the 3D planner and its S² arrangement: bugs found by the oracle of
//! the `props3d` property tests, each test naming the case it came from.

use apart::blocking::{Ndbg, PartSet};
use apart::exact::Exact;
use apart::geom3::{Assembly3, box_stack};
use apart::plan::{TranslationNdbg3, partition_all};
use num_traits::Zero;
use std::collections::BTreeSet;

fn ndbg(parts: Vec<apart::geom3::PartInput3>) -> TranslationNdbg3<Exact> {
    TranslationNdbg3::<Exact>::new(&Assembly3::new(None, parts).unwrap()).unwrap()
}

fn splits(ndbg: &TranslationNdbg3<Exact>) -> BTreeSet<Vec<usize>> {
    let n = ndbg.part_count();
    partition_all(ndbg, &PartSet::full(n), usize::MAX)
        .splits
        .iter()
        .map(|s| s.moving.to_vec())
        .collect()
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
    let all = partition_all(&ndbg, &PartSet::full(3), usize::MAX);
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
