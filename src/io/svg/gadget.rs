//! The picture of a 3-SAT gadget ([`crate::hardness::gadget`], Wilson et al. `000`,
//! Section 3 and the Appendix).

use super::escape;
use crate::hardness::gadget::{Gadget, Rect, RegionKind, Role};
use std::fmt::Write;

/// The SVG picture of a gadget: the whole assembly, and enlargements of the assignment
/// mechanism and of the first OR gate; roles labelled.
pub fn picture(g: &Gadget) -> String {
    let bb = g.bounding_box;
    // the content, in gadget units with y flipped (svg y = −y)
    let mut c = String::new();
    let rect = |s: &mut String, r: &Rect, fill: &str, stroke: &str, sw: f64, extra: &str| {
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}" stroke="{stroke}" stroke-width="{sw}"{extra}/>"#,
            r.x0,
            -r.y1,
            r.width(),
            r.height()
        );
    };
    for part in &g.parts {
        for r in &part.rects {
            match part.role {
                Role::Frame => rect(&mut c, r, "#a9a9a9", "#a9a9a9", 0.04, ""),
                Role::Key => rect(&mut c, r, "#111", "#111", 0.04, ""),
                Role::Tile { value, .. } => rect(
                    &mut c,
                    r,
                    if value { "#fff8e1" } else { "#e3f2fd" },
                    "#333",
                    0.06,
                    "",
                ),
            }
        }
    }
    for reg in &g.regions {
        let (stroke, dash) = match reg.kind {
            RegionKind::Gate => ("#e65100", ""),
            RegionKind::Space => ("#2e7d32", r#" stroke-dasharray="0.6 0.4""#),
        };
        rect(&mut c, &reg.rect, "none", stroke, 0.12, dash);
    }
    let text = |s: &mut String, x: f64, y: f64, size: f64, anchor: &str, fill: &str, t: &str| {
        let _ = writeln!(
            s,
            r#"<text x="{x:.2}" y="{:.2}" font-size="{size}" text-anchor="{anchor}" fill="{fill}">{}</text>"#,
            -y,
            escape(t)
        );
    };
    for part in &g.parts {
        let r = part.rects[0];
        let (cx, cy) = ((r.x0 + r.x1) as f64 / 2.0, (r.y0 + r.y1) as f64 / 2.0);
        match part.role {
            Role::Frame => {}
            Role::Key => text(&mut c, cx, cy - 0.3, 0.75, "middle", "#fff", "key"),
            Role::Tile { var, value } => text(
                &mut c,
                cx,
                cy - 0.3,
                0.75,
                "middle",
                "#000",
                &if value {
                    format!("U{var}")
                } else {
                    format!("¬U{var}")
                },
            ),
        }
    }
    for reg in &g.regions {
        let r = reg.rect;
        let small = r.width() < 12 || r.height() < 3;
        let (size, y) = if small {
            (0.7, r.y1 as f64 + 0.3)
        } else {
            (
                (r.height() as f64 / 6.0).clamp(1.0, 12.0),
                r.y1 as f64 - (r.height() as f64 / 6.0).clamp(1.0, 12.0) * 1.1,
            )
        };
        let fill = match reg.kind {
            RegionKind::Gate => "#e65100",
            RegionKind::Space => "#1b5e20",
        };
        text(
            &mut c,
            r.x0 as f64 + 0.3,
            y,
            size,
            "start",
            fill,
            &reg.label,
        );
    }
    let panel = |out: &mut String, y_off: f64, view: Rect, scale: f64, title: &str| -> f64 {
        let (pw, ph) = (view.width() as f64 * scale, view.height() as f64 * scale);
        let _ = writeln!(
            out,
            r#"<text x="10" y="{:.1}" font-size="14">{}</text>"#,
            y_off + 16.0,
            escape(title)
        );
        let _ = writeln!(
            out,
            "<svg x=\"10\" y=\"{:.1}\" width=\"{pw:.1}\" height=\"{ph:.1}\" viewBox=\"{} {} {} {}\"><use href=\"#gadget\"/></svg>",
            y_off + 24.0,
            view.x0,
            -view.y1,
            view.width(),
            view.height()
        );
        y_off + 24.0 + ph + 20.0
    };
    let full_scale = (6000.0 / bb.width() as f64).min(8.0);
    let x0 = g
        .or_gates
        .first()
        .map(|o| o.room_a.x0)
        .unwrap_or(g.shaft.x0);
    let assign = Rect::new(-4, -6, (x0 + 4).min(-4 + 1200), 7);
    let mut body = String::new();
    let mut y = 10.0;
    y = panel(
        &mut body,
        y,
        bb,
        full_scale,
        &format!(
            "{} — the whole assembly (frame grey, key black, U_i yellow, ¬U_i blue; gates orange, spaces green)",
            g.title()
        ),
    );
    y = panel(
        &mut body,
        y,
        assign,
        (6000.0 / assign.width() as f64).min(24.0),
        "the key, the exit corridor and the assignment mechanism (pinches at x_i = 8·a_i, exit gate of height 1)",
    );
    if let Some(o) = g.or_gates.first() {
        let v = Rect::new(o.room_a.x0 - 4, o.room_a.y0 - 3, o.room_b.x1 + 4, 7);
        y = panel(
            &mut body,
            y,
            v,
            (6000.0 / v.width() as f64).min(16.0),
            "the first OR gate: room A, one branch per literal (gate A for the key at x_0, gate B at x_i), room B",
        );
    }
    let width = 20.0
        + [bb.width() as f64 * full_scale, 6000.0]
            .iter()
            .cloned()
            .fold(0.0, f64::max)
            .min(6000.0);
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{y:.0}\" viewBox=\"0 0 {width:.0} {y:.0}\" font-family=\"Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<defs><g id=\"gadget\" font-family=\"Helvetica, Arial, sans-serif\">\n{c}</g></defs>\n{body}</svg>\n"
    )
}
