//! The SGAL stick maze with its round pins tessellated by any number of segments.
//!
//! The stick maze is a benchmark of Fogel and Halperin's exact polyhedral assembly
//! partitioner ("Polyhedral assembly partitioning with infinite translations or the
//! importance of being exact"; `efifogel/sgal`, `data/puzzles/stick_maze/`, LGPL-2.1), in
//! four sizes: `stick_maze_{4,8,16,32}_{separable,interlocked}`. [`StickMaze`] writes all of
//! them, vertex for vertex and face for face in the files' order, and every other number of
//! segments `3 ≤ N ≤ 256` the same way.
//!
//! **The maze** (read off the SGAL files): 18 parts, three families of six square sticks
//! `1 × 1 × 7`, one family along each axis. In the local frame `(a, b, c)` of a family — `a`
//! along the sticks, `(x, y, z) = (a, b, c)`, `(b, c, a)` and `(c, a, b)` for the sticks
//! along x, z and y (parts 0–5, 6–11, 12–17) — stick `(b₀, c₀)`, `b₀ ∈ {1, 3, 5}` (fastest),
//! `c₀ ∈ {2, 4}`, is the box `[0, 7] × [b₀, b₀+1] × [c₀, c₀+1]` (its first convex piece), and
//! carries two round **pins** (its second and third pieces): prisms of length 0.4 over a
//! regular N-gon inscribed in the circle of radius 0.3 about `(a, c) = (6.3, c₀ + 0.5)` and
//! `(0.7, c₀ + 0.5)`, standing on the stick's face `b = 2` and reaching to `b = 2.4` for
//! `b₀ = 1`, on the face `b = b₀` reaching to `b₀ − 0.4` otherwise. The pins of the sticks
//! `b₀ = 1` and `b₀ = 3` face each other across the gap `2.4 < b < 2.6`; a pin's vertex at
//! angle 0 or π touches the side of the neighbouring stick of the next family (`a = 6` or
//! `a = 1`) along an edge — for odd N half of the pins (those whose touching vertex would
//! be at angle π) have no vertex there and stand clear by `0.3·(1 − cos(π/N))`, so odd N is
//! a neighbouring family rather than a finer maze. Nothing is cut: a stick and each of its pins is one convex piece, so a part has
//! three pieces and `8 + 2·2N` vertices.
//!
//! **Pin vertices**: vertex `j` of a pin is at angle `θ_j = 2πj/N` about its axis, at
//! `(a, c) = (a₀ + s·0.3 cos θ_j, c₀ + 0.5 + 0.3 sin θ_j)` with `s = +1` for `b₀ = 1` and
//! `s = −1` otherwise (the pins facing the other way are mirrored, so that the faces stay
//! outward); first the ring on the stick's face, then the ring at the tip. Faces: the sides
//! `(j+1, j, N+j, N+j+1)`, the base ring, the tip ring reversed.
//!
//! **Separable and interlocked**: identical but for one pin: the separable maze leaves out
//! the pin of `PART_15` at `y = 0.7` (the SGAL scene switches it off), which lets `PART_15`
//! slide out along `+y` — exactly along `(0, 1, 0)`, the only split (the exact planner's
//! answer for N = 4 and 8 on both circles, SGAL's for 16 and 32). 53 pieces and
//! `144 + 35·2N` vertices (424, 704, 1,264, 2,384 for N = 4, 8, 16, 32) separable, 54 and
//! `144 + 36·2N` interlocked.
//!
//! **Numbers** ([`Circle`]): [`Circle::Sgal`] writes each pin coordinate as SGAL does, the
//! double `a₀ + s·0.3·cos θ_j` rounded to 15 significant digits (`%.15g`: `6.51213203435596`),
//! with correctly rounded `cos` and `sin` so that the digits are the same on every platform
//! (`sticks/float.rs`) — for N = 4, 8, 16, 32 exactly the digits of the SGAL files. Their
//! polygons are regular only up to the rounding (a vertex is off its circle by up to
//! about `10⁻¹⁴`, mirrored pins are not exact mirror images), and the grid of a file is
//! `2.5·10^14` (N = 8) or `10^15` (N ≥ 16): 51- and 53-bit grid integers. [`Circle::Rational`]
//! puts every vertex exactly on its circle, at rational points of one common denominator
//! (`sticks/rational_circle.rs`), symmetric in the axes: 46-bit grid integers for N = 8, 50
//! from N = 16 on. For N = 4 the two are the same maze (7-bit grid integers, tenths).

mod float;
mod rational_circle;

pub use float::{cos_sin, exact_value, round_significant};
pub use rational_circle::{
    CIRCLE_DENOMINATOR, CIRCLE_PRIMES, MAX_RATIONAL_SEGMENTS, rational_polygon,
};

