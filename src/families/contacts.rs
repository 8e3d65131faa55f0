//! Generated contact models and assemblies: random models (degenerate on purpose) for the
//! property tests, benches and the `O(c⁵)` measurement, and polyhedral assemblies of boxes
//! (a cube grid, an engine-like assembly) whose contacts come from the geometry.
//!
//! Random models draw small integer coordinates and mostly axis-aligned normals, so points,
//! normals and whole rows repeat; face-face contacts are parallelograms of four coplanar
//! points (their rows span only a 3-space of R⁶: rank-deficient on purpose); `any_of`
//! contacts put two or three normals at one point (vertex against vertex); slots (a region
//! against faces on both sides), cylinders and threads add equality rows (sliding motions). A
//! spanning chain of contacts keeps the contact graph connected.

use super::rng::SplitMix64;
use crate::contact::model::Vector;
use crate::contact::{Contact, ContactModel};
use crate::geom3::{PartInput3, PieceInput};
use num_rational::BigRational;

pub(super) fn q(x: i64) -> BigRational {
    BigRational::from_integer(x.into())
}

pub(super) fn qv(v: &[i64]) -> Vector {
    v.iter().map(|&x| q(x)).collect()
}

fn cross(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
    crate::exact::num::vec::cross(&a, &b)
}

fn small(rng: &mut SplitMix64, lo: i64, hi: i64) -> i64 {
    lo + rng.below((hi - lo + 1) as u64) as i64
}

fn normal(rng: &mut SplitMix64, dim: usize) -> Vec<i64> {
    loop {
        let v: Vec<i64> = if rng.chance(3, 5) {
            let mut v = vec![0; dim];
            v[rng.index(dim)] = if rng.chance(1, 2) { 1 } else { -1 };
            v
        } else {
            (0..dim).map(|_| small(rng, -1, 1)).collect()
        };
        if v.iter().any(|&x| x != 0) {
            return v;
        }
    }
}

fn point(rng: &mut SplitMix64, dim: usize) -> Vec<i64> {
    (0..dim).map(|_| small(rng, -2, 2)).collect()
}

/// The next pair of distinct parts of a random contact model: while the chain `1, 2, …`
/// has not reached the last part, the next part of the chain against a random earlier one
/// (so that the contact graph is connected); after that a random ordered pair.
fn next_pair(rng: &mut SplitMix64, chain: &mut usize, parts: usize) -> (usize, usize) {
    if *chain + 1 < parts {
        *chain += 1;
        (*chain, rng.index(*chain))
    } else {
        let a = rng.index(parts);
        let mut b = rng.index(parts - 1);
        if b >= a {
            b += 1;
        }
        (a, b)
    }
}

