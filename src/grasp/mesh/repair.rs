//! Exact mesh repair: only the listed transformations, each reported with where it
//! happened (the polygon's line, triangle or byte in the input file).
//!
//! 1. Equal vertices are welded into one (the first in the file, as the reader does),
//!    unused ones dropped; the others keep their order.
//! 2. A polygon whose corners repeat after welding loses the repeats where they are
//!    consecutive (a zero-length edge); one left with fewer than three distinct corners,
//!    or with all its corners on one line (zero area), is dropped.
//! 3. A polygon with the same corners as an earlier one (in any order) is dropped.
//! 4. T-junctions: an edge used by one polygon only, with vertices lying exactly inside it
//!    (what dropping a zero-area triangle leaves), is split at them: a triangle into a fan
//!    from its opposite corner, a larger polygon by inserting the vertices in order.
//! 5. Orientation: within each edge-connected part, polygons are reversed where they
//!    traverse a shared edge in the same direction as their neighbour (breadth first from
//!    the part's first polygon, which is kept as it is).
//!
//! Nothing else changes: no vertex moves, and what is not one of these (a non-manifold
//! edge, an open boundary, a non-planar polygon, a self-intersection) is left for the
//! reader's checks to name. Exact throughout.

use super::topology::check_indices;
use super::{MeshError, Origin, PolygonRef, RawMesh};
use crate::linalg::Vec3;
use serde::Serialize;
use std::collections::{BTreeMap, BTreeSet, VecDeque};

/// What repair changed, each item naming the input polygon (index and origin).
#[derive(Clone, Debug, Default, Serialize, PartialEq, Eq)]
pub struct RepairReport {
    pub vertices_in: usize,
    pub polygons_in: usize,
    /// Vertex records equal to an earlier one, welded into it.
    pub welded_vertices: usize,
    /// Vertices no polygon uses (before or after the repair), dropped.
    pub unused_vertices: usize,
    /// Polygons that lost consecutive repeated corners (zero-length edges) and were kept.
    pub zero_length_edges: Vec<String>,
    /// Polygons dropped: fewer than three distinct corners, or zero area.
    pub zero_area: Vec<String>,
    /// Polygons dropped: the same corners as an earlier polygon.
    pub repeated: Vec<String>,
    /// Edges split at vertices lying exactly inside them (T-junctions).
    pub split_edges: Vec<SplitEdge>,
    /// Polygons reversed to agree with their neighbours.
    pub reversed: Vec<String>,
    pub vertices_out: usize,
    pub polygons_out: usize,
}

/// One edge split at vertices lying inside it.
#[derive(Clone, Debug, Serialize, PartialEq, Eq)]
pub struct SplitEdge {
    pub polygon: String,
    pub edge: [[String; 3]; 2],
    pub at: Vec<[String; 3]>,
}

impl RepairReport {
    /// Whether repair changed anything but the numbering of vertices.
    pub fn changed(&self) -> bool {
        self.welded_vertices + self.unused_vertices > 0
            || !(self.zero_length_edges.is_empty()
                && self.zero_area.is_empty()
                && self.repeated.is_empty()
                && self.split_edges.is_empty()
                && self.reversed.is_empty())
    }

    /// The changes in a few words, counts only (for a hint in another command's error).
    pub fn summary(&self) -> String {
        let counts = [
            (
                self.welded_vertices,
                "equal vertex welded",
                "equal vertices welded",
            ),
            (
                self.zero_length_edges.len(),
                "zero-length edge removed",
                "zero-length edges removed",
            ),
            (
                self.zero_area.len(),
                "zero-area polygon dropped",
                "zero-area polygons dropped",
            ),
            (
                self.repeated.len(),
                "repeated polygon dropped",
                "repeated polygons dropped",
            ),
            (
                self.split_edges.len(),
                "edge split at a T-junction",
                "edges split at T-junctions",
            ),
            (self.reversed.len(), "polygon reversed", "polygons reversed"),
        ];
        let parts: Vec<String> = counts
            .iter()
            .filter(|(n, _, _)| *n > 0)
            .map(|(n, one, many)| format!("{n} {}", if *n == 1 { one } else { many }))
            .collect();
        parts.join(", ")
    }