use crate::geom3::{PartInput3, PieceInput, RatPoint3};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::fmt;

/// The fewest segments of a pin.
pub const MIN_SEGMENTS: usize = 3;

/// The most segments of a pin (a maze of `144 + 36·512` vertices).
pub const MAX_SEGMENTS: usize = MAX_RATIONAL_SEGMENTS;

/// Significant decimal digits of SGAL's coordinates (`%.15g`).
pub const SGAL_DIGITS: u32 = 15;

/// How the pins' circles are tessellated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Circle {
    /// As in the SGAL files: each coordinate the double `center ± 0.3·cos θ` (or `sin`)
    /// rounded to [`SGAL_DIGITS`] significant digits, an exact decimal.
    Sgal,
    /// Exactly on the circle: the rational points of [`rational_polygon`], scaled by 0.3.
    Rational,
}

/// One maze of the family.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StickMaze {
    /// Segments of each pin's circle, [`MIN_SEGMENTS`] to [`MAX_SEGMENTS`].
    pub segments: usize,
    /// With every pin (no split), or without the pin `PART_15_2` (one split).
    pub interlocked: bool,
    /// The numbers of the pins' vertices.
    pub circle: Circle,
}

/// Why a maze was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SticksError {
    /// Fewer than [`MIN_SEGMENTS`] or more than [`MAX_SEGMENTS`] segments.
    Segments(usize),
}

impl fmt::Display for SticksError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SticksError::Segments(n) => write!(
                f,
                "generate sticks: --segments must be between {MIN_SEGMENTS} and {MAX_SEGMENTS} (got {n})"
            ),
        }
    }
}

impl std::error::Error for SticksError {}

/// The part whose pin at `a = 0.7` the separable maze leaves out.
const OPEN_PART: usize = 15;

/// Pin centres along a stick, in tenths (pieces 1 and 2).
const PIN_CENTRES: [i64; 2] = [63, 7];

/// The stick rows `b₀` (fastest) and layers `c₀` of a family.
const ROWS: [i64; 3] = [1, 3, 5];
const LAYERS: [i64; 2] = [2, 4];

/// Global `(x, y, z)` of a local `(a, b, c)` in family `f` (sticks along x, z, y).
fn global<T: Clone>(f: usize, [a, b, c]: [T; 3]) -> [T; 3] {
    match f {
        0 => [a, b, c],
        1 => [b, c, a],
        _ => [c, a, b],
    }
}

fn tenths(n: i64) -> BigRational {
    BigRational::new(n.into(), 10.into())
}

fn int(n: i64) -> BigRational {
    BigRational::from_integer(n.into())
}

impl StickMaze {
    /// A maze after checking its number of segments.
    pub fn new(segments: usize, interlocked: bool, circle: Circle) -> Result<Self, SticksError> {
        if !(MIN_SEGMENTS..=MAX_SEGMENTS).contains(&segments) {
            return Err(SticksError::Segments(segments));
        }
        Ok(StickMaze {
            segments,
            interlocked,
            circle,
        })
    }

    /// Its number of convex pieces: 54 interlocked, 53 separable.
    pub fn pieces(&self) -> usize {
        if self.interlocked { 54 } else { 53 }
    }

    /// Its number of vertices: `8` per stick and `2N` per pin.
    pub fn vertices(&self) -> usize {
        18 * 8 + (self.pieces() - 18) * 2 * self.segments
    }

    /// The name SGAL gives it (`stick_maze_8_separable`), with `_rational` for
    /// [`Circle::Rational`].
    pub fn name(&self) -> String {
        let kind = if self.interlocked {
            "interlocked"
        } else {
            "separable"
        };
        let circle = match self.circle {
            Circle::Sgal => "",
            Circle::Rational => "_rational",
        };
        format!("stick_maze_{}_{kind}{circle}", self.segments)
    }

    /// The command that writes it.
    pub fn command(&self) -> String {
        let mut c = format!("apart generate sticks --segments {}", self.segments);
        if self.interlocked {
            c.push_str(" --interlocked");
        }
        if self.circle == Circle::Rational {
            c.push_str(" --exact-circle");
        }
        c
    }

