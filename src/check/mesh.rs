//! The checker's own small mesh reader (OFF, OBJ, ASCII and binary STL), independent of the
//! planner's, and the whole-mesh facts the checker needs: closed and consistently oriented,
//! the orientation sign, the centre of mass, convexity.

use super::vector::{self, V};
use crate::num::Q;
use std::collections::BTreeMap;

/// Vertices and polygons (vertex indices) in file order.
pub struct Mesh {
    pub vertices: Vec<V>,
    pub polygons: Vec<Vec<usize>>,
}

/// Parses an object file; `name` (its path) picks the format by extension.
pub fn parse(name: &str, bytes: &[u8]) -> Result<Mesh, String> {
    let lower = name.to_ascii_lowercase();
    let mesh = if lower.ends_with(".off") {
        parse_off(text(bytes)?)?
    } else if lower.ends_with(".obj") {
        parse_obj(text(bytes)?)?
    } else if lower.ends_with(".stl") {
        parse_stl(bytes)?
    } else {
        return Err(format!(
            "{name}: unknown mesh format (expected .off, .obj or .stl)"
        ));
    };
    for (k, polygon) in mesh.polygons.iter().enumerate() {
        if polygon.len() < 3 || polygon.iter().any(|&i| i >= mesh.vertices.len()) {
            return Err(format!(
                "polygon {k}: fewer than 3 vertices or an index out of range"
            ));
        }
    }
    Ok(mesh)
}

fn text(bytes: &[u8]) -> Result<&str, String> {
    std::str::from_utf8(bytes).map_err(|_| "object file is not UTF-8 text".to_string())
}

fn number(token: &str, line: usize) -> Result<Q, String> {
    token.parse::<Q>().map_err(|e| format!("line {line}: {e}"))
}

fn point(tokens: &[&str], line: usize) -> Result<V, String> {
    match tokens {
        [x, y, z, ..] => Ok([number(x, line)?, number(y, line)?, number(z, line)?]),
        _ => Err(format!("line {line}: expected three coordinates")),
    }
}

fn parse_off(source: &str) -> Result<Mesh, String> {
    let mut tokens = Vec::new();
    for (k, line) in source.lines().enumerate() {
        let content = line.split('#').next().unwrap_or("");
        tokens.extend(content.split_whitespace().map(|t| (t, k + 1)));
    }
    let mut it = tokens.into_iter();
    match it.next() {
        Some(("OFF", _)) => {}
        _ => return Err("line 1: expected OFF".to_string()),
    }
    let mut count = |what: &str| -> Result<(usize, usize), String> {
        let (t, line) = it
            .next()
            .ok_or(format!("unexpected end of file reading {what}"))?;
        t.parse::<usize>()
            .map(|n| (n, line))
            .map_err(|_| format!("line {line}: bad {what} '{t}'"))
    };
    let (nv, _) = count("vertex count")?;
    let (nf, _) = count("face count")?;
    count("edge count")?;
    let mut vertices = Vec::new();
    for _ in 0..nv {
        let mut c = Vec::new();
        for _ in 0..3 {
            let (t, line) = it.next().ok_or("unexpected end of file in a vertex")?;
            c.push(number(t, line)?);
        }
        let [x, y, z]: [Q; 3] = c.try_into().map_err(|_| "vertex arity".to_string())?;
        vertices.push([x, y, z]);
    }
    // Faces are one per line; read them by line to skip optional colours.
    let rest: Vec<(&str, usize)> = it.collect();
    let mut polygons = Vec::new();
    let mut at = 0;
    for _ in 0..nf {
        let &(t, line) = rest.get(at).ok_or("unexpected end of file in a face")?;
        let n: usize = t
            .parse()
            .map_err(|_| format!("line {line}: bad face size '{t}'"))?;
        let mut polygon = Vec::new();
        for j in 0..n {
            let &(t, l) = rest
                .get(at + 1 + j)
                .ok_or("unexpected end of file in a face")?;
            polygon.push(
                t.parse()
                    .map_err(|_| format!("line {l}: bad index '{t}'"))?,
            );
        }
        at += 1 + n;
        while rest.get(at).is_some_and(|&(_, l)| l == line) {
            at += 1;
        }
        polygons.push(polygon);
    }
    Ok(Mesh { vertices, polygons })
}

fn parse_obj(source: &str) -> Result<Mesh, String> {
    let mut vertices = Vec::new();
    let mut polygons = Vec::new();
    for (k, line) in source.lines().enumerate() {
        let tokens: Vec<&str> = line
            .split('#')
            .next()
            .unwrap_or("")
            .split_whitespace()
            .collect();
        match tokens.split_first() {
            Some((&"v", rest)) => vertices.push(point(rest, k + 1)?),
            Some((&"f", rest)) => {
                let mut polygon = Vec::new();
                for t in rest {
                    let first = t.split('/').next().unwrap_or("");
                    let i: i64 = first
                        .parse()
                        .map_err(|_| format!("line {}: bad index '{t}'", k + 1))?;
                    let n = vertices.len() as i64;
                    let index = if i > 0 { i - 1 } else { n + i };
                    if i == 0 || index < 0 {
                        return Err(format!("line {}: index {i} out of range", k + 1));
                    }
                    polygon.push(index as usize);
                }
                polygons.push(polygon);
            }
            _ => {}
        }
    }
    Ok(Mesh { vertices, polygons })
}

