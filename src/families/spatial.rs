//! Deterministic generators of polyhedral assemblies, for property tests and scaling
//! experiments.
//!
//! - [`random_box_layout`] / [`random_box_assembly`]: axis-aligned boxes from a random
//!   guillotine partition of a k×k×k grid of unit cells, grouped into parts (a part may be
//!   several boxes, i.e. several convex pieces), some boxes left empty. Degenerate on
//!   purpose: faces of different parts touch, edges are shared, box corners lie inside
//!   faces of neighbours (T-junctions), slots are tight.
//! - [`quaternion_matrix`] / [`transform_parts`]: an exact rational rotation `R = M(q)/|q|²`
//!   of an integer quaternion `q`, plus a rational translation, applied to every vertex, so
//!   that the same contacts are no longer axis-aligned ([`random_quaternion`] picks one
//!   that is not a symmetry of the grid).
//! - [`box_stack`], [`cube_slab`], [`brick_wall`]: structured families whose number of
//!   vertices grows with their parameters.
//!
//! Every generator is a pure function of its arguments: randomness comes from a [`SplitMix64`](super::SplitMix64)
//! stream seeded by the caller (integer arithmetic only), so a size of a benchmark or a
//! failing property-test case is reproduced from its numbers on any platform. The output is
//! a `Vec<PartInput3>` for [`Assembly3::new`](crate::geom3::Assembly3::new); the generated
//! assemblies are valid (interiors of different parts disjoint).

use super::rng::SplitMix64;
use crate::geom3::{PartInput3, PieceInput, RatPoint3};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

/// An axis-aligned box `[lo, hi]` with integer corners (`lo < hi` componentwise).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GridBox {
    /// The lowest corner.
    pub lo: [i64; 3],
    /// The highest corner.
    pub hi: [i64; 3],
}

impl GridBox {
    /// The box `[lo, hi]`.
    ///
    /// # Panics
    /// If `lo[t] >= hi[t]` for some axis (a flat box).
    pub fn new(lo: [i64; 3], hi: [i64; 3]) -> GridBox {
        assert!(
            (0..3).all(|t| lo[t] < hi[t]),
            "a box needs lo < hi on every axis, got {lo:?} {hi:?}"
        );
        GridBox { lo, hi }
    }

    /// Its eight corners (x slowest, z fastest).
    pub fn corners(&self) -> [[i64; 3]; 8] {
        let mut out = [[0; 3]; 8];
        for (k, c) in out.iter_mut().enumerate() {
            for (t, x) in c.iter_mut().enumerate() {
                *x = if k >> (2 - t) & 1 == 0 {
                    self.lo[t]
                } else {
                    self.hi[t]
                };
            }
        }
        out
    }

    /// Its volume.
    pub fn volume(&self) -> i64 {
        (0..3).map(|t| self.hi[t] - self.lo[t]).product()
    }

    /// Whether the two boxes share a piece of face of positive area.
    pub fn shares_face(&self, other: &GridBox) -> bool {
        (0..3).any(|t| {
            (self.hi[t] == other.lo[t] || other.hi[t] == self.lo[t])
                && (0..3)
                    .filter(|&u| u != t)
                    .all(|u| self.lo[u].max(other.lo[u]) < self.hi[u].min(other.hi[u]))
        })
    }

    /// The box as a convex piece (its eight corners, no declared faces).
    pub fn piece(&self, name: String) -> PieceInput {
        PieceInput {
            name,
            vertices: self.corners().iter().map(|c| rat_point(*c)).collect(),
            faces: Vec::new(),
        }
    }
}

fn rat_point(c: [i64; 3]) -> RatPoint3 {
    c.map(|x| BigRational::from_integer(BigInt::from(x)))
}

/// Parameters of [`random_box_layout`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoxGridParams {
    /// Cells per side: the grid is `[0, k]³`, made of k³ unit cells.
    pub k: u32,
    /// Number of parts (at least 2).
    pub parts: usize,
    /// Number of boxes the grid is cut into (at least `parts`, at most k³).
    pub boxes: usize,
    /// Percentage (0–100) of the boxes beyond the first `parts` that are left empty.
    pub empty_percent: u32,
}

