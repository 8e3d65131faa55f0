//! A small SVG writer for pictures of assemblies, arrangements and gadgets.
//!
//! Coordinates are `f64` here and only here in the output path: a picture is
//! not a predicate. [`planar`] and [`spatial`]: the pictures of `render`; [`gadget`]: the
//! picture of a 3-SAT gadget; [`plot`]: the plot of the
//! gadget experiment.

pub mod gadget;
pub mod planar;
pub mod plot;
pub mod spatial;

use std::fmt::Write;

/// A distinct fill colour for item `k` (a qualitative palette, then hues by golden angle).
pub fn color(k: usize) -> String {
    const PALETTE: [&str; 10] = [
        "#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#ff9da7",
        "#9c755f", "#bab0ac",
    ];
    if k < PALETTE.len() {
        PALETTE[k].to_string()
    } else {
        let h = (k as f64 * 137.508) % 360.0;
        format!("hsl({h:.0}, 55%, 60%)")
    }
}

/// Escapes text for SVG.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// An SVG document under construction.
pub struct Svg {
    width: f64,
    height: f64,
    body: String,
}

impl Svg {
    /// A blank document of the given size (pixels).
    pub fn new(width: f64, height: f64) -> Svg {
        Svg {
            width,
            height,
            body: String::new(),
        }
    }

    /// A closed polygon.
    pub fn polygon(
        &mut self,
        pts: &[(f64, f64)],
        fill: &str,
        stroke: &str,
        stroke_width: f64,
        opacity: f64,
    ) {
        let p: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.3},{y:.3}")).collect();
        let _ = writeln!(
            self.body,
            r#"<polygon points="{}" fill="{fill}" fill-opacity="{opacity}" stroke="{stroke}" stroke-width="{stroke_width}" stroke-linejoin="round"/>"#,
            p.join(" ")
        );
    }

    /// A line segment.
    pub fn line(
        &mut self,
        a: (f64, f64),
        b: (f64, f64),
        stroke: &str,
        width: f64,
        dash: Option<&str>,
    ) {
        let d = dash
            .map(|d| format!(r#" stroke-dasharray="{d}""#))
            .unwrap_or_default();
        let _ = writeln!(
            self.body,
            r#"<line x1="{:.3}" y1="{:.3}" x2="{:.3}" y2="{:.3}" stroke="{stroke}" stroke-width="{width}" stroke-linecap="round"{d}/>"#,
            a.0, a.1, b.0, b.1
        );
    }

    /// A circle.
    pub fn circle(&mut self, c: (f64, f64), r: f64, fill: &str, stroke: &str, width: f64) {
        let _ = writeln!(
            self.body,
            r#"<circle cx="{:.3}" cy="{:.3}" r="{r:.3}" fill="{fill}" stroke="{stroke}" stroke-width="{width}"/>"#,
            c.0, c.1
        );
    }

    /// An arc of the circle of centre `c` and radius `r`, counter-clockwise *on screen-up
    /// convention* from angle `a0` to `a1` (radians, mathematical orientation, y up).
    pub fn arc(&mut self, c: (f64, f64), r: f64, a0: f64, a1: f64, stroke: &str, width: f64) {
        let mut sweep = a1 - a0;
        while sweep <= 0.0 {
            sweep += std::f64::consts::TAU;
        }
        if sweep >= std::f64::consts::TAU - 1e-9 {
            self.circle(c, r, "none", stroke, width);
            return;
        }
        let p0 = (c.0 + r * a0.cos(), c.1 - r * a0.sin());
        let p1 = (c.0 + r * (a0 + sweep).cos(), c.1 - r * (a0 + sweep).sin());
        let large = if sweep > std::f64::consts::PI { 1 } else { 0 };
        let _ = writeln!(
            self.body,
            r#"<path d="M {:.3} {:.3} A {r:.3} {r:.3} 0 {large} 0 {:.3} {:.3}" fill="none" stroke="{stroke}" stroke-width="{width}" stroke-linecap="round"/>"#,
            p0.0, p0.1, p1.0, p1.1
        );
    }

    /// Text at a point.
    pub fn text(&mut self, at: (f64, f64), size: f64, anchor: &str, s: &str) {
        let _ = writeln!(
            self.body,
            r#"<text x="{:.3}" y="{:.3}" font-family="Helvetica, Arial, sans-serif" font-size="{size}" text-anchor="{anchor}">{}</text>"#,
            at.0,
            at.1,
            escape(s)
        );
    }

    /// The finished document.
    pub fn finish(self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{}</svg>\n",
            self.body,
            w = self.width,
            h = self.height
        )
    }
}
