//! The picture of `render` for a planar assembly: the assembly, and the circle of
//! directions with its cells, its free arcs and each split's free directions.

use super::{Svg, color};
use crate::blocking::{Ndbg, PartSet};
use crate::exact::{Kernel, KernelError};
use crate::geom2::Assembly2;
use crate::io::answers::{free_text, names_text};
use crate::plan::{FreeDirections, TranslationNdbg2, partition_all};
use num_traits::ToPrimitive;
use std::path::Path;

fn angle(d: &[num_bigint::BigInt; 2]) -> f64 {
    let x = d[0].to_f64().unwrap_or(0.0);
    let y = d[1].to_f64().unwrap_or(0.0);
    y.atan2(x)
}

/// The picture of a planar assembly (left) and its circle of directions (right) with the
/// free cells and, as rings inside it, the free directions of at most `max_splits` splits;
/// titled with the assembly's name, or `file` when it has none.
pub fn planar<K: Kernel>(
    asm: &Assembly2,
    ndbg: &TranslationNdbg2<K>,
    file: &Path,
    max_splits: usize,
) -> Result<String, KernelError> {
    let names = asm.names();
    let polys = asm.polygons_in::<crate::exact::ExactBig>()?;
    let f = |v: &num_bigint::BigInt| {
        (num_rational::BigRational::new(v.clone(), asm.grid.denominator.clone()))
            .to_f64()
            .unwrap_or(0.0)
    };
    let pts: Vec<Vec<Vec<(f64, f64)>>> = polys
        .iter()
        .map(|part| {
            part.iter()
                .map(|r| r.iter().map(|p| (f(&p[0]), f(&p[1]))).collect())
                .collect()
        })
        .collect();
    let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
    for p in pts.iter().flatten().flatten() {
        x0 = x0.min(p.0);
        y0 = y0.min(p.1);
        x1 = x1.max(p.0);
        y1 = y1.max(p.1);
    }
    let panel = 520.0;
    let margin = 30.0;
    let scale = (panel - 2.0 * margin) / (x1 - x0).max(y1 - y0).max(1e-300);
    let tx = |p: &(f64, f64)| (margin + (p.0 - x0) * scale, margin + (y1 - p.1) * scale);
    let all = PartSet::full(asm.parts.len());
    let Ok(splits) = partition_all(ndbg, &all, max_splits);
    let legend_lines = splits.splits.len().min(max_splits) * 2 + 6;
    let height = panel.max(panel * 0.0 + 80.0 + 16.0 * legend_lines as f64 + panel * 0.75);
    let mut svg = Svg::new(2.0 * panel, height);
    let title = asm
        .name
        .clone()
        .unwrap_or_else(|| file.display().to_string());
    svg.text(
        (margin, 18.0),
        14.0,
        "start",
        &format!("{title} — {} kernel", K::NAME),
    );
    for (k, part) in pts.iter().enumerate() {
        for ring in part {
            let r: Vec<(f64, f64)> = ring.iter().map(tx).collect();
            svg.polygon(&r, &color(k), "#222", 1.2, 0.75);
        }
        // label at the centre of the largest piece (pieces are convex)
        if let Some(piece) = asm.parts[k].pieces.iter().max_by_key(|p| p.len()) {
            let n = piece.len() as f64;
            let c = piece
                .iter()
                .fold((0.0, 0.0), |a, p| (a.0 + f(&p[0]) / n, a.1 + f(&p[1]) / n));
            svg.text(tx(&c), 12.0, "middle", &names[k]);
        }
    }
    // the circle of directions
    let c = (panel + panel / 2.0, panel / 2.0);
    let r = panel / 2.0 - 60.0;
    let dirs: Vec<[num_bigint::BigInt; 2]> = ndbg
        .directions()
        .iter()
        .map(|d| K::primitive_direction(d))
        .collect();
    let blocked = ndbg.cell_blocked();
    svg.circle(c, r, "none", "#ddd", 1.0);
    svg.text((c.0, panel + 10.0), 11.0, "middle", "circle of directions: green cells = blocking graph not strongly connected, grey = strongly connected");
    let k = dirs.len();
    if k == 0 {
        svg.circle(
            c,
            r,
            "none",
            if blocked[0] { "#bbb" } else { "#2ca02c" },
            6.0,
        );
    }
    for t in 0..k {
        let a0 = angle(&dirs[t]);
        let a1 = angle(&dirs[(t + 1) % k]);
        let free_arc = !blocked[2 * t + 1];
        svg.arc(
            c,
            r,
            a0,
            if k == 1 {
                a0 + std::f64::consts::TAU
            } else {
                a1
            },
            if free_arc { "#2ca02c" } else { "#bbb" },
            6.0,
        );
    }
    for (t, d) in dirs.iter().enumerate() {
        let a = angle(d);
        let p = (c.0 + r * a.cos(), c.1 - r * a.sin());
        let free_point = !blocked[2 * t];
        if free_point && blocked[2 * t + 1] && blocked[(2 * t + 2 * k - 1) % (2 * k)] {
            // an isolated free direction: a tight slot
            svg.line(
                c,
                (c.0 + (r + 18.0) * a.cos(), c.1 - (r + 18.0) * a.sin()),
                "#2ca02c",
                2.0,
                Some("4 3"),
            );
        }
        svg.circle(
            p,
            3.5,
            if free_point { "#2ca02c" } else { "#666" },
            "white",
            1.0,
        );
        if k <= 24 {
            let q = (c.0 + (r + 30.0) * a.cos(), c.1 - (r + 30.0) * a.sin() + 4.0);
            svg.text(q, 10.0, "middle", &format!("({}, {})", d[0], d[1]));
        }
    }
    // one ring per split: its exact free directions
    let mut ly = panel + 10.0;
    svg.text(
        (margin, ly),
        13.0,
        "start",
        &format!(
            "{} cells; splits (rings inside the circle, outermost first):",
            ndbg.cell_count()
        ),
    );
    for (s, split) in splits.splits.iter().take(max_splits).enumerate() {
        let rr = r - 14.0 - 12.0 * s as f64;
        let col = color([1, 3, 6, 4, 5, 7, 8, 0, 9][s % 9] + 10 * (s / 9));
        let free = ndbg.free_set(&split.moving, &split.rest);
        let desc = ndbg.describe(&free);
        for d in &desc {
            match d {
                FreeDirections::At(v) => {
                    let a = angle(v);
                    svg.circle(
                        (c.0 + rr * a.cos(), c.1 - rr * a.sin()),
                        4.0,
                        &col,
                        "#222",
                        0.8,
                    );
                }
                FreeDirections::Arc { from, to } => {
                    svg.arc(c, rr, angle(from), angle(to), &col, 5.0)
                }
                FreeDirections::Circle => svg.circle(c, rr, "none", &col, 5.0),
            }
        }
        ly += 18.0;
        svg.circle((margin + 5.0, ly - 4.0), 5.0, &col, "#222", 0.8);
        svg.text(
            (margin + 16.0, ly),
            12.0,
            "start",
            &format!(
                "{{{}}} leaves {{{}}}",
                names_text(&names, &split.moving),
                names_text(&names, &split.rest)
            ),
        );
        for d in &desc {
            ly += 15.0;
            svg.text((margin + 28.0, ly), 11.0, "start", &free_text(d));
        }
    }
    if splits.splits.is_empty() {
        ly += 18.0;
        svg.text(
            (margin, ly),
            12.0,
            "start",
            "no split: every cell's blocking graph is strongly connected",
        );
    } else if splits.truncated || splits.splits.len() > max_splits {
        ly += 18.0;
        svg.text(
            (margin, ly),
            12.0,
            "start",
            "(more splits: see apart partition --all)",
        );
    }
    Ok(svg.finish())
}