/// Random parts made of grid boxes: the boxes of each part (every part has at least one).
///
/// The grid `[0, k]³` is cut by random guillotine cuts (a random box with a side of at least
/// 2 cells is cut across a random such side at a random cell boundary) until there are
/// `boxes` boxes. The boxes are shuffled; the first `parts` of them seed one part each; every
/// other box is left empty with probability `empty_percent`%, and otherwise joins a random
/// part among those it shares a face with (a random part if it touches none), so parts are
/// mostly connected unions of boxes.
///
/// Complexity: O(b²) for b boxes.
///
/// # Panics
/// If `parts < 2`, `boxes < parts`, `boxes > k³` or `empty_percent > 100`.
///
/// ```
/// use apart::families::{BoxGridParams, random_box_layout};
/// let p = BoxGridParams { k: 3, parts: 4, boxes: 9, empty_percent: 20 };
/// let layout = random_box_layout(&p, 7);
/// assert_eq!(layout.len(), 4);
/// assert!(layout.iter().all(|part| !part.is_empty()));
/// assert_eq!(layout, random_box_layout(&p, 7)); // deterministic
/// ```
pub fn random_box_layout(params: &BoxGridParams, seed: u64) -> Vec<Vec<GridBox>> {
    let k = params.k as i64;
    let cells = (params.k as usize).pow(3);
    assert!(params.parts >= 2, "at least two parts are needed");
    assert!(
        params.boxes >= params.parts && params.boxes <= cells,
        "the number of boxes must be between the number of parts ({}) and k³ ({cells}), got {}",
        params.parts,
        params.boxes
    );
    assert!(params.empty_percent <= 100, "empty_percent is a percentage");
    let mut rng = SplitMix64::new(seed);
    let mut boxes = vec![GridBox::new([0; 3], [k; 3])];
    while boxes.len() < params.boxes {
        let splittable: Vec<usize> = (0..boxes.len())
            .filter(|&i| (0..3).any(|t| boxes[i].hi[t] - boxes[i].lo[t] >= 2))
            .collect();
        let i = splittable[rng.below_by_zone(splittable.len() as u64) as usize];
        let b = boxes[i];
        let axes: Vec<usize> = (0..3).filter(|&t| b.hi[t] - b.lo[t] >= 2).collect();
        let t = axes[rng.below_by_zone(axes.len() as u64) as usize];
        let cut = rng.range_by_zone(b.lo[t] + 1, b.hi[t] - 1);
        let (mut low, mut high) = (b, b);
        low.hi[t] = cut;
        high.lo[t] = cut;
        boxes[i] = low;
        boxes.push(high);
    }
    // Fisher–Yates
    for i in (1..boxes.len()).rev() {
        let j = rng.below_by_zone(i as u64 + 1) as usize;
        boxes.swap(i, j);
    }
    let mut parts: Vec<Vec<GridBox>> = boxes[..params.parts].iter().map(|b| vec![*b]).collect();
    for b in &boxes[params.parts..] {
        if rng.below_by_zone(100) < params.empty_percent as u64 {
            continue;
        }
        let near: Vec<usize> = (0..parts.len())
            .filter(|&p| parts[p].iter().any(|c| c.shares_face(b)))
            .collect();
        let p = if near.is_empty() {
            rng.below_by_zone(parts.len() as u64) as usize
        } else {
            near[rng.below_by_zone(near.len() as u64) as usize]
        };
        parts[p].push(*b);
    }
    parts
}

/// Parts given by their boxes: part `i` is named `{prefix}{i}`, its boxes `{prefix}{i}.{j}`.
///
/// Complexity: O(total boxes).
pub fn parts_from_boxes(layout: &[Vec<GridBox>], prefix: &str) -> Vec<PartInput3> {
    layout
        .iter()
        .enumerate()
        .map(|(i, boxes)| PartInput3 {
            name: format!("{prefix}{i}"),
            pieces: boxes
                .iter()
                .enumerate()
                .map(|(j, b)| b.piece(format!("{prefix}{i}.{j}")))
                .collect(),
        })
        .collect()
}

/// A random box assembly: [`random_box_layout`] as parts `P0`, `P1`, ….
///
/// Complexity: O(b²) for b boxes.
///
/// ```
/// use apart::geom3::Assembly3;
/// use apart::families::{BoxGridParams, random_box_assembly};
/// let p = BoxGridParams { k: 4, parts: 5, boxes: 12, empty_percent: 25 };
/// let asm = Assembly3::new(None, random_box_assembly(&p, 42)).unwrap();
/// assert_eq!(asm.parts.len(), 5);
/// ```
pub fn random_box_assembly(params: &BoxGridParams, seed: u64) -> Vec<PartInput3> {
    parts_from_boxes(&random_box_layout(params, seed), "P")
}

