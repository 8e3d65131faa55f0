//! The picture of `render` for a polyhedral assembly: the arrangement on the sphere of
//! directions.
//!
//! Two discs: the upper hemisphere (z ≥ 0) seen from above and the lower one seen from
//! below, each in Lambert's azimuthal equal-area projection. Edges and vertices are green
//! where the blocking graph of the whole assembly is not strongly connected (some
//! subassembly can leave along them), grey elsewhere; free faces get a green dot at an
//! interior direction. Isolated free vertices (tight insertions) are ringed.

use super::{Svg, color};
use crate::blocking::{Dbg, Ndbg, PartSet};
use crate::exact::Kernel3;
use crate::geom3::Assembly3;
use crate::io::answers::{Describe, names_text};
use crate::plan::{TranslationNdbg3, partition_all};
use num_traits::ToPrimitive;
use std::path::Path;

fn unit(v: &[num_bigint::BigInt; 3]) -> [f64; 3] {
    let f = |x: &num_bigint::BigInt| x.to_f64().unwrap_or(0.0);
    let (x, y, z) = (f(&v[0]), f(&v[1]), f(&v[2]));
    let n = (x * x + y * y + z * z).sqrt().max(1e-300);
    [x / n, y / n, z / n]
}

/// Screen position of a unit direction: which disc, and where.
fn project(u: [f64; 3], r: f64, centres: [(f64, f64); 2]) -> (usize, (f64, f64)) {
    let (k, z, x) = if u[2] >= 0.0 {
        (0, u[2], u[0])
    } else {
        (1, -u[2], -u[0])
    };
    let rho = (2.0 * (1.0 - z)).sqrt() / 2f64.sqrt(); // 0 at the pole, 1 on the equator
    let h = (x * x + u[1] * u[1]).sqrt();
    let (dx, dy) = if h > 1e-15 {
        (x / h * rho, u[1] / h * rho)
    } else {
        (0.0, 0.0)
    };
    (k, (centres[k].0 + r * dx, centres[k].1 - r * dy))
}

/// Points along the great-circle arc from `a` to `b` counter-clockwise about `n` (unit vectors).
fn sample(a: [f64; 3], b: Option<[f64; 3]>, n: [f64; 3]) -> Vec<[f64; 3]> {
    let cross = |p: [f64; 3], q: [f64; 3]| {
        [
            p[1] * q[2] - p[2] * q[1],
            p[2] * q[0] - p[0] * q[2],
            p[0] * q[1] - p[1] * q[0],
        ]
    };
    let t = cross(n, a); // a rotated by 90° about n
    let sweep = match b {
        None => std::f64::consts::TAU,
        Some(b) => {
            let c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
            let s = t[0] * b[0] + t[1] * b[1] + t[2] * b[2];
            let mut ang = s.atan2(c);
            if ang <= 1e-12 {
                ang += std::f64::consts::TAU;
            }
            ang
        }
    };
    let steps = ((sweep / 0.03).ceil() as usize).max(2);
    (0..=steps)
        .map(|i| {
            let th = sweep * i as f64 / steps as f64;
            let (c, s) = (th.cos(), th.sin());
            [
                a[0] * c + t[0] * s,
                a[1] * c + t[1] * s,
                a[2] * c + t[2] * s,
            ]
        })
        .collect()
}

