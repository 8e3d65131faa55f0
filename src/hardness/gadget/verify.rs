//! Exact verification of a gadget (`apart gadget verify`).
//!
//! (a) **valid**: the parts form a valid assembly ([`Assembly2::new`]: simple polygons,
//! pairwise disjoint interiors, exactly), and the key and the rectangles sit at the
//! positions `x_i` of the Appendix.
//! (b) **lemma**: the Appendix's Lemma for the generated positions, exactly: for parts
//! `R_0` (key) … `R_n` at `x_0 … x_n` and positions `x_0 … x_{n+1}` (the last is the exit
//! gate's), for every translation `t`, if `|x_p − (x_i + t)| < 4` with `p ≠ i`, then
//! `|x_q − (x_j + t)| > 4` for all `j ≠ i`, `q ≠ j`. The first set of `t` is the open
//! interval of radius 4 around `x_p − x_i`, the second the closed one around `x_q − x_j`,
//! so the Lemma holds iff `|(x_p − x_i) − (x_q − x_j)| ≥ 8` for all such index tuples —
//! a finite exact check ([`lemma_violation`]), together with the Sidon property itself.
//! (c) **certificate**: for a satisfying assignment (the SAT solver's), the subassembly
//! it selects is removed: a translation path from the assembled placement to the rotation
//! position in the cavity, found by the motion planner and certified by the independent
//! swept-region check; the 90° turn, certified by the clearance disk (no fixed piece
//! closer to the centre than the farthest moving vertex); a translation path of the turned
//! subassembly to above the box, planned and certified likewise.
//! (d) **assignments**: for every assignment of a formula with at most
//! [`VerifyOptions::exhaustive_up_to`] variables, the planner decides whether the selected
//! subassembly, placed in room A of the first OR gate, can reach the drop shaft after the
//! last one; this must hold iff the assignment satisfies the formula. Also decided, per
//! assignment: that the subassembly leaves the assignment mechanism (reaches room A of the
//! first gate from the assembled placement), and the first OR gate it cannot pass, which
//! must be the first clause the assignment falsifies.
//!
//! Plus the single-translation planner: no split (every part is enclosed).

use super::layout::{Gadget, Role};
use crate::blocking::PartSet;
use crate::exact::Exact;
use crate::geom2::Assembly2;
use crate::hardness::cnf::{count_models_bounded, evaluate, solve_bounded};
use crate::hardness::sidon::sidon_violation;
use crate::motion::{
    FreeSpace2, FreeSpaceStats, RatPoint2, check_rotation_clearance, check_translation_path,
    rotate90, translation_obstacles,
};
use crate::plan::{TranslationNdbg2, partition_one};
use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;

/// Options of [`verify`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VerifyOptions {
    /// Check all `2^n` assignments when `n` is at most this (and at most
    /// [`MAX_EXHAUSTIVE`]).
    pub exhaustive_up_to: usize,
    /// Run the single-translation planner on the gadget.
    pub single_translation: bool,
    /// Check the removal certificate of a satisfying assignment.
    pub certificate: bool,
    /// Branching decisions allowed to the model counter (past them the count is unknown).
    pub count_budget: u64,
    /// Branching decisions allowed to the SAT solver (past them [`verify`] fails with
    /// [`VerifyError::SolverBudget`]: satisfiability decides what the gadget must do).
    pub solve_budget: u64,
}

/// Why [`verify`] could not decide.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum VerifyError {
    /// The SAT solver did not decide the formula within the budget.
    SolverBudget {
        /// The budget, in branching decisions.
        decisions: u64,
    },
}

impl std::fmt::Display for VerifyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            VerifyError::SolverBudget { decisions } => write!(
                f,
                "the SAT solver did not decide the formula within {decisions} branching decisions"
            ),
        }
    }
}

impl std::error::Error for VerifyError {}

