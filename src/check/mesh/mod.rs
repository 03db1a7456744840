//! The checker's own small, strict mesh readers (OFF, OBJ, ASCII and binary STL, ASCII and
//! binary PLY), independent of the planner's, and the whole-mesh facts the checker needs:
//! every polygon proper (distinct vertices, planar, non-zero area, simple), closed,
//! consistently oriented and connected, embedded (no two polygons meeting except in
//! shared vertices and edges, [`embedded`]), the orientation sign, the centre of mass,
//! convexity. Equal points are one vertex, as in the planner's reader. The format is the one the proof declares, never guessed from the file name;
//! each reader refuses content it does not understand (trailing data, unknown statements),
//! so that the same bytes cannot be read as two different solids.

mod embedded;
mod obj;
mod off;
mod ply;
mod polygon;
mod stl;

use super::vector::{self, V};
use crate::num::Q;
use crate::proof::types::{MeshFormat, MAX_STRING_CHARS};
use num_bigint::BigInt;
use num_traits::{One, Zero};
use std::collections::BTreeMap;

/// Vertices and polygons (vertex indices) in file order.
#[derive(Debug)]
pub struct Mesh {
    pub vertices: Vec<V>,
    pub polygons: Vec<Vec<usize>>,
}

/// Parses an object file in the declared format.
pub fn parse(format: MeshFormat, bytes: &[u8]) -> Result<Mesh, String> {
    let mesh = match format {
        MeshFormat::Off => off::parse(text(bytes)?)?,
        MeshFormat::Obj => obj::parse(text(bytes)?)?,
        MeshFormat::Stl => {
            let triangles = stl::parse(bytes)?;
            Mesh {
                polygons: (0..triangles.len())
                    .map(|t| vec![3 * t, 3 * t + 1, 3 * t + 2])
                    .collect(),
                vertices: triangles.into_iter().flatten().collect(),
            }
        }
        MeshFormat::Ply => ply::parse(bytes)?,
    };
    if mesh.polygons.is_empty() {
        return Err(format!("the {format} file has no polygons"));
    }
    for (k, polygon) in mesh.polygons.iter().enumerate() {
        if polygon.len() < 3 || polygon.iter().any(|&i| i >= mesh.vertices.len()) {
            return Err(format!(
                "polygon {k}: fewer than 3 vertices or an index out of range"
            ));
        }
    }
    Ok(weld(mesh))
}

fn text(bytes: &[u8]) -> Result<&str, String> {
    std::str::from_utf8(bytes).map_err(|e| {
        let line = 1 + bytes[..e.valid_up_to()]
            .iter()
            .filter(|&&b| b == b'\n')
            .count();
        format!("line {line}: not UTF-8 text")
    })
}

/// An exact number token (at most [`MAX_STRING_CHARS`] characters).
fn number(token: &str, line: usize) -> Result<Q, String> {
    if token.len() > MAX_STRING_CHARS {
        return Err(format!(
            "line {line}: a number of {} characters; the limit is {MAX_STRING_CHARS}",
            token.len()
        ));
    }
    token.parse::<Q>().map_err(|e| format!("line {line}: {e}"))
}

/// Exactly three coordinates.
fn point(tokens: &[&str], line: usize) -> Result<V, String> {
    match tokens {
        [x, y, z] => Ok([number(x, line)?, number(y, line)?, number(z, line)?]),
        _ => Err(format!(
            "line {line}: expected three coordinates, found {} tokens",
            tokens.len()
        )),
    }
}

/// The tokens of a line before any `#` comment.
fn tokens(line: &str) -> Vec<&str> {
    line.split('#')
        .next()
        .unwrap_or("")
        .split_whitespace()
        .collect()
}

/// Equal points made one vertex (the first used), and vertices no polygon uses dropped, as
/// the planner's reader does: both then see the same edges, corners and convexity.
fn weld(mesh: Mesh) -> Mesh {
    let mut index: BTreeMap<&V, usize> = BTreeMap::new();
    let mut vertices = Vec::new();
    let polygons = mesh
        .polygons
        .iter()
        .map(|polygon| {
            polygon
                .iter()
                .map(|&i| {
                    let next = vertices.len();
                    let id = *index.entry(&mesh.vertices[i]).or_insert(next);
                    if id == next {
                        vertices.push(mesh.vertices[i].clone());
                    }
                    id
                })
                .collect()
        })
        .collect();
    Mesh { vertices, polygons }
}

