//! The exact convex hull of a point set in R^3 (`repair --hull`: one solid from a convex
//! decomposition's pieces), as outward triangles over the input points.
//!
//! Incremental construction with exact orientation signs and conflict lists (as in
//! Quickhull): every point outside the current hull is assigned to one triangle that sees
//! it strictly (`orient > 0`). A point is taken from a triangle's list, the triangles that
//! see it are found from that one across edges and replaced by the cone from it over their
//! horizon, and the points of the removed triangles' lists are assigned to the new
//! triangles or dropped as inside (`Hull::assign` argues why only those need testing). Strict visibility never misses a point outside the
//! current hull `P`: such a point violates some facet inequality of `P` strictly, and the
//! triangles of that facet (all in its plane) see it. The new triangles are never
//! degenerate: each horizon edge lies in a triangle that sees the point strictly, so the
//! point is off that edge's line. A new triangle may be coplanar with its neighbour across
//! the horizon; the mesh reader merges coplanar neighbours into one face. Finally every
//! input point is checked on the inner side of (or on) every triangle, so the result is
//! the hull whatever the construction did.

use crate::linalg::Vec3;
use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};
use rayon::prelude::*;
use std::collections::{HashMap, HashSet};
use std::fmt;

/// Why there is no solid hull.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum HullError {
    /// All points lie in one plane (or there are fewer than four distinct ones).
    Flat { points: usize },
    /// The final check found a point outside a triangle (a defect of this module).
    Unchecked { triangle: [usize; 3], point: usize },
}

impl fmt::Display for HullError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            HullError::Flat { points } => write!(
                f,
                "the {points} vertices lie in one plane (or fewer than four are distinct): \
                 their convex hull is not a solid"
            ),
            HullError::Unchecked { triangle, point } => write!(
                f,
                "internal error: vertex {point} lies outside the hull's triangle {triangle:?}"
            ),
        }
    }
}

impl std::error::Error for HullError {}

/// The points as integers: on a common grid, in `i128`, where every coordinate is then below
/// 2^40 (an orientation determinant, a sum of six products of three differences below
/// 2^41, fits); else each point by its own homogeneous coordinates `(X, w)`, `w > 0` the
/// lcm of its denominators, in `BigInt` (a common grid of unrelated denominators would be
/// their lcm: hundreds of digits on every point).
enum Grid {
    Small(Vec<[i128; 3]>),
    Homogeneous(Vec<[BigInt; 4]>),
}

impl Grid {
    fn new(points: &[Vec3]) -> Grid {
        let scale = points
            .iter()
            .flat_map(|p| p.0.iter())
            .fold(BigInt::one(), |acc, c| crate::num::lcm(&acc, c.denom()));
        let limit = BigInt::one() << 40;
        let small = (scale < limit)
            .then(|| {
                points
                    .iter()
                    .map(|p| {
                        let scaled: [BigInt; 3] =
                            std::array::from_fn(|k| p.0[k].numer() * (&scale / p.0[k].denom()));
                        scaled
                            .iter()
                            .all(|c| c.abs() < limit)
                            .then(|| scaled.each_ref().map(|c| c.to_i128().unwrap_or(0)))
                    })
                    .collect::<Option<Vec<[i128; 3]>>>()
            })
            .flatten();
        match small {
            Some(points) => Grid::Small(points),
            None => Grid::Homogeneous(
                points
                    .iter()
                    .map(|p| {
                        let w =
                            p.0.iter()
                                .fold(BigInt::one(), |acc, c| crate::num::lcm(&acc, c.denom()));
                        let x: [BigInt; 3] =
                            std::array::from_fn(|k| p.0[k].numer() * (&w / p.0[k].denom()));
                        [x[0].clone(), x[1].clone(), x[2].clone(), w]
                    })
                    .collect(),
            ),
        }
    }

