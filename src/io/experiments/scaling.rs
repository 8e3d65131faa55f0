//! The answer of `apart scaling` ([`crate::experiments::scaling`]) as JSON and as a text
//! table, the space its flags choose ([`space`]) and its refusals ([`scaling_error`]).

use crate::exact::text::quote_with;
use crate::experiments::scaling::{
    Fit, InfinitesimalRow, PlanarRow, Rows, ScalingError, ScalingReport, Space, SpatialRow,
    infinitesimal, spatial,
};
use serde_json::{Map, Value, json};
use std::fmt;

/// Flags that choose no space.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SpaceError {
    /// `--motion translation` with a dimension other than 2 or 3.
    Dimension(u8),
    /// A motion other than `translation` or `infinitesimal`.
    Motion(String),
}

impl fmt::Display for SpaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SpaceError::Dimension(d) => write!(f, "scaling: --dim must be 2 or 3, not {d}"),
            SpaceError::Motion(m) => write!(
                f,
                "scaling: --motion must be translation or infinitesimal, not {m}"
            ),
        }
    }
}

impl std::error::Error for SpaceError {}

/// The space of `--motion` (`translation` or `infinitesimal`) and `--dim` (2 or 3, for
/// translations).
pub fn space(motion: &str, dim: u8) -> Result<Space, SpaceError> {
    match (motion, dim) {
        ("infinitesimal", _) => Ok(Space::Infinitesimal),
        ("translation", 2) => Ok(Space::Planar),
        ("translation", 3) => Ok(Space::Spatial),
        ("translation", d) => Err(SpaceError::Dimension(d)),
        (m, _) => Err(SpaceError::Motion(m.to_string())),
    }
}

/// Why `apart scaling` refused or failed, naming the flags of an unknown family's space.
pub fn scaling_error(e: &ScalingError) -> String {
    match e {
        ScalingError::UnknownFamily { space, family } => {
            let q = quote_with(family, '\'');
            match space {
                Space::Planar => format!("scaling: unknown family {q}"),
                Space::Spatial => format!(
                    "scaling --dim 3: unknown family {q} ({})",
                    spatial::FAMILIES.join(", ")
                ),
                Space::Infinitesimal => format!(
                    "scaling --motion infinitesimal: unknown family {q} ({})",
                    infinitesimal::FAMILIES.join(", ")
                ),
            }
        }
        ScalingError::Kernel(e) => e.to_string(),
        e => format!("scaling: {e}"),
    }
}

fn planar_json(r: &PlanarRow) -> Value {
    json!({"parts": r.parts, "vertices": r.vertices, "piece_pairs": r.piece_pairs, "arcs": r.arcs, "cells": r.cells, "partitionable": r.partitionable, "ms": r.ms,
        "naive_ms": r.naive_ms, "all_ms": r.all_ms, "naive_all_ms": r.naive_all_ms, "sequence_ms": r.sequence_ms, "naive_sequence_ms": r.naive_sequence_ms})
}

fn spatial_json(r: &SpatialRow) -> Value {
    json!({
        "parts": r.parts, "pieces": r.pieces, "vertices": r.vertices, "piece_pairs": r.piece_pairs,
        "vertices_s2": r.vertices_s2, "edges_s2": r.edges_s2, "faces_s2": r.faces_s2, "cells": r.cells, "splits": r.splits, "ms": r.ms,
    })
}

fn infinitesimal_json(r: &InfinitesimalRow) -> Value {
    json!({
        "rows": r.rows,
        "contacts": r.contacts,
        "parts": r.parts,
        "pairs": r.pairs,
        "hyperplanes": r.hyperplanes,
        "lineality": r.lineality,
        "f_vector": r.f_vector,
        "rays": r.rays,
        "cells": r.cells,
        "faces": r.faces,
        "general_position_cells": r.general_position_cells,
        "general_position_rays": r.general_position_rays,
        "rays_visited": r.rays_visited,
        "splits": r.splits,
        "arrangement_ms": r.arrangement_ms,
        "rays_ms": r.rays_ms,
        "search_ms": r.search_ms,
    })
}

/// The rows as JSON objects.
pub fn rows_json(rows: &Rows) -> Vec<Value> {
    match rows {
        Rows::Planar(r) => r.iter().map(planar_json).collect(),
        Rows::Spatial(r) => r.iter().map(spatial_json).collect(),
        Rows::Infinitesimal(r) => r.iter().map(infinitesimal_json).collect(),
    }
}

