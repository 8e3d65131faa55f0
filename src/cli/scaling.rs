//! `apart scaling [--dim 2|3] [--motion translation|infinitesimal] [--family F] [--json]`: how
//! the NDBG grows with the assembly.
//!
//! Wilson et al. (`000`, Section 5): n(n−1) blocked arcs on S¹ for n planar parts; on S²
//! an arrangement of complexity O(v⁴) for v vertices, and O(n²v⁴) time to partition. This
//! runs the planner on growing generated assemblies, prints what it built and how long it
//! took, and fits the exponent of each measure (least squares on log–log) to compare with
//! the bound. Times are wall-clock medians of a few runs: an experiment, not a test.

use super::{Error, Outcome};
use crate::blocking::{Ndbg, PartSet};
use crate::exact::Exact;
use crate::geom2::{Family, random_assembly, wall};
use crate::plan::{TranslationNdbg2, partition_one};
use serde_json::{Value, json};
use std::time::Instant;

/// Arguments of `apart scaling`.
#[derive(clap::Args, Debug)]
pub struct ScalingArgs {
    /// Dimension: 2 (planar, S¹) or 3 (polyhedral, S²).
    #[arg(long, default_value_t = 2)]
    pub dim: u8,
    /// Family: 2D `wall` or a random family (rectangles, polyominoes, triangles, mixed); 3D
    /// `stack`, `slab`, `wall` (brick wall) or `boxes` (random box grids).
    #[arg(long, default_value = "wall")]
    pub family: String,
    /// Largest number of parts (2D).
    #[arg(long, default_value_t = 1000)]
    pub max_parts: usize,
    /// Repetitions per size (the median is reported).
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
    /// `translation` (default: `--dim` picks S¹ or S²) or `infinitesimal` (the arrangement of
    /// point-plane constraints on S⁵ against their number c; families `points`, `faces`,
    /// `random`).
    #[arg(long, default_value = "translation")]
    pub motion: String,
    /// Largest number of point-plane constraints (`--motion infinitesimal`).
    #[arg(long, default_value_t = 24)]
    pub max_rows: usize,
    /// Enumerate the faces (f-vector, cells) only up to this many (`--motion infinitesimal`).
    #[arg(long, default_value_t = 3_000_000)]
    pub max_faces: usize,
}

/// Least-squares slope of log y against log x.
pub fn fitted_exponent(points: &[(f64, f64)]) -> Option<f64> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, my) = (sx / n, sy / n);
    let num: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let den: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    if den == 0.0 { None } else { Some(num / den) }
}

pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn planar(args: &ScalingArgs) -> Result<Vec<Value>, Error> {
    let mut rows = Vec::new();
    let sizes: Vec<usize> = [10usize, 20, 40, 80, 160, 320, 640, 1000, 2000, 4000]
        .into_iter()
        .filter(|&s| s <= args.max_parts)
        .collect();
    for target in sizes {
        let g = if args.family == "wall" {
            let cols = ((target as f64 / 2.0).sqrt().round() as usize).max(2) * 2;
            let r = (target / cols).max(1);
            wall(r, cols)
        } else {
            let fam = Family::ALL
                .into_iter()
                .find(|f| f.name() == args.family)
                .ok_or_else(|| {
                    Error::new(format!(
                        "scaling: unknown family {}",
                        crate::exact::text::quote_with(&args.family, '\'')
                    ))
                })?;
            random_assembly(fam, target, 1)
        };
        let asm = g
            .assembly()
            .map_err(|e| Error::new(format!("scaling: {e}")))?;
        let n = asm.parts.len();
        let v: usize = asm
            .parts
            .iter()
            .flat_map(|p| p.polygons.iter())
            .map(|r| r.len())
            .sum();
        let mut times = Vec::new();
        let mut stats = None;
        for _ in 0..args.repeat.max(1) {
            let t = Instant::now();
            let ndbg =
                TranslationNdbg2::<Exact>::new(&asm).map_err(|e| Error::new(e.to_string()))?;
            let Ok(split) = partition_one(&ndbg, &PartSet::full(n));
            times.push(t.elapsed().as_secs_f64() * 1e3);
            stats = Some((
                ndbg.arrangement.arcs.len(),
                ndbg.cell_count(),
                ndbg.piece_pairs,
                split.is_some(),
            ));
        }
        let (arcs, cells, pairs, yes) = stats.expect("one run");
        rows.push(json!({"parts": n, "vertices": v, "piece_pairs": pairs, "arcs": arcs, "cells": cells, "partitionable": yes, "ms": median(times)}));
    }
    Ok(rows)
}

