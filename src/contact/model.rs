//! Contact models: parts, contacts, and the point-plane rows they compile to.
//!
//! A [`ContactModel`] lists the parts of an assembly and its contacts, exactly. Each contact
//! is between two parts `A`, `B` and constrains the twist `dX` of `A` relative to `B`:
//!
//! | contact | allowed motions |
//! |---|---|
//! | [`Contact::Point`] `p`, `n` | `r · dX ≥ 0` for `r = [n, p × n]` (a point of `A` on a face of `B` with outward normal `n`) |
//! | [`Contact::Polygon`] `p_1 … p_k`, `n` | every row `[n, p_i × n]` `≥ 0` (face-face, edge-face or edge-edge contact region; Figure 13) |
//! | [`Contact::AnyOf`] | some alternative holds (a contact that is not convex: vertex against vertex) |
//! | [`Contact::Cylinder`] | only the rotation about the axis and the translation along it (a pin in the plane: the rotation about the point) |
//! | [`Contact::Thread`] | only the screw motion about the axis with the given pitch |
//!
//! In the plane the twist is `(v_x, v_y, ω)` and `r = [n_x, n_y, p_x n_y − p_y n_x]`
//! (Wilson et al. 1995, Section 6). Cylinders and threads are the paper's non-planar
//! contacts; besides their rows (the annihilator of the allowed motions, as equalities) they
//! *suggest* their motion ([`Suggestion`]): the planner tries it first as a witness.
//!
//! [`ContactModel::rows`] compiles the model to [`ContactRows`]: exact rows in the twist space
//! (R³ or R⁶) and one [`PairConstraint`] per contact, oriented from the lower part index to
//! the higher. Complexity: `O(total points · d)` rational operations.

use super::error::{ContactError, ContactProblem, ContactVector};
pub use super::rows::{ContactRows, PairConstraint, Suggestion, TwistCheck};
use crate::exact::text::{NameProblem, check_names};
use crate::exact::{Exact, RowSet, linalg};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

/// An exact vector of R² or R³.
pub type Vector = Vec<BigRational>;

/// One contact of a contact model (part indices into [`ContactModel::parts`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Contact {
    /// A point of `parts[0]` on a face of `parts[1]` whose outward normal is `normal`.
    Point {
        /// `[A, B]`.
        parts: [usize; 2],
        /// The contact point.
        point: Vector,
        /// The outward normal of `B`'s face (any positive length).
        normal: Vector,
    },
    /// A contact region of `parts[0]` against a face of `parts[1]`: the rows at every point
    /// (the vertices of the region; points inside add only redundant rows).
    Polygon {
        /// `[A, B]`.
        parts: [usize; 2],
        /// The vertices of the region, in the plane through the first one perpendicular to
        /// `normal`.
        points: Vec<Vector>,
        /// The outward normal of `B`'s face.
        normal: Vector,
    },
    /// A non-convex contact: allowed when some alternative (a point or polygon contact
    /// between the same two parts, in either order) is.
    AnyOf(Vec<Contact>),
    /// A full cylindrical contact (a shaft in a bearing): the twist of `parts[0]` relative to
    /// `parts[1]` is a rotation about the axis plus a translation along it. In the plane, a pin
    /// joint at `point` (no axis): a rotation about the point.
    Cylinder {
        /// `[A, B]`.
        parts: [usize; 2],
        /// A point of the axis.
        point: Vector,
        /// The axis direction (space only).
        axis: Option<Vector>,
    },
    /// A threaded contact: only the screw motion `ω = t·a`, `v = t·(c × a + h·a)` (space only).
    Thread {
        /// `[A, B]`.
        parts: [usize; 2],
        /// A point `c` of the axis.
        point: Vector,
        /// The axis direction `a`.
        axis: Vector,
        /// The pitch `h`: advance along the axis per radian (lead per turn / 2π), signed
        /// (positive: right-handed about `a`).
        pitch: BigRational,
    },
}

