//! From a checked mesh to an [`Object`]: edge-adjacent coplanar polygons are merged into
//! planar regions, each region becomes one convex face or is split into convex pieces,
//! each face is parametrised `x = p + a u + b v` with its edge constraints, and the
//! solid's centre of mass and convexity are computed, all exactly.

use super::mesh::planar::{self, orient, triangulate, Projection};
use super::mesh::topology::{self, CheckedMesh};
use super::mesh::{
    parse_mesh, read_mesh, read_mesh_bytes, Format, MeshError, MeshErrorKind, Origin, RawMesh,
};
use super::object::{EdgeConstraint, Face, Object};
use crate::linalg::Vec3;
use crate::num::{Sign, Q};
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Reads a mesh file (`.off`, `.obj`, `.ply`, `.stl`, case-insensitive) into an object.
pub fn load_object(path: &Path) -> Result<Object, MeshError> {
    let raw = read_mesh(path)?;
    build_object(raw).map_err(|e| e.in_file(path))
}

/// Reads a mesh file once into its object and the file's bytes (whose hash names the
/// object in plans and proofs).
pub fn load_object_and_bytes(path: &Path) -> Result<(Object, Vec<u8>), MeshError> {
    let format = Format::of_path(path)?;
    let bytes = read_mesh_bytes(path)?;
    let raw = parse_mesh(format, &bytes).map_err(|e| e.in_file(path))?;
    let object = build_object(raw).map_err(|e| e.in_file(path))?;
    Ok((object, bytes))
}

/// Builds an object from vertices and polygons (vertex index cycles, consistently wound,
/// either orientation).
pub fn object_from_polygons(
    vertices: Vec<Vec3>,
    polygons: Vec<Vec<usize>>,
) -> Result<Object, MeshError> {
    let origins = vec![Origin::Memory; polygons.len()];
    build_object(RawMesh {
        vertices,
        polygons,
        origins,
    })
}

/// The most faces an object may have.
pub const MAX_FACES: usize = 200_000;

/// Checks a raw mesh and builds its object.
pub fn build_object(raw: RawMesh) -> Result<Object, MeshError> {
    crate::grasp::mesh::check_coordinate_digits(&raw.vertices)?;
    let mesh = topology::check(raw)?;
    let centre_of_mass = centre_of_mass(&mesh);
    // Faces sorted by their source polygons, then by their vertex indices (both
    // independent of the coordinates, so the order survives rigid motions).
    let mut keyed: Vec<KeyedFace> = Vec::new();
    let too_many = || MeshError::new(MeshErrorKind::TooManyFaces { limit: MAX_FACES });
    let groups = coplanar_groups(&mesh);
    if groups.len() > MAX_FACES {
        return Err(too_many());
    }
    for group in groups {
        keyed.extend(faces_of_region(&mesh, &group, &centre_of_mass)?);
        if keyed.len() > MAX_FACES {
            return Err(too_many());
        }
    }
    keyed.sort_by(|f, g| (&f.0, &f.1).cmp(&(&g.0, &g.1)));
    let faces: Vec<Face> = keyed.into_iter().map(|(_, _, face)| face).collect();
    let inside = tetrahedron_centroid(&mesh.vertices).unwrap_or_else(|| centre_of_mass.clone());
    let is_convex = is_convex_solid(&mesh, &faces, &inside);
    Ok(Object {
        vertices: mesh.vertices,
        faces,
        centre_of_mass,
        is_convex,
    })
}

/// The centroid of the first four affinely independent vertices (`v_0`, the first vertex
/// after it, the first off their line, the first off their plane): strictly inside the
/// solid when it is convex (inside the tetrahedron, whose interior is in the solid's), with
/// coordinates no longer than four vertices' (the centre of mass, a sum over the whole
/// mesh, can be far longer: distinct long denominators multiply). `None` if the vertices
/// are coplanar.
fn tetrahedron_centroid(vertices: &[Vec3]) -> Option<Vec3> {
    let v0 = vertices.first()?;
    let a = vertices.iter().find(|v| *v != v0)?;
    let (da, rest) = (a.sub(v0), vertices.iter());
    let b = rest.clone().find(|v| !da.cross(&v.sub(v0)).is_zero())?;
    let n = da.cross(&b.sub(v0));
    let c = rest.clone().find(|v| !n.dot(&v.sub(v0)).is_zero())?;
    let sum = v0.add(a).add(b).add(c);
    Some(sum.scale(&Q::new(1, 4)?))
}

