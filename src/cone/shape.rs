//! The ten shapes of polyhedral convex cones in R³ (Table 4 of Homem de Mello &
//! Sanderson, Appendix I) and their representations.
//!
//! A [`Cone`] stores what procedure INTER needs and no more; the minimal
//! tangent and point representations (Definitions 5–9) and the paper's
//! computer representation (Figure 18) are derived from it on demand.

use crate::exact::num::Int;
use crate::exact::num::vec::{
    V3, cross, dot_sign, is_zero, neg, orient, perp_basis, primitive, to_big,
};
use num_bigint::BigInt;
use std::fmt;

/// The shape of a polyhedral convex cone in R³ (Table 4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shape {
    /// All of R³.
    Space,
    /// One closed side of a plane through the origin.
    Halfspace,
    /// The intersection of two halfspaces whose planes are not parallel (a dihedral wedge).
    Quadrant,
    /// A pointed cone with three or more facets (no plane contains it).
    Polygonal,
    /// A plane through the origin.
    Plane,
    /// One closed side of a line within a plane.
    Halfplane,
    /// A pointed two-dimensional wedge within a plane.
    Sector,
    /// A line through the origin.
    Line,
    /// A ray from the origin.
    Halfline,
    /// The origin alone.
    Point,
}

impl Shape {
    /// All ten shapes, in the order of Table 4.
    pub const ALL: [Shape; 10] = [
        Shape::Space,
        Shape::Halfspace,
        Shape::Quadrant,
        Shape::Polygonal,
        Shape::Plane,
        Shape::Halfplane,
        Shape::Sector,
        Shape::Line,
        Shape::Halfline,
        Shape::Point,
    ];

    /// The name used by the paper (`"POLYGONAL"` …).
    pub fn name(self) -> &'static str {
        match self {
            Shape::Space => "SPACE",
            Shape::Halfspace => "HALFSPACE",
            Shape::Quadrant => "QUADRANT",
            Shape::Polygonal => "POLYGONAL",
            Shape::Plane => "PLANE",
            Shape::Halfplane => "HALFPLANE",
            Shape::Sector => "SECTOR",
            Shape::Line => "LINE",
            Shape::Halfline => "HALFLINE",
            Shape::Point => "POINT",
        }
    }

    /// `(dimension of the cone, dimension of its lineality space C ∩ −C)`;
    /// the pair determines the shape.
    pub fn dimensions(self) -> (usize, usize) {
        match self {
            Shape::Space => (3, 3),
            Shape::Halfspace => (3, 2),
            Shape::Quadrant => (3, 1),
            Shape::Polygonal => (3, 0),
            Shape::Plane => (2, 2),
            Shape::Halfplane => (2, 1),
            Shape::Sector => (2, 0),
            Shape::Line => (1, 1),
            Shape::Halfline => (1, 0),
            Shape::Point => (0, 0),
        }
    }

    /// The shape with the given dimensions, if any.
    pub fn from_dimensions(dim: usize, lineality: usize) -> Option<Shape> {
        Shape::ALL
            .into_iter()
            .find(|s| s.dimensions() == (dim, lineality))
    }
}

impl fmt::Display for Shape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A polyhedral convex cone `{x : x·n ≥ 0 for every n of a tangential representation}`.
///
/// Every stored vector is a primitive integer vector. Stored normals (`n`, `m`,
/// `faces`) are input vectors; stored rays (`edges`, `e`, `d`) are cross
/// products of two input vectors — so every predicate INTER evaluates has
/// degree at most 3 in the input coordinates.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Cone<T> {
    /// R³.
    Space,
    /// `{x : n·x ≥ 0}`.
    Halfspace {
        /// The inner normal.
        n: V3<T>,
    },
    /// `{x : n₀·x ≥ 0, n₁·x ≥ 0}`, `n₀ ∦ n₁`.
    Quadrant {
        /// The two inner normals, in the order they were met.
        n: [V3<T>; 2],
    },
    /// A pointed cone with `k ≥ 3` facets, stored cyclically: `edges[i]` is the
    /// ray where `faces[i]` meets `faces[(i+1) % k]` (the order of Section I.5).
    Polygonal {
        /// Inner facet normals (the minimal tangential representation).
        faces: Vec<V3<T>>,
        /// Extreme rays (the minimal point representation).
        edges: Vec<V3<T>>,
    },
    /// `{x : n·x = 0}`.
    Plane {
        /// A normal of the plane.
        n: V3<T>,
    },
    /// `{x : n·x = 0, m·x ≥ 0}`, `m ∦ n`.
    Halfplane {
        /// A normal of the plane.
        n: V3<T>,
        /// The inner normal of the bounding line.
        m: V3<T>,
    },
    /// `{x : n·x = 0, m₀·x ≥ 0, m₁·x ≥ 0}`, pointed, with extreme rays `e₀`
    /// (on `m₀·x = 0`) and `e₁` (on `m₁·x = 0`).
    Sector {
        /// A normal of the plane.
        n: V3<T>,
        /// The inner normals of the two sides.
        m: [V3<T>; 2],
        /// The two extreme rays, `e[i]` on the side of `m[i]`.
        e: [V3<T>; 2],
    },
    /// `{t·d : t ∈ R}`.
    Line {
        /// The direction.
        d: V3<T>,
    },
    /// `{t·d : t ≥ 0}`.
    Halfline {
        /// The direction.
        d: V3<T>,
    },
    /// `{0}`.
    Point,
}

