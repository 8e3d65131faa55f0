//! The exact translational planner against brute force (proof: `proofs/np_hardness.md`,
//! "Motion planning").
//!
//! For axis-parallel rectangles with integer corners every C-obstacle has integer
//! corners, so the free space is a union of closed cells of the unit grid: it is
//! connected exactly as the graph on the points of the half-integer grid (vertices, edge
//! midpoints, square centres) in which a point is free iff it is not strictly inside an
//! obstacle and neighbours at distance 1/2 are joined. That graph, on a window with a free
//! margin, is the brute force; the planner must induce the same partition of its free
//! points, and every path it returns must pass the independent swept-region check.

use super::strategies::{arb_rect_scene, rect};
use apart::motion::{FreeSpace2, check_translation_path, translation_obstacles};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::ToPrimitive;
use proptest::prelude::*;
use std::collections::HashMap;

fn half(x2: i64, y2: i64) -> [BigRational; 2] {
    [
        BigRational::new(x2.into(), 2.into()),
        BigRational::new(y2.into(), 2.into()),
    ]
}

/// Components of the half-grid graph: `(x2, y2) -> component` for free points.
fn brute_force(obstacles: &[Vec<[BigInt; 2]>], lo: i64, hi: i64) -> HashMap<(i64, i64), usize> {
    let boxes: Vec<[i64; 4]> = obstacles
        .iter()
        .map(|o| {
            let xs: Vec<i64> = o.iter().map(|p| p[0].to_i64().unwrap()).collect();
            let ys: Vec<i64> = o.iter().map(|p| p[1].to_i64().unwrap()).collect();
            [
                2 * *xs.iter().min().unwrap(),
                2 * *ys.iter().min().unwrap(),
                2 * *xs.iter().max().unwrap(),
                2 * *ys.iter().max().unwrap(),
            ]
        })
        .collect();
    let free = |x: i64, y: i64| {
        !boxes
            .iter()
            .any(|b| b[0] < x && x < b[2] && b[1] < y && y < b[3])
    };
    let mut comp: HashMap<(i64, i64), usize> = HashMap::new();
    let mut next = 0;
    for x in 2 * lo..=2 * hi {
        for y in 2 * lo..=2 * hi {
            if !free(x, y) || comp.contains_key(&(x, y)) {
                continue;
            }
            let mut stack = vec![(x, y)];
            comp.insert((x, y), next);
            while let Some((a, b)) = stack.pop() {
                for (c, d) in [(a + 1, b), (a - 1, b), (a, b + 1), (a, b - 1)] {
                    if c < 2 * lo || c > 2 * hi || d < 2 * lo || d > 2 * hi {
                        continue;
                    }
                    if free(c, d) && !comp.contains_key(&(c, d)) {
                        comp.insert((c, d), next);
                        stack.push((c, d));
                    }
                }
            }
            next += 1;
        }
    }
    comp
}

