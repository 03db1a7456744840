//! Checks every mesh goes through before it becomes an object: exact welding of equal
//! vertices, valid indices, non-degenerate simple planar polygons, a closed edge-manifold
//! surface with consistent winding, one connected surface, no two polygons meeting except
//! in shared vertices and edges ([`super::embedded`]), and outward orientation by the
//! signed volume.
//!
//! One surface, because the winding sign is taken from the total signed volume: with two
//! components, an inside-out one would have its outward normals taken as inward (a small
//! inverted solid beside a large one still gives a positive total). A mesh of several
//! components is rejected.

use super::embedded;
use super::planar::{is_simple, Projection};
use super::{MeshError, MeshErrorKind, Origin, PolygonRef, RawMesh};
use crate::linalg::Vec3;
use crate::num::Q;
use std::collections::BTreeMap;

/// A mesh that passed every check: welded, closed, consistently wound, outward (each
/// polygon counter-clockwise seen from outside), with each polygon's outward Newell normal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CheckedMesh {
    pub vertices: Vec<Vec3>,
    pub polygons: Vec<Vec<usize>>,
    pub origins: Vec<Origin>,
    /// Outward normal of each polygon (twice its area times the unit normal).
    pub normals: Vec<Vec3>,
    /// Six times the enclosed volume (positive).
    pub volume6: Q,
}

impl RawMesh {
    /// The reference to polygon `index` used in error messages.
    pub fn polygon_ref(&self, index: usize) -> PolygonRef {
        PolygonRef {
            index,
            origin: self.origins.get(index).copied().unwrap_or(Origin::Memory),
        }
    }
}

/// Runs every check, in order, and orients the mesh outward.
pub fn check(mesh: RawMesh) -> Result<CheckedMesh, MeshError> {
    let mut mesh = mesh;
    if mesh.origins.len() != mesh.polygons.len() {
        mesh.origins = vec![Origin::Memory; mesh.polygons.len()];
    }
    check_indices(&mesh)?;
    let mesh = weld(mesh);
    if mesh.polygons.is_empty() {
        return Err(MeshError::new(MeshErrorKind::NoFaces));
    }
    let mut normals = Vec::with_capacity(mesh.polygons.len());
    for k in 0..mesh.polygons.len() {
        normals.push(check_polygon(&mesh, k)?);
    }
    check_edges(&mesh)?;
    let count = components(&mesh.polygons);
    if count > 1 {
        return Err(MeshError::new(MeshErrorKind::Components { count }));
    }
    let volume6 = signed_volume6(&mesh.vertices, &mesh.polygons);
    if volume6.is_zero() {
        return Err(MeshError::new(MeshErrorKind::ZeroVolume));
    }
    embedded::check(&mesh.vertices, &mesh.polygons).map_err(|e| {
        MeshError::new(MeshErrorKind::SelfIntersecting {
            faces: (mesh.polygon_ref(e.first), mesh.polygon_ref(e.second)),
            contact: e.contact,
        })
    })?;
    let (polygons, normals, volume6) = if volume6.is_negative() {
        let flipped = mesh
            .polygons
            .iter()
            .map(|p| p.iter().rev().copied().collect())
            .collect();
        (flipped, normals.iter().map(Vec3::neg).collect(), -volume6)
    } else {
        (mesh.polygons, normals, volume6)
    };
    Ok(CheckedMesh {
        vertices: mesh.vertices,
        polygons,
        origins: mesh.origins,
        normals,
        volume6,
    })
}

/// Every index refers to an existing vertex.
pub(crate) fn check_indices(mesh: &RawMesh) -> Result<(), MeshError> {
    let count = mesh.vertices.len();
    for (k, polygon) in mesh.polygons.iter().enumerate() {
        if let Some(&bad) = polygon.iter().find(|&&i| i >= count) {
            return Err(MeshError::new(MeshErrorKind::IndexOutOfRange {
                face: mesh.polygon_ref(k),
                index: i64::try_from(bad).unwrap_or(i64::MAX),
                vertex_count: count,
            }));
        }
    }
    Ok(())
}

/// Merges vertices with exactly equal coordinates (first occurrence wins) and drops
/// vertices no polygon uses.
fn weld(mesh: RawMesh) -> RawMesh {
    let mut index_of: BTreeMap<&Vec3, usize> = BTreeMap::new();
    let mut vertices: Vec<Vec3> = Vec::new();
    let mut remap = vec![usize::MAX; mesh.vertices.len()];
    for polygon in &mesh.polygons {
        for &i in polygon {
            if remap[i] == usize::MAX {
                let p = &mesh.vertices[i];
                let next = vertices.len();
                let id = *index_of.entry(p).or_insert(next);
                if id == next {
                    vertices.push(p.clone());
                }
                remap[i] = id;
            }
        }
    }
    let polygons = mesh
        .polygons
        .iter()
        .map(|p| p.iter().map(|&i| remap[i]).collect())
        .collect();
    RawMesh {
        vertices,
        polygons,
        origins: mesh.origins,
    }
}