impl Contact {
    /// The two parts (for [`Contact::AnyOf`], those of its first alternative).
    pub fn parts(&self) -> Option<[usize; 2]> {
        match self {
            Contact::Point { parts, .. }
            | Contact::Polygon { parts, .. }
            | Contact::Cylinder { parts, .. }
            | Contact::Thread { parts, .. } => Some(*parts),
            Contact::AnyOf(alts) => alts.first().and_then(Contact::parts),
        }
    }

    /// The alternatives of a contact, nested `any_of` flattened (a convex contact is its own
    /// single alternative).
    pub fn alternatives(&self) -> Vec<&Contact> {
        match self {
            Contact::AnyOf(alts) => alts.iter().flat_map(|a| a.alternatives()).collect(),
            other => vec![other],
        }
    }
}

/// A validated contact model.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactModel {
    /// The model's name, if any.
    pub name: Option<String>,
    /// 2 (planar, twists in R³) or 3 (spatial, twists in R⁶).
    pub dimension: usize,
    /// Part names, distinct and nonempty.
    pub parts: Vec<String>,
    /// The contacts.
    pub contacts: Vec<Contact>,
}

/// The names of the twist coordinates: `vx vy w` in the plane, `vx vy vz wx wy wz` in space.
pub fn twist_names(dimension: usize) -> &'static [&'static str] {
    if dimension == 2 {
        &["vx", "vy", "w"]
    } else {
        &["vx", "vy", "vz", "wx", "wy", "wz"]
    }
}

fn cross(a: &[BigRational], b: &[BigRational]) -> Vector {
    crate::exact::num::vec::cross_rational(a, b).to_vec()
}

/// The row of a point-plane contact: `[n, p × n]` in space, `[n_x, n_y, p_x n_y − p_y n_x]`
/// in the plane, so that `row · dX = n · (v + ω × p)`.
///
/// ```
/// use apart::contact::point_plane_row;
/// use num_rational::BigRational;
/// let q = |x: i64| BigRational::from_integer(x.into());
/// // the point (1, 0, 0) on a face with normal +z: a rotation about -y lifts it
/// let r = point_plane_row(&[q(1), q(0), q(0)], &[q(0), q(0), q(1)]);
/// assert_eq!(r, vec![q(0), q(0), q(1), q(0), q(-1), q(0)]);
/// ```
pub fn point_plane_row(point: &[BigRational], normal: &[BigRational]) -> Vec<BigRational> {
    if point.len() == 2 {
        vec![
            normal[0].clone(),
            normal[1].clone(),
            &point[0] * &normal[1] - &point[1] * &normal[0],
        ]
    } else {
        let mut r = normal.to_vec();
        r.extend(cross(point, normal));
        r
    }
}

