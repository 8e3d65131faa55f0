//! Exact transforms of the inputs, and how they act on answers.
//!
//! Everything here is exact rational arithmetic (`num_rational::BigRational`), written
//! without the library's own transforms (`families::Placement`, `families::transform_parts`,
//! `families::moved`), so that a mistake on either side shows:
//!
//! - [`Sim2`], [`Sim3`]: similarities `x ↦ M·x + t` with `M = s·R`, `s > 0`, `R` orthogonal
//!   with rational entries — rotations from Pythagorean triples `(a, b, c)` in the plane,
//!   from integer quaternions `q` in space (`R = M(q)/|q|²`), reflections across a line or
//!   plane with a rational normal (`I − 2nnᵀ/|n|²`), uniform scalings and translations by
//!   fractions, and their compositions. Each maps points, directions (reduced to primitive
//!   integer vectors) and twists (the velocity field `v + ω × p` pushed forward; `ω` is a
//!   pseudo-vector, so a reflection negates it);
//! - planar assemblies ([`PartInput`]): the similarity (rings reversed by a reflection so
//!   they stay counter-clockwise), renaming and reordering parts and polygons, rotating and
//!   reversing vertex lists, inserting collinear vertices, cutting a convex polygon along a
//!   chord, replacing a polygon by convex polygons that tile it;
//! - polyhedral assemblies ([`PartInput3`]): the similarity (declared faces reversed by a
//!   reflection), renaming and reordering parts, pieces and vertices, cutting a convex piece
//!   by a plane into two convex pieces, and the JSON and OBJ writers of the round trips.
//!
//! The transforms of contact models are in [`super::contact_transforms`].

use apart::geom2::PartInput;
use apart::geom3::{PartInput3, PieceInput};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use serde_json::{Value, json};

/// An exact rational.
pub type Q = BigRational;

/// The integer `x` as a rational.
pub fn q(x: i64) -> Q {
    Q::from_integer(x.into())
}

/// The fraction `n/d`.
pub fn qf(n: i64, d: i64) -> Q {
    Q::new(n.into(), d.into())
}

/// A rational as the exact string the readers accept (`"p/q"` or `"p"`).
pub fn rat_text(x: &Q) -> String {
    if x.denom().is_one() {
        x.numer().to_string()
    } else {
        format!("{}/{}", x.numer(), x.denom())
    }
}

/// An integer vector divided by the gcd of its entries (zero stays zero).
pub fn primitive(v: &[BigInt]) -> Vec<BigInt> {
    let g = v.iter().fold(BigInt::zero(), |g, x| g.gcd(x));
    if g.is_zero() {
        return v.to_vec();
    }
    v.iter().map(|x| x / &g).collect()
}

/// A rational vector as the primitive integer vector of the same direction.
pub fn primitive_of(v: &[Q]) -> Vec<BigInt> {
    let den = v.iter().fold(BigInt::one(), |d, x| d.lcm(x.denom()));
    let ints: Vec<BigInt> = v.iter().map(|x| x.numer() * (&den / x.denom())).collect();
    primitive(&ints)
}

fn to_q(v: &[BigInt]) -> Vec<Q> {
    v.iter().map(|x| Q::from_integer(x.clone())).collect()
}

/// A similarity of the plane `x ↦ m·x + t`, `m = s·R`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sim2 {
    /// The linear part `s·R`.
    pub m: [[Q; 2]; 2],
    /// The translation.
    pub t: [Q; 2],
    /// Whether `R` is a reflection (`det R = −1`).
    pub reflects: bool,
    /// What it is, for messages.
    pub label: String,
}

impl Sim2 {
    /// The identity.
    pub fn identity() -> Sim2 {
        Sim2 {
            m: [[q(1), q(0)], [q(0), q(1)]],
            t: [q(0), q(0)],
            reflects: false,
            label: "identity".into(),
        }
    }

    /// The rotation with cosine `a/c`, sine `b/c` (`a² + b² = c²` is checked).
    pub fn rotation(a: i64, b: i64, c: i64) -> Sim2 {
        assert!(
            c > 0 && a * a + b * b == c * c,
            "({a}, {b}, {c}) is not Pythagorean"
        );
        Sim2 {
            m: [[qf(a, c), qf(-b, c)], [qf(b, c), qf(a, c)]],
            t: [q(0), q(0)],
            reflects: false,
            label: format!("rotation ({a}/{c}, {b}/{c})"),
        }
    }

