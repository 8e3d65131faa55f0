//! Sets of parts for the generator: `u64` bitmasks (assemblies of at most 64
//! parts, the fast path) or [`PartSet`] (any size), behind one trait.

use crate::blocking::PartSet;
use std::fmt::Debug;
use std::hash::Hash;

/// A set of part indices `0..universe`.
pub trait Bits: Clone + Eq + Hash + Ord + Debug + Send + Sync + 'static {
    /// The largest universe this representation holds.
    const MAX_UNIVERSE: usize;
    /// The empty set.
    fn empty(universe: usize) -> Self;
    /// `{i}`.
    fn singleton(universe: usize, i: usize) -> Self {
        let mut s = Self::empty(universe);
        s.insert(i);
        s
    }
    /// Whether `i` is in the set.
    fn contains(&self, i: usize) -> bool;
    /// Adds `i`.
    fn insert(&mut self, i: usize);
    /// `self ∪ o`.
    fn union(&self, o: &Self) -> Self;
    /// `self ∩ o`.
    fn intersection(&self, o: &Self) -> Self;
    /// `self ∖ o`.
    fn difference(&self, o: &Self) -> Self;
    /// Whether empty.
    fn is_empty(&self) -> bool;
    /// The number of elements.
    fn len(&self) -> usize;
    /// The smallest element.
    fn first(&self) -> Option<usize>;
    /// The largest element.
    fn last(&self) -> Option<usize>;
    /// Whether `self ⊆ o`.
    fn is_subset(&self, o: &Self) -> bool;
    /// The elements in increasing order.
    fn to_vec(&self) -> Vec<usize>;
    /// As a [`PartSet`].
    fn to_part_set(&self, universe: usize) -> PartSet {
        PartSet::from_indices(universe, self.to_vec())
    }
}

impl Bits for u64 {
    const MAX_UNIVERSE: usize = 64;
    #[inline]
    fn empty(_: usize) -> Self {
        0
    }
    #[inline]
    fn contains(&self, i: usize) -> bool {
        self >> i & 1 == 1
    }
    #[inline]
    fn insert(&mut self, i: usize) {
        *self |= 1 << i;
    }
    #[inline]
    fn union(&self, o: &Self) -> Self {
        self | o
    }
    #[inline]
    fn intersection(&self, o: &Self) -> Self {
        self & o
    }
    #[inline]
    fn difference(&self, o: &Self) -> Self {
        self & !o
    }
    #[inline]
    fn is_empty(&self) -> bool {
        *self == 0
    }
    #[inline]
    fn len(&self) -> usize {
        self.count_ones() as usize
    }
    #[inline]
    fn first(&self) -> Option<usize> {
        (*self != 0).then(|| self.trailing_zeros() as usize)
    }
    #[inline]
    fn last(&self) -> Option<usize> {
        (*self != 0).then(|| 63 - self.leading_zeros() as usize)
    }
    #[inline]
    fn is_subset(&self, o: &Self) -> bool {
        self & !o == 0
    }
    fn to_vec(&self) -> Vec<usize> {
        let mut v = Vec::with_capacity(self.len());
        let mut x = *self;
        while x != 0 {
            v.push(x.trailing_zeros() as usize);
            x &= x - 1;
        }
        v
    }
}

impl Bits for PartSet {
    const MAX_UNIVERSE: usize = usize::MAX;
    fn empty(universe: usize) -> Self {
        PartSet::empty(universe)
    }
    fn contains(&self, i: usize) -> bool {
        PartSet::contains(self, i)
    }
    fn insert(&mut self, i: usize) {
        PartSet::insert(self, i)
    }
    fn union(&self, o: &Self) -> Self {
        PartSet::union(self, o)
    }
    fn intersection(&self, o: &Self) -> Self {
        PartSet::intersection(self, o)
    }
    fn difference(&self, o: &Self) -> Self {
        PartSet::difference(self, o)
    }
    fn is_empty(&self) -> bool {
        PartSet::is_empty(self)
    }
    fn len(&self) -> usize {
        PartSet::len(self)
    }
    fn first(&self) -> Option<usize> {
        PartSet::first(self)
    }
    fn last(&self) -> Option<usize> {
        self.iter().last()
    }
    fn is_subset(&self, o: &Self) -> bool {
        PartSet::is_subset(self, o)
    }
    fn to_vec(&self) -> Vec<usize> {
        PartSet::to_vec(self)
    }
    fn to_part_set(&self, _: usize) -> PartSet {
        self.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn exercise<B: Bits>(n: usize) {
        let mut a = B::empty(n);
        a.insert(1);
        a.insert(4);
        let b = B::singleton(n, 4);
        assert_eq!(a.len(), 2);
        assert!(b.is_subset(&a) && !a.is_subset(&b));
        assert_eq!(a.difference(&b).to_vec(), vec![1]);
        assert_eq!(a.union(&B::singleton(n, 2)).to_vec(), vec![1, 2, 4]);
        assert_eq!(a.intersection(&b).to_vec(), vec![4]);
        assert_eq!((a.first(), a.last()), (Some(1), Some(4)));
        assert!(B::empty(n).is_empty() && B::empty(n).first().is_none());
        assert_eq!(a.to_part_set(n).to_vec(), vec![1, 4]);
    }

    #[test]
    fn both_representations_agree() {
        exercise::<u64>(6);
        exercise::<PartSet>(6);
        assert_eq!(Bits::last(&(1u64 << 63)), Some(63));
    }
}