/// The rotation of the integer quaternion `q = (a, b, c, d)` (`a` the real part), exactly:
/// `R = M / (a² + b² + c² + d²)` with
///
/// ```text
///     | a²+b²−c²−d²   2(bc−ad)      2(bd+ac)    |
/// M = | 2(bc+ad)      a²−b²+c²−d²   2(cd−ab)    |
///     | 2(bd−ac)      2(cd+ab)      a²−b²−c²+d² |
/// ```
///
/// `R` is orthogonal with determinant 1 for every nonzero `q` (it is the rotation of the
/// unit quaternion `q/|q|`); its entries are rationals, so rotated grid points stay exact.
///
/// # Panics
/// If `q` is zero.
///
/// ```
/// use apart::families::quaternion_matrix;
/// use num_rational::BigRational;
/// // (1, 0, 0, 1): a quarter turn around z
/// let r = quaternion_matrix([1, 0, 0, 1]);
/// let i = |x: i64| BigRational::from_integer(x.into());
/// assert_eq!(r[0], [i(0), i(-1), i(0)]);
/// assert_eq!(r[1], [i(1), i(0), i(0)]);
/// ```
pub fn quaternion_matrix(q: [i64; 4]) -> [[BigRational; 3]; 3] {
    assert!(
        q.iter().any(|&x| x != 0),
        "the zero quaternion is no rotation"
    );
    let [a, b, c, d] = q.map(BigInt::from);
    let two = BigInt::from(2);
    let (aa, bb, cc, dd) = (&a * &a, &b * &b, &c * &c, &d * &d);
    let norm = &aa + &bb + &cc + &dd;
    let m = [
        [
            &aa + &bb - &cc - &dd,
            &two * (&b * &c - &a * &d),
            &two * (&b * &d + &a * &c),
        ],
        [
            &two * (&b * &c + &a * &d),
            &aa - &bb + &cc - &dd,
            &two * (&c * &d - &a * &b),
        ],
        [
            &two * (&b * &d - &a * &c),
            &two * (&c * &d + &a * &b),
            &aa - &bb - &cc + &dd,
        ],
    ];
    m.map(|row| row.map(|x| BigRational::new(x, norm.clone())))
}

/// Whether a rotation matrix maps the coordinate axes to coordinate axes (a symmetry of the
/// grid: rotated boxes would stay axis-aligned).
pub fn is_axis_permutation(r: &[[BigRational; 3]; 3]) -> bool {
    r.iter()
        .all(|row| row.iter().filter(|x| !x.is_zero()).count() == 1)
}

/// A random integer quaternion with components in `−max..=max` whose rotation is not a
/// symmetry of the grid (so axis-aligned contacts become oblique).
///
/// Complexity: expected O(1) draws.
///
/// # Panics
/// If `max < 1` (every quaternion with components in `−1..=1` that is not a symmetry exists
/// for `max = 1`, e.g. `(1, 1, 1, 0)`).
pub fn random_quaternion(seed: u64, max: i64) -> [i64; 4] {
    assert!(max >= 1, "max must be at least 1");
    let mut rng = SplitMix64::new(seed);
    loop {
        let q: [i64; 4] = std::array::from_fn(|_| rng.range_by_zone(-max, max));
        if q.iter().all(|&x| x == 0) {
            continue;
        }
        if !is_axis_permutation(&quaternion_matrix(q)) {
            return q;
        }
    }
}

/// Every vertex `v` of every piece mapped to `R·v + t`, with `R` the rotation of `q`
/// ([`quaternion_matrix`]); names and declared faces are kept (a rigid motion keeps the
/// contacts, the validity of the assembly and every free direction up to `R`).
///
/// Complexity: O(total vertices).
///
/// ```
/// use apart::geom3::Assembly3;
/// use apart::families::{box_stack, transform_parts};
/// use num_rational::BigRational;
/// let t = [BigRational::new(1.into(), 3.into()), BigRational::from_integer(0.into()),
///          BigRational::new((-5).into(), 7.into())];
/// let parts = transform_parts(&box_stack(3), [2, 1, -1, 1], &t);
/// assert!(Assembly3::new(None, parts).is_ok());
/// ```
pub fn transform_parts(parts: &[PartInput3], q: [i64; 4], t: &[BigRational; 3]) -> Vec<PartInput3> {
    let r = quaternion_matrix(q);
    map_vertices(parts, |v| {
        [0, 1, 2].map(|i| &r[i][0] * &v[0] + &r[i][1] * &v[1] + &r[i][2] * &v[2] + &t[i])
    })
}

