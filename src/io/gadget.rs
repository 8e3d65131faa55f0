//! The 3-SAT gadget ([`crate::hardness::gadget`]) as files and answers: its assembly JSON
//! with the parts' roles and the gadget's metadata (`apart gadget`), and its verification
//! as JSON and as text (`apart gadget verify`). Its picture is [`crate::io::svg::gadget`].

use crate::hardness::gadget::{Gadget, Rect, RegionKind, Role, Verification};
use crate::hardness::sidon::SidonKind;
use crate::io::assembly2_to_json;
use crate::io::json::int_json;
use crate::motion::FreeSpaceStats;
use num_bigint::BigInt;
use serde_json::{Value, json};
use std::fmt::Write;

fn rect_json(r: &Rect) -> Value {
    json!([[r.x0, r.y0], [r.x1, r.y1]])
}

/// What a part of the gadget is for, in words.
pub fn role_text(r: Role) -> String {
    match r {
        Role::Frame => "outside box and every wall (one rigid part)".into(),
        Role::Key => "key: blocks the exit corridor".into(),
        Role::Tile { var, value } => {
            format!("assignment rectangle: u{var} = {value}")
        }
    }
}

/// The gadget's metadata, stored next to the parts (unknown keys are ignored by readers).
pub fn gadget_json(g: &Gadget, sequence: SidonKind) -> Value {
    json!({
        "variables": g.cnf.num_vars,
        "clauses": g.cnf.clauses,
        "sequence": {"kind": sequence.name(), "prime": g.sequence.prime, "a": g.sequence.terms},
        "x": g.x,
        "subassembly_length": g.length,
        "bounding_box": rect_json(&g.bounding_box),
        "cavity": rect_json(&g.cavity),
        "rotation_center": g.rotation_center,
        "rotation_translation": g.rotation_translation,
        "exit_translation_after_turn": g.exit_translation,
        "and_or_start_translation": g.room_a_translation(0),
        "and_or_goal_translation": g.room_a_translation(g.or_gates.len()),
        "or_gates": g.or_gates.iter().map(|o| json!({
            "clause": o.clause,
            "room_a": rect_json(&o.room_a),
            "room_b": rect_json(&o.room_b),
            "branch_levels": o.branch_levels,
            "gate_a_x": o.gate_a_x,
        })).collect::<Vec<_>>(),
        "regions": g.regions.iter().map(|r| json!({
            "label": r.label,
            "kind": match r.kind { RegionKind::Space => "space", RegionKind::Gate => "gate" },
            "rect": rect_json(&r.rect),
        })).collect::<Vec<_>>(),
    })
}

/// The line `apart gadget -o FILE` prints once the document is written to `path`: the
/// gadget's title, parts, vertices and largest coordinate.
pub fn written_line(g: &Gadget, path: &std::path::Path) -> String {
    format!(
        "{}: {} parts, {} vertices, largest coordinate {} → {}\n",
        g.title(),
        g.parts.len(),
        g.vertex_count(),
        g.max_coordinate(),
        path.display()
    )
}

/// The gadget as a planar assembly document (readable by every planar subcommand), each
/// part with its role, and the metadata under `"gadget"`.
pub fn gadget_document(g: &Gadget, asm: &crate::geom2::Assembly2, sequence: SidonKind) -> Value {
    let mut doc = assembly2_to_json(asm);
    if let Some(parts) = doc["parts"].as_array_mut() {
        for (p, gp) in parts.iter_mut().zip(&g.parts) {
            p["role"] = json!(role_text(gp.role));
        }
    }
    doc["gadget"] = gadget_json(g, sequence);
    doc
}

fn stats_json(s: &FreeSpaceStats) -> Value {
    json!({
        "obstacles": s.obstacles,
        "obstacle_bits": s.obstacle_bits,
        "machine_integers": s.machine_integers,
        "obstacle_edges": s.obstacle_edges,
        "vertices": s.vertices,
        "edges": s.edges,
        "trapezoids": s.trapezoids,
        "free_trapezoids": s.free_trapezoids,
        "components": s.components,
    })
}

/// A verified gadget, for printing.
pub struct VerifyReport<'a> {
    /// The gadget.
    pub gadget: &'a Gadget,
    /// Its verification.
    pub verification: &'a Verification,
    /// Where the formula came from (a file name or `--random N,M,SEED`).
    pub label: &'a str,
    /// The Sidon construction of the positions.
    pub sequence: SidonKind,
    /// Assignments were checked exhaustively up to this many variables.
    pub exhaustive_up_to: usize,
    /// Seconds the verification took.
    pub seconds: f64,
}

