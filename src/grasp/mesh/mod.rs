//! Mesh input: OFF, OBJ, PLY (ASCII and binary) and STL (ASCII and binary) read exactly into
//! a [`RawMesh`], and the typed [`MeshError`] that names the file, line (or triangle, or
//! byte) and face of every problem.
//!
//! Readers only parse, strictly: content they do not know, or after the data a file
//! declares, is an error, so that one file cannot mean two solids. The topological and
//! geometric checks (welding, closedness, winding, connectedness, planarity, degeneracy,
//! embeddedness) live in [`topology`] and [`embedded`] and run on every mesh, whatever its
//! format.

pub mod embedded;
pub mod hull;
pub mod obj;
pub mod off;
pub mod planar;
pub mod ply;
pub mod repair;
pub mod stl;
pub mod topology;

use crate::linalg::Vec3;
use std::fmt;
use std::path::{Path, PathBuf};

/// The most vertices a mesh file may hold (each costs a few hundred bytes as exact numbers;
/// counted after welding for STL).
pub const MAX_VERTICES: u64 = 1_000_000;
/// The most polygons (faces, triangles) a mesh file may hold.
pub const MAX_POLYGONS: u64 = 1_000_000;

/// The message for `count` items (`what`: "vertices", "polygons") over `limit`, if it is.
fn too_many(count: u64, limit: u64, what: &str) -> Option<String> {
    (count > limit).then(|| format!("{count} {what}, more than the limit of {limit}"))
}

/// Where in its file a polygon (or a vertex) was defined.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Origin {
    /// A line of a text file (1-based).
    Line(usize),
    /// A triangle of a binary STL file (0-based).
    Triangle(usize),
    /// The byte offset of a record in a binary PLY file.
    Byte(u64),
    /// Given in memory, not read from a file.
    Memory,
}

impl fmt::Display for Origin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Origin::Line(line) => write!(f, "line {line}"),
            Origin::Triangle(t) => write!(f, "triangle {t}"),
            Origin::Byte(offset) => write!(f, "byte {offset}"),
            Origin::Memory => write!(f, "input"),
        }
    }
}

/// An input polygon: its index in file order and where it was defined.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct PolygonRef {
    pub index: usize,
    pub origin: Origin,
}

impl fmt::Display for PolygonRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.origin {
            Origin::Memory => write!(f, "face {}", self.index),
            origin => write!(f, "face {} ({origin})", self.index),
        }
    }
}

/// A mesh as read: vertices and polygons (vertex index cycles), nothing checked yet.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct RawMesh {
    pub vertices: Vec<Vec3>,
    pub polygons: Vec<Vec<usize>>,
    /// Where each polygon was defined (same length as `polygons`).
    pub origins: Vec<Origin>,
}

/// What is wrong with a mesh.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MeshErrorKind {
    /// The file could not be read (the message says why: missing, not a regular file,
    /// larger than the cap).
    Io(String),
    UnknownFormat(String),
    /// The file has no bytes at all.
    EmptyFile,
    /// A line that does not parse.
    Malformed {
        line: usize,
        message: String,
    },
    /// Bytes of a binary file that do not parse.
    MalformedBinary {
        offset: u64,
        message: String,
    },
    /// A face refers to a vertex that does not exist.
    IndexOutOfRange {
        face: PolygonRef,
        index: i64,
        vertex_count: usize,
    },
    /// A binary STL whose size does not hold the triangles its header announces.
    TruncatedStl {
        triangle: usize,
        triangles: u64,
        bytes: u64,
    },
    /// A binary STL longer than the triangles its header announces.
    ExtraBytesStl {
        triangles: u64,
        bytes: u64,
    },
    /// A binary STL coordinate that is NaN or infinite.
    NonFiniteCoordinate {
        triangle: usize,
    },
    NoFaces,
    TooFewVertices {
        face: PolygonRef,
        count: usize,
    },
    /// The same vertex (after welding equal coordinates) twice in one polygon.
    RepeatedVertex {
        face: PolygonRef,
        vertex: Vec3,
    },
    /// Zero area, or all corners collinear.
    Degenerate {
        face: PolygonRef,
    },
    /// A polygon whose corners do not lie in one plane.
    NonPlanar {
        face: PolygonRef,
        vertex: Vec3,
    },
    /// A planar polygon whose boundary crosses itself.
    NonSimple {
        face: PolygonRef,
    },
    /// An edge used by only one polygon.
    OpenMesh {
        face: PolygonRef,
        edge: (Vec3, Vec3),
    },
    /// An edge used by more than two polygons.
    NonManifoldEdge {
        faces: Vec<PolygonRef>,
        edge: (Vec3, Vec3),
    },
    /// An edge traversed twice in the same direction.
    InconsistentWinding {
        faces: (PolygonRef, PolygonRef),
        edge: (Vec3, Vec3),
    },
    /// The signed volume is zero: no solid.
    ZeroVolume,
    /// The polygons form several edge-connected surfaces; an object is one.
    Components {
        count: usize,
    },
    /// Two polygons meet elsewhere than at the vertices and along the edges they share.
    SelfIntersecting {
        faces: (PolygonRef, PolygonRef),
        contact: embedded::Contact,
    },
    /// More convex faces than an object may have.
    TooManyFaces {
        limit: usize,
    },
    /// A vertex coordinate written in more than [`COORDINATE_DIGITS`] digits above or below
    /// its fraction bar.
    TooManyDigits {
        vertex: usize,
        digits: usize,
    },
}