/// A random contact model: `parts` parts, `contacts` contacts (at least `parts − 1`, a chain
/// keeps the contact graph connected), reproducible from `seed`.
///
/// ```
/// use apart::families::random_contact_model;
/// let m = random_contact_model(3, 5, 8, 7);
/// assert_eq!((m.parts.len(), m.contacts.len()), (5, 8));
/// assert_eq!(m, random_contact_model(3, 5, 8, 7));
/// ```
pub fn random_contact_model(dim: usize, parts: usize, contacts: usize, seed: u64) -> ContactModel {
    let mut rng = SplitMix64::new(seed);
    let names: Vec<String> = (0..parts).map(|i| format!("P{i}")).collect();
    let mut out: Vec<Contact> = Vec::with_capacity(contacts);
    let mut chain = 0;
    while out.len() < contacts {
        let k = out.len();
        let (a, b) = next_pair(&mut rng, &mut chain, parts);
        let pair = if rng.chance(1, 2) { [a, b] } else { [b, a] };
        let roll = rng.below(20);
        let c = if roll < 7 {
            Contact::Point {
                parts: pair,
                point: qv(&point(&mut rng, dim)),
                normal: qv(&normal(&mut rng, dim)),
            }
        } else if roll < 14 {
            let n = normal(&mut rng, dim);
            let b0 = point(&mut rng, dim);
            let pts: Vec<Vec<i64>> = if dim == 2 {
                let u = [-n[1], n[0]];
                let s = small(&mut rng, 1, 2);
                vec![b0.clone(), vec![b0[0] + s * u[0], b0[1] + s * u[1]]]
            } else {
                let n3 = [n[0], n[1], n[2]];
                let e = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
                    .into_iter()
                    .map(|e| cross(n3, e))
                    .find(|c| c.iter().any(|&x| x != 0))
                    .expect("some axis is not parallel to n");
                let f = cross(n3, e);
                let (s, t) = (small(&mut rng, 1, 2), small(&mut rng, 1, 2));
                let at = |i: i64, j: i64| -> Vec<i64> {
                    (0..3)
                        .map(|m| b0[m] + i * s * e[m] + j * t * f[m])
                        .collect()
                };
                vec![at(0, 0), at(1, 0), at(1, 1), at(0, 1)]
            };
            let points: Vec<Vector> = pts.iter().map(|p| qv(p)).collect();
            if roll >= 12 && k + 1 < contacts {
                // a slot: the same region against faces on both sides (sliding only)
                out.push(Contact::Polygon {
                    parts: pair,
                    points: points.clone(),
                    normal: qv(&n.iter().map(|x| -x).collect::<Vec<_>>()),
                });
            }
            Contact::Polygon {
                parts: pair,
                points,
                normal: qv(&n),
            }
        } else if roll < 18 {
            let p = point(&mut rng, dim);
            let alts = 2 + usize::from(dim == 3 && rng.chance(1, 3));
            Contact::AnyOf(
                (0..alts)
                    .map(|_| {
                        let parts = if rng.chance(1, 2) {
                            pair
                        } else {
                            [pair[1], pair[0]]
                        };
                        Contact::Point {
                            parts,
                            point: qv(&p),
                            normal: qv(&normal(&mut rng, dim)),
                        }
                    })
                    .collect(),
            )
        } else if dim == 2 || roll == 18 {
            Contact::Cylinder {
                parts: pair,
                point: qv(&point(&mut rng, dim)),
                axis: (dim == 3).then(|| qv(&normal(&mut rng, 3))),
            }
        } else {
            Contact::Thread {
                parts: pair,
                point: qv(&point(&mut rng, 3)),
                axis: qv(&normal(&mut rng, 3)),
                pitch: BigRational::new(small(&mut rng, -3, 3).into(), 4.into()),
            }
        };
        out.push(c);
    }
    ContactModel::new(Some(format!("random-{dim}d-{seed}")), dim, names, out)
        .expect("generated contacts are valid")
}

/// `c` point-plane contacts between `parts` parts with random points and normals (entries in
/// `−8 … 8`): rows in general position, for the `O(c⁵)` measurement; with `faces`, contacts
/// are grouped four at a time into face-face contacts (four coplanar points, degenerate).
pub fn random_point_contacts(parts: usize, c: usize, faces: bool, seed: u64) -> ContactModel {
    let mut rng = SplitMix64::new(seed);
    let names: Vec<String> = (0..parts).map(|i| format!("P{i}")).collect();
    let mut out = Vec::new();
    let mut made = 0;
    let mut chain = 0;
    while made < c {
        let (a, b) = next_pair(&mut rng, &mut chain, parts);
        let n = loop {
            let v: Vec<i64> = (0..3).map(|_| small(&mut rng, -8, 8)).collect();
            if v.iter().any(|&x| x != 0) {
                break v;
            }
        };
        if faces && c - made >= 4 {
            let n3 = [n[0], n[1], n[2]];
            let e = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
                .into_iter()
                .map(|e| cross(n3, e))
                .find(|x| x.iter().any(|&y| y != 0))
                .expect("some axis");
            let f = cross(n3, e);
            let b0: Vec<i64> = (0..3).map(|_| small(&mut rng, -8, 8)).collect();
            let at = |i: i64, j: i64| -> Vector {
                qv(&(0..3)
                    .map(|m| b0[m] + i * e[m] + j * f[m])
                    .collect::<Vec<_>>())
            };
            out.push(Contact::Polygon {
                parts: [a, b],
                points: vec![at(0, 0), at(1, 0), at(1, 1), at(0, 1)],
                normal: qv(&n),
            });
            made += 4;
        } else {
            let p: Vec<i64> = (0..3).map(|_| small(&mut rng, -8, 8)).collect();
            out.push(Contact::Point {
                parts: [a, b],
                point: qv(&p),
                normal: qv(&n),
            });
            made += 1;
        }
    }
    ContactModel::new(Some(format!("points-{c}-{seed}")), 3, names, out)
        .expect("generated contacts are valid")
}

