//! The plot of `apart gadget experiment` ([`crate::experiments::gadget::experiment`]).

use super::escape;
use crate::experiments::gadget::experiment::ExperimentReport;
use std::fmt::Write;

/// The plot of the gadget experiment: seconds of brute force and of the SAT solver against
/// n, log scale (dots: instances; lines: medians per n).
pub fn experiment_plot(report: &ExperimentReport) -> String {
    let (per_n, inst) = (&report.per_n, &report.instances);
    let (ratio, all) = (report.settings.ratio.as_str(), report.settings.all);
    let (w, h) = (720.0, 460.0);
    let (l, r, t, b) = (80.0, 30.0, 50.0, 60.0);
    let ys: Vec<f64> = inst
        .iter()
        .flat_map(|i| [i.brute_seconds, i.sat_seconds])
        .filter(|v| *v > 0.0)
        .collect();
    let lo = ys.iter().cloned().fold(f64::MAX, f64::min).log10().floor();
    let hi = ys
        .iter()
        .cloned()
        .fold(f64::MIN, f64::max)
        .log10()
        .ceil()
        .max(lo + 1.0);
    let n0 = per_n.first().map(|p| p.n).unwrap_or(1) as f64;
    let n1 = (per_n.last().map(|p| p.n).unwrap_or(1) as f64).max(n0 + 1.0);
    let px = |n: f64| l + (n - n0) / (n1 - n0) * (w - l - r);
    let py = |s: f64| t + (hi - s.max(1e-300).log10()) / (hi - lo) * (h - t - b);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="Helvetica, Arial, sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{}" y="24" font-size="15" text-anchor="middle">{} of the 3-SAT gadgets (m = round({} n))</text>"#,
        w / 2.0,
        if all {
            "Partitionability by trying all subsets"
        } else {
            "Deciding partitionability"
        },
        escape(ratio)
    );
    for e in lo as i64..=hi as i64 {
        let y = py(10f64.powi(e as i32));
        let _ = writeln!(
            s,
            r##"<line x1="{l}" y1="{y:.1}" x2="{:.1}" y2="{y:.1}" stroke="#ddd"/><text x="{:.1}" y="{:.1}" font-size="11" text-anchor="end">1e{e} s</text>"##,
            w - r,
            l - 6.0,
            y + 4.0
        );
    }
    for p in per_n {
        let x = px(p.n as f64);
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{:.1}" font-size="11" text-anchor="middle">{}</text>"#,
            h - b + 18.0,
            p.n
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{:.1}" y="{:.1}" font-size="12" text-anchor="middle">n (variables)</text>"#,
        (l + w - r) / 2.0,
        h - 18.0
    );
    let series = [
        (
            "#d62728",
            "brute force over subsets (exact planner)",
            1usize,
        ),
        ("#1f77b4", "SAT solver (DPLL) on the same formulas", 2usize),
    ];
    for (k, (col, name, idx)) in series.iter().enumerate() {
        for i in inst {
            let v = if *idx == 1 {
                i.brute_seconds
            } else {
                i.sat_seconds
            };
            let _ = writeln!(
                s,
                r#"<circle cx="{:.1}" cy="{:.1}" r="2.5" fill="{col}" fill-opacity="0.35"/>"#,
                px(i.n as f64),
                py(v)
            );
        }
        let pts: Vec<String> = per_n
            .iter()
            .map(|p| {
                let v = if *idx == 1 {
                    p.brute_seconds
                } else {
                    p.sat_seconds
                };
                format!("{:.1},{:.1}", px(p.n as f64), py(v))
            })
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline points="{}" fill="none" stroke="{col}" stroke-width="2"/>"#,
            pts.join(" ")
        );
        let ly = t + 14.0 + 18.0 * k as f64;
        let _ = writeln!(
            s,
            r#"<line x1="{:.1}" y1="{ly:.1}" x2="{:.1}" y2="{ly:.1}" stroke="{col}" stroke-width="2"/><text x="{:.1}" y="{:.1}" font-size="12">{} (median; dots: instances)</text>"#,
            l + 12.0,
            l + 40.0,
            l + 46.0,
            ly + 4.0,
            escape(name)
        );
    }
    s.push_str("</svg>\n");
    s
}
