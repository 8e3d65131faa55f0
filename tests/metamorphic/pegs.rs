//! Pegs in slots of random dimensions, with answers from first principles: a frame (two wall
//! polygons or boxes, maybe a floor) and a peg touching both walls along segments or faces,
//! the peg non-convex (a notched crown in the plane, an L of two boxes in space) and the
//! walls non-convex too (a notch on their far side), so that convex pieces meet the contacts
//! at vertices of their boundaries. Without a floor the peg only slides (one locally free
//! split, `sliding`); with a floor it also lifts off (`separating`). The single-translation
//! answers are given with [`super::planar::peg2_translation`] and
//! [`super::spatial::peg3_translation`].

use super::transforms::{Q, q, qf};
use apart::geom2::PartInput;
use apart::geom3::{PartInput3, PieceInput};
use proptest::prelude::*;

/// Dimensions of a planar peg in a slot (all integers).
#[derive(Clone, Debug)]
pub struct PegSlot2 {
    /// Widths of the left and right walls.
    pub walls: (i64, i64),
    /// Width of the slot (= the peg's).
    pub width: i64,
    /// Height of the walls.
    pub height: i64,
    /// The peg touches both walls along `[bottom, top]` (`0 ≤ bottom < top ≤ height`).
    pub bottom: i64,
    /// See `bottom`.
    pub top: i64,
    /// The heights of the peg's crown, right to left, evenly spaced strictly inside the
    /// slot, each above `bottom` (a notched top, non-convex when one dips below its
    /// neighbours).
    pub crown: Vec<i64>,
    /// A notch in each wall's far side (the walls are then non-convex).
    pub notched_walls: bool,
    /// A floor under the slot (a third polygon of the frame, touching the peg's bottom).
    pub floor: bool,
}

/// The planar peg in a slot: parts `frame` (the two walls, and the floor) and `peg`.
///
/// From first principles: the peg touches both walls along segments of positive length on
/// parallel lines, so its twists relative to the frame have `v_x = 0, ω = 0`: it only
/// translates along ±y, keeping every wall contact — *sliding* — unless a floor touches its
/// bottom, when `v_y > 0` lifts it off the floor — *separating*. As a single translation it
/// leaves exactly along `(0, 1)` and, without a floor, `(0, −1)`.
pub fn peg_slot2(d: &PegSlot2) -> Vec<PartInput> {
    let p = |x: Q, y: Q| [x, y];
    let (wl, wr) = d.walls;
    let (x0, x1) = (wl, wl + d.width);
    let (h, xr) = (d.height, x1 + wr);
    let left = if d.notched_walls {
        vec![
            p(q(0), q(0)),
            p(q(x0), q(0)),
            p(q(x0), q(h)),
            p(q(0), q(h)),
            p(qf(x0, 2), qf(3 * h, 4)),
            p(q(0), qf(h, 2)),
        ]
    } else {
        vec![p(q(0), q(0)), p(q(x0), q(0)), p(q(x0), q(h)), p(q(0), q(h))]
    };
    let right = if d.notched_walls {
        vec![
            p(q(x1), q(0)),
            p(q(xr), q(0)),
            p(q(xr), qf(h, 4)),
            p(q(xr) - qf(wr, 2), qf(h, 2)),
            p(q(xr), qf(3 * h, 4)),
            p(q(xr), q(h)),
            p(q(x1), q(h)),
        ]
    } else {
        vec![
            p(q(x1), q(0)),
            p(q(xr), q(0)),
            p(q(xr), q(h)),
            p(q(x1), q(h)),
        ]
    };
    let mut frame = vec![left, right];
    let b = d.bottom;
    if d.floor {
        frame.push(vec![
            p(q(x0), q(b - 1)),
            p(q(x1), q(b - 1)),
            p(q(x1), q(b)),
            p(q(x0), q(b)),
        ]);
    }
    let mut peg = vec![p(q(x0), q(b)), p(q(x1), q(b)), p(q(x1), q(d.top))];
    let m = d.crown.len() as i64;
    for (k, &y) in d.crown.iter().enumerate() {
        let x = q(x1) - qf(d.width * (k as i64 + 1), m + 1);
        peg.push(p(x, q(y)));
    }
    peg.push(p(q(x0), q(d.top)));
    vec![
        PartInput {
            name: "frame".into(),
            polygons: frame,
        },
        PartInput {
            name: "peg".into(),
            polygons: vec![peg],
        },
    ]
}