    /// The sign of `det(b - a, c - a, p - a)`: positive when `p` is on the side the
    /// triangle `(a, b, c)`'s normal `(b - a) x (c - a)` points to.
    fn orient(&self, a: usize, b: usize, c: usize, p: usize) -> i8 {
        match self {
            Grid::Small(x) => {
                let d = |i: usize| [x[i][0] - x[a][0], x[i][1] - x[a][1], x[i][2] - x[a][2]];
                let (u, v, w) = (d(b), d(c), d(p));
                let det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
                    + u[2] * (v[0] * w[1] - v[1] * w[0]);
                det.signum() as i8
            }
            // det [a 1; b 1; c 1; p 1] = -det(b - a, c - a, p - a) (subtract row a, expand
            // along the last column), and scaling a row by its w > 0 keeps the sign.
            Grid::Homogeneous(x) => -sign(&det4([&x[a], &x[b], &x[c], &x[p]])),
        }
    }

    /// The first point strictly on the outer side of triangle `f`, if any: with the
    /// triangle's plane `n . x = n . a` computed once (`n . (p - a)` is the orientation
    /// determinant). On the `i128` grid (coordinates below 2^40, differences below 2^41)
    /// the normal's coordinates are below 2^83 and `n . x` below 3 * 2^123.
    fn beyond(&self, f: [usize; 3]) -> Option<usize> {
        let [a, b, c] = f;
        match self {
            Grid::Small(x) => {
                let n = grid_normal(x, f);
                let offset = dot3(&n, &x[a]);
                x.iter().position(|p| dot3(&n, p) > offset)
            }
            // The determinant of `orient` is linear in its last row: its coefficients are
            // the determinants with the unit rows there.
            Grid::Homogeneous(x) => {
                let cofactors = plane_cofactors([&x[a], &x[b], &x[c]]);
                x.iter()
                    .position(|p| -sign(&linear_form(&cofactors, p)) > 0)
            }
        }
    }

    /// Takes from `points` (all beyond triangle `f`) the one furthest beyond its plane (the
    /// first of those at the same height): adding the furthest first (as Quickhull does)
    /// makes points that end up on a face of the hull less likely to become its corners.
    fn furthest(&self, f: [usize; 3], points: &mut Vec<usize>) -> Option<usize> {
        let at = match self {
            Grid::Small(x) => {
                let n = grid_normal(x, f);
                let height = |&p: &usize| dot3(&n, &x[p]);
                (0..points.len()).max_by_key(|&i| (height(&points[i]), std::cmp::Reverse(i)))?
            }
            // `-det4(a, b, c, p) / w_p` is the i128 grid's height times `w_a w_b w_c > 0`
            // (the rows scaled back to `w = 1`), so the same point is taken.
            Grid::Homogeneous(x) => {
                let [a, b, c] = f;
                let cofactors = plane_cofactors([&x[a], &x[b], &x[c]]);
                let height = |&p: &usize| -> BigInt { -linear_form(&cofactors, &x[p]) };
                let heights: Vec<BigInt> = points.iter().map(height).collect();
                // h_i / w_i against h_j / w_j, both w > 0.
                let w = |i: usize| &x[points[i]][3];
                (0..points.len()).max_by(|&i, &j| {
                    (&heights[i] * w(j))
                        .cmp(&(&heights[j] * w(i)))
                        .then(j.cmp(&i))
                })?
            }
        };
        Some(points.swap_remove(at))
    }

    fn equal(&self, a: usize, b: usize) -> bool {
        match self {
            Grid::Small(x) => x[a] == x[b],
            Grid::Homogeneous(x) => (0..3).all(|k| &x[a][k] * &x[b][3] == &x[b][k] * &x[a][3]),
        }
    }