/// The most digits a vertex coordinate's numerator or denominator may have. Real meshes
/// need far fewer (float32 coordinates have denominators below 2^150, and text files 6 to
/// 17 significant digits); the exact pipeline's cost grows with them (the tetrahedron
/// scaled by 10^300 plans in 19 s against 1.6 s, and by 10^10000 never ended).
pub const COORDINATE_DIGITS: usize = 100;

/// Refuses a mesh with a coordinate beyond [`COORDINATE_DIGITS`] (the first, by vertex).
pub fn check_coordinate_digits(vertices: &[Vec3]) -> Result<(), MeshError> {
    for (vertex, v) in vertices.iter().enumerate() {
        let most = v.0.iter().map(crate::num::Q::digits).max().unwrap_or(0);
        if most > COORDINATE_DIGITS {
            return Err(MeshError::new(MeshErrorKind::TooManyDigits {
                vertex,
                digits: most,
            }));
        }
    }
    Ok(())
}

/// A mesh error, with the file it came from (if any).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MeshError {
    pub file: Option<PathBuf>,
    pub kind: Box<MeshErrorKind>,
}

impl MeshError {
    /// An error not (yet) attached to a file.
    pub fn new(kind: MeshErrorKind) -> MeshError {
        MeshError {
            file: None,
            kind: Box::new(kind),
        }
    }

    /// The same error, attached to `file`.
    pub fn in_file(mut self, file: &Path) -> MeshError {
        self.file = Some(file.to_path_buf());
        self
    }
}

impl fmt::Display for MeshErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use MeshErrorKind::*;
        match self {
            Io(message) => write!(f, "{message}"),
            UnknownFormat(ext) => write!(
                f,
                "unknown mesh format '{ext}' (expected .off, .obj, .ply or .stl)"
            ),
            EmptyFile => write!(f, "the file is empty"),
            Malformed { line, message } => write!(f, "line {line}: malformed: {message}"),
            MalformedBinary { offset, message } => {
                write!(f, "byte {offset}: malformed: {message}")
            }
            IndexOutOfRange {
                face,
                index,
                vertex_count,
            } => write!(
                f,
                "{face}: vertex index {index} out of range ({vertex_count} vertices)"
            ),
            TruncatedStl {
                triangle,
                triangles,
                bytes,
            } => write!(
                f,
                "truncated binary STL: header announces {triangles} triangles \
                 ({} bytes), file has {bytes} bytes; triangle {triangle} is incomplete",
                84 + 50 * u128::from(*triangles)
            ),
            ExtraBytesStl { triangles, bytes } => {
                let expected = 84 + 50 * u128::from(*triangles);
                write!(
                    f,
                    "binary STL with {} bytes after its last triangle: the header announces \
                     {triangles} triangles ({expected} bytes), the file has {bytes} bytes",
                    u128::from(*bytes) - expected
                )
            }
            NonFiniteCoordinate { triangle } => {
                write!(f, "triangle {triangle}: coordinate is NaN or infinite")
            }
            NoFaces => write!(f, "the mesh has no faces"),
            TooFewVertices { face, count } => {
                write!(f, "{face}: degenerate face: only {count} vertices")
            }
            RepeatedVertex { face, vertex } => {
                write!(f, "{face}: degenerate face: vertex {vertex} appears twice")
            }
            Degenerate { face } => write!(f, "{face}: degenerate face (zero area or collinear)"),
            NonPlanar { face, vertex } => {
                write!(
                    f,
                    "{face}: non-planar face: vertex {vertex} is off the plane of its first corners"
                )
            }
            NonSimple { face } => write!(f, "{face}: the polygon's boundary crosses itself"),
            OpenMesh { face, edge } => write!(
                f,
                "open mesh: edge {}-{} of {face} belongs to no other face",
                edge.0, edge.1
            ),
            NonManifoldEdge { faces, edge } => {
                let names: Vec<String> = faces.iter().map(ToString::to_string).collect();
                write!(
                    f,
                    "non-manifold edge {}-{}: used by {} faces: {}",
                    edge.0,
                    edge.1,
                    faces.len(),
                    names.join(", ")
                )
            }
            InconsistentWinding { faces, edge } => write!(
                f,
                "inconsistent winding: {} and {} both traverse edge {}-{} in the same direction",
                faces.0, faces.1, edge.0, edge.1
            ),
            ZeroVolume => write!(f, "the mesh encloses zero volume"),
            TooManyDigits { vertex, digits } => write!(
                f,
                "vertex {vertex}: a coordinate has {digits} digits above or below its fraction \
                 bar; at most {COORDINATE_DIGITS} are accepted (exact planning slows with \
                 digits: scale or round the mesh)"
            ),
            TooManyFaces { limit } => write!(
                f,
                "the object has more than {limit} faces (the limit: each face takes a few \
                 kilobytes as exact numbers, and planning is quartic in the faces)"
            ),
            Components { count } => write!(
                f,
                "the mesh has {count} connected components (surfaces not joined by any edge); \
                 an object must be one connected closed surface"
            ),
            SelfIntersecting { faces, contact } => write!(
                f,
                "{} and {} {contact}: the mesh is self-intersecting, so its inside is not defined",
                faces.0, faces.1
            ),
        }
    }
}

