//! The polyhedral half of `apart scaling` (see `scaling.rs`): the arrangement on S² and the
//! planner's time against the number of vertices v (the paper's O(v⁴) cells, O(n²v⁴) time).

use super::Error;
use crate::blocking::{Ndbg, PartSet};
use crate::exact::Exact;
use crate::geom3::{
    Assembly3, BoxGridParams, PartInput3, box_stack, brick_wall, cube_slab, random_box_assembly,
    random_quaternion, transform_parts,
};
use crate::plan::{TranslationNdbg3, partition_all, partition_one};
use num_rational::BigRational;
use serde_json::{Value, json};
use std::time::Instant;

fn family(name: &str) -> Result<Vec<Vec<PartInput3>>, Error> {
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
            return Err(Error::new(format!(
                "scaling --dim 3: unknown family {} (stack, slab, wall, boxes, boxes-rotated, convex)",
                crate::exact::text::quote_with(other, '\'')
            )));
        }
    })
}

/// `n` random convex parts (hulls of 7 random integer points in a 6-cube), one per cell of a
/// grid of spacing 10: apart from one another, so the blocked regions are small spherical
/// polygons in general position — the arrangement's worst case.
fn random_convex_parts(n: usize, seed: u64) -> Vec<PartInput3> {
    use crate::geom3::PieceInput;
    let mut rng = crate::geom2::SplitMix64::new(seed);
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

/// Rows of the polyhedral scaling experiment: the family's assemblies in growing order.
pub fn polyhedral(name: &str, repeat: usize) -> Result<Vec<Value>, Error> {
    let name = if name == "wall" { "wall" } else { name };
    let mut rows = Vec::new();
    for parts in family(name)? {
        if parts.len() < 2 {
            continue;
        }
        let asm = match Assembly3::new(None, parts) {
            Ok(a) => a,
            // a random point set may be flat: skip that size
            Err(crate::geom3::Assembly3Error::Flat { .. }) if name == "convex" => continue,
            Err(e) => return Err(Error::new(format!("scaling: {e}"))),
        };
        let n = asm.parts.len();
        let mut times = Vec::new();
        let mut stats = None;
        for _ in 0..repeat.max(1) {
            let t = Instant::now();
            let ndbg =
                TranslationNdbg3::<Exact>::new(&asm).map_err(|e| Error::new(e.to_string()))?;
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
        times.sort_by(|a, b| a.total_cmp(b));
        let (v, e, f, cells, pairs, splits) = stats.expect("one run");
        rows.push(json!({
            "parts": n, "pieces": asm.piece_count(), "vertices": asm.vertex_count(), "piece_pairs": pairs,
            "vertices_s2": v, "edges_s2": e, "faces_s2": f, "cells": cells, "splits": splits, "ms": times[times.len() / 2],
        }));
    }
    Ok(rows)
}
