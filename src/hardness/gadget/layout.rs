//! The assembly of the reduction: geometry of the outside box, the key, the assignment
//! mechanism, the AND/OR mechanism, the return path and the cavity.
//!
//! Wilson et al. (`000`), Section 3 (Figures 2–4, not available: the mechanisms' shapes
//! are ours) and the Appendix (`x_i = 8·a_i` for a Sidon sequence). The design and its
//! correctness argument are in `proofs/np_hardness.md`; in short, with `x_0 = 0` the key's
//! position and `x_1, …, x_n` the variables', `x_{n+1}` the exit gate's:
//!
//! - **Key** `[0, 3] × [0, 1]`, lying across the 2-wide exit corridor `x ∈ [1, 3]` that
//!   joins the cavity (below) to the outside (above); its left end sits in a dead-end
//!   slot, so it can only move right, into a 1-tall arm.
//! - **Assignment mechanism**: a channel `y ∈ [−1, 3]`; at `x_i` a pinch column of width 3
//!   where walls leave exactly the 3×2 space of `U_i` (`y ∈ [1, 2]`) over `notU_i`
//!   (`y ∈ [0, 1]`). At `x_{n+1}` the exit gate: a 3×1 slot at `y ∈ [0, 1]`.
//! - **AND/OR mechanism**: per clause an OR gate — room A, one branch per literal, room
//!   B. Rooms are `L + 2` wide (`L = x_n + 3`, the length of the removed subassembly) so
//!   it fits in them and moves vertically; branch `b` is a channel `y ∈ [B − 1, B + 3]`,
//!   `B = −6b`, with two gates: at `G` a slot at `y ∈ [B, B + 1]` (for the key) and at
//!   `G + x_i` a slot at `y ∈ [B + v, B + v + 1]`, `v = 1` for the literal `u_i`, `0` for
//!   `¬u_i`: the key and the rectangle of variable `i` are in their gates at the same
//!   moments, so the branch is passable iff that rectangle is at level `v`.
//! - **Return path**: a drop shaft after the last OR gate, a channel back along the
//!   bottom, and the **cavity**, a square room below the exit corridor in which the
//!   subassembly rotates by 90° about `(2, −3 − h)`, then leaves upwards through the corridor.
//!
//! Everything that is not open space, key or rectangle is the part `frame`: one rigid part
//! (the walls cannot move with the subassembly — a wall that could would void the gates),
//! made of disjoint rectangles.

use super::rects::{Rect, box_minus};
use crate::geom2::{Assembly2, AssemblyError, PartInput};
use crate::hardness::cnf::Cnf;
use crate::hardness::sidon::{Sidon, SidonKind, sidon};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::fmt;

/// Width of a gate column and of every rectangle (the paper's 3×1 rectangles).
pub const TILE_W: i64 = 3;
/// Spacing of the branch channels of an OR gate.
pub const BRANCH_STEP: i64 = 6;
/// Length of a connecting channel between two mechanisms.
pub const CONNECTOR: i64 = 4;
/// Thickness of the outer walls.
pub const WALL: i64 = 2;
/// Top of the box (the corridor leads out there).
pub const BOX_TOP: i64 = 5;

/// Why a gadget cannot be built.
#[derive(Clone, Debug, PartialEq)]
pub enum GadgetError {
    /// The formula has no variable (the reduction needs the key's companions).
    NoVariables,
    /// The sequence does not fit 64 bits (powers of two beyond 62 terms).
    SequenceTooLong(usize),
    /// A clause has too many literals: its OR gate's rooms would be tall enough for the
    /// subassembly to turn in them (`6k − 2 ≥ L`).
    ClauseTooLong {
        /// Index of the clause (0-based).
        clause: usize,
        /// Its length.
        len: usize,
        /// The longest clause this formula's gadget admits.
        max: usize,
    },
    /// The coordinates would exceed `2^62` (only with the powers-of-two positions).
    TooLarge {
        /// Bits of the bound on the largest coordinate.
        bits: u32,
    },
    /// The generated polygons do not form a valid assembly (a bug: it names the parts).
    Invalid(Box<AssemblyError>),
}

impl fmt::Display for GadgetError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GadgetError::NoVariables => write!(f, "the formula has no variable"),
            GadgetError::SequenceTooLong(n) => write!(
                f,
                "the powers-of-two sequence of {n} terms does not fit 64 bits"
            ),
            GadgetError::ClauseTooLong { clause, len, max } => write!(
                f,
                "clause {} has {len} literals; this formula's gadget admits at most {max}",
                clause + 1
            ),
            GadgetError::TooLarge { bits } => write!(
                f,
                "the gadget's coordinates would need {bits} bits (more than 62)"
            ),
            GadgetError::Invalid(e) => write!(f, "the generated assembly is invalid: {e}"),
        }
    }
}

