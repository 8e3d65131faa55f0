//! Procedure INTER (Figure 21, completed for every shape): the intersection of
//! a cone with the halfspace `{x : x·v ≥ 0}`.
//!
//! Homem de Mello & Sanderson, Appendix I.4. Figure 21 gives the cases SPACE
//! and HALFSPACE and states that the others "are not difficult to infer"; this
//! file infers them, exactly, following the state diagram of Figure 20.

use super::shape::Cone;
use crate::exact::Sign;
use crate::exact::num::Int;
use crate::exact::num::vec::{
    V3, cross, dot_sign, is_zero, neg, orient, parallel, primitive, triple_sign,
};

/// The sign of the coefficient `c` in `c·ℓ = w` for `w` known to be parallel to
/// the nonzero `ℓ`: read on a coordinate where `ℓ` is nonzero (degree of `w`, no product).
fn ratio_sign<T: Int>(w: &V3<T>, l: &V3<T>) -> Sign {
    let k = (0..3)
        .find(|&k| !l[k].sign().is_zero())
        .expect("ratio_sign: ℓ is nonzero");
    w[k].sign() * l[k].sign()
}

/// `C ∩ {x : x·v ≥ 0}` (procedure INTER).
///
/// Arguments: a cone `c` and a primitive integer vector `v` (a zero `v` is no
/// constraint and returns `c`). Returns the intersection in its shape's
/// representation; every new ray is a cross product of two input vectors, so
/// the degree bound of [`CONE_I128_BITS`](crate::exact::num::bounds::CONE_I128_BITS) holds through any number of calls.
///
/// Complexity: O(1) for every shape but POLYGONAL, O(k) for a polygonal cone
/// with `k` facets.
///
/// ```
/// use apart::cone::{Cone, inter, Shape};
/// let c: Cone<i128> = inter(&Cone::Space, &[1, 0, 0]);
/// let c = inter(&c, &[0, 0, 1]);
/// assert_eq!(c.shape(), Shape::Quadrant);
/// assert_eq!(inter(&c, &[-1, 0, 0]).shape(), Shape::Halfplane);
/// ```
pub fn inter<T: Int>(c: &Cone<T>, v: &V3<T>) -> Cone<T> {
    if is_zero(v) {
        return c.clone();
    }
    match c {
        Cone::Space => Cone::Halfspace { n: v.clone() },
        Cone::Halfspace { n } => {
            if parallel(n, v) {
                if dot_sign(n, v).is_positive() {
                    c.clone()
                } else {
                    Cone::Plane { n: n.clone() }
                }
            } else {
                Cone::Quadrant {
                    n: [n.clone(), v.clone()],
                }
            }
        }
        Cone::Quadrant { n } => inter_quadrant(&n[0], &n[1], v, c),
        Cone::Polygonal { faces, edges } => inter_polygonal(faces, edges, v, c),
        Cone::Plane { n } => {
            if parallel(n, v) {
                c.clone()
            } else {
                Cone::Halfplane {
                    n: n.clone(),
                    m: v.clone(),
                }
            }
        }
        Cone::Halfplane { n, m } => {
            if parallel(n, v) {
                return c.clone();
            }
            if triple_sign(n, m, v).is_zero() {
                // v = αn + βm with β ≠ 0: β·(n×m) = n×v.
                let d = cross(n, m);
                match ratio_sign(&cross(n, v), &d) {
                    Sign::Positive => c.clone(),
                    _ => Cone::Line { d: primitive(d) },
                }
            } else {
                let em = orient(primitive(cross(n, m)), v);
                let ev = orient(primitive(cross(n, v)), m);
                Cone::Sector {
                    n: n.clone(),
                    m: [m.clone(), v.clone()],
                    e: [em, ev],
                }
            }
        }
        Cone::Sector { n, m, e } => {
            let s0 = dot_sign(&e[0], v);
            let s1 = dot_sign(&e[1], v);
            match (s0, s1) {
                (a, b) if !a.is_negative() && !b.is_negative() => c.clone(),
                (Sign::Negative, Sign::Negative) => Cone::Point,
                (Sign::Zero, Sign::Negative) => Cone::Halfline { d: e[0].clone() },
                (Sign::Negative, Sign::Zero) => Cone::Halfline { d: e[1].clone() },
                (Sign::Positive, _) => {
                    let p = orient(primitive(cross(n, v)), &m[0]);
                    Cone::Sector {
                        n: n.clone(),
                        m: [m[0].clone(), v.clone()],
                        e: [e[0].clone(), p],
                    }
                }
                _ => {
                    let p = orient(primitive(cross(n, v)), &m[1]);
                    Cone::Sector {
                        n: n.clone(),
                        m: [v.clone(), m[1].clone()],
                        e: [p, e[1].clone()],
                    }
                }
            }
        }
        Cone::Line { d } => match dot_sign(d, v) {
            Sign::Zero => c.clone(),
            Sign::Positive => Cone::Halfline { d: d.clone() },
            Sign::Negative => Cone::Halfline { d: neg(d) },
        },
        Cone::Halfline { d } => {
            if dot_sign(d, v).is_negative() {
                Cone::Point
            } else {
                c.clone()
            }
        }
        Cone::Point => Cone::Point,
    }
}

