//! Generators of planar assemblies with exact rational coordinates.
//!
//! - [`wall`]: a running-bond brick wall, every brick touching its neighbours along
//!   edges (the scaling input of the benches, up to thousands of parts);
//! - [`random_assembly`]: random assemblies on an integer grid that are degenerate on
//!   purpose — shared edges, collinear contacts, vertices on edges (T-junctions), tight
//!   slots, empty cells — in four [`Family`]s: rectangles of a grid partition, polyominoes
//!   (the outline of a connected cell set), grid triangles (every cell cut by a
//!   diagonal), and a mix of unit squares and triangles;
//! - [`Placement`]: an exact similarity `x ↦ s·R·x + t` whose rotation `R` comes from a
//!   Pythagorean triple `(a/c, b/c)`, `a² + b² = c²`, so contacts stop being axis-aligned
//!   and floating-point kernels must round while the exact kernels see the same
//!   geometry.
//!
//! Every generator is deterministic: the same arguments give the same assembly on every
//! platform and every version of the dependencies (the random numbers come from the
//! in-crate [`SplitMix64`](super::SplitMix64), never from an external crate whose streams may change).
//!
//! Besides its parts (simple polygons, as a file would give them), a [`Generated`]
//! assembly keeps the convex cells it was built from — unit squares, grid triangles,
//! rectangles — which tile each part exactly. They are an independent convex
//! decomposition: a brute-force oracle can work on them without trusting the
//! decomposition [`Assembly2`] computes (`002`, Section 3: `P_j ⊖ P_i = ⋃ P_j^l ⊖ P_i^k`
//! holds for any convex decomposition).

use super::placement::Placement;
use super::rng::SplitMix64;
use crate::geom2::{Assembly2, AssemblyError, PartInput, RatPoint};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::collections::HashMap;
use std::fmt;

/// Why a generator argument is invalid.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GenerateError {
    /// `(a, b, c)` is not a Pythagorean triple with `c > 0`.
    NotPythagorean(i64, i64, i64),
    /// A similarity needs a positive scale.
    NonPositiveScale(BigRational),
}

impl fmt::Display for GenerateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GenerateError::NotPythagorean(a, b, c) => write!(
                f,
                "({a}, {b}, {c}) is not a Pythagorean triple (a² + b² = c², c > 0)"
            ),
            GenerateError::NonPositiveScale(s) => write!(
                f,
                "the scale {} is not positive",
                crate::exact::format_rational(s)
            ),
        }
    }
}

impl std::error::Error for GenerateError {}

/// The four random families of [`random_assembly`].
/// (The values of `apart compare --family`, with their help.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, clap::ValueEnum)]
pub enum Family {
    /// Rectangles of a (not necessarily guillotine) partition of a grid rectangle, some left
    /// empty: shared edges, T-junctions, channels of exactly one part's width.
    #[value(help = "Rectangles of a grid partition")]
    Rectangles,
    /// Connected sets of unit cells grown from random seeds, each given by the outline of
    /// its cells: interlocking non-convex parts, slots, collinear contacts.
    #[value(help = "Outlines of connected cell sets")]
    Polyominoes,
    /// Every cell cut by a random diagonal, the triangles grown into parts: slanted
    /// contacts and diagonal slots.
    #[value(help = "Grid cells cut by diagonals")]
    Triangles,
    /// Some cells whole, some cut by a diagonal: squares and triangles in one part.
    #[value(help = "Squares and triangles")]
    Mixed,
}

impl Family {
    /// Every family.
    pub const ALL: [Family; 4] = [
        Family::Rectangles,
        Family::Polyominoes,
        Family::Triangles,
        Family::Mixed,
    ];

    /// The family's name in lower case.
    pub fn name(self) -> &'static str {
        match self {
            Family::Rectangles => "rectangles",
            Family::Polyominoes => "polyominoes",
            Family::Triangles => "triangles",
            Family::Mixed => "mixed",
        }
    }
}

