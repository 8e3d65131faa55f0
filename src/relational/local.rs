//! GEOMETRIC-FEASIBILITY by local analysis (Section 4 and Appendix I).
//!
//! For a decomposition, the contacts of the decomposition constrain the
//! incremental motion of the moving side relative to the fixed one:
//! - a planar contact with normal `n` (from its back part to its forward part)
//!   allows translations `t` with `t·n ≥ 0` when the forward part moves, `t·n ≤ 0`
//!   when the back part moves;
//! - a cylindrical or slot contact restricts translations to its axis;
//! - a threaded contact allows only the screw motion about its axis.
//!
//! Without a threaded contact the free motions are the translations of the
//! cone SOLVE returns; the decomposition passes when that cone is not POINT.
//! With threaded contacts the only candidate is the screw motion about their
//! common axis: every threaded contact must lie on that one line (two threads
//! at once also need equal, given pitches), every cylindrical contact on the
//! same line, no slot contact (it forbids the rotation), every planar contact
//! perpendicular to the axis (otherwise the rotation lifts or drives the
//! plane), and the advance along the axis must satisfy the planar contacts.
//! Both the predicate and its monotonicity (fewer contacts, more motion) are
//! exact; the cone of the free translations is returned for reports.

use super::bits::Bits;
use super::error::q;
use super::feasibility::{Decomposition, DecompositionPredicate, FeasibilityError};
use super::model::{ContactGeometry, ContactKind, Model};
use crate::cone::{Cone, V3, convert, fits_small, neg, parallel, perp_basis, solve_in};
use crate::exact::num::Int;
use num_bigint::BigInt;

/// The local motion left by a set of contacts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LocalMotion<T> {
    /// Translations (no threaded contact): the cone of feasible directions (may be POINT).
    Translation(Cone<T>),
    /// A screw motion about the common axis of the threads, advancing along the cone's directions.
    Screw(Cone<T>),
    /// No screw motion is possible (the reason names the contact).
    Jammed(String),
}

impl<T: Int> LocalMotion<T> {
    /// Whether some incremental motion separates the two sides.
    pub fn is_feasible(&self) -> bool {
        match self {
            LocalMotion::Translation(c) | LocalMotion::Screw(c) => c.is_nonzero(),
            LocalMotion::Jammed(_) => false,
        }
    }

    /// Degrees of freedom of the relative motion: the dimension of the cone of
    /// translations; a screw motion counts one.
    pub fn dof(&self) -> usize {
        match self {
            LocalMotion::Translation(c) => c.dimension(),
            LocalMotion::Screw(c) => usize::from(c.is_nonzero()),
            LocalMotion::Jammed(_) => 0,
        }
    }
}

#[derive(Clone, Debug)]
struct Axis<T> {
    u: V3<T>,
    a: V3<T>,
    b: V3<T>,
    line: usize,
    pitch: Option<usize>,
}

/// The model's contact vectors on one scalar type, prepared once.
#[derive(Clone, Debug)]
pub struct LocalAnalysis<T> {
    planar: Vec<Option<V3<T>>>,
    axial: Vec<Option<Axis<T>>>,
}

impl<T: Int> LocalAnalysis<T> {
    /// Prepares the model's normals and axes; `None` if a vector does not fit `T`
    /// within the cone module's bound (then use `BigInt`).
    pub fn new(model: &Model) -> Option<LocalAnalysis<T>> {
        let small = std::any::TypeId::of::<T>() == std::any::TypeId::of::<i128>();
        let conv = |v: &V3<BigInt>| -> Option<V3<T>> {
            if small && !fits_small(v) {
                return None;
            }
            convert::<BigInt, T>(v)
        };
        let mut lines: Vec<(&V3<BigInt>, &[num_rational::BigRational; 3])> = Vec::new();
        let mut pitches: Vec<&num_rational::BigRational> = Vec::new();
        let mut planar = Vec::with_capacity(model.contacts.len());
        let mut axial = Vec::with_capacity(model.contacts.len());
        for c in &model.contacts {
            match &c.geometry {
                ContactGeometry::Planar { normal_int, .. } => {
                    planar.push(Some(conv(normal_int)?));
                    axial.push(None);
                }
                ContactGeometry::Axial {
                    direction_int,
                    moment,
                    pitch,
                    ..
                } => {
                    let line = match lines
                        .iter()
                        .position(|(d, m)| *d == direction_int && *m == moment)
                    {
                        Some(i) => i,
                        None => {
                            lines.push((direction_int, moment));
                            lines.len() - 1
                        }
                    };
                    let pitch =
                        pitch
                            .as_ref()
                            .map(|p| match pitches.iter().position(|q| *q == p) {
                                Some(i) => i,
                                None => {
                                    pitches.push(p);
                                    pitches.len() - 1
                                }
                            });
                    let u = conv(direction_int)?;
                    let (a, b) = perp_basis(&u);
                    planar.push(None);
                    axial.push(Some(Axis {
                        u,
                        a,
                        b,
                        line,
                        pitch,
                    }));
                }
            }
        }
        Some(LocalAnalysis { planar, axial })
    }