    /// The report as lines for people: one per kind of change, with up to 5 places.
    pub fn lines(&self) -> Vec<String> {
        let places = |list: &[String]| {
            let shown: Vec<&str> = list.iter().take(5).map(String::as_str).collect();
            let more = list.len().saturating_sub(5);
            if more > 0 {
                format!("{} and {more} more", shown.join(", "))
            } else {
                shown.join(", ")
            }
        };
        let mut out = vec![format!(
            "read {} vertices and {} polygons; wrote {} vertices and {} polygons",
            self.vertices_in, self.polygons_in, self.vertices_out, self.polygons_out
        )];
        if self.welded_vertices > 0 {
            out.push(format!(
                "welded {} {} equal to an earlier one",
                self.welded_vertices,
                if self.welded_vertices == 1 {
                    "vertex"
                } else {
                    "vertices"
                }
            ));
        }
        if self.unused_vertices > 0 {
            out.push(format!(
                "dropped {} {} no polygon uses",
                self.unused_vertices,
                if self.unused_vertices == 1 {
                    "vertex"
                } else {
                    "vertices"
                }
            ));
        }
        let kinds: [(&str, &[String]); 4] = [
            (
                "removed zero-length edges (repeated consecutive corners) of",
                &self.zero_length_edges,
            ),
            (
                "dropped zero-area polygons (collinear or repeated corners):",
                &self.zero_area,
            ),
            (
                "dropped polygons repeating an earlier one's corners:",
                &self.repeated,
            ),
            (
                "reversed polygons to agree with their neighbours:",
                &self.reversed,
            ),
        ];
        for (what, list) in kinds {
            if !list.is_empty() {
                out.push(format!("{what} {} ({})", list.len(), places(list)));
            }
        }
        if !self.split_edges.is_empty() {
            let where_: Vec<String> = self
                .split_edges
                .iter()
                .map(|s| {
                    let n = s.at.len();
                    format!(
                        "{} at {n} {}",
                        s.polygon,
                        if n == 1 { "vertex" } else { "vertices" }
                    )
                })
                .collect();
            out.push(format!(
                "split edges at vertices lying on them (T-junctions): {} ({})",
                self.split_edges.len(),
                places(&where_)
            ));
        }
        if !self.changed() {
            out.push("nothing to repair".to_string());
        }
        out
    }
}

/// A repaired mesh, what changed, and where each of its polygons and vertices came from.
#[derive(Clone, Debug)]
pub struct Repaired {
    pub mesh: RawMesh,
    pub report: RepairReport,
    /// Per polygon of `mesh`, the input polygon it is (or was split from).
    pub polygon_sources: Vec<usize>,
    /// Per vertex of `mesh`, its input vertex (the first record with its coordinates).
    pub vertex_sources: Vec<usize>,
}

