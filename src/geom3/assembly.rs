//! Polyhedral assemblies: named parts made of convex pieces, validated and on one grid.
//!
//! Building an [`Assembly3`] checks, exactly and once: at least two parts with
//! distinct names; every piece a solid (not flat) and, when its faces are
//! declared (OBJ), convex as declared (every declared face planar and a
//! supporting plane of the piece); interiors of different parts disjoint
//! (touching is allowed), with a witness point when they are not. A piece is
//! stored as the vertices of its exact convex hull.

use super::blocked::{OriginPosition3, blocked_region};
use super::hull::{Hull, HullError, P3};
use crate::exact::{
    EXACT_I64_BITS, Exact, ExactBig, Grid, Kernel, Kernel3, Sign, bits, format_rational,
};
use num_bigint::{BigInt, ToBigInt};
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::collections::HashSet;
use std::fmt;

/// A rational point of R³.
pub type RatPoint3 = [BigRational; 3];

/// A convex piece as read: its vertices, and the faces it declares (vertex-index lists into
/// `vertices`), if the format has faces.
#[derive(Clone, Debug, PartialEq)]
pub struct PieceInput {
    /// The piece's name (from the file, or its index).
    pub name: String,
    /// Its vertices.
    pub vertices: Vec<RatPoint3>,
    /// Declared faces (OBJ `f` lines), checked for convexity.
    pub faces: Vec<Vec<usize>>,
}

/// A part as read.
#[derive(Clone, Debug, PartialEq)]
pub struct PartInput3 {
    /// The part's name.
    pub name: String,
    /// Its convex pieces.
    pub pieces: Vec<PieceInput>,
}

/// Why a polyhedral assembly is invalid; every variant names the part (and piece).
#[derive(Clone, Debug, PartialEq)]
pub enum Assembly3Error {
    /// Fewer than two parts.
    TooFewParts(usize),
    /// Two parts with one name.
    DuplicateName(String),
    /// A part without pieces.
    NoPiece(String),
    /// A piece whose vertices are coplanar (or fewer than four).
    Flat {
        /// The part.
        part: String,
        /// The piece.
        piece: String,
    },
    /// A declared face that is not planar, or not a supporting plane of the piece.
    NotConvex {
        /// The part.
        part: String,
        /// The piece.
        piece: String,
        /// What is wrong.
        detail: String,
    },
    /// The interiors of two parts meet; `witness` is inside both.
    Overlap {
        /// First part.
        a: String,
        /// Second part.
        b: String,
        /// A point in both interiors.
        witness: Box<RatPoint3>,
    },
}

impl fmt::Display for Assembly3Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Assembly3Error::TooFewParts(n) => {
                write!(f, "an assembly needs at least 2 parts, this one has {n}")
            }
            Assembly3Error::DuplicateName(n) => write!(f, "two parts are named \"{n}\""),
            Assembly3Error::NoPiece(n) => write!(f, "part \"{n}\" has no convex piece"),
            Assembly3Error::Flat { part, piece } => {
                write!(
                    f,
                    "part \"{part}\": piece \"{piece}\" is flat (its vertices are coplanar or fewer than four)"
                )
            }
            Assembly3Error::NotConvex {
                part,
                piece,
                detail,
            } => {
                write!(
                    f,
                    "part \"{part}\": piece \"{piece}\" is not convex as declared: {detail}"
                )
            }
            Assembly3Error::Overlap { a, b, witness } => write!(
                f,
                "parts \"{a}\" and \"{b}\" overlap: the point ({}, {}, {}) is inside both",
                format_rational(&witness[0]),
                format_rational(&witness[1]),
                format_rational(&witness[2])
            ),
        }
    }
}

impl std::error::Error for Assembly3Error {}

/// A validated part: its convex pieces as hull vertices in grid coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Part3 {
    /// The part's name.
    pub name: String,
    /// The pieces' names.
    pub piece_names: Vec<String>,
    /// The pieces, each the vertices of its convex hull (grid integers).
    pub pieces: Vec<Vec<[BigInt; 3]>>,
}

/// A validated polyhedral assembly on one integer grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Assembly3 {
    /// The assembly's name, if the file gives one.
    pub name: Option<String>,
    /// The common grid.
    pub grid: Grid,
    /// The parts, in file order.
    pub parts: Vec<Part3>,
    /// Bits of the largest grid coordinate.
    pub max_bits: u64,
}