/// The minimal tangential and point representations of a cone (Definitions 8 and 9).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Representations {
    /// The shape.
    pub shape: Shape,
    /// A minimal tangential representation: the cone is `{x : x·t ≥ 0 for every t}`.
    pub tangent: Vec<V3<BigInt>>,
    /// A minimal point representation: the cone is the set of nonnegative combinations.
    pub point: Vec<V3<BigInt>>,
}

fn unit(i: usize) -> V3<BigInt> {
    let mut v = [BigInt::from(0), BigInt::from(0), BigInt::from(0)];
    v[i] = BigInt::from(1);
    v
}

/// Four vectors positively spanning R³: the three axes and `(−1 −1 −1)`.
fn spanning_space() -> Vec<V3<BigInt>> {
    vec![
        unit(0),
        unit(1),
        unit(2),
        [(-1).into(), (-1).into(), (-1).into()],
    ]
}

/// Three vectors positively spanning the plane `n⊥`: `a, b, −(a+b)`.
fn spanning_plane(n: &V3<BigInt>) -> Vec<V3<BigInt>> {
    let (a, b) = perp_basis(n);
    let c = primitive(neg(&[&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]));
    vec![a, b, c]
}

impl<T: Int> Cone<T> {
    /// The shape.
    pub fn shape(&self) -> Shape {
        match self {
            Cone::Space => Shape::Space,
            Cone::Halfspace { .. } => Shape::Halfspace,
            Cone::Quadrant { .. } => Shape::Quadrant,
            Cone::Polygonal { .. } => Shape::Polygonal,
            Cone::Plane { .. } => Shape::Plane,
            Cone::Halfplane { .. } => Shape::Halfplane,
            Cone::Sector { .. } => Shape::Sector,
            Cone::Line { .. } => Shape::Line,
            Cone::Halfline { .. } => Shape::Halfline,
            Cone::Point => Shape::Point,
        }
    }

    /// Whether the cone contains a nonzero vector (a feasible local translation exists).
    pub fn is_nonzero(&self) -> bool {
        !matches!(self, Cone::Point)
    }

    /// The dimension of the cone's linear span (0 to 3).
    pub fn dimension(&self) -> usize {
        self.shape().dimensions().0
    }

    /// The same cone on big integers.
    pub fn to_big(&self) -> Cone<BigInt> {
        match self {
            Cone::Space => Cone::Space,
            Cone::Halfspace { n } => Cone::Halfspace { n: to_big(n) },
            Cone::Quadrant { n } => Cone::Quadrant {
                n: [to_big(&n[0]), to_big(&n[1])],
            },
            Cone::Polygonal { faces, edges } => Cone::Polygonal {
                faces: faces.iter().map(to_big).collect(),
                edges: edges.iter().map(to_big).collect(),
            },
            Cone::Plane { n } => Cone::Plane { n: to_big(n) },
            Cone::Halfplane { n, m } => Cone::Halfplane {
                n: to_big(n),
                m: to_big(m),
            },
            Cone::Sector { n, m, e } => Cone::Sector {
                n: to_big(n),
                m: [to_big(&m[0]), to_big(&m[1])],
                e: [to_big(&e[0]), to_big(&e[1])],
            },
            Cone::Line { d } => Cone::Line { d: to_big(d) },
            Cone::Halfline { d } => Cone::Halfline { d: to_big(d) },
            Cone::Point => Cone::Point,
        }
    }

    /// Whether `x` lies in the cone (exact; degree ≤ 3 in the inputs for stored rays).
    pub fn contains(&self, x: &V3<T>) -> bool {
        let nonneg = |n: &V3<T>| !dot_sign(n, x).is_negative();
        let on = |n: &V3<T>| dot_sign(n, x).is_zero();
        match self {
            Cone::Space => true,
            Cone::Halfspace { n } => nonneg(n),
            Cone::Quadrant { n } => nonneg(&n[0]) && nonneg(&n[1]),
            Cone::Polygonal { faces, .. } => faces.iter().all(nonneg),
            Cone::Plane { n } => on(n),
            Cone::Halfplane { n, m } => on(n) && nonneg(m),
            Cone::Sector { n, m, .. } => on(n) && nonneg(&m[0]) && nonneg(&m[1]),
            Cone::Line { d } => is_zero(&cross(d, x)),
            Cone::Halfline { d } => is_zero(&cross(d, x)) && !dot_sign(d, x).is_negative(),
            Cone::Point => is_zero(x),
        }
    }
}