impl std::error::Error for GadgetError {}

/// What a part is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The outside box and every wall of both mechanisms, the return path and the cavity.
    Frame,
    /// The key.
    Key,
    /// The rectangle `U_var` (`value` true) or `notU_var` (false), `var` 1-based.
    Tile {
        /// The variable (1-based).
        var: usize,
        /// The truth value it stands for.
        value: bool,
    },
}

/// A part of the gadget.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GadgetPart {
    /// Its name (`frame`, `key`, `U3`, `notU3`).
    pub name: String,
    /// Its role.
    pub role: Role,
    /// Its polygons (rectangles).
    pub rects: Vec<Rect>,
}

/// What a labelled region of the picture is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RegionKind {
    /// Open space of a mechanism (channels, rooms, cavity, corridor).
    Space,
    /// A gate: a slot the moving rectangles pass one at a time.
    Gate,
}

/// A labelled rectangle, for pictures and documentation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Region {
    /// Label (e.g. `"OR 2: u1 ∨ ¬u3 ∨ u4"`, `"pinch x_3"`).
    pub label: String,
    /// Kind.
    pub kind: RegionKind,
    /// Where.
    pub rect: Rect,
}

/// Positions of one OR gate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OrGate {
    /// The clause.
    pub clause: Vec<i32>,
    /// Room A.
    pub room_a: Rect,
    /// Room B.
    pub room_b: Rect,
    /// Base level `B` of each branch (one per literal).
    pub branch_levels: Vec<i64>,
    /// x of gate A (the key's gate) of every branch.
    pub gate_a_x: i64,
}

/// The gadget of a formula.
#[derive(Clone, Debug)]
pub struct Gadget {
    /// The formula.
    pub cnf: Cnf,
    /// The Sidon sequence `a_0 … a_{n+1}` (`a_{n+1}` for the exit gate).
    pub sequence: Sidon,
    /// `x_k = 8·a_k`.
    pub x: Vec<i64>,
    /// Length `L = x_n + 3` of a removed subassembly (key to last rectangle).
    pub length: i64,
    /// Parts: `frame`, `key`, then `U1`, `notU1`, `U2`, … .
    pub parts: Vec<GadgetPart>,
    /// Labelled regions.
    pub regions: Vec<Region>,
    /// The OR gates, in clause order.
    pub or_gates: Vec<OrGate>,
    /// The outside box.
    pub bounding_box: Rect,
    /// The cavity.
    pub cavity: Rect,
    /// The drop shaft after the last OR gate.
    pub shaft: Rect,
    /// Centre of the 90° rotation in the cavity.
    pub rotation_center: [i64; 2],
    /// The translation that brings the subassembly to its rotation position.
    pub rotation_translation: [i64; 2],
    /// After the rotation: the translation that takes it above the box.
    pub exit_translation: [i64; 2],
}

/// Index of the part `U_var` (`value`) or `notU_var`.
pub fn tile_index(var: usize, value: bool) -> usize {
    2 + 2 * (var - 1) + usize::from(!value)
}

impl Gadget {
    /// The gadget of a formula on the Erdős–Turán positions.
    pub fn new(cnf: &Cnf) -> Result<Gadget, GadgetError> {
        Gadget::with_sequence(cnf, SidonKind::ErdosTuran)
    }

