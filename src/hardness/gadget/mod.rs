//! The 3-SAT → planar partitioning reduction (Wilson et al., `000`, Section 3, Theorem 1,
//! and the Appendix).
//!
//! [`Gadget`]: the assembly of a formula (the layout is documented in [`layout`]);
//! [`verify()`]: its exact verification — a valid assembly, the Appendix's Lemma on the
//! generated positions, a removal path for a satisfying assignment (translations checked
//! by swept regions, the 90° turn by a clearance disk), and for every assignment of a
//! small formula, passage through the AND/OR mechanism iff the assignment satisfies the
//! formula, decided by the motion planner [`crate::motion::FreeSpace2`];
//! [`experiment`]: partitionability decided by brute force over subsets, for the hardness
//! experiment; [`size`]: the gadget's size estimated from the formula, and the limits on
//! formulas. The design and its correctness argument: `proofs/np_hardness.md`.
//!
//! May depend on `exact`, `geom2`, `plan`, `blocking` and the other `hardness` modules.

pub mod experiment;
pub mod layout;
mod rects;
pub mod size;
pub mod verify;

pub use experiment::{BruteForce, Removal, brute_force_partition, removable};
pub use layout::{Gadget, GadgetError, GadgetPart, OrGate, Region, RegionKind, Role, tile_index};
pub use rects::{Rect, box_minus};
pub use size::{
    FormulaLimits, FormulaTooLarge, Limit, SweepTooLarge, check_sweep, estimated_rectangles,
    random_rectangles,
};
pub use verify::{
    AssignmentCheck, DEFAULT_SOLVE_BUDGET, RemovalCertificate, Verification, VerifyError,
    VerifyOptions, check_assignment, lemma_violation, removal_certificate, verify,
};
