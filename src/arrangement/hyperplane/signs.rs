//! Sign vectors (covectors) and sets of hyperplanes, as bit sets.
//!
//! A face of a central arrangement is identified by its sign vector
//! `σ ∈ {−, 0, +}^m`, `σ_i = sign(a_i · x)` for any `x` in the face. Stored as two
//! bit sets (positive entries, negative entries), so composition and hashing cost a
//! few word operations for the usual sizes.

use crate::exact::Sign;
use std::fmt;

/// A set of indices in `0..len`, as bits.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BitSet {
    words: Box<[u64]>,
}

impl BitSet {
    /// The empty set over `0..len`.
    pub fn new(len: usize) -> BitSet {
        BitSet {
            words: vec![0; len.div_ceil(64)].into_boxed_slice(),
        }
    }

    /// Inserts `i`.
    #[inline]
    pub fn insert(&mut self, i: usize) {
        self.words[i / 64] |= 1 << (i % 64);
    }

    /// Whether `i` is in the set.
    #[inline]
    pub fn contains(&self, i: usize) -> bool {
        self.words[i / 64] >> (i % 64) & 1 == 1
    }

    /// Number of elements.
    pub fn count(&self) -> usize {
        self.words.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The elements, increasing.
    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.words.iter().enumerate().flat_map(|(k, &w)| {
            let mut w = w;
            std::iter::from_fn(move || {
                if w == 0 {
                    return None;
                }
                let b = w.trailing_zeros() as usize;
                w &= w - 1;
                Some(k * 64 + b)
            })
        })
    }
}

impl fmt::Debug for BitSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_set().entries(self.iter()).finish()
    }
}

/// A sign vector in `{−, 0, +}^len`.
///
/// ```
/// use apart::arrangement::hyperplane::SignVector;
/// use apart::exact::Sign;
/// let x: SignVector = "+0-0".parse().unwrap();
/// let y: SignVector = "-++-".parse().unwrap();
/// assert_eq!(x.compose(&y).to_string(), "++--");
/// assert_eq!(x.get(2), Sign::Negative);
/// assert_eq!((-&x).to_string(), "-0+0");
/// ```
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SignVector {
    len: usize,
    /// positive bits in `words[..w]`, negative bits in `words[w..]`.
    words: Box<[u64]>,
}

impl SignVector {
    /// The zero vector of length `len`.
    pub fn zero(len: usize) -> SignVector {
        SignVector {
            len,
            words: vec![0; 2 * len.div_ceil(64)].into_boxed_slice(),
        }
    }

    /// The vector with the given entries.
    pub fn from_signs(signs: &[Sign]) -> SignVector {
        let mut v = SignVector::zero(signs.len());
        for (i, &s) in signs.iter().enumerate() {
            v.set(i, s);
        }
        v
    }

    #[inline]
    fn half(&self) -> usize {
        self.words.len() / 2
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the vector has no entries.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Entry `i`.
    #[inline]
    pub fn get(&self, i: usize) -> Sign {
        let (k, b) = (i / 64, i % 64);
        if self.words[k] >> b & 1 == 1 {
            Sign::Positive
        } else if self.words[self.half() + k] >> b & 1 == 1 {
            Sign::Negative
        } else {
            Sign::Zero
        }
    }

    /// Sets entry `i`.
    #[inline]
    pub fn set(&mut self, i: usize, s: Sign) {
        let (k, b) = (i / 64, i % 64);
        let h = self.half();
        self.words[k] &= !(1 << b);
        self.words[h + k] &= !(1 << b);
        match s {
            Sign::Positive => self.words[k] |= 1 << b,
            Sign::Negative => self.words[h + k] |= 1 << b,
            Sign::Zero => {}
        }
    }

    /// The composition `self ∘ other`: `self_i` where it is nonzero, `other_i` elsewhere.
    /// (The sign vector of `x + εy` for small `ε > 0`, `x` in the face of `self`, `y` in that
    /// of `other`.)
    pub fn compose(&self, other: &SignVector) -> SignVector {
        debug_assert_eq!(self.len, other.len);
        let h = self.half();
        let mut words = self.words.clone();
        for k in 0..h {
            let zero = !(self.words[k] | self.words[h + k]);
            words[k] |= other.words[k] & zero;
            words[h + k] |= other.words[h + k] & zero;
        }
        SignVector {
            len: self.len,
            words,
        }
    }

    /// The entries, in order.
    pub fn iter(&self) -> impl Iterator<Item = Sign> + '_ {
        (0..self.len).map(|i| self.get(i))
    }