/// The repaired mesh and what changed. Errors only for indices out of range (nothing to
/// repair there); the result is not checked here (the caller builds the object from it).
pub fn repair(raw: RawMesh) -> Result<Repaired, MeshError> {
    let mut raw = raw;
    if raw.origins.len() != raw.polygons.len() {
        raw.origins = vec![Origin::Memory; raw.polygons.len()];
    }
    check_indices(&raw)?;
    let mut report = RepairReport {
        vertices_in: raw.vertices.len(),
        polygons_in: raw.polygons.len(),
        ..RepairReport::default()
    };
    let place = |k: usize, origins: &[Origin]| {
        PolygonRef {
            index: k,
            origin: origins[k],
        }
        .to_string()
    };
    let (welded, merged) = weld_in_order(raw);
    report.welded_vertices = merged;
    let mut polygons: Vec<(Vec<usize>, usize)> = Vec::new(); // (corners, input index)
    let mut seen: BTreeSet<Vec<usize>> = BTreeSet::new();
    for (k, polygon) in welded.polygons.iter().enumerate() {
        let corners = without_consecutive_repeats(polygon);
        let distinct: BTreeSet<usize> = corners.iter().copied().collect();
        if distinct.len() < 3 || collinear(&welded.vertices, &corners) {
            report.zero_area.push(place(k, &welded.origins));
            continue;
        }
        if distinct.len() < corners.len() {
            // A corner repeated apart (a pinched polygon) with area: not a listed change;
            // kept for the reader to name.
            polygons.push((polygon.clone(), k));
            continue;
        }
        if !seen.insert(cyclic_key(&corners)) {
            report.repeated.push(place(k, &welded.origins));
            continue;
        }
        if corners.len() < polygon.len() {
            report.zero_length_edges.push(place(k, &welded.origins));
        }
        polygons.push((corners, k));
    }
    mend_t_junctions(
        &welded.vertices,
        &mut polygons,
        &welded.origins,
        &mut report,
    );
    orient(&mut polygons, &welded.origins, &mut report);
    let origins = polygons.iter().map(|&(_, k)| welded.origins[k]).collect();
    let polygon_sources = polygons.iter().map(|&(_, k)| k).collect();
    let (mesh, vertex_sources) = compact(RawMesh {
        vertices: welded.vertices,
        polygons: polygons.into_iter().map(|(p, _)| p).collect(),
        origins,
    });
    report.unused_vertices = report.vertices_in - report.welded_vertices - mesh.vertices.len();
    report.vertices_out = mesh.vertices.len();
    report.polygons_out = mesh.polygons.len();
    Ok(Repaired {
        mesh,
        report,
        polygon_sources,
        vertex_sources,
    })
}

impl Repaired {
    /// `error`, found reading the repaired mesh, with its polygons and vertices named as in
    /// the input (their index there; lines and triangles are the input's already).
    pub fn in_input_numbering(&self, error: MeshError) -> MeshError {
        use super::MeshErrorKind::*;
        let face = |f: &mut PolygonRef| {
            if let Some(&k) = self.polygon_sources.get(f.index) {
                f.index = k;
            }
        };
        let mut error = error;
        match error.kind.as_mut() {
            IndexOutOfRange { face: f, .. }
            | TooFewVertices { face: f, .. }
            | RepeatedVertex { face: f, .. }
            | Degenerate { face: f }
            | NonPlanar { face: f, .. }
            | NonSimple { face: f }
            | OpenMesh { face: f, .. } => face(f),
            NonManifoldEdge { faces, .. } => faces.iter_mut().for_each(face),
            InconsistentWinding { faces: (a, b), .. } | SelfIntersecting { faces: (a, b), .. } => {
                face(a);
                face(b);
            }
            TooManyDigits { vertex, .. } => {
                if let Some(&v) = self.vertex_sources.get(*vertex) {
                    *vertex = v;
                }
            }
            _ => {}
        }
        error
    }
}

/// The polygon's corners as a cycle, the same for every rotation and for the reversal:
/// the smaller of the two readings that start at the smallest corner.
fn cyclic_key(corners: &[usize]) -> Vec<usize> {
    let n = corners.len();
    let start = (0..n).min_by_key(|&i| corners[i]).unwrap_or(0);
    let forward: Vec<usize> = (0..n).map(|i| corners[(start + i) % n]).collect();
    let backward: Vec<usize> = (0..n).map(|i| corners[(start + n - i) % n]).collect();
    forward.min(backward)
}

