#!/usr/bin/env python3
"""Writes the PLY corpus objects from OFF files of this directory, independently of
certify-grasp's code. Run from corpus/objects/.

- irregular.ply: ASCII, the vertices and faces of irregular.off as they are (exact p/q
  coordinates, as every reader of certify-grasp accepts them), plus a vertex colour and a
  face property that the reader skips.
- tetrahedron-binary.ply: binary little endian, float x y z and float normals nx ny nz
  (skipped), faces as `list uchar int vertex_indices`, and an `edge` element (skipped).
- cube-big-endian.ply: binary big endian, double x y z, faces as
  `list int uint vertex_index`.
"""
import struct


def read_off(name):
    lines = [l.split("#")[0].split() for l in open(name)]
    lines = [l for l in lines if l]
    assert lines[0] == ["OFF"]
    nv, nf = int(lines[1][0]), int(lines[1][1])
    vertices = lines[2:2 + nv]
    faces = [[int(t) for t in l[1:]] for l in lines[2 + nv:2 + nv + nf]]
    return vertices, faces


def header(fmt, nv, vertex_props, nf, face_props, extra=""):
    h = f"ply\nformat {fmt} 1.0\ncomment written by make_ply.py\n"
    h += f"element vertex {nv}\n" + "".join(f"property {p}\n" for p in vertex_props)
    h += f"element face {nf}\n" + "".join(f"property {p}\n" for p in face_props)
    return h + extra + "end_header\n"


def main():
    vertices, faces = read_off("irregular.off")
    with open("irregular.ply", "w") as f:
        f.write(header("ascii", len(vertices), ["float x", "float y", "float z", "uchar red"],
                       len(faces), ["list uchar int vertex_indices", "float quality"]))
        for k, v in enumerate(vertices):
            f.write(" ".join(v) + f" {(37 * k) % 256}\n")
        for face in faces:
            f.write(f"{len(face)} " + " ".join(map(str, face)) + " 0.5\n")

    vertices, faces = read_off("tetrahedron.off")
    edges = sorted({tuple(sorted((f[i], f[(i + 1) % len(f)]))) for f in faces for i in range(len(f))})
    with open("tetrahedron-binary.ply", "wb") as f:
        f.write(header("binary_little_endian", len(vertices),
                       ["float x", "float y", "float z", "float nx", "float ny", "float nz"],
                       len(faces), ["list uchar int vertex_indices"],
                       f"element edge {len(edges)}\nproperty int vertex1\nproperty int vertex2\n").encode())
        for v in vertices:
            p = [float(c) for c in v]
            f.write(struct.pack("<6f", *p, *p))
        for face in faces:
            f.write(struct.pack("<B", len(face)) + struct.pack(f"<{len(face)}i", *face))
        for a, b in edges:
            f.write(struct.pack("<2i", a, b))

    vertices, faces = read_off("cube.off")
    with open("cube-big-endian.ply", "wb") as f:
        f.write(header("binary_big_endian", len(vertices), ["double x", "double y", "double z"],
                       len(faces), ["list int uint vertex_index"]).encode())
        for v in vertices:
            f.write(struct.pack(">3d", *[float(c) for c in v]))
        for face in faces:
            f.write(struct.pack(">i", len(face)) + struct.pack(f">{len(face)}I", *face))


if __name__ == "__main__":
    main()