impl Assembly3 {
    /// Validates and builds a polyhedral assembly.
    pub fn new(name: Option<String>, parts: Vec<PartInput3>) -> Result<Assembly3, Assembly3Error> {
        if parts.len() < 2 {
            return Err(Assembly3Error::TooFewParts(parts.len()));
        }
        let mut seen = HashSet::new();
        for p in &parts {
            if !seen.insert(p.name.as_str()) {
                return Err(Assembly3Error::DuplicateName(p.name.clone()));
            }
            if p.pieces.is_empty() {
                return Err(Assembly3Error::NoPiece(p.name.clone()));
            }
        }
        let grid = Grid::common(
            parts
                .iter()
                .flat_map(|p| p.pieces.iter().flat_map(|q| q.vertices.iter().flatten())),
        );
        let max_bits = parts
            .iter()
            .flat_map(|p| p.pieces.iter().flat_map(|q| q.vertices.iter().flatten()))
            .map(|x| bits(&grid.scale(x)))
            .max()
            .unwrap_or(0);
        let built = if max_bits < EXACT_I64_BITS {
            build::<Exact>(&parts, &grid)?
        } else {
            build::<ExactBig>(&parts, &grid)?
        };
        Ok(Assembly3 {
            name,
            grid,
            parts: built,
            max_bits,
        })
    }

    /// Whether the grid fits the machine-integer kernel.
    pub fn fits_exact_i64(&self) -> bool {
        self.max_bits < EXACT_I64_BITS
    }

    /// The names of the parts.
    pub fn names(&self) -> Vec<String> {
        self.parts.iter().map(|p| p.name.clone()).collect()
    }

    /// Total number of convex pieces.
    pub fn piece_count(&self) -> usize {
        self.parts.iter().map(|p| p.pieces.len()).sum()
    }

    /// Total number of piece vertices.
    pub fn vertex_count(&self) -> usize {
        self.parts
            .iter()
            .flat_map(|p| p.pieces.iter())
            .map(|q| q.len())
            .sum()
    }

    /// The exact coordinates of a grid point.
    pub fn rational(&self, p: &[BigInt; 3]) -> RatPoint3 {
        [
            self.grid.unscale(&p[0]),
            self.grid.unscale(&p[1]),
            self.grid.unscale(&p[2]),
        ]
    }

    /// The pieces of every part in kernel coordinates (`[part][piece][vertex]`).
    pub fn pieces_in<K: Kernel>(
        &self,
    ) -> Result<Vec<Vec<Vec<[K::Coord; 3]>>>, crate::exact::KernelError> {
        self.parts
            .iter()
            .map(|part| {
                part.pieces
                    .iter()
                    .map(|piece| {
                        piece
                            .iter()
                            .map(|p| {
                                let r = self.rational(p);
                                Ok([
                                    K::coord(&p[0], &r[0])?,
                                    K::coord(&p[1], &r[1])?,
                                    K::coord(&p[2], &r[2])?,
                                ])
                            })
                            .collect()
                    })
                    .collect()
            })
            .collect()
    }
}

fn bbox<K: Kernel>(pts: &[[K::Coord; 3]]) -> [K::Coord; 6] {
    let mut b = [
        pts[0][0].clone(),
        pts[0][1].clone(),
        pts[0][2].clone(),
        pts[0][0].clone(),
        pts[0][1].clone(),
        pts[0][2].clone(),
    ];
    for p in pts {
        for k in 0..3 {
            if K::cmp_coord(&p[k], &b[k]).is_lt() {
                b[k] = p[k].clone();
            }
            if K::cmp_coord(&p[k], &b[k + 3]).is_gt() {
                b[k + 3] = p[k].clone();
            }
        }
    }
    b
}

fn boxes_overlap<K: Kernel>(a: &[K::Coord; 6], b: &[K::Coord; 6]) -> bool {
    (0..3).all(|k| K::cmp_coord(&a[k], &b[k + 3]).is_lt() && K::cmp_coord(&b[k], &a[k + 3]).is_lt())
}

