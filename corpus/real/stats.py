#!/usr/bin/env python3
"""Statistics of the meshes in this folder (standard library only).

For every *.stl / *.obj file next to this script (or the files given as arguments) print:
format and coordinate kind, polygon and triangle counts, vertex counts (as stored and after
welding exactly equal coordinates, as certify-grasp's reader does), the bounding-box diagonal
in file units, and a defect profile computed exactly (fractions.Fraction) on the welded mesh:
faces with a repeated corner, zero-area triangles, open edges (used by one face), non-manifold
edges (used by more than two), edges traversed twice in the same direction, and the number of
edge-connected components.  Also the SHA-256 of the file.

    python3 stats.py            # Markdown table of every mesh here
    python3 stats.py --json     # the same as JSON
    python3 stats.py --sums     # SHA256SUMS lines (sha256sum -c format)
"""
import hashlib
import json
import math
import os
import struct
import sys
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))


def read_stl(data):
    """Return (kind, corners, polygons) where corners are exact Fraction triples."""
    is_binary = True
    if len(data) >= 84:
        (n,) = struct.unpack_from("<I", data, 80)
        if 84 + 50 * n != len(data):
            is_binary = False
    else:
        is_binary = False
    if not is_binary and data.lstrip()[:5].lower() == b"solid":
        return read_ascii_stl(data.decode("ascii", "replace"))
    (n,) = struct.unpack_from("<I", data, 80)
    verts, polys = [], []
    for t in range(n):
        vals = struct.unpack_from("<12f", data, 84 + 50 * t)
        face = []
        for k in range(3):
            x, y, z = vals[3 + 3 * k: 6 + 3 * k]
            face.append(len(verts))
            verts.append((Fraction(x), Fraction(y), Fraction(z)))
        polys.append(face)
    return "binary STL, float32", verts, polys, {"decimals": None, "raw_vertices": 3 * n}


def read_ascii_stl(text):
    verts, polys, face, dec = [], [], [], 0
    for line in text.splitlines():
        w = line.split()
        if w and w[0].lower() == "vertex":
            for s in w[1:4]:
                dec = max(dec, decimals(s))
            face.append(len(verts))
            verts.append(tuple(Fraction(s) for s in w[1:4]))
        elif w and w[0].lower() == "endloop":
            polys.append(face)
            face = []
    return "ASCII STL", verts, polys, {"decimals": dec, "raw_vertices": len(verts)}


def decimals(s):
    s = s.lower().split("e")[0]
    return len(s.split(".")[1]) if "." in s else 0


def read_obj(text):
    verts, polys, dec = [], [], 0
    for line in text.splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            for s in w[1:4]:
                dec = max(dec, decimals(s))
            verts.append(tuple(Fraction(s) for s in w[1:4]))
        elif w[0] == "f":
            face = []
            for tok in w[1:]:
                i = int(tok.split("/")[0])
                face.append(i - 1 if i > 0 else len(verts) + i)
            polys.append(face)
    return "OBJ", verts, polys, {"decimals": dec, "raw_vertices": len(verts)}


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def analyse(path):
    with open(path, "rb") as fh:
        data = fh.read()
    name = os.path.basename(path)
    if name.lower().endswith(".stl"):
        kind, verts, polys, extra = read_stl(data)
    else:
        kind, verts, polys, extra = read_obj(data.decode("utf-8", "replace"))
    if extra["decimals"] is not None:
        kind += ", decimals (up to %d digits after the point)" % extra["decimals"]
    # weld exactly equal coordinates
    index, weld = {}, []
    for v in verts:
        weld.append(index.setdefault(v, len(index)))
    points = list(index)
    polys = [[weld[i] for i in p] for p in polys]
    sizes = {}
    for p in polys:
        sizes[len(p)] = sizes.get(len(p), 0) + 1
    triangles = sum(len(p) - 2 for p in polys)  # fan triangulation count
    repeated = sum(1 for p in polys if len(set(p)) < len(p))
    zero_area = 0
    for p in polys:
        if len(p) == 3 and len(set(p)) == 3:
            a, b, c = (points[i] for i in p)
            if cross(sub(b, a), sub(c, a)) == (0, 0, 0):
                zero_area += 1
    undirected, directed = {}, {}
    for f, p in enumerate(polys):
        for k in range(len(p)):
            a, b = p[k], p[(k + 1) % len(p)]
            if a == b:
                continue
            undirected.setdefault((min(a, b), max(a, b)), []).append(f)
            directed[(a, b)] = directed.get((a, b), 0) + 1
    open_edges = sum(1 for fs in undirected.values() if len(fs) == 1)
    nonmanifold = sum(1 for fs in undirected.values() if len(fs) > 2)
    same_dir = sum(1 for c in directed.values() if c > 1)
    parent = list(range(len(polys)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for fs in undirected.values():
        for f in fs[1:]:
            ra, rb = find(fs[0]), find(f)
            if ra != rb:
                parent[ra] = rb
    components = len({find(f) for f in range(len(polys))})
    lo = [min(float(p[k]) for p in points) for k in range(3)]
    hi = [max(float(p[k]) for p in points) for k in range(3)]
    diag = math.sqrt(sum((hi[k] - lo[k]) ** 2 for k in range(3)))
    return {
        "file": name,
        "bytes": len(data),
        "sha256": hashlib.sha256(data).hexdigest(),
        "kind": kind,
        "polygons": len(polys),
        "polygon_sizes": {str(k): v for k, v in sorted(sizes.items())},
        "triangles": triangles,
        "vertices_stored": extra["raw_vertices"],
        "vertices_welded": len(points),
        "bbox_min": lo,
        "bbox_max": hi,
        "bbox_diagonal": diag,
        "repeated_corner_faces": repeated,
        "zero_area_triangles": zero_area,
        "open_edges": open_edges,
        "nonmanifold_edges": nonmanifold,
        "same_direction_edges": same_dir,
        "components": components,
    }


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    if not args:
        args = sorted(os.path.join(HERE, f) for f in os.listdir(HERE)
                      if f.lower().endswith((".stl", ".obj")))
    rows = [analyse(p) for p in args]
    if "--json" in argv:
        print(json.dumps(rows, indent=1))
    elif "--sums" in argv:
        for r in rows:
            print("%s  %s" % (r["sha256"], r["file"]))
    else:
        print("| file | kind | polygons | triangles | vertices (welded / stored) | bbox diagonal "
              "| repeated-corner faces | zero-area triangles | open edges | non-manifold edges "
              "| same-direction edges | components |")
        print("|" + "---|" * 12)
        for r in rows:
            print("| %s | %s | %d | %d | %d / %d | %.6g | %d | %d | %d | %d | %d | %d |" % (
                r["file"], r["kind"], r["polygons"], r["triangles"], r["vertices_welded"],
                r["vertices_stored"], r["bbox_diagonal"], r["repeated_corner_faces"],
                r["zero_area_triangles"], r["open_edges"], r["nonmanifold_edges"],
                r["same_direction_edges"], r["components"]))


if __name__ == "__main__":
    main(sys.argv[1:])
