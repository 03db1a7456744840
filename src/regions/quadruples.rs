//! The face quadruples (unordered 4-subsets of faces) in lexicographic order, and the
//! split of that list into shards for a batch scheduler.

use std::fmt;

/// All 4-subsets of `0..faces`, increasing inside, in lexicographic order. The position
/// in this list is the quadruple's index.
pub fn quadruples(faces: usize) -> Vec<[usize; 4]> {
    let mut list = Vec::new();
    for a in 0..faces {
        for b in a + 1..faces {
            for c in b + 1..faces {
                for d in c + 1..faces {
                    list.push([a, b, c, d]);
                }
            }
        }
    }
    list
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
        assert_eq!(quadruples(4), vec![[0, 1, 2, 3]]);
        assert_eq!(quadruples(3).len(), 0);
        assert_eq!(quadruples(6).len(), 15);
        assert_eq!(quadruples(20).len(), 4845);
        let list = quadruples(7);
        assert!(list.windows(2).all(|w| w[0] < w[1]));
        assert_eq!(list[1], [0, 1, 2, 4]);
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