/// Every used vertex record replaced by the first record with its coordinates (the
/// vertex list itself unchanged, so that the output keeps the input's order); returns the
/// mesh and the number of used records that were replaced.
fn weld_in_order(raw: RawMesh) -> (RawMesh, usize) {
    let mut first: BTreeMap<&Vec3, usize> = BTreeMap::new();
    for (i, v) in raw.vertices.iter().enumerate() {
        first.entry(v).or_insert(i);
    }
    let mut merged = BTreeSet::new();
    let polygons = raw
        .polygons
        .iter()
        .map(|p| {
            p.iter()
                .map(|&i| {
                    let rep = first[&raw.vertices[i]];
                    if rep != i {
                        merged.insert(i);
                    }
                    rep
                })
                .collect()
        })
        .collect();
    let mesh = RawMesh {
        polygons,
        vertices: raw.vertices.clone(),
        origins: raw.origins.clone(),
    };
    (mesh, merged.len())
}

/// Whether all the corners lie on one line (zero area, whatever their order).
fn collinear(vertices: &[Vec3], corners: &[usize]) -> bool {
    let p0 = &vertices[corners[0]];
    let Some(d) = corners
        .iter()
        .map(|&i| vertices[i].sub(p0))
        .find(|d| !d.is_zero())
    else {
        return true;
    };
    corners
        .iter()
        .all(|&i| vertices[i].sub(p0).cross(&d).is_zero())
}

/// `polygon` without corners equal to the one before them (cyclically).
fn without_consecutive_repeats(polygon: &[usize]) -> Vec<usize> {
    let n = polygon.len();
    (0..n)
        .filter(|&i| n == 1 || polygon[i] != polygon[(i + n - 1) % n])
        .map(|i| polygon[i])
        .collect()
}

/// Undirected edge -> the polygons (positions in `polygons`) using it.
fn edge_uses(polygons: &[(Vec<usize>, usize)]) -> BTreeMap<(usize, usize), Vec<usize>> {
    let mut uses: BTreeMap<(usize, usize), Vec<usize>> = BTreeMap::new();
    for (at, (p, _)) in polygons.iter().enumerate() {
        for w in 0..p.len() {
            let (a, b) = (p[w], p[(w + 1) % p.len()]);
            uses.entry((a.min(b), a.max(b))).or_default().push(at);
        }
    }
    uses
}

/// The used vertices sorted by coordinates (x first), to find those in an edge's bounding
/// box by binary search on x.
struct VertexIndex<'a> {
    vertices: &'a [Vec3],
    by_x: Vec<usize>,
}