impl Mesh {
    /// The polygon's corners.
    pub fn corners(&self, polygon: usize) -> Vec<&V> {
        self.polygons[polygon]
            .iter()
            .map(|&i| &self.vertices[i])
            .collect()
    }

    /// Twice the polygon's vector area (Newell), along its winding's right-hand normal.
    pub fn area_vector(&self, polygon: usize) -> V {
        area_vector(&self.corners(polygon))
    }

    /// Every edge is used exactly once in each direction: the mesh is closed and its
    /// polygons are consistently oriented.
    pub fn closed_and_oriented(&self) -> Result<(), String> {
        let mut edges: Vec<(usize, usize)> = Vec::new();
        for polygon in &self.polygons {
            for k in 0..polygon.len() {
                edges.push((polygon[k], polygon[(k + 1) % polygon.len()]));
            }
        }
        edges.sort_unstable();
        for pair in edges.windows(2) {
            if pair[0] == pair[1] {
                return Err(format!(
                    "mesh edge {}-{} is used twice in the same direction",
                    pair[0].0, pair[0].1
                ));
            }
        }
        for &(a, b) in &edges {
            if a == b || edges.binary_search(&(b, a)).is_err() {
                return Err(format!(
                    "mesh edge {a}-{b} has no opposite edge: not closed"
                ));
            }
        }
        Ok(())
    }

    /// The polygons form one piece: every polygon is reached from the first through shared
    /// edges. (One winding sign for several pieces is not enough: an inside-out second piece
    /// would turn its outward normals into "inward" ones, so a mesh of several is refused.)
    pub fn connected(&self) -> Result<(), String> {
        let mut edges: Vec<((usize, usize), usize)> = Vec::new();
        for (p, polygon) in self.polygons.iter().enumerate() {
            for k in 0..polygon.len() {
                let (a, b) = (polygon[k], polygon[(k + 1) % polygon.len()]);
                edges.push(((a.min(b), a.max(b)), p));
            }
        }
        edges.sort_unstable();
        let mut parent: Vec<usize> = (0..self.polygons.len()).collect();
        fn root(parent: &mut [usize], mut x: usize) -> usize {
            while parent[x] != x {
                parent[x] = parent[parent[x]];
                x = parent[x];
            }
            x
        }
        for pair in edges.windows(2) {
            if pair[0].0 == pair[1].0 {
                let (a, b) = (root(&mut parent, pair[0].1), root(&mut parent, pair[1].1));
                parent[a.max(b)] = a.min(b);
            }
        }
        let pieces = (0..parent.len())
            .filter(|&p| root(&mut parent, p) == p)
            .count();
        if pieces == 1 {
            Ok(())
        } else {
            Err(format!(
                "the mesh has {pieces} connected components (polygons joined by shared \
                 edges); the object must be one closed connected surface"
            ))
        }
    }

