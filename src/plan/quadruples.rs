//! The face quadruples (unordered 4-subsets of faces) in lexicographic order, and the
//! split of that list into shards for a batch scheduler.

use std::fmt;

/// All 4-subsets of `0..faces`, increasing inside, in lexicographic order, streamed: the
/// position in this sequence is the quadruple's index, and the iterator holds one
/// quadruple, whatever their number.
pub fn quadruples(faces: usize) -> Quadruples {
    Quadruples {
        faces,
        next: (faces >= 4).then_some([0, 1, 2, 3]),
    }
}

/// The iterator of [`quadruples`].
#[derive(Clone, Debug)]
pub struct Quadruples {
    faces: usize,
    next: Option<[usize; 4]>,
}

impl Iterator for Quadruples {
    type Item = [usize; 4];

    fn next(&mut self) -> Option<[usize; 4]> {
        let current = self.next?;
        // The successor in lexicographic order: raise the last position that can still
        // grow (position i can reach faces - 4 + i), reset the ones after it.
        let n = self.faces;
        self.next = (0..4).rev().find(|&i| current[i] < n - 4 + i).map(|i| {
            let mut q = current;
            q[i] += 1;
            for j in i + 1..4 {
                q[j] = q[j - 1] + 1;
            }
            q
        });
        Some(current)
    }
}

/// The number of 4-subsets of `faces` faces, C(faces, 4), if it fits in a `u128` (it does
/// for fewer than 2^32 faces).
pub fn quadruple_count(faces: usize) -> Option<u128> {
    choose(faces as u128, 4)
}

/// C(n, k) for k <= 4 (0 when n < k), if it fits.
fn choose(n: u128, k: u32) -> Option<u128> {
    if n < u128::from(k) {
        return Some(0);
    }
    // n (n-1) .. (n-k+1) / k!, dividing as soon as it is exact.
    let mut c: u128 = 1;
    for i in 0..u128::from(k) {
        c = c.checked_mul(n - i)? / (i + 1);
    }
    Some(c)
}

/// The position of `faces` (strictly increasing, all below `count`) in [`quadruples`]
/// order, or `None` when `faces` is not such a quadruple.
pub fn quadruple_index(faces: &[usize; 4], count: usize) -> Option<u128> {
    let [a, b, c, d] = faces.map(|f| f as u128);
    let n = count as u128;
    if !(a < b && b < c && c < d && d < n) {
        return None;
    }
    // The quadruples before {a, b, c, d}: those with a smaller first element, then those
    // with first a and a smaller second, and so on (each a difference of binomials).
    let before_a = choose(n, 4)? - choose(n - a, 4)?;
    let before_b = choose(n - a - 1, 3)? - choose(n - b, 3)?;
    let before_c = choose(n - b - 1, 2)? - choose(n - c, 2)?;
    Some(before_a + before_b + before_c + (d - c - 1))
}

/// Shard `index` of `count`: the quadruples whose index is `index` modulo `count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    /// The whole run as one shard.
    pub fn all() -> Shard {
        Shard { index: 0, count: 1 }
    }

    /// Whether quadruple `quadruple` belongs to this shard.
    pub fn contains(&self, quadruple: u64) -> bool {
        quadruple % self.count == self.index
    }

    /// Parses `i/n` with `0 <= i < n`.
    pub fn parse(text: &str) -> Result<Shard, ShardError> {
        let bad = || ShardError {
            text: text.to_string(),
        };
        let (i, n) = text.split_once('/').ok_or_else(bad)?;
        let index: u64 = i.trim().parse().map_err(|_| bad())?;
        let count: u64 = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

/// A `--shard` argument that is not `i/n` with `0 <= i < n`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ShardError {
    pub text: String,
}

impl fmt::Display for ShardError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "shard '{}' is not i/n with 0 <= i < n (e.g. 0/4)",
            self.text
        )
    }
}

impl std::error::Error for ShardError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_are_binomial_and_order_is_lexicographic() {
        assert_eq!(quadruples(4).collect::<Vec<_>>(), vec![[0, 1, 2, 3]]);
        assert_eq!(quadruples(3).count(), 0);
        assert_eq!(quadruples(0).count(), 0);
        assert_eq!(quadruples(6).count(), 15);
        assert_eq!(quadruples(20).count(), 4845);
        // The nested loops the list was built with before it was streamed.
        let mut nested = Vec::new();
        for a in 0..9 {
            for b in a + 1..9 {
                for c in b + 1..9 {
                    for d in c + 1..9 {
                        nested.push([a, b, c, d]);
                    }
                }
            }
        }
        assert_eq!(quadruples(9).collect::<Vec<_>>(), nested);
        let list: Vec<[usize; 4]> = quadruples(7).collect();
        assert!(list.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(list[1], [0, 1, 2, 4]);
    }

    #[test]
    fn index_is_the_position_in_the_list() {
        for n in [4, 5, 7, 9] {
            let list: Vec<[usize; 4]> = quadruples(n).collect();
            assert_eq!(quadruple_count(n), Some(list.len() as u128));
            for (position, q) in list.iter().enumerate() {
                assert_eq!(
                    quadruple_index(q, n),
                    Some(position as u128),
                    "{q:?} of {n}"
                );
            }
        }
        assert_eq!(quadruple_index(&[0, 1, 2, 9], 9), None);
        assert_eq!(quadruple_index(&[0, 1, 1, 3], 9), None);
        assert_eq!(quadruple_index(&[1, 0, 2, 3], 9), None);
        // C(10^6, 4) by Python's math.comb.
        let million = 41_666_416_667_124_999_750_000;
        assert_eq!(quadruple_count(1_000_000), Some(million));
        let last = [999_996, 999_997, 999_998, 999_999];
        assert_eq!(quadruple_index(&last, 1_000_000), Some(million - 1));
        assert_eq!(quadruple_count(usize::MAX), None);
        assert_eq!(quadruple_index(&[0, 1, 2, 3], usize::MAX), None);
    }

    #[test]
    fn shards_partition_the_indices() {
        let shards: Vec<Shard> = (0..3).map(|i| Shard { index: i, count: 3 }).collect();
        for q in 0..100u64 {
            assert_eq!(shards.iter().filter(|s| s.contains(q)).count(), 1);
        }
        assert!(Shard::all().contains(17));
    }

    #[test]
    fn shard_parsing() {
        assert_eq!(Shard::parse("1/4"), Ok(Shard { index: 1, count: 4 }));
        assert!(Shard::parse("4/4").is_err());
        assert!(Shard::parse("0/0").is_err());
        assert!(Shard::parse("x").is_err());
        assert!(Shard::parse("-1/2").is_err());
    }
}
