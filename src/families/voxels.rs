//! Voxel puzzles: assemblies whose parts are unions of unit cubes, the data burr-puzzle and
//! polycube-puzzle solvers (BurrTools) work on, as polyhedral assemblies with one convex
//! piece per cube (Latombe, Wilson & Cazals, `002` §7: parts as unions of convex pieces).
//!
//! - [`random_polycube`]: a random partition of the n×n×n cube into k connected pieces
//!   (seeded growth from k random cells, one random frontier cell at a time);
//! - [`burr6`]: six-piece burrs of 2×2×6 sticks, three orthogonal pairs around the centre,
//!   whose 12 contested cubes each (of the 32 cubes two or three sticks could occupy) are given to
//!   one stick of those that could hold it, or to none: [`BurrDesign::Random`] draws them,
//!   [`BurrDesign::Named`] takes one of the fixed designs [`BURR_DESIGNS`];
//! - [`bounded_polycube`] / [`bounded_burr`]: the same within the bounds of
//!   `apart generate polycube` / `apart generate burr` ([`VoxelBoundsError`]).
//!
//! Every generator is a pure function of its arguments (randomness from one
//! [`SplitMix64`] stream), so a seed names the same puzzle on every platform.

use super::rng::SplitMix64;
use crate::geom3::{PartInput3, PieceInput};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::collections::HashMap;
use std::fmt;

/// A voxel part: its name and the lower corners of its unit cubes (sorted, distinct).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VoxelPart {
    /// The part's name.
    pub name: String,
    /// The cubes `[c, c + 1]³`, by their lowest corner `c`.
    pub cells: Vec<[i64; 3]>,
}

/// A voxel puzzle: named parts made of unit cubes, interiors disjoint.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VoxelPuzzle {
    /// The puzzle's name (written as a comment of its OBJ file).
    pub name: String,
    /// The parts.
    pub parts: Vec<VoxelPart>,
}

/// The eight corners of the unit cube at `c` (x slowest, z fastest) and its six faces,
/// counter-clockwise seen from outside (indices into the corners).
pub const UNIT_CUBE_FACES: [[usize; 4]; 6] = [
    [0, 1, 3, 2],
    [4, 6, 7, 5],
    [0, 4, 5, 1],
    [2, 3, 7, 6],
    [0, 2, 6, 4],
    [1, 5, 7, 3],
];

/// The unit cube at `c` as a convex piece with its six faces declared.
pub fn unit_cube_piece(name: String, c: [i64; 3]) -> PieceInput {
    let vertices = (0..8)
        .map(|k| {
            [0, 1, 2].map(|t| BigRational::from_integer(BigInt::from(c[t] + (k >> (2 - t) & 1))))
        })
        .collect();
    PieceInput {
        name,
        vertices,
        faces: UNIT_CUBE_FACES.iter().map(|f| f.to_vec()).collect(),
    }
}

impl VoxelPuzzle {
    /// Total number of cubes.
    pub fn voxel_count(&self) -> usize {
        self.parts.iter().map(|p| p.cells.len()).sum()
    }

    /// The puzzle as polyhedral parts: one unit-cube piece per cell, named
    /// `{part}.{x}.{y}.{z}`, faces declared.
    pub fn parts_input(&self) -> Vec<PartInput3> {
        self.parts
            .iter()
            .map(|p| PartInput3 {
                name: p.name.clone(),
                pieces: p
                    .cells
                    .iter()
                    .map(|c| unit_cube_piece(format!("{}.{}.{}.{}", p.name, c[0], c[1], c[2]), *c))
                    .collect(),
            })
            .collect()
    }
}

const NEIGHBOURS: [[i64; 3]; 6] = [
    [1, 0, 0],
    [-1, 0, 0],
    [0, 1, 0],
    [0, -1, 0],
    [0, 0, 1],
    [0, 0, -1],
];