    /// The indices of the zero entries (the hyperplanes containing the face).
    pub fn zero_set(&self) -> BitSet {
        let h = self.half();
        let mut z = BitSet::new(self.len);
        for k in 0..h {
            let mut w = !(self.words[k] | self.words[h + k]);
            if k == h - 1 && !self.len.is_multiple_of(64) {
                w &= (1u64 << (self.len % 64)) - 1;
            }
            z.words[k] = w;
        }
        z
    }

    /// Number of zero entries.
    pub fn zeros(&self) -> usize {
        self.len - self.support()
    }

    /// Number of nonzero entries.
    pub fn support(&self) -> usize {
        self.words.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// Whether the face of `self` lies in the closure of the face of `other`:
    /// `self ≤ other`, i.e. `self_i ∈ {0, other_i}` for every `i`.
    pub fn is_face_of(&self, other: &SignVector) -> bool {
        let h = self.half();
        (0..h).all(|k| {
            let (sp, sn) = (self.words[k], self.words[h + k]);
            let (op, on) = (other.words[k], other.words[h + k]);
            sp & !op == 0 && sn & !on == 0
        })
    }
}

/// Turns sign vectors over hyperplanes into sign vectors over rows: row `i` of hyperplane
/// `h` with orientation `o` gets `o · σ_h`, a zero row gets 0. With many rows per hyperplane
/// (contact rows) it ORs one precomputed row mask per nonzero hyperplane.
pub(crate) struct RowExpansion {
    rows: usize,
    map: Vec<Option<(usize, Sign)>>,
    identity: bool,
    /// per hyperplane: rows of orientation +, then rows of orientation − (row bit sets)
    masks: Option<Vec<RowMasks>>,
}

/// The rows of one hyperplane with orientation + and with orientation −, as bit sets.
type RowMasks = (Box<[u64]>, Box<[u64]>);

impl RowExpansion {
    pub(crate) fn new(map: &[Option<(usize, Sign)>], hyperplanes: usize) -> RowExpansion {
        let rows = map.len();
        let identity = rows == hyperplanes
            && map
                .iter()
                .enumerate()
                .all(|(i, e)| *e == Some((i, Sign::Positive)));
        let w = rows.div_ceil(64);
        // masks cost about `hyperplanes · w` word operations, the loop about `4 · rows`
        let masks = (!identity && hyperplanes * w < 4 * rows).then(|| {
            let mut m = vec![
                (
                    vec![0u64; w].into_boxed_slice(),
                    vec![0u64; w].into_boxed_slice()
                );
                hyperplanes
            ];
            for (i, e) in map.iter().enumerate() {
                if let Some((h, o)) = e {
                    let target = if o.is_negative() {
                        &mut m[*h].1
                    } else {
                        &mut m[*h].0
                    };
                    target[i / 64] |= 1 << (i % 64);
                }
            }
            m
        });
        RowExpansion {
            rows,
            map: map.to_vec(),
            identity,
            masks,
        }
    }