    /// The gadget of a formula on the positions of a Sidon construction.
    ///
    /// Complexity: O((n + Σ|clause|)·R) to lay out and decompose the frame into `R`
    /// rectangles, `R = O(n + Σ|clause|)`.
    pub fn with_sequence(cnf: &Cnf, kind: SidonKind) -> Result<Gadget, GadgetError> {
        let n = cnf.num_vars;
        if n == 0 {
            return Err(GadgetError::NoVariables);
        }
        let seq = sidon(kind, n + 2).ok_or(GadgetError::SequenceTooLong(n + 2))?;
        // every coordinate is below (3·Σ|c| + 3m + 8)·(x_{n+1} + 16): check it fits with room
        let literals: u128 = cnf.clauses.iter().map(|c| c.len() as u128 + 1).sum();
        let bound = (3 * literals + 8) * (8 * seq.terms[n + 1] as u128 + 16);
        if bound >= 1 << 62 {
            return Err(GadgetError::TooLarge {
                bits: 128 - bound.leading_zeros(),
            });
        }
        let x: Vec<i64> = seq.terms.iter().map(|&a| 8 * a as i64).collect();
        let len = x[n] + TILE_W;
        for (j, c) in cnf.clauses.iter().enumerate() {
            if 6 * c.len() as i64 - 2 >= len {
                return Err(GadgetError::ClauseTooLong {
                    clause: j,
                    len: c.len(),
                    max: ((len + 1) / 6) as usize,
                });
            }
        }
        let room_w = len + 2;
        let branch_w = x[n] + 11;
        let h = (len + 1) / 2 + 2;
        let mut free: Vec<Rect> = Vec::new();
        let mut regions: Vec<Region> = Vec::new();
        let mut region = |label: String, kind: RegionKind, r: Rect| {
            regions.push(Region {
                label,
                kind,
                rect: r,
            })
        };
        // the key's crossing: corridor x ∈ [1, 3], the key's slot, the right arm
        let upper = Rect::new(1, 1, 3, BOX_TOP);
        let lower = Rect::new(1, -3, 3, 0);
        let arm = Rect::new(3, 0, 4, 1);
        free.extend([upper, lower, arm]);
        region("exit corridor (2 wide)".into(), RegionKind::Space, upper);
        region("arm (1 tall)".into(), RegionKind::Gate, arm);
        // assignment mechanism
        let xg = x[n + 1];
        let x0 = xg + TILE_W + CONNECTOR;
        let mut cols: Vec<i64> = x[1..=n + 1].to_vec();
        cols.sort_unstable();
        let mut left = 4;
        for &c in &cols {
            free.push(Rect::new(left, -1, c, 3));
            left = c + TILE_W;
        }
        free.push(Rect::new(left, -1, x0, 3));
        let exit_slot = Rect::new(xg, 0, xg + TILE_W, 1);
        free.push(exit_slot);
        for (i, &xi) in x.iter().enumerate().take(n + 1).skip(1) {
            region(
                format!("pinch x_{i}"),
                RegionKind::Gate,
                Rect::new(xi, -1, xi + TILE_W, 3),
            );
        }
        region("exit gate (height 1)".into(), RegionKind::Gate, exit_slot);
        region(
            "assignment mechanism".into(),
            RegionKind::Space,
            Rect::new(4, -1, x0, 3),
        );
        // AND/OR mechanism
        let mut or_gates = Vec::new();
        let mut xj = x0;
        for (j, clause) in cnf.clauses.iter().enumerate() {
            let k = clause.len() as i64;
            let ylo = (5 - BRANCH_STEP * k).min(-1);
            let room_a = Rect::new(xj, ylo, xj + room_w, 3);
            let bx = xj + room_w;
            let room_b = Rect::new(bx + branch_w, ylo, bx + branch_w + room_w, 3);
            free.push(room_a);
            free.push(room_b);
            let ga = bx + 4;
            let mut levels = Vec::new();
            for (b, &lit) in clause.iter().enumerate() {
                let base = -BRANCH_STEP * b as i64;
                levels.push(base);
                let var = lit.unsigned_abs() as usize;
                let v = i64::from(lit > 0);
                let gb = ga + x[var];
                free.push(Rect::new(bx, base - 1, ga, base + 3));
                free.push(Rect::new(ga + TILE_W, base - 1, gb, base + 3));
                free.push(Rect::new(gb + TILE_W, base - 1, bx + branch_w, base + 3));
                let sa = Rect::new(ga, base, ga + TILE_W, base + 1);
                let sb = Rect::new(gb, base + v, gb + TILE_W, base + v + 1);
                free.push(sa);
                free.push(sb);
                let name = if lit > 0 {
                    format!("u{var}")
                } else {
                    format!("¬u{var}")
                };
                region(
                    format!("branch {name}"),
                    RegionKind::Space,
                    Rect::new(bx, base - 1, bx + branch_w, base + 3),
                );
                region(format!("gate A ({name})"), RegionKind::Gate, sa);
                region(format!("gate B ({name})"), RegionKind::Gate, sb);
            }
            let text: Vec<String> = clause
                .iter()
                .map(|&l| {
                    if l > 0 {
                        format!("u{l}")
                    } else {
                        format!("¬u{}", -l)
                    }
                })
                .collect();
            region(
                format!("OR {}: {}", j + 1, text.join(" ∨ ")),
                RegionKind::Space,
                Rect::new(room_a.x0, ylo, room_b.x1, 3),
            );
            free.push(Rect::new(room_b.x1, -1, room_b.x1 + CONNECTOR, 3));
            or_gates.push(OrGate {
                clause: clause.clone(),
                room_a,
                room_b,
                branch_levels: levels,
                gate_a_x: ga,
            });
            xj = room_b.x1 + CONNECTOR;
        }
        // return path and cavity
        let yr = -2 - 2 * h;
        let shaft = Rect::new(xj, yr - 1, xj + room_w, 3);
        let cavity = Rect::new(2 - h, -3 - 2 * h, 2 + h, -3);
        let back = Rect::new(cavity.x1, yr - 1, xj, yr + 3);
        free.extend([shaft, cavity, back]);
        region("drop shaft".into(), RegionKind::Space, shaft);
        region("return channel".into(), RegionKind::Space, back);
        region(
            "cavity (the subassembly turns by 90° here)".into(),
            RegionKind::Space,
            cavity,
        );
        let bounding_box = Rect::new(cavity.x0 - WALL, yr - 1 - WALL, shaft.x1 + WALL, BOX_TOP);
        // movable parts
        let key = Rect::new(0, 0, TILE_W, 1);
        let mut parts = vec![GadgetPart {
            name: "key".into(),
            role: Role::Key,
            rects: vec![key],
        }];
        for (var, &xv) in x.iter().enumerate().take(n + 1).skip(1) {
            for value in [true, false] {
                let y = i64::from(value);
                parts.push(GadgetPart {
                    name: if value {
                        format!("U{var}")
                    } else {
                        format!("notU{var}")
                    },
                    role: Role::Tile { var, value },
                    rects: vec![Rect::new(xv, y, xv + TILE_W, y + 1)],
                });
            }
        }
        let mut holes = free.clone();
        holes.extend(parts.iter().flat_map(|p| p.rects.iter().copied()));
        let frame = box_minus(bounding_box, &holes);
        parts.insert(
            0,
            GadgetPart {
                name: "frame".into(),
                role: Role::Frame,
                rects: frame,
            },
        );
        let c = [2, -3 - h];
        let rotation_translation = [c[0] - len / 2, c[1] - 1];
        // after the rotation the subassembly spans y ∈ [c.y − ⌊L/2⌋, c.y + ⌈L/2⌉]
        let bottom = c[1] - len / 2;
        let exit_translation = [0, BOX_TOP + 1 - bottom];
        Ok(Gadget {
            cnf: cnf.clone(),
            sequence: seq,
            x,
            length: len,
            parts,
            regions,
            or_gates,
            bounding_box,
            cavity,
            shaft,
            rotation_center: c,
            rotation_translation,
            exit_translation,
        })
    }