/// A random partition of the cube `[0, n]³` into `k` face-connected polycubes `P0 … P{k−1}`.
///
/// Method: k distinct random seed cells start one part each; then, until every cell is
/// taken, a uniformly random free cell adjacent to a taken one joins a uniformly random part
/// among those it touches. Every part is connected (a cell joins a part it touches) and every
/// cell is taken (the cube is connected).
///
/// Complexity: O(n³).
///
/// # Panics
/// If `k < 2` or `k > n³`.
///
/// ```
/// use apart::families::random_polycube;
/// let p = random_polycube(3, 3, 7);
/// assert_eq!(p.voxel_count(), 27);
/// assert_eq!(p.parts.len(), 3);
/// assert_eq!(p, random_polycube(3, 3, 7)); // deterministic
/// ```
pub fn random_polycube(n: usize, k: usize, seed: u64) -> VoxelPuzzle {
    let cells = n * n * n;
    assert!(k >= 2 && k <= cells, "2 ≤ k ≤ n³ parts are needed");
    let mut rng = SplitMix64::new(seed);
    let idx = |c: [i64; 3]| (c[0] as usize * n + c[1] as usize) * n + c[2] as usize;
    let at = |i: usize| [(i / (n * n)) as i64, (i / n % n) as i64, (i % n) as i64];
    let inside = |c: [i64; 3]| c.iter().all(|&x| x >= 0 && (x as usize) < n);
    let mut owner = vec![usize::MAX; cells];
    let mut order: Vec<usize> = (0..cells).collect();
    rng.shuffle(&mut order);
    let mut frontier: Vec<usize> = Vec::new();
    let mut in_frontier = vec![false; cells];
    let mut take = |cell: usize, part: usize, owner: &mut Vec<usize>, frontier: &mut Vec<usize>| {
        owner[cell] = part;
        let c = at(cell);
        for d in NEIGHBOURS {
            let m = [c[0] + d[0], c[1] + d[1], c[2] + d[2]];
            if inside(m) && owner[idx(m)] == usize::MAX && !in_frontier[idx(m)] {
                in_frontier[idx(m)] = true;
                frontier.push(idx(m));
            }
        }
    };
    for (p, &cell) in order[..k].iter().enumerate() {
        take(cell, p, &mut owner, &mut frontier);
    }
    while !frontier.is_empty() {
        let cell = frontier.swap_remove(rng.index(frontier.len()));
        if owner[cell] != usize::MAX {
            continue;
        }
        let c = at(cell);
        let mut near: Vec<usize> = NEIGHBOURS
            .iter()
            .map(|d| [c[0] + d[0], c[1] + d[1], c[2] + d[2]])
            .filter(|&m| inside(m) && owner[idx(m)] != usize::MAX)
            .map(|m| owner[idx(m)])
            .collect();
        near.sort_unstable();
        near.dedup();
        let part = near[rng.index(near.len())];
        take(cell, part, &mut owner, &mut frontier);
    }
    let mut parts: Vec<VoxelPart> = (0..k)
        .map(|p| VoxelPart {
            name: format!("P{p}"),
            cells: Vec::new(),
        })
        .collect();
    for (cell, &p) in owner.iter().enumerate() {
        parts[p].cells.push(at(cell));
    }
    VoxelPuzzle {
        name: format!("polycube n={n} pieces={k} seed={seed}"),
        parts,
    }
}

/// The six sticks of a six-piece burr: `(name, axis, the stick's cells)`. Sticks along axis
/// `t` are 6 cells long (`-3..3` on `t`) with a 2×2 cross-section; the pairs along x, y and z
/// sit side by side along z, x and y respectively, so that the three slabs they form meet in
/// the central 4×4×4 region.
fn burr_sticks() -> Vec<(String, Vec<[i64; 3]>)> {
    burr_stick_layout()
        .into_iter()
        .map(|(n, _, _, c)| (n, c))
        .collect()
}

/// [`burr_sticks`] with, for each stick, its side-by-side axis and the coordinate of its
/// outer layer on that axis.
fn burr_stick_layout() -> Vec<(String, usize, i64, Vec<[i64; 3]>)> {
    let mut out: Vec<(String, usize, i64, Vec<[i64; 3]>)> = Vec::new();
    for (axis, name) in ["X", "Y", "Z"].iter().enumerate() {
        // `across`: the axis of the centred side of the cross-section; `beside`: the pair's
        let (across, beside) = match axis {
            0 => (1, 2), // x-sticks: y in -1..1, side by side along z
            1 => (2, 0), // y-sticks: z in -1..1, side by side along x
            _ => (0, 1), // z-sticks: x in -1..1, side by side along y
        };
        for (half, lo) in [-2i64, 0].into_iter().enumerate() {
            let mut cells = Vec::new();
            for a in -3..3 {
                for b in -1..1 {
                    for c in lo..lo + 2 {
                        let mut cell = [0i64; 3];
                        cell[axis] = a;
                        cell[across] = b;
                        cell[beside] = c;
                        cells.push(cell);
                    }
                }
            }
            let outer = if lo < 0 { lo } else { lo + 1 };
            out.push((format!("{name}{half}"), beside, outer, cells));
        }
    }
    out
}