/// Whether the solid bounded by the checked mesh is convex, in time linear in the size of
/// the mesh (testing every vertex against every face plane is quadratic). Three exact tests:
/// 1. the point `g` (the centroid of four affinely independent vertices) lies strictly on
///    the inner side of every face's plane;
/// 2. the ray from `g` through the centroid of face 0's corners (a point inside face 0)
///    meets no other closed face;
/// 3. every edge between two faces is convex: a corner of one face off the edge lies on the
///    inner side of the other's plane, or on it with the two faces coplanar and wound alike.
///
/// A convex solid passes all three (`g` is interior). Conversely, by 1 the
/// radial projection from `g` maps each face onto the sphere preserving orientation, so it
/// is a branched covering of the sphere whose degree is the number of surface points on a
/// ray; by 2 that degree is 1, so the surface is an embedded sphere, star-shaped about `g`.
/// By 3 the solid is locally convex along every edge and, its vertex links being simple
/// closed polygons turning one way, at every vertex; a closed connected locally convex set
/// is convex (Tietze-Nakajima).
fn is_convex_solid(mesh: &CheckedMesh, faces: &[Face], g: &Vec3) -> bool {
    let height = |face: &Face, x: &Vec3| face.normal.dot(&x.sub(&face.corners[0]));
    if !faces.iter().all(|face| height(face, g).is_positive()) {
        return false;
    }
    let Some(first) = faces.first() else {
        return false;
    };
    let count = Q::from_int(first.corners.len() as i64);
    let inside = first
        .corners
        .iter()
        .fold(Vec3::zero(), |acc, c| acc.add(c))
        .scale(&(Q::one() / count));
    let direction = inside.sub(g);
    for face in &faces[1..] {
        let slope = face.normal.dot(&direction);
        if !slope.is_negative() {
            continue;
        }
        // The ray g + t direction meets the face's plane at t = height / -slope > 0.
        let x = g.add(&direction.scale(&(height(face, g) / -slope)));
        let n = face.corners.len();
        let in_face = (0..n).all(|k| {
            let (c, d) = (&face.corners[k], &face.corners[(k + 1) % n]);
            !d.sub(c).cross(&x.sub(c)).dot(&face.normal).is_positive()
        });
        if in_face {
            return false;
        }
    }
    let mut face_of = vec![0; mesh.polygons.len()];
    for (f, face) in faces.iter().enumerate() {
        for &p in &face.source_polygons {
            face_of[p] = f;
        }
    }
    let mut users: BTreeMap<(usize, usize), Vec<usize>> = BTreeMap::new();
    for (p, polygon) in mesh.polygons.iter().enumerate() {
        for w in 0..polygon.len() {
            let (a, b) = (polygon[w], polygon[(w + 1) % polygon.len()]);
            users
                .entry((a.min(b), a.max(b)))
                .or_default()
                .push(face_of[p]);
        }
    }
    users.iter().all(|(&(a, b), on)| {
        let along = mesh.vertices[b].sub(&mesh.vertices[a]);
        // Both ways round: each face's corners against the other's plane.
        on.iter().all(|&f| {
            on.iter().filter(|&&o| o != f).all(|&o| {
                let (face, other) = (&faces[f], &faces[o]);
                let off = other
                    .corners
                    .iter()
                    .find(|c| !c.sub(&mesh.vertices[a]).cross(&along).is_zero());
                match off.map(|c| height(face, c).sign()) {
                    Some(Sign::Positive) => true,
                    Some(Sign::Zero) => {
                        face.normal.cross(&other.normal).is_zero()
                            && face.normal.dot(&other.normal).is_positive()
                    }
                    _ => false,
                }
            })
        })
    })
}

/// The positive multiple of `v` with coprime integer coordinates (zero stays zero).
pub fn primitive_direction(v: &Vec3) -> Vec3 {
    let lcm =
        v.0.iter()
            .fold(BigInt::one(), |acc, c| crate::num::lcm(&acc, c.denom()));
    let ints: Vec<BigInt> = v.0.iter().map(|c| c.numer() * (&lcm / c.denom())).collect();
    let gcd = ints
        .iter()
        .fold(BigInt::zero(), |acc, c| crate::num::gcd(&acc, c));
    if gcd.is_zero() {
        return v.clone();
    }
    let scaled: Vec<Q> = ints.iter().map(|c| Q::from_bigint(c / gcd.abs())).collect();
    Vec3::new(scaled[0].clone(), scaled[1].clone(), scaled[2].clone())
}