/// Facet planes `n · x ≤ c` (outward normals, exact rationals) of a convex point set.
fn planes(pts: &[RatPoint3]) -> Vec<([BigRational; 3], BigRational)> {
    let n = pts.len();
    let mut out: Vec<([BigRational; 3], BigRational)> = Vec::new();
    let sub = |a: &RatPoint3, b: &RatPoint3| [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]];
    let dot =
        |a: &[BigRational; 3], b: &[BigRational; 3]| &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2];
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let (u, v) = (sub(&pts[j], &pts[i]), sub(&pts[k], &pts[i]));
                let nrm = [
                    &u[1] * &v[2] - &u[2] * &v[1],
                    &u[2] * &v[0] - &u[0] * &v[2],
                    &u[0] * &v[1] - &u[1] * &v[0],
                ];
                if nrm.iter().all(|x| x.is_zero()) {
                    continue;
                }
                let c = dot(&nrm, &pts[i]);
                let s: Vec<BigRational> = pts.iter().map(|p| dot(&nrm, p) - &c).collect();
                if s.iter().all(|x| !x.is_positive()) {
                    out.push((nrm, c));
                } else if s.iter().all(|x| !x.is_negative()) {
                    out.push(([-&nrm[0], -&nrm[1], -&nrm[2]], -c));
                }
            }
        }
    }
    out
}

/// A point in the interior of two convex point sets' hulls, if their interiors meet:
/// the average of the vertices of the intersection (each the solution of three facet planes).
pub fn interior_witness3(a: &[RatPoint3], b: &[RatPoint3]) -> Option<RatPoint3> {
    let mut pl = planes(a);
    pl.extend(planes(b));
    let dot =
        |a: &[BigRational; 3], b: &[BigRational; 3]| &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2];
    let mut verts: Vec<RatPoint3> = Vec::new();
    let m = pl.len();
    for i in 0..m {
        for j in i + 1..m {
            for k in j + 1..m {
                let (a, b, c) = (&pl[i].0, &pl[j].0, &pl[k].0);
                let det = &a[0] * (&b[1] * &c[2] - &b[2] * &c[1])
                    - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0])
                    + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0]);
                if det.is_zero() {
                    continue;
                }
                // Cramer's rule
                let (p, q, r) = (&pl[i].1, &pl[j].1, &pl[k].1);
                let dx = p * (&b[1] * &c[2] - &b[2] * &c[1]) - &a[1] * (q * &c[2] - &b[2] * r)
                    + &a[2] * (q * &c[1] - &b[1] * r);
                let dy = &a[0] * (q * &c[2] - &b[2] * r) - p * (&b[0] * &c[2] - &b[2] * &c[0])
                    + &a[2] * (&b[0] * r - q * &c[0]);
                let dz = &a[0] * (&b[1] * r - q * &c[1]) - &a[1] * (&b[0] * r - q * &c[0])
                    + p * (&b[0] * &c[1] - &b[1] * &c[0]);
                let x = [&dx / &det, &dy / &det, &dz / &det];
                if pl.iter().all(|(n, c)| dot(n, &x) <= *c) && !verts.contains(&x) {
                    verts.push(x);
                }
            }
        }
    }
    if verts.len() < 4 {
        return None;
    }
    let k = BigRational::from_integer(verts.len().into());
    let avg = |c: usize| verts.iter().map(|v| v[c].clone()).sum::<BigRational>() / &k;
    let w = [avg(0), avg(1), avg(2)];
    // strictly inside both
    if pl.iter().all(|(n, c)| dot(n, &w) < *c) {
        Some(w)
    } else {
        None
    }
}

