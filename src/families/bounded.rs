//! The planar generators of `apart generate` within their bounds: a running-bond wall of at
//! most [`MAX_WALL_BRICKS`] bricks ([`bounded_wall`]), and a random degenerate assembly of a
//! family named by its [`Family::name`], with 2 to [`MAX_RANDOM_PARTS`] parts, placed by a
//! random exact similarity drawn from its seed ([`bounded_random`]).

use super::{Family, Generated, Placement, SplitMix64, random_assembly, wall};
use std::fmt;

/// The most bricks of a generated wall.
pub const MAX_WALL_BRICKS: usize = 1_000_000;

/// The most parts of a generated random assembly.
pub const MAX_RANDOM_PARTS: usize = 100_000;

/// Why a generator's arguments were refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BoundsError {
    /// No bricks, or more than [`MAX_WALL_BRICKS`].
    Wall {
        /// Courses asked for.
        rows: usize,
        /// Bricks per course asked for.
        cols: usize,
    },
    /// No family of this name.
    UnknownFamily(String),
    /// Fewer than 2 parts or more than [`MAX_RANDOM_PARTS`].
    Parts(usize),
}

impl fmt::Display for BoundsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BoundsError::Wall { rows, cols } => write!(
                f,
                "generate wall: --rows and --cols must be positive, with at most 10^6 bricks (got {rows} × {cols})"
            ),
            BoundsError::UnknownFamily(name) => write!(
                f,
                "generate random: unknown family {} (rectangles, polyominoes, triangles, mixed)",
                crate::exact::text::quote_with(name, '\'')
            ),
            BoundsError::Parts(parts) => write!(
                f,
                "generate random: --parts must be between 2 and 100000 (got {parts})"
            ),
        }
    }
}

impl std::error::Error for BoundsError {}

/// A running-bond wall of `rows` courses of `cols` bricks ([`wall`]), at least one brick and
/// at most [`MAX_WALL_BRICKS`].
pub fn bounded_wall(rows: usize, cols: usize) -> Result<Generated, BoundsError> {
    if rows == 0 || cols == 0 || rows.checked_mul(cols).is_none_or(|x| x > MAX_WALL_BRICKS) {
        return Err(BoundsError::Wall { rows, cols });
    }
    Ok(wall(rows, cols))
}

/// A random assembly of the family named `family` with `parts` parts from `seed`
/// ([`random_assembly`]), placed by [`Placement::random`] (`rotate`, `decimal`) drawn from a
/// generator seeded from `seed`.
pub fn bounded_random(
    family: &str,
    parts: usize,
    seed: u64,
    rotate: bool,
    decimal: bool,
) -> Result<Generated, BoundsError> {
    let fam = (Family::ALL.into_iter().find(|f| f.name() == family))
        .ok_or_else(|| BoundsError::UnknownFamily(family.to_string()))?;
    if !(2..=MAX_RANDOM_PARTS).contains(&parts) {
        return Err(BoundsError::Parts(parts));
    }
    let g = random_assembly(fam, parts, seed);
    let mut rng = SplitMix64::new(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xA5A5);
    Ok(g.placed(&Placement::random(&mut rng, rotate, decimal)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds() {
        assert!(bounded_wall(3, 4).is_ok());
        for (r, c) in [(0, 4), (3, 0), (1001, 1000), (usize::MAX, 2)] {
            assert_eq!(
                bounded_wall(r, c).unwrap_err(),
                BoundsError::Wall { rows: r, cols: c }
            );
        }
        assert!(bounded_random("mixed", 5, 3, false, false).is_ok());
        let e = bounded_random("hexagons", 5, 3, false, false).unwrap_err();
        assert_eq!(e, BoundsError::UnknownFamily("hexagons".into()));
        assert_eq!(
            bounded_random("mixed", 1, 3, false, false).unwrap_err(),
            BoundsError::Parts(1)
        );
        assert_eq!(
            bounded_random("mixed", 100_001, 3, false, false).unwrap_err(),
            BoundsError::Parts(100_001)
        );
    }
}