impl<'a> VertexIndex<'a> {
    fn new(vertices: &'a [Vec3], used: impl Iterator<Item = usize>) -> VertexIndex<'a> {
        let mut by_x: Vec<usize> = used.collect::<BTreeSet<usize>>().into_iter().collect();
        by_x.sort_by(|&i, &j| vertices[i].cmp(&vertices[j]));
        VertexIndex { vertices, by_x }
    }

    /// The vertices lying strictly inside segment ab, ordered from a to b.
    fn inside_segment(&self, a: usize, b: usize) -> Vec<usize> {
        let (pa, pb) = (&self.vertices[a], &self.vertices[b]);
        let (lo, hi) = if pa.0[0] <= pb.0[0] {
            (pa, pb)
        } else {
            (pb, pa)
        };
        let start = self
            .by_x
            .partition_point(|&i| self.vertices[i].0[0] < lo.0[0]);
        let d = pb.sub(pa);
        let length2 = d.dot(&d);
        let within = |p: &Vec3, k: usize| {
            let (x, y) = (&pa.0[k], &pb.0[k]);
            let (l, h) = if x <= y { (x, y) } else { (y, x) };
            &p.0[k] >= l && &p.0[k] <= h
        };
        let mut found: Vec<(crate::num::Q, usize)> = self.by_x[start..]
            .iter()
            .take_while(|&&i| self.vertices[i].0[0] <= hi.0[0])
            .filter(|&&p| p != a && p != b)
            .filter(|&&p| within(&self.vertices[p], 1) && within(&self.vertices[p], 2))
            .filter_map(|&p| {
                let w = self.vertices[p].sub(pa);
                if !w.cross(&d).is_zero() {
                    return None;
                }
                let t = w.dot(&d);
                (t.is_positive() && t < length2).then_some((t, p))
            })
            .collect();
        found.sort();
        found.into_iter().map(|(_, p)| p).collect()
    }
}

/// Splits every edge used once at the vertices inside it, until none is left: in a round,
/// every open edge of every polygon at once (a triangle split on one edge becomes a fan
/// from its opposite corner; any other polygon gets the vertices inserted in order).
fn mend_t_junctions(
    vertices: &[Vec3],
    polygons: &mut Vec<(Vec<usize>, usize)>,
    origins: &[Origin],
    report: &mut RepairReport,
) {
    let shown = |p: usize| -> [String; 3] { std::array::from_fn(|k| vertices[p].0[k].to_string()) };
    let index = VertexIndex::new(
        vertices,
        polygons.iter().flat_map(|(p, _)| p.iter().copied()),
    );
    // Each round adds vertices to polygon boundaries and no vertex twice to one edge, so
    // this ends; the bound is a guard.
    for _ in 0..=vertices.len() {
        let uses = edge_uses(polygons);
        let open = |a: usize, b: usize| {
            uses.get(&(a.min(b), a.max(b)))
                .is_some_and(|l| l.len() == 1)
        };
        let mut changed = false;
        let mut added: Vec<(Vec<usize>, usize)> = Vec::new();
        for (corners, k) in polygons.iter_mut() {
            let n = corners.len();
            // Per edge w (corners[w] -> corners[w + 1]): the vertices inside it.
            let splits: Vec<(usize, Vec<usize>)> = (0..n)
                .filter(|&w| open(corners[w], corners[(w + 1) % n]))
                .map(|w| (w, index.inside_segment(corners[w], corners[(w + 1) % n])))
                .filter(|(_, inside)| !inside.is_empty())
                .collect();
            if splits.is_empty() {
                continue;
            }
            changed = true;
            for (w, inside) in &splits {
                report.split_edges.push(SplitEdge {
                    polygon: PolygonRef {
                        index: *k,
                        origin: origins[*k],
                    }
                    .to_string(),
                    edge: [shown(corners[*w]), shown(corners[(*w + 1) % n])],
                    at: inside.iter().map(|&p| shown(p)).collect(),
                });
            }
            if let ([(w, inside)], 3) = (splits.as_slice(), n) {
                let (a, b, c) = (corners[*w], corners[(w + 1) % 3], corners[(w + 2) % 3]);
                let mut chain = vec![a];
                chain.extend(inside);
                chain.push(b);
                let mut fan = chain.windows(2).map(|e| vec![e[0], e[1], c]);
                *corners = fan.next().unwrap_or_default();
                added.extend(fan.map(|t| (t, *k)));
            } else {
                let mut grown = Vec::with_capacity(n + splits.len());
                for (w, &corner) in corners.iter().enumerate() {
                    grown.push(corner);
                    if let Some((_, inside)) = splits.iter().find(|(at, _)| *at == w) {
                        grown.extend(inside);
                    }
                }
                *corners = grown;
            }
        }
        polygons.extend(added);
        if !changed {
            return;
        }
    }
}

/// Reverses polygons that traverse a shared edge the same way as their neighbour, breadth
/// first from each edge-connected part's first polygon (edges used by two polygons only);
/// where that reversed more than half of a part, the part's other polygons are reversed
/// instead (the fewest changes).
fn orient(polygons: &mut [(Vec<usize>, usize)], origins: &[Origin], report: &mut RepairReport) {
    let uses = edge_uses(polygons);
    let direction = |p: &[usize], a: usize, b: usize| -> Option<bool> {
        let n = p.len();
        (0..n).find_map(|w| {
            let (x, y) = (p[w], p[(w + 1) % n]);
            if (x, y) == (a, b) {
                Some(true)
            } else if (x, y) == (b, a) {
                Some(false)
            } else {
                None
            }
        })
    };
    let mut visited = vec![false; polygons.len()];
    let mut reversed = vec![false; polygons.len()];
    for root in 0..polygons.len() {
        if visited[root] {
            continue;
        }
        visited[root] = true;
        let mut part = vec![root];
        let mut queue = VecDeque::from([root]);
        while let Some(at) = queue.pop_front() {
            let corners = polygons[at].0.clone();
            let n = corners.len();
            for w in 0..n {
                let (a, b) = (corners[w], corners[(w + 1) % n]);
                let Some(list) = uses.get(&(a.min(b), a.max(b))) else {
                    continue;
                };
                let [x, y] = list.as_slice() else {
                    continue;
                };
                let other = if *x == at { *y } else { *x };
                if other == at || visited[other] {
                    continue;
                }
                visited[other] = true;
                if direction(&polygons[other].0, a, b) == Some(true) {
                    polygons[other].0.reverse();
                    reversed[other] = true;
                }
                part.push(other);
                queue.push_back(other);
            }
        }
        if 2 * part.iter().filter(|&&p| reversed[p]).count() > part.len() {
            for &p in &part {
                polygons[p].0.reverse();
                reversed[p] = !reversed[p];
            }
        }
    }
    for (at, _) in reversed.iter().enumerate().filter(|(_, r)| **r) {
        let k = polygons[at].1;
        report.reversed.push(
            PolygonRef {
                index: k,
                origin: origins[k],
            }
            .to_string(),
        );
    }
}

/// The mesh with only the vertices its polygons use, in their input order, and per vertex
/// its index in `mesh`.
fn compact(mesh: RawMesh) -> (RawMesh, Vec<usize>) {
    let used: BTreeSet<usize> = mesh.polygons.iter().flatten().copied().collect();
    let mut remap = vec![usize::MAX; mesh.vertices.len()];
    let mut vertices = Vec::with_capacity(used.len());
    for &i in &used {
        remap[i] = vertices.len();
        vertices.push(mesh.vertices[i].clone());
    }
    let polygons = mesh
        .polygons
        .iter()
        .map(|p| p.iter().map(|&i| remap[i]).collect())
        .collect();
    let mesh = RawMesh {
        vertices,
        polygons,
        origins: mesh.origins,
    };
    (mesh, used.into_iter().collect())
}

/// The mesh as an exact OFF file (coordinates as integers or `p/q`), with `comment` lines.
pub fn to_off(mesh: &RawMesh, comment: &[String]) -> String {
    let mut out = String::from("OFF\n");
    for line in comment {
        out.push_str(&format!("# {line}\n"));
    }
    out.push_str(&format!(
        "{} {} 0\n",
        mesh.vertices.len(),
        mesh.polygons.len()
    ));
    for v in &mesh.vertices {
        out.push_str(&format!("{} {} {}\n", v.0[0], v.0[1], v.0[2]));
    }
    for p in &mesh.polygons {
        let list: Vec<String> = p.iter().map(usize::to_string).collect();
        out.push_str(&format!("{} {}\n", p.len(), list.join(" ")));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::faces::build_object;
    use crate::num::Q;

    fn v(x: i64, y: i64, z: i64) -> Vec3 {
        Vec3::new(Q::from_int(x), Q::from_int(y), Q::from_int(z))
    }

    /// The tetrahedron (0,0,0), (2,0,0), (0,2,0), (0,0,2), wound consistently.
    fn tetrahedron() -> RawMesh {
        RawMesh {
            vertices: vec![v(0, 0, 0), v(2, 0, 0), v(0, 2, 0), v(0, 0, 2)],
            polygons: vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3], vec![0, 3, 2]],
            origins: vec![Origin::Memory; 4],
        }
    }