/// Groups of polygons connected through shared edges between polygons with the same
/// oriented plane; each group sorted, groups sorted by first polygon.
fn coplanar_groups(mesh: &CheckedMesh) -> Vec<Vec<usize>> {
    let n = mesh.polygons.len();
    let directions: Vec<Vec3> = mesh.normals.iter().map(primitive_direction).collect();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let mut by_edge: BTreeMap<(usize, usize), Vec<usize>> = BTreeMap::new();
    for (k, polygon) in mesh.polygons.iter().enumerate() {
        for w in 0..polygon.len() {
            let (a, b) = (polygon[w], polygon[(w + 1) % polygon.len()]);
            by_edge.entry((a.min(b), a.max(b))).or_default().push(k);
        }
    }
    for users in by_edge.values() {
        if let [p, q] = users[..] {
            if directions[p] == directions[q] {
                let (rp, rq) = (root(&mut parent, p), root(&mut parent, q));
                parent[rp.max(rq)] = rp.min(rq);
            }
        }
    }
    let mut groups: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for k in 0..n {
        let r = root(&mut parent, k);
        groups.entry(r).or_default().push(k);
    }
    groups.into_values().collect()
}

/// A convex (or candidate) planar piece: a vertex cycle counter-clockwise seen from
/// outside, and the input polygons it comes from.
#[derive(Clone, Debug)]
struct Piece {
    cycle: Vec<usize>,
    sources: BTreeSet<usize>,
}

/// A face with its sort key: source polygons, then sorted vertex indices.
type KeyedFace = (Vec<usize>, Vec<usize>, Face);

/// The convex faces of one planar region (a group of coplanar polygons).
fn faces_of_region(
    mesh: &CheckedMesh,
    group: &[usize],
    centre_of_mass: &Vec3,
) -> Result<Vec<KeyedFace>, MeshError> {
    let outward = mesh.normals[group[0]].clone();
    let proj = Projection::along(&outward);
    let edges: Vec<(usize, usize)> = group
        .iter()
        .flat_map(|&k| cycle_edges(&mesh.polygons[k]))
        .collect();
    let sources: BTreeSet<usize> = group.iter().copied().collect();
    if let Some(cycle) = single_loop(&boundary_of(&edges)) {
        if is_convex_cycle(&mesh.vertices, &cycle, &proj) {
            let piece = Piece { cycle, sources };
            return Ok(vec![keyed_face(
                mesh,
                &piece,
                &outward,
                &proj,
                centre_of_mass,
            )]);
        }
    }
    let mut pieces = Vec::new();
    for &k in group {
        // A convex polygon is a piece as it is (its cycle starting at its smallest vertex,
        // as a merged one does); only the others are cut into triangles.
        if is_convex_cycle(&mesh.vertices, &mesh.polygons[k], &proj) {
            let mut cycle = mesh.polygons[k].clone();
            let first = (0..cycle.len()).min_by_key(|&i| cycle[i]).unwrap_or(0);
            cycle.rotate_left(first);
            pieces.push(Piece {
                cycle,
                sources: BTreeSet::from([k]),
            });
            continue;
        }
        let triangles = triangulate(&mesh.vertices, &mesh.polygons[k], &proj).ok_or_else(|| {
            MeshError::new(MeshErrorKind::NonSimple {
                face: super::mesh::PolygonRef {
                    index: k,
                    origin: mesh.origins[k],
                },
            })
        })?;
        for t in triangles {
            pieces.push(Piece {
                cycle: t.to_vec(),
                sources: BTreeSet::from([k]),
            });
        }
    }
    let pieces = merge_greedily(&mesh.vertices, pieces, &proj);
    Ok(pieces
        .iter()
        .map(|p| keyed_face(mesh, p, &outward, &proj, centre_of_mass))
        .collect())
}

/// The directed edges of a vertex cycle.
fn cycle_edges(cycle: &[usize]) -> Vec<(usize, usize)> {
    (0..cycle.len())
        .map(|w| (cycle[w], cycle[(w + 1) % cycle.len()]))
        .collect()
}

