//! What the checker says when a proof is wrong: the proof item and what failed there.

use std::fmt;

/// The item of a proof a failure is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Item {
    /// The proof as a whole (mu, m, the list of regions).
    Proof,
    /// The object file: its hash, the mesh, convexity, centre of mass.
    Object,
    /// A face record (by its position in the proof's face list and its face index).
    Face { index: usize },
    /// A face's friction pyramid.
    Pyramid { face: usize },
    /// A region as a whole, by its number (from 1, as in `region-0001.json`).
    Region { region: usize },
    /// One vertex of a region's box (region by number, vertex k from 0 as in the format).
    Vertex { region: usize, vertex: usize },
    /// A single-grasp verdict.
    Verdict,
}

impl fmt::Display for Item {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Item::Proof => write!(f, "proof"),
            Item::Object => write!(f, "object"),
            Item::Face { index } => write!(f, "face {index}"),
            Item::Pyramid { face } => write!(f, "face {face}, pyramid"),
            Item::Region { region } => write!(f, "region {region}"),
            Item::Vertex { region, vertex } => write!(f, "region {region}, vertex {vertex}"),
            Item::Verdict => write!(f, "verdict"),
        }
    }
}

/// A rejected proof: the failing item and the reason.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Failure {
    pub item: Item,
    pub detail: String,
}

impl Failure {
    /// A failure at `item`.
    pub fn at(item: Item, detail: impl Into<String>) -> Failure {
        Failure {
            item,
            detail: detail.into(),
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.item, self.detail)
    }
}

impl std::error::Error for Failure {}

/// `Err(Failure)` at `item` unless `ok`.
pub fn ensure(ok: bool, item: &Item, detail: impl FnOnce() -> String) -> Result<(), Failure> {
    if ok {
        Ok(())
    } else {
        Err(Failure::at(item.clone(), detail()))
    }
}