    #[test]
    fn a_sound_mesh_is_unchanged() {
        let Repaired { mesh, report, .. } = repair(tetrahedron()).unwrap();
        assert!(!report.changed(), "{report:?}");
        assert_eq!(mesh, tetrahedron());
    }

    #[test]
    fn a_zero_area_triangle_is_dropped_and_its_t_junction_split() {
        // Face 1,2,3 split at the midpoint m = (1,1,0) of edge 1-2 on one side only: the
        // bottom face keeps edge 1-2, and a sliver (1, m, 2) of zero area closes the gap.
        let mut raw = tetrahedron();
        raw.vertices.push(v(1, 1, 0)); // 4 = m
        raw.polygons[2] = vec![1, 4, 3];
        raw.polygons.push(vec![4, 2, 3]);
        raw.polygons.push(vec![1, 2, 4]); // zero area
        raw.origins = vec![Origin::Memory; raw.polygons.len()];
        assert!(build_object(raw.clone()).is_err());
        let Repaired { mesh, report, .. } = repair(raw).unwrap();
        assert_eq!(report.zero_area, vec!["face 5".to_string()]);
        assert_eq!(report.split_edges.len(), 1, "{report:?}");
        assert_eq!(report.split_edges[0].polygon, "face 0");
        assert_eq!(
            report.split_edges[0].at,
            vec![["1", "1", "0"].map(String::from)]
        );
        let object = build_object(mesh).expect("the repaired mesh reads");
        assert_eq!(object.faces.len(), 4);
    }