fn parse_stl(bytes: &[u8]) -> Result<Mesh, String> {
    let binary_size = bytes
        .get(80..84)
        .map(|c| 84 + 50 * u32::from_le_bytes([c[0], c[1], c[2], c[3]]) as usize);
    let triangles = if !bytes.starts_with(b"solid") || binary_size == Some(bytes.len()) {
        stl_binary(bytes)?
    } else {
        stl_ascii(text(bytes)?)?
    };
    let mut index: BTreeMap<V, usize> = BTreeMap::new();
    let mut vertices = Vec::new();
    let mut polygons = Vec::new();
    for triangle in triangles {
        let mut polygon = Vec::new();
        for p in triangle {
            let next = vertices.len();
            let i = *index.entry(p.clone()).or_insert(next);
            if i == next {
                vertices.push(p);
            }
            polygon.push(i);
        }
        polygons.push(polygon);
    }
    Ok(Mesh { vertices, polygons })
}

fn stl_binary(bytes: &[u8]) -> Result<Vec<[V; 3]>, String> {
    let n = bytes
        .get(80..84)
        .ok_or("binary STL shorter than its header")?;
    let n = u32::from_le_bytes([n[0], n[1], n[2], n[3]]) as usize;
    if bytes.len() != 84 + 50 * n {
        return Err(format!(
            "binary STL: {n} triangles need {} bytes",
            84 + 50 * n
        ));
    }
    let float = |at: usize| {
        let b = &bytes[at..at + 4];
        let x = f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        Q::from_f64_exact(f64::from(x)).ok_or(format!("binary STL: non-finite number at byte {at}"))
    };
    let mut triangles = Vec::new();
    for t in 0..n {
        let base = 84 + 50 * t + 12;
        let mut tri = Vec::new();
        for k in 0..3 {
            let at = base + 12 * k;
            tri.push([float(at)?, float(at + 4)?, float(at + 8)?]);
        }
        let [a, b, c]: [V; 3] = tri.try_into().map_err(|_| "triangle arity".to_string())?;
        triangles.push([a, b, c]);
    }
    Ok(triangles)
}

fn stl_ascii(source: &str) -> Result<Vec<[V; 3]>, String> {
    let mut triangles = Vec::new();
    let mut current = Vec::new();
    for (k, line) in source.lines().enumerate() {
        let tokens: Vec<&str> = line.split_whitespace().collect();
        match tokens.split_first() {
            Some((&"vertex", rest)) => current.push(point(rest, k + 1)?),
            Some((&"endfacet", _)) => {
                let tri: [V; 3] = std::mem::take(&mut current)
                    .try_into()
                    .map_err(|_| format!("line {}: a facet needs 3 vertices", k + 1))?;
                triangles.push(tri);
            }
            _ => {}
        }
    }
    Ok(triangles)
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

    /// Six times the signed volume and its first moment, summed over fan tetrahedra.
    fn volume_and_moment(&self) -> (Q, V) {
        let mut volume = Q::zero();
        let mut moment = vector::zero();
        for polygon in 0..self.polygons.len() {
            let c = self.corners(polygon);
            for k in 1..c.len() - 1 {
                let d = vector::det(c[0], c[k], c[k + 1]);
                let sum = vector::add(&vector::add(c[0], c[k]), c[k + 1]);
                moment = vector::add(&moment, &vector::scale(&sum, &d));
                volume += d;
            }
        }
        (volume, moment)
    }

    /// +1 when polygons wind counter-clockwise seen from outside (positive volume), -1 when
    /// clockwise; an error for zero volume.
    pub fn orientation(&self) -> Result<Q, String> {
        let (volume, _) = self.volume_and_moment();
        if volume.is_zero() {
            return Err("the mesh encloses zero volume".to_string());
        }
        Ok(if volume.is_positive() {
            Q::one()
        } else {
            -Q::one()
        })
    }

    /// The solid's centre of mass (exact, from signed tetrahedron volumes).
    pub fn centre_of_mass(&self) -> Option<V> {
        let (volume, moment) = self.volume_and_moment();
        let k = (volume * Q::from_int(4)).recip()?;
        Some(vector::scale(&moment, &k))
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
        let mesh = parse("t.off", TETRA.as_bytes()).unwrap();
        mesh.closed_and_oriented().unwrap();
        assert_eq!(mesh.orientation().unwrap(), Q::one());
        assert_eq!(mesh.centre_of_mass().unwrap(), vector::zero());
        assert!(mesh.is_convex(&Q::one()));
    }

    #[test]
    fn formats_agree_on_the_same_solid() {
        let obj =
            "v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\nf 1 2 3\nf 1 4 2\nf 1/1 3 4\nf -3 -1 -2\n";
        let a = parse("t.obj", obj.as_bytes()).unwrap();
        let b = parse("t.off", TETRA.as_bytes()).unwrap();
        assert_eq!(a.vertices, b.vertices);
        assert_eq!(a.polygons, b.polygons);
    }

    #[test]
    fn an_open_mesh_is_refused() {
        let open = "OFF\n4 3 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n";
        let mesh = parse("t.off", open.as_bytes()).unwrap();
        assert!(mesh.closed_and_oriented().is_err());
    }
}