    /// Its parts `PART_0` … `PART_17`, each of pieces `PART_i_0` (the stick), `PART_i_1`
    /// and `PART_i_2` (the pins), vertices and declared faces in the SGAL files' order (see
    /// the module docs), for [`Assembly3::new`](crate::geom3::Assembly3::new) or an OBJ
    /// writer.
    ///
    /// Complexity: `O(N)` pin vertices, each two correctly rounded `cos`/`sin` and two
    /// roundings in big integers ([`Circle::Sgal`]), or a scan of the rational circle's
    /// points per vertex of a quarter turn, once ([`Circle::Rational`]).
    ///
    /// ```
    /// use apart::families::sticks::{Circle, StickMaze};
    /// let maze = StickMaze::new(8, false, Circle::Sgal).unwrap();
    /// let parts = maze.parts();
    /// assert_eq!(parts.len(), 18);
    /// let vertices: usize = parts.iter().flat_map(|p| &p.pieces).map(|k| k.vertices.len()).sum();
    /// assert_eq!((vertices, maze.vertices()), (704, 704));
    /// let pin = &parts[0].pieces[1];
    /// assert_eq!(pin.name, "PART_0_1");
    /// assert_eq!(pin.vertices[1][0], apart::exact::parse_rational("6.51213203435596").unwrap());
    /// assert!(apart::geom3::Assembly3::new(None, parts).is_ok());
    /// ```
    pub fn parts(&self) -> Vec<PartInput3> {
        let circle = self.unit_circle();
        let mut parts = Vec::with_capacity(18);
        for f in 0..3 {
            for &c0 in &LAYERS {
                for &b0 in &ROWS {
                    let i = parts.len();
                    let mut pieces = vec![stick(f, i, b0, c0)];
                    for (k, &centre) in PIN_CENTRES.iter().enumerate() {
                        if i == OPEN_PART && k == 1 && !self.interlocked {
                            continue;
                        }
                        let name = format!("PART_{i}_{}", k + 1);
                        pieces.push(self.pin(f, name, b0, c0, centre, &circle));
                    }
                    parts.push(PartInput3 {
                        name: format!("PART_{i}"),
                        pieces,
                    });
                }
            }
        }
        debug_assert_eq!(parts.len(), 18);
        debug_assert_eq!(
            parts.iter().map(|p| p.pieces.len()).sum::<usize>(),
            self.pieces()
        );
        parts
    }

    /// The unit circle's vertices as the maze uses them: `(cos θ_j, sin θ_j)` as doubles
    /// ([`Circle::Sgal`]), or the exact `(x_j, y_j)/D` ([`Circle::Rational`]).
    fn unit_circle(&self) -> UnitCircle {
        let n = self.segments;
        match self.circle {
            Circle::Sgal => UnitCircle::Doubles(
                (0..n)
                    .map(|j| cos_sin(2.0 * std::f64::consts::PI * j as f64 / n as f64))
                    .collect(),
            ),
            Circle::Rational => {
                let d = BigInt::from(CIRCLE_DENOMINATOR);
                UnitCircle::Rational(
                    rational_polygon(n)
                        .into_iter()
                        .map(|[x, y]| {
                            [
                                BigRational::new(x.into(), d.clone()),
                                BigRational::new(y.into(), d.clone()),
                            ]
                        })
                        .collect(),
                )
            }
        }
    }

    /// A pin of the stick `(b₀, c₀)` of family `f` centred at `a = centre/10`.
    fn pin(
        &self,
        f: usize,
        name: String,
        b0: i64,
        c0: i64,
        centre: i64,
        circle: &UnitCircle,
    ) -> PieceInput {
        let n = self.segments;
        // the base on the stick's face, the tip 0.4 away, and the mirror sign
        let (base, tip, sign) = if b0 == 1 {
            (int(2), tenths(24), 1)
        } else {
            (int(b0), tenths(10 * b0 - 4), -1)
        };
        // (a, c) of vertex j
        let ac: Vec<[BigRational; 2]> = match circle {
            UnitCircle::Doubles(cs) => {
                let (a0, c) = (centre as f64 / 10.0, c0 as f64 + 0.5);
                cs.iter()
                    .map(|&(cos, sin)| {
                        [
                            round_significant(a0 + (sign as f64 * 0.3) * cos, SGAL_DIGITS),
                            round_significant(c + 0.3 * sin, SGAL_DIGITS),
                        ]
                    })
                    .collect()
            }
            UnitCircle::Rational(xy) => {
                let (a0, c) = (tenths(centre), tenths(10 * c0 + 5));
                let r = tenths(3);
                xy.iter()
                    .map(|[x, y]| [&a0 + &r * x * int(sign), &c + &r * y])
                    .collect()
            }
        };
        let mut vertices: Vec<RatPoint3> = Vec::with_capacity(2 * n);
        for b in [&base, &tip] {
            for [a, c] in &ac {
                vertices.push(global(f, [a.clone(), b.clone(), c.clone()]));
            }
        }
        let mut faces: Vec<Vec<usize>> = (0..n)
            .map(|j| {
                let k = (j + 1) % n;
                vec![k, j, n + j, n + k]
            })
            .collect();
        faces.push((0..n).collect());
        faces.push((n..2 * n).rev().collect());
        PieceInput {
            name,
            vertices,
            faces,
        }
    }
}

/// The unit circle's vertices of one maze.
enum UnitCircle {
    Doubles(Vec<(f64, f64)>),
    Rational(Vec<[BigRational; 2]>),
}