fn check_scene(moving: &[[i64; 4]], fixed: &[[i64; 4]]) -> Result<(), TestCaseError> {
    let mv: Vec<Vec<[BigInt; 2]>> = moving
        .iter()
        .map(|r| rect(r[0], r[1], r[2], r[3]))
        .collect();
    let fx: Vec<Vec<[BigInt; 2]>> = fixed.iter().map(|r| rect(r[0], r[1], r[2], r[3])).collect();
    let obstacles = translation_obstacles(&mv, &fx);
    let fs = FreeSpace2::translating(&mv, &fx).unwrap();
    let (mut lo, mut hi) = (0i64, 0i64);
    for o in &obstacles {
        for p in o {
            for c in p {
                let c = c.to_i64().unwrap();
                lo = lo.min(c);
                hi = hi.max(c);
            }
        }
    }
    let (lo, hi) = (lo - 2, hi + 2);
    let bf = brute_force(&obstacles, lo, hi);
    // the partitions agree: a bijection between brute-force and planner components
    let mut map: HashMap<usize, usize> = HashMap::new();
    let mut back: HashMap<usize, usize> = HashMap::new();
    let mut reps: HashMap<usize, Vec<(i64, i64)>> = HashMap::new();
    for x in 2 * lo..=2 * hi {
        for y in 2 * lo..=2 * hi {
            let located = fs.locate(&half(x, y));
            match (bf.get(&(x, y)), located) {
                (None, Err(_)) => {}
                (Some(&b), Ok(cell)) => {
                    let c = fs.component(cell);
                    prop_assert_eq!(*map.entry(b).or_insert(c), c, "({}/2, {}/2)", x, y);
                    prop_assert_eq!(*back.entry(c).or_insert(b), b, "({}/2, {}/2)", x, y);
                    let r = reps.entry(c).or_default();
                    if r.len() < 3 {
                        r.push((x, y));
                    }
                }
                (b, l) => prop_assert!(
                    false,
                    "({}/2, {}/2): brute force {:?}, planner {:?}",
                    x,
                    y,
                    b,
                    l
                ),
            }
        }
    }
    prop_assert_eq!(map.len(), fs.component_count());
    // paths inside each component, certified independently
    for pts in reps.values() {
        for w in pts.windows(2) {
            let (a, b) = (half(w[0].0, w[0].1), half(w[1].0, w[1].1));
            let path = fs.path(&a, &b).unwrap().expect("same component");
            prop_assert_eq!(&path[0], &a);
            prop_assert_eq!(path.last().unwrap(), &b);
            let r = check_translation_path(&mv, &fx, &path);
            prop_assert!(r.is_ok(), "{:?}: {:?}", r, path);
        }
    }
    // no path between different components
    let cs: Vec<&Vec<(i64, i64)>> = reps.values().collect();
    if cs.len() >= 2 {
        let (a, b) = (half(cs[0][0].0, cs[0][0].1), half(cs[1][0].0, cs[1][0].1));
        prop_assert!(fs.path(&a, &b).unwrap().is_none());
    }
    Ok(())
}

#[test]
fn tight_corridor_and_isolated_point() {
    // a unit square between two walls one unit apart: a zero-width corridor in C-space
    check_scene(
        &[[0, 0, 1, 1]],
        &[[-3, 1, 4, 2], [-3, -1, 4, 0], [2, 0, 3, 1]],
    )
    .unwrap();
    // a unit square in a unit box: the free space at the origin is one isolated point
    let boxed = [[-1, -1, 2, 0], [-1, 1, 2, 2], [-1, 0, 0, 1], [1, 0, 2, 1]];
    check_scene(&[[0, 0, 1, 1]], &boxed).unwrap();
    let fs = FreeSpace2::translating(
        &[rect(0, 0, 1, 1)],
        &boxed
            .iter()
            .map(|r| rect(r[0], r[1], r[2], r[3]))
            .collect::<Vec<_>>(),
    )
    .unwrap();
    let origin = half(0, 0);
    let cell = fs.locate(&origin).unwrap();
    assert_eq!(
        fs.free_cells()
            .iter()
            .filter(|(_, c)| *c == fs.component(cell))
            .count(),
        1,
        "the origin is a component of its own"
    );
}

proptest! {
    #![proptest_config(crate::prop_config(96))]
    #[test]
    fn rectilinear_free_space_matches_brute_force((moving, fixed) in arb_rect_scene(7, 2, 6)) {
        check_scene(&moving, &fixed)?;
    }
}