/// How the contested cubes of a six-piece burr are given out.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BurrDesign {
    /// One of [`BURR_DESIGNS`], by name.
    Named(String),
    /// Random: each contested cube goes to a uniformly random stick among those that could
    /// hold it, or (with probability `holes_percent`%) to none; drawn again from the same
    /// stream until every stick is connected.
    Random {
        /// The seed.
        seed: u64,
        /// Percentage (0–100) of contested cubes left empty.
        holes_percent: u32,
    },
}

/// The named six-piece burr designs of [`burr6`]: `(name, what it is)`. Outside the central
/// 2×2×2 core every contested cube lies on the *outer layer* of exactly one of the sticks that
/// could hold it (the layer of its 2×2 cross-section farthest from the centre: 4 cubes a stick,
/// 24 in all) and goes to that stick, which keeps every stick connected (`key` gives X1 its
/// cubes first); the designs differ in the 8 cubes of the core. They are rules of this generator, not
/// designs from the burr literature; their answers are checked independently
/// (`tests/fixtures3d`, axis sweeps over the cubes).
pub const BURR_DESIGNS: [(&str, &str); 3] = [
    (
        "key",
        "X1 keeps all 12 of its contested cubes (an uncut stick); the rest of the core goes to \
         the z-sticks",
    ),
    ("core-z", "the core goes to the z-sticks"),
    ("hollow", "the core is empty (96 cubes)"),
];

fn connected(cells: &[[i64; 3]]) -> bool {
    if cells.is_empty() {
        return false;
    }
    let set: std::collections::HashSet<[i64; 3]> = cells.iter().copied().collect();
    let mut seen = std::collections::HashSet::new();
    let mut stack = vec![cells[0]];
    seen.insert(cells[0]);
    while let Some(c) = stack.pop() {
        for d in NEIGHBOURS {
            let m = [c[0] + d[0], c[1] + d[1], c[2] + d[2]];
            if set.contains(&m) && seen.insert(m) {
                stack.push(m);
            }
        }
    }
    seen.len() == set.len()
}

/// Why a burr could not be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BurrError {
    /// No design of this name.
    UnknownDesign(String),
    /// A hole percentage above 100.
    Holes(u32),
    /// No draw in [`MAX_BURR_DRAWS`] left every stick connected.
    NoConnectedDraw {
        /// The seed.
        seed: u64,
    },
}

/// The most draws [`BurrDesign::Random`] makes before giving up.
pub const MAX_BURR_DRAWS: usize = 100_000;