/// Default [`VerifyOptions::solve_budget`]: a million branching decisions (seconds on the
/// formulas `gadget verify` accepts).
pub const DEFAULT_SOLVE_BUDGET: u64 = 1_000_000;

impl Default for VerifyOptions {
    fn default() -> VerifyOptions {
        VerifyOptions {
            exhaustive_up_to: 5,
            single_translation: true,
            certificate: true,
            count_budget: 1 << 24,
            solve_budget: DEFAULT_SOLVE_BUDGET,
        }
    }
}

/// The most variables [`verify`] enumerates the assignments of (`2^30` free spaces).
pub const MAX_EXHAUSTIVE: usize = 30;

/// The verdict of the planner on one assignment.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AssignmentCheck {
    /// The assignment (`[v − 1]` for variable `v`).
    pub assignment: Vec<bool>,
    /// Whether it satisfies the formula (evaluated directly).
    pub satisfies: bool,
    /// Whether the selected subassembly leaves the assignment mechanism (planner).
    pub leaves_assignment: bool,
    /// Whether it passes the AND/OR mechanism, room A of gate 1 to the drop shaft (planner).
    pub passes: bool,
    /// The first OR gate whose room B it cannot reach (planner).
    pub first_blocked_gate: Option<usize>,
    /// The first clause the assignment falsifies (direct).
    pub first_false_clause: Option<usize>,
    /// Sizes of the free space.
    pub free_space: FreeSpaceStats,
}

impl AssignmentCheck {
    /// Whether the planner's verdicts match the formula's.
    pub fn consistent(&self) -> bool {
        self.leaves_assignment
            && self.passes == self.satisfies
            && self.first_blocked_gate == self.first_false_clause
    }
}

/// The removal of a satisfying assignment's subassembly, checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RemovalCertificate {
    /// The assignment.
    pub assignment: Vec<bool>,
    /// Translation path from the assembled placement to the rotation position.
    pub to_cavity: Vec<RatPoint2>,
    /// Centre of the 90° turn.
    pub rotation_center: [i64; 2],
    /// Squared radius of the disk the turn sweeps.
    pub rotation_radius2: BigInt,
    /// Translation path of the turned subassembly to above the box.
    pub exit: Vec<RatPoint2>,
    /// `None` when every check passed, else what failed.
    pub failure: Option<String>,
    /// Sizes of the two free spaces (upright, turned).
    pub free_space: [FreeSpaceStats; 2],
}

/// The result of [`verify`].
#[derive(Clone, Debug, PartialEq)]
pub struct Verification {
    /// (a): a valid assembly with the parts at the positions `x_i`.
    pub valid: bool,
    /// What is invalid, if anything.
    pub invalid: Option<String>,
    /// The sequence has distinct differences.
    pub sidon: bool,
    /// (b): the Lemma holds exactly for the positions.
    pub lemma: bool,
    /// A violating tuple `(i, p, j, q)`, if any.
    pub lemma_violation: Option<[usize; 4]>,
    /// Whether the single-translation planner found a split (`None`: not run).
    pub single_translation_split: Option<bool>,
    /// The formula is satisfiable (DPLL).
    pub satisfiable: bool,
    /// Number of satisfying assignments, counted by the DPLL counter (`None` when its
    /// budget of [`VerifyOptions::count_budget`] decisions ran out).
    pub satisfying_assignments: Option<BigUint>,
    /// (c), for the solver's model.
    pub certificate: Option<RemovalCertificate>,
    /// (d): the assignments checked.
    pub assignments: Vec<AssignmentCheck>,
    /// Whether all `2^n` assignments were checked.
    pub exhaustive: bool,
}

impl Verification {
    /// `Some(true)` when the certificate was checked and holds, `None` without one.
    pub fn certificate_verified(&self) -> Option<bool> {
        self.certificate.as_ref().map(|c| c.failure.is_none())
    }

    /// Assignments whose subassembly passes the AND/OR mechanism.
    pub fn assignments_passing(&self) -> usize {
        self.assignments.iter().filter(|a| a.passes).count()
    }