fn dot(a: &[BigRational], b: &[BigRational]) -> BigRational {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

impl ContactModel {
    /// Validates a contact model.
    ///
    /// Checks: dimension 2 or 3; at least two parts, names nonempty and distinct; every
    /// contact between two distinct existing parts, vectors of the model's dimension, normals
    /// and axes nonzero, polygon points in the plane through the first point perpendicular to
    /// the normal, `any_of` nonempty with point or polygon alternatives all between the same
    /// two parts, threads only in space.
    ///
    /// ```
    /// use apart::contact::{Contact, ContactError, ContactModel, ContactProblem};
    /// use num_rational::BigRational;
    /// let q = |x: i64| BigRational::from_integer(x.into());
    /// let c = Contact::Point { parts: [0, 1], point: vec![q(0), q(0)], normal: vec![q(0), q(0)] };
    /// let e = ContactModel::new(None, 2, vec!["A".into(), "B".into()], vec![c]).unwrap_err();
    /// assert!(matches!(
    ///     e,
    ///     ContactError::Contact { contact: 0, problem: ContactProblem::ZeroNormal, .. }
    /// ));
    /// ```
    pub fn new(
        name: Option<String>,
        dimension: usize,
        parts: Vec<String>,
        contacts: Vec<Contact>,
    ) -> Result<ContactModel, ContactError> {
        if dimension != 2 && dimension != 3 {
            return Err(ContactError::Dimension { found: dimension });
        }
        if parts.len() < 2 {
            return Err(ContactError::TooFewParts { found: parts.len() });
        }
        check_names(&parts).map_err(|e| match e {
            NameProblem::EmptyName(part) => ContactError::EmptyPartName { part },
            NameProblem::DuplicateName(name) => ContactError::DuplicatePartName {
                name: name.to_string(),
            },
        })?;
        let model = ContactModel {
            name,
            dimension,
            parts,
            contacts,
        };
        for (k, c) in model.contacts.iter().enumerate() {
            model.validate(k, c)?;
        }
        Ok(model)
    }

    fn part_name(&self, i: usize) -> String {
        self.parts
            .get(i)
            .map_or_else(|| format!("#{i}"), |s| s.clone())
    }

    fn pair_names(&self, parts: [usize; 2]) -> [String; 2] {
        [self.part_name(parts[0]), self.part_name(parts[1])]
    }

    fn validate(&self, k: usize, c: &Contact) -> Result<(), ContactError> {
        let d = self.dimension;
        let n = self.parts.len();
        let check_parts = |parts: [usize; 2]| -> Result<(), ContactError> {
            if parts[0] >= n || parts[1] >= n {
                return Err(ContactError::UnknownPart { contact: k });
            }
            if parts[0] == parts[1] {
                return Err(ContactError::SameParts {
                    contact: k,
                    part: self.parts[parts[0]].clone(),
                });
            }
            Ok(())
        };
        let err = |parts: [usize; 2], problem: ContactProblem| ContactError::Contact {
            contact: k,
            parts: self.pair_names(parts),
            problem,
        };
        let check_len = |parts: [usize; 2], vector: ContactVector, v: &[BigRational]| {
            if v.len() == d {
                Ok(())
            } else {
                Err(err(
                    parts,
                    ContactProblem::Length {
                        vector,
                        found: v.len(),
                        dimension: d,
                    },
                ))
            }
        };
        match c {
            Contact::Point {
                parts,
                point,
                normal,
            } => {
                check_parts(*parts)?;
                check_len(*parts, ContactVector::Point, point)?;
                check_len(*parts, ContactVector::Normal, normal)?;
                if normal.iter().all(Zero::is_zero) {
                    return Err(err(*parts, ContactProblem::ZeroNormal));
                }
                Ok(())
            }
            Contact::Polygon {
                parts,
                points,
                normal,
            } => {
                check_parts(*parts)?;
                check_len(*parts, ContactVector::Normal, normal)?;
                if normal.iter().all(Zero::is_zero) {
                    return Err(err(*parts, ContactProblem::ZeroNormal));
                }
                if points.is_empty() {
                    return Err(err(*parts, ContactProblem::NoPolygonVertex));
                }
                for (i, p) in points.iter().enumerate() {
                    check_len(*parts, ContactVector::PolygonVertex(i), p)?;
                }
                let h = dot(normal, &points[0]);
                for (i, p) in points.iter().enumerate().skip(1) {
                    if dot(normal, p) != h {
                        return Err(err(
                            *parts,
                            ContactProblem::NotInPlane {
                                vertex: i,
                                point: p.clone(),
                                normal: normal.clone(),
                            },
                        ));
                    }
                }
                Ok(())
            }
            Contact::AnyOf(_) => {
                let alts = c.alternatives();
                if alts.is_empty() {
                    return Err(ContactError::EmptyAnyOf { contact: k });
                }
                let first = alts[0]
                    .parts()
                    .ok_or(ContactError::EmptyAnyOf { contact: k })?;
                for (i, a) in alts.iter().enumerate() {
                    match a {
                        Contact::Point { .. } | Contact::Polygon { .. } => {}
                        _ => {
                            return Err(ContactError::AlternativeKind {
                                contact: k,
                                alternative: i,
                            });
                        }
                    }
                    self.validate(k, a)?;
                    let p = a.parts().expect("point or polygon");
                    let same = (p[0] == first[0] && p[1] == first[1])
                        || (p[0] == first[1] && p[1] == first[0]);
                    if !same {
                        return Err(ContactError::AlternativeParts {
                            contact: k,
                            alternative: i,
                            parts: self.pair_names(p),
                            first: self.pair_names(first),
                        });
                    }
                }
                Ok(())
            }
            Contact::Cylinder { parts, point, axis } => {
                check_parts(*parts)?;
                check_len(*parts, ContactVector::Point, point)?;
                match (d, axis) {
                    (2, None) => Ok(()),
                    (2, Some(_)) => Err(err(*parts, ContactProblem::PinWithAxis)),
                    (_, None) => Err(err(*parts, ContactProblem::CylinderWithoutAxis)),
                    (_, Some(a)) => {
                        check_len(*parts, ContactVector::Axis, a)?;
                        if a.iter().all(Zero::is_zero) {
                            return Err(err(*parts, ContactProblem::ZeroAxis));
                        }
                        Ok(())
                    }
                }
            }
            Contact::Thread {
                parts, point, axis, ..
            } => {
                check_parts(*parts)?;
                if d != 3 {
                    return Err(err(*parts, ContactProblem::PlanarThread));
                }
                check_len(*parts, ContactVector::Point, point)?;
                check_len(*parts, ContactVector::Axis, axis)?;
                if axis.iter().all(Zero::is_zero) {
                    return Err(err(*parts, ContactProblem::ZeroAxis));
                }
                Ok(())
            }
        }
    }

    /// The dimension of the twist space: 3 in the plane, 6 in space.
    pub fn twist_dimension(&self) -> usize {
        if self.dimension == 2 { 3 } else { 6 }
    }

    /// The index of a part by name.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.parts.iter().position(|p| p == name)
    }

    /// Number of point-plane rows the model compiles to (cylinders and threads count their
    /// equality rows twice, once per sign).
    pub fn row_count(&self) -> usize {
        self.rows().rows.len()
    }

    /// Compiles the model to rows of the twist space (see the module documentation).
    ///
    /// ```
    /// use apart::contact::{Contact, ContactModel};
    /// use num_rational::BigRational;
    /// let q = |x: i64| BigRational::from_integer(x.into());
    /// // a block (part 1) on a table (part 0): its bottom square on the table's top face;
    /// // written as the table's points on the block's face (normal -z), the rows are
    /// // negated to orient the constraint from part 0 to part 1
    /// let sq = vec![vec![q(0), q(0), q(0)], vec![q(1), q(0), q(0)], vec![q(1), q(1), q(0)], vec![q(0), q(1), q(0)]];
    /// let c = Contact::Polygon { parts: [0, 1], points: sq, normal: vec![q(0), q(0), q(-1)] };
    /// let m = ContactModel::new(None, 3, vec!["table".into(), "block".into()], vec![c]).unwrap();
    /// let rows = m.rows();
    /// assert_eq!(rows.rows.len(), 4);
    /// assert_eq!(rows.constraints[0].parts, [0, 1]);
    /// assert_eq!(rows.rows.rational(0), &[q(0), q(0), q(-1), q(0), q(0), q(0)]);
    /// ```
    pub fn rows(&self) -> ContactRows {
        let td = self.twist_dimension();
        let mut rows: Vec<Vec<BigRational>> = Vec::new();
        let mut row_contact = Vec::new();
        let mut constraints = Vec::with_capacity(self.contacts.len());
        let mut suggestions = Vec::new();
        for (k, c) in self.contacts.iter().enumerate() {
            let cp = c.parts().expect("validated");
            let pair = [cp[0].min(cp[1]), cp[0].max(cp[1])];
            let mut push = |r: Vec<BigRational>, rows: &mut Vec<Vec<BigRational>>| {
                rows.push(r);
                row_contact.push(k);
                rows.len() - 1
            };
            let mut alternatives = Vec::new();
            match c {
                Contact::Cylinder { .. } | Contact::Thread { .. } => {
                    let (motion, name) = self.allowed_motion(c);
                    let basis = linalg::null_space::<Exact>(
                        &RowSet::new(td, motion.clone()).expect("twist vectors"),
                    )
                    .expect("the exact kernel represents every row");
                    let mut alt = Vec::new();
                    for r in basis {
                        let neg: Vec<BigRational> = r.iter().map(|x| -x).collect();
                        alt.push(push(r, &mut rows));
                        alt.push(push(neg, &mut rows));
                    }
                    alternatives.push(alt);
                    let sense = if cp[0] < cp[1] { 1 } else { -1 };
                    let t = &motion[motion.len() - 1];
                    suggestions.push(Suggestion {
                        contact: k,
                        parts: pair,
                        twist: primitive_ints(
                            &t.iter()
                                .map(|x| x * BigRational::from_integer(sense.into()))
                                .collect::<Vec<_>>(),
                        ),
                        motion: name,
                    });
                }
                _ => {
                    for alt in c.alternatives() {
                        let (parts, points, normal) = match alt {
                            Contact::Point {
                                parts,
                                point,
                                normal,
                            } => (*parts, std::slice::from_ref(point), normal),
                            Contact::Polygon {
                                parts,
                                points,
                                normal,
                            } => (*parts, points.as_slice(), normal),
                            _ => unreachable!("validated: alternatives are points or polygons"),
                        };
                        let flip = parts[0] > parts[1];
                        let ids = points
                            .iter()
                            .map(|p| {
                                let mut r = point_plane_row(p, normal);
                                if flip {
                                    r.iter_mut().for_each(|x| *x = -&*x);
                                }
                                push(r, &mut rows)
                            })
                            .collect();
                        alternatives.push(ids);
                    }
                }
            }
            constraints.push(PairConstraint {
                parts: pair,
                alternatives,
                contact: k,
            });
        }
        ContactRows {
            dimension: self.dimension,
            parts: self.parts.clone(),
            rows: RowSet::new(td, rows).expect("rows of the twist dimension"),
            row_contact,
            constraints,
            suggestions,
        }
    }

    /// A basis of the motions a cylinder or thread allows (the last vector is the suggested
    /// one), as twists of `parts[0]` relative to `parts[1]`.
    fn allowed_motion(&self, c: &Contact) -> (Vec<Vec<BigRational>>, &'static str) {
        let zero = BigRational::zero;
        match c {
            Contact::Cylinder {
                point, axis: None, ..
            } => {
                // rotation about c in the plane: velocity ω·(−(p_y − c_y), p_x − c_x)
                let t = vec![
                    point[1].clone(),
                    -&point[0],
                    BigRational::from_integer(1.into()),
                ];
                (vec![t], "rotation")
            }
            Contact::Cylinder {
                point,
                axis: Some(a),
                ..
            } => {
                let mut slide = a.clone();
                slide.extend([zero(), zero(), zero()]);
                let mut turn = cross(point, a);
                turn.extend(a.iter().cloned());
                (vec![slide, turn], "rotation")
            }
            Contact::Thread {
                point, axis, pitch, ..
            } => {
                let mut screw: Vector = cross(point, axis)
                    .iter()
                    .zip(axis)
                    .map(|(x, a)| x + pitch * a)
                    .collect();
                screw.extend(axis.iter().cloned());
                (vec![screw], "screw")
            }
            _ => unreachable!("only cylinders and threads"),
        }
    }
}

/// The primitive integer vector with the direction of a rational vector (a positive
/// multiple; zero stays zero).
///
/// ```
/// use apart::contact::model::primitive_ints;
/// use num_rational::BigRational;
/// let v = [BigRational::new(1.into(), 2.into()), BigRational::new((-3).into(), 4.into())];
/// assert_eq!(primitive_ints(&v), vec![2.into(), (-3).into()]);
/// ```
pub fn primitive_ints(v: &[BigRational]) -> Vec<BigInt> {
    crate::exact::num::vec::primitive_rational_vec(v)
}

/// An integer vector divided by the gcd of its entries (zero stays zero).
pub fn primitive_bigints(v: &[BigInt]) -> Vec<BigInt> {
    crate::exact::num::vec::primitive_vec(v.to_vec())
}