    /// The local motion of `moving` relative to the rest through the contacts `cut`.
    ///
    /// Complexity: O(|cut|·k) with k ≤ |cut| facets of the cone.
    pub fn motion<B: Bits>(&self, model: &Model, moving: &B, cut: &[usize]) -> LocalMotion<T> {
        let mut normals: Vec<V3<T>> = Vec::with_capacity(cut.len() * 2);
        let mut thread: Option<&Axis<T>> = None;
        for &c in cut {
            if model.contacts[c].kind == ContactKind::ThreadedCylindrical {
                let ax = self.axial[c]
                    .as_ref()
                    .expect("threaded contacts have an axis");
                match thread {
                    None => thread = Some(ax),
                    Some(t) => {
                        if t.line != ax.line {
                            return LocalMotion::Jammed(format!(
                                "threaded contact {} is not on the axis of the other thread",
                                q(&model.contacts[c].name)
                            ));
                        }
                        if t.pitch.is_none() || t.pitch != ax.pitch {
                            return LocalMotion::Jammed(format!(
                                "threaded contact {} would turn with another thread of unknown or different pitch",
                                q(&model.contacts[c].name)
                            ));
                        }
                    }
                }
            }
        }
        for &c in cut {
            let contact = &model.contacts[c];
            match contact.kind {
                ContactKind::Planar => {
                    let n = self.planar[c]
                        .as_ref()
                        .expect("planar contacts have a normal");
                    if let Some(t) = thread
                        && !parallel(n, &t.u)
                    {
                        return LocalMotion::Jammed(format!(
                            "planar contact {} is not perpendicular to the screw axis",
                            q(&contact.name)
                        ));
                    }
                    // parts[1] is the forward part.
                    if moving.contains(contact.parts[1]) {
                        normals.push(n.clone());
                    } else {
                        normals.push(neg(n));
                    }
                }
                ContactKind::Cylindrical | ContactKind::Slot | ContactKind::ThreadedCylindrical => {
                    let ax = self.axial[c].as_ref().expect("axial contacts have an axis");
                    if let Some(t) = thread {
                        if contact.kind == ContactKind::Slot {
                            return LocalMotion::Jammed(format!(
                                "slot contact {} forbids the rotation of the screw motion",
                                q(&contact.name)
                            ));
                        }
                        if ax.line != t.line {
                            return LocalMotion::Jammed(format!(
                                "contact {} is not coaxial with the thread",
                                q(&contact.name)
                            ));
                        }
                    }
                    for v in [&ax.a, &ax.b] {
                        normals.push(v.clone());
                        normals.push(neg(v));
                    }
                }
            }
        }
        let cone = solve_in(&normals);
        if thread.is_some() {
            LocalMotion::Screw(cone)
        } else {
            LocalMotion::Translation(cone)
        }
    }
}

/// The local motion of a decomposition, on big integers (for reports; any size).
pub fn local_motion<B: Bits>(model: &Model, moving: &B, cut: &[usize]) -> LocalMotion<BigInt> {
    LocalAnalysis::<BigInt>::new(model)
        .expect("big integers hold every vector")
        .motion(model, moving, cut)
}

/// GEOMETRIC-FEASIBILITY by local analysis: some incremental motion separates the sides.
pub struct LocalGeometric<T> {
    analysis: LocalAnalysis<T>,
}

impl<T: Int> LocalGeometric<T> {
    /// The predicate for a model, if its vectors fit `T`.
    pub fn new(model: &Model) -> Option<LocalGeometric<T>> {
        Some(LocalGeometric {
            analysis: LocalAnalysis::new(model)?,
        })
    }
}

impl<T: Int, B: Bits> DecompositionPredicate<B> for LocalGeometric<T> {
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError> {
        let cut = d.cut_contacts();
        Ok(self.analysis.motion(d.model, d.moving, &cut).is_feasible())
    }
    fn describe(&self) -> String {
        "local analysis (cones of incremental translation, screw motions)".into()
    }
}

/// The local geometric predicate on `i128` when the model's vectors are within
/// the cone module's bound, on big integers otherwise.
pub fn local_predicate<'a, B: Bits>(model: &Model) -> Box<dyn DecompositionPredicate<B> + 'a> {
    match LocalGeometric::<i128>::new(model) {
        Some(p) => Box::new(p),
        None => {
            Box::new(LocalGeometric::<BigInt>::new(model).expect("big integers hold every vector"))
        }
    }
}
