#!/usr/bin/env python3
"""Writes the convex corpus objects and the STL cubes, exactly (fractions), from their
vertex lists: the hull faces are found by brute force over vertex triples, so the files
are independent of certify-grasp's own code. Run from corpus/objects/."""
from fractions import Fraction as F
import itertools, random, struct

def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def cross(a, b): return (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
def dot(a, b): return sum(x*y for x, y in zip(a, b))

def hull_faces(pts):
    """Faces of the convex hull as vertex index cycles, counter-clockwise from outside."""
    faces, seen = [], set()
    for i, j, k in itertools.combinations(range(len(pts)), 3):
        n = cross(sub(pts[j], pts[i]), sub(pts[k], pts[i]))
        if n == (0, 0, 0):
            continue
        s = [dot(n, sub(p, pts[i])) for p in pts]
        if all(x <= 0 for x in s):
            pass
        elif all(x >= 0 for x in s):
            n = tuple(-x for x in n)
        else:
            continue
        on = tuple(sorted(q for q in range(len(pts)) if dot(n, sub(pts[q], pts[i])) == 0))
        if on in seen:
            continue
        seen.add(on)
        # order the points of the face counter-clockwise about the outward normal n
        c = tuple(sum(pts[q][a] for q in on) / len(on) for a in range(3))
        ref = sub(pts[on[0]], c)
        other = cross(n, ref)
        import math
        def ang(q):
            d = sub(pts[q], c)
            return math.atan2(float(dot(d, other)), float(dot(d, ref)))
        faces.append(sorted(on, key=ang))
    faces.sort()
    return faces

def fmt(x):
    x = F(x)
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"

def write_off(name, pts, faces, comment):
    with open(name, "w") as f:
        f.write(f"OFF\n# {comment}\n{len(pts)} {len(faces)} 0\n")
        for p in pts:
            f.write(" ".join(fmt(x) for x in p) + "\n")
        for face in faces:
            f.write(f"{len(face)} " + " ".join(map(str, face)) + "\n")

def box(lo, hi):
    return [tuple(hi[a] if (b >> a) & 1 else lo[a] for a in range(3)) for b in range(8)]

def main():
    write_off("tetrahedron.off", [(1,1,1),(1,-1,-1),(-1,1,-1),(-1,-1,1)],
              hull_faces([(1,1,1),(1,-1,-1),(-1,1,-1),(-1,-1,1)]), "regular tetrahedron")
    cube = box((0,0,0),(1,1,1))
    write_off("cube.off", cube, hull_faces(cube), "unit cube [0,1]^3")
    ch = []
    for p in itertools.permutations((4,2,2)):
        for s in itertools.product((1,-1), repeat=3):
            ch.append(tuple(a*b for a, b in zip(p, s)))
    ch = sorted(set(ch)) + [tuple(3*s for s in t) for t in itertools.product((1,-1), repeat=3)]
    write_off("chamfered-cube.off", ch, hull_faces(ch),
              "chamfered cube |x|,|y|,|z| <= 4, |x|+|y| etc <= 6: 6 squares, 12 hexagons")
    prism = [(0,0,0),(3,0,0),(0,2,0),(0,0,4),(3,0,4),(0,2,4)]
    write_off("prism.off", prism, hull_faces(prism), "right triangular prism, legs 3 and 2, height 4")
    octa = [(1,0,0),(-1,0,0),(0,1,0),(0,-1,0),(0,0,1),(0,0,-1)]
    write_off("octahedron.off", octa, hull_faces(octa), "regular octahedron")
    plate = box((0,0,0),(10,10,F(1,100)))
    write_off("thin-plate.off", plate, hull_faces(plate), "plate 10 x 10 x 1/100")
    far = [(1000000,1000000,1000000),(1000003,1000000,1000000),(1000000,1000002,1000000),(1000001,1000001,1000005)]
    write_off("far-tetrahedron.off", far, hull_faces(far), "tetrahedron with coordinates near 1e6")
    random.seed(1997)
    pts = set()
    while len(pts) < 12:
        p = tuple(F(random.randint(-40, 40), random.choice([1, 2, 3, 5])) for _ in range(3))
        if 300 <= float(dot(p, p)) <= 400:
            pts.add(p)
    pts = sorted(pts)
    faces = hull_faces(pts)
    used = sorted({q for f in faces for q in f})
    assert len(used) == len(pts)
    write_off("irregular.off", pts, faces, f"hull of 12 random rational points (seed 1997), {len(faces)} faces")
    # The icosahedron's vertices (0, +-10, +-16) cyclically (16/10 ~ the golden ratio), each
    # coordinate moved by a random multiple of 1/6 in [-1, 1]: 20 triangles, no symmetry, and
    # normals spread like a dodecahedron's vertices (many quadruples satisfy P3 at mu = 1/4).
    random.seed(2026)
    ico = []
    for sy, sz in itertools.product((10, -10), (16, -16)):
        for k in range(3):
            base = (0, sy, sz)
            ico.append(tuple(F(base[(a - k) % 3]) + F(random.randint(-6, 6), 6) for a in range(3)))
    faces = hull_faces(ico)
    assert len(faces) == 20 and all(len(f) == 3 for f in faces)
    write_off("perturbed-icosahedron.off", ico, faces,
              "icosahedron (0, +-10, +-16) cyclically, coordinates moved by random sixths in [-1, 1] (seed 2026), 20 faces")
    # STL cube [0,1]^3: 12 triangles, counter-clockwise from outside.
    tris = []
    for face in hull_faces(cube):
        for w in range(1, len(face) - 1):
            tris.append((cube[face[0]], cube[face[w]], cube[face[w+1]]))
    with open("cube-ascii.stl", "w") as f:
        f.write("solid cube\n")
        for t in tris:
            n = cross(sub(t[1], t[0]), sub(t[2], t[0]))
            f.write(f"  facet normal {n[0]} {n[1]} {n[2]}\n    outer loop\n")
            for p in t:
                f.write(f"      vertex {p[0]} {p[1]} {p[2]}\n")
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid cube\n")
    with open("cube-binary.stl", "wb") as f:
        f.write(b"binary STL cube [0,1]^3".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            n = cross(sub(t[1], t[0]), sub(t[2], t[0]))
            f.write(struct.pack("<3f", *map(float, n)))
            for p in t:
                f.write(struct.pack("<3f", *map(float, p)))
            f.write(b"\0\0")

main()
