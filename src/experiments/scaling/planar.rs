//! Planar scaling (Wilson et al., `000`, Section 5): the NDBG on S¹ of growing walls and
//! random families, against the number n of parts (n(n−1) blocked arcs).

use super::{Row, ScalingError, Space};
use crate::blocking::{Ndbg, PartSet};
use crate::exact::Exact;
use crate::experiments::fit::median;
use crate::families::{Family, random_assembly, wall};
use crate::plan::{TranslationNdbg2, partition_one};
use std::time::Instant;

/// The sizes tried (numbers of parts), up to the largest asked for.
pub const SIZES: [usize; 10] = [10, 20, 40, 80, 160, 320, 640, 1000, 2000, 4000];

/// The planar families: `wall` and the random families of [`Family::ALL`].
pub fn family_names() -> Vec<&'static str> {
    std::iter::once("wall")
        .chain(Family::ALL.iter().map(|f| f.name()))
        .collect()
}

/// One size of the planar experiment.
#[derive(Clone, Debug)]
pub struct PlanarRow {
    /// Parts.
    pub parts: usize,
    /// Polygon vertices.
    pub vertices: usize,
    /// Pairs of convex pieces of different parts.
    pub piece_pairs: usize,
    /// Blocked arcs on S¹.
    pub arcs: usize,
    /// Cells of the arrangement on S¹.
    pub cells: usize,
    /// Whether a split by one translation exists.
    pub partitionable: bool,
    /// Median milliseconds to build the NDBG and find one split.
    pub ms: f64,
}

impl Row for PlanarRow {
    fn value(&self, key: &str) -> Option<f64> {
        Some(match key {
            "parts" => self.parts as f64,
            "vertices" => self.vertices as f64,
            "piece_pairs" => self.piece_pairs as f64,
            "arcs" => self.arcs as f64,
            "cells" => self.cells as f64,
            "ms" => self.ms,
            _ => return None,
        })
    }
}

/// Rows of the planar experiment: assemblies of the family with up to `max_parts` parts.
pub fn rows(family: &str, max_parts: usize, repeat: usize) -> Result<Vec<PlanarRow>, ScalingError> {
    let mut rows = Vec::new();
    for target in SIZES.into_iter().filter(|&s| s <= max_parts) {
        let g = if family == "wall" {
            let cols = ((target as f64 / 2.0).sqrt().round() as usize).max(2) * 2;
            let r = (target / cols).max(1);
            wall(r, cols)
        } else {
            let fam = Family::ALL
                .into_iter()
                .find(|f| f.name() == family)
                .ok_or_else(|| ScalingError::UnknownFamily {
                    space: Space::Planar,
                    family: family.to_string(),
                })?;
            random_assembly(fam, target, 1)
        };
        let asm = g.assembly().map_err(ScalingError::Planar)?;
        let n = asm.parts.len();
        let vertices: usize = asm
            .parts
            .iter()
            .flat_map(|p| p.polygons.iter())
            .map(|r| r.len())
            .sum();
        let mut times = Vec::new();
        let mut stats = None;
        for _ in 0..repeat.max(1) {
            let t = Instant::now();
            let ndbg = TranslationNdbg2::<Exact>::new(&asm).map_err(ScalingError::Kernel)?;
            let Ok(split) = partition_one(&ndbg, &PartSet::full(n));
            times.push(t.elapsed().as_secs_f64() * 1e3);
            stats = Some((
                ndbg.arrangement.arcs.len(),
                ndbg.cell_count(),
                ndbg.piece_pairs,
                split.is_some(),
            ));
        }
        let (arcs, cells, piece_pairs, partitionable) = stats.expect("one run");
        rows.push(PlanarRow {
            parts: n,
            vertices,
            piece_pairs,
            arcs,
            cells,
            partitionable,
            ms: median(times).expect("one run"),
        });
    }
    Ok(rows)
}
