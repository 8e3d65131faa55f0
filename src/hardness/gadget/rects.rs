//! Integer rectangles, and the decomposition of a box minus rectangles into rectangles.
//!
//! The frame of the gadget (outside box and every wall) is the box minus the open space
//! of the mechanisms and the movable parts. It is built on the grid of all rectangle
//! coordinates: a grid cell is frame unless a removed rectangle covers it; runs of frame
//! cells in a row are merged, then identical runs of consecutive rows. The result covers
//! exactly the frame, with pairwise disjoint interiors.
//!
//! Complexity: O(X·Y) for X distinct x-coordinates and Y distinct y-coordinates.

/// A closed axis-parallel rectangle `[x0, x1] × [y0, y1]` with `x0 < x1`, `y0 < y1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Rect {
    /// Left.
    pub x0: i64,
    /// Bottom.
    pub y0: i64,
    /// Right.
    pub x1: i64,
    /// Top.
    pub y1: i64,
}

impl Rect {
    /// `[x0, x1] × [y0, y1]`.
    pub const fn new(x0: i64, y0: i64, x1: i64, y1: i64) -> Rect {
        Rect { x0, y0, x1, y1 }
    }

    /// Counter-clockwise corners.
    pub fn corners(&self) -> [[i64; 2]; 4] {
        [
            [self.x0, self.y0],
            [self.x1, self.y0],
            [self.x1, self.y1],
            [self.x0, self.y1],
        ]
    }

    /// Whether the interiors meet.
    pub fn overlaps(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }

    /// Width.
    pub fn width(&self) -> i64 {
        self.x1 - self.x0
    }

    /// Height.
    pub fn height(&self) -> i64 {
        self.y1 - self.y0
    }
}

/// `outer` minus the union of `holes`, as rectangles with disjoint interiors.
///
/// ```
/// use apart::hardness::gadget::{Rect, box_minus};
/// let frame = box_minus(Rect::new(0, 0, 4, 3), &[Rect::new(1, 1, 3, 3)]);
/// let area: i64 = frame.iter().map(|r| r.width() * r.height()).sum();
/// assert_eq!(area, 12 - 4);
/// assert_eq!(frame.len(), 3); // a U: two posts and the floor
/// ```
pub fn box_minus(outer: Rect, holes: &[Rect]) -> Vec<Rect> {
    let mut xs: Vec<i64> = vec![outer.x0, outer.x1];
    let mut ys: Vec<i64> = vec![outer.y0, outer.y1];
    for h in holes {
        for x in [h.x0, h.x1] {
            if x > outer.x0 && x < outer.x1 {
                xs.push(x);
            }
        }
        for y in [h.y0, h.y1] {
            if y > outer.y0 && y < outer.y1 {
                ys.push(y);
            }
        }
    }
    xs.sort_unstable();
    xs.dedup();
    ys.sort_unstable();
    ys.dedup();
    let (nx, ny) = (xs.len() - 1, ys.len() - 1);
    let mut solid = vec![true; nx * ny];
    let idx = |v: &[i64], a: i64| v.partition_point(|&x| x < a);
    for h in holes {
        let (i0, i1) = (idx(&xs, h.x0.max(outer.x0)), idx(&xs, h.x1.min(outer.x1)));
        let (j0, j1) = (idx(&ys, h.y0.max(outer.y0)), idx(&ys, h.y1.min(outer.y1)));
        for j in j0..j1 {
            for i in i0..i1 {
                solid[j * nx + i] = false;
            }
        }
    }
    let mut out = Vec::new();
    // open[(x0, x1)] = y where a rectangle of that x-range started
    let mut open: Vec<(i64, i64, i64)> = Vec::new();
    for j in 0..ny {
        let mut runs: Vec<(i64, i64)> = Vec::new();
        let mut i = 0;
        while i < nx {
            if solid[j * nx + i] {
                let s = i;
                while i < nx && solid[j * nx + i] {
                    i += 1;
                }
                runs.push((xs[s], xs[i]));
            } else {
                i += 1;
            }
        }
        let mut next_open = Vec::with_capacity(runs.len());
        for (a, b) in runs {
            if let Some(k) = open.iter().position(|&(x0, x1, _)| x0 == a && x1 == b) {
                next_open.push(open.swap_remove(k));
            } else {
                next_open.push((a, b, ys[j]));
            }
        }
        for (x0, x1, y0) in open {
            out.push(Rect::new(x0, y0, x1, ys[j]));
        }
        open = next_open;
    }
    for (x0, x1, y0) in open {
        out.push(Rect::new(x0, y0, x1, outer.y1));
    }
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn covers_exactly() {
        let outer = Rect::new(-5, -4, 20, 9);
        let holes = [
            Rect::new(0, 0, 10, 2),
            Rect::new(3, 2, 4, 9),
            Rect::new(12, -4, 14, 0),
            Rect::new(9, 1, 15, 3),
        ];
        let frame = box_minus(outer, &holes);
        for (a, r) in frame.iter().enumerate() {
            for s in &frame[a + 1..] {
                assert!(!r.overlaps(s));
            }
            for h in &holes {
                assert!(!r.overlaps(h));
            }
        }
        // every unit cell of the box is in the frame or a hole
        for x in outer.x0..outer.x1 {
            for y in outer.y0..outer.y1 {
                let cell = Rect::new(x, y, x + 1, y + 1);
                let n = frame.iter().filter(|r| r.overlaps(&cell)).count()
                    + holes.iter().filter(|r| r.overlaps(&cell)).count().min(1);
                assert_eq!(n, 1, "({x}, {y})");
            }
        }
    }
}