impl fmt::Display for Family {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A generated assembly: its parts, and the convex cells each part was built from.
#[derive(Clone, Debug, PartialEq)]
pub struct Generated {
    /// A name saying how it was made (family, size, seed, placement).
    pub name: String,
    /// The parts: names `p0, p1, …`, simple polygons with exact coordinates.
    pub parts: Vec<PartInput>,
    /// For every part, convex counter-clockwise cells (unit squares, grid triangles,
    /// rectangles) with pairwise disjoint interiors whose union is exactly the part.
    pub pieces: Vec<Vec<Vec<RatPoint>>>,
}

impl Generated {
    /// Validates the parts as an [`Assembly2`] (the generators only make valid ones; an
    /// error means fewer than two parts).
    pub fn assembly(&self) -> Result<Assembly2, AssemblyError> {
        Assembly2::new(Some(self.name.clone()), self.parts.clone())
    }

    /// The same assembly moved by a placement (parts and cells alike); the name records it.
    pub fn placed(&self, m: &Placement) -> Generated {
        if m.is_identity() {
            return self.clone();
        }
        let ring = |r: &Vec<RatPoint>| r.iter().map(|p| m.apply(p)).collect::<Vec<_>>();
        let (a, b, c) = m.rotation.triple();
        let f = crate::exact::format_rational;
        Generated {
            name: format!(
                "{}, placed by rotation ({a}/{c}, {b}/{c}), scale {}, translation ({}, {})",
                self.name,
                f(&m.scale),
                f(&m.translation[0]),
                f(&m.translation[1])
            ),
            parts: self
                .parts
                .iter()
                .map(|p| PartInput {
                    name: p.name.clone(),
                    polygons: p.polygons.iter().map(ring).collect(),
                })
                .collect(),
            pieces: self
                .pieces
                .iter()
                .map(|ps| ps.iter().map(ring).collect())
                .collect(),
        }
    }
}

type IPoint = [i64; 2];

fn rat_ring(r: &[IPoint]) -> Vec<RatPoint> {
    r.iter()
        .map(|p| {
            [
                BigRational::from_integer(BigInt::from(p[0])),
                BigRational::from_integer(BigInt::from(p[1])),
            ]
        })
        .collect()
}

fn rect(x0: i64, y0: i64, x1: i64, y1: i64) -> Vec<IPoint> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

fn from_integer_parts(name: String, parts: Vec<PartCells>) -> Generated {
    let mut inputs = Vec::with_capacity(parts.len());
    let mut pieces = Vec::with_capacity(parts.len());
    for (k, (polys, cells)) in parts.into_iter().enumerate() {
        inputs.push(PartInput {
            name: format!("p{k}"),
            polygons: polys.iter().map(|r| rat_ring(r)).collect(),
        });
        pieces.push(cells.iter().map(|r| rat_ring(r)).collect());
    }
    Generated {
        name,
        parts: inputs,
        pieces,
    }
}

/// A running-bond brick wall of `rows` courses of `cols` bricks.
///
/// Bricks are `2 × 1`; even rows (from the bottom, row 0) hold `cols` whole bricks
/// `[2k, 2k+2] × [y, y+1]`; odd rows are offset by one and hold `cols − 1` whole bricks
/// with a `1 × 1` half brick at each end, so every row spans `[0, 2·cols]` and every
/// brick touches its neighbours along edges (bricks of one row share vertical edges;
/// every whole brick above row 0 rests on two bricks, whose shared vertex lies inside its
/// bottom edge). Parts are named `p0, p1, …` row by row from the left; there are
/// `rows·cols + ⌊rows/2⌋` of them (`cols ≥ 1`).
///
/// Complexity: O(rows · cols).
///
/// ```
/// use apart::families::wall;
/// let w = wall(3, 4);
/// assert_eq!(w.parts.len(), 3 * 4 + 1);
/// let asm = w.assembly().unwrap();
/// assert_eq!(asm.parts.len(), 13);
/// ```
pub fn wall(rows: usize, cols: usize) -> Generated {
    let mut parts = Vec::new();
    let c = cols as i64;
    for y in 0..rows as i64 {
        let mut bricks = Vec::new();
        if y % 2 == 0 {
            for k in 0..c {
                bricks.push(rect(2 * k, y, 2 * k + 2, y + 1));
            }
        } else if c >= 1 {
            bricks.push(rect(0, y, 1, y + 1));
            for k in 0..c - 1 {
                bricks.push(rect(2 * k + 1, y, 2 * k + 3, y + 1));
            }
            bricks.push(rect(2 * c - 1, y, 2 * c, y + 1));
        }
        for b in bricks {
            parts.push((vec![b.clone()], vec![b]));
        }
    }
    from_integer_parts(
        format!("running-bond wall, {rows} rows of {cols} bricks"),
        parts,
    )
}

/// A random degenerate assembly of exactly `parts` parts of the given family, on an integer
/// grid, chosen by `seed` (see [`Family`]; use [`Generated::placed`] to rotate it).
///
/// The grid has about `parts · a / (1 − e)` cells, where the mean part size `a` (1 to 4
/// cells) and the share of empty cells `e` (0 to 30 %) are drawn from the seed too; parts
/// are grown from random seed cells over shared edges, so every part is connected. A part
/// whose cells have a single boundary loop without pinch vertices is one simple polygon
/// (its outline, straight vertices dropped: neighbours' vertices then lie inside its
/// edges); otherwise it is split greedily into several simple polygons.
///
/// Complexity: O(C log C) for C cells when every part's outline is simple (the common
/// case), O(C³) in the worst case (outline checks while splitting a part).
///
/// ```
/// use apart::families::{random_assembly, Family};
/// for f in Family::ALL {
///     let g = random_assembly(f, 6, 42);
///     assert_eq!(g.parts.len(), 6);
///     assert!(g.assembly().is_ok());
///     assert_eq!(g, random_assembly(f, 6, 42)); // deterministic
/// }
/// ```
pub fn random_assembly(family: Family, parts: usize, seed: u64) -> Generated {
    let mut rng = SplitMix64::new(seed ^ family_salt(family));
    let name = format!("random {family}, {parts} parts, seed {seed}");
    if parts == 0 {
        return from_integer_parts(name, Vec::new());
    }
    let built = match family {
        Family::Rectangles => rectangles(&mut rng, parts),
        Family::Polyominoes => tiled(&mut rng, parts, TileKind::Squares),
        Family::Triangles => tiled(&mut rng, parts, TileKind::Triangles),
        Family::Mixed => tiled(&mut rng, parts, TileKind::Mixed),
    };
    from_integer_parts(name, built)
}

fn family_salt(f: Family) -> u64 {
    match f {
        Family::Rectangles => 0x5245_4354,
        Family::Polyominoes => 0x504f_4c59,
        Family::Triangles => 0x5452_4941,
        Family::Mixed => 0x4d49_5845,
    }
}

/// Grid dimensions `(w, h)` with at least `cells` cells and a random aspect ratio.
fn grid_dims(rng: &mut SplitMix64, cells: usize) -> (usize, usize) {
    let cells = cells.max(1);
    let r = cells.isqrt();
    let side = if r * r == cells { r } else { r + 1 };
    let w = (side + rng.index(3)).saturating_sub(1).max(1);
    let h = cells.div_ceil(w).max(1);
    (w, h)
}

type PartCells = (Vec<Vec<IPoint>>, Vec<Vec<IPoint>>);

/// Rectangles of a grid partition: cells are covered lowest row first, each free cell
/// starting a random rectangle of free cells (sides up to 4), so the partitions need not be
/// guillotine ones (pinwheels occur); then rectangles are split or emptied until exactly
/// `parts` remain.
fn rectangles(rng: &mut SplitMix64, parts: usize) -> Vec<PartCells> {
    let empties = rng.index(parts / 3 + 1);
    let mean_area = 1 + rng.index(4);
    let (w, h) = grid_dims(rng, (parts + empties) * mean_area);
    let mut taken = vec![false; w * h];
    let mut rects: Vec<[usize; 4]> = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if taken[y * w + x] {
                continue;
            }
            let mut maxw = 0;
            while x + maxw < w && maxw < 4 && !taken[y * w + x + maxw] {
                maxw += 1;
            }
            let rw = 1 + rng.index(maxw);
            let mut maxh = 0;
            while y + maxh < h && maxh < 4 && (x..x + rw).all(|c| !taken[(y + maxh) * w + c]) {
                maxh += 1;
            }
            let rh = 1 + rng.index(maxh);
            for yy in y..y + rh {
                for xx in x..x + rw {
                    taken[yy * w + xx] = true;
                }
            }
            rects.push([x, y, x + rw, y + rh]);
        }
    }
    // split random rectangles (the result is still a partition) until there are enough
    while rects.len() < parts + empties {
        let splittable: Vec<usize> = (0..rects.len())
            .filter(|&i| rects[i][2] - rects[i][0] >= 2 || rects[i][3] - rects[i][1] >= 2)
            .collect();
        if splittable.is_empty() {
            break; // all unit cells; the grid has at least parts + empties cells
        }
        let i = splittable[rng.index(splittable.len())];
        let [x0, y0, x1, y1] = rects[i];
        let vertical = if x1 - x0 >= 2 && y1 - y0 >= 2 {
            rng.chance(1, 2)
        } else {
            x1 - x0 >= 2
        };
        if vertical {
            let cut = x0 + 1 + rng.index(x1 - x0 - 1);
            rects[i] = [x0, y0, cut, y1];
            rects.push([cut, y0, x1, y1]);
        } else {
            let cut = y0 + 1 + rng.index(y1 - y0 - 1);
            rects[i] = [x0, y0, x1, cut];
            rects.push([x0, cut, x1, y1]);
        }
    }
    rng.shuffle(&mut rects);
    rects.truncate(parts); // the others are left empty
    rects.sort_unstable_by_key(|r| (r[1], r[0]));
    rects
        .into_iter()
        .map(|[x0, y0, x1, y1]| {
            let r = rect(x0 as i64, y0 as i64, x1 as i64, y1 as i64);
            (vec![r.clone()], vec![r])
        })
        .collect()
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum TileKind {
    Squares,
    Triangles,
    Mixed,
}

