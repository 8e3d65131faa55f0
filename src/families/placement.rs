//! Exact placements of generated planar assemblies: rotations from Pythagorean triples and
//! similarities `x ↦ s·R·x + t`, so that contacts stop being axis-aligned and float kernels
//! must round while the exact kernels see the same geometry.

use super::planar::GenerateError;
use super::rng::SplitMix64;
use crate::geom2::RatPoint;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// Primitive Pythagorean triples `(a, b, c)`, `a² + b² = c²`, by increasing `c`: the
/// rotations [`Placement::random`] picks from.
pub const PYTHAGOREAN_TRIPLES: [(i64, i64, i64); 12] = [
    (3, 4, 5),
    (5, 12, 13),
    (8, 15, 17),
    (7, 24, 25),
    (20, 21, 29),
    (12, 35, 37),
    (9, 40, 41),
    (28, 45, 53),
    (11, 60, 61),
    (33, 56, 65),
    (48, 55, 73),
    (65, 72, 97),
];

/// An exact rotation by the angle whose cosine is `a/c` and sine `b/c`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rotation {
    a: i64,
    b: i64,
    c: i64,
}

impl Rotation {
    /// The identity.
    pub const IDENTITY: Rotation = Rotation { a: 1, b: 0, c: 1 };

    /// The rotation with cosine `a/c` and sine `b/c`; `a² + b² = c²` and `c > 0` are checked.
    ///
    /// ```
    /// use apart::families::Rotation;
    /// assert!(Rotation::pythagorean(3, -4, 5).is_ok());
    /// assert!(Rotation::pythagorean(1, 1, 1).is_err());
    /// ```
    pub fn pythagorean(a: i64, b: i64, c: i64) -> Result<Rotation, GenerateError> {
        let sq = |x: i64| x as i128 * x as i128;
        if c <= 0 || sq(a) + sq(b) != sq(c) {
            return Err(GenerateError::NotPythagorean(a, b, c));
        }
        Ok(Rotation { a, b, c })
    }

    /// `(a, b, c)`.
    pub fn triple(&self) -> (i64, i64, i64) {
        (self.a, self.b, self.c)
    }
}

/// An exact similarity `x ↦ scale · R · x + translation` (orientation-preserving).
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// The rotation `R`.
    pub rotation: Rotation,
    /// A positive scale.
    pub scale: BigRational,
    /// The translation.
    pub translation: RatPoint,
}

impl Placement {
    /// The identity.
    pub fn identity() -> Placement {
        Placement {
            rotation: Rotation::IDENTITY,
            scale: BigRational::one(),
            translation: [BigRational::zero(), BigRational::zero()],
        }
    }

    /// A placement; the scale must be positive.
    pub fn new(
        rotation: Rotation,
        scale: BigRational,
        translation: RatPoint,
    ) -> Result<Placement, GenerateError> {
        if !scale.is_positive() {
            return Err(GenerateError::NonPositiveScale(scale));
        }
        Ok(Placement {
            rotation,
            scale,
            translation,
        })
    }

    /// A random placement drawn from `rng`:
    /// - `rotate`: a rotation from [`PYTHAGOREAN_TRIPLES`] in a random quadrant (with
    ///   `decimal` only those whose `c` divides a power of ten — `(3, 4, 5)`, `(7, 24, 25)` —
    ///   so coordinates stay finite decimals), otherwise none;
    /// - `decimal`: scale `1/10` or `1/100` and a translation by decimals with at most two
    ///   digits after the point (what CAD files in millimetres look like), otherwise scale 1
    ///   and, when rotating, a translation by fractions `p/q`, `q ≤ 7`.
    ///
    /// Unrotated, non-decimal placements are the identity. No coordinate of a result is a
    /// float; the float kernels round them when they read them.
    pub fn random(rng: &mut SplitMix64, rotate: bool, decimal: bool) -> Placement {
        let rotation = if rotate {
            let (a, b, c) = if decimal {
                [(3, 4, 5), (7, 24, 25)][rng.index(2)]
            } else {
                PYTHAGOREAN_TRIPLES[rng.index(PYTHAGOREAN_TRIPLES.len())]
            };
            let (a, b) = if rng.chance(1, 2) { (a, b) } else { (b, a) };
            let a = if rng.chance(1, 2) { a } else { -a };
            let b = if rng.chance(1, 2) { b } else { -b };
            Rotation { a, b, c }
        } else {
            Rotation::IDENTITY
        };
        let frac = |rng: &mut SplitMix64, den: u64| -> BigRational {
            let num = rng.below(40 * den + 1) as i64 - (20 * den) as i64;
            BigRational::new(num.into(), (den as i64).into())
        };
        let (scale, translation) = if decimal {
            let den = [10u64, 100][rng.index(2)];
            let scale = BigRational::new(1.into(), (den as i64).into());
            (scale, [frac(rng, den), frac(rng, den)])
        } else if rotate {
            let den = 1 + rng.below(7);
            (BigRational::one(), [frac(rng, den), frac(rng, den)])
        } else {
            (
                BigRational::one(),
                [BigRational::zero(), BigRational::zero()],
            )
        };
        Placement {
            rotation,
            scale,
            translation,
        }
    }

    /// Whether this is the identity map.
    pub fn is_identity(&self) -> bool {
        *self == Placement::identity()
    }

    /// The image of a point.
    ///
    /// ```
    /// use apart::families::{Placement, Rotation};
    /// use num_rational::BigRational;
    /// let r = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    /// let p = Placement::new(Rotation::pythagorean(3, 4, 5).unwrap(), r(1, 1), [r(0, 1), r(1, 2)]).unwrap();
    /// assert_eq!(p.apply(&[r(1, 1), r(0, 1)]), [r(3, 5), r(13, 10)]);
    /// ```
    pub fn apply(&self, p: &RatPoint) -> RatPoint {
        let Rotation { a, b, c } = self.rotation;
        let k = &self.scale / BigRational::from_integer(c.into());
        let (a, b) = (
            BigRational::from_integer(a.into()),
            BigRational::from_integer(b.into()),
        );
        [
            (&a * &p[0] - &b * &p[1]) * &k + &self.translation[0],
            (&b * &p[0] + &a * &p[1]) * &k + &self.translation[1],
        ]
    }
}
