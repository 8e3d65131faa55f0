//! The labelled translational C-obstacles `X/Y` of Wilson et al. (`000`), Section 4.1: the
//! translations of a convex piece `A` of a moving part that make its interior meet a convex
//! piece `B` of a fixed part form the interior of the Minkowski difference `B ⊖ A`
//! (reference point at the origin of the assembled placement). They are the input of the
//! free space ([`super::FreeSpace2`]) and the first piece of the interference diagram of
//! Section 4; each is computed on the exact kernel the kernel table picks for the grid
//! coordinates ([`with_exact_kernel!`](crate::with_exact_kernel)).

use crate::blocking::PartSet;
use crate::exact::{Kernel, fits_exact_i64};
use crate::geom2::{Assembly2, minkowski_difference};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Zero;

/// A labelled translational C-obstacle `X/Y` (Section 4.1): the translations of piece
/// `moving_piece` of part `moving_part` that make its interior meet piece `fixed_piece` of
/// part `fixed_part` form the interior of `polygon` (convex, counter-clockwise, grid units).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CObstacle2 {
    /// The moving part `X`.
    pub moving_part: usize,
    /// The convex piece of `X`.
    pub moving_piece: usize,
    /// The fixed part `Y`.
    pub fixed_part: usize,
    /// The convex piece of `Y`.
    pub fixed_piece: usize,
    /// `Y_piece ⊖ X_piece`.
    pub polygon: Vec<[BigInt; 2]>,
}

/// The C-obstacles of the parts of `moving` among the other parts of an assembly (both in
/// their assembled placement). With `moving` a single part and the rest restricted, these
/// are the pairwise C-spaces the interference diagram superimposes.
///
/// Complexity: O(Σ (|A| + |B|)) over the pairs of convex pieces.
///
/// ```
/// use apart::blocking::PartSet;
/// use apart::io::read_assembly2;
/// use apart::motion::{FreeSpace2, c_obstacles};
/// use num_rational::BigRational;
/// // a peg in a slot: the peg only slides out upwards
/// let asm = read_assembly2(r#"{"parts": [
///   {"name": "holder", "polygon": [[0,0],[6,0],[6,4],[4,4],[4,1],[2,1],[2,4],[0,4]]},
///   {"name": "peg", "polygon": [[2,1],[4,1],[4,5],[2,5]]}]}"#).unwrap();
/// let peg = PartSet::from_indices(2, [1]);
/// let obs = c_obstacles(&asm, &peg);
/// assert!(obs.iter().all(|o| o.moving_part == 1 && o.fixed_part == 0));
/// let fs = FreeSpace2::of_subassembly(&asm, &peg);
/// let q = |x: i64, y: i64| [BigRational::from_integer(x.into()), BigRational::from_integer(y.into())];
/// assert!(fs.connected(&q(0, 0), &q(0, 10)).unwrap()); // up and out
/// assert!(fs.locate(&q(1, 0)).is_err()); // sideways is blocked
/// let path = fs.path(&q(0, 0), &q(9, 10)).unwrap().unwrap();
/// assert!(path.len() >= 3); // up first, then across
/// ```
pub fn c_obstacles(asm: &Assembly2, moving: &PartSet) -> Vec<CObstacle2> {
    let pieces: Vec<&[[BigInt; 2]]> = asm
        .parts
        .iter()
        .flat_map(|p| p.pieces.iter().map(Vec::as_slice))
        .collect();
    crate::with_exact_kernel!(fits(&pieces), c_obstacles_in, asm, moving)
}

fn c_obstacles_in<K: Kernel>(asm: &Assembly2, moving: &PartSet) -> Vec<CObstacle2>
where
    K::Coord: Into<BigInt>,
{
    let pieces: Vec<Vec<Vec<[K::Coord; 2]>>> = asm
        .parts
        .iter()
        .map(|p| p.pieces.iter().map(|q| on::<K>(q)).collect())
        .collect();
    let mut out = Vec::new();
    for i in moving.iter() {
        for j in (0..asm.parts.len()).filter(|&j| !moving.contains(j)) {
            for (a, pa) in pieces[i].iter().enumerate() {
                for (b, pb) in pieces[j].iter().enumerate() {
                    out.push(CObstacle2 {
                        moving_part: i,
                        moving_piece: a,
                        fixed_part: j,
                        fixed_piece: b,
                        polygon: difference::<K>(pb, pa),
                    });
                }
            }
        }
    }
    out
}

/// Whether grid polygons fit the exact kernel on machine integers (the kernel table picks
/// the kernel of the C-obstacles from it, [`with_exact_kernel!`](crate::with_exact_kernel)).
fn fits(polygons: &[&[[BigInt; 2]]]) -> bool {
    let max_bits = polygons
        .iter()
        .copied()
        .flatten()
        .flatten()
        .map(BigInt::bits)
        .max();
    fits_exact_i64(max_bits.unwrap_or(0))
}

/// A grid polygon in the coordinates of an exact kernel (which holds it: [`fits`]).
fn on<K: Kernel>(pts: &[[BigInt; 2]]) -> Vec<[K::Coord; 2]> {
    let zero = BigRational::zero();
    let c = |x: &BigInt| K::coord(x, &zero).expect("the kernel table's bound holds");
    pts.iter().map(|p| [c(&p[0]), c(&p[1])]).collect()
}

/// The Minkowski difference `B ⊖ A` of two convex polygons of an exact kernel, as grid points.
fn difference<K: Kernel>(fixed: &[[K::Coord; 2]], moving: &[[K::Coord; 2]]) -> Vec<[BigInt; 2]>
where
    K::Coord: Into<BigInt>,
{
    minkowski_difference::<K>(fixed, moving)
        .into_iter()
        .map(|v| v.point.map(Into::into))
        .collect()
}

/// The C-obstacles `B ⊖ A` of convex moving pieces among convex fixed pieces.
pub fn translation_obstacles(
    moving: &[Vec<[BigInt; 2]>],
    fixed: &[Vec<[BigInt; 2]>],
) -> Vec<Vec<[BigInt; 2]>> {
    let all: Vec<&[[BigInt; 2]]> = moving.iter().chain(fixed).map(Vec::as_slice).collect();
    crate::with_exact_kernel!(fits(&all), translation_obstacles_in, moving, fixed)
}

fn translation_obstacles_in<K: Kernel>(
    moving: &[Vec<[BigInt; 2]>],
    fixed: &[Vec<[BigInt; 2]>],
) -> Vec<Vec<[BigInt; 2]>>
where
    K::Coord: Into<BigInt>,
{
    let fixed: Vec<Vec<[K::Coord; 2]>> = fixed.iter().map(|b| on::<K>(b)).collect();
    let mut out = Vec::with_capacity(moving.len() * fixed.len());
    for a in moving {
        let a = on::<K>(a);
        for b in &fixed {
            out.push(difference::<K>(b, &a));
        }
    }
    out
}