/// Dimensions of a spatial peg in a slot.
#[derive(Clone, Debug)]
pub struct PegSlot3 {
    /// Thickness of the walls (along x).
    pub walls: (i64, i64),
    /// Width of the slot along x (= the peg's).
    pub width: i64,
    /// Depth of walls and peg along y.
    pub depth: i64,
    /// Height of the walls along z.
    pub height: i64,
    /// The peg touches both walls for `z ∈ [bottom, top]`.
    pub bottom: i64,
    /// See `bottom`.
    pub top: i64,
    /// A second box on top of the peg, narrower (an L: the peg non-convex), of this height
    /// (only when the slot is at least 2 wide).
    pub cap: Option<i64>,
    /// A floor under the peg.
    pub floor: bool,
}

fn box_piece(name: &str, lo: [i64; 3], hi: [i64; 3]) -> PieceInput {
    let mut vertices = Vec::new();
    for x in [lo[0], hi[0]] {
        for y in [lo[1], hi[1]] {
            for z in [lo[2], hi[2]] {
                vertices.push([q(x), q(y), q(z)]);
            }
        }
    }
    PieceInput {
        name: name.into(),
        vertices,
        faces: Vec::new(),
    }
}

/// The spatial peg in a slot: parts `frame` (two walls, maybe a floor) and `peg`.
///
/// From first principles: the peg touches both walls along faces of positive area on the
/// parallel planes `x = x0`, `x = x1`, so its twists keep `v_x = 0` and allow no rotation
/// about y or z that moves a contact face off its plane: `ω_y = ω_z = 0`, and a rotation about
/// x keeps both faces in their planes (sliding, with `v_y`, `v_z`: sliding dimension 3).
/// Without a floor the peg only slides (*sliding*); with one, lifting it breaks the floor
/// contact (*separating*).
pub fn peg_slot3(d: &PegSlot3) -> Vec<PartInput3> {
    let (wl, wr) = d.walls;
    let (x0, x1) = (wl, wl + d.width);
    let mut frame = vec![
        box_piece("left wall", [0, 0, 0], [x0, d.depth, d.height]),
        box_piece("right wall", [x1, 0, 0], [x1 + wr, d.depth, d.height]),
    ];
    if d.floor {
        frame.push(box_piece(
            "floor",
            [x0, 0, d.bottom - 1],
            [x1, d.depth, d.bottom],
        ));
    }
    let mut peg = vec![box_piece(
        "peg body",
        [x0, 0, d.bottom],
        [x1, d.depth, d.top],
    )];
    if let Some(c) = d.cap.filter(|_| d.width >= 2) {
        peg.push(box_piece(
            "peg cap",
            [x0, 0, d.top],
            [x1 - 1, d.depth, d.top + c],
        ));
    }
    vec![
        PartInput3 {
            name: "frame".into(),
            pieces: frame,
        },
        PartInput3 {
            name: "peg".into(),
            pieces: peg,
        },
    ]
}

/// Random planar pegs in slots, with a seed for the transforms.
pub fn arb_peg2() -> impl Strategy<Value = (PegSlot2, u64)> {
    (
        (1i64..=3, 1i64..=3, 1i64..=4, 2i64..=6),
        (0i64..=5, 0i64..=5),
        prop::collection::vec(0i64..=7, 0..=3),
        any::<bool>(),
        any::<bool>(),
        any::<u64>(),
    )
        .prop_map(
            |((wl, wr, width, height), (b, t), crown, notched_walls, floor, seed)| {
                let bottom = b % height;
                let top = bottom + 1 + t % (height - bottom);
                let crown = crown
                    .iter()
                    .map(|c| bottom + 1 + c % (top - bottom + 2))
                    .collect();
                (
                    PegSlot2 {
                        walls: (wl, wr),
                        width,
                        height,
                        bottom,
                        top,
                        crown,
                        notched_walls,
                        floor,
                    },
                    seed,
                )
            },
        )
}

/// Random spatial pegs in slots, with a seed for the transforms.
pub fn arb_peg3() -> impl Strategy<Value = (PegSlot3, u64)> {
    (
        (1i64..=2, 1i64..=2, 1i64..=3, 1i64..=2, 2i64..=4),
        (0i64..=3, 0i64..=3),
        prop::option::of(1i64..=2),
        any::<bool>(),
        any::<u64>(),
    )
        .prop_map(
            |((wl, wr, width, depth, height), (b, t), cap, floor, seed)| {
                let bottom = b % height;
                let top = bottom + 1 + t % (height - bottom);
                (
                    PegSlot3 {
                        walls: (wl, wr),
                        width,
                        depth,
                        height,
                        bottom,
                        top,
                        cap,
                        floor,
                    },
                    seed,
                )
            },
        )
}