fn build<K: Kernel3>(parts: &[PartInput3], grid: &Grid) -> Result<Vec<Part3>, Assembly3Error>
where
    K::Coord: ToBigInt,
{
    let zero = BigRational::zero();
    let mut pieces: Vec<Vec<Vec<P3<K>>>> = Vec::new();
    for part in parts {
        let mut pp = Vec::new();
        for piece in &part.pieces {
            let pts: Vec<P3<K>> = piece
                .vertices
                .iter()
                .map(|v| {
                    let s =
                        |x: &BigRational| K::coord(&grid.scale(x), &zero).expect("bound checked");
                    [s(&v[0]), s(&v[1]), s(&v[2])]
                })
                .collect();
            let flat = || Assembly3Error::Flat {
                part: part.name.clone(),
                piece: piece.name.clone(),
            };
            let hull = match Hull::<K>::new(pts.clone()) {
                Ok(h) => h,
                Err(HullError::Flat) | Err(HullError::Inconsistent) => return Err(flat()),
            };
            for (fi, face) in piece.faces.iter().enumerate() {
                let bad = |detail: String| Assembly3Error::NotConvex {
                    part: part.name.clone(),
                    piece: piece.name.clone(),
                    detail,
                };
                if face.len() < 3 || face.iter().any(|&i| i >= pts.len()) {
                    return Err(bad(format!("face {fi} has fewer than 3 valid vertices")));
                }
                // a plane through the face: the first three non-collinear vertices
                let a = &pts[face[0]];
                let mut plane = None;
                'find: for x in 1..face.len() {
                    for y in x + 1..face.len() {
                        let u = K::dir_between(a, &pts[face[x]]);
                        let w = K::dir_between(a, &pts[face[y]]);
                        if !K::is_zero3(&K::cross3(&u, &w)) {
                            plane = Some((face[x], face[y]));
                            break 'find;
                        }
                    }
                }
                let Some((b, c)) = plane else {
                    return Err(bad(format!(
                        "face {fi} is degenerate (its vertices are collinear)"
                    )));
                };
                let (b, c) = (&pts[b], &pts[c]);
                if let Some(&v) = face
                    .iter()
                    .find(|&&v| !K::orient3d(a, b, c, &pts[v]).is_zero())
                {
                    return Err(bad(format!(
                        "face {fi} is not planar (its vertex {v} is off its plane)"
                    )));
                }
                let signs: Vec<Sign> = pts.iter().map(|p| K::orient3d(a, b, c, p)).collect();
                if signs.contains(&Sign::Positive) && signs.contains(&Sign::Negative) {
                    return Err(bad(format!(
                        "the plane of face {fi} has vertices of the piece on both sides"
                    )));
                }
            }
            pp.push(
                hull.vertices
                    .iter()
                    .map(|&i| hull.points[i].clone())
                    .collect::<Vec<_>>(),
            );
        }
        pieces.push(pp);
    }
    let boxes: Vec<Vec<[K::Coord; 6]>> = pieces
        .iter()
        .map(|ps| ps.iter().map(|p| bbox::<K>(p)).collect())
        .collect();
    for i in 0..pieces.len() {
        for j in i + 1..pieces.len() {
            for (a, pa) in pieces[i].iter().enumerate() {
                for (b, pb) in pieces[j].iter().enumerate() {
                    if !boxes_overlap::<K>(&boxes[i][a], &boxes[j][b]) {
                        continue;
                    }
                    if blocked_region::<K>(pb, pa).0 == OriginPosition3::Inside {
                        let rat = |poly: &Vec<P3<K>>| -> Vec<RatPoint3> {
                            poly.iter()
                                .map(|p| {
                                    [
                                        grid.unscale(
                                            &p[0].to_bigint().expect("an integer coordinate"),
                                        ),
                                        grid.unscale(
                                            &p[1].to_bigint().expect("an integer coordinate"),
                                        ),
                                        grid.unscale(
                                            &p[2].to_bigint().expect("an integer coordinate"),
                                        ),
                                    ]
                                })
                                .collect()
                        };
                        let witness =
                            interior_witness3(&rat(pa), &rat(pb)).expect("interiors meet");
                        return Err(Assembly3Error::Overlap {
                            a: parts[i].name.clone(),
                            b: parts[j].name.clone(),
                            witness: Box::new(witness),
                        });
                    }
                }
            }
        }
    }
    Ok(parts
        .iter()
        .zip(pieces)
        .map(|(p, ps)| Part3 {
            name: p.name.clone(),
            piece_names: p.pieces.iter().map(|q| q.name.clone()).collect(),
            pieces: ps
                .into_iter()
                .map(|q| {
                    q.into_iter()
                        .map(|v| {
                            [
                                v[0].to_bigint().expect("an integer coordinate"),
                                v[1].to_bigint().expect("an integer coordinate"),
                                v[2].to_bigint().expect("an integer coordinate"),
                            ]
                        })
                        .collect()
                })
                .collect(),
        })
        .collect())
}