impl Cone<BigInt> {
    /// The minimal tangential and point representations (Definitions 8, 9).
    ///
    /// Sizes: a cone with lineality space of dimension `l ≥ 1` whose pointed
    /// quotient has `k` extreme rays needs `k + l + 1` generators, a pointed
    /// cone `k`; the tangential representation is the point representation of
    /// the dual cone. So SPACE 0/4, HALFSPACE 1/4, QUADRANT 2/4, POLYGONAL k/k,
    /// PLANE 2/3, HALFPLANE 3/3, SECTOR 4/2, LINE 3/2, HALFLINE 4/1, POINT 4/0
    /// (tangent/point). Every vector is a primitive integer vector.
    pub fn representations(&self) -> Representations {
        let shape = self.shape();
        let (tangent, point) = match self {
            Cone::Space => (vec![], spanning_space()),
            Cone::Halfspace { n } => {
                let mut p = vec![n.clone()];
                p.extend(spanning_plane(n));
                (vec![n.clone()], p)
            }
            Cone::Quadrant { n } => {
                let l = primitive(cross(&n[0], &n[1]));
                let e0 = orient(primitive(cross(&n[0], &l)), &n[1]);
                let e1 = orient(primitive(cross(&n[1], &l)), &n[0]);
                (n.to_vec(), vec![e0, e1, l.clone(), neg(&l)])
            }
            Cone::Polygonal { faces, edges } => (faces.clone(), edges.clone()),
            Cone::Plane { n } => (vec![n.clone(), neg(n)], spanning_plane(n)),
            Cone::Halfplane { n, m } => {
                let d = primitive(cross(n, m));
                let w = orient(primitive(cross(n, &d)), m);
                (
                    vec![m.clone(), n.clone(), neg(n)],
                    vec![w, d.clone(), neg(&d)],
                )
            }
            Cone::Sector { n, m, e } => (
                vec![m[0].clone(), m[1].clone(), n.clone(), neg(n)],
                e.to_vec(),
            ),
            Cone::Line { d } => (spanning_plane(d), vec![d.clone(), neg(d)]),
            Cone::Halfline { d } => {
                let mut t = vec![d.clone()];
                t.extend(spanning_plane(d));
                (t, vec![d.clone()])
            }
            Cone::Point => (spanning_space(), vec![]),
        };
        Representations {
            shape,
            tangent,
            point,
        }
    }

    /// The computer representation of Figure 18, written as the text of
    /// Section I.5 writes it (the parentheses around a pair of vectors or of
    /// two lists dropped): `(HALFSPACE (1 0 0))`, `(QUADRANT (1 0 0) (0 0 1))`,
    /// `(POLYGONAL ((1 0 0) (0 -2 1) (0 2 1)) ((0 1 2) (1 0 0) (0 -1 2)))`.
    pub fn paper_form(&self) -> String {
        let v = |x: &V3<BigInt>| format!("({} {} {})", x[0], x[1], x[2]);
        let list =
            |xs: &[V3<BigInt>]| format!("({})", xs.iter().map(v).collect::<Vec<_>>().join(" "));
        match self {
            Cone::Space => "(SPACE)".into(),
            Cone::Halfspace { n } => format!("(HALFSPACE {})", v(n)),
            Cone::Quadrant { n } => format!("(QUADRANT {} {})", v(&n[0]), v(&n[1])),
            Cone::Polygonal { faces, edges } => {
                format!("(POLYGONAL {} {})", list(faces), list(edges))
            }
            Cone::Plane { n } => format!("(PLANE {})", v(n)),
            Cone::Halfplane { n, m } => format!("(HALFPLANE {} {})", v(n), v(m)),
            Cone::Sector { e, .. } => format!("(SECTOR {} {})", v(&e[0]), v(&e[1])),
            Cone::Line { d } => format!("(LINE {})", v(d)),
            Cone::Halfline { d } => format!("(HALFLINE {})", v(d)),
            Cone::Point => "(POINT)".into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shapes_are_determined_by_dimensions() {
        for s in Shape::ALL {
            let (d, l) = s.dimensions();
            assert_eq!(Shape::from_dimensions(d, l), Some(s));
        }
        assert_eq!(Shape::from_dimensions(1, 2), None);
    }

    #[test]
    fn representation_sizes() {
        let b = |x: [i64; 3]| x.map(BigInt::from);
        let cases: Vec<(Cone<BigInt>, usize, usize)> = vec![
            (Cone::Space, 0, 4),
            (Cone::Halfspace { n: b([0, 0, 1]) }, 1, 4),
            (
                Cone::Quadrant {
                    n: [b([1, 0, 0]), b([0, 0, 1])],
                },
                2,
                4,
            ),
            (Cone::Plane { n: b([0, 0, 1]) }, 2, 3),
            (
                Cone::Halfplane {
                    n: b([0, 0, 1]),
                    m: b([1, 0, 0]),
                },
                3,
                3,
            ),
            (Cone::Line { d: b([0, 1, 0]) }, 3, 2),
            (Cone::Halfline { d: b([0, 1, 0]) }, 4, 1),
            (Cone::Point, 4, 0),
        ];
        for (c, t, p) in cases {
            let r = c.representations();
            assert_eq!((r.tangent.len(), r.point.len()), (t, p), "{}", c.shape());
            for x in &r.point {
                assert!(c.contains(x), "{}: {:?}", c.shape(), x);
            }
        }
    }
}