impl fmt::Display for MeshError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(file) => write!(f, "{}: {}", crate::io::shown(file), self.kind),
            None => write!(f, "{}", self.kind),
        }
    }
}

impl std::error::Error for MeshError {}

/// The mesh formats read, chosen by file extension (case-insensitive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Off,
    Obj,
    Ply,
    Stl,
}

impl Format {
    /// The format a path's extension names.
    pub fn of_path(path: &Path) -> Result<Format, MeshError> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        match ext.as_str() {
            "off" => Ok(Format::Off),
            "obj" => Ok(Format::Obj),
            "ply" => Ok(Format::Ply),
            "stl" => Ok(Format::Stl),
            _ => Err(MeshError::new(MeshErrorKind::UnknownFormat(ext)).in_file(path)),
        }
    }
}

/// The bytes of a mesh file: a regular file of at most [`crate::io::MESH_CAP`] bytes.
pub fn read_mesh_bytes(path: &Path) -> Result<Vec<u8>, MeshError> {
    crate::io::read_bytes(path, crate::io::MESH_CAP)
        .map_err(|e| MeshError::new(MeshErrorKind::Io(e.kind.to_string())).in_file(path))
}

/// Reads a mesh file (format by extension) without checking it.
pub fn read_mesh(path: &Path) -> Result<RawMesh, MeshError> {
    let format = Format::of_path(path)?;
    let bytes = read_mesh_bytes(path)?;
    parse_mesh(format, &bytes).map_err(|e| e.in_file(path))
}

/// Parses mesh bytes of a known format without checking the mesh.
pub fn parse_mesh(format: Format, bytes: &[u8]) -> Result<RawMesh, MeshError> {
    if bytes.is_empty() {
        return Err(MeshError::new(MeshErrorKind::EmptyFile));
    }
    match format {
        Format::Off => off::parse(&text_of(bytes)?),
        Format::Obj => obj::parse(&text_of(bytes)?),
        Format::Ply => ply::parse(bytes),
        Format::Stl => stl::parse(bytes),
    }
}

/// The bytes as UTF-8 text, or an error naming the first bad line.
fn text_of(bytes: &[u8]) -> Result<String, MeshError> {
    String::from_utf8(bytes.to_vec()).map_err(|e| {
        let line = 1 + bytes[..e.utf8_error().valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        MeshError::new(MeshErrorKind::Malformed {
            line,
            message: "not UTF-8 text".to_string(),
        })
    })
}

/// Parses one exact coordinate token, or a malformed-line error.
fn coordinate(token: &str, line: usize) -> Result<crate::num::Q, MeshError> {
    crate::num::Q::parse(token).map_err(|e| {
        MeshError::new(MeshErrorKind::Malformed {
            line,
            message: e.to_string(),
        })
    })
}

/// A malformed-line error.
fn malformed(line: usize, message: impl Into<String>) -> MeshError {
    MeshError::new(MeshErrorKind::Malformed {
        line,
        message: message.into(),
    })
}