/// An axis-aligned box `[lo, hi]` as a convex piece.
pub fn box_piece(name: &str, lo: [i64; 3], hi: [i64; 3]) -> PieceInput {
    let mut vertices = Vec::with_capacity(8);
    for x in [lo[0], hi[0]] {
        for y in [lo[1], hi[1]] {
            for z in [lo[2], hi[2]] {
                vertices.push([q(x), q(y), q(z)]);
            }
        }
    }
    PieceInput {
        name: name.to_string(),
        vertices,
        faces: Vec::new(),
    }
}

/// A box `[lo, hi]` with vertical rectangular holes (`[x0, y0, x1, y1]`, through its whole
/// height), cut into boxes: the grid of all hole and box coordinates, cells outside the
/// holes merged along `y` in each `x` strip.
pub fn box_with_holes(
    name: &str,
    lo: [i64; 3],
    hi: [i64; 3],
    holes: &[[i64; 4]],
) -> Vec<PieceInput> {
    let mut xs = vec![lo[0], hi[0]];
    let mut ys = vec![lo[1], hi[1]];
    for h in holes {
        xs.extend([h[0], h[2]]);
        ys.extend([h[1], h[3]]);
    }
    xs.sort_unstable();
    xs.dedup();
    ys.sort_unstable();
    ys.dedup();
    let in_hole = |x: i64, y: i64| {
        holes
            .iter()
            .any(|h| h[0] <= x && x < h[2] && h[1] <= y && y < h[3])
    };
    let mut out = Vec::new();
    for w in xs.windows(2) {
        let (x0, x1) = (w[0], w[1]);
        let mut start: Option<i64> = None;
        for v in ys.windows(2) {
            let (y0, y1) = (v[0], v[1]);
            if in_hole(x0, y0) {
                if let Some(s) = start.take() {
                    out.push(box_piece(
                        &format!("{name}{}", out.len()),
                        [x0, s, lo[2]],
                        [x1, y0, hi[2]],
                    ));
                }
            } else if start.is_none() {
                start = Some(y0);
            }
            if y1 == hi[1]
                && let Some(s) = start.take()
            {
                out.push(box_piece(
                    &format!("{name}{}", out.len()),
                    [x0, s, lo[2]],
                    [x1, y1, hi[2]],
                ));
            }
        }
    }
    out
}

pub(super) fn part(name: &str, pieces: Vec<PieceInput>) -> PartInput3 {
    PartInput3 {
        name: name.to_string(),
        pieces,
    }
}

/// A grid of `nx × ny × nz` unit cubes (face-face contacts with four coplanar points each,
/// plus the edge and corner contacts of diagonal neighbours).
pub fn cube_grid(nx: i64, ny: i64, nz: i64) -> Vec<PartInput3> {
    let mut parts = Vec::new();
    for z in 0..nz {
        for y in 0..ny {
            for x in 0..nx {
                let name = format!("c{x}{y}{z}");
                parts.push(part(
                    &name,
                    vec![box_piece(&name, [x, y, z], [x + 1, y + 1, z + 1])],
                ));
            }
        }
    }
    parts
}

