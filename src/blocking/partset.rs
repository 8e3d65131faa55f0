//! Sets of parts (subassemblies) as bitsets over the assembly's part indices.

use fixedbitset::FixedBitSet;
use std::fmt;

/// A set of part indices `0..universe`, hashable and ordered: the key of
/// subassemblies in AND/OR graphs and split tables.
///
/// Two sets are equal only if they have the same universe size; every set of
/// one assembly is created with that assembly's part count.
#[derive(Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct PartSet(FixedBitSet);

impl PartSet {
    /// The empty set over `universe` parts.
    pub fn empty(universe: usize) -> PartSet {
        PartSet(FixedBitSet::with_capacity(universe))
    }

    /// All `universe` parts.
    pub fn full(universe: usize) -> PartSet {
        let mut s = FixedBitSet::with_capacity(universe);
        s.insert_range(..);
        PartSet(s)
    }

    /// The set of the given indices.
    pub fn from_indices(universe: usize, indices: impl IntoIterator<Item = usize>) -> PartSet {
        let mut s = PartSet::empty(universe);
        for i in indices {
            s.insert(i);
        }
        s
    }

    /// The universe size.
    pub fn universe(&self) -> usize {
        self.0.len()
    }

    /// Adds part `i`.
    pub fn insert(&mut self, i: usize) {
        self.0.insert(i);
    }

    /// Removes part `i`.
    pub fn remove(&mut self, i: usize) {
        self.0.set(i, false);
    }

    /// Whether part `i` is in the set.
    pub fn contains(&self, i: usize) -> bool {
        self.0.contains(i)
    }

    /// Number of parts in the set.
    pub fn len(&self) -> usize {
        self.0.count_ones(..)
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.0.is_clear()
    }

    /// The smallest index in the set.
    pub fn first(&self) -> Option<usize> {
        self.0.ones().next()
    }

    /// The indices in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.0.ones()
    }

    /// The indices as a vector.
    pub fn to_vec(&self) -> Vec<usize> {
        self.0.ones().collect()
    }

    /// `self ∖ other`.
    pub fn difference(&self, other: &PartSet) -> PartSet {
        let mut s = self.0.clone();
        s.difference_with(&other.0);
        PartSet(s)
    }

    /// The number of parts in exactly one of `self` and `other`.
    pub fn symmetric_difference_count(&self, other: &PartSet) -> usize {
        let (a, b) = (self.0.as_slice(), other.0.as_slice());
        let common = a.len().min(b.len());
        let both: u32 = a.iter().zip(b).map(|(x, y)| (x ^ y).count_ones()).sum();
        let tail: u32 = (a[common..].iter().chain(&b[common..]))
            .map(|x| x.count_ones())
            .sum();
        (both + tail) as usize
    }

    /// `self ∪ other`.
    pub fn union(&self, other: &PartSet) -> PartSet {
        let mut s = self.0.clone();
        s.union_with(&other.0);
        PartSet(s)
    }

    /// `self ∩ other`.
    pub fn intersection(&self, other: &PartSet) -> PartSet {
        let mut s = self.0.clone();
        s.intersect_with(&other.0);
        PartSet(s)
    }

    /// Whether `self ⊆ other`.
    pub fn is_subset(&self, other: &PartSet) -> bool {
        self.0.is_subset(&other.0)
    }

    /// Whether the two sets share no part.
    pub fn is_disjoint(&self, other: &PartSet) -> bool {
        self.0.is_disjoint(&other.0)
    }
}

impl fmt::Debug for PartSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_set().entries(self.iter()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_operations() {
        let a = PartSet::from_indices(5, [0, 2, 4]);
        let b = PartSet::from_indices(5, [2, 3]);
        assert_eq!(a.len(), 3);
        assert_eq!(a.union(&b).to_vec(), vec![0, 2, 3, 4]);
        assert_eq!(a.difference(&b).to_vec(), vec![0, 4]);
        assert_eq!(a.intersection(&b).to_vec(), vec![2]);
        assert_eq!(PartSet::full(5).difference(&a).to_vec(), vec![1, 3]);
        assert!(PartSet::from_indices(5, [2]).is_subset(&b));
        assert_eq!(b.first(), Some(2));
        assert!(PartSet::empty(5).is_empty());
        assert_ne!(PartSet::empty(5), PartSet::empty(6));
        assert_eq!(a.symmetric_difference_count(&b), 3);
        let wide = PartSet::from_indices(200, [3, 70, 199]);
        let other = PartSet::from_indices(200, [3, 71]);
        assert_eq!(wide.symmetric_difference_count(&other), 3);
        assert_eq!(wide.symmetric_difference_count(&wide), 0);
    }
}