/// The directed edges whose reverse is not among `edges`.
fn boundary_of(edges: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let set: BTreeSet<(usize, usize)> = edges.iter().copied().collect();
    edges
        .iter()
        .copied()
        .filter(|&(a, b)| !set.contains(&(b, a)))
        .collect()
}

/// The boundary edges chained into one cycle starting at its smallest vertex, if they
/// form exactly one simple loop.
fn single_loop(boundary: &[(usize, usize)]) -> Option<Vec<usize>> {
    let mut next: BTreeMap<usize, usize> = BTreeMap::new();
    for &(a, b) in boundary {
        if next.insert(a, b).is_some() {
            return None;
        }
    }
    let (&start, _) = next.iter().next()?;
    let mut cycle = vec![start];
    let mut at = *next.get(&start)?;
    while at != start {
        if cycle.len() > boundary.len() {
            return None;
        }
        cycle.push(at);
        at = *next.get(&at)?;
    }
    (cycle.len() == boundary.len() && cycle.len() >= 3).then_some(cycle)
}

/// Whether a counter-clockwise cycle bounds a convex region of positive area (corners
/// turning left or going straight on, once round: [`planar::is_convex`], linear).
fn is_convex_cycle(vertices: &[Vec3], cycle: &[usize], proj: &Projection) -> bool {
    let points: Vec<[Q; 2]> = cycle.iter().map(|&i| proj.apply(&vertices[i])).collect();
    planar::is_convex(&points)
}

/// Whether the path `a -> b -> c` turns left at `b` or goes straight on (never right, never
/// back).
fn turns_left_or_straight(a: &[Q; 2], b: &[Q; 2], c: &[Q; 2]) -> bool {
    match orient(a, b, c) {
        Sign::Positive => true,
        Sign::Negative => false,
        Sign::Zero => {
            let forward = (&b[0] - &a[0]) * (&c[0] - &b[0]) + (&b[1] - &a[1]) * (&c[1] - &b[1]);
            forward.is_positive()
        }
    }
}

/// Merges edge-adjacent pieces while their union is convex, in a fixed order, until no
/// merge applies.
fn merge_greedily(vertices: &[Vec3], pieces: Vec<Piece>, proj: &Projection) -> Vec<Piece> {
    let mut pieces: Vec<Option<Piece>> = pieces.into_iter().map(Some).collect();
    // Undirected edge -> the pieces that have it.
    let mut owners: BTreeMap<(usize, usize), Vec<usize>> = BTreeMap::new();
    for (id, piece) in pieces.iter().enumerate() {
        for (a, b) in piece.iter().flat_map(|p| cycle_edges(&p.cycle)) {
            owners.entry((a.min(b), a.max(b))).or_default().push(id);
        }
    }
    // Each piece's version grows when it absorbs another; a pair that failed to merge
    // fails again until one of the two changes, so it is not tried again before.
    let mut version = vec![0u64; pieces.len()];
    let mut failed: BTreeSet<(usize, u64, usize, u64)> = BTreeSet::new();
    let mut changed = true;
    while changed {
        changed = false;
        for i in 0..pieces.len() {
            'grow: loop {
                let Some(piece) = &pieces[i] else {
                    break 'grow;
                };
                let neighbours: BTreeSet<usize> = cycle_edges(&piece.cycle)
                    .iter()
                    .flat_map(|&(a, b)| owners.get(&(a.min(b), a.max(b))).into_iter().flatten())
                    .copied()
                    .filter(|&j| j != i)
                    .collect();
                for j in neighbours {
                    let (Some(p), Some(q)) = (&pieces[i], &pieces[j]) else {
                        continue;
                    };
                    let attempt = (i, version[i], j, version[j]);
                    if failed.contains(&attempt) {
                        continue;
                    }
                    let Some(cycle) = convex_union(vertices, p, q, proj) else {
                        failed.insert(attempt);
                        continue;
                    };
                    {
                        let absorbed = pieces[j].take();
                        if let (Some(absorbed), Some(p)) = (absorbed, pieces[i].as_mut()) {
                            for (a, b) in cycle_edges(&absorbed.cycle) {
                                if let Some(list) = owners.get_mut(&(a.min(b), a.max(b))) {
                                    for owner in list.iter_mut() {
                                        if *owner == j {
                                            *owner = i;
                                        }
                                    }
                                }
                            }
                            p.cycle = cycle;
                            p.sources.extend(absorbed.sources);
                        }
                        version[i] += 1;
                        changed = true;
                        continue 'grow;
                    }
                }
                break 'grow;
            }
        }
    }
    pieces.into_iter().flatten().collect()
}