/// Convex counter-clockwise tiles of a `w × h` grid, edge to edge (two tiles meet in a
/// whole common edge, a vertex, or not at all).
fn grid_tiles(rng: &mut SplitMix64, w: usize, h: usize, kind: TileKind) -> Vec<Vec<IPoint>> {
    let mut tiles = Vec::new();
    for y in 0..h as i64 {
        for x in 0..w as i64 {
            let cut = match kind {
                TileKind::Squares => false,
                TileKind::Triangles => true,
                TileKind::Mixed => rng.chance(1, 2),
            };
            if !cut {
                tiles.push(rect(x, y, x + 1, y + 1));
            } else if rng.chance(1, 2) {
                // diagonal (x, y) – (x+1, y+1)
                tiles.push(vec![[x, y], [x + 1, y], [x + 1, y + 1]]);
                tiles.push(vec![[x, y], [x + 1, y + 1], [x, y + 1]]);
            } else {
                // diagonal (x+1, y) – (x, y+1)
                tiles.push(vec![[x, y], [x + 1, y], [x, y + 1]]);
                tiles.push(vec![[x + 1, y], [x + 1, y + 1], [x, y + 1]]);
            }
        }
    }
    tiles
}

/// Tiles sharing an edge with each tile.
fn tile_adjacency(tiles: &[Vec<IPoint>]) -> Vec<Vec<usize>> {
    let mut by_edge: HashMap<(IPoint, IPoint), Vec<usize>> = HashMap::new();
    for (t, ring) in tiles.iter().enumerate() {
        let n = ring.len();
        for k in 0..n {
            let (a, b) = (ring[k], ring[(k + 1) % n]);
            let key = if a < b { (a, b) } else { (b, a) };
            by_edge.entry(key).or_default().push(t);
        }
    }
    let mut adj = vec![Vec::new(); tiles.len()];
    let mut keys: Vec<_> = by_edge.into_iter().collect();
    keys.sort_unstable(); // HashMap order must not leak into the output
    for (_, ts) in keys {
        if let [a, b] = ts[..] {
            adj[a].push(b);
            adj[b].push(a);
        }
    }
    adj
}