    pub(crate) fn expand(&self, s: &SignVector) -> SignVector {
        if self.identity {
            return s.clone();
        }
        let mut out = SignVector::zero(self.rows);
        let (h, oh) = (s.half(), out.half());
        if let Some(masks) = &self.masks {
            for k in 0..h {
                for (word, flip) in [(s.words[k], false), (s.words[h + k], true)] {
                    let mut w = word;
                    while w != 0 {
                        let j = k * 64 + w.trailing_zeros() as usize;
                        w &= w - 1;
                        let (p, n) = &masks[j];
                        let (p, n) = if flip { (n, p) } else { (p, n) };
                        for (t, x) in out.words[..oh].iter_mut().zip(p.iter()) {
                            *t |= x;
                        }
                        for (t, x) in out.words[oh..].iter_mut().zip(n.iter()) {
                            *t |= x;
                        }
                    }
                }
            }
            return out;
        }
        for (i, e) in self.map.iter().enumerate() {
            if let Some((j, o)) = e {
                let (k, b) = (j / 64, j % 64);
                let p = s.words[k] >> b & 1;
                let n = s.words[h + k] >> b & 1;
                let (p, n) = if o.is_negative() { (n, p) } else { (p, n) };
                out.words[i / 64] |= p << (i % 64);
                out.words[oh + i / 64] |= n << (i % 64);
            }
        }
        out
    }
}

impl std::ops::Neg for &SignVector {
    type Output = SignVector;
    fn neg(self) -> SignVector {
        let h = self.half();
        let mut words = self.words.clone();
        let (p, n) = words.split_at_mut(h);
        p.swap_with_slice(n);
        SignVector {
            len: self.len,
            words,
        }
    }
}

impl fmt::Display for SignVector {
    /// `+`, `0`, `-` per entry.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for s in self.iter() {
            f.write_str(match s {
                Sign::Positive => "+",
                Sign::Zero => "0",
                Sign::Negative => "-",
            })?;
        }
        Ok(())
    }
}

impl fmt::Debug for SignVector {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{self}]")
    }
}

/// A character of a sign vector's text that is not `+`, `0` or `-`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SignParseError {
    /// Its position (in characters).
    pub position: usize,
    /// The character.
    pub found: char,
}

impl fmt::Display for SignParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "'{}' is not a sign (+, 0 or -)", self.found)
    }
}

impl std::error::Error for SignParseError {}

impl std::str::FromStr for SignVector {
    type Err = SignParseError;
    /// Reads `+`, `0`, `-` per entry.
    fn from_str(s: &str) -> Result<SignVector, SignParseError> {
        let signs: Result<Vec<Sign>, SignParseError> = s
            .chars()
            .enumerate()
            .map(|(position, c)| match c {
                '+' => Ok(Sign::Positive),
                '0' => Ok(Sign::Zero),
                '-' => Ok(Sign::Negative),
                found => Err(SignParseError { position, found }),
            })
            .collect();
        Ok(SignVector::from_signs(&signs?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_vectors() {
        let mut v = SignVector::zero(130);
        v.set(0, Sign::Positive);
        v.set(64, Sign::Negative);
        v.set(129, Sign::Positive);
        assert_eq!(v.get(64), Sign::Negative);
        assert_eq!(v.support(), 3);
        let z = v.zero_set();
        assert_eq!(z.count(), 127);
        assert!(!z.contains(129) && z.contains(128));
        let mut w = SignVector::zero(130);
        w.set(64, Sign::Positive);
        w.set(1, Sign::Negative);
        let c = v.compose(&w);
        assert_eq!(c.get(64), Sign::Negative);
        assert_eq!(c.get(1), Sign::Negative);
        assert!(v.is_face_of(&c));
        assert!(!w.is_face_of(&c));
        let mut b = BitSet::new(70);
        b.insert(3);
        b.insert(69);
        assert_eq!(b.iter().collect::<Vec<_>>(), vec![3, 69]);
        assert_eq!(
            "+x".parse::<SignVector>(),
            Err(SignParseError {
                position: 1,
                found: 'x'
            })
        );
        // expansion to rows, by masks (many rows per hyperplane) and by the loop
        let map: Vec<Option<(usize, Sign)>> = (0..200)
            .map(|i| match i % 5 {
                0 => None,
                1 => Some((i % 3, Sign::Negative)),
                _ => Some((i % 3, Sign::Positive)),
            })
            .collect();
        let hyper: SignVector = "+-0".parse().unwrap();
        let want: Vec<Sign> = map
            .iter()
            .map(|e| e.map_or(Sign::Zero, |(h, o)| o * hyper.get(h)))
            .collect();
        let by_masks = RowExpansion::new(&map, 3);
        assert!(by_masks.masks.is_some());
        assert_eq!(by_masks.expand(&hyper), SignVector::from_signs(&want));
        let mut by_loop = RowExpansion::new(&map, 3);
        by_loop.masks = None;
        assert_eq!(by_loop.expand(&hyper), SignVector::from_signs(&want));
    }
}
