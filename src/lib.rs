//! # apart — exact assembly partitioning and sequencing
//!
//! Given a product made of rigid parts, which subassemblies can be removed, by which
//! motions (single translations, infinitesimal rigid motions), and in which orders can the
//! product be built? apart answers exactly: a model is scaled once to a common integer
//! grid, and every predicate is the sign of an integer polynomial, evaluated in machine
//! integers where a proven bound allows and in big integers otherwise. Floating-point
//! kernels exist to be compared against.
//!
//! ## Map (paper section → module; `ARCHITECTURE.md` has the full map)
//!
//! | module | contents | papers (`../shared/papers/`) |
//! |---|---|---|
//! | [`exact`] | exact numbers, signs, grids, the kernels, exact linear algebra and LP | — |
//! | [`geom2`], [`geom3`] | polygons and polyhedra, convex pieces, blocked arcs and regions, assemblies | Wilson et al. `000` §5 |
//! | [`arrangement`] | arcs on S¹, great-circle arcs on S², central hyperplanes (S⁵) | `000` §5–6 |
//! | [`contact`] | contacts and their point-plane rows | `000` §6 |
//! | [`cone`] | the 10 shapes of cones in R³, SOLVE / INTER | Homem de Mello & Sanderson `001`, App. I |
//! | [`blocking`] | subassemblies, DBGs, the [`blocking::Ndbg`] trait of every motion space | Latombe et al. `002` §3 |
//! | [`plan`] | `partition`, `disassemble`, the AND/OR graph; translation (S¹, S²) and infinitesimal NDBGs | `000` §2, §5, §6; `002` §3 |
//! | [`motion`] | the planar free space of a rigid subassembly, exact swept checks | `000` §4.1 |
//! | [`relational`] | the relational model and GENERATE-AND-OR-GRAPH | `001` §3–6 |
//! | [`hardness`] | 3-SAT → planar partitioning: CNF, Sidon sequences, the gadget | `000` §3, Appendix |
//! | [`families`] | generated inputs (planar, spatial, contact models, the engine, CNF, the SGAL stick maze), one RNG | — |
//! | [`experiments`] | compare, scaling, reproduce, gadget sizes and experiment: settings in, typed reports out | — |
//! | [`io`] | file formats, and the reports as JSON, text and SVG | — |
//! | [`cli`] | the command line | — |
//!
//! Dependencies point one way: `exact` ← `geom*` ← `arrangement`/`contact`/`cone` ←
//! `blocking` ← `plan`/`motion` ← `relational`/`hardness` ← `families` ← `experiments` ← `io` ← `cli`.
//!
//! ## Kernels
//!
//! Planners are generic over a kernel type ([`exact::Kernel`], [`exact::Kernel3`],
//! [`exact::RowKernel`]): the exact kernel [`exact::ExactOn`], one implementation over the
//! number layer ([`exact::num`]) at the coordinate width the kernel table picks from the
//! model's bound — [`exact::Exact`] (`i64` grid coordinates below `2^60`, `i128`
//! predicates) or [`exact::ExactBig`] (big integers) — [`exact::RobustF64`] (Shewchuk's
//! adaptive predicates on the input rounded to `f64`) and [`exact::NaiveF64`] (plain `f64`
//! with an epsilon).
//!
//! ## Example: every split of a planar assembly by a single translation
//!
//! A block resting on an L-shaped holder (two convex pieces: a base and a wall to the
//! block's left, both touching it): the one split is the block leaving the holder, along
//! the closed quarter of the circle of directions from (1, 0) to (0, 1).
//!
//! ```
//! use apart::blocking::PartSet;
//! use apart::exact::Exact;
//! use apart::io::read_assembly2;
//! use apart::plan::{TranslationNdbg2, partition_all};
//!
//! let asm = read_assembly2(r#"{"parts": [
//!     {"name": "holder", "polygons": [[[0, 0], [3, 0], [3, 1], [0, 1]],
//!                                     [[0, 1], [1, 1], [1, 3], [0, 3]]]},
//!     {"name": "block",  "polygon":  [[1, 1], [3, 1], [3, 2], [1, 2]]}]}"#).unwrap();
//! let ndbg = TranslationNdbg2::<Exact>::new(&asm).unwrap();
//! let Ok(all) = partition_all(&ndbg, &PartSet::full(asm.parts.len()), 10); // cannot fail on S¹
//! assert_eq!(all.splits.len(), 1);
//! let split = &all.splits[0];
//! let moving: Vec<&str> = split.moving.iter().map(|i| asm.parts[i].name.as_str()).collect();
//! assert_eq!(moving, ["block"]);
//! ```
pub mod arrangement;
pub mod blocking;
pub mod cli;
pub mod cone;
pub mod contact;
pub mod exact;
pub mod experiments;
pub mod families;
pub mod geom2;
pub mod geom3;
pub mod hardness;
pub mod io;
pub mod motion;
pub mod plan;
pub mod relational;