    /// The reflection across the line through the origin with direction `(a, b)`.
    pub fn reflection(a: i64, b: i64) -> Sim2 {
        let n = a * a + b * b;
        assert!(n > 0);
        Sim2 {
            m: [
                [qf(a * a - b * b, n), qf(2 * a * b, n)],
                [qf(2 * a * b, n), qf(b * b - a * a, n)],
            ],
            t: [q(0), q(0)],
            reflects: true,
            label: format!("reflection across ({a}, {b})"),
        }
    }

    /// The uniform scaling by `s > 0`.
    pub fn scaling(s: Q) -> Sim2 {
        assert!(s.is_positive());
        Sim2 {
            m: [[s.clone(), q(0)], [q(0), s.clone()]],
            t: [q(0), q(0)],
            reflects: false,
            label: format!("scaling by {}", rat_text(&s)),
        }
    }

    /// The translation by `t`.
    pub fn translation(t: [Q; 2]) -> Sim2 {
        Sim2 {
            label: format!("translation by ({}, {})", rat_text(&t[0]), rat_text(&t[1])),
            t,
            ..Sim2::identity()
        }
    }

    /// `other ∘ self` (first `self`, then `other`).
    pub fn then(&self, other: &Sim2) -> Sim2 {
        let a = &other.m;
        let b = &self.m;
        let m = [0, 1].map(|i| [0, 1].map(|j| &a[i][0] * &b[0][j] + &a[i][1] * &b[1][j]));
        let t = other.apply(&self.t);
        Sim2 {
            m,
            t,
            reflects: self.reflects != other.reflects,
            label: format!("{}, then {}", self.label, other.label),
        }
    }

    /// The inverse map.
    pub fn inverse(&self) -> Sim2 {
        let m = &self.m;
        let det = &m[0][0] * &m[1][1] - &m[0][1] * &m[1][0];
        let inv = [
            [&m[1][1] / &det, -&m[0][1] / &det],
            [-&m[1][0] / &det, &m[0][0] / &det],
        ];
        let t = [0, 1].map(|i| -(&inv[i][0] * &self.t[0] + &inv[i][1] * &self.t[1]));
        Sim2 {
            m: inv,
            t,
            reflects: self.reflects,
            label: format!("inverse of ({})", self.label),
        }
    }

    /// The linear part applied to a vector.
    pub fn linear(&self, v: &[Q]) -> [Q; 2] {
        [0, 1].map(|i| &self.m[i][0] * &v[0] + &self.m[i][1] * &v[1])
    }

    /// The image of a point.
    pub fn apply(&self, p: &[Q]) -> [Q; 2] {
        let l = self.linear(p);
        [&l[0] + &self.t[0], &l[1] + &self.t[1]]
    }

    /// The image of a direction, as a primitive integer vector.
    pub fn direction(&self, d: &[BigInt]) -> [BigInt; 2] {
        let v = primitive_of(&self.linear(&to_q(d)));
        [v[0].clone(), v[1].clone()]
    }

    /// The image of a planar twist `(v_x, v_y, ω)` (the motion of a part relative to
    /// another), as a primitive integer vector: the velocity field `u(p) = v + ω·J·p`
    /// (`J` the quarter turn) pushed forward is `u'(p') = M·u(p)`; since `R·J = det R · J·R`,
    /// `ω' = det R · ω` and `v' = M·v − ω'·J·t`.
    pub fn twist(&self, tw: &[BigInt]) -> Vec<BigInt> {
        let v = to_q(&tw[..2]);
        let w = Q::from_integer(tw[2].clone());
        let w2 = if self.reflects { -w } else { w };
        let mv = self.linear(&v);
        // J t = (−t_y, t_x)
        let vx = &mv[0] + &w2 * &self.t[1];
        let vy = &mv[1] - &w2 * &self.t[0];
        primitive_of(&[vx, vy, w2])
    }

    /// A point of a planar part ring mapped.
    fn ring(&self, r: &[[Q; 2]]) -> Vec<[Q; 2]> {
        let mut out: Vec<[Q; 2]> = r.iter().map(|p| self.apply(p)).collect();
        if self.reflects {
            out.reverse();
        }
        out
    }
}

/// A similarity of space `x ↦ m·x + t`, `m = scale·R`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sim3 {
    /// The linear part `scale·R`.
    pub m: [[Q; 3]; 3],
    /// The translation.
    pub t: [Q; 3],
    /// `s > 0`.
    pub scale: Q,
    /// Whether `R` is a reflection.
    pub reflects: bool,
    /// What it is.
    pub label: String,
}

