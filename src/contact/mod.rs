//! Contacts between parts and the point-plane rows they impose on infinitesimal motions.
//!
//! Wilson et al. 1995, Section 6: a twist `dX = (v, ω)` (R⁶ in space, `(v_x, v_y, ω)` ∈ R³
//! in the plane) moves a point `p` of part `A` with velocity `v + ω × p`; if `p` touches a
//! face of part `B` with outward normal `n`, the motion keeps `A` out of `B` to first order iff
//! `n · (v + ω × p) ≥ 0`, i.e. `r · dX ≥ 0` for the row `r = [n, p × n]` (`dX` is `A`'s motion
//! relative to `B`). A face-face contact is the conjunction of the rows at the vertices of
//! the contact polygon (Figure 13); a contact that is not convex (a vertex against a vertex)
//! is a disjunction, [`Contact::AnyOf`].
//!
//! - [`model`]: the [`ContactModel`] (parts and contacts, exact, validated) and its compiled
//!   form [`ContactRows`] (rows, one [`PairConstraint`] per contact, suggested motions);
//! - the JSON format `{"dimension": 2|3, "parts": [..], "contacts": [..]}` is in
//!   `io::contact`;
//! - [`planar`] and [`polyhedral`]: the exact contacts of planar and polyhedral assemblies
//!   (between convex pieces), emitted as a contact model;
//! - [`local`]: the contact of two *parts* at a point, merged from the blocked cones of every
//!   piece pair there, so that answers (allowed motions and their kinds) do not depend on how
//!   a part is cut into convex pieces;
//! - [`mod@simplify`]: exact merging of coplanar contacts and removal of implied alternatives;
//! - [`cone`]: the blocked cone of two touching convex pieces and its facet normals, the
//!   geometric core of both;
//! - generated contact models and the engine are in [`crate::families`].
//!
//! May depend on `exact`, `geom2`, `geom3` and `arrangement::hyperplane` (the face labels of
//! [`local`]); nothing here prints.

pub mod cone;
pub mod error;
pub mod local;
pub mod model;
pub mod planar;
pub mod polyhedral;
pub mod rows;
pub mod simplify;

pub use error::{ContactError, ContactProblem, ContactVector, PolyhedralContactError};
pub use model::{
    Contact, ContactModel, ContactRows, PairConstraint, Suggestion, point_plane_row, twist_names,
};
pub use planar::planar_contacts;
pub use polyhedral::polyhedral_contacts;
pub use simplify::simplify;
