#!/usr/bin/env python3
"""Writes the broken meshes added with the strict readers, the PLY reader and the
one-component rule (the older ones are hand-made). Run from corpus/broken/."""
import struct

TETRA_V = ["1 1 1", "1 -1 -1", "-1 1 -1", "-1 -1 1"]
TETRA_F = [[1, 0, 3], [2, 0, 1], [2, 1, 3], [3, 0, 2]]


def off(vertices, faces, tail=""):
    return (f"OFF\n{len(vertices)} {len(faces)} 0\n" + "".join(v + "\n" for v in vertices)
            + "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces) + tail)


def shifted(v, dx, scale=1):
    x, y, z = (int(c) for c in v.split())
    return f"{scale * x + dx} {scale * y} {scale * z}"


def ply_ascii(vertices, faces, vertex_type="float", tail=""):
    h = (f"ply\nformat ascii 1.0\nelement vertex {len(vertices)}\nproperty {vertex_type} x\n"
         f"property {vertex_type} y\nproperty {vertex_type} z\nelement face {len(faces)}\n"
         "property list uchar int vertex_indices\nend_header\n")
    return (h + "".join(v + "\n" for v in vertices)
            + "".join(f"{len(f)} " + " ".join(map(str, f)) + "\n" for f in faces) + tail)


def ply_binary(vertices, faces, nv_declared=None):
    nv = len(vertices) if nv_declared is None else nv_declared
    h = (f"ply\nformat binary_little_endian 1.0\nelement vertex {nv}\nproperty float x\n"
         f"property float y\nproperty float z\nelement face {len(faces)}\n"
         "property list uchar int vertex_indices\nend_header\n").encode()
    body = b"".join(struct.pack("<3f", *v) for v in vertices)
    body += b"".join(struct.pack("<B", len(f)) + struct.pack(f"<{len(f)}i", *f) for f in faces)
    return h + body


def main():
    tv = [tuple(float(c) for c in v.split()) for v in TETRA_V]
    # Two solids: the regular tetrahedron scaled by 2, and the unscaled one shifted by 10
    # along x: inside out (the total volume stays positive) or outward.
    big = [shifted(v, 0, 2) for v in TETRA_V]
    small = [shifted(v, 10) for v in TETRA_V]
    second = [[i + 4 for i in f] for f in TETRA_F]
    open("inverted-component.off", "w").write(
        off(big + small, TETRA_F + [list(reversed(f)) for f in second]))
    open("two-solids.off", "w").write(off(big + small, TETRA_F + second))
    open("trailing-faces.off", "w").write(off(TETRA_V, TETRA_F, "3 0 1 2\n"))
    obj = "".join(f"v {v}\n" for v in TETRA_V)
    faces_obj = "".join("f " + " ".join(str(i + 1) for i in f) + "\n" for f in TETRA_F)
    open("unknown-statement.obj", "w").write(obj + faces_obj + "l 1 2\n")
    open("bad-reference.obj", "w").write(obj + "vt 0 0\n" + faces_obj.replace("f 2 ", "f 2/x/ ", 1))
    stl = "solid t\n"
    for f in TETRA_F:
        stl += "facet normal 0 0 0\n" + "".join(f"vertex {TETRA_V[i]}\n" for i in f) + "endfacet\n"
    open("no-outer-loop.stl", "w").write(stl + "endsolid t\n")
    binary = bytearray(80) + struct.pack("<I", 4)
    for f in TETRA_F:
        binary += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *tv[i]) for i in f)
        binary += b"\0\0"
    open("extra-bytes.stl", "wb").write(bytes(binary) + b"\0" * 10)
    open("empty.stl", "wb").write(b"")
    open("trailing.ply", "w").write(ply_ascii(TETRA_V, TETRA_F, tail="3 0 1 2\n"))
    open("bad-type.ply", "w").write(ply_ascii(TETRA_V, TETRA_F, vertex_type="real"))
    open("index-out-of-range.ply", "w").write(
        ply_ascii(TETRA_V, TETRA_F[:2] + [[2, 1, 4]] + TETRA_F[3:]))
    open("truncated.ply", "wb").write(ply_binary(tv, TETRA_F)[:-3])
    nan = [tv[0], (float("nan"), 0.0, 0.0)] + tv[2:]
    open("nan.ply", "wb").write(ply_binary(nan, TETRA_F))
    open("huge-count.ply", "wb").write(ply_binary(tv, TETRA_F, nv_declared=900000))


if __name__ == "__main__":
    main()