/// A contact model moved by an exact rigid motion drawn from `seed`: a rotation composed of
/// Pythagorean rotations (`(3,4,5)`, `(7,24,25)`: their entries are finite decimals) about
/// `z` and, in space, about `x`, and a translation by decimals with one or two digits.
/// Points move, normals and axes turn, pitches stay. The allowed motions are the same (moved
/// along), so the locally free splits and their kinds are too; the rows now have long
/// decimal expansions, and four coplanar points stay exactly coplanar only in exact
/// arithmetic: the inputs on which float kernels go wrong.
pub fn moved(model: &ContactModel, seed: u64) -> ContactModel {
    let mut rng = SplitMix64::new(seed);
    let triples = [(3i64, 4i64, 5i64), (7, 24, 25)];
    let pick = |rng: &mut SplitMix64| {
        let (a, b, c) = triples[rng.index(2)];
        let (sa, sb) = (
            if rng.chance(1, 2) { 1 } else { -1 },
            if rng.chance(1, 2) { 1 } else { -1 },
        );
        (
            BigRational::new((sa * a).into(), c.into()),
            BigRational::new((sb * b).into(), c.into()),
        )
    };
    let d = model.dimension;
    let zero = || q(0);
    let one = || q(1);
    let (c1, s1) = pick(&mut rng);
    let rz = [
        [c1.clone(), -&s1, zero()],
        [s1.clone(), c1.clone(), zero()],
        [zero(), zero(), one()],
    ];
    let r = if d == 3 {
        let (c2, s2) = pick(&mut rng);
        let rx = [
            [one(), zero(), zero()],
            [zero(), c2.clone(), -&s2],
            [zero(), s2, c2],
        ];
        let mut m: [[BigRational; 3]; 3] = Default::default();
        for (i, row) in m.iter_mut().enumerate() {
            for (j, e) in row.iter_mut().enumerate() {
                *e = (0..3).map(|k| &rz[i][k] * &rx[k][j]).sum();
            }
        }
        m
    } else {
        rz
    };
    let t: Vec<BigRational> = (0..d)
        .map(|_| {
            let digits = 1 + rng.below(2) as u32;
            BigRational::new(
                (rng.below(2000) as i64 - 1000).into(),
                10i64.pow(digits).into(),
            )
        })
        .collect();
    let turn = |v: &Vector| -> Vector {
        (0..d)
            .map(|i| (0..d).map(|k| &r[i][k] * &v[k]).sum())
            .collect()
    };
    let place = |p: &Vector| -> Vector { turn(p).iter().zip(&t).map(|(a, b)| a + b).collect() };
    fn map(
        c: &Contact,
        turn: &dyn Fn(&Vector) -> Vector,
        place: &dyn Fn(&Vector) -> Vector,
    ) -> Contact {
        match c {
            Contact::Point {
                parts,
                point,
                normal,
            } => Contact::Point {
                parts: *parts,
                point: place(point),
                normal: turn(normal),
            },
            Contact::Polygon {
                parts,
                points,
                normal,
            } => Contact::Polygon {
                parts: *parts,
                points: points.iter().map(place).collect(),
                normal: turn(normal),
            },
            Contact::AnyOf(alts) => {
                Contact::AnyOf(alts.iter().map(|a| map(a, turn, place)).collect())
            }
            Contact::Cylinder { parts, point, axis } => Contact::Cylinder {
                parts: *parts,
                point: place(point),
                axis: axis.as_ref().map(turn),
            },
            Contact::Thread {
                parts,
                point,
                axis,
                pitch,
            } => Contact::Thread {
                parts: *parts,
                point: place(point),
                axis: turn(axis),
                pitch: pitch.clone(),
            },
        }
    }
    let contacts = model
        .contacts
        .iter()
        .map(|c| map(c, &turn, &place))
        .collect();
    ContactModel::new(
        model.name.as_ref().map(|n| format!("{n}, moved {seed}")),
        d,
        model.parts.clone(),
        contacts,
    )
    .expect("a rigid motion keeps a contact model valid")
}
