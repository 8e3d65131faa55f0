//! The direction filter of the number layer against big integers, on inputs built to defeat
//! it: decimal coordinates with 15 significant digits put on their common grid (the SGAL
//! files' kind: 47-bit integers), 40–62-bit coordinates, exact degeneracies (`c = λa + μb`,
//! parallel and opposite vectors) and nearly degenerate ones (one unit off), through every
//! width of `IntVec3` (the cross products of cross products reach `i128`, `I256` and big
//! integers). Every sign — dot, determinant, same direction — must equal the sign of the
//! big-integer polynomial; a wrong sign is a bug of the filter's error bound.

use apart::exact::{IntVec3, Sign};
use num_bigint::BigInt;
use proptest::prelude::*;

fn big_dot(a: &[BigInt; 3], b: &[BigInt; 3]) -> BigInt {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

fn big_cross(a: &[BigInt; 3], b: &[BigInt; 3]) -> [BigInt; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

fn big_det(a: &[BigInt; 3], b: &[BigInt; 3], c: &[BigInt; 3]) -> BigInt {
    big_dot(a, &big_cross(b, c))
}

fn same(a: &[BigInt; 3], b: &[BigInt; 3]) -> bool {
    big_cross(a, b)
        .iter()
        .all(|x| x.sign() == num_bigint::Sign::NoSign)
        && big_dot(a, b).sign() == num_bigint::Sign::Plus
}

/// Every sign the filter gives on `a`, `b`, `c` (and on their cross products and sums,
/// which reach the wider widths) equals the big-integer sign.
fn check(a: &IntVec3, b: &IntVec3, c: &IntVec3) {
    let (x, y, z) = (a.to_big(), b.to_big(), c.to_big());
    assert_eq!(a.dot_sign(b), Sign::of(&big_dot(&x, &y)), "dot {x:?} {y:?}");
    assert_eq!(
        IntVec3::det_sign(a, b, c),
        Sign::of(&big_det(&x, &y, &z)),
        "det {x:?} {y:?} {z:?}"
    );
    if !a.is_zero() && !b.is_zero() {
        assert_eq!(a.same_direction(b), same(&x, &y), "same {x:?} {y:?}");
    }
    let ab = a.cross(b);
    assert_eq!(ab.to_big(), big_cross(&x, &y));
    let s = a.add(b);
    for v in [&ab, &s] {
        let w = v.to_big();
        assert_eq!(v.dot_sign(c), Sign::of(&big_dot(&w, &z)), "dot {w:?} {z:?}");
        assert_eq!(
            IntVec3::det_sign(v, a, c),
            Sign::of(&big_det(&w, &x, &z)),
            "det {w:?} {x:?} {z:?}"
        );
    }
    // the degree-4 and degree-8 constructions of the arrangement: vertices (cross products
    // of normals) and the determinants of three of them
    let (bc, ca) = (b.cross(c), c.cross(a));
    let (u, v, w) = (ab.cross(&bc), bc.cross(&ca), ca.cross(&ab));
    let (bu, bv, bw) = (u.to_big(), v.to_big(), w.to_big());
    assert_eq!(
        IntVec3::det_sign(&u, &v, &w),
        Sign::of(&big_det(&bu, &bv, &bw)),
        "deep det"
    );
    assert_eq!(u.dot_sign(&v), Sign::of(&big_dot(&bu, &bv)), "deep dot");
    assert_eq!(
        IntVec3::det_sign(&ab, &u, &u.add(&v)),
        Sign::of(&big_det(
            &big_cross(&x, &y),
            &bu,
            &[&bu[0] + &bv[0], &bu[1] + &bv[1], &bu[2] + &bv[2]]
        )),
        "deep det with a sum"
    );
    if !u.is_zero() && !v.is_zero() {
        assert_eq!(u.same_direction(&v), same(&bu, &bv), "deep same");
        assert!(u.same_direction(&u.add(&u)) || u.is_zero());
        assert!(!u.same_direction(&u.neg()));
    }
}

/// A 15-significant-digit decimal in `[-10, 10)` on the grid `10^14` (the SGAL coordinates'
/// kind, `6.18519497029047`: 47-bit grid integers).
fn decimal15() -> impl Strategy<Value = i64> + Clone {
    -999_999_999_999_999i64..1_000_000_000_000_000
}

fn vec_of(s: impl Strategy<Value = i64> + Clone) -> impl Strategy<Value = [i64; 3]> {
    [s.clone(), s.clone(), s]
}

fn bits(b: u32) -> impl Strategy<Value = i64> + Clone {
    let m = (1i64 << (b - 1)) - 1;
    prop_oneof![
        -m..=m,
        Just(m),
        Just(-m),
        Just(m - 1),
        Just(1i64),
        Just(0i64)
    ]
}

/// `c` from `a` and `b`: independent, exactly `λa + μb` (within the components' range),
/// or one unit off it.
fn third(a: [i64; 3], b: [i64; 3], k: u8, l: i64, m: i64, c: [i64; 3]) -> [i64; 3] {
    let comb = |off: i64| {
        let mut v = [0i64; 3];
        for i in 0..3 {
            let x = (l as i128) * (a[i] as i128) + (m as i128) * (b[i] as i128) + off as i128;
            v[i] = x.clamp(-(1i128 << 62) + 1, (1i128 << 62) - 1) as i64;
        }
        v
    };
    match k % 4 {
        0 => c,
        1 => comb(0),
        2 => comb(1),
        _ => [a[0], a[1], a[2] + 1],
    }
}

proptest! {
    #![proptest_config(crate::prop_config(512))]
    #[test]
    fn direction_filter_on_decimal_grid_integers(
        a in vec_of(decimal15()), b in vec_of(decimal15()), c in vec_of(decimal15()),
        k in any::<u8>(), l in -3i64..=3, m in -3i64..=3,
    ) {
        let c = third(a, b, k, l, m, c);
        check(&IntVec3::from_i64_exact(a), &IntVec3::from_i64_exact(b), &IntVec3::from_i64_exact(c));
    }

    #[test]
    fn direction_filter_on_40_to_62_bit_integers(
        w in 40u32..=62,
        a in vec_of(bits(62)), b in vec_of(bits(62)), c in vec_of(bits(62)),
        k in any::<u8>(), l in -2i64..=2, m in -2i64..=2,
    ) {
        let shrink = |v: [i64; 3]| v.map(|x| x >> (62 - w));
        let (a, b) = (shrink(a), shrink(b));
        let c = third(a, b, k, l, m, shrink(c));
        check(&IntVec3::from_i64_exact(a), &IntVec3::from_i64_exact(b), &IntVec3::from_i64_exact(c));
    }

    #[test]
    fn direction_filter_on_parallel_and_opposite_vectors(
        a in vec_of(decimal15()), s in 1i64..1000, t in 1i64..1000, c in vec_of(bits(50)),
    ) {
        let a = a.map(|x| x / 1000);
        let (u, v) = (a.map(|x| x * s), a.map(|x| -x * t));
        check(&IntVec3::from_i64_exact(u), &IntVec3::from_i64_exact(v), &IntVec3::from_i64_exact(c));
        check(&IntVec3::from_i64_exact(u), &IntVec3::from_i64_exact(a.map(|x| x * t)), &IntVec3::from_i64_exact(c));
    }
}