/// The parts with every vertex mapped by `f` (names and faces kept).
fn map_vertices(parts: &[PartInput3], f: impl Fn(&RatPoint3) -> RatPoint3) -> Vec<PartInput3> {
    parts
        .iter()
        .map(|p| PartInput3 {
            name: p.name.clone(),
            pieces: p
                .pieces
                .iter()
                .map(|piece| PieceInput {
                    name: piece.name.clone(),
                    vertices: piece.vertices.iter().map(&f).collect(),
                    faces: piece.faces.clone(),
                })
                .collect(),
        })
        .collect()
}

/// Every coordinate multiplied by `s` (a positive integer) and shifted by `shift`: a
/// homothety, which keeps every contact and free direction. Used to push grid coordinates
/// beyond a kernel's bound.
///
/// Complexity: O(total vertices).
///
/// # Panics
/// If `s` is not positive.
pub fn scale_parts(parts: &[PartInput3], s: &BigInt, shift: &[BigInt; 3]) -> Vec<PartInput3> {
    assert!(s > &BigInt::zero(), "the scale factor must be positive");
    let s = BigRational::from_integer(s.clone());
    map_vertices(parts, |v| {
        [0, 1, 2].map(|i| &v[i] * &s + BigRational::from_integer(shift[i].clone()))
    })
}

/// A stack of `n` boxes `[0, 2]² × [i, i + 1]`, parts `S0` (bottom) … `S{n−1}`: every part
/// rests with a full face on the one below. `v = 8n` vertices.
///
/// Complexity: O(n).
///
/// # Panics
/// If `n < 2`.
///
/// ```
/// use apart::geom3::Assembly3;
/// use apart::families::box_stack;
/// let asm = Assembly3::new(None, box_stack(4)).unwrap();
/// assert_eq!(asm.vertex_count(), 32);
/// ```
pub fn box_stack(n: usize) -> Vec<PartInput3> {
    assert!(n >= 2, "a stack needs at least two boxes");
    let layout: Vec<Vec<GridBox>> = (0..n as i64)
        .map(|i| vec![GridBox::new([0, 0, i], [2, 2, i + 1])])
        .collect();
    parts_from_boxes(&layout, "S")
}

/// A slab of `n × n` unit cubes `[x, x + 1] × [y, y + 1] × [0, 1]`, each a part `C{x}_{y}`:
/// neighbours share full faces, diagonal neighbours an edge, four cubes a vertex.
/// `v = 8n²` vertices.
///
/// Complexity: O(n²).
///
/// # Panics
/// If `n < 2`.
///
/// ```
/// use apart::geom3::Assembly3;
/// use apart::families::cube_slab;
/// let asm = Assembly3::new(None, cube_slab(3)).unwrap();
/// assert_eq!((asm.parts.len(), asm.vertex_count()), (9, 72));
/// ```
pub fn cube_slab(n: usize) -> Vec<PartInput3> {
    assert!(n >= 2, "a slab needs at least 2×2 cubes");
    let mut out = Vec::with_capacity(n * n);
    for x in 0..n as i64 {
        for y in 0..n as i64 {
            let b = GridBox::new([x, y, 0], [x + 1, y + 1, 1]);
            out.push(PartInput3 {
                name: format!("C{x}_{y}"),
                pieces: vec![b.piece(format!("C{x}_{y}"))],
            });
        }
    }
    out
}

