//! Planar assemblies: named parts made of simple polygons, validated and on one grid.
//!
//! Building an [`Assembly2`] checks everything exactly, once: at least two parts,
//! distinct names, every polygon valid ([`normalize_ring`]), interiors of
//! different parts disjoint (touching along edges or at points is allowed and
//! common). It puts all coordinates on one integer [`Grid`], measures the size
//! bound, and decomposes every polygon into convex pieces. Planners then take
//! the pieces in the coordinates of their kernel ([`Assembly2::pieces_in`]).

use super::blocked::OriginPosition;
use super::clip::{RatPoint, interior_witness};
use super::convex::convex_pieces;
use super::polygon::{P2, PolygonError, normalize_ring};
use super::{blocked_arc, minkowski_difference};
use crate::exact::text::{PartsProblem, check_parts};
use crate::exact::{Grid, Kernel, KernelError, ModelGrid, fits_exact_i64};
use num_bigint::{BigInt, ToBigInt};
use num_rational::BigRational;
use std::fmt;

/// A part as read from a file: a name and one or more vertex rings with exact coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct PartInput {
    /// The part's name (unique in the assembly).
    pub name: String,
    /// Its polygons.
    pub polygons: Vec<Vec<RatPoint>>,
}

/// Why an assembly is invalid. Every variant names the part(s) concerned.
#[derive(Clone, Debug, PartialEq)]
pub enum AssemblyError {
    /// Fewer than two parts.
    TooFewParts(usize),
    /// Two parts have the same name.
    DuplicateName(String),
    /// A part without a name.
    EmptyName(usize),
    /// A part without polygons.
    NoPolygon(String),
    /// A polygon of a part is invalid.
    Polygon {
        /// The part.
        part: String,
        /// Index of the polygon in the part.
        polygon: usize,
        /// The problem.
        error: PolygonError,
    },
    /// The interiors of two parts overlap; `witness` is a point inside both.
    Overlap {
        /// First part.
        a: String,
        /// Second part.
        b: String,
        /// A point in both interiors.
        witness: Box<RatPoint>,
    },
}

impl fmt::Display for AssemblyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use crate::exact::text::number as r;
        use crate::exact::text::quote as q;
        match self {
            AssemblyError::TooFewParts(n) => {
                write!(f, "an assembly needs at least 2 parts, this one has {n}")
            }
            AssemblyError::DuplicateName(n) => write!(f, "two parts are named {}", q(n)),
            AssemblyError::EmptyName(i) => write!(f, "part {i} has an empty name"),
            AssemblyError::NoPolygon(n) => write!(f, "part {} has no polygon", q(n)),
            AssemblyError::Polygon {
                part,
                polygon,
                error,
            } => write!(f, "part {}: polygon {polygon} {error}", q(part)),
            AssemblyError::Overlap { a, b, witness } => write!(
                f,
                "parts {} and {} overlap: the point ({}, {}) is inside both",
                q(a),
                q(b),
                r(&witness[0]),
                r(&witness[1])
            ),
        }
    }
}

impl std::error::Error for AssemblyError {}

/// A validated part: normalised polygons and their convex pieces, in grid coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Part2 {
    /// The part's name.
    pub name: String,
    /// Its polygons, counter-clockwise, without straight vertices (grid integers).
    pub polygons: Vec<Vec<[BigInt; 2]>>,
    /// Its convex pieces, counter-clockwise, without straight vertices (grid integers).
    pub pieces: Vec<Vec<[BigInt; 2]>>,
}

/// A validated planar assembly on one integer grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Assembly2 {
    /// The assembly's name, if the file gives one.
    pub name: Option<String>,
    /// The common grid: a coordinate is its grid integer divided by `grid.denominator`.
    pub grid: Grid,
    /// The parts, in file order.
    pub parts: Vec<Part2>,
    /// Bits of the largest grid coordinate.
    pub max_bits: u64,
}