/// Runs `apart scaling`.
pub fn run(args: &ScalingArgs) -> Result<Outcome, Error> {
    let infinitesimal = match args.motion.as_str() {
        "translation" => false,
        "infinitesimal" => true,
        m => {
            return Err(Error::new(format!(
                "scaling: --motion must be translation or infinitesimal, not {m}"
            )));
        }
    };
    let family = if infinitesimal && args.family == "wall" {
        "points"
    } else {
        args.family.as_str()
    };
    let rows = match args.dim {
        _ if infinitesimal => {
            super::scaling_inf::infinitesimal(family, args.max_rows, args.max_faces, args.repeat)?
        }
        2 => planar(args)?,
        3 => super::scaling3::polyhedral(&args.family, args.repeat)?,
        d => {
            return Err(Error::new(format!(
                "scaling: --dim must be 2 or 3, not {d}"
            )));
        }
    };
    let x_key = if infinitesimal {
        "rows"
    } else if args.dim == 2 {
        "parts"
    } else {
        "vertices"
    };
    let points = |key: &str| -> Vec<(f64, f64)> {
        rows.iter()
            .map(|r| {
                (
                    r[x_key].as_f64().unwrap_or(0.0),
                    r[key].as_f64().unwrap_or(0.0),
                )
            })
            .filter(|(x, y)| *x > 0.0 && *y > 0.0)
            .collect()
    };
    let fit = |key: &str| fitted_exponent(&points(key));
    // the slope between the two largest sizes measured: how far from the asymptote the
    // fitted range is (C(c, 5) has slope 5 + 10/c + … at c)
    let local = |key: &str| {
        let mut p = points(key);
        p.sort_by(|a, b| a.0.total_cmp(&b.0));
        p.dedup_by(|a, b| a.0 == b.0);
        (p.len() >= 2)
            .then(|| fitted_exponent(&p[p.len() - 2..]))
            .flatten()
    };
    let measures: &[&str] = if infinitesimal {
        &[
            "general_position_cells",
            "cells",
            "general_position_rays",
            "rays",
            "faces",
            "arrangement_ms",
            "rays_ms",
            "search_ms",
        ]
    } else if args.dim == 2 {
        &["arcs", "cells", "ms"]
    } else {
        &["cells", "ms"]
    };
    let fits: serde_json::Map<String, Value> = measures
        .iter()
        .map(|k| (k.to_string(), json!(fit(k))))
        .collect();
    let locals: serde_json::Map<String, Value> = measures
        .iter()
        .map(|k| (k.to_string(), json!(local(k))))
        .collect();
    let bound = if infinitesimal {
        "arrangement on S⁵ of c point-plane constraints: O(c⁵) cells, built in O(c⁵); locally free subassembly in O(m·c⁵) (Section 6)"
    } else if args.dim == 2 {
        "arcs O(n²) (n(n−1) part pairs, Section 5); cells O(n²); partition O(n²·(log n + q²)) + visits"
    } else {
        "arrangement O(v⁴) cells; partition O(n²v⁴) (Section 5)"
    };
    if args.json {
        let out = json!({"dim": if infinitesimal { 6 } else { args.dim }, "motion": args.motion, "family": family, "rows": rows, "fitted_exponents": fits, "local_exponents": locals, "against": x_key, "bound": bound});
        return super::print_out(&(serde_json::to_string_pretty(&out).expect("json") + "\n"))
            .map(|_| Outcome::Yes);
    }
    let mut s = String::new();
    let keys: Vec<&str> = if infinitesimal {
        vec![
            "rows",
            "pairs",
            "hyperplanes",
            "lineality",
            "rays",
            "general_position_rays",
            "cells",
            "general_position_cells",
            "faces",
            "splits",
            "arrangement_ms",
            "rays_ms",
            "search_ms",
        ]
    } else if args.dim == 2 {
        vec![
            "parts",
            "vertices",
            "piece_pairs",
            "arcs",
            "cells",
            "partitionable",
            "ms",
        ]
    } else {
        vec![
            "parts",
            "pieces",
            "vertices",
            "piece_pairs",
            "vertices_s2",
            "edges_s2",
            "faces_s2",
            "cells",
            "splits",
            "ms",
        ]
    };
    let width = |k: &str| (k.len() + 2).max(14);
    s.push_str(
        &keys
            .iter()
            .map(|k| format!("{k:>w$}", w = width(k)))
            .collect::<String>(),
    );
    s.push('\n');
    for r in &rows {
        for k in &keys {
            let v = &r[*k];
            let cell = match v.as_f64() {
                Some(f) if v.is_f64() => format!("{f:.1}"),
                _ => v.to_string(),
            };
            s.push_str(&format!("{cell:>w$}", w = width(k)));
        }
        s.push('\n');
    }
    for (k, v) in &fits {
        s.push_str(&format!(
            "fitted exponent of {k} against {x_key}: {} (between the two largest sizes: {})\n",
            v.as_f64()
                .map(|f| format!("{f:.2}"))
                .unwrap_or_else(|| "n/a".into()),
            locals[k]
                .as_f64()
                .map(|f| format!("{f:.2}"))
                .unwrap_or_else(|| "n/a".into())
        ));
    }
    s.push_str(&format!("bound: {bound}\n"));
    super::print_out(&s).map(|_| Outcome::Yes)
}