/// The picture of a polyhedral assembly's arrangement on S² (two hemispheres) with its free
/// cells and at most `max_splits` splits' own free cells; titled with the assembly's name,
/// or `file` when it has none.
pub fn spatial<K: Kernel3>(
    asm: &Assembly3,
    ndbg: &TranslationNdbg3<K>,
    file: &Path,
    max_splits: usize,
) -> String {
    let names = asm.names();
    let n = names.len();
    let arr = &ndbg.arrangement;
    let parts: Vec<usize> = (0..n).collect();
    let dbg_of = |inside: &[u32]| -> Dbg {
        let mut d = Dbg::new(parts.clone());
        for &r in inside {
            let l = arr.regions[r as usize].label as usize;
            d.add_arc(l / n, l % n);
        }
        for &(i, j) in ndbg.full_pairs() {
            d.add_arc(i as usize, j as usize);
        }
        d
    };
    let disc = 300.0;
    let centres = [
        (40.0 + disc, 80.0 + disc),
        (120.0 + 3.0 * disc, 80.0 + disc),
    ];
    let all = PartSet::full(n);
    let Ok(splits) = partition_all(ndbg, &all, max_splits);
    let height = 2.0 * disc + 140.0 + 30.0 * splits.splits.len().min(max_splits) as f64 + 40.0;
    let mut svg = Svg::new(160.0 + 4.0 * disc, height);
    let title = asm
        .name
        .clone()
        .unwrap_or_else(|| file.display().to_string());
    let (v, e, f) = arr.cell_counts();
    svg.text(
        (40.0, 24.0),
        14.0,
        "start",
        &format!(
            "{title} — {} kernel — {v} vertices, {e} edges, {f} faces",
            K::NAME
        ),
    );
    svg.text((40.0, 44.0), 11.0, "start", "directions of translation on S²: green = some subassembly can leave (blocking graph not strongly connected)");
    svg.text(centres[0], 0.0, "middle", "");
    svg.text(
        (centres[0].0, 70.0),
        12.0,
        "middle",
        "z ≥ 0, seen from +z (x right, y up)",
    );
    svg.text(
        (centres[1].0, 70.0),
        12.0,
        "middle",
        "z ≤ 0, seen from −z (x left, y up)",
    );
    for c in centres {
        svg.circle(c, disc, "#fafafa", "#999", 1.0);
    }
    let ints = |d: &K::Dir| unit(&K::ints3(d));
    for te in &arr.true_edges {
        let free = !dbg_of(arr.edge_inside(te)).is_strongly_connected();
        let (ends, nrm) = arr.edge_geometry(te);
        let nu = ints(&nrm);
        let pts = match &ends {
            Some((a, b)) => sample(
                ints(a),
                if K::same_key3(a, b) {
                    None
                } else {
                    Some(ints(b))
                },
                nu,
            ),
            None => {
                let a = K::cross3(&nrm, &K::from_ints3([0, 0, 1]));
                let a = if K::is_zero3(&a) {
                    K::from_ints3([1, 0, 0])
                } else {
                    a
                };
                sample(ints(&a), None, nu)
            }
        };
        let (col, w) = if free {
            ("#2ca02c", 2.5)
        } else {
            ("#aaa", 0.8)
        };
        for win in pts.windows(2) {
            let (k0, p0) = project(win[0], disc, centres);
            let (k1, p1) = project(win[1], disc, centres);
            if k0 == k1 {
                svg.line(p0, p1, col, w, None);
            }
        }
    }
    for vert in arr.vertices.iter().filter(|v| v.real) {
        let free = !dbg_of(&vert.inside).is_strongly_connected();
        let (_, p) = project(ints(&vert.dir), disc, centres);
        svg.circle(
            p,
            if free { 3.5 } else { 1.6 },
            if free { "#2ca02c" } else { "#666" },
            "none",
            0.0,
        );
    }
    for (fi, face) in arr.true_faces.iter().enumerate() {
        if !dbg_of(&face.inside).is_strongly_connected() {
            let (_, p) = project(ints(&arr.face_interior(fi)), disc, centres);
            svg.circle(p, 5.0, "#2ca02c", "white", 1.0);
        }
    }
    // each split's own free cells, in the split's colour
    let mut y = 2.0 * disc + 110.0;
    svg.text(
        (40.0, y),
        13.0,
        "start",
        "splits (their own free cells, drawn in their colour):",
    );
    for (s, split) in splits.splits.iter().take(max_splits).enumerate() {
        let col = color([1, 3, 6, 4, 5, 7, 8, 0, 9][s % 9] + 10 * (s / 9));
        let free = ndbg.free_set(&split.moving, &split.rest);
        for p in free.points.iter().chain(free.faces.iter()) {
            let (_, q) = project(ints(p), disc, centres);
            svg.circle(q, 8.0, "none", &col, 2.5);
        }
        for (ends, nrm) in &free.arcs {
            if let Some((a, b)) = ends {
                for win in sample(ints(a), Some(ints(b)), ints(nrm)).windows(2) {
                    let (k0, p0) = project(win[0], disc, centres);
                    let (k1, p1) = project(win[1], disc, centres);
                    if k0 == k1 {
                        svg.line(p0, p1, &col, 5.0, None);
                    }
                }
            }
        }
        y += 24.0;
        svg.circle((48.0, y - 4.0), 6.0, "none", &col, 2.5);
        let lines = ndbg.free_lines(&free).join("; ");
        svg.text(
            (62.0, y),
            12.0,
            "start",
            &format!(
                "{{{}}} leaves {{{}}}: {lines}",
                names_text(&names, &split.moving),
                names_text(&names, &split.rest)
            ),
        );
    }
    if splits.splits.is_empty() {
        y += 24.0;
        svg.text(
            (40.0, y),
            12.0,
            "start",
            "no split: every cell's blocking graph is strongly connected",
        );
    }
    svg.finish()
}