fn cross_q(a: &[Q], b: &[Q]) -> [Q; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

impl Sim3 {
    /// The identity.
    pub fn identity() -> Sim3 {
        Sim3 {
            m: [0, 1, 2].map(|i| [0, 1, 2].map(|j| q((i == j) as i64))),
            t: [q(0), q(0), q(0)],
            scale: q(1),
            reflects: false,
            label: "identity".into(),
        }
    }

    /// The rotation of the integer quaternion `(a, b, c, d)` (`a` real), `M(q)/|q|²`.
    pub fn quaternion(qu: [i64; 4]) -> Sim3 {
        let [a, b, c, d] = qu;
        let n = a * a + b * b + c * c + d * d;
        assert!(n > 0);
        let e = [
            [
                a * a + b * b - c * c - d * d,
                2 * (b * c - a * d),
                2 * (b * d + a * c),
            ],
            [
                2 * (b * c + a * d),
                a * a - b * b + c * c - d * d,
                2 * (c * d - a * b),
            ],
            [
                2 * (b * d - a * c),
                2 * (c * d + a * b),
                a * a - b * b - c * c + d * d,
            ],
        ];
        Sim3 {
            m: e.map(|r| r.map(|x| qf(x, n))),
            label: format!("rotation of the quaternion {qu:?}"),
            ..Sim3::identity()
        }
    }

    /// The rotation about the z axis with cosine `a/c` and sine `b/c`.
    pub fn about_z(a: i64, b: i64, c: i64) -> Sim3 {
        assert!(c > 0 && a * a + b * b == c * c);
        Sim3 {
            m: [
                [qf(a, c), qf(-b, c), q(0)],
                [qf(b, c), qf(a, c), q(0)],
                [q(0), q(0), q(1)],
            ],
            label: format!("rotation about z by ({a}/{c}, {b}/{c})"),
            ..Sim3::identity()
        }
    }

    /// The reflection across the plane through the origin with normal `n`: `I − 2nnᵀ/|n|²`.
    pub fn reflection(n: [i64; 3]) -> Sim3 {
        let nn = n.iter().map(|x| x * x).sum::<i64>();
        assert!(nn > 0);
        Sim3 {
            m: [0, 1, 2].map(|i| [0, 1, 2].map(|j| qf((i == j) as i64 * nn - 2 * n[i] * n[j], nn))),
            reflects: true,
            label: format!("reflection across the plane ⟂ {n:?}"),
            ..Sim3::identity()
        }
    }

    /// The uniform scaling by `s > 0`.
    pub fn scaling(s: Q) -> Sim3 {
        assert!(s.is_positive());
        Sim3 {
            m: [0, 1, 2].map(|i| [0, 1, 2].map(|j| if i == j { s.clone() } else { q(0) })),
            label: format!("scaling by {}", rat_text(&s)),
            scale: s,
            ..Sim3::identity()
        }
    }

    /// The translation by `t`.
    pub fn translation(t: [Q; 3]) -> Sim3 {
        Sim3 {
            label: format!(
                "translation by ({}, {}, {})",
                rat_text(&t[0]),
                rat_text(&t[1]),
                rat_text(&t[2])
            ),
            t,
            ..Sim3::identity()
        }
    }

    /// `other ∘ self`.
    pub fn then(&self, other: &Sim3) -> Sim3 {
        let a = &other.m;
        let b = &self.m;
        let m =
            [0, 1, 2].map(|i| [0, 1, 2].map(|j| (0..3).map(|k| &a[i][k] * &b[k][j]).sum::<Q>()));
        Sim3 {
            m,
            t: other.apply(&self.t),
            scale: &self.scale * &other.scale,
            reflects: self.reflects != other.reflects,
            label: format!("{}, then {}", self.label, other.label),
        }
    }

    /// The inverse map (`M⁻¹ = Mᵀ/s²`).
    pub fn inverse(&self) -> Sim3 {
        let s2 = &self.scale * &self.scale;
        let inv = [0, 1, 2].map(|i| [0, 1, 2].map(|j| &self.m[j][i] / &s2));
        let t = [0, 1, 2].map(|i| -(0..3).map(|k| &inv[i][k] * &self.t[k]).sum::<Q>());
        Sim3 {
            m: inv,
            t,
            scale: Q::one() / &self.scale,
            reflects: self.reflects,
            label: format!("inverse of ({})", self.label),
        }
    }

    /// The linear part applied to a vector.
    pub fn linear(&self, v: &[Q]) -> [Q; 3] {
        [0, 1, 2].map(|i| (0..3).map(|k| &self.m[i][k] * &v[k]).sum::<Q>())
    }

    /// The image of a point.
    pub fn apply(&self, p: &[Q]) -> [Q; 3] {
        let l = self.linear(p);
        [0, 1, 2].map(|i| &l[i] + &self.t[i])
    }

    /// The image of a direction, primitive.
    pub fn direction(&self, d: &[BigInt]) -> [BigInt; 3] {
        let v = primitive_of(&self.linear(&to_q(d)));
        [v[0].clone(), v[1].clone(), v[2].clone()]
    }

    /// The image of a twist `(v, ω)`, primitive: `u(p) = v + ω × p` pushed forward is
    /// `M·u(p)`; `R(a × b) = det R · (Ra × Rb)` gives `ω' = det R · R·ω`,
    /// `v' = M·v − ω' × t`.
    pub fn twist(&self, tw: &[BigInt]) -> Vec<BigInt> {
        let v = to_q(&tw[..3]);
        let w = to_q(&tw[3..]);
        let rw = self.linear(&w).map(|x| x / &self.scale);
        let w2: [Q; 3] = if self.reflects { rw.map(|x| -x) } else { rw };
        let mv = self.linear(&v);
        let c = cross_q(&w2, &self.t);
        let mut out: Vec<Q> = (0..3).map(|i| &mv[i] - &c[i]).collect();
        out.extend(w2);
        primitive_of(&out)
    }
}

// ---------------------------------------------------------------------------------------
// planar assemblies

/// The parts moved by a similarity; rings reversed by a reflection (counter-clockwise kept).
pub fn sim_parts2(parts: &[PartInput], s: &Sim2) -> Vec<PartInput> {
    parts
        .iter()
        .map(|p| PartInput {
            name: p.name.clone(),
            polygons: p.polygons.iter().map(|r| s.ring(r)).collect(),
        })
        .collect()
}

/// Every vertex list reversed (clockwise: the reader accepts either orientation).
pub fn reverse_rings2(parts: &[PartInput]) -> Vec<PartInput> {
    map_rings2(parts, |_, _, r| r.iter().rev().cloned().collect())
}

/// Ring `k` of part `i` rewritten by `f(i, k, ring)`.
pub fn map_rings2(
    parts: &[PartInput],
    mut f: impl FnMut(usize, usize, &[[Q; 2]]) -> Vec<[Q; 2]>,
) -> Vec<PartInput> {
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| PartInput {
            name: p.name.clone(),
            polygons: p
                .polygons
                .iter()
                .enumerate()
                .map(|(k, r)| f(i, k, r))
                .collect(),
        })
        .collect()
}

