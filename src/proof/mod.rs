//! Proof files: the data types and their reader (trusted), and the writer.

pub mod layout;
pub mod reader;
pub mod types;
pub mod writer;

pub use reader::{read_proof, ReadError};
pub use types::{
    FaceRecord, GraspVerdictProof, ObjectRef, Proof, Rat, Rect, RegionRecord, RegionsProof,
    VertexCertificate,
};
