//! Properties of the generators in `apart::geom2::generate`: valid assemblies of exactly the
//! requested size, cells that tile every part exactly, determinism, exact placements, and
//! the degeneracies they exist to produce.

use super::planner::cases;
use apart::families::{
    Family, Generated, Placement, Rotation, SplitMix64, random_assembly, series_seed, wall,
};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use proptest::prelude::*;
use std::collections::{HashMap, HashSet};

type R = BigRational;

fn twice_area(ring: &[[R; 2]]) -> R {
    let n = ring.len();
    (0..n)
        .map(|i| &ring[i][0] * &ring[(i + 1) % n][1] - &ring[(i + 1) % n][0] * &ring[i][1])
        .sum()
}

fn is_convex_ccw(ring: &[[R; 2]]) -> bool {
    let n = ring.len();
    n >= 3
        && (0..n).all(|i| {
            let (a, b, c) = (&ring[i], &ring[(i + 1) % n], &ring[(i + 2) % n]);
            let cr = (&b[0] - &a[0]) * (&c[1] - &b[1]) - (&b[1] - &a[1]) * (&c[0] - &b[0]);
            !cr.is_negative()
        })
}

/// Every part's cells are convex, counter-clockwise and cover exactly the part's area; the
/// polygons of a part have positive area (orientation fixed by the generator).
fn cells_tile_parts(g: &Generated) -> Result<(), TestCaseError> {
    prop_assert_eq!(g.parts.len(), g.pieces.len());
    for (part, cells) in g.parts.iter().zip(&g.pieces) {
        prop_assert!(!cells.is_empty());
        for c in cells {
            prop_assert!(is_convex_ccw(c), "{}: cell {:?}", part.name, c);
        }
        let poly: R = part.polygons.iter().map(|r| twice_area(r)).sum();
        let cell: R = cells.iter().map(|r| twice_area(r)).sum();
        prop_assert!(part.polygons.iter().all(|r| twice_area(r).is_positive()));
        prop_assert_eq!(poly, cell, "{}", part.name);
    }
    Ok(())
}

proptest! {
    #![proptest_config(crate::prop_config(cases(64)))]

    #[test]
    fn random_assemblies_are_valid_and_exact_in_size(
        family in prop::sample::select(Family::ALL.to_vec()),
        parts in 2usize..=30,
        seed in any::<u64>(),
        rotate in any::<bool>(),
        decimal in any::<bool>(),
    ) {
        let g = random_assembly(family, parts, seed);
        prop_assert_eq!(&g, &random_assembly(family, parts, seed));
        prop_assert_eq!(g.parts.len(), parts);
        let asm = g.assembly();
        prop_assert!(asm.is_ok(), "{}: {:?}", g.name, asm.err());
        cells_tile_parts(&g)?;
        let m = Placement::random(&mut SplitMix64::new(seed), rotate, decimal);
        let moved = g.placed(&m);
        prop_assert!(moved.assembly().is_ok(), "{}", moved.name);
        cells_tile_parts(&moved)?;
        // a rotation by a Pythagorean triple is an isometry: areas are kept exactly
        let area = |g: &Generated| -> R {
            g.parts.iter().flat_map(|p| &p.polygons).map(|r| twice_area(r)).sum()
        };
        let s2 = &m.scale * &m.scale;
        prop_assert_eq!(area(&moved), area(&g) * s2);
    }
}

#[test]
fn wall_is_a_running_bond() {
    let w = wall(4, 5);
    assert_eq!(w.parts.len(), 4 * 5 + 2);
    let asm = w.assembly().unwrap();
    assert_eq!(asm.parts.len(), 22);
    // every course spans [0, 10]; odd courses have half bricks at both ends
    let width = |k: usize| -> (BigRational, BigRational) {
        let r = &w.parts[k].polygons[0];
        (r[0][0].clone(), r[1][0].clone())
    };
    let int = |x: i64| BigRational::from_integer(x.into());
    assert_eq!(width(0), (int(0), int(2)));
    assert_eq!(width(5), (int(0), int(1)));
    assert_eq!(width(6), (int(1), int(3)));
    assert_eq!(width(10), (int(9), int(10)));
    // the wall of the benches: 1000 parts is valid
    let big = wall(40, 25);
    assert_eq!(big.parts.len(), 1020);
    assert!(big.assembly().is_ok());
    assert!(wall(1, 1).assembly().is_err()); // one brick is not an assembly
}