/// A wall of bricks in running bond: `rows` courses (along z) of bricks `2 × 1 × 1` (long
/// along x), `bricks` per course, `wythes` layers deep (along y). Course `r` of wythe `w` is
/// shifted by one unit when `r + w` is odd and then starts and ends with a half brick
/// `1 × 1 × 1`, so the wall is a flush box `[0, 2·bricks] × [0, wythes] × [0, rows]` and
/// every brick corner of a shifted course lies inside a face of the course below or beside
/// it. Bricks are parts `B{w}_{r}_{i}`; `v = 8·(number of bricks)`.
///
/// Complexity: O(rows · bricks · wythes).
///
/// # Panics
/// If a count is zero or the wall has fewer than two bricks.
///
/// ```
/// use apart::geom3::Assembly3;
/// use apart::families::brick_wall;
/// let asm = Assembly3::new(None, brick_wall(3, 2, 1)).unwrap();
/// // courses of 2, 3 (half, full, half) and 2 bricks
/// assert_eq!(asm.parts.len(), 7);
/// ```
pub fn brick_wall(rows: usize, bricks: usize, wythes: usize) -> Vec<PartInput3> {
    assert!(
        rows >= 1 && bricks >= 1 && wythes >= 1,
        "counts must be positive"
    );
    let len = 2 * bricks as i64;
    let mut out = Vec::new();
    for w in 0..wythes as i64 {
        for r in 0..rows as i64 {
            let mut cuts: Vec<i64> = if (r + w) % 2 == 0 {
                (0..=bricks as i64).map(|i| 2 * i).collect()
            } else {
                let mut c = vec![0];
                c.extend((0..bricks as i64).map(|i| 2 * i + 1));
                c.push(len);
                c
            };
            cuts.dedup();
            for (i, pair) in cuts.windows(2).enumerate() {
                let b = GridBox::new([pair[0], w, r], [pair[1], w + 1, r + 1]);
                let name = format!("B{w}_{r}_{i}");
                out.push(PartInput3 {
                    name: name.clone(),
                    pieces: vec![b.piece(name)],
                });
            }
        }
    }
    assert!(out.len() >= 2, "a wall needs at least two bricks");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom3::Assembly3;
    use num_traits::One;

    fn q(x: i64) -> BigRational {
        BigRational::from_integer(x.into())
    }

    #[test]
    fn layouts_cover_the_grid_without_overlap() {
        for seed in 0..40 {
            let p = BoxGridParams {
                k: 3,
                parts: 2 + (seed as usize % 4),
                boxes: 8,
                empty_percent: 0,
            };
            let layout = random_box_layout(&p, seed);
            let all: Vec<GridBox> = layout.iter().flatten().copied().collect();
            // no empty boxes: the boxes tile the grid
            assert_eq!(all.len(), 8);
            assert_eq!(all.iter().map(|b| b.volume()).sum::<i64>(), 27);
            for x in 0..3 {
                for y in 0..3 {
                    for z in 0..3 {
                        let c = [x, y, z];
                        let n = all
                            .iter()
                            .filter(|b| (0..3).all(|t| b.lo[t] <= c[t] && c[t] < b.hi[t]))
                            .count();
                        assert_eq!(n, 1, "cell {c:?} seed {seed}");
                    }
                }
            }
            assert!(Assembly3::new(None, parts_from_boxes(&layout, "P")).is_ok());
        }
    }

    #[test]
    fn different_seeds_differ_and_empties_appear() {
        let p = BoxGridParams {
            k: 4,
            parts: 3,
            boxes: 20,
            empty_percent: 50,
        };
        let a = random_box_layout(&p, 1);
        let b = random_box_layout(&p, 2);
        assert_ne!(a, b);
        let boxes: usize = a.iter().map(|x| x.len()).sum();
        assert!(boxes < 20, "about half of 17 boxes should be empty");
    }

    #[test]
    fn rotations_are_orthogonal() {
        for seed in 0..30 {
            let qu = random_quaternion(seed, 3);
            let r = quaternion_matrix(qu);
            assert!(!is_axis_permutation(&r));
            for i in 0..3 {
                for j in 0..3 {
                    let dot: BigRational = (0..3).map(|k| &r[i][k] * &r[j][k]).sum();
                    assert_eq!(dot, q(if i == j { 1 } else { 0 }));
                }
            }
            let det = &r[0][0] * (&r[1][1] * &r[2][2] - &r[1][2] * &r[2][1])
                - &r[0][1] * (&r[1][0] * &r[2][2] - &r[1][2] * &r[2][0])
                + &r[0][2] * (&r[1][0] * &r[2][1] - &r[1][1] * &r[2][0]);
            assert_eq!(det, q(1));
        }
        assert!(is_axis_permutation(&quaternion_matrix([1, 1, 0, 0])));
        assert!(is_axis_permutation(&quaternion_matrix([1, 1, 1, 1])));
        assert!(is_axis_permutation(&quaternion_matrix([0, 0, 5, 0])));
    }

    #[test]
    fn families_grow_and_are_valid() {
        for n in 2..5 {
            let s = Assembly3::new(None, box_stack(n)).unwrap();
            assert_eq!(s.vertex_count(), 8 * n);
            let c = Assembly3::new(None, cube_slab(n)).unwrap();
            assert_eq!(c.vertex_count(), 8 * n * n);
            let w = Assembly3::new(None, brick_wall(n, n, 2)).unwrap();
            // n courses of each wythe; over both wythes, n courses are shifted (n + 1 bricks)
            assert_eq!(w.parts.len(), 2 * n * n + n);
        }
        let rotated = transform_parts(&brick_wall(2, 3, 2), [3, 1, -2, 1], &[q(1), q(2), q(3)]);
        assert!(Assembly3::new(None, rotated).is_ok());
        let huge = scale_parts(
            &cube_slab(2),
            &(BigInt::from(1) << 62u32),
            &[BigInt::from(3), BigInt::zero(), BigInt::one()],
        );
        assert!(!Assembly3::new(None, huge).unwrap().fits_exact_i64());
    }
}