/// A vertex list started at its vertex `k` (a cyclic shift).
pub fn rotate_ring<T: Clone>(r: &[T], k: usize) -> Vec<T> {
    let n = r.len();
    (0..n).map(|i| r[(i + k) % n].clone()).collect()
}

/// The point `a + t·(b − a)`.
pub fn lerp2(a: &[Q; 2], b: &[Q; 2], t: &Q) -> [Q; 2] {
    [0, 1].map(|i| &a[i] + t * (&b[i] - &a[i]))
}

/// A ring with the point at parameter `t ∈ (0, 1)` of its edge `e` (from vertex `e` to
/// `e + 1`) inserted: a collinear vertex.
pub fn insert_on_edge(r: &[[Q; 2]], e: usize, t: &Q) -> Vec<[Q; 2]> {
    let n = r.len();
    let p = lerp2(&r[e % n], &r[(e + 1) % n], t);
    let mut out = r.to_vec();
    out.insert(e % n + 1, p);
    out
}

/// Twice the signed area of a ring.
pub fn twice_area(r: &[[Q; 2]]) -> Q {
    let n = r.len();
    (0..n)
        .map(|i| &r[i][0] * &r[(i + 1) % n][1] - &r[(i + 1) % n][0] * &r[i][1])
        .sum()
}

fn orient(a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]) -> Q {
    (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])
}