/// The point of the random families: degenerate contacts occur, and often.
#[test]
fn degeneracies_occur() {
    let mut vertex_on_edge = 0;
    let mut nonconvex = 0;
    let mut multi_polygon = 0;
    let mut slanted = 0;
    let mut empty_cells = 0;
    for family in Family::ALL {
        for seed in 0..40 {
            let g = random_assembly(family, 8, series_seed(5, seed));
            let asm = g.assembly().unwrap();
            // a vertex of one part strictly inside an edge of another (a T-junction)
            let verts: HashMap<usize, HashSet<[BigInt; 2]>> = asm
                .parts
                .iter()
                .enumerate()
                .map(|(i, p)| (i, p.polygons.iter().flatten().cloned().collect()))
                .collect();
            let t_junction = asm.parts.iter().enumerate().any(|(i, p)| {
                p.polygons.iter().any(|r| {
                    (0..r.len()).any(|k| {
                        let (a, b) = (&r[k], &r[(k + 1) % r.len()]);
                        verts.iter().any(|(&j, vs)| {
                            j != i
                                && vs.iter().any(|v| {
                                    let c = (&b[0] - &a[0]) * (&v[1] - &a[1])
                                        - (&b[1] - &a[1]) * (&v[0] - &a[0]);
                                    let t = (&v[0] - &a[0]) * (&b[0] - &a[0])
                                        + (&v[1] - &a[1]) * (&b[1] - &a[1]);
                                    let l = (&b[0] - &a[0]).pow(2) + (&b[1] - &a[1]).pow(2);
                                    c.is_zero() && t.is_positive() && t < l
                                })
                        })
                    })
                })
            });
            vertex_on_edge += t_junction as u32;
            nonconvex += asm.parts.iter().any(|p| p.pieces.len() > p.polygons.len()) as u32;
            multi_polygon += g.parts.iter().any(|p| p.polygons.len() > 1) as u32;
            slanted += g.pieces.iter().flatten().any(|c| c.len() == 3) as u32;
            let covered: R = g.pieces.iter().flatten().map(|c| twice_area(c)).sum();
            let (mut lo, mut hi) = ([0i64; 2], [0i64; 2]);
            for c in g.pieces.iter().flatten().flatten() {
                for k in 0..2 {
                    let x: i64 = c[k].to_integer().try_into().unwrap();
                    lo[k] = lo[k].min(x);
                    hi[k] = hi[k].max(x);
                }
            }
            let bbox = BigRational::from_integer((2 * (hi[0] - lo[0]) * (hi[1] - lo[1])).into());
            empty_cells += (covered < bbox) as u32;
        }
    }
    // of 160 assemblies (measured: 144, 102, 5, 80, 106)
    assert!(vertex_on_edge > 100, "{vertex_on_edge}");
    assert!(nonconvex > 60, "{nonconvex}");
    assert!(multi_polygon >= 3, "{multi_polygon}");
    assert!(slanted > 60, "{slanted}");
    assert!(empty_cells > 60, "{empty_cells}");
}

#[test]
fn placements_are_exact() {
    assert!(Rotation::pythagorean(20, 21, 29).is_ok());
    assert!(Rotation::pythagorean(20, 21, -29).is_err());
    assert!(Rotation::pythagorean(2, 3, 4).is_err());
    let zero = BigRational::zero();
    assert!(Placement::new(Rotation::IDENTITY, zero.clone(), [zero.clone(), zero]).is_err());
    // decimal placements produce finite decimals only (denominators 2^a 5^b)
    let mut rng = SplitMix64::new(11);
    for _ in 0..20 {
        let m = Placement::random(&mut rng, true, true);
        let (_, _, c) = m.rotation.triple();
        assert!(c == 5 || c == 25);
        let g = random_assembly(Family::Triangles, 5, 3).placed(&m);
        for x in g.parts.iter().flat_map(|p| &p.polygons).flatten().flatten() {
            let mut d = x.denom().clone();
            for p in [BigInt::from(2), BigInt::from(5)] {
                while (&d % &p).is_zero() {
                    d /= &p;
                }
            }
            assert_eq!(d, BigInt::from(1), "{x}");
        }
    }
}