/// A six-piece burr of 2×2×6 sticks `X0 X1 Y0 Y1 Z0 Z1` (cells shifted to `[0, 6]³`).
///
/// The 144 cells of the six sticks cover 104 cells, 32 of them claimed by two or three
/// sticks: each stick has 12 cubes no other stick can hold and 12 contested ones (its
/// "notchable" cubes). A design gives every contested cube to one stick or to none.
///
/// Complexity: O(1) per draw; at most [`MAX_BURR_DRAWS`] draws.
///
/// ```
/// use apart::families::{BurrDesign, burr6};
/// let b = burr6(&BurrDesign::Random { seed: 3, holes_percent: 0 }).unwrap();
/// assert_eq!(b.parts.len(), 6);
/// assert_eq!(b.voxel_count(), 104); // solid: every contested cube is used once
/// let k = burr6(&BurrDesign::Named("key".into())).unwrap();
/// assert_eq!(k.parts.iter().find(|p| p.name == "X1").unwrap().cells.len(), 24);
/// ```
pub fn burr6(design: &BurrDesign) -> Result<VoxelPuzzle, BurrError> {
    let sticks = burr_sticks();
    let mut claims: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
    for (s, (_, cells)) in sticks.iter().enumerate() {
        for c in cells {
            claims.entry(*c).or_default().push(s);
        }
    }
    let mut contested: Vec<([i64; 3], Vec<usize>)> = claims
        .iter()
        .filter(|(_, v)| v.len() > 1)
        .map(|(c, v)| (*c, v.clone()))
        .collect();
    contested.sort();
    let fixed: Vec<Vec<[i64; 3]>> = (0..6)
        .map(|s| {
            let mut v: Vec<[i64; 3]> = sticks[s]
                .1
                .iter()
                .filter(|c| claims[*c].len() == 1)
                .copied()
                .collect();
            v.sort();
            v
        })
        .collect();
    let index = |name: &str| sticks.iter().position(|(n, _)| n == name).expect("a stick");
    let assemble = |owner: &[Option<usize>]| -> Vec<Vec<[i64; 3]>> {
        let mut cells = fixed.clone();
        for ((c, _), o) in contested.iter().zip(owner) {
            if let Some(s) = o {
                cells[*s].push(*c);
            }
        }
        cells
    };
    let first_of = |claimers: &[usize], order: &[&str]| {
        order
            .iter()
            .map(|n| index(n))
            .find(|s| claimers.contains(s))
    };
    let (cells, name) = match design {
        BurrDesign::Named(name) => {
            let layout = burr_stick_layout();
            let outer_owner = |c: &[i64; 3], cl: &[usize]| {
                cl.iter().copied().find(|&s| c[layout[s].1] == layout[s].2)
            };
            let core = |c: &[i64; 3]| c.iter().all(|x| (-1..1).contains(x));
            let owner: Vec<Option<usize>> = match name.as_str() {
                "key" => contested
                    .iter()
                    .map(|(c, cl)| {
                        if cl.contains(&index("X1")) {
                            Some(index("X1"))
                        } else if core(c) {
                            first_of(cl, &["Z0", "Z1"])
                        } else {
                            outer_owner(c, cl)
                        }
                    })
                    .collect(),
                "core-z" => contested
                    .iter()
                    .map(|(c, cl)| {
                        if core(c) {
                            first_of(cl, &["Z0", "Z1"])
                        } else {
                            outer_owner(c, cl)
                        }
                    })
                    .collect(),
                "hollow" => contested
                    .iter()
                    .map(|(c, cl)| if core(c) { None } else { outer_owner(c, cl) })
                    .collect(),
                _ => return Err(BurrError::UnknownDesign(name.clone())),
            };
            (assemble(&owner), format!("burr6 {name}"))
        }
        BurrDesign::Random {
            seed,
            holes_percent,
        } => {
            if *holes_percent > 100 {
                return Err(BurrError::Holes(*holes_percent));
            }
            let mut rng = SplitMix64::new(*seed);
            let mut found = None;
            for _ in 0..MAX_BURR_DRAWS {
                let owner: Vec<Option<usize>> = contested
                    .iter()
                    .map(|(_, cl)| {
                        if rng.below(100) < *holes_percent as u64 {
                            None
                        } else {
                            Some(cl[rng.index(cl.len())])
                        }
                    })
                    .collect();
                let cells = assemble(&owner);
                if cells.iter().all(|c| connected(c)) {
                    found = Some(cells);
                    break;
                }
            }
            let cells = found.ok_or(BurrError::NoConnectedDraw { seed: *seed })?;
            (
                cells,
                format!("burr6 random seed={seed} holes={holes_percent}%"),
            )
        }
    };
    let parts = sticks
        .iter()
        .zip(cells)
        .map(|((n, _), mut c)| {
            for x in &mut c {
                *x = x.map(|v| v + 3);
            }
            c.sort();
            VoxelPart {
                name: n.clone(),
                cells: c,
            }
        })
        .collect();
    Ok(VoxelPuzzle { name, parts })
}

/// The largest side of a generated polycube (10³ = 1,000 cubes).
pub const MAX_POLYCUBE_SIDE: usize = 10;

/// Why `apart generate polycube` / `burr` refused their arguments.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VoxelBoundsError {
    /// A side outside `2..=MAX_POLYCUBE_SIDE`, or a number of pieces outside `2..=n³`.
    Polycube {
        /// The side asked for.
        n: usize,
        /// The pieces asked for.
        pieces: usize,
    },
    /// The burr could not be built.
    Burr(BurrError),
}

