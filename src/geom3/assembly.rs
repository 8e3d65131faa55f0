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
use crate::exact::text::{PartsProblem, check_parts};
use crate::exact::{Exact, Grid, Kernel, Kernel3, ModelGrid, Sign, fits_exact_i64};
use num_bigint::{BigInt, ToBigInt};
use num_rational::BigRational;
use num_traits::Zero;
use std::fmt;

/// A rational point of R³ (the one rational point type, [`crate::exact::RatPoint`], in three
/// dimensions).
pub type RatPoint3 = crate::exact::RatPoint<3>;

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

/// What is wrong with a declared face of a piece ([`Assembly3Error::NotConvex`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaceProblem {
    /// Fewer than 3 vertices, or a vertex index beyond the piece's vertices.
    TooFewVertices,
    /// All its vertices are collinear.
    Collinear,
    /// A vertex off the plane of the face's first non-collinear vertices.
    NotPlanar {
        /// The vertex (index in the piece's vertices).
        vertex: usize,
    },
    /// Its plane has vertices of the piece on both sides: it is not a supporting plane.
    BothSides,
}

/// Why a polyhedral assembly is invalid; every variant names the part (and piece).
#[derive(Clone, Debug, PartialEq)]
pub enum Assembly3Error {
    /// Fewer than two parts.
    TooFewParts(usize),
    /// Two parts with one name.
    DuplicateName(String),
    /// A part whose name is empty (its index).
    EmptyName(usize),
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
        /// The face (its index in the piece's declared faces).
        face: usize,
        /// What is wrong with it.
        problem: FaceProblem,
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
        use crate::exact::text::quote as q;
        match self {
            Assembly3Error::TooFewParts(n) => {
                write!(f, "an assembly needs at least 2 parts, this one has {n}")
            }
            Assembly3Error::DuplicateName(n) => write!(f, "two parts are named {}", q(n)),
            Assembly3Error::EmptyName(i) => write!(f, "part {i} has an empty name"),
            Assembly3Error::NoPiece(n) => write!(f, "part {} has no convex piece", q(n)),
            Assembly3Error::Flat { part, piece } => {
                write!(
                    f,
                    "part {}: piece {} is flat (its vertices are coplanar or fewer than four)",
                    q(part),
                    q(piece)
                )
            }
            Assembly3Error::NotConvex {
                part,
                piece,
                face,
                problem,
            } => {
                write!(
                    f,
                    "part {}: piece {} is not convex as declared: ",
                    q(part),
                    q(piece)
                )?;
                match problem {
                    FaceProblem::TooFewVertices => {
                        write!(f, "face {face} has fewer than 3 valid vertices")
                    }
                    FaceProblem::Collinear => {
                        write!(f, "face {face} is degenerate (its vertices are collinear)")
                    }
                    FaceProblem::NotPlanar { vertex } => write!(
                        f,
                        "face {face} is not planar (its vertex {vertex} is off its plane)"
                    ),
                    FaceProblem::BothSides => write!(
                        f,
                        "the plane of face {face} has vertices of the piece on both sides"
                    ),
                }
            }
            Assembly3Error::Overlap { a, b, witness } => write!(
                f,
                "parts {} and {} overlap: the point ({}, {}, {}) is inside both",
                q(a),
                q(b),
                crate::exact::text::number(&witness[0]),
                crate::exact::text::number(&witness[1]),
                crate::exact::text::number(&witness[2])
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
        check_parts(&parts, |p| &p.name, |p| p.pieces.is_empty()).map_err(|e| match e {
            PartsProblem::TooFew(n) => Assembly3Error::TooFewParts(n),
            PartsProblem::EmptyName(i) => Assembly3Error::EmptyName(i),
            PartsProblem::DuplicateName(n) => Assembly3Error::DuplicateName(n.to_string()),
            PartsProblem::NoGeometry(n) => Assembly3Error::NoPiece(n.to_string()),
        })?;
        let ModelGrid { grid, max_bits } = ModelGrid::of(
            parts
                .iter()
                .flat_map(|p| p.pieces.iter().flat_map(|q| q.vertices.iter().flatten())),
        );
        let built = crate::with_exact_kernel!(fits_exact_i64(max_bits), build, &parts, &grid)?;
        Ok(Assembly3 {
            name,
            grid,
            parts: built,
            max_bits,
        })
    }

    /// Whether the grid fits the machine-integer kernel [`Exact`](crate::exact::Exact)
    /// ([`fits_exact_i64`]).
    pub fn fits_exact_i64(&self) -> bool {
        fits_exact_i64(self.max_bits)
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

/// Facet planes `n · X ≤ c` (outward integer normals) of the hull of integer points `X`
/// (`None` if the points are flat), on the exact kernel the kernel table picks for their size.
fn facet_planes(pts: &[[BigInt; 3]]) -> Option<Vec<([BigInt; 3], BigInt)>> {
    let max_bits = pts
        .iter()
        .flatten()
        .map(crate::exact::bits)
        .max()
        .unwrap_or(0);
    crate::with_exact_kernel!(fits_exact_i64(max_bits), facet_planes_in, pts)
}

fn facet_planes_in<K: Kernel3>(pts: &[[BigInt; 3]]) -> Option<Vec<([BigInt; 3], BigInt)>> {
    let zero = BigRational::zero();
    let c = |x: &BigInt| K::coord(x, &zero).expect("the kernel table's bound holds");
    let hull = Hull::<K>::new(pts.iter().map(|p| [c(&p[0]), c(&p[1]), c(&p[2])]).collect()).ok()?;
    Some(
        hull.facets
            .iter()
            .map(|f| {
                let n = K::ints3(&hull.normal(f));
                let p = &pts[f.vertices[0]];
                let c = &n[0] * &p[0] + &n[1] * &p[1] + &n[2] * &p[2];
                (n, c)
            })
            .collect(),
    )
}

/// A point in the interior of two convex point sets' hulls, if their interiors meet.
///
/// Method: both point sets on one integer scale `L`, the facet planes `n·X ≤ c` of both
/// hulls (exact incremental hull), then one exact LP ([`crate::exact::lp`]) for
/// `(X, w)` with `n·X − c·w < 0` on every facet and `w > 0`; the witness is `X/(w·L)`.
/// `O(h)` hull work and one LP with `f_a + f_b + 1` rows in R⁴.
///
/// ```
/// use apart::geom3::interior_witness3;
/// use num_rational::BigRational;
/// let q = |x: i64| BigRational::from_integer(x.into());
/// let cube = |o: i64| -> Vec<[BigRational; 3]> {
///     (0..8).map(|i| [q(o + 2 * (i & 1)), q(o + (i & 2)), q(o + (i >> 1 & 2))]).collect()
/// };
/// let w = interior_witness3(&cube(0), &cube(1)).unwrap();
/// assert!(w.iter().all(|x| *x > q(1) && *x < q(2)));
/// assert!(interior_witness3(&cube(0), &cube(2)).is_none()); // they touch at a corner only
/// ```
pub fn interior_witness3(a: &[RatPoint3], b: &[RatPoint3]) -> Option<RatPoint3> {
    use crate::exact::RowSet;
    use crate::exact::lp::{Constraint, LpAnswer, feasible};
    use num_integer::Integer;
    let scale = a
        .iter()
        .chain(b)
        .flatten()
        .fold(BigInt::from(1), |l, x| l.lcm(x.denom()));
    let ints = |pts: &[RatPoint3]| -> Vec<[BigInt; 3]> {
        pts.iter()
            .map(|p| {
                let s = |x: &BigRational| (x * &scale).to_integer();
                [s(&p[0]), s(&p[1]), s(&p[2])]
            })
            .collect()
    };
    let mut planes = facet_planes(&ints(a))?;
    planes.extend(facet_planes(&ints(b))?);
    let mut rows: Vec<Vec<BigInt>> = planes
        .iter()
        .map(|(n, c)| vec![n[0].clone(), n[1].clone(), n[2].clone(), -c])
        .collect();
    let mut pattern = vec![Constraint::Negative; rows.len()];
    rows.push(vec![0.into(), 0.into(), 0.into(), 1.into()]);
    pattern.push(Constraint::Positive);
    let rows = RowSet::from_bigints(4, &rows).ok()?;
    match feasible::<Exact>(&rows, &pattern).ok()? {
        LpAnswer::Feasible { point } => {
            let w = &point[3] * BigRational::from_integer(scale);
            Some([&point[0] / &w, &point[1] / &w, &point[2] / &w])
        }
        LpAnswer::Infeasible { .. } => None,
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
                let bad = |problem: FaceProblem| Assembly3Error::NotConvex {
                    part: part.name.clone(),
                    piece: piece.name.clone(),
                    face: fi,
                    problem,
                };
                if face.len() < 3 || face.iter().any(|&i| i >= pts.len()) {
                    return Err(bad(FaceProblem::TooFewVertices));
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
                    return Err(bad(FaceProblem::Collinear));
                };
                let (b, c) = (&pts[b], &pts[c]);
                if let Some(&v) = face
                    .iter()
                    .find(|&&v| !K::orient3d(a, b, c, &pts[v]).is_zero())
                {
                    return Err(bad(FaceProblem::NotPlanar { vertex: v }));
                }
                let signs: Vec<Sign> = pts.iter().map(|p| K::orient3d(a, b, c, p)).collect();
                if signs.contains(&Sign::Positive) && signs.contains(&Sign::Negative) {
                    return Err(bad(FaceProblem::BothSides));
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
