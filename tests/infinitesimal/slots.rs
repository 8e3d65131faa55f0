//! Regression family (issue 10): notched pegs in slots, written in every way.
//!
//! A peg stands in a slot between two walls of one frame part (the walls two polygons of that
//! part, sometimes a floor as a third); its top is a random zig-zag, so the peg is not convex
//! and is cut into convex pieces whose vertices meet the frame's corners. The same assembly is
//! then rewritten — every start vertex of every polygon, reversed orientation, collinear
//! vertices inserted, the peg and the walls split into touching polygons of the same part —
//! and the locally free splits, their kinds (`separating`/`sliding`) and their sliding
//! dimensions must not change. Before the fix, 7 of 60 such assemblies gave a different kind
//! for some rewriting: a piece pair touching at a corner of the cut contributed a pointed
//! blocked cone whose `any_of` called a sliding motion separating
//! (`apart::contact::local` merges every piece pair at the point into the parts' contact).
//!
//! The expected answer is also derived from first principles for the symmetric case (both
//! walls touching, no floor): the peg slides along y both ways and nothing else.

use super::common::{search, splits_of};
use apart::contact::{planar_contacts, simplify};
use apart::exact::Exact;
use apart::families::SplitMix64;
use apart::io::read_assembly2;
use apart::plan::MotionKind;
use proptest::prelude::*;
use std::collections::BTreeMap;

type Poly = Vec<[i64; 2]>;

/// A slot assembly: frame polygons and peg polygons (each part may have several).
#[derive(Clone, Debug)]
struct Slot {
    frame: Vec<Poly>,
    peg: Vec<Poly>,
    both_walls: bool,
    floor: bool,
}

fn slot(seed: u64) -> Slot {
    let mut rng = SplitMix64::new(seed);
    let w = 2 + rng.below(4) as i64; // peg width
    let h = 3 + rng.below(3) as i64; // wall height above the peg's lowest top point
    let (x0, x1) = (2, 2 + w);
    // the peg: bottom, right side, a zig-zag top from right to left, left side
    let mut peg: Poly = vec![[x0, 0], [x1, 0]];
    let mut x = x1;
    let mut top: Poly = vec![[x1, 1 + rng.below(3) as i64]];
    while x > x0 + 1 {
        x -= 1 + rng.below(2) as i64;
        if x <= x0 {
            break;
        }
        top.push([x, 1 + rng.below(3) as i64]);
    }
    top.push([x0, 1 + rng.below(3) as i64]);
    peg.extend(top);
    let both_walls = rng.below(3) != 0;
    let floor = rng.below(3) == 0;
    let wall_top = h + 3;
    // the left wall has a notch on its outer side (so it is not convex either)
    let left = vec![
        [0, 0],
        [x0, 0],
        [x0, wall_top],
        [0, wall_top],
        [1, wall_top - 1],
        [0, wall_top - 1],
    ];
    let gap = if both_walls { 0 } else { 1 };
    let right = vec![
        [x1 + gap, 0],
        [x1 + gap + 2, 0],
        [x1 + gap + 2, wall_top],
        [x1 + gap, wall_top],
    ];
    let mut frame = vec![left, right];
    if floor {
        frame.push(vec![[0, -1], [x1 + gap + 2, -1], [x1 + gap + 2, 0], [0, 0]]);
    }
    Slot {
        frame,
        peg: vec![peg],
        both_walls,
        floor,
    }
}

fn poly_json(p: &Poly) -> String {
    let v: Vec<String> = p.iter().map(|[x, y]| format!("[{x},{y}]")).collect();
    format!("[{}]", v.join(","))
}

fn to_json(s: &Slot) -> String {
    let part = |name: &str, ps: &[Poly]| {
        let v: Vec<String> = ps.iter().map(poly_json).collect();
        format!("{{\"name\": \"{name}\", \"polygons\": [{}]}}", v.join(","))
    };
    format!(
        "{{\"parts\": [{}, {}]}}",
        part("frame", &s.frame),
        part("peg", &s.peg)
    )
}

/// The locally free splits and kinds (and sliding dimensions) of the simplified contacts, as
/// the command line computes them.
fn answer(s: &Slot) -> BTreeMap<Vec<usize>, (MotionKind, usize)> {
    let asm = read_assembly2(&to_json(s)).unwrap_or_else(|e| panic!("{e}: {}", to_json(s)));
    let rows = simplify(&planar_contacts(&asm)).rows();
    let found = search::<Exact>(&rows).unwrap();
    splits_of(&found)
        .into_iter()
        .map(|(k, kind)| {
            let moving: Vec<bool> = (0..rows.part_count()).map(|i| k.contains(&i)).collect();
            let dim = rows.sliding_dimension(&moving);
            (k, (kind, dim))
        })
        .collect()
}

fn rotated(p: &Poly, k: usize) -> Poly {
    let n = p.len();
    (0..n).map(|i| p[(i + k) % n]).collect()
}

fn reversed(p: &Poly) -> Poly {
    p.iter().rev().copied().collect()
}

/// Doubles every coordinate and inserts the midpoint of every edge (exactly collinear).
fn with_midpoints(p: &Poly) -> Poly {
    let n = p.len();
    let mut out = Vec::with_capacity(2 * n);
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        out.push([2 * a[0], 2 * a[1]]);
        out.push([a[0] + b[0], a[1] + b[1]]);
    }
    out
}