/// QUADRANT ∩ halfspace.
fn inter_quadrant<T: Int>(n0: &V3<T>, n1: &V3<T>, v: &V3<T>, c: &Cone<T>) -> Cone<T> {
    let l = cross(n0, n1);
    if !dot_sign(&l, v).is_zero() {
        // n0, n1, v independent: a triangular cone, edges in the cyclic order of Section I.5.
        return Cone::Polygonal {
            faces: vec![n0.clone(), n1.clone(), v.clone()],
            edges: vec![
                orient(primitive(l), v),
                orient(primitive(cross(n1, v)), n0),
                orient(primitive(cross(v, n0)), n1),
            ],
        };
    }
    // v = α n0 + β n1: α ℓ = v × n1 and β ℓ = n0 × v.
    let a = ratio_sign(&cross(v, n1), &l);
    let b = ratio_sign(&cross(n0, v), &l);
    match (a, b) {
        (x, y) if !x.is_negative() && !y.is_negative() => c.clone(),
        (Sign::Negative, Sign::Negative) => Cone::Line { d: primitive(l) },
        (Sign::Negative, Sign::Zero) => Cone::Halfplane {
            n: n0.clone(),
            m: n1.clone(),
        },
        (Sign::Zero, Sign::Negative) => Cone::Halfplane {
            n: n1.clone(),
            m: n0.clone(),
        },
        // α > 0 > β: n0 = (v − β n1)/α is redundant.
        (Sign::Positive, _) => Cone::Quadrant {
            n: [n1.clone(), v.clone()],
        },
        // α < 0 < β: n1 is redundant.
        _ => Cone::Quadrant {
            n: [n0.clone(), v.clone()],
        },
    }
}

/// POLYGONAL ∩ halfspace: clip the cyclic sequence of extreme rays.
fn inter_polygonal<T: Int>(faces: &[V3<T>], edges: &[V3<T>], v: &V3<T>, c: &Cone<T>) -> Cone<T> {
    let k = edges.len();
    let s: Vec<Sign> = edges.iter().map(|e| dot_sign(e, v)).collect();
    if s.iter().all(|x| !x.is_negative()) {
        return c.clone();
    }
    if s.iter().all(|x| !x.is_positive()) {
        let zeros: Vec<usize> = (0..k).filter(|&i| s[i].is_zero()).collect();
        return match zeros.len() {
            0 => Cone::Point,
            1 => Cone::Halfline {
                d: edges[zeros[0]].clone(),
            },
            _ => {
                // Two zero rays of a pointed 3-D cone on one supporting plane: adjacent,
                // and the plane is their common facet (v = −λ·faces[i+1]).
                let i = (0..k)
                    .find(|&i| s[i].is_zero() && s[(i + 1) % k].is_zero())
                    .expect("two zero extreme rays on a supporting plane are adjacent");
                Cone::Sector {
                    n: faces[(i + 1) % k].clone(),
                    m: [faces[i].clone(), faces[(i + 2) % k].clone()],
                    e: [edges[i].clone(), edges[(i + 1) % k].clone()],
                }
            }
        };
    }
    // Mixed signs: the nonnegative rays form one cyclic run a..=b.
    let b = (0..k)
        .find(|&i| !s[i].is_negative() && s[(i + 1) % k].is_negative())
        .expect("a run of nonnegative rays ends");
    let a = (0..k)
        .find(|&i| !s[i].is_negative() && s[(i + k - 1) % k].is_negative())
        .expect("a run of nonnegative rays starts");
    // (sort key, face before the ray, ray); face before edges[i] is faces[i].
    let mut items: Vec<(usize, u8, V3<T>, V3<T>)> = Vec::with_capacity(k + 2);
    let mut i = a;
    loop {
        let face = if i == a && s[a].is_zero() {
            v.clone()
        } else {
            faces[i].clone()
        };
        items.push((i, 1, face, edges[i].clone()));
        if i == b {
            break;
        }
        i = (i + 1) % k;
    }
    if s[b].is_positive() {
        // The cut crosses facet faces[b+1] between edges[b] (+) and edges[b+1] (−).
        let f = &faces[(b + 1) % k];
        let p = orient(primitive(cross(f, v)), &faces[b]);
        items.push(((b + 1) % k, 0, f.clone(), p));
    }
    if s[a].is_positive() {
        // The cut crosses facet faces[a] between edges[a−1] (−) and edges[a] (+).
        let f = &faces[a];
        let p = orient(primitive(cross(f, v)), &faces[(a + 1) % k]);
        let j = (a + k - 1) % k;
        // After the exit ray of the same slot, if both fall there.
        items.push((j, 2, v.clone(), p));
    }
    // The new rays take the slots of the rays they replace (the order of Section I.5).
    items.sort_by_key(|x| (x.0, x.1));
    let (faces, edges) = items.into_iter().map(|(_, _, f, e)| (f, e)).unzip();
    let out = Cone::Polygonal { faces, edges };
    debug_assert!(polygonal_invariant(&out));
    out
}

/// `edges[i]` lies on `faces[i]` and `faces[i+1]` and strictly inside every other facet.
pub(crate) fn polygonal_invariant<T: Int>(c: &Cone<T>) -> bool {
    let Cone::Polygonal { faces, edges } = c else {
        return true;
    };
    let k = faces.len();
    k >= 3
        && edges.len() == k
        && (0..k).all(|i| {
            (0..k).all(|j| {
                let s = dot_sign(&edges[i], &faces[j]);
                if j == i || j == (i + 1) % k {
                    s.is_zero()
                } else {
                    s.is_positive()
                }
            })
        })
}