/// The union of two edge-adjacent pieces as one cycle, if it is convex.
fn convex_union(vertices: &[Vec3], p: &Piece, q: &Piece, proj: &Projection) -> Option<Vec<usize>> {
    let ep = cycle_edges(&p.cycle);
    let eq = cycle_edges(&q.cycle);
    let eq_set: BTreeSet<(usize, usize)> = eq.iter().copied().collect();
    if !ep.iter().any(|&(a, b)| eq_set.contains(&(b, a))) {
        return None;
    }
    let ep_set: BTreeSet<(usize, usize)> = ep.iter().copied().collect();
    let all: Vec<(usize, usize)> = ep.into_iter().chain(eq).collect();
    let cycle = single_loop(&boundary_of(&all))?;
    // The pieces are interior-disjoint and their boundaries form one loop, so the union is
    // a simple polygon: it is convex iff no corner is reflex. A corner between two edges of
    // the same piece is a corner of that convex piece; only the corners where the boundary
    // passes from one piece to the other need the test.
    let n = cycle.len();
    let junctions: Vec<usize> = (0..n)
        .filter(|&k| {
            let (a, b, c) = (cycle[(k + n - 1) % n], cycle[k], cycle[(k + 1) % n]);
            let within =
                |set: &BTreeSet<(usize, usize)>| set.contains(&(a, b)) && set.contains(&(b, c));
            !within(&ep_set) && !within(&eq_set)
        })
        .collect();
    let point = |i: usize| proj.apply(&vertices[cycle[i % n]]);
    junctions
        .iter()
        .all(|&k| turns_left_or_straight(&point(k + n - 1), &point(k), &point(k + 1)))
        .then_some(cycle)
}

/// The face of a piece with its sort key.
fn keyed_face(
    mesh: &CheckedMesh,
    piece: &Piece,
    outward: &Vec3,
    proj: &Projection,
    centre_of_mass: &Vec3,
) -> KeyedFace {
    let face = face_of_piece(mesh, piece, outward, proj, centre_of_mass);
    let mut indices = piece.cycle.clone();
    indices.sort_unstable();
    (face.source_polygons.clone(), indices, face)
}

/// The face of a convex piece: corners without collinear points, inward normal, frame
/// and edge constraints.
fn face_of_piece(
    mesh: &CheckedMesh,
    piece: &Piece,
    outward: &Vec3,
    proj: &Projection,
    centre_of_mass: &Vec3,
) -> Face {
    let n = piece.cycle.len();
    let pts: Vec<[Q; 2]> = piece
        .cycle
        .iter()
        .map(|&i| proj.apply(&mesh.vertices[i]))
        .collect();
    let ids: Vec<usize> = (0..n)
        .filter(|&i| orient(&pts[(i + n - 1) % n], &pts[i], &pts[(i + 1) % n]) == Sign::Positive)
        .map(|i| piece.cycle[i])
        .collect();
    let corners: Vec<Vec3> = ids.iter().map(|&i| mesh.vertices[i].clone()).collect();
    let start = frame_corner(&corners, &ids, centre_of_mass);
    let normal = primitive_direction(&outward.neg());
    parametrised_face(
        corners,
        start,
        normal,
        piece.sources.iter().copied().collect(),
    )
}

/// The corner a face's frame starts at: the start of its longest edge; among equally
/// long edges, the one whose start is nearest the centre of mass, then the one whose
/// start has the smallest vertex index. Lengths and distances do not change when the
/// object is rotated or translated, and scale together, so the frame moves with the
/// object (and does not depend on where a polygon's vertex list starts).
///
/// Distances to the centre of mass are computed for the tied corners only: the centre's
/// coordinates can be far longer than the corners' (an object whose coordinates have
/// distinct long denominators), and most faces have one longest edge.
fn frame_corner(corners: &[Vec3], ids: &[usize], centre_of_mass: &Vec3) -> usize {
    let n = corners.len();
    let lengths: Vec<Q> = (0..n)
        .map(|k| corners[(k + 1) % n].sub(&corners[k]).norm_squared())
        .collect();
    let Some(longest) = lengths.iter().max() else {
        return 0;
    };
    let tied: Vec<usize> = (0..n).filter(|&k| &lengths[k] == longest).collect();
    if let [only] = tied.as_slice() {
        return *only;
    }
    let key = |k: usize| (corners[k].sub(centre_of_mass).norm_squared(), ids[k]);
    tied.into_iter().min_by_key(|&k| key(k)).unwrap_or(0)
}

