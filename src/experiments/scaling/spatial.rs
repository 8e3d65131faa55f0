//! Polyhedral scaling (Wilson et al., `000`, Section 5): the arrangement on S² and the
//! planner's time against the number v of vertices (O(v⁴) cells, O(n²v⁴) time).

use super::{Row, ScalingError, Space};
use crate::blocking::{Ndbg, PartSet};
use crate::exact::Exact;
use crate::experiments::fit::median;
use crate::families::{
    BoxGridParams, box_stack, brick_wall, cube_slab, random_box_assembly, random_quaternion,
    transform_parts,
};
use crate::geom3::{Assembly3, Assembly3Error, PartInput3};
use crate::plan::{TranslationNdbg3, partition_all, partition_one};
use num_rational::BigRational;
use std::time::Instant;

/// The polyhedral families (`brick-wall` is another name of `wall`).
pub const FAMILIES: &[&str] = &["stack", "slab", "wall", "boxes", "boxes-rotated", "convex"];

fn family(name: &str) -> Result<Vec<Vec<PartInput3>>, ScalingError> {
    Ok(match name {
        "stack" => [2, 4, 8, 16, 32, 64]
            .iter()
            .map(|&n| box_stack(n))
            .collect(),
        "slab" => [2, 3, 4, 5, 6, 7].iter().map(|&n| cube_slab(n)).collect(),
        "wall" | "brick-wall" => [(2, 2), (2, 3), (3, 3), (3, 4), (4, 4), (4, 5)]
            .iter()
            .map(|&(r, b)| brick_wall(r, b, 1))
            .collect(),
        "boxes" | "boxes-rotated" => [
            (2u32, 3usize, 6usize),
            (3, 5, 14),
            (4, 8, 30),
            (5, 12, 60),
            (6, 16, 100),
        ]
        .iter()
        .map(|&(k, parts, boxes)| {
            let p = random_box_assembly(
                &BoxGridParams {
                    k,
                    parts,
                    boxes,
                    empty_percent: 20,
                },
                7,
            );
            if name == "boxes-rotated" {
                let t = [
                    BigRational::new(1.into(), 3.into()),
                    BigRational::new((-2).into(), 7.into()),
                    BigRational::new(5.into(), 11.into()),
                ];
                transform_parts(&p, random_quaternion(7, 9), &t)
            } else {
                p
            }
        })
        .collect(),
        "convex" => [2usize, 3, 4, 6, 8, 11, 16, 22, 32]
            .iter()
            .map(|&n| random_convex_parts(n, 7))
            .collect(),
        other => {
            return Err(ScalingError::UnknownFamily {
                space: Space::Spatial,
                family: other.to_string(),
            });
        }
    })
}

/// `n` random convex parts (hulls of 7 random integer points in a 6-cube), one per cell of a
/// grid of spacing 10: apart from one another, so the blocked regions are small spherical
/// polygons in general position — the arrangement's worst case.
fn random_convex_parts(n: usize, seed: u64) -> Vec<PartInput3> {
    use crate::geom3::PieceInput;
    let mut rng = crate::families::SplitMix64::new(seed);
    let k = (n as f64).cbrt().ceil() as usize;
    (0..n)
        .map(|i| {
            let off = [
                (i % k) as i64 * 10,
                ((i / k) % k) as i64 * 10,
                (i / (k * k)) as i64 * 10,
            ];
            let vertices = (0..7)
                .map(|_| {
                    let c = |o: i64, r: u64| BigRational::from_integer((o + (r % 7) as i64).into());
                    [
                        c(off[0], rng.next_u64()),
                        c(off[1], rng.next_u64()),
                        c(off[2], rng.next_u64()),
                    ]
                })
                .collect();
            PartInput3 {
                name: format!("c{i}"),
                pieces: vec![PieceInput {
                    name: "0".into(),
                    vertices,
                    faces: Vec::new(),
                }],
            }
        })
        .collect()
}

/// One size of the polyhedral experiment.
#[derive(Clone, Debug)]
pub struct SpatialRow {
    /// Parts.
    pub parts: usize,
    /// Convex pieces.
    pub pieces: usize,
    /// Vertices of the pieces.
    pub vertices: usize,
    /// Pairs of convex pieces of different parts.
    pub piece_pairs: usize,
    /// Vertices of the arrangement on S².
    pub vertices_s2: usize,
    /// Edges of the arrangement on S².
    pub edges_s2: usize,
    /// Faces of the arrangement on S².
    pub faces_s2: usize,
    /// Cells of the NDBG.
    pub cells: usize,
    /// Splits by one translation (at most 1000 listed; 0 when not partitionable).
    pub splits: usize,
    /// Median milliseconds to build the NDBG and find one split.
    pub ms: f64,
}

impl Row for SpatialRow {
    fn value(&self, key: &str) -> Option<f64> {
        Some(match key {
            "parts" => self.parts as f64,
            "pieces" => self.pieces as f64,
            "vertices" => self.vertices as f64,
            "piece_pairs" => self.piece_pairs as f64,
            "vertices_s2" => self.vertices_s2 as f64,
            "edges_s2" => self.edges_s2 as f64,
            "faces_s2" => self.faces_s2 as f64,
            "cells" => self.cells as f64,
            "splits" => self.splits as f64,
            "ms" => self.ms,
            _ => return None,
        })
    }
}

/// Rows of the polyhedral experiment: the family's assemblies in growing order.
pub fn rows(name: &str, repeat: usize) -> Result<Vec<SpatialRow>, ScalingError> {
    let mut rows = Vec::new();
    for parts in family(name)? {
        if parts.len() < 2 {
            continue;
        }
        let asm = match Assembly3::new(None, parts) {
            Ok(a) => a,
            // a random point set may be flat: skip that size
            Err(Assembly3Error::Flat { .. }) if name == "convex" => continue,
            Err(e) => return Err(ScalingError::Spatial(e)),
        };
        let n = asm.parts.len();
        let mut times = Vec::new();
        let mut stats = None;
        for _ in 0..repeat.max(1) {
            let t = Instant::now();
            let ndbg = TranslationNdbg3::<Exact>::new(&asm).map_err(ScalingError::Kernel)?;
            let Ok(one) = partition_one(&ndbg, &PartSet::full(n)).map(|s| s.is_some());
            times.push(t.elapsed().as_secs_f64() * 1e3);
            let (v, e, f) = ndbg.arrangement.cell_counts();
            let splits = if one {
                let Ok(all) = partition_all(&ndbg, &PartSet::full(n), 1000);
                all.splits.len()
            } else {
                0
            };
            stats = Some((v, e, f, ndbg.cell_count(), ndbg.piece_pairs, splits));
        }
        let (v, e, f, cells, piece_pairs, splits) = stats.expect("one run");
        rows.push(SpatialRow {
            parts: n,
            pieces: asm.piece_count(),
            vertices: asm.vertex_count(),
            piece_pairs,
            vertices_s2: v,
            edges_s2: e,
            faces_s2: f,
            cells,
            splits,
            ms: median(times).expect("one run"),
        });
    }
    Ok(rows)
}
