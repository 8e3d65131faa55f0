//! The optional global geometric check: when the model carries planar
//! geometry (every part a polygon, placed by its location), a decomposition is
//! geometrically feasible only if a planner separates the two sides.
//!
//! The planner is supplied by the caller through [`SeparationPlanner`] (the
//! single-translation planner of `plan` is one); [`LocalThenGlobal`] runs the
//! cheap local analysis first, as Section 4 suggests, and the planner only on
//! the decompositions it does not reject.

use super::bits::Bits;
use super::error::SeparationError;
use super::feasibility::{Decomposition, DecompositionPredicate, FeasibilityError};
use num_rational::BigRational;
use std::sync::Arc;

/// A polygon in the assembly frame, exact.
pub type Polygon = Vec<[BigRational; 2]>;

/// A planner deciding whether one set of placed polygons can be moved away from another.
pub trait SeparationPlanner: Send + Sync {
    /// Whether the `moving` polygons can be separated from the `fixed` ones
    /// (brought from far apart into their assembled placement) without collision.
    fn separable(&self, moving: &[Polygon], fixed: &[Polygon]) -> Result<bool, SeparationError>;
    /// A short name for reports.
    fn name(&self) -> String;
}

/// GEOMETRIC-FEASIBILITY by a global planner on the model's planar geometry.
pub struct GlobalTranslation {
    /// The planner.
    pub planner: Arc<dyn SeparationPlanner>,
}

impl<B: Bits> DecompositionPredicate<B> for GlobalTranslation {
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError> {
        let m = d.model;
        if !m.has_planar_geometry() {
            return Err(FeasibilityError::NoPlanarGeometry);
        }
        let polys = |s: &B| -> Vec<Polygon> {
            s.to_vec()
                .into_iter()
                .map(|p| m.placed_polygon(p).expect("checked above"))
                .collect()
        };
        self.planner
            .separable(&polys(d.moving), &polys(d.fixed))
            .map_err(FeasibilityError::Separation)
    }
    fn describe(&self) -> String {
        format!("global planner: {}", self.planner.name())
    }
}

/// Both predicates, the first one first.
pub struct LocalThenGlobal<'a, B: Bits> {
    /// The cheap test (local analysis).
    pub local: Box<dyn DecompositionPredicate<B> + 'a>,
    /// The expensive one (a planner).
    pub global: Box<dyn DecompositionPredicate<B> + 'a>,
}

impl<B: Bits> DecompositionPredicate<B> for LocalThenGlobal<'_, B> {
    fn holds(&mut self, d: &Decomposition<'_, B>) -> Result<bool, FeasibilityError> {
        Ok(self.local.holds(d)? && self.global.holds(d)?)
    }
    fn describe(&self) -> String {
        format!("{}, then {}", self.local.describe(), self.global.describe())
    }
}

/// The exact single-translation planner of [`crate::plan`] as a [`SeparationPlanner`]:
/// the two sides become the two parts of a planar assembly, and they separate when the
/// exact set of directions along which the moving side translates to infinity is not empty.
pub struct SingleTranslation;

impl SingleTranslation {
    fn free<K: crate::exact::Kernel>(
        asm: &crate::geom2::Assembly2,
    ) -> Result<bool, SeparationError> {
        use crate::blocking::{Ndbg, PartSet};
        let ndbg = crate::plan::TranslationNdbg2::<K>::new(asm)?;
        let (moving, fixed) = (PartSet::from_indices(2, [0]), PartSet::from_indices(2, [1]));
        Ok(!ndbg.free_set_is_empty(&ndbg.free_set(&moving, &fixed)))
    }
}

impl SeparationPlanner for SingleTranslation {
    fn separable(&self, moving: &[Polygon], fixed: &[Polygon]) -> Result<bool, SeparationError> {
        use crate::geom2::{Assembly2, PartInput};
        let parts = vec![
            PartInput {
                name: "moving side".into(),
                polygons: moving.to_vec(),
            },
            PartInput {
                name: "fixed side".into(),
                polygons: fixed.to_vec(),
            },
        ];
        let asm = Assembly2::new(None, parts).map_err(SeparationError::Assembly)?;
        crate::with_exact_kernel!(asm.fits_exact_i64(), Self::free, &asm)
    }
    fn name(&self) -> String {
        "exact single translation (NDBG on S¹)".into()
    }
}