    /// The parts as assembly input (exact coordinates).
    pub fn part_inputs(&self) -> Vec<PartInput> {
        let q = |v: i64| BigRational::from_integer(BigInt::from(v));
        self.parts
            .iter()
            .map(|p| PartInput {
                name: p.name.clone(),
                polygons: p
                    .rects
                    .iter()
                    .map(|r| r.corners().iter().map(|c| [q(c[0]), q(c[1])]).collect())
                    .collect(),
            })
            .collect()
    }

    /// The validated assembly (checks simple polygons and disjoint interiors exactly).
    pub fn assembly(&self) -> Result<Assembly2, GadgetError> {
        Assembly2::new(Some(self.title()), self.part_inputs())
            .map_err(|e| GadgetError::Invalid(Box::new(e)))
    }

    /// A one-line name of the gadget.
    pub fn title(&self) -> String {
        format!(
            "3-SAT gadget: {} variables, {} clauses",
            self.cnf.num_vars,
            self.cnf.clauses.len()
        )
    }

    /// The part indices of the subassembly an assignment selects: the key and, for each
    /// variable, `U_i` when true, `notU_i` when false.
    pub fn selection(&self, assignment: &[bool]) -> Vec<usize> {
        let mut s = vec![1];
        for (v, &val) in assignment.iter().enumerate() {
            s.push(tile_index(v + 1, val));
        }
        s
    }

    /// Translation placing the selected subassembly fully inside room A of OR gate `j`
    /// (`j = m`: inside the drop shaft), at its own level.
    pub fn room_a_translation(&self, j: usize) -> [i64; 2] {
        match self.or_gates.get(j) {
            Some(g) => [g.room_a.x0 + 1, 0],
            None => [self.shaft.x0 + 1, 0],
        }
    }

    /// Translation placing the selected subassembly fully inside room B of OR gate `j`.
    pub fn room_b_translation(&self, j: usize) -> [i64; 2] {
        [self.or_gates[j].room_b.x0 + 1, 0]
    }

    /// Number of vertices of all polygons.
    pub fn vertex_count(&self) -> usize {
        self.parts.iter().map(|p| 4 * p.rects.len()).sum()
    }

    /// The largest absolute coordinate.
    pub fn max_coordinate(&self) -> i64 {
        let b = &self.bounding_box;
        [b.x0, b.y0, b.x1, b.y1]
            .iter()
            .map(|v| v.abs())
            .max()
            .unwrap_or(0)
    }
}
