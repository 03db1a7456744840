#!/usr/bin/env python3
"""Writes the scaling meshes (exact integer coordinates, OFF): geodesic spheres, convex
hulls of random points on a sphere, and a non-convex bumpy sphere. Deterministic (fixed
seeds, integer arithmetic for every decision), independent of certify-grasp's code.
Run from corpus/scale/.

- icosphere-N.off: the icosahedron's faces cut into f^2 triangles each (frequency f),
  every vertex pushed out to the sphere of radius 10^4 and rounded to integers
  (N = 20 f^2: 20, 80, 320).
- hull-N.off: the convex hull of N/2 + 2 random points of the sphere of radius 10^4
  (rounded to integers; resampled until every point is a hull vertex and every face a
  triangle, so the hull has exactly N faces).
- bumpy-sphere.off: the frequency-7 geodesic sphere (980 triangles) with each vertex at
  radius 10^4 (1 + bumps(direction)), bumps a sum of six signed Gaussian caps (heights
  +-0.12): a star-shaped, non-convex closed surface.
"""
import itertools, math, random

R = 10_000

def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def dot(a, b): return sum(x*y for x, y in zip(a, b))

def write_off(name, pts, faces, comment):
    with open(name, "w") as f:
        f.write(f"OFF\n# {comment}\n{len(pts)} {len(faces)} 0\n")
        for p in pts:
            f.write(" ".join(str(x) for x in p) + "\n")
        for face in faces:
            f.write(f"{len(face)} " + " ".join(map(str, face)) + "\n")

def icosahedron():
    t = (1 + 5 ** 0.5) / 2
    v = []
    for a, b in itertools.product((1, -1), repeat=2):
        v += [(0, a, b * t), (a, b * t, 0), (b * t, 0, a)]
    faces = []
    for i, j, k in itertools.combinations(range(12), 3):
        d = [sum((p - q) ** 2 for p, q in zip(v[x], v[y])) for x, y in ((i, j), (j, k), (i, k))]
        if all(abs(e - 4) < 1e-9 for e in d):
            n = cross(sub(v[j], v[i]), sub(v[k], v[i]))
            faces.append((i, j, k) if dot(n, v[i]) > 0 else (i, k, j))
    assert len(faces) == 20
    return v, faces

def geodesic(freq, radius):
    """Vertices (directions scaled by radius(direction), rounded) and outward triangles."""
    base, base_faces = icosahedron()
    index, pts, tris = {}, [], []
    def vertex(face, i, j):
        a, b, c = (base[x] for x in face)
        # exact key: barycentric weights of the shared icosahedron vertices
        w = {face[0]: freq - i - j, face[1]: i, face[2]: j}
        key = tuple(sorted((x, y) for x, y in w.items() if y))
        if key not in index:
            p = tuple((a[k] * (freq - i - j) + b[k] * i + c[k] * j) / freq for k in range(3))
            n = math.sqrt(dot(p, p))
            d = tuple(x / n for x in p)
            r = radius(d)
            index[key] = len(pts)
            pts.append(tuple(round(x * r) for x in d))
        return index[key]
    for face in base_faces:
        for i in range(freq):
            for j in range(freq - i):
                p, q, r = vertex(face, i, j), vertex(face, i + 1, j), vertex(face, i, j + 1)
                tris.append((p, q, r))
                if i + j + 1 < freq:
                    s = vertex(face, i + 1, j + 1)
                    tris.append((q, s, r))
    # orientation: counter-clockwise seen from outside (the surface is star-shaped about 0)
    out = []
    for p, q, r in tris:
        n = cross(sub(pts[q], pts[p]), sub(pts[r], pts[p]))
        assert dot(n, pts[p]) != 0
        out.append((p, q, r) if dot(n, pts[p]) > 0 else (p, r, q))
    return pts, out

def hull(pts):
    """Triangles of the convex hull (incremental, exact integers), outward orientation;
    None when four points are coplanar on the hull or a point is not a vertex."""
    def orient(a, b, c, d):  # > 0 when d is on the positive side of (a, b, c)
        return dot(cross(sub(pts[b], pts[a]), sub(pts[c], pts[a])), sub(pts[d], pts[a]))
    n = len(pts)
    i0, i1, i2, i3 = 0, 1, 2, 3
    if orient(i0, i1, i2, i3) == 0:
        return None
    faces = set()
    for f in itertools.combinations((i0, i1, i2, i3), 3):
        other = ({i0, i1, i2, i3} - set(f)).pop()
        faces.add(f if orient(*f, other) < 0 else (f[0], f[2], f[1]))
    for p in range(4, n):
        sides = {f: orient(*f, p) for f in faces}
        if any(s == 0 for s in sides.values()):
            return None
        visible = {f for f, s in sides.items() if s > 0}
        if not visible:
            return None  # inside: not a vertex of the hull
        edges = set()
        for a, b, c in visible:
            for e in ((a, b), (b, c), (c, a)):
                edges.add(e)
        horizon = [e for e in edges if (e[1], e[0]) not in edges]
        faces -= visible
        for a, b in horizon:
            faces.add((a, b, p))
    for f in faces:
        if any(orient(*f, q) >= 0 for q in range(n) if q not in f):
            return None
    return sorted(faces)

def random_hull(faces, seed):
    rng = random.Random(seed)
    while True:
        pts = []
        for _ in range(faces // 2 + 2):
            while True:
                d = [rng.gauss(0, 1) for _ in range(3)]
                n = math.sqrt(sum(x * x for x in d))
                if n > 1e-6:
                    break
            pts.append(tuple(round(R * x / n) for x in d))
        tris = hull(pts)
        if tris is not None and len(tris) == faces:
            return pts, tris

def bumps(d):
    caps = [((0.3, 0.5, 0.81), 0.12), ((-0.7, 0.2, -0.68), -0.12), ((0.6, -0.75, 0.28), 0.12),
            ((-0.2, -0.4, 0.89), -0.12), ((0.1, 0.95, -0.3), -0.12), ((-0.5, -0.6, -0.62), 0.12)]
    s = 0.0
    for c, h in caps:
        n = math.sqrt(dot(c, c))
        cosang = dot(c, d) / n
        s += h * math.exp(-(1 - cosang) / 0.06)
    return R * (1 + s)

def convex(pts, tris):
    for p, q, r in tris:
        n = cross(sub(pts[q], pts[p]), sub(pts[r], pts[p]))
        if any(dot(n, sub(x, pts[p])) > 0 for x in pts):
            return False
    return True

def main():
    for freq in (1, 2, 4):
        pts, tris = geodesic(freq, lambda d: R)
        write_off(f"icosphere-{20 * freq * freq}.off", pts, tris,
                  f"geodesic sphere, frequency {freq}, radius {R}, integer coordinates")
    for faces, seed in ((20, 20), (80, 80), (100, 100), (320, 320)):
        pts, tris = random_hull(faces, seed)
        write_off(f"hull-{faces}.off", pts, tris,
                  f"convex hull of {len(pts)} random points of the sphere of radius {R} (seed {seed})")
    pts, tris = geodesic(7, bumps)
    assert not convex(pts, tris)
    write_off("bumpy-sphere.off", pts, tris,
              "frequency-7 geodesic sphere with six Gaussian bumps and dents: 980 triangles, non-convex")

main()