/// A face from its strictly convex corners (counter-clockwise seen from outside), the
/// corner `start` its frame starts at, and its inward normal: origin = that corner,
/// `u` = the edge to the next corner, `v` = the part of the edge to the corner after that
/// orthogonal to `u` (in the face's plane, pointing into the face), one constraint per
/// edge. `u` and `v` are rational, exactly orthogonal, and move with the object under
/// rotations, translations and scalings; their lengths are [`Face::axis_lengths`].
pub fn parametrised_face(
    corners: Vec<Vec3>,
    start: usize,
    normal: Vec3,
    source_polygons: Vec<usize>,
) -> Face {
    let n = corners.len();
    let origin = corners[start % n].clone();
    let u = corners[(start + 1) % n].sub(&origin);
    let w = corners[(start + 2) % n].sub(&origin);
    let v = w.sub(&u.scale(&(w.dot(&u) / u.norm_squared())));
    let count = Q::from_int(n as i64);
    let centroid = corners
        .iter()
        .fold(Vec3::zero(), |acc, c| acc.add(c))
        .scale(&(Q::one() / count));
    let mut edges = Vec::with_capacity(n);
    for k in 0..n {
        let (c, d) = (&corners[k], &corners[(k + 1) % n]);
        // In-plane normal of the edge; the face lies on the side where w.(x - c) <= 0.
        let mut w = d.sub(c).cross(&normal);
        if w.dot(&centroid.sub(c)).is_positive() {
            w = w.neg();
        }
        edges.push(primitive_constraint(
            w.dot(&u),
            w.dot(&v),
            w.dot(&c.sub(&origin)),
        ));
    }
    Face {
        corners,
        normal,
        origin,
        u,
        v,
        edges,
        source_polygons,
    }
}

/// `ca a + cb b <= rhs` scaled by a positive factor to coprime integers.
fn primitive_constraint(ca: Q, cb: Q, rhs: Q) -> EdgeConstraint {
    let d = primitive_direction(&Vec3::new(ca.clone(), cb.clone(), rhs.clone()));
    let [ca, cb, rhs] = d.0;
    EdgeConstraint { ca, cb, rhs }
}