/// Whether a ring is convex and counter-clockwise (straight vertices allowed).
pub fn is_convex_ccw(r: &[[Q; 2]]) -> bool {
    let n = r.len();
    n >= 3
        && twice_area(r).is_positive()
        && (0..n).all(|i| !orient(&r[i], &r[(i + 1) % n], &r[(i + 2) % n]).is_negative())
}

/// A convex counter-clockwise ring cut along the chord from the point at parameter `s` of
/// edge `i` to the point at parameter `t` of edge `j` (`s, t ∈ [0, 1)`): two convex rings
/// that touch along the chord and tile the ring; `None` when the chord does not cut it into
/// two polygons of positive area.
pub fn cut_convex(r: &[[Q; 2]], i: usize, s: &Q, j: usize, t: &Q) -> Option<[Vec<[Q; 2]>; 2]> {
    let n = r.len();
    let (i, j) = (i % n, j % n);
    if i == j {
        return None;
    }
    let (i, s, j, t) = if i < j { (i, s, j, t) } else { (j, t, i, s) };
    let p = lerp2(&r[i], &r[(i + 1) % n], s);
    let qq = lerp2(&r[j], &r[(j + 1) % n], t);
    let dedup = |v: Vec<[Q; 2]>| -> Vec<[Q; 2]> {
        let mut out: Vec<[Q; 2]> = Vec::new();
        for x in v {
            if out.last() != Some(&x) {
                out.push(x);
            }
        }
        while out.len() > 1 && out.first() == out.last() {
            out.pop();
        }
        out
    };
    let mut a = vec![p.clone()];
    a.extend(r[i + 1..=j].iter().cloned());
    a.push(qq.clone());
    let mut b = vec![qq];
    b.extend(r[j + 1..].iter().cloned());
    b.extend(r[..=i].iter().cloned());
    b.push(p);
    let (a, b) = (dedup(a), dedup(b));
    (a.len() >= 3 && b.len() >= 3 && twice_area(&a).is_positive() && twice_area(&b).is_positive())
        .then_some([a, b])
}

/// Parts renamed by `name(i, old)`.
pub fn rename2(parts: &[PartInput], name: impl Fn(usize, &str) -> String) -> Vec<PartInput> {
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| PartInput {
            name: name(i, &p.name),
            polygons: p.polygons.clone(),
        })
        .collect()
}

/// The parts in the order `order` (a permutation of the indices).
pub fn permute<T: Clone>(v: &[T], order: &[usize]) -> Vec<T> {
    order.iter().map(|&i| v[i].clone()).collect()
}

