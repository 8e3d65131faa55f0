//! A static bounding-volume hierarchy over integer boxes, for candidate searches.
//!
//! Boxes are closed, in `i64` (coordinates beyond `i64` are saturated outwards, so a box
//! always contains what it bounds); a query returns every item whose box meets the
//! query box, and possibly nothing more exact than that — callers follow with an exact
//! test. Built by median splits on the longer axis.
//!
//! Complexity: O(N log N) to build, O(log N + k) per query for well-spread boxes.

/// A closed box `[x0, x1] × [y0, y1]`.
pub type IBox = [i64; 4];

/// Whether two closed boxes meet.
#[inline]
pub fn boxes_meet(a: &IBox, b: &IBox) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

fn union(a: &IBox, b: &IBox) -> IBox {
    [
        a[0].min(b[0]),
        a[1].min(b[1]),
        a[2].max(b[2]),
        a[3].max(b[3]),
    ]
}

#[derive(Clone, Debug)]
struct Node {
    bbox: IBox,
    /// Leaf: items `start..end` of `order`; inner: children `left`, `left + 1`.
    start: u32,
    end: u32,
    left: u32,
}

/// The hierarchy.
#[derive(Clone, Debug)]
pub struct Bvh {
    nodes: Vec<Node>,
    order: Vec<u32>,
    boxes: Vec<IBox>,
}

const LEAF: usize = 8;

impl Bvh {
    /// Builds the hierarchy of the given boxes (item `i` is `boxes[i]`).
    pub fn new(boxes: Vec<IBox>) -> Bvh {
        let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
        let mut nodes = Vec::new();
        if !boxes.is_empty() {
            nodes.push(Node {
                bbox: boxes[0],
                start: 0,
                end: 0,
                left: 0,
            });
            Self::build(&boxes, &mut order, &mut nodes, 0, 0, boxes.len());
        }
        Bvh {
            nodes,
            order,
            boxes,
        }
    }

    fn build(
        boxes: &[IBox],
        order: &mut [u32],
        nodes: &mut Vec<Node>,
        node: usize,
        start: usize,
        end: usize,
    ) {
        let mut bb = boxes[order[start] as usize];
        for &i in &order[start + 1..end] {
            bb = union(&bb, &boxes[i as usize]);
        }
        nodes[node].bbox = bb;
        if end - start <= LEAF {
            nodes[node].start = start as u32;
            nodes[node].end = end as u32;
            nodes[node].left = u32::MAX;
            return;
        }
        let wide = (bb[2] as i128 - bb[0] as i128) >= (bb[3] as i128 - bb[1] as i128);
        let key = |i: &u32| -> i128 {
            let b = &boxes[*i as usize];
            if wide {
                b[0] as i128 + b[2] as i128
            } else {
                b[1] as i128 + b[3] as i128
            }
        };
        let mid = (start + end) / 2;
        order[start..end].select_nth_unstable_by_key(mid - start, key);
        let left = nodes.len();
        nodes[node].left = left as u32;
        for _ in 0..2 {
            nodes.push(Node {
                bbox: bb,
                start: 0,
                end: 0,
                left: 0,
            });
        }
        Self::build(boxes, order, nodes, left, start, mid);
        Self::build(boxes, order, nodes, left + 1, mid, end);
    }

    /// Calls `f` on every item whose box meets `q`.
    pub fn query(&self, q: &IBox, f: &mut dyn FnMut(usize)) {
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = vec![0usize];
        while let Some(n) = stack.pop() {
            let node = &self.nodes[n];
            if !boxes_meet(&node.bbox, q) {
                continue;
            }
            if node.left == u32::MAX {
                for &i in &self.order[node.start as usize..node.end as usize] {
                    if boxes_meet(&self.boxes[i as usize], q) {
                        f(i as usize);
                    }
                }
            } else {
                stack.push(node.left as usize);
                stack.push(node.left as usize + 1);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_exactly_the_meeting_boxes() {
        let mut boxes = Vec::new();
        for i in 0..40i64 {
            for j in 0..7i64 {
                boxes.push([i * 3, j * 5, i * 3 + 2 + (i % 4), j * 5 + 1 + (j % 3)]);
            }
        }
        boxes.push([-100, 2, 500, 2]);
        let bvh = Bvh::new(boxes.clone());
        for q in [
            [0, 0, 0, 0],
            [5, 5, 9, 11],
            [-1000, -1000, 1000, 1000],
            [7, 2, 7, 2],
        ] {
            let mut got = Vec::new();
            bvh.query(&q, &mut |i| got.push(i));
            got.sort();
            let want: Vec<usize> = (0..boxes.len())
                .filter(|&i| boxes_meet(&boxes[i], &q))
                .collect();
            assert_eq!(got, want);
        }
    }
}