impl Assembly2 {
    /// Validates and builds an assembly.
    ///
    /// ```
    /// use apart::geom2::{Assembly2, PartInput};
    /// use num_rational::BigRational;
    /// let q = |x: i64, y: i64| [BigRational::from_integer(x.into()), BigRational::from_integer(y.into())];
    /// let a = PartInput { name: "A".into(), polygons: vec![vec![q(0, 0), q(1, 0), q(1, 1), q(0, 1)]] };
    /// let b = PartInput { name: "B".into(), polygons: vec![vec![q(1, 0), q(2, 0), q(2, 1), q(1, 1)]] };
    /// let asm = Assembly2::new(None, vec![a.clone(), b]).unwrap();
    /// assert_eq!(asm.parts.len(), 2);
    /// let c = PartInput { name: "C".into(), polygons: vec![vec![q(0, 0), q(2, 0), q(2, 2)]] };
    /// assert!(Assembly2::new(None, vec![a, c]).is_err()); // overlap
    /// ```
    pub fn new(name: Option<String>, parts: Vec<PartInput>) -> Result<Assembly2, AssemblyError> {
        check_parts(&parts, |p| &p.name, |p| p.polygons.is_empty()).map_err(|e| match e {
            PartsProblem::TooFew(n) => AssemblyError::TooFewParts(n),
            PartsProblem::EmptyName(i) => AssemblyError::EmptyName(i),
            PartsProblem::DuplicateName(n) => AssemblyError::DuplicateName(n.to_string()),
            PartsProblem::NoGeometry(n) => AssemblyError::NoPolygon(n.to_string()),
        })?;
        let ModelGrid { grid, max_bits } = ModelGrid::of(
            parts
                .iter()
                .flat_map(|p| p.polygons.iter().flatten().flatten()),
        );
        let scaled: Vec<Vec<Vec<[BigInt; 2]>>> = parts
            .iter()
            .map(|p| {
                p.polygons
                    .iter()
                    .map(|ring| {
                        ring.iter()
                            .map(|[x, y]| [grid.scale(x), grid.scale(y)])
                            .collect()
                    })
                    .collect()
            })
            .collect();
        let names: Vec<String> = parts.iter().map(|p| p.name.clone()).collect();
        let built =
            crate::with_exact_kernel!(fits_exact_i64(max_bits), build, &names, &scaled, &grid)?;
        Ok(Assembly2 {
            name,
            grid,
            parts: built,
            max_bits,
        })
    }

    /// Whether the grid fits the machine-integer kernel [`Exact`](crate::exact::Exact)
    /// (`|X| < 2^60`, [`fits_exact_i64`]).
    pub fn fits_exact_i64(&self) -> bool {
        fits_exact_i64(self.max_bits)
    }

    /// The names of the parts, in order.
    pub fn names(&self) -> Vec<String> {
        self.parts.iter().map(|p| p.name.clone()).collect()
    }

    /// The index of a part by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.parts.iter().position(|p| p.name == name)
    }

    /// The exact coordinates of a grid point.
    pub fn rational(&self, p: &[BigInt; 2]) -> RatPoint {
        [self.grid.unscale(&p[0]), self.grid.unscale(&p[1])]
    }

    fn convert<K: Kernel>(
        &self,
        rings: impl Fn(&Part2) -> &Vec<Vec<[BigInt; 2]>>,
    ) -> Result<Vec<Vec<Vec<P2<K>>>>, KernelError> {
        self.parts
            .iter()
            .map(|part| {
                rings(part)
                    .iter()
                    .map(|ring| {
                        ring.iter()
                            .map(|p| {
                                let r = self.rational(p);
                                Ok([K::coord(&p[0], &r[0])?, K::coord(&p[1], &r[1])?])
                            })
                            .collect()
                    })
                    .collect()
            })
            .collect()
    }

    /// The convex pieces of every part in the coordinates of kernel `K`
    /// (`[part][piece][vertex]`): grid integers for the exact kernels, the exact
    /// coordinates rounded to `f64` for the float kernels.
    pub fn pieces_in<K: Kernel>(&self) -> Result<Vec<Vec<Vec<P2<K>>>>, KernelError> {
        self.convert::<K>(|p| &p.pieces)
    }

    /// The polygons of every part in the coordinates of kernel `K`.
    pub fn polygons_in<K: Kernel>(&self) -> Result<Vec<Vec<Vec<P2<K>>>>, KernelError> {
        self.convert::<K>(|p| &p.polygons)
    }
}

/// Axis-aligned bounding box in kernel coordinates.
fn bbox<K: Kernel>(pts: &[P2<K>]) -> [K::Coord; 4] {
    let mut b = [
        pts[0][0].clone(),
        pts[0][1].clone(),
        pts[0][0].clone(),
        pts[0][1].clone(),
    ];
    for p in &pts[1..] {
        if K::cmp_coord(&p[0], &b[0]).is_lt() {
            b[0] = p[0].clone();
        }
        if K::cmp_coord(&p[1], &b[1]).is_lt() {
            b[1] = p[1].clone();
        }
        if K::cmp_coord(&p[0], &b[2]).is_gt() {
            b[2] = p[0].clone();
        }
        if K::cmp_coord(&p[1], &b[3]).is_gt() {
            b[3] = p[1].clone();
        }
    }
    b
}