    #[test]
    fn welded_repeated_and_reversed_polygons_are_reported() {
        let mut raw = tetrahedron();
        raw.vertices.push(v(0, 0, 2)); // 4 = a copy of vertex 3
        raw.vertices.push(v(5, 5, 5)); // 5 = unused
        raw.polygons[1] = vec![0, 1, 4];
        raw.polygons[3] = vec![0, 2, 3]; // reversed
        raw.polygons.push(vec![1, 2, 3]); // repeats polygon 2
        raw.origins = vec![Origin::Memory; raw.polygons.len()];
        let Repaired { mesh, report, .. } = repair(raw).unwrap();
        assert_eq!(report.welded_vertices, 1);
        assert_eq!(report.unused_vertices, 1);
        assert_eq!(report.repeated, vec!["face 4".to_string()]);
        assert_eq!(report.reversed, vec!["face 3".to_string()]);
        assert_eq!(mesh.vertices.len(), 4);
        build_object(mesh).expect("the repaired mesh reads");
    }

    #[test]
    fn only_polygons_on_one_line_count_as_zero_area() {
        let vs = vec![v(0, 0, 0), v(1, 0, 0), v(2, 0, 0), v(0, 1, 0), v(3, 0, 0)];
        assert!(collinear(&vs, &[0, 1, 2]));
        assert!(collinear(&vs, &[0, 2, 1, 4]));
        assert!(!collinear(&vs, &[0, 1, 3]));
        // A pinched polygon (corner 0 twice, apart) with area is left for the reader.
        let mut raw = tetrahedron();
        raw.vertices.push(v(1, 1, 0));
        raw.polygons[0] = vec![0, 2, 4, 0, 1];
        let Repaired { mesh, report, .. } = repair(raw).unwrap();
        assert!(report.zero_area.is_empty(), "{report:?}");
        assert_eq!(mesh.polygons[0].len(), 5);
    }

    #[test]
    fn an_open_mesh_stays_open() {
        let mut raw = tetrahedron();
        raw.polygons.pop();
        raw.origins.pop();
        let Repaired { mesh, report, .. } = repair(raw).unwrap();
        assert!(!report.changed());
        assert!(build_object(mesh).is_err());
    }

    #[test]
    fn the_repaired_mesh_is_written_as_an_off_file_that_reads_back() {
        let mesh = repair(tetrahedron()).unwrap().mesh;
        let text = to_off(&mesh, &["a comment".to_string()]);
        let back = super::super::off::parse(&text).unwrap();
        assert_eq!(back.vertices, mesh.vertices);
        assert_eq!(back.polygons, mesh.polygons);
    }
}