    /// Whether every check made passed.
    pub fn all_ok(&self) -> bool {
        let enumerated = self.assignments.iter().filter(|a| a.satisfies).count();
        let counted = !self.exhaustive
            || (self.satisfying_assignments == Some(BigUint::from(enumerated))
                && self.assignments_passing() == enumerated);
        self.valid
            && self.sidon
            && self.lemma
            && self.single_translation_split != Some(true)
            && self.certificate_verified() != Some(false)
            && self.assignments.iter().all(AssignmentCheck::consistent)
            && counted
    }
}

/// A tuple `(i, p, j, q)` violating the Lemma for parts at `x[0..parts]` and positions
/// `x[..]`: `p ≠ i`, `j ≠ i`, `q ≠ j` and `|(x_p − x_i) − (x_q − x_j)| < 8`.
///
/// Complexity: O(parts² · positions²).
///
/// ```
/// use apart::hardness::gadget::verify::lemma_violation;
/// assert_eq!(lemma_violation(&[0, 8, 24, 56], 3), None); // 8·(0, 1, 3, 7)
/// assert!(lemma_violation(&[0, 8, 16], 2).is_some()); // 8·(0, 1, 2): 1 − 0 = 2 − 1
/// ```
pub fn lemma_violation(x: &[i64], parts: usize) -> Option<[usize; 4]> {
    for i in 0..parts {
        for p in 0..x.len() {
            if p == i {
                continue;
            }
            for j in 0..parts {
                if j == i {
                    continue;
                }
                for q in 0..x.len() {
                    if q == j {
                        continue;
                    }
                    if ((x[p] - x[i]) - (x[q] - x[j])).abs() < 8 {
                        return Some([i, p, j, q]);
                    }
                }
            }
        }
    }
    None
}

fn point(t: [i64; 2]) -> RatPoint2 {
    [
        BigRational::from_integer(t[0].into()),
        BigRational::from_integer(t[1].into()),
    ]
}

/// Convex pieces (counter-clockwise integer polygons).
pub type Pieces = Vec<Vec<[BigInt; 2]>>;

/// Moving and fixed convex pieces of a subassembly (grid units = gadget units).
pub fn split_pieces(asm: &Assembly2, moving: &[usize]) -> (Pieces, Pieces) {
    let mut mv = Vec::new();
    let mut fx = Vec::new();
    for (i, p) in asm.parts.iter().enumerate() {
        if moving.contains(&i) {
            mv.extend(p.pieces.iter().cloned());
        } else {
            fx.extend(p.pieces.iter().cloned());
        }
    }
    (mv, fx)
}

fn translate(pieces: &[Vec<[BigInt; 2]>], t: [i64; 2]) -> Vec<Vec<[BigInt; 2]>> {
    pieces
        .iter()
        .map(|p| p.iter().map(|v| [&v[0] + t[0], &v[1] + t[1]]).collect())
        .collect()
}

/// The planner's verdicts on one assignment (free space of the selected subassembly).
pub fn check_assignment(g: &Gadget, asm: &Assembly2, assignment: &[bool]) -> AssignmentCheck {
    let sel = g.selection(assignment);
    let (mv, fx) = split_pieces(asm, &sel);
    let fs = FreeSpace2::translating(&mv, &fx).expect("pieces of a valid assembly are convex");
    assignment_verdict(g, &fs, assignment)
}