/// The fitted exponents over every size and between the two largest, by measure.
fn fits_json(fits: &[Fit]) -> (Map<String, Value>, Map<String, Value>) {
    let whole = fits
        .iter()
        .map(|f| (f.measure.to_string(), json!(f.whole)))
        .collect();
    let local = fits
        .iter()
        .map(|f| (f.measure.to_string(), json!(f.local)))
        .collect();
    (whole, local)
}

/// The report as JSON: the rows, the fitted exponents, what they are fitted against and
/// the papers' bound; for the planar space also the times' exponents against the
/// arrangement's arcs and cells (`fitted_exponents_against_cells`, …).
pub fn report_json(r: &ScalingReport) -> Value {
    let (fits, locals) = fits_json(&r.fits);
    let (dim, motion) = match r.space {
        Space::Planar => (2, "translation"),
        Space::Spatial => (3, "translation"),
        Space::Infinitesimal => (6, "infinitesimal"),
    };
    let mut out = json!({"dim": dim, "motion": motion, "family": r.family, "rows": rows_json(&r.rows), "fitted_exponents": fits, "local_exponents": locals, "against": r.space.against(), "bound": r.space.bound()});
    for (x, f) in &r.also {
        let (fits, locals) = fits_json(f);
        out[format!("fitted_exponents_against_{x}")] = Value::Object(fits);
        out[format!("local_exponents_against_{x}")] = Value::Object(locals);
    }
    out
}

/// The columns of the text table.
fn columns(space: Space) -> &'static [&'static str] {
    match space {
        Space::Infinitesimal => &[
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
        ],
        Space::Planar => &[
            "parts",
            "vertices",
            "piece_pairs",
            "arcs",
            "cells",
            "partitionable",
            "ms",
            "naive_ms",
            "all_ms",
            "naive_all_ms",
            "sequence_ms",
            "naive_sequence_ms",
        ],
        Space::Spatial => &[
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
        ],
    }
}

/// The report as text: a table of the rows (times with one decimal, `null` where not
/// measured), then the fitted exponents and the bound.
pub fn report_text(r: &ScalingReport) -> String {
    let rows = rows_json(&r.rows);
    let (fits, locals) = fits_json(&r.fits);
    let keys = columns(r.space);
    let mut s = String::new();
    let width = |k: &str| (k.len() + 2).max(14);
    s.push_str(
        &keys
            .iter()
            .map(|k| format!("{k:>w$}", w = width(k)))
            .collect::<String>(),
    );
    s.push('\n');
    for row in &rows {
        for k in keys {
            let v = &row[*k];
            let cell = match v.as_f64() {
                Some(f) if v.is_f64() => format!("{f:.1}"),
                _ => v.to_string(),
            };
            s.push_str(&format!("{cell:>w$}", w = width(k)));
        }
        s.push('\n');
    }
    let x_key = r.space.against();
    let two = |v: &Value| {
        v.as_f64()
            .map(|f| format!("{f:.2}"))
            .unwrap_or_else(|| "n/a".into())
    };
    let mut fitted = vec![(x_key, fits, locals)];
    for (x, f) in &r.also {
        let (fits, locals) = fits_json(f);
        fitted.push((x, fits, locals));
    }
    for (x_key, fits, locals) in &fitted {
        for (k, v) in fits {
            s.push_str(&format!(
                "fitted exponent of {k} against {x_key}: {} (between the two largest sizes: {})\n",
                two(v),
                two(&locals[k])
            ));
        }
    }
    s.push_str(&format!("bound: {}\n", r.space.bound()));
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spaces() {
        assert_eq!(space("translation", 2), Ok(Space::Planar));
        assert_eq!(space("translation", 3), Ok(Space::Spatial));
        assert_eq!(space("infinitesimal", 7), Ok(Space::Infinitesimal));
        let e = space("translation", 4).unwrap_err();
        assert_eq!(e.to_string(), "scaling: --dim must be 2 or 3, not 4");
        let e = space("rotation", 2).unwrap_err();
        assert_eq!(
            e.to_string(),
            "scaling: --motion must be translation or infinitesimal, not rotation"
        );
    }
}
