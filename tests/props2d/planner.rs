//! The planner against the brute-force oracle, on random degenerate assemblies.
//!
//! For every generated assembly (every family, rotated by a Pythagorean rotation or not,
//! decimal or not): the set of splits of `partition_all` on the `Exact` kernel equals the
//! oracle's (every subset, every candidate direction), and for every split the exact free
//! directions the planner reports agree with the oracle at every candidate direction and at
//! every endpoint the planner reports. The `ExactBig` kernel gives identical answers, on the
//! same grid and on the assembly scaled by `2^70 + 1` (beyond the `i64` kernel's bound, so
//! the model is built and planned with big integers only).

use super::oracle::{Oracle, V, on_closed_arc, same_direction};
use apart::blocking::{Ndbg, PartSet};
use apart::exact::{Exact, ExactBig, Kernel, NaiveF64, RobustF64};
use apart::families::{Family, Generated, Placement, Rotation, SplitMix64, random_assembly};
use apart::geom2::Assembly2;
use apart::plan::{FreeDirections, TranslationNdbg2, partition_all, partition_one};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use proptest::prelude::*;
use std::collections::{BTreeMap, BTreeSet};

/// Whether the planner's description of a free set contains direction `d`.
fn contains(free: &[FreeDirections], d: &V) -> bool {
    free.iter().any(|f| match f {
        FreeDirections::At(p) => same_direction(p, d),
        FreeDirections::Arc { from, to } => on_closed_arc(from, to, d),
        FreeDirections::Circle => true,
    })
}

fn endpoints(free: &[FreeDirections]) -> Vec<V> {
    free.iter()
        .flat_map(|f| match f {
            FreeDirections::At(p) => vec![p.clone()],
            FreeDirections::Arc { from, to } => vec![from.clone(), to.clone()],
            FreeDirections::Circle => vec![],
        })
        .collect()
}

fn mask(s: &PartSet) -> u64 {
    s.iter().fold(0, |m, i| m | 1 << i)
}

/// Every split of the whole assembly (by its side without part 0) with its exact free
/// directions, from the planner on kernel `K`.
fn planner<K: Kernel>(asm: &Assembly2) -> BTreeMap<u64, Vec<FreeDirections>> {
    let ndbg = TranslationNdbg2::<K>::new(asm).expect("the kernel represents the model");
    assert!(
        ndbg.full_pairs().is_empty(),
        "an exact kernel saw an overlap"
    );
    let n = asm.parts.len();
    let all = partition_all(&ndbg, &PartSet::full(n), usize::MAX).unwrap();
    assert!(!all.truncated);
    let mut out = BTreeMap::new();
    for s in &all.splits {
        assert!(!s.moving.contains(0) && s.moving.union(&s.rest) == PartSet::full(n));
        let free = ndbg.describe(&ndbg.free_set(&s.moving, &s.rest));
        assert!(
            out.insert(mask(&s.moving), free).is_none(),
            "a split listed twice"
        );
    }
    out
}

/// The split `partition_one` finds, by its side without part 0.
fn first_split<K: Kernel>(asm: &Assembly2) -> Option<u64> {
    let ndbg = TranslationNdbg2::<K>::new(asm).expect("the kernel represents the model");
    partition_one(&ndbg, &PartSet::full(asm.parts.len()))
        .unwrap()
        .map(|s| mask(&s.moving))
}