    /// The solid's volume and first moment over fan tetrahedra, summed as integers
    /// ([`Mass`]). With `L p = c_p P_p` ([`crate::num::CommonPoints`]: `P_p` of the point's
    /// own size), a tetrahedron's `det(L p_0, L p_a, L p_b)` is `det(P_0, P_a, P_b)` times
    /// the three cofactors, and the moment `sum_t det_t (L p_0 + L p_a + L p_b)` is
    /// `sum_p (L p) W_p` with `W_p` the sum of `det_t` over the tetrahedra at p: one long
    /// product per vertex, not per tetrahedron.
    pub fn mass(&self) -> Mass {
        let points = crate::num::points_over_common_denominator(
            self.vertices.iter().map(|v| [&v[0], &v[1], &v[2]]),
        );
        let (small, cofactor) = (&points.small, &points.cofactor);
        let mut volume = BigInt::zero();
        let mut weight = vec![BigInt::zero(); self.vertices.len()];
        for polygon in &self.polygons {
            let p0 = polygon[0];
            for w in polygon[1..].windows(2) {
                let (a, b) = (w[0], w[1]);
                let mut d = det3(
                    small[p0].each_ref(),
                    small[a].each_ref(),
                    small[b].each_ref(),
                );
                for c in [&cofactor[p0], &cofactor[a], &cofactor[b]] {
                    if !c.is_one() {
                        d *= c;
                    }
                }
                for v in [p0, a, b] {
                    weight[v] += &d;
                }
                volume += d;
            }
        }
        let mut moment: [BigInt; 3] = Default::default();
        for (v, w) in weight.iter().enumerate() {
            if w.is_zero() {
                continue;
            }
            let scaled = if cofactor[v].is_one() {
                w.clone()
            } else {
                w * &cofactor[v]
            };
            for k in 0..3 {
                moment[k] += &small[v][k] * &scaled;
            }
        }
        Mass {
            volume,
            moment,
            common: points.common,
        }
    }

    /// +1 when polygons wind counter-clockwise seen from outside (positive volume), -1 when
    /// clockwise; an error for zero volume.
    pub fn orientation(&self) -> Result<Q, String> {
        self.mass().orientation()
    }

    /// The solid's centre of mass (exact, from signed tetrahedron volumes).
    pub fn centre_of_mass(&self) -> Option<V> {
        self.mass().centre()
    }

    /// Every vertex lies on the inner side of (or on) every polygon's plane; `sigma` is
    /// [`Mesh::orientation`].
    pub fn is_convex(&self, sigma: &Q) -> bool {
        (0..self.polygons.len()).all(|p| {
            let inward = vector::scale(&self.area_vector(p), &-sigma);
            let base = self.corners(p)[0];
            self.vertices
                .iter()
                .all(|x| !vector::dot(&vector::sub(x, base), &inward).is_negative())
        })
    }
}

