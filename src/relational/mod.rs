//! The relational model of Homem de Mello & Sanderson and its AND/OR generator
//! (`001_a124ce9673c39761.txt`, Sections 3–6).
//!
//! [`model`]: the model ⟨P, C, A, R, attribute functions⟩ (its JSON format and
//! validation are `io::relational`); [`builder`]: the synthetic assemblies of Section
//! 6.5; [`connections`]: the graph of connections and the subassembly
//! predicate; [`cutsets`]: all decompositions of a subassembly, each once;
//! the feasibility predicates — [`local`] (geometric, exact cones),
//! [`mechanical`], [`stability`], [`oracle`] tables, [`global`] (a planner
//! hook) — combined by FEASIBILITY-TEST ([`feasibility`], settings in
//! [`spec`]); [`generate`]: GENERATE-AND-OR-GRAPH with the pruning test of
//! Sections 5 and 6.5; [`complexity`]: the closed forms of Tables 2 and 3.
//! May depend on `exact`, `cone`, `blocking`, `plan`.

pub mod bits;
pub mod builder;
pub mod choose;
pub mod complexity;
pub mod connections;
pub mod cutsets;
pub mod error;
pub mod feasibility;
pub mod generate;
pub mod global;
pub mod local;
pub mod mechanical;
pub mod model;
pub mod oracle;
pub mod spec;
pub mod stability;

pub use bits::Bits;
pub use builder::{chain_model, complete_model};
pub use choose::{fewest_reorientations, hyperarc_motions, reorientations, share_direction};
pub use connections::Connections;
pub use cutsets::{decompositions, for_each_decomposition, try_for_each_decomposition};
pub use error::SeparationError;
pub(crate) use error::q;
pub use feasibility::{
    Decomposition, DecompositionPredicate, FeasibilityError, FeasibilityTest, FnPredicate, Reason,
    SubassemblyPredicate, TestCounts, Verdict,
};
pub use generate::{
    GenerateOptions, Generated, Origin, generate_and_or_graph, generate_and_or_graph_with,
};
pub use global::{
    GlobalTranslation, LocalThenGlobal, Polygon, SeparationPlanner, SingleTranslation,
};
pub use local::{LocalAnalysis, LocalGeometric, LocalMotion, local_motion, local_predicate};
pub use mechanical::{MechanicalInspection, mechanical_obstacle};
pub use model::*;
pub use oracle::{OracleFile, OracleTable, ShapeOracle, StabilityTable, TreeShape};
pub use spec::{
    FeasibilitySpec, GeometricSpec, ListedTablesWithPrune, MechanicalSpec, StabilitySpec, WholeSpec,
};
pub use stability::{MaxDof, degrees_of_freedom};
