//! Planar scaling (Wilson et al., `000`, Section 5; Latombe, Wilson & Cazals, `002`,
//! Section 3): the NDBG on S¹ of growing walls and random families, against the number n
//! of parts (n(n−1) blocked arcs) and the size of the arrangement (arcs, cells). Three
//! questions are timed on the exact and on the naive kernel, each from the assembly (the
//! NDBG built anew): one split (`partition_one`), every split up to [`ALL_CAP`] with their
//! free sets (`partition --all`), a full disassembly with each step's free set and motion
//! (`sequence`).

use super::{Row, ScalingError, Space};
use crate::blocking::{Ndbg, PartSet};
use crate::exact::{Exact, Kernel, NaiveF64};
use crate::experiments::fit::median;
use crate::families::{Family, random_assembly, wall};
use crate::geom2::Assembly2;
use crate::plan::{TranslationNdbg2, disassemble, partition_all, partition_one};
use std::time::Instant;

/// The cap on the splits listed by the `all_ms` measures (the CLI's `--cap` default).
pub const ALL_CAP: usize = 10_000;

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
    /// Median milliseconds to build the NDBG and find one split (exact kernel).
    pub ms: f64,
    /// The same on the naive kernel.
    pub naive_ms: f64,
    /// Median milliseconds to build the NDBG and list every split up to [`ALL_CAP`] with its
    /// free set (exact kernel).
    pub all_ms: f64,
    /// The same on the naive kernel.
    pub naive_all_ms: f64,
    /// Median milliseconds to build the NDBG and find a full disassembly, each step with its
    /// free set and motion (exact kernel).
    pub sequence_ms: f64,
    /// The same on the naive kernel.
    pub naive_sequence_ms: f64,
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
            "naive_ms" => self.naive_ms,
            "all_ms" => self.all_ms,
            "naive_all_ms" => self.naive_all_ms,
            "sequence_ms" => self.sequence_ms,
            "naive_sequence_ms" => self.naive_sequence_ms,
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
        let ndbg = TranslationNdbg2::<Exact>::new(&asm).map_err(ScalingError::Kernel)?;
        let Ok(split) = partition_one(&ndbg, &PartSet::full(n));
        let exact = times::<Exact>(&asm, repeat)?;
        let naive = times::<NaiveF64>(&asm, repeat)?;
        rows.push(PlanarRow {
            parts: n,
            vertices,
            piece_pairs: ndbg.piece_pairs,
            arcs: ndbg.arrangement.arcs.len(),
            cells: ndbg.cell_count(),
            partitionable: split.is_some(),
            ms: exact[0],
            naive_ms: naive[0],
            all_ms: exact[1],
            naive_all_ms: naive[1],
            sequence_ms: exact[2],
            naive_sequence_ms: naive[2],
        });
    }
    Ok(rows)
}

/// Median milliseconds over `repeat` runs of each question on kernel `K`, from the
/// assembly: one split, every split up to [`ALL_CAP`] with its free set, a full disassembly
/// with each step's free set and motion.
fn times<K: Kernel>(asm: &Assembly2, repeat: usize) -> Result<[f64; 3], ScalingError> {
    let n = asm.parts.len();
    let whole = PartSet::full(n);
    let build = || TranslationNdbg2::<K>::new(asm).map_err(ScalingError::Kernel);
    let mut runs: [Vec<f64>; 3] = Default::default();
    for _ in 0..repeat.max(1) {
        let t = Instant::now();
        let ndbg = build()?;
        let Ok(one) = partition_one(&ndbg, &whole);
        std::hint::black_box(one);
        runs[0].push(t.elapsed().as_secs_f64() * 1e3);

        let t = Instant::now();
        let ndbg = build()?;
        let Ok(all) = partition_all(&ndbg, &whole, ALL_CAP);
        let sides: Vec<(&PartSet, &PartSet)> =
            all.splits.iter().map(|s| (&s.moving, &s.rest)).collect();
        std::hint::black_box(ndbg.free_sets(&sides, &mut |_, _| {}));
        runs[1].push(t.elapsed().as_secs_f64() * 1e3);

        let t = Instant::now();
        let ndbg = build()?;
        let Ok(found) = disassemble(&ndbg, &whole);
        let steps = match found {
            Ok(steps) => steps,
            Err(stuck) => stuck.steps,
        };
        for step in &steps {
            let s = &step.split;
            let free = ndbg.free_set(&s.moving, &s.rest);
            let motion = ndbg.pick_motion(&free);
            std::hint::black_box(motion.unwrap_or_else(|| ndbg.cell_motion(s.cell, s.reversed)));
        }
        runs[2].push(t.elapsed().as_secs_f64() * 1e3);
    }
    Ok(runs.map(|r| median(r).expect("one run")))
}