fn doubled(p: &Poly) -> Poly {
    p.iter().map(|[x, y]| [2 * x, 2 * y]).collect()
}

/// Splits a polygon by the vertical line `x = c` (strictly inside its x-range) into its left
/// and right parts, exactly (coordinates doubled so that the cut points are integers);
/// `None` when the line meets the boundary other than in exactly two points (the cut would not
/// give two simple polygons) or a cut point is not on the doubled grid.
fn split_vertical(p: &Poly, c: i64) -> Option<(Poly, Poly)> {
    let (lo, hi) = (p.iter().map(|v| v[0]).min()?, p.iter().map(|v| v[0]).max()?);
    if c <= lo || c >= hi {
        return None;
    }
    let q = doubled(p);
    let c = 2 * c;
    let n = q.len();
    let mut left = Vec::new();
    let mut right = Vec::new();
    let mut meets = 0;
    for i in 0..n {
        let (a, b) = (q[i], q[(i + 1) % n]);
        if a[0] == c {
            meets += 1;
        }
        if a[0] <= c {
            left.push(a);
        }
        if a[0] >= c {
            right.push(a);
        }
        if (a[0] < c && b[0] > c) || (a[0] > c && b[0] < c) {
            meets += 1;
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let num = dy * (c - a[0]);
            if num % dx != 0 {
                return None;
            }
            let y = a[1] + num / dx;
            left.push([c, y]);
            right.push([c, y]);
        }
    }
    if meets != 2 || left.len() < 3 || right.len() < 3 {
        return None;
    }
    Some((left, right))
}

/// Every rewriting of `s` that keeps the assembly the same point set.
fn rewritings(s: &Slot) -> Vec<(String, Slot)> {
    let mut out = Vec::new();
    for (side, polys) in [("frame", &s.frame), ("peg", &s.peg)] {
        for (k, p) in polys.iter().enumerate() {
            let set = |np: Vec<Poly>| {
                let mut t = s.clone();
                if side == "frame" {
                    t.frame = np;
                } else {
                    t.peg = np;
                }
                t
            };
            for r in 1..p.len() {
                let mut np = polys.clone();
                np[k] = rotated(p, r);
                out.push((
                    format!("{side} polygon {k} starting at vertex {r}"),
                    set(np),
                ));
            }
            let mut np = polys.clone();
            np[k] = reversed(p);
            out.push((format!("{side} polygon {k} reversed"), set(np)));
            let (lo, hi) = (
                p.iter().map(|v| v[0]).min().unwrap(),
                p.iter().map(|v| v[0]).max().unwrap(),
            );
            for c in lo + 1..hi {
                if let Some((l, r)) = split_vertical(p, c) {
                    // the other polygons doubled with it, the whole assembly scaled by 2
                    let mut t = s.clone();
                    t.frame = t.frame.iter().map(doubled).collect();
                    t.peg = t.peg.iter().map(doubled).collect();
                    let list = if side == "frame" {
                        &mut t.frame
                    } else {
                        &mut t.peg
                    };
                    list[k] = l;
                    list.push(r);
                    out.push((format!("{side} polygon {k} split at x = {c}"), t));
                }
            }
        }
    }
    let mut t = s.clone();
    t.frame = t.frame.iter().map(with_midpoints).collect();
    t.peg = t.peg.iter().map(with_midpoints).collect();
    out.push(("every edge's midpoint inserted".into(), t));
    let mut t = s.clone();
    t.peg = t.peg.iter().map(|p| rotated(&reversed(p), 2)).collect();
    t.frame = t.frame.iter().rev().cloned().collect();
    out.push((
        "peg reversed and rotated, frame polygons reordered".into(),
        t,
    ));
    out
}

fn check(s: &Slot) -> Result<(), TestCaseError> {
    let base = answer(s);
    if s.both_walls && !s.floor {
        // first principles: the peg slides along y, both ways, and only that
        let want: BTreeMap<Vec<usize>, (MotionKind, usize)> =
            [(vec![1], (MotionKind::Sliding, 1))].into_iter().collect();
        prop_assert_eq!(&base, &want, "{}", to_json(s));
    }
    let all = rewritings(s);
    prop_assert!(
        all.iter().any(|(w, _)| w.contains("split")),
        "no split was tried"
    );
    for (what, t) in all {
        let other = answer(&t);
        prop_assert_eq!(&other, &base, "{}: {} vs {}", what, to_json(&t), to_json(s));
    }
    Ok(())
}

/// The assembly of the issue, both ways of writing the peg.
#[test]
fn the_issues_peg_in_slot() {
    let s = Slot {
        frame: vec![
            vec![[0, 0], [2, 0], [2, 4], [0, 4], [1, 3], [0, 3]],
            vec![[4, 0], [6, 0], [6, 4], [4, 4]],
        ],
        peg: vec![vec![[2, 0], [4, 0], [4, 3], [3, 2], [2, 3]]],
        both_walls: true,
        floor: false,
    };
    check(&s).unwrap();
}

proptest! {
    #![proptest_config(crate::prop_config(24))]

    #[test]
    fn slot_answers_do_not_depend_on_how_polygons_are_written(seed in any::<u64>()) {
        check(&slot(seed))?;
    }
}