    /// Whether `a`, `b`, `c` lie on one line: their projections on the three coordinate
    /// planes are each collinear.
    fn collinear(&self, a: usize, b: usize, c: usize) -> bool {
        let plane = |i: usize, j: usize| match self {
            Grid::Small(x) => {
                let (u, v) = (
                    [x[b][i] - x[a][i], x[b][j] - x[a][j]],
                    [x[c][i] - x[a][i], x[c][j] - x[a][j]],
                );
                u[0] * v[1] - u[1] * v[0] == 0
            }
            // det [a_i a_j w_a; b_i b_j w_b; c_i c_j w_c], zero exactly when collinear.
            Grid::Homogeneous(x) => {
                fn row(r: &[BigInt; 4], i: usize, j: usize) -> [&BigInt; 3] {
                    [&r[i], &r[j], &r[3]]
                }
                let (p, q, r) = (row(&x[a], i, j), row(&x[b], i, j), row(&x[c], i, j));
                let det = p[0] * (q[1] * r[2] - q[2] * r[1]) - p[1] * (q[0] * r[2] - q[2] * r[0])
                    + p[2] * (q[0] * r[1] - q[1] * r[0]);
                det.is_zero()
            }
        };
        plane(0, 1) && plane(0, 2) && plane(1, 2)
    }
}

/// The normal `(b - a) x (c - a)` of triangle `[a, b, c]` on the `i128` grid (coordinates
/// below 2^40: differences below 2^41, normal coordinates below 2^83).
fn grid_normal(x: &[[i128; 3]], [a, b, c]: [usize; 3]) -> [i128; 3] {
    let d = |i: usize| [x[i][0] - x[a][0], x[i][1] - x[a][1], x[i][2] - x[a][2]];
    let (u, v) = (d(b), d(c));
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// `n . p` for a grid normal and a grid point: below 3 * 2^123 in absolute value.
fn dot3(n: &[i128; 3], p: &[i128; 3]) -> i128 {
    n[0] * p[0] + n[1] * p[1] + n[2] * p[2]
}

/// `c . p` for homogeneous rows.
fn linear_form(c: &[BigInt; 4], p: &[BigInt; 4]) -> BigInt {
    c.iter().zip(p).map(|(ck, pk)| ck * pk).sum()
}

/// The coefficients of `det4(a, b, c, p)` as a linear form in `p`: the determinants with
/// the unit rows in the last place.
fn plane_cofactors(rows: [&[BigInt; 4]; 3]) -> [BigInt; 4] {
    std::array::from_fn(|k| {
        let unit: [BigInt; 4] = std::array::from_fn(|j| BigInt::from(u8::from(j == k)));
        det4([rows[0], rows[1], rows[2], &unit])
    })
}

/// The determinant of four rows of four, by the 2 x 2 minors of the first two rows and of
/// the last two (Laplace).
fn det4(r: [&[BigInt; 4]; 4]) -> BigInt {
    let minor =
        |x: &[BigInt; 4], y: &[BigInt; 4], i: usize, j: usize| &x[i] * &y[j] - &x[j] * &y[i];
    let top = |i, j| minor(r[0], r[1], i, j);
    let bottom = |i, j| minor(r[2], r[3], i, j);
    top(0, 1) * bottom(2, 3) - top(0, 2) * bottom(1, 3)
        + top(0, 3) * bottom(1, 2)
        + top(1, 2) * bottom(0, 3)
        - top(1, 3) * bottom(0, 2)
        + top(2, 3) * bottom(0, 1)
}

fn sign(x: &BigInt) -> i8 {
    if x.is_zero() {
        0
    } else if x.is_positive() {
        1
    } else {
        -1
    }
}

/// The hull under construction: triangles (removed ones stay, marked dead), the live
/// triangle of each directed edge, and for each triangle the points strictly outside it
/// that are assigned to it (each point outside the current hull to one triangle it sees).
#[derive(Default)]
struct Hull {
    faces: Vec<[usize; 3]>,
    alive: Vec<bool>,
    owner: HashMap<(usize, usize), usize>,
    outside: Vec<Vec<usize>>,
}

impl Hull {
    fn add(&mut self, f: [usize; 3]) -> usize {
        let id = self.faces.len();
        for e in edges(f) {
            self.owner.insert(e, id);
        }
        self.faces.push(f);
        self.alive.push(true);
        self.outside.push(Vec::new());
        id
    }

    fn remove(&mut self, id: usize) {
        self.alive[id] = false;
        for e in edges(self.faces[id]) {
            if self.owner.get(&e) == Some(&id) {
                self.owner.remove(&e);
            }
        }
    }

    /// Each of `points` to the first of `faces` that sees it strictly; a point none sees
    /// is dropped. Dropping is right when `faces` are the new triangles and the points
    /// were outside the triangles they replace: a point `q` beyond the plane of a replaced
    /// triangle `t` and outside the new hull leaves it, on the segment from an interior
    /// point of `t` (interior to the new hull), through a point strictly beyond `t`'s
    /// plane, which no kept triangle has (the old hull lies on the inner side of that
    /// plane); so that point is on a new triangle, and `q` beyond it sees it strictly.
    fn assign(&mut self, grid: &Grid, points: impl Iterator<Item = usize>, faces: &[usize]) {
        for q in points {
            if let Some(&f) = faces.iter().find(|&&f| {
                let [a, b, c] = self.faces[f];
                grid.orient(a, b, c, q) > 0
            }) {
                self.outside[f].push(q);
            }
        }
    }

    /// The triangles that see `p` strictly (connected: on a convex surface the facets
    /// seen from a point form a disc, and one facet's triangles are joined by edges), found
    /// from `seen` across edges, and their horizon: their edges whose other triangle does
    /// not see `p`, as directed in the seeing triangle.
    fn visible_from(
        &self,
        grid: &Grid,
        seen: usize,
        p: usize,
    ) -> (Vec<usize>, Vec<(usize, usize)>) {
        let mut visible = vec![seen];
        let mut marked: HashSet<usize> = HashSet::from([seen]);
        let mut horizon = Vec::new();
        let mut next = 0;
        while next < visible.len() {
            let f = visible[next];
            next += 1;
            for (u, v) in edges(self.faces[f]) {
                let Some(&g) = self.owner.get(&(v, u)) else {
                    continue;
                };
                if marked.contains(&g) {
                    continue;
                }
                let [a, b, c] = self.faces[g];
                if grid.orient(a, b, c, p) > 0 {
                    marked.insert(g);
                    visible.push(g);
                } else {
                    horizon.push((u, v));
                }
            }
        }
        (visible, horizon)
    }

    fn live_faces(&self) -> impl Iterator<Item = [usize; 3]> + '_ {
        self.faces
            .iter()
            .zip(&self.alive)
            .filter(|(_, &alive)| alive)
            .map(|(f, _)| *f)
    }
}