/// Whether the interiors of two boxes meet.
fn boxes_overlap<K: Kernel>(a: &[K::Coord; 4], b: &[K::Coord; 4]) -> bool {
    K::cmp_coord(&a[0], &b[2]).is_lt()
        && K::cmp_coord(&b[0], &a[2]).is_lt()
        && K::cmp_coord(&a[1], &b[3]).is_lt()
        && K::cmp_coord(&b[1], &a[3]).is_lt()
}

fn build<K: Kernel>(
    names: &[String],
    scaled: &[Vec<Vec<[BigInt; 2]>>],
    grid: &Grid,
) -> Result<Vec<Part2>, AssemblyError>
where
    K::Coord: ToBigInt,
{
    let zero = BigRational::from_integer(0.into());
    let mut rings: Vec<Vec<Vec<P2<K>>>> = Vec::with_capacity(scaled.len());
    let mut pieces: Vec<Vec<Vec<P2<K>>>> = Vec::with_capacity(scaled.len());
    for (pi, part) in scaled.iter().enumerate() {
        let mut pr = Vec::new();
        let mut pp = Vec::new();
        for (k, ring) in part.iter().enumerate() {
            let pts: Vec<P2<K>> = ring
                .iter()
                .map(|p| {
                    [
                        K::coord(&p[0], &zero).expect("bound checked"),
                        K::coord(&p[1], &zero).expect("bound checked"),
                    ]
                })
                .collect();
            let err = |error| AssemblyError::Polygon {
                part: names[pi].clone(),
                polygon: k,
                error,
            };
            let norm = normalize_ring::<K>(pts).map_err(err)?;
            let conv = convex_pieces::<K>(&norm)
                .map_err(|e| err(PolygonError::NotTriangulable(e.remaining)))?;
            pp.extend(conv);
            pr.push(norm);
        }
        rings.push(pr);
        pieces.push(pp);
    }
    // interiors of different parts must be disjoint
    let boxes: Vec<Vec<[K::Coord; 4]>> = pieces
        .iter()
        .map(|ps| ps.iter().map(|p| bbox::<K>(p)).collect())
        .collect();
    let part_boxes: Vec<[K::Coord; 4]> = rings
        .iter()
        .map(|rs| bbox::<K>(&rs.iter().flatten().cloned().collect::<Vec<_>>()))
        .collect();
    for i in 0..pieces.len() {
        for j in i + 1..pieces.len() {
            if !boxes_overlap::<K>(&part_boxes[i], &part_boxes[j]) {
                continue;
            }
            for (a, pa) in pieces[i].iter().enumerate() {
                for (b, pb) in pieces[j].iter().enumerate() {
                    if !boxes_overlap::<K>(&boxes[i][a], &boxes[j][b]) {
                        continue;
                    }
                    let m = minkowski_difference::<K>(pb, pa);
                    if blocked_arc::<K>(&m).0 == OriginPosition::Inside {
                        let rat = |poly: &Vec<P2<K>>| -> Vec<RatPoint> {
                            poly.iter()
                                .map(|p| {
                                    [
                                        grid.unscale(
                                            &p[0].to_bigint().expect("an integer coordinate"),
                                        ),
                                        grid.unscale(
                                            &p[1].to_bigint().expect("an integer coordinate"),
                                        ),
                                    ]
                                })
                                .collect()
                        };
                        let witness = interior_witness(&rat(pa), &rat(pb)).expect("interiors meet");
                        return Err(AssemblyError::Overlap {
                            a: names[i].clone(),
                            b: names[j].clone(),
                            witness: Box::new(witness),
                        });
                    }
                }
            }
        }
    }
    let big = |rs: Vec<Vec<P2<K>>>| -> Vec<Vec<[BigInt; 2]>> {
        rs.into_iter()
            .map(|r| {
                r.into_iter()
                    .map(|p| {
                        [
                            p[0].to_bigint().expect("an integer coordinate"),
                            p[1].to_bigint().expect("an integer coordinate"),
                        ]
                    })
                    .collect()
            })
            .collect()
    };
    Ok(names
        .iter()
        .zip(rings.into_iter().zip(pieces))
        .map(|(name, (r, p))| Part2 {
            name: name.clone(),
            polygons: big(r),
            pieces: big(p),
        })
        .collect())
}
