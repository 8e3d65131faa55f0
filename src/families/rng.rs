//! The one random-number generator of the generated families: SplitMix64 (Steele, Lea &
//! Flood 2014), implemented here so that a seed names the same input in every version of
//! apart and on every platform (no external crate whose streams may change).
//!
//! Two ways of drawing a bounded integer from the same stream are kept, because committed
//! seeds name inputs through each: [`SplitMix64::below`] (Lemire's multiply-and-reject:
//! planar families, contact models) and [`SplitMix64::below_by_zone`] (rejection below the
//! largest multiple, then the remainder: polyhedral box grids, random formulas).

/// The splitmix64 generator (Steele, Lea & Flood 2014): 64 bits of state, fixed output
/// stream, so every generated assembly is reproducible from its seed forever.
///
/// ```
/// use apart::families::SplitMix64;
/// let mut r = SplitMix64::new(7);
/// let a = r.next_u64();
/// assert_eq!(SplitMix64::new(7).next_u64(), a);
/// assert!(r.below(10) < 10);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator started at `seed`.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform integer in `0..n` (`n > 0`; returns 0 for `n == 0`), without modulo bias
    /// (Lemire's multiply-and-reject).
    pub fn below(&mut self, n: u64) -> u64 {
        if n == 0 {
            return 0;
        }
        let threshold = n.wrapping_neg() % n;
        loop {
            let m = self.next_u64() as u128 * n as u128;
            if (m as u64) >= threshold {
                return (m >> 64) as u64;
            }
        }
    }

    /// A uniform integer in `0..n` (`n > 0`) by rejection below the largest multiple of `n`,
    /// then the remainder (no modulo bias; a different draw from [`SplitMix64::below`] on
    /// the same stream).
    pub fn below_by_zone(&mut self, n: u64) -> u64 {
        debug_assert!(n > 0);
        let zone = u64::MAX - u64::MAX % n;
        loop {
            let x = self.next_u64();
            if x < zone {
                return x % n;
            }
        }
    }

    /// A uniform integer in `lo..=hi`, drawn by [`SplitMix64::below_by_zone`].
    pub fn range_by_zone(&mut self, lo: i64, hi: i64) -> i64 {
        lo + self.below_by_zone((hi - lo + 1) as u64) as i64
    }

    /// A uniform index in `0..n` (`n > 0`).
    pub fn index(&mut self, n: usize) -> usize {
        self.below(n as u64) as usize
    }

    /// `true` with probability `num / den`.
    pub fn chance(&mut self, num: u64, den: u64) -> bool {
        self.below(den) < num
    }

    /// Shuffles a slice (Fisher–Yates).
    pub fn shuffle<T>(&mut self, v: &mut [T]) {
        for i in (1..v.len()).rev() {
            let j = self.index(i + 1);
            v.swap(i, j);
        }
    }
}

/// The seed of the `index`-th input of a seeded series: a splitmix64 hash of both, so
/// neighbouring indices and neighbouring seeds give unrelated inputs.
///
/// ```
/// use apart::families::series_seed;
/// assert_ne!(series_seed(1, 0), series_seed(1, 1));
/// assert_eq!(series_seed(3, 9), series_seed(3, 9));
/// ```
pub fn series_seed(seed: u64, index: u64) -> u64 {
    let mut r = SplitMix64::new(seed ^ index.wrapping_mul(0xd1b5_4a32_d192_ed03));
    r.next_u64()
}