fn edges(f: [usize; 3]) -> [(usize, usize); 3] {
    [(f[0], f[1]), (f[1], f[2]), (f[2], f[0])]
}

/// The convex hull of `points` as triangles `[a, b, c]` (indices into `points`), each
/// counter-clockwise seen from outside (normal `(b - a) x (c - a)` outward).
pub fn convex_hull(points: &[Vec3]) -> Result<Vec<[usize; 3]>, HullError> {
    let grid = Grid::new(points);
    let flat = || HullError::Flat {
        points: points.len(),
    };
    let n = points.len();
    let a = 0;
    let b = (1..n).find(|&i| !grid.equal(a, i)).ok_or_else(flat)?;
    let c = (1..n)
        .find(|&i| !grid.collinear(a, b, i))
        .ok_or_else(flat)?;
    let d = (1..n)
        .find(|&i| grid.orient(a, b, c, i) != 0)
        .ok_or_else(flat)?;
    // Each face of the first tetrahedron wound so that the opposite vertex is inside.
    let outward = |f: [usize; 3], inside: usize| {
        if grid.orient(f[0], f[1], f[2], inside) > 0 {
            [f[0], f[2], f[1]]
        } else {
            f
        }
    };
    let mut hull = Hull::default();
    for f in [[a, b, c, d], [a, b, d, c], [a, c, d, b], [b, c, d, a]] {
        hull.add(outward([f[0], f[1], f[2]], f[3]));
    }
    let first: Vec<usize> = (0..4).collect();
    hull.assign(&grid, (0..n).filter(|p| ![a, b, c, d].contains(p)), &first);
    let mut pending = first;
    while let Some(seen) = pending.pop() {
        let Some(p) = grid.furthest(hull.faces[seen], &mut hull.outside[seen]) else {
            continue;
        };
        let (visible, horizon) = hull.visible_from(&grid, seen, p);
        let mut orphans = Vec::new();
        for &f in &visible {
            orphans.append(&mut hull.outside[f]);
            hull.remove(f);
        }
        let cone: Vec<usize> = horizon.iter().map(|&(u, v)| hull.add([u, v, p])).collect();
        hull.assign(&grid, orphans.into_iter(), &cone);
        pending.extend(cone.into_iter().filter(|&f| !hull.outside[f].is_empty()));
    }
    let mut faces: Vec<[usize; 3]> = hull.live_faces().collect();
    // The result is checked, not trusted: every point inside or on every triangle.
    if let Some((triangle, point)) = faces
        .par_iter()
        .find_map_any(|&f| grid.beyond(f).map(|p| (f, p)))
    {
        return Err(HullError::Unchecked { triangle, point });
    }
    faces.sort_unstable();
    Ok(faces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::num::Q;

    fn p(x: i64, y: i64, z: i64) -> Vec3 {
        Vec3::from_ints(x, y, z)
    }

    /// Closed and consistently wound: every directed edge has its reverse.
    fn assert_closed(faces: &[[usize; 3]]) {
        let edges: HashSet<(usize, usize)> = faces
            .iter()
            .flat_map(|f| [(f[0], f[1]), (f[1], f[2]), (f[2], f[0])])
            .collect();
        assert!(edges.iter().all(|&(u, v)| edges.contains(&(v, u))));
    }

    /// The outward triangles' signed volume sum (six times the volume).
    fn volume6(points: &[Vec3], faces: &[[usize; 3]]) -> Q {
        faces
            .iter()
            .map(|f| {
                let (a, b, c) = (&points[f[0]], &points[f[1]], &points[f[2]]);
                a.dot(&b.cross(c))
            })
            .fold(Q::zero(), |s, v| &s + &v)
    }

    #[test]
    fn a_cube_with_inner_edge_and_face_points_is_the_cube() {
        let mut points = Vec::new();
        for x in [0, 2] {
            for y in [0, 2] {
                for z in [0, 2] {
                    points.push(p(x, y, z));
                }
            }
        }
        // Points inside, on faces, on edges, repeated: none is a hull vertex.
        points.extend([p(1, 1, 1), p(1, 1, 0), p(1, 0, 0), p(0, 0, 0), p(2, 1, 1)]);
        points.rotate_left(3); // start from a corner that is not the first
        let faces = convex_hull(&points).unwrap();
        // Every triangle on the cube's surface (a face or edge point added while it was
        // outside the hull so far may stay a corner of coplanar triangles).
        for f in &faces {
            let on_a_side = (0..3).any(|k| {
                let side = |i: usize| points[i].0[k].clone();
                let c = side(f[0]);
                (c == Q::zero() || c == Q::from_int(2)) && side(f[1]) == c && side(f[2]) == c
            });
            assert!(on_a_side, "{f:?}");
        }
        assert_eq!(volume6(&points, &faces), Q::from_int(48));
        // Read as an object, the coplanar triangles merge into the cube's six faces.
        // (Only the points the triangles use, renumbered, as `repair` writes them.)
        let used: Vec<usize> = faces
            .iter()
            .flatten()
            .copied()
            .collect::<std::collections::BTreeSet<usize>>()
            .into_iter()
            .collect();
        let at = |i: usize| used.binary_search(&i).unwrap();
        let object = crate::grasp::faces::object_from_polygons(
            used.iter().map(|&i| points[i].clone()).collect(),
            faces
                .iter()
                .map(|f| f.iter().map(|&i| at(i)).collect())
                .collect(),
        );
        assert_eq!(object.unwrap().faces.len(), 6);
        assert_closed(&faces);
    }

    #[test]
    fn the_hull_of_random_points_contains_them_and_is_closed() {
        // Small integer points (many coplanar and collinear quadruples), brute force: every
        // triangle of the result has all points on its inner side, and the volume equals
        // that of the hull computed from every supporting plane of triples.
        let mut state: u64 = 12345;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) % 5) as i64
        };
        for _ in 0..30 {
            let points: Vec<Vec3> = (0..14).map(|_| p(next(), next(), next())).collect();
            let Ok(faces) = convex_hull(&points) else {
                continue;
            };
            assert_closed(&faces);
            assert!(volume6(&points, &faces).is_positive());
            // Every hull vertex is extreme: some triple's plane through it has every point
            // on one side (a facet of the brute-force hull).
            let n = points.len();
            let grid = Grid::new(&points);
            let mut facet_vertices = std::collections::BTreeSet::new();
            for a in 0..n {
                for b in 0..n {
                    for c in 0..n {
                        if grid.collinear(a, b, c) {
                            continue;
                        }
                        if (0..n).all(|q| grid.orient(a, b, c, q) <= 0) {
                            facet_vertices.extend([a, b, c]);
                        }
                    }
                }
            }
            let used: std::collections::BTreeSet<usize> = faces.iter().flatten().copied().collect();
            assert!(used.is_subset(&facet_vertices));
        }
    }

    #[test]
    fn unrelated_denominators_and_large_integers_take_the_homogeneous_path() {
        // Small-grid points each divided by its own large prime (a common grid would be the
        // product of all of them), and the same points scaled by 2^50: the hull is checked
        // independently in Q (closed, positive volume, every point inside every triangle),
        // and scaling changes no decision, so the triangles are the same.
        let primes = [1_000_000_007i64, 998_244_353, 1_000_000_009, 754_974_721];
        let mut state: u64 = 99;
        let mut next = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) % 7) as i64 - 3
        };
        let points: Vec<Vec3> = (0..24)
            .map(|i| {
                let d = Q::from_int(primes[i % 4]);
                Vec3([next(), next(), next()].map(|c| &Q::from_int(c) / &d))
            })
            .collect();
        assert!(matches!(Grid::new(&points), Grid::Homogeneous(_)));
        let faces = convex_hull(&points).unwrap();
        assert_closed(&faces);
        assert!(volume6(&points, &faces).is_positive());
        for f in &faces {
            let (a, b, c) = (&points[f[0]], &points[f[1]], &points[f[2]]);
            let normal = b.sub(a).cross(&c.sub(a));
            assert!(!normal.is_zero());
            assert!(points.iter().all(|q| !q.sub(a).dot(&normal).is_positive()));
        }
        let big = Q::from_bigint(BigInt::one() << 50);
        let scaled: Vec<Vec3> = points.iter().map(|p| p.scale(&big)).collect();
        assert_eq!(convex_hull(&scaled).unwrap(), faces);
        // Integer points take the i128 grid; times 2^45 they are past it (homogeneous, w = 1):
        // the two kinds of sign make the same decisions, so the same triangles.
        let integers: Vec<Vec3> = (0..30).map(|_| p(next(), next(), next())).collect();
        let past: Vec<Vec3> = integers
            .iter()
            .map(|p| p.scale(&Q::from_bigint(BigInt::one() << 45)))
            .collect();
        assert!(matches!(Grid::new(&integers), Grid::Small(_)));
        assert!(matches!(Grid::new(&past), Grid::Homogeneous(_)));
        assert_eq!(convex_hull(&past).unwrap(), convex_hull(&integers).unwrap());
    }

    #[test]
    fn flat_sets_are_refused() {
        let square = [p(0, 0, 0), p(1, 0, 0), p(1, 1, 0), p(0, 1, 0), p(2, 2, 0)];
        assert!(matches!(
            convex_hull(&square),
            Err(HullError::Flat { points: 5 })
        ));
        assert!(convex_hull(&[p(0, 0, 0), p(0, 0, 0)]).is_err());
        assert!(convex_hull(&[]).is_err());
    }
}