/// Parts grown from random seed tiles over shared edges, among tiles not left empty.
fn tiled(rng: &mut SplitMix64, parts: usize, kind: TileKind) -> Vec<PartCells> {
    // tiles per cell: 1 for squares, 2 for triangles, at least 1 for a mix
    let per_cell = if kind == TileKind::Triangles { 2 } else { 1 };
    let mean = 1 + rng.index(if kind == TileKind::Squares { 4 } else { 5 });
    let empty_tenths = rng.index(4); // 0 to 30 % empty
    let tiles_needed = (parts * mean * 10).div_ceil(10 - empty_tenths);
    let (w, h) = grid_dims(rng, tiles_needed.div_ceil(per_cell));
    let tiles = grid_tiles(rng, w, h, kind);
    debug_assert!(tiles.len() >= parts, "every part gets a seed tile");
    let adj = tile_adjacency(&tiles);
    let t = tiles.len();
    let mut order: Vec<usize> = (0..t).collect();
    rng.shuffle(&mut order);
    // the first `parts` tiles of the order are the seeds; empties come from the rest
    let mut empty = vec![false; t];
    let spare = t - parts;
    let n_empty = (spare * empty_tenths / 10).min(spare);
    for &i in &order[parts..parts + n_empty] {
        empty[i] = true;
    }
    let mut owner: Vec<Option<usize>> = vec![None; t];
    let mut frontier: Vec<Vec<usize>> = vec![Vec::new(); parts];
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); parts];
    for p in 0..parts {
        let s = order[p];
        owner[s] = Some(p);
        members[p].push(s);
        frontier[p].extend(adj[s].iter().copied());
    }
    let mut alive: Vec<usize> = (0..parts).collect();
    while !alive.is_empty() {
        let k = rng.index(alive.len());
        let p = alive[k];
        loop {
            if frontier[p].is_empty() {
                alive.swap_remove(k);
                break;
            }
            let i = rng.index(frontier[p].len());
            let c = frontier[p].swap_remove(i);
            if owner[c].is_none() && !empty[c] {
                owner[c] = Some(p);
                members[p].push(c);
                frontier[p].extend(adj[c].iter().copied());
                break;
            }
        }
    }
    members
        .into_iter()
        .map(|m| {
            let polys = simple_polygons(rng, &tiles, &adj, &m);
            let cells = m.iter().map(|&i| tiles[i].clone()).collect();
            (polys, cells)
        })
        .collect()
}