fn assignment_verdict(g: &Gadget, fs: &FreeSpace2, assignment: &[bool]) -> AssignmentCheck {
    let m = g.or_gates.len();
    let start = point(g.room_a_translation(0));
    let reach = |t: [i64; 2]| fs.connected(&start, &point(t)).unwrap_or(false);
    let leaves = reach([0, 0]);
    let passes = reach(g.room_a_translation(m));
    let first_blocked_gate = (0..m).find(|&j| !reach(g.room_b_translation(j)));
    let first_false_clause = g.cnf.clauses.iter().position(|c| {
        !c.iter()
            .any(|&l| assignment[l.unsigned_abs() as usize - 1] == (l > 0))
    });
    AssignmentCheck {
        assignment: assignment.to_vec(),
        satisfies: evaluate(&g.cnf, assignment),
        leaves_assignment: leaves,
        passes,
        first_blocked_gate,
        first_false_clause,
        free_space: fs.stats,
    }
}

/// Plans and certifies the removal of the subassembly an assignment selects.
pub fn removal_certificate(g: &Gadget, asm: &Assembly2, assignment: &[bool]) -> RemovalCertificate {
    removal_certificate_with_progress(g, asm, assignment, &mut |_, _, _| {})
}

/// One translation leg of a removal: the path found in the free space `fs` of `moving` among
/// `fixed` from the origin to `target` (empty when there is none), re-checked by the swept
/// collision test, and the first failure as a message (`what: error`, or "no translation
/// path `into` the cavity").
fn leg(
    fs: &FreeSpace2,
    moving: &[Vec<[BigInt; 2]>],
    fixed: &[Vec<[BigInt; 2]>],
    target: [i64; 2],
    what: &str,
    into: &str,
) -> (Vec<RatPoint2>, Option<String>) {
    match fs.path(&point([0, 0]), &point(target)) {
        Ok(Some(p)) => {
            let failed = check_translation_path(moving, fixed, &p)
                .err()
                .map(|e| format!("{what}: {e}"));
            (p, failed)
        }
        Ok(None) => (
            Vec::new(),
            Some(format!("no translation path {into} the cavity")),
        ),
        Err(e) => (Vec::new(), Some(format!("{what}: {e}"))),
    }
}