/// Twice the vector area of a polygon: its Newell normal (counter-clockwise about it).
pub fn newell_normal(vertices: &[Vec3], polygon: &[usize]) -> Vec3 {
    let Some(&first) = polygon.first() else {
        return Vec3::zero();
    };
    let p0 = &vertices[first];
    let mut n = Vec3::zero();
    for w in 1..polygon.len().saturating_sub(1) {
        let a = vertices[polygon[w]].sub(p0);
        let b = vertices[polygon[w + 1]].sub(p0);
        n = n.add(&a.cross(&b));
    }
    n
}

/// One polygon: at least three distinct vertices, non-zero area, planar, simple.
/// Returns its Newell normal.
fn check_polygon(mesh: &RawMesh, k: usize) -> Result<Vec3, MeshError> {
    let face = mesh.polygon_ref(k);
    let polygon = &mesh.polygons[k];
    if polygon.len() < 3 {
        return Err(MeshError::new(MeshErrorKind::TooFewVertices {
            face,
            count: polygon.len(),
        }));
    }
    let mut seen = polygon.clone();
    seen.sort_unstable();
    if let Some(w) = seen.windows(2).find(|w| w[0] == w[1]) {
        return Err(MeshError::new(MeshErrorKind::RepeatedVertex {
            face,
            vertex: mesh.vertices[w[0]].clone(),
        }));
    }
    let n = newell_normal(&mesh.vertices, polygon);
    if n.is_zero() {
        return Err(MeshError::new(MeshErrorKind::Degenerate { face }));
    }
    // The plane of the first three non-collinear corners; every corner must lie on it.
    let p0 = &mesh.vertices[polygon[0]];
    let d1 = mesh.vertices[polygon[1]].sub(p0);
    let plane = polygon[2..]
        .iter()
        .map(|&i| d1.cross(&mesh.vertices[i].sub(p0)))
        .find(|c| !c.is_zero())
        .unwrap_or_else(|| n.clone());
    if let Some(&off) = polygon
        .iter()
        .find(|&&i| !plane.dot(&mesh.vertices[i].sub(p0)).is_zero())
    {
        return Err(MeshError::new(MeshErrorKind::NonPlanar {
            face,
            vertex: mesh.vertices[off].clone(),
        }));
    }
    if polygon.len() > 3 {
        let proj = Projection::along(&n);
        let points: Vec<[Q; 2]> = polygon
            .iter()
            .map(|&i| proj.apply(&mesh.vertices[i]))
            .collect();
        if !is_simple(&points) {
            return Err(MeshError::new(MeshErrorKind::NonSimple { face }));
        }
    }
    Ok(n)
}

/// Closed, edge-manifold, consistently wound: every undirected edge is used by exactly two
/// polygons, once in each direction.
fn check_edges(mesh: &RawMesh) -> Result<(), MeshError> {
    // (low, high) -> [(polygon, traversed low->high)]
    let mut uses: BTreeMap<(usize, usize), Vec<(usize, bool)>> = BTreeMap::new();
    for (k, polygon) in mesh.polygons.iter().enumerate() {
        for w in 0..polygon.len() {
            let (a, b) = (polygon[w], polygon[(w + 1) % polygon.len()]);
            let key = (a.min(b), a.max(b));
            uses.entry(key).or_default().push((k, a < b));
        }
    }
    let edge_of = |(a, b): (usize, usize), forward: bool| {
        let (p, q) = (mesh.vertices[a].clone(), mesh.vertices[b].clone());
        if forward {
            (p, q)
        } else {
            (q, p)
        }
    };
    let mut problems: Vec<(usize, MeshErrorKind)> = Vec::new();
    for (&key, list) in &uses {
        let first = list[0];
        let kind = match list.len() {
            1 => MeshErrorKind::OpenMesh {
                face: mesh.polygon_ref(first.0),
                edge: edge_of(key, first.1),
            },
            2 if list[0].1 == list[1].1 => MeshErrorKind::InconsistentWinding {
                faces: (mesh.polygon_ref(list[0].0), mesh.polygon_ref(list[1].0)),
                edge: edge_of(key, first.1),
            },
            2 => continue,
            _ => MeshErrorKind::NonManifoldEdge {
                faces: list.iter().map(|&(k, _)| mesh.polygon_ref(k)).collect(),
                edge: edge_of(key, first.1),
            },
        };
        let at = list.iter().map(|&(k, _)| k).max().unwrap_or(0);
        problems.push((at, kind));
    }
    // Report the problem first met when reading the file in order.
    match problems.into_iter().min_by_key(|(at, _)| *at) {
        Some((_, kind)) => Err(MeshError::new(kind)),
        None => Ok(()),
    }
}