/// The whole comparison for one generated assembly.
pub fn check(g: &Generated) -> Result<(), TestCaseError> {
    let asm = match g.assembly() {
        Ok(a) => a,
        Err(e) => return Err(TestCaseError::fail(format!("{}: invalid: {e}", g.name))),
    };
    let json = apart::io::assembly2_to_json(&asm).to_string();
    let oracle = Oracle::new(&g.pieces);
    let n = asm.parts.len();
    let all = (1u64 << n) - 1;
    let exact = apart::with_exact_kernel!(asm.fits_exact_i64(), planner, &asm);
    let found: BTreeSet<u64> = exact.keys().copied().collect();
    prop_assert_eq!(&found, &oracle.splits(), "splits of {}", json);
    for (&moving, free) in &exact {
        let rest = all & !moving;
        for (k, d) in oracle.directions.iter().enumerate() {
            prop_assert_eq!(
                contains(free, d),
                oracle.free_at_index(moving, rest, k),
                "split {:b} along {:?}: planner says {:?}; {}",
                moving,
                d,
                free,
                json
            );
        }
        for d in endpoints(free) {
            prop_assert!(
                oracle.free_along(moving, rest, &d),
                "split {:b}: reported endpoint {:?} is blocked; {}",
                moving,
                d,
                json
            );
        }
    }
    // partition_one: some split exactly when there is one, and a real one
    let one = apart::with_exact_kernel!(asm.fits_exact_i64(), first_split, &asm);
    match one {
        None => prop_assert!(found.is_empty(), "partition_one found nothing; {}", json),
        Some(s) => prop_assert!(found.contains(&s), "partition_one; {}", json),
    }
    // the big-integer kernel on the same grid
    prop_assert_eq!(&planner::<ExactBig>(&asm), &exact, "ExactBig on {}", json);
    // and on a grid beyond 2^60, where only big integers can run
    let factor = BigRational::from_integer((BigInt::one() << 70u32) + 1);
    let zero = BigRational::zero();
    let scaled =
        Placement::new(Rotation::IDENTITY, factor, [zero.clone(), zero]).expect("positive scale");
    let big = g
        .placed(&scaled)
        .assembly()
        .expect("scaling keeps validity");
    prop_assert!(!big.fits_exact_i64() && big.max_bits >= 70);
    prop_assert!(TranslationNdbg2::<Exact>::new(&big).is_err());
    prop_assert_eq!(
        &planner::<ExactBig>(&big),
        &exact,
        "ExactBig scaled, {}",
        json
    );
    Ok(())
}

/// A random assembly of any family, with 2 to 8 parts, placed in one of four ways: as
/// generated (integers), rotated by a Pythagorean rotation with a fractional translation,
/// rotated with decimal coordinates, or unrotated with decimal coordinates.
pub fn arb_assembly() -> impl Strategy<Value = Generated> {
    (
        prop::sample::select(Family::ALL.to_vec()),
        2usize..=8,
        any::<u64>(),
        0u8..4,
    )
        .prop_map(|(family, parts, seed, placement)| {
            let g = random_assembly(family, parts, seed);
            let mut rng = SplitMix64::new(seed.rotate_left(17));
            let m = match placement {
                0 => Placement::identity(),
                1 => Placement::random(&mut rng, true, false),
                2 => Placement::random(&mut rng, true, true),
                _ => Placement::random(&mut rng, false, true),
            };
            g.placed(&m)
        })
}

/// The number of cases: `PROPTEST_CASES` when set (for long runs), else a number that keeps
/// the debug test at a few seconds.
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

proptest! {
    #![proptest_config(crate::prop_config(cases(48)))]

    #[test]
    fn planner_matches_the_brute_force_oracle(g in arb_assembly()) {
        check(&g)?;
    }
}

/// Hand-picked cases that must always run (the property test draws random ones).
#[test]
fn fixed_seeds_of_every_family() {
    for family in Family::ALL {
        for seed in 0..3 {
            let g = random_assembly(family, 6, seed);
            check(&g).unwrap();
            let mut rng = SplitMix64::new(seed);
            check(&g.placed(&Placement::random(&mut rng, true, false))).unwrap();
        }
    }
}

/// The brick wall of the benches, small enough for the oracle.
#[test]
fn small_walls() {
    for (rows, cols) in [(2, 2), (3, 2), (2, 3)] {
        check(&apart::families::wall(rows, cols)).unwrap();
    }
}

