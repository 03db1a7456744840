//! Row incidence sets as bit words (paper section 4.1): bit `i` is set when the object lies in
//! the hyperplane of row `i`.

/// A set of row indices, one bit per row.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Bits(Vec<u64>);

impl Bits {
    /// The empty set over `n` rows.
    pub fn empty(n: usize) -> Bits {
        Bits(vec![0; n.div_ceil(64)])
    }

    /// The set of the given rows, over `n` rows.
    pub fn from_indices(n: usize, rows: &[usize]) -> Bits {
        let mut bits = Bits::empty(n);
        for &row in rows {
            bits.insert(row);
        }
        bits
    }

    pub fn insert(&mut self, row: usize) {
        self.0[row / 64] |= 1u64 << (row % 64);
    }

    pub fn contains(&self, row: usize) -> bool {
        (self.0[row / 64] >> (row % 64)) & 1 == 1
    }

    /// `self` is a subset of `other`.
    pub fn is_subset(&self, other: &Bits) -> bool {
        self.0.iter().zip(&other.0).all(|(a, b)| a & !b == 0)
    }

    /// The intersection.
    pub fn and(&self, other: &Bits) -> Bits {
        Bits(self.0.iter().zip(&other.0).map(|(a, b)| a & b).collect())
    }

    /// The number of rows in the set.
    pub fn len(&self) -> usize {
        self.0.iter().map(|w| w.count_ones() as usize).sum()
    }

    /// The rows in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.0.iter().enumerate().flat_map(|(word_index, &word)| {
            let mut rest = word;
            std::iter::from_fn(move || {
                if rest == 0 {
                    None
                } else {
                    let bit = rest.trailing_zeros() as usize;
                    rest &= rest - 1;
                    Some(word_index * 64 + bit)
                }
            })
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn set_operations() {
        let a = Bits::from_indices(130, &[1, 64, 129]);
        let b = Bits::from_indices(130, &[1, 5, 64, 100, 129]);
        assert!(a.is_subset(&b));
        assert!(!b.is_subset(&a));
        assert_eq!(a.and(&b), a);
        assert_eq!(b.len(), 5);
        assert_eq!(b.iter().collect::<Vec<_>>(), vec![1, 5, 64, 100, 129]);
        assert!(b.contains(100) && !b.contains(99));
        assert_eq!(Bits::empty(130).len(), 0);
    }
}