/// The outline of a union of edge-to-edge counter-clockwise tiles, if it is a single simple
/// loop (no hole, no pinch vertex), counter-clockwise with straight vertices dropped.
///
/// Boundary edges are the tile edges whose reverse is not a tile edge of the set; in an
/// edge-to-edge tiling two boundary edges meet only at tile vertices, so the boundary is a
/// simple polygon exactly when every vertex has one outgoing boundary edge and the edges
/// form one cycle.
fn simple_outline(tiles: &[Vec<IPoint>], set: &[usize]) -> Option<Vec<IPoint>> {
    let mut edges: HashMap<IPoint, Vec<IPoint>> = HashMap::new();
    let mut all: Vec<(IPoint, IPoint)> = Vec::new();
    for &t in set {
        let r = &tiles[t];
        for k in 0..r.len() {
            all.push((r[k], r[(k + 1) % r.len()]));
        }
    }
    let present: std::collections::HashSet<(IPoint, IPoint)> = all.iter().copied().collect();
    let mut count = 0usize;
    for &(a, b) in &all {
        if !present.contains(&(b, a)) {
            edges.entry(a).or_default().push(b);
            count += 1;
        }
    }
    if edges.values().any(|outs| outs.len() != 1) {
        return None;
    }
    let start = *edges.keys().min()?;
    let mut ring = vec![start];
    let mut cur = edges[&start][0];
    while cur != start {
        ring.push(cur);
        cur = edges.get(&cur)?[0];
        if ring.len() > count {
            return None;
        }
    }
    if ring.len() != count {
        return None; // more than one loop: a hole, or several components
    }
    // drop straight vertices
    let n = ring.len();
    let straight = |i: usize| {
        let (a, b, c) = (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n]);
        (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) == 0
    };
    let out: Vec<IPoint> = (0..n).filter(|&i| !straight(i)).map(|i| ring[i]).collect();
    Some(out)
}