/// [`removal_certificate`], reporting the free-space stages.
pub fn removal_certificate_with_progress(
    g: &Gadget,
    asm: &Assembly2,
    assignment: &[bool],
    progress: &mut dyn FnMut(&'static str, usize, usize),
) -> RemovalCertificate {
    let sel = g.selection(assignment);
    let (mv, fx) = split_pieces(asm, &sel);
    let fs = FreeSpace2::with_progress(translation_obstacles(&mv, &fx), progress)
        .expect("pieces of a valid assembly are convex");
    let mut cert = RemovalCertificate {
        assignment: assignment.to_vec(),
        to_cavity: Vec::new(),
        rotation_center: g.rotation_center,
        rotation_radius2: BigInt::from(0),
        exit: Vec::new(),
        failure: None,
        free_space: [fs.stats, FreeSpaceStats::default()],
    };
    let fail = |c: &mut RemovalCertificate, m: String| {
        if c.failure.is_none() {
            c.failure = Some(m);
        }
    };
    let (path, failed) = leg(
        &fs,
        &mv,
        &fx,
        g.rotation_translation,
        "path to the cavity",
        "to",
    );
    cert.to_cavity = path;
    if let Some(m) = failed {
        fail(&mut cert, m);
    }
    let placed = translate(&mv, g.rotation_translation);
    let c = [
        BigInt::from(g.rotation_center[0]),
        BigInt::from(g.rotation_center[1]),
    ];
    match check_rotation_clearance(&placed, &fx, &c) {
        Ok(r2) => cert.rotation_radius2 = r2,
        Err(e) => fail(&mut cert, format!("rotation: {e}")),
    }
    let turned = rotate90(&placed, &c);
    let fs2 = FreeSpace2::with_progress(translation_obstacles(&turned, &fx), progress)
        .expect("pieces of a valid assembly are convex");
    cert.free_space[1] = fs2.stats;
    let (path, failed) = leg(
        &fs2,
        &turned,
        &fx,
        g.exit_translation,
        "exit path",
        "out of",
    );
    cert.exit = path;
    if let Some(m) = failed {
        fail(&mut cert, m);
    }
    // outside: the turned subassembly at the exit translation lies above the box
    let lowest = turned
        .iter()
        .flatten()
        .map(|v| &v[1] + g.exit_translation[1])
        .min()
        .unwrap_or_default();
    if lowest < BigInt::from(g.bounding_box.y1) {
        fail(&mut cert, "the exit position is not above the box".into());
    }
    cert
}

/// Whether the parts sit where the Appendix puts them: the bottom-left corner of the key
/// at `(x_0, 0)`, of `U_i` at `(x_i, 1)`, of `notU_i` at `(x_i, 0)`.
fn positions_match(g: &Gadget, asm: &Assembly2) -> bool {
    g.parts.iter().enumerate().all(|(k, p)| {
        let want = match p.role {
            Role::Frame => return true,
            Role::Key => [g.x[0], 0],
            Role::Tile { var, value } => [g.x[var], i64::from(value)],
        };
        let poly = &asm.parts[k].polygons[0];
        let minx = poly.iter().map(|v| v[0].clone()).min();
        let miny = poly.iter().map(|v| v[1].clone()).min();
        asm.grid.denominator == BigInt::from(1)
            && minx == Some(BigInt::from(want[0]))
            && miny == Some(BigInt::from(want[1]))
            && asm.parts[k].name == p.name
    })
}

/// Runs the verification; `progress(stage, done, total)` reports long stages
/// (`"single translation"`, `"certificate"`, `"assignments"`, and the free-space stages).
/// Fails only when the SAT solver exceeds [`VerifyOptions::solve_budget`].
pub fn verify(
    g: &Gadget,
    opts: &VerifyOptions,
    progress: &mut dyn FnMut(&'static str, usize, usize),
) -> Result<Verification, VerifyError> {
    let n = g.cnf.num_vars;
    let sidon = sidon_violation(&g.sequence.terms).is_none();
    let lemma_v = lemma_violation(&g.x, n + 1);
    let satisfying_assignments = count_models_bounded(&g.cnf, opts.count_budget);
    let model = solve_bounded(&g.cnf, opts.solve_budget)
        .0
        .ok_or(VerifyError::SolverBudget {
            decisions: opts.solve_budget,
        })?;
    let mut v = Verification {
        valid: false,
        invalid: None,
        sidon,
        lemma: lemma_v.is_none(),
        lemma_violation: lemma_v,
        single_translation_split: None,
        satisfiable: model.is_some(),
        satisfying_assignments,
        certificate: None,
        assignments: Vec::new(),
        exhaustive: false,
    };
    let asm = match g.assembly() {
        Ok(a) => a,
        Err(e) => {
            v.invalid = Some(e.to_string());
            return Ok(v);
        }
    };
    v.valid = positions_match(g, &asm);
    if !v.valid {
        v.invalid = Some("the parts are not at the positions x_i".into());
    }
    if opts.single_translation {
        progress("single translation", 0, 1);
        let ndbg = TranslationNdbg2::<Exact>::new(&asm).expect("integer gadget coordinates fit");
        let Ok(split) = partition_one(&ndbg, &PartSet::full(asm.parts.len()));
        v.single_translation_split = Some(split.is_some());
        progress("single translation", 1, 1);
    }
    if let (true, Some(a)) = (opts.certificate, &model) {
        progress("certificate", 0, 1);
        v.certificate = Some(removal_certificate_with_progress(g, &asm, a, progress));
        progress("certificate", 1, 1);
    }
    if n <= opts.exhaustive_up_to.min(MAX_EXHAUSTIVE) {
        v.exhaustive = true;
        let total = 1usize << n;
        for mask in 0..total {
            progress("assignments", mask, total);
            let a: Vec<bool> = (0..n).map(|i| mask >> i & 1 == 1).collect();
            v.assignments.push(check_assignment(g, &asm, &a));
        }
        progress("assignments", total, total);
    }
    Ok(v)
}