/// The centre of mass of the solid, from signed tetrahedra against the origin, summed as
/// integers over one common denominator (no gcd per term); the checked mesh has positive
/// volume.
fn centre_of_mass(mesh: &CheckedMesh) -> Vec3 {
    let integrals = crate::linalg::integer::FanIntegrals::of(&mesh.vertices, &mesh.polygons);
    match integrals.centre() {
        Some([x, y, z]) => Vec3::new(x, y, z),
        None => Vec3::zero(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube_quads() -> (Vec<Vec3>, Vec<Vec<usize>>) {
        let mut v = Vec::new();
        for x in 0..2 {
            for y in 0..2 {
                for z in 0..2 {
                    v.push(Vec3::from_ints(x, y, z));
                }
            }
        }
        // index = 4x + 2y + z; outward counter-clockwise quads.
        let quads = vec![
            vec![0, 1, 3, 2], // x = 0
            vec![4, 6, 7, 5], // x = 1
            vec![0, 4, 5, 1], // y = 0
            vec![2, 3, 7, 6], // y = 1
            vec![0, 2, 6, 4], // z = 0
            vec![1, 5, 7, 3], // z = 1
        ];
        (v, quads)
    }

    #[test]
    fn cube_faces_normals_and_centre() {
        let (v, quads) = cube_quads();
        let object = object_from_polygons(v, quads).unwrap();
        assert_eq!(object.faces.len(), 6);
        assert_eq!(object.faces[0].normal, Vec3::from_ints(1, 0, 0));
        assert_eq!(object.faces[5].normal, Vec3::from_ints(0, 0, -1));
        let half = Q::new(1, 2).unwrap();
        assert_eq!(
            object.centre_of_mass,
            Vec3::new(half.clone(), half.clone(), half)
        );
        assert!(object.is_convex);
        for face in &object.faces {
            assert_eq!(face.edges.len(), 4);
            for c in &face.corners {
                // Every corner satisfies all edge constraints, two of them tightly.
                let a = c.sub(&face.origin).dot(&face.u) / face.u.norm_squared();
                let b = c.sub(&face.origin).dot(&face.v) / face.v.norm_squared();
                assert_eq!(&face.point(&a, &b), c);
                let tight = face
                    .edges
                    .iter()
                    .filter(|e| {
                        let s = &e.ca * &a + &e.cb * &b;
                        assert!(s <= e.rhs);
                        s == e.rhs
                    })
                    .count();
                assert_eq!(tight, 2);
            }
        }
    }

    #[test]
    fn triangulated_cube_merges_into_six_squares() {
        let (v, quads) = cube_quads();
        let tris: Vec<Vec<usize>> = quads
            .iter()
            .flat_map(|q| vec![vec![q[0], q[1], q[2]], vec![q[0], q[2], q[3]]])
            .collect();
        let object = object_from_polygons(v, tris).unwrap();
        assert_eq!(object.faces.len(), 6);
        assert_eq!(object.faces[0].source_polygons, vec![0, 1]);
        assert!(object.faces.iter().all(|f| f.corners.len() == 4));
    }

    #[test]
    fn duplicate_vertices_are_welded() {
        let (mut v, mut quads) = cube_quads();
        // Vertex 0 given again as vertex 8, used by the z = 0 face only.
        v.push(Vec3::from_ints(0, 0, 0));
        quads[4] = vec![8, 2, 6, 4];
        let object = object_from_polygons(v, quads).unwrap();
        assert_eq!(object.vertices.len(), 8);
        assert_eq!(object.faces.len(), 6);
    }

    #[test]
    fn region_with_a_hole_splits_into_convex_pieces() {
        // One planar region with a hole: the 3x3 square minus its middle unit square, as
        // 8 unit squares (counter-clockwise about +z). It must split into convex pieces
        // (fewer than 8, at least 4) of total vector area 2 * 8.
        let mut v = Vec::new();
        for y in 0..4 {
            for x in 0..4 {
                v.push(Vec3::from_ints(x, y, 0));
            }
        }
        let id = |x: usize, y: usize| 4 * y + x;
        let mut polygons = Vec::new();
        for y in 0..3 {
            for x in 0..3 {
                if (x, y) != (1, 1) {
                    polygons.push(vec![id(x, y), id(x + 1, y), id(x + 1, y + 1), id(x, y + 1)]);
                }
            }
        }
        let normals: Vec<Vec3> = polygons
            .iter()
            .map(|p| topology::newell_normal(&v, p))
            .collect();
        let n = polygons.len();
        let mesh = CheckedMesh {
            vertices: v,
            polygons,
            origins: vec![Origin::Memory; n],
            normals,
            volume6: Q::one(),
        };
        let group: Vec<usize> = (0..n).collect();
        let faces = faces_of_region(&mesh, &group, &Vec3::zero()).unwrap();
        assert!(faces.len() >= 4 && faces.len() < 8, "{}", faces.len());
        let mut area = Q::zero();
        for (_, _, face) in &faces {
            let c = &face.corners;
            for w in 1..c.len() - 1 {
                area += c[w].sub(&c[0]).cross(&c[w + 1].sub(&c[0])).z().clone();
            }
            let proj = Projection::along(&Vec3::from_ints(0, 0, 1));
            let pts: Vec<[Q; 2]> = c.iter().map(|p| proj.apply(p)).collect();
            for i in 0..pts.len() {
                for w in &pts {
                    assert_ne!(
                        orient(&pts[i], &pts[(i + 1) % pts.len()], w),
                        Sign::Negative
                    );
                }
            }
        }
        assert_eq!(area, Q::from_int(16));
    }

    #[test]
    fn primitive_direction_scales_to_coprime_integers() {
        let v = Vec3::new(Q::new(1, 2).unwrap(), Q::new(-3, 4).unwrap(), Q::zero());
        assert_eq!(primitive_direction(&v), Vec3::from_ints(2, -3, 0));
    }
}