/// det(a, b, c) of integer vectors.
fn det3(a: [&BigInt; 3], b: [&BigInt; 3], c: [&BigInt; 3]) -> BigInt {
    a[0] * (b[1] * c[2] - b[2] * c[1])
        + a[1] * (b[2] * c[0] - b[0] * c[2])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// The solid's volume and first moment with every vertex written over the common
/// denominator `L` of all coordinates (integer vertices P = L x): `volume` is
/// `sum det(P_0, P_a, P_b)` over the fan tetrahedra (six times the signed volume times
/// `L^3`), `moment` is `sum det(P_0, P_a, P_b) (P_0 + P_a + P_b)` (24 times the first
/// moment times `L^4`). The centre of mass is `moment / (4 L volume)`. Integer sums: no
/// gcd while summing, where a rational sum reduces every partial sum.
pub struct Mass {
    pub volume: BigInt,
    pub moment: [BigInt; 3],
    pub common: BigInt,
}

impl Mass {
    /// +1 for a positive volume (polygons counter-clockwise seen from outside), -1 for a
    /// negative one; an error for zero volume.
    pub fn orientation(&self) -> Result<Q, String> {
        match self.volume.sign() {
            num_bigint::Sign::NoSign => Err("the mesh encloses zero volume".to_string()),
            num_bigint::Sign::Plus => Ok(Q::one()),
            num_bigint::Sign::Minus => Ok(-Q::one()),
        }
    }

    /// `4 L volume`, the centre's common denominator (zero for zero volume).
    fn denominator(&self) -> BigInt {
        &self.volume * &self.common * BigInt::from(4)
    }

    /// Whether `c` is the centre of mass, by cross-multiplying (no reduction).
    pub fn centre_is(&self, c: &V) -> bool {
        let d = self.denominator();
        !d.is_zero() && (0..3).all(|k| &self.moment[k] * c[k].denom() == c[k].numer() * &d)
    }

    /// The centre of mass in lowest terms, `None` for zero volume.
    pub fn centre(&self) -> Option<V> {
        let d = self.denominator();
        if d.is_zero() {
            return None;
        }
        let [x, y, z] = self.moment.clone().map(|m| Q::from_bigints(m, d.clone()));
        Some([x?, y?, z?])
    }

    /// The centre for a message: in lowest terms if its numbers have at most 2^17 bits
    /// (about 40,000 digits; the gcd of bigger ones costs seconds), else its size.
    pub fn show_centre(&self) -> String {
        let big = |x: &BigInt| x.bits() > 1 << 17;
        if big(&self.denominator()) || self.moment.iter().any(big) {
            return format!(
                "a point whose coordinates have a common denominator of {} bits (unreduced)",
                self.denominator().bits()
            );
        }
        self.centre()
            .as_ref()
            .map_or("undefined".into(), vector::show)
    }
}

/// Twice the vector area of a closed polygon (Newell's formula, exact).
pub fn area_vector(corners: &[&V]) -> V {
    let mut sum = vector::zero();
    for k in 0..corners.len() {
        let next = corners[(k + 1) % corners.len()];
        sum = vector::add(&sum, &vector::cross(corners[k], next));
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    const TETRA: &str = "OFF\n4 4 6\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n\
                         3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";

    #[test]
    fn tetrahedron_is_closed_outward_and_centred() {
        let mesh = parse(MeshFormat::Off, TETRA.as_bytes()).unwrap();
        mesh.closed_and_oriented().unwrap();
        mesh.connected().unwrap();
        assert_eq!(mesh.orientation().unwrap(), Q::one());
        assert_eq!(mesh.centre_of_mass().unwrap(), vector::zero());
        assert!(mesh.is_convex(&Q::one()));
    }

    #[test]
    fn formats_agree_on_the_same_solid() {
        let obj =
            "v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nf 1 2 3\nf 1 4 2\nf 1/1 3 4\nf -3 -1 -2\n";
        let a = parse(MeshFormat::Obj, obj.as_bytes()).unwrap();
        let b = parse(MeshFormat::Off, TETRA.as_bytes()).unwrap();
        assert_eq!(a.vertices, b.vertices);
        assert_eq!(a.polygons, b.polygons);
    }

    #[test]
    fn an_open_mesh_is_refused() {
        let open = "OFF\n4 3 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n";
        let mesh = parse(MeshFormat::Off, open.as_bytes()).unwrap();
        assert!(mesh.closed_and_oriented().is_err());
    }

    /// The tetrahedron and a copy moved by (10, 0, 0), its winding reversed or not.
    fn two_tetrahedra(inside_out: bool) -> String {
        let mut text = String::from("OFF\n8 8 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n");
        text.push_str("11 1 1\n11 -1 -1\n9 1 -1\n9 -1 1\n");
        text.push_str("3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n");
        let second = if inside_out {
            "3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n"
        } else {
            "3 4 5 6\n3 4 7 5\n3 4 6 7\n3 5 7 6\n"
        };
        text + second
    }

    #[test]
    fn a_mesh_of_two_pieces_is_refused_whatever_their_windings() {
        for inside_out in [false, true] {
            let mesh = parse(MeshFormat::Off, two_tetrahedra(inside_out).as_bytes()).unwrap();
            // Closed and consistently oriented edge by edge: only connectedness refuses it.
            mesh.closed_and_oriented().unwrap();
            let err = mesh.connected().unwrap_err();
            assert!(
                err.starts_with("the mesh has 2 connected components"),
                "{err}"
            );
        }
    }

    #[test]
    fn pieces_touching_at_a_vertex_are_two_components() {
        // The second tetrahedron moved by (2, 2, 2): it touches the first at (1, 1, 1)
        // only, and shares that vertex (index 0) but no edge.
        let text = "OFF\n7 8 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n\
                    3 1 1\n1 3 1\n1 1 3\n\
                    3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n\
                    3 0 5 4\n3 0 4 6\n3 0 6 5\n3 4 5 6\n";
        let mesh = parse(MeshFormat::Off, text.as_bytes()).unwrap();
        let err = mesh.connected().unwrap_err();
        assert!(
            err.starts_with("the mesh has 2 connected components"),
            "{err}"
        );
    }
}