/// A planar assembly as JSON, numbers as exact strings.
pub fn json2(name: &str, parts: &[PartInput]) -> Value {
    let ring = |r: &Vec<[Q; 2]>| -> Value {
        Value::Array(
            r.iter()
                .map(|p| json!([rat_text(&p[0]), rat_text(&p[1])]))
                .collect(),
        )
    };
    json!({
        "name": name,
        "parts": parts.iter().map(|p| json!({
            "name": p.name,
            "polygons": p.polygons.iter().map(ring).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    })
}

// ---------------------------------------------------------------------------------------
// polyhedral assemblies

/// The parts moved by a similarity (declared faces reversed by a reflection).
pub fn sim_parts3(parts: &[PartInput3], s: &Sim3) -> Vec<PartInput3> {
    map_pieces3(parts, |_, _, piece| {
        vec![PieceInput {
            name: piece.name.clone(),
            vertices: piece.vertices.iter().map(|v| s.apply(v)).collect(),
            faces: if s.reflects {
                piece
                    .faces
                    .iter()
                    .map(|f| f.iter().rev().copied().collect())
                    .collect()
            } else {
                piece.faces.clone()
            },
        }]
    })
}

/// Every piece `k` of part `i` replaced by the pieces `f(i, k, piece)`.
pub fn map_pieces3(
    parts: &[PartInput3],
    mut f: impl FnMut(usize, usize, &PieceInput) -> Vec<PieceInput>,
) -> Vec<PartInput3> {
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| PartInput3 {
            name: p.name.clone(),
            pieces: p
                .pieces
                .iter()
                .enumerate()
                .flat_map(|(k, x)| f(i, k, x))
                .collect(),
        })
        .collect()
}

/// Parts renamed by `name(i, old)`.
pub fn rename3(parts: &[PartInput3], name: impl Fn(usize, &str) -> String) -> Vec<PartInput3> {
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| PartInput3 {
            name: name(i, &p.name),
            pieces: p.pieces.clone(),
        })
        .collect()
}

fn dot3(a: &[Q], b: &[Q]) -> Q {
    (0..3).map(|i| &a[i] * &b[i]).sum()
}

/// A convex piece cut by the plane `h·x = c`, where `c` is the point at parameter
/// `lambda ∈ (0, 1)` between the smallest and the largest value of `h·x` on the piece: the
/// two pieces `h·x ≥ c` and `h·x ≤ c`, each given by its vertices on its side and the points
/// where segments between vertices of both sides cross the plane (every vertex of the cut
/// polytope is one of these; the others lie inside; the readers take the convex hull).
/// `None` when `h` is constant on the piece.
pub fn cut_piece(piece: &PieceInput, h: [i64; 3], lambda: &Q) -> Option<[PieceInput; 2]> {
    let h = h.map(q);
    let vals: Vec<Q> = piece.vertices.iter().map(|v| dot3(&h, v)).collect();
    let lo = vals.iter().min()?.clone();
    let hi = vals.iter().max()?.clone();
    if lo == hi {
        return None;
    }
    let c = &lo + lambda * (&hi - &lo);
    let mut up = Vec::new();
    let mut down = Vec::new();
    for (v, x) in piece.vertices.iter().zip(&vals) {
        if *x >= c {
            up.push(v.clone());
        }
        if *x <= c {
            down.push(v.clone());
        }
    }
    for (a, xa) in piece.vertices.iter().zip(&vals) {
        for (b, xb) in piece.vertices.iter().zip(&vals) {
            if *xa > c && *xb < c {
                let t = (&c - xa) / (xb - xa);
                let p: [Q; 3] = [0, 1, 2].map(|i| &a[i] + &t * (&b[i] - &a[i]));
                if !up.contains(&p) {
                    up.push(p.clone());
                }
                if !down.contains(&p) {
                    down.push(p);
                }
            }
        }
    }
    let piece_named = |suffix: &str, vertices: Vec<[Q; 3]>| PieceInput {
        name: format!("{}{suffix}", piece.name),
        vertices,
        faces: Vec::new(),
    };
    Some([piece_named("+", up), piece_named("-", down)])
}

/// A polyhedral assembly as JSON (`pieces` of `vertices`), numbers as exact strings.
pub fn json3(name: &str, parts: &[PartInput3]) -> Value {
    json!({
        "name": name,
        "parts": parts.iter().map(|p| json!({
            "name": p.name,
            "pieces": p.pieces.iter().map(|piece| json!({
                "name": piece.name,
                "vertices": piece.vertices.iter()
                    .map(|v| json!([rat_text(&v[0]), rat_text(&v[1]), rat_text(&v[2])]))
                    .collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    })
}

/// A validated polyhedral assembly as JSON (its pieces' hull vertices, exact).
pub fn json3_of(asm: &apart::geom3::Assembly3) -> Value {
    let parts: Vec<PartInput3> = asm
        .parts
        .iter()
        .map(|p| PartInput3 {
            name: p.name.clone(),
            pieces: p
                .pieces
                .iter()
                .zip(&p.piece_names)
                .map(|(v, n)| PieceInput {
                    name: n.clone(),
                    vertices: v.iter().map(|x| asm.rational(x)).collect(),
                    faces: Vec::new(),
                })
                .collect(),
        })
        .collect();
    json3(asm.name.as_deref().unwrap_or("assembly"), &parts)
}

/// A polyhedral assembly as OBJ text: `o` per part, `g` per piece, `v` lines with exact
/// fractions, and the declared faces (`f`, 1-based) when a piece has them.
pub fn obj3(parts: &[PartInput3]) -> String {
    let mut s = String::from("# written by the metamorphic tests\n");
    let mut base = 1usize;
    for p in parts {
        s.push_str(&format!("o {}\n", p.name));
        for piece in &p.pieces {
            s.push_str(&format!("g {}\n", piece.name));
            for v in &piece.vertices {
                s.push_str(&format!(
                    "v {} {} {}\n",
                    rat_text(&v[0]),
                    rat_text(&v[1]),
                    rat_text(&v[2])
                ));
            }
            for f in &piece.faces {
                let idx: Vec<String> = f.iter().map(|&k| (base + k).to_string()).collect();
                s.push_str(&format!("f {}\n", idx.join(" ")));
            }
            base += piece.vertices.len();
        }
    }
    s
}