impl fmt::Display for VoxelBoundsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            VoxelBoundsError::Polycube { n, pieces } => write!(
                f,
                "generate polycube: --n must be between 2 and {MAX_POLYCUBE_SIDE} and --pieces \
                 between 2 and n³ (got n = {n}, {pieces} pieces)"
            ),
            VoxelBoundsError::Burr(BurrError::UnknownDesign(name)) => write!(
                f,
                "generate burr: unknown design {} ({}, or --seed for a random one)",
                crate::exact::text::quote_with(name, '\''),
                BURR_DESIGNS.map(|d| d.0).join(", ")
            ),
            VoxelBoundsError::Burr(BurrError::Holes(h)) => write!(
                f,
                "generate burr: --holes is a percentage, at most 100 (got {h})"
            ),
            VoxelBoundsError::Burr(BurrError::NoConnectedDraw { seed }) => write!(
                f,
                "generate burr: no draw of seed {seed} within {MAX_BURR_DRAWS} left every stick \
                 connected (try fewer --holes)"
            ),
        }
    }
}

impl std::error::Error for VoxelBoundsError {}

/// [`random_polycube`] within the bounds of `apart generate polycube`: `2 ≤ n ≤`
/// [`MAX_POLYCUBE_SIDE`], `2 ≤ pieces ≤ n³`.
pub fn bounded_polycube(
    n: usize,
    pieces: usize,
    seed: u64,
) -> Result<VoxelPuzzle, VoxelBoundsError> {
    if !(2..=MAX_POLYCUBE_SIDE).contains(&n) || !(2..=n * n * n).contains(&pieces) {
        return Err(VoxelBoundsError::Polycube { n, pieces });
    }
    Ok(random_polycube(n, pieces, seed))
}

/// [`burr6`] for `apart generate burr`: a named design, or a random one from `seed`.
pub fn bounded_burr(
    design: Option<&str>,
    seed: u64,
    holes_percent: u32,
) -> Result<VoxelPuzzle, VoxelBoundsError> {
    let d = match design {
        Some(n) => BurrDesign::Named(n.to_string()),
        None => BurrDesign::Random {
            seed,
            holes_percent,
        },
    };
    burr6(&d).map_err(VoxelBoundsError::Burr)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom3::Assembly3;

    #[test]
    fn polycubes_partition_the_cube_into_connected_parts() {
        for (n, k, seed) in [(3, 3, 1), (4, 5, 2), (5, 3, 3), (2, 8, 4), (6, 4, 5)] {
            let p = random_polycube(n, k, seed);
            let mut all: Vec<[i64; 3]> = p.parts.iter().flat_map(|q| q.cells.clone()).collect();
            all.sort();
            all.dedup();
            assert_eq!(all.len(), n * n * n, "every cell once");
            assert_eq!(p.voxel_count(), n * n * n);
            assert!(
                p.parts.iter().all(|q| connected(&q.cells)),
                "{n} {k} {seed}"
            );
            assert!(Assembly3::new(None, p.parts_input()).is_ok());
        }
        assert_ne!(random_polycube(4, 3, 1), random_polycube(4, 3, 2));
    }

    #[test]
    fn burrs_are_valid_and_their_sticks_connected() {
        let sticks = burr_sticks();
        let mut count: HashMap<[i64; 3], usize> = HashMap::new();
        for (_, c) in &sticks {
            assert_eq!(c.len(), 24);
            for x in c {
                *count.entry(*x).or_default() += 1;
            }
        }
        assert_eq!(count.len(), 104);
        assert_eq!(count.values().filter(|&&v| v > 1).count(), 32);
        for (name, _) in BURR_DESIGNS {
            let b = burr6(&BurrDesign::Named(name.into())).unwrap();
            assert!(b.parts.iter().all(|p| connected(&p.cells)), "{name}");
            assert!(Assembly3::new(None, b.parts_input()).is_ok(), "{name}");
        }
        for seed in 0..5 {
            for holes in [0, 20] {
                let d = BurrDesign::Random {
                    seed,
                    holes_percent: holes,
                };
                let b = burr6(&d).unwrap();
                assert!(b.parts.iter().all(|p| connected(&p.cells)));
                assert!(Assembly3::new(None, b.parts_input()).is_ok());
                assert_eq!(b, burr6(&d).unwrap());
            }
        }
        assert_eq!(
            burr6(&BurrDesign::Named("nope".into())).unwrap_err(),
            BurrError::UnknownDesign("nope".into())
        );
        assert!(bounded_polycube(11, 3, 1).is_err());
        assert!(bounded_polycube(3, 28, 1).is_err());
        assert!(bounded_polycube(3, 1, 1).is_err());
        assert!(bounded_polycube(3, 27, 1).is_ok());
    }
}