/// The generators make the planner face tight slots — a split free along isolated
/// directions only (sliding out between two contacts) — not only generic positions.
#[test]
fn tight_slots_occur() {
    let (mut slots, mut assemblies_with_slots) = (0, 0);
    for family in Family::ALL {
        for seed in 0..25 {
            let asm = random_assembly(family, 7, apart::families::series_seed(9, seed))
                .assembly()
                .unwrap();
            let found = planner::<Exact>(&asm)
                .values()
                .flatten()
                .filter(|f| matches!(f, FreeDirections::At(_)))
                .count();
            slots += found;
            assemblies_with_slots += (found > 0) as u32;
        }
    }
    // measured: all 100 assemblies, 1628 isolated free directions
    assert!(
        assemblies_with_slots >= 80,
        "{assemblies_with_slots} of 100 ({slots} slots)"
    );
}

/// Runs the whole planner on a float kernel: NDBG, every split, free sets, motions.
fn run_float<K: Kernel>(asm: &Assembly2) {
    let ndbg = TranslationNdbg2::<K>::new(asm).expect("coordinates within the f64 range");
    let all = partition_all(&ndbg, &PartSet::full(asm.parts.len()), 1000).unwrap();
    for s in &all.splits {
        let free = ndbg.free_set(&s.moving, &s.rest);
        let _ = ndbg.describe(&free);
        let _ = ndbg.pick_motion(&free);
    }
    let _ = apart::plan::disassemble(&ndbg, &PartSet::full(asm.parts.len())).unwrap();
}

/// Regression (found by `apart compare --offset 9007199254740993`, input #22 of seed 1):
/// near 2^53, rounding to f64 collapses pieces to zero-length edges; their Minkowski
/// differences have repeated vertices, `blocked_arc` returned arcs ending at the zero
/// vector, and sorting the arc endpoints panicked ("user-provided comparison function does
/// not correctly implement a total order") in `apart partition --kernel robust`.
#[test]
fn float_kernels_survive_inputs_collapsed_by_rounding() {
    let seed = apart::families::series_seed(1, 22);
    let mut m = Placement::random(&mut SplitMix64::new(seed.rotate_left(17)), false, false);
    let off = BigRational::from_integer((BigInt::one() << 53u32) + 1);
    m.translation = [&m.translation[0] + &off, &m.translation[1] + &off];
    let asm = random_assembly(Family::Triangles, 8, seed)
        .placed(&m)
        .assembly()
        .unwrap();
    run_float::<RobustF64>(&asm);
    run_float::<NaiveF64>(&asm);
}

proptest! {
    #![proptest_config(crate::prop_config(cases(24)))]

    /// Whatever rounding does to the input, the float kernels answer (possibly wrongly)
    /// and never panic.
    #[test]
    fn float_kernels_never_panic(
        g in arb_assembly(),
        offset in prop::sample::select(vec![0i64, 1 << 40, (1 << 53) + 1, 3 << 60]),
    ) {
        let off = BigRational::from_integer(offset.into());
        let m = Placement::new(Rotation::IDENTITY, BigRational::one(), [off.clone(), off])
            .expect("scale 1");
        let asm = g.placed(&m).assembly().expect("valid");
        run_float::<RobustF64>(&asm);
        run_float::<NaiveF64>(&asm);
    }
}

/// The hand-made fixtures against the oracle. They have no cells of their own, so the
/// oracle takes the convex pieces `Assembly2` computed (the decomposition is shared with the
/// planner here; everything after it — Minkowski differences, blocked arcs, the sweep, the
/// DBGs — is still checked independently).
#[test]
fn fixtures_match_the_oracle() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fixtures/2d");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if !name.ends_with(".json") || name.ends_with(".expected.json") {
            continue; // expected answers live next to their inputs
        }
        let asm = apart::io::read_assembly2(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let g = Generated {
            name: path.display().to_string(),
            parts: asm
                .parts
                .iter()
                .map(|p| apart::geom2::PartInput {
                    name: p.name.clone(),
                    polygons: p
                        .polygons
                        .iter()
                        .map(|r| r.iter().map(|q| asm.rational(q)).collect())
                        .collect(),
                })
                .collect(),
            pieces: asm
                .parts
                .iter()
                .map(|p| {
                    p.pieces
                        .iter()
                        .map(|r| r.iter().map(|q| asm.rational(q)).collect())
                        .collect()
                })
                .collect(),
        };
        check(&g).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        seen += 1;
    }
    assert!(seen >= 10, "{seen} fixtures");
}