/// The verification as JSON: the checks (a)–(d) of `proofs/np_hardness.md`, the
/// certificate, and every assignment checked.
pub fn verification_json(r: &VerifyReport) -> Value {
    let (g, v) = (r.gadget, r.verification);
    let cert = v.certificate.as_ref();
    json!({
        "valid": v.valid,
        "lemma": v.lemma,
        "satisfiable": v.satisfiable,
        "certificate_verified": v.certificate_verified(),
        "assignments_checked": v.assignments.len(),
        "assignments_passing": v.assignments_passing(),
        "satisfying_assignments": v.satisfying_assignments.as_ref().map(|c| int_json(&BigInt::from(c.clone()))),
        "ok": v.all_ok(),
        "exhaustive": v.exhaustive,
        "sidon": v.sidon,
        "lemma_violation": v.lemma_violation,
        "single_translation_split": v.single_translation_split,
        "invalid": v.invalid,
        "variables": g.cnf.num_vars,
        "clauses": g.cnf.clauses.len(),
        "sequence": {"kind": r.sequence.name(), "a": g.sequence.terms},
        "gadget": {"parts": g.parts.len(), "vertices": g.vertex_count(), "max_coordinate": g.max_coordinate()},
        "certificate": cert.map(|c| json!({
            "assignment": c.assignment,
            "to_cavity_points": c.to_cavity.len(),
            "exit_points": c.exit.len(),
            "rotation_center": c.rotation_center,
            "rotation_radius2": int_json(&c.rotation_radius2),
            "failure": c.failure,
            "free_space": c.free_space.iter().map(stats_json).collect::<Vec<_>>(),
        })),
        "assignments": v.assignments.iter().map(|a| json!({
            "assignment": a.assignment,
            "satisfies": a.satisfies,
            "leaves_assignment_mechanism": a.leaves_assignment,
            "passes_and_or": a.passes,
            "first_blocked_gate": a.first_blocked_gate.map(|j| j + 1),
            "first_false_clause": a.first_false_clause.map(|j| j + 1),
            "free_space": stats_json(&a.free_space),
        })).collect::<Vec<_>>(),
        "seconds": r.seconds,
    })
}

/// The verification as text: one line per check, marked `ok` or `FAIL`.
pub fn verification_text(r: &VerifyReport) -> String {
    let (g, v, label) = (r.gadget, r.verification, r.label);
    let checked = v.assignments.len();
    let passing = v.assignments_passing();
    let mark = |b: bool| if b { "ok  " } else { "FAIL" };
    let mut t = String::new();
    let _ = writeln!(t, "{} ({label})", g.title());
    let _ = writeln!(
        t,
        "{} (a) valid assembly, parts at x_i = 8·a_i: {} parts, {} vertices, largest coordinate {}",
        mark(v.valid),
        g.parts.len(),
        g.vertex_count(),
        g.max_coordinate()
    );
    let _ = writeln!(
        t,
        "{} (b) distinct differences and the Appendix's Lemma for x = {:?}",
        mark(v.sidon && v.lemma),
        g.x
    );
    if let Some(split) = v.single_translation_split {
        let _ = writeln!(
            t,
            "{} no split by a single translation (every part enclosed)",
            mark(!split)
        );
    }
    match v.certificate.as_ref() {
        Some(c) => {
            let _ = writeln!(
                t,
                "{} (c) satisfiable; removal of the selected subassembly certified: {} + {} path points, turn of radius² {} about {:?}{}",
                mark(c.failure.is_none()),
                c.to_cavity.len(),
                c.exit.len(),
                c.rotation_radius2,
                c.rotation_center,
                c.failure
                    .as_ref()
                    .map(|f| format!(" — {f}"))
                    .unwrap_or_default()
            );
        }
        None => {
            let _ = writeln!(t, "     (c) unsatisfiable: no certificate to check");
        }
    }
    if v.exhaustive {
        let consistent = v.assignments.iter().all(|a| a.consistent());
        let _ = writeln!(
            t,
            "{} (d) {checked} assignments: {passing} pass the AND/OR mechanism, {} satisfy the formula; each blocked at its first false clause",
            mark(consistent && v.satisfying_assignments == Some(passing.into())),
            v.satisfying_assignments
                .as_ref()
                .map(|c| c.to_string())
                .unwrap_or("? (count budget exceeded)".into())
        );
    } else {
        let _ = writeln!(
            t,
            "     (d) skipped: {} variables > --exhaustive-up-to {}",
            g.cnf.num_vars, r.exhaustive_up_to
        );
    }
    let _ = writeln!(
        t,
        "{} in {:.2} s",
        if v.all_ok() {
            "verified"
        } else {
            "NOT verified"
        },
        r.seconds
    );
    t
}