/// Simple polygons covering a connected set of tiles: its outline when that is simple,
/// otherwise groups grown greedily (a tile joins a group while the group's outline stays
/// simple), each group's outline.
fn simple_polygons(
    rng: &mut SplitMix64,
    tiles: &[Vec<IPoint>],
    adj: &[Vec<usize>],
    set: &[usize],
) -> Vec<Vec<IPoint>> {
    if let Some(r) = simple_outline(tiles, set) {
        return vec![r];
    }
    let mut remaining: Vec<usize> = set.to_vec();
    remaining.sort_unstable();
    let mut out = Vec::new();
    while !remaining.is_empty() {
        let s = remaining.swap_remove(rng.index(remaining.len()));
        let mut group = vec![s];
        loop {
            let mut cand: Vec<usize> = group
                .iter()
                .flat_map(|&g| adj[g].iter().copied())
                .filter(|c| remaining.contains(c))
                .collect();
            cand.sort_unstable();
            cand.dedup();
            rng.shuffle(&mut cand);
            let mut grew = false;
            for c in cand {
                group.push(c);
                if simple_outline(tiles, &group).is_some() {
                    remaining.retain(|&x| x != c);
                    grew = true;
                } else {
                    group.pop();
                }
            }
            if !grew {
                break;
            }
        }
        out.push(simple_outline(tiles, &group).expect("a grown group is simple"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area2(r: &[IPoint]) -> i64 {
        let n = r.len();
        (0..n)
            .map(|i| r[i][0] * r[(i + 1) % n][1] - r[(i + 1) % n][0] * r[i][1])
            .sum()
    }

    #[test]
    fn outline_of_shapes() {
        let sq = |x: i64, y: i64| rect(x, y, x + 1, y + 1);
        // an L tromino: one loop of 6 vertices
        let tiles = vec![sq(0, 0), sq(1, 0), sq(0, 1)];
        let r = simple_outline(&tiles, &[0, 1, 2]).unwrap();
        assert_eq!(r.len(), 6);
        assert_eq!(area2(&r), 6);
        // two cells meeting at a corner: a pinch vertex
        let tiles = vec![sq(0, 0), sq(1, 1)];
        assert!(simple_outline(&tiles, &[0, 1]).is_none());
        // a ring of 8 cells around a hole
        let ring: Vec<Vec<IPoint>> = [
            (0, 0),
            (1, 0),
            (2, 0),
            (2, 1),
            (2, 2),
            (1, 2),
            (0, 2),
            (0, 1),
        ]
        .iter()
        .map(|&(x, y)| sq(x, y))
        .collect();
        let all: Vec<usize> = (0..8).collect();
        assert!(simple_outline(&ring, &all).is_none());
        let adj = tile_adjacency(&ring);
        let polys = simple_polygons(&mut SplitMix64::new(1), &ring, &adj, &all);
        assert!(polys.len() >= 2);
        assert_eq!(polys.iter().map(|p| area2(p)).sum::<i64>(), 16);
    }

    #[test]
    fn below_is_in_range_and_spread() {
        let mut r = SplitMix64::new(0);
        let mut seen = [0u32; 5];
        for _ in 0..1000 {
            seen[r.index(5)] += 1;
        }
        assert!(seen.iter().all(|&c| c > 150), "{seen:?}");
        assert_eq!(r.below(0), 0);
    }
}