/// The convex hull (counter-clockwise, strictly convex) of integer points.
fn hull(mut p: Vec<[i64; 2]>) -> Vec<[i64; 2]> {
    p.sort();
    p.dedup();
    let cross = |o: &[i64; 2], a: &[i64; 2], b: &[i64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut h: Vec<[i64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let it: Vec<[i64; 2]> = if pass == 0 {
            p.clone()
        } else {
            p.iter().rev().cloned().collect()
        };
        for q in it {
            while h.len() >= start + 2 && cross(&h[h.len() - 2], &h[h.len() - 1], &q) <= 0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

fn arb_convex(span: i64) -> impl Strategy<Value = Vec<[i64; 2]>> {
    prop::collection::vec((0..=span, 0..=span), 3..=5)
        .prop_map(|pts| hull(pts.into_iter().map(|(x, y)| [x, y]).collect()))
        .prop_filter("a polygon with area", |h| h.len() >= 3)
}

fn big(p: &[Vec<[i64; 2]>]) -> Vec<Vec<[BigInt; 2]>> {
    p.iter()
        .map(|r| r.iter().map(|v| [v[0].into(), v[1].into()]).collect())
        .collect()
}

fn rot(p: &[Vec<[i64; 2]>]) -> Vec<Vec<[i64; 2]>> {
    p.iter()
        .map(|r| r.iter().map(|v| [-v[1], v[0]]).collect())
        .collect()
}

/// Strictly inside a convex counter-clockwise polygon (exact, on rationals).
fn strictly_inside(p: &[BigRational; 2], poly: &[[BigInt; 2]]) -> bool {
    let n = poly.len();
    (0..n).all(|i| {
        let a = &poly[i];
        let b = &poly[(i + 1) % n];
        let ax = BigRational::from_integer(a[0].clone());
        let ay = BigRational::from_integer(a[1].clone());
        let ex = BigRational::from_integer(&b[0] - &a[0]);
        let ey = BigRational::from_integer(&b[1] - &a[1]);
        let c = &ex * (&p[1] - &ay) - &ey * (&p[0] - &ax);
        c > BigRational::from_integer(0.into())
    })
}

proptest! {
    #![proptest_config(crate::prop_config(64))]
    #[test]
    fn general_polygons_classified_exactly_and_invariant_under_rotation(
        moving in prop::collection::vec(arb_convex(4), 1..=2),
        fixed in prop::collection::vec(arb_convex(8), 0..=5),
    ) {
        let (mv, fx) = (big(&moving), big(&fixed));
        let obstacles = translation_obstacles(&mv, &fx);
        let fs = FreeSpace2::translating(&mv, &fx).unwrap();
        let (mr, fr) = (big(&rot(&moving)), big(&rot(&fixed)));
        let fs_rot = FreeSpace2::translating(&mr, &fr).unwrap();
        let third = |k: i64| BigRational::new(k.into(), 3.into());
        let mut map: HashMap<usize, usize> = HashMap::new();
        let mut back: HashMap<usize, usize> = HashMap::new();
        let mut reps: HashMap<usize, Vec<[BigRational; 2]>> = HashMap::new();
        for x in -39..=27i64 {
            for y in -39..=27i64 {
                let p = [third(x), third(y)];
                let inside = obstacles.iter().any(|o| strictly_inside(&p, o));
                let a = fs.locate(&p);
                prop_assert_eq!(a.is_err(), inside, "({}/3, {}/3)", x, y);
                let b = fs_rot.locate(&[-third(y), third(x)]);
                prop_assert_eq!(b.is_err(), inside);
                if let (Ok(a), Ok(b)) = (a, b) {
                    let (ca, cb) = (fs.component(a), fs_rot.component(b));
                    prop_assert_eq!(*map.entry(ca).or_insert(cb), cb, "({}/3, {}/3)", x, y);
                    prop_assert_eq!(*back.entry(cb).or_insert(ca), ca);
                    let r = reps.entry(ca).or_default();
                    if r.len() < 2 {
                        r.push(p);
                    }
                }
            }
        }
        for pts in reps.values() {
            if pts.len() == 2 {
                let path = fs.path(&pts[0], &pts[1]).unwrap().expect("same component");
                let r = check_translation_path(&mv, &fx, &path);
                prop_assert!(r.is_ok(), "{:?}: {:?}", r, path);
            }
        }
    }
}

#[test]
fn bad_polygons_are_errors() {
    use apart::motion::FreeSpaceError;
    let sq = rect(0, 0, 1, 1);
    let cw: Vec<[BigInt; 2]> = sq.iter().rev().cloned().collect();
    let dup = vec![sq[0].clone(), sq[0].clone(), sq[1].clone(), sq[2].clone()];
    let flat = vec![
        sq[0].clone(),
        sq[1].clone(),
        [BigInt::from(2), BigInt::from(0)],
    ];
    let notch = rect(0, 0, 4, 4)
        .into_iter()
        .chain([[BigInt::from(2), BigInt::from(1)]])
        .collect::<Vec<_>>();
    for (k, bad) in [cw, dup, flat, notch].into_iter().enumerate() {
        assert_eq!(
            FreeSpace2::new(vec![sq.clone(), bad.clone()]).err(),
            Some(FreeSpaceError::NotConvex {
                what: "obstacle",
                index: 1
            }),
            "case {k}"
        );
        assert_eq!(
            FreeSpace2::translating(std::slice::from_ref(&sq), &[sq.clone(), bad]).err(),
            Some(FreeSpaceError::NotConvex {
                what: "fixed piece",
                index: 1
            })
        );
    }
}