/// The stick `(b₀, c₀)` of family `f`, part `i`: the box `[0, 7] × [b₀, b₀+1] × [c₀, c₀+1]`
/// in the local frame, corners and faces in the SGAL files' order.
fn stick(f: usize, i: usize, b0: i64, c0: i64) -> PieceInput {
    const CORNERS: [[usize; 3]; 8] = [
        [0, 0, 0],
        [1, 0, 0],
        [1, 1, 0],
        [0, 1, 0],
        [0, 0, 1],
        [1, 0, 1],
        [1, 1, 1],
        [0, 1, 1],
    ];
    const FACES: [[usize; 4]; 6] = [
        [3, 2, 1, 0],
        [4, 5, 6, 7],
        [0, 1, 5, 4],
        [1, 2, 6, 5],
        [0, 4, 7, 3],
        [2, 3, 7, 6],
    ];
    let range = [[0, 7], [b0, b0 + 1], [c0, c0 + 1]];
    PieceInput {
        name: format!("PART_{i}_0"),
        vertices: CORNERS
            .iter()
            .map(|k| global(f, [0, 1, 2].map(|t| int(range[t][k[t]]))))
            .collect(),
        faces: FACES.iter().map(|q| q.to_vec()).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom3::Assembly3;
    use num_traits::Signed;

    #[test]
    fn segments_are_bounded() {
        for n in [0, 1, 2, MAX_SEGMENTS + 1, usize::MAX] {
            assert_eq!(
                StickMaze::new(n, false, Circle::Sgal),
                Err(SticksError::Segments(n))
            );
        }
        let e = SticksError::Segments(2).to_string();
        assert!(e.contains("--segments") && e.contains("256"), "{e}");
    }

    /// Valid (convex pieces as declared, interiors disjoint) for small and odd N, both
    /// circles, both variants; the counts as documented.
    #[test]
    fn generated_mazes_are_valid_assemblies() {
        for n in [3, 5, 6, 7, 12] {
            for interlocked in [false, true] {
                for circle in [Circle::Sgal, Circle::Rational] {
                    let maze = StickMaze::new(n, interlocked, circle).unwrap();
                    let parts = maze.parts();
                    let v: usize = parts
                        .iter()
                        .flat_map(|p| &p.pieces)
                        .map(|k| k.vertices.len())
                        .sum();
                    assert_eq!(v, maze.vertices());
                    let asm = Assembly3::new(None, parts)
                        .unwrap_or_else(|e| panic!("{}: {e}", maze.name()));
                    assert_eq!(asm.parts.len(), 18);
                }
            }
        }
    }

    /// For N = 4 both circles give the same numbers: the vertices at 0, π/2, π, 3π/2 are
    /// exact decimals after SGAL's rounding, and exact lattice points of the rational circle.
    #[test]
    fn the_two_circles_agree_on_the_square() {
        let maze = |circle| StickMaze::new(4, true, circle).unwrap().parts();
        assert_eq!(maze(Circle::Sgal), maze(Circle::Rational));
        // and differ, by less than 10^−4, from N = 8 on
        let (a, b) = (
            StickMaze::new(8, true, Circle::Sgal).unwrap().parts(),
            StickMaze::new(8, true, Circle::Rational).unwrap().parts(),
        );
        assert_ne!(a, b);
        let close = |x: &BigRational, y: &BigRational| {
            (x - y).abs() < BigRational::new(1.into(), 10_000.into())
        };
        for (p, q) in a.iter().zip(&b) {
            for (k, l) in p.pieces.iter().zip(&q.pieces) {
                assert_eq!(k.faces, l.faces);
                for (u, v) in k.vertices.iter().zip(&l.vertices) {
                    assert!((0..3).all(|t| close(&u[t], &v[t])), "{u:?} {v:?}");
                }
            }
        }
    }

    /// The rational pins are on their circles exactly; SGAL's are off by at most 10^−14.
    #[test]
    fn pin_vertices_are_on_their_circles() {
        for (circle, bound) in [
            (Circle::Rational, BigRational::from_integer(0.into())),
            (
                Circle::Sgal,
                BigRational::new(1.into(), BigInt::from(10).pow(14)),
            ),
        ] {
            let parts = StickMaze::new(16, true, circle).unwrap().parts();
            let pin = &parts[1].pieces[2]; // centre (a, c) = (0.7, 2.5), axis y
            let r2 = tenths(3) * tenths(3);
            for v in &pin.vertices {
                let (da, dc) = (&v[0] - tenths(7), &v[2] - tenths(25));
                let off = (&da * &da + &dc * &dc - &r2).abs();
                assert!(off <= bound, "{circle:?}: {v:?}");
            }
        }
    }
}
