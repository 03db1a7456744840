"""repair(): the exact repair of a real mesh refused for zero-area triangles, as
`certify-grasp repair` does it, its output read by plan()."""

import subprocess
from fractions import Fraction
from pathlib import Path

import pytest

import certify_grasp as cg

REPO = Path(__file__).resolve().parents[2]


def test_a_real_mesh_refused_for_zero_area_triangles_is_repaired_and_plans(tmp_path, cli):
    mesh = REPO / "corpus" / "real" / "robosuite-cereal.stl"
    with pytest.raises(cg.CertifyGraspError, match="certify-grasp repair"):
        cg.plan(mesh, mu=Fraction(1, 2), m=4, top=1)
    out = tmp_path / "cereal.off"
    report = cg.repair(mesh, out)
    assert report["format"] == "certify-grasp-repair"
    assert len(report["changes"]["zero_area"]) >= 1
    assert (tmp_path / "cereal.repair.json").exists()
    assert out.read_text().startswith("OFF\n")
    # The repaired mesh is read as plan reads it, and is what the command line writes.
    faces = subprocess.run([cli, "faces", str(out)], capture_output=True, text=True)
    assert faces.returncode == 0, faces.stderr
    again = tmp_path / "cli.off"
    done = subprocess.run([cli, "repair", str(mesh), "-o", str(again)], capture_output=True)
    assert done.returncode == 0, done.stderr
    assert again.read_bytes() == out.read_bytes()


def test_an_open_mesh_is_refused_naming_the_place(tmp_path):
    mesh = tmp_path / "open.off"
    mesh.write_text("OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n")
    with pytest.raises(cg.CertifyGraspError, match="open mesh: edge"):
        cg.repair(mesh, tmp_path / "out.off")
    assert not (tmp_path / "out.off").exists()


def test_hull_makes_one_solid_of_a_convex_decomposition(tmp_path, cli):
    mesh = REPO / "corpus" / "real" / "pybullet-lego_vhacd.obj"
    out = tmp_path / "lego.off"
    report = cg.repair(mesh, out, hull=True)
    # A closed triangulated sphere with V corners has 2 V - 4 triangles (Euler).
    counts = [line for line in out.read_text().splitlines() if line and not line.startswith("#")][1]
    vertices, polygons = (int(c) for c in counts.split()[:2])
    assert report["hull"] == {
        "input_vertices": 1107,
        "input_polygons": 1882,
        "hull_triangles": polygons,
    }
    assert polygons == 2 * vertices - 4
    # What the command line writes, byte for byte.
    again = tmp_path / "cli.off"
    done = subprocess.run([cli, "repair", str(mesh), "-o", str(again), "--hull"], capture_output=True)
    assert done.returncode == 0, done.stderr
    assert again.read_bytes() == out.read_bytes()
    with pytest.raises(TypeError, match="hull must be True or False"):
        cg.repair(mesh, out, hull="yes")