/// The number of edge-connected components of the polygons (polygons sharing an edge are
/// connected).
fn components(polygons: &[Vec<usize>]) -> usize {
    let mut parent: Vec<usize> = (0..polygons.len()).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut first_user: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    for (k, polygon) in polygons.iter().enumerate() {
        for w in 0..polygon.len() {
            let (a, b) = (polygon[w], polygon[(w + 1) % polygon.len()]);
            let other = *first_user.entry((a.min(b), a.max(b))).or_insert(k);
            let (r, s) = (root(&mut parent, k), root(&mut parent, other));
            parent[r.max(s)] = r.min(s);
        }
    }
    (0..polygons.len())
        .filter(|&k| root(&mut parent, k) == k)
        .count()
}

/// Six times the signed volume enclosed by the polygons (fan triangulation; exact for
/// any simple planar polygon).
/// Summed as integers over one common denominator (no gcd per term).
pub fn signed_volume6(vertices: &[Vec3], polygons: &[Vec<usize>]) -> Q {
    crate::linalg::integer::FanIntegrals::of(vertices, polygons).volume6()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tetra(polygons: Vec<Vec<usize>>) -> RawMesh {
        RawMesh {
            vertices: vec![
                Vec3::from_ints(0, 0, 0),
                Vec3::from_ints(1, 0, 0),
                Vec3::from_ints(0, 1, 0),
                Vec3::from_ints(0, 0, 1),
            ],
            origins: vec![Origin::Memory; polygons.len()],
            polygons,
        }
    }

    #[test]
    fn inward_wound_tetrahedron_is_flipped() {
        // Outward (counter-clockwise from outside) winding:
        let outward = vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]];
        let checked = check(tetra(outward.clone())).unwrap();
        assert_eq!(checked.volume6, Q::one());
        // Face 0 lies in z = 0; its outward normal points to -z.
        assert_eq!(checked.normals[0], Vec3::from_ints(0, 0, -1));
        assert_eq!(checked.normals[3], Vec3::from_ints(1, 1, 1));
        let inward: Vec<Vec<usize>> = outward
            .iter()
            .map(|p| p.iter().rev().copied().collect())
            .collect();
        let flipped = check(tetra(inward)).unwrap();
        assert_eq!(flipped.volume6, Q::one());
        assert_eq!(flipped.normals, checked.normals);
    }

    /// The regular tetrahedron (2,2,2), (2,-2,-2), (-2,2,-2), (-2,-2,2) outward, and the one
    /// of half its size shifted by (10, 0, 0), outward or inside out.
    fn two_tetrahedra(second_inside_out: bool) -> RawMesh {
        let corners = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]];
        let faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]];
        let mut mesh = RawMesh::default();
        for (scale, shift, flip) in [(2, 0, false), (1, 10, second_inside_out)] {
            let base = mesh.vertices.len();
            for [x, y, z] in corners {
                mesh.vertices
                    .push(Vec3::from_ints(scale * x + shift, scale * y, scale * z));
            }
            for f in faces {
                let mut p: Vec<usize> = f.iter().map(|&i| base + i).collect();
                if flip {
                    p.reverse();
                }
                mesh.polygons.push(p);
                mesh.origins.push(Origin::Memory);
            }
        }
        mesh
    }

    #[test]
    fn several_components_are_rejected() {
        // One outward tetrahedron alone is fine (6 V = 128 for edge length 4 sqrt 2).
        let mut one = two_tetrahedra(false);
        one.polygons.truncate(4);
        one.origins.truncate(4);
        assert_eq!(check(one).unwrap().volume6, Q::from_int(128));
        // With the small one inside out the total volume is still positive (128 - 16), so
        // a global winding sign would take its outward normals for inward ones.
        for inside_out in [true, false] {
            let e = check(two_tetrahedra(inside_out)).unwrap_err();
            assert_eq!(*e.kind, MeshErrorKind::Components { count: 2 }, "{e}");
            assert!(e.to_string().contains("2 connected components"), "{e}");
        }
    }

    #[test]
    fn topology_errors() {
        let open = check(tetra(vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2]]));
        assert!(matches!(
            *open.unwrap_err().kind,
            MeshErrorKind::OpenMesh { .. }
        ));
        let wound = check(tetra(vec![
            vec![0, 2, 1],
            vec![0, 1, 3],
            vec![0, 2, 3],
            vec![1, 2, 3],
        ]));
        assert!(matches!(
            *wound.unwrap_err().kind,
            MeshErrorKind::InconsistentWinding { .. }
        ));
        let degenerate = check(tetra(vec![vec![0, 1, 1]]));
        assert!(matches!(
            *degenerate.unwrap_err().kind,
            MeshErrorKind::RepeatedVertex { .. }
        ));
    }
}
