"""A GraspIt-style float force-closure test (the convex hull of the primitive wrenches by
scipy's qhull, force closure when the origin is strictly inside) against the exact
``verdict``, on random grasps. The exact verdict must agree with an independent exact
computation (pure Python fractions, exact_lp.py) on every grasp; where qhull disagrees with
it is reported at the end of the run, and must be a grasp on the force-closure boundary
(qhull's margin below 1e-9) or one whose hull qhull cannot build."""

import random
from fractions import Fraction

import numpy as np
import pytest
from scipy.spatial import ConvexHull, QhullError

import certify_grasp as cg
from conftest import QHULL_REPORT
from exact_lp import check_certificate, exact_verdict

GRASPS = 200


def qhull_quality(points, directions):
    """GraspIt's epsilon quality: the distance from the origin to the nearest facet of the
    wrench hull (negative when the origin is outside), or None when qhull fails."""
    w = []
    for p, ds in zip(points, directions):
        p = np.array(p, dtype=float)
        for d in ds:
            f = np.array(d, dtype=float)
            w.append(np.concatenate([f, np.cross(p, f)]))
    try:
        hull = ConvexHull(np.array(w))
    except (QhullError, ValueError):
        return None
    # Facets: normal . x + offset <= 0 inside, unit normals; at the origin: offset.
    return float(np.min(-hull.equations[:, -1]))


def pyramid(normal, spread, k):
    """k directions about `normal` (integers), tilted by `spread` along two axes."""
    n = np.array(normal)
    t1 = np.cross(n, [1, 0, 0] if abs(n[0]) < max(abs(n[1]), abs(n[2])) else [0, 1, 0])
    t2 = np.cross(n, t1)
    corners = [(1, 0), (0, 1), (-1, 0), (0, -1), (1, 1), (-1, -1)][:k]
    return [(n + spread * (a * t1 + b * t2)).tolist() for a, b in corners]


def random_grasp(rng: random.Random):
    """A small grasp of one of several kinds, exact decimals or small integers; a third
    of them scaled by decimal factors in floating point, which moves boundary cases a
    rounding error off the boundary (the exact verdict reads the rounded doubles)."""
    kind, points, directions = base_grasp(rng)
    if rng.random() < 1 / 3:
        sp, sd = rng.choice([0.1, 0.3, 0.7]), rng.choice([0.1, 0.3, 0.7])
        points = [[x * sp for x in p] for p in points]
        directions = [[[x * sd for x in d] for d in ds] for ds in directions]
        kind += ", scaled"
    return kind, points, directions


def base_grasp(rng: random.Random):
    kind = rng.choice(["integer", "decimal", "planar", "antipodal", "cube-faces"])
    if kind == "integer":
        n = rng.choice([3, 4])
        points = [[rng.randint(-3, 3) for _ in range(3)] for _ in range(n)]
        directions = [[[rng.randint(-3, 3) or 1 for _ in range(3)] for _ in range(3)] for _ in range(n)]
    elif kind == "decimal":
        # Floats as a float tool has them: tenths, read exactly as the doubles they are.
        n = 4
        points = [[rng.randint(-10, 10) / 10 for _ in range(3)] for _ in range(n)]
        directions = [[[rng.randint(-10, 10) / 10 or 0.5 for _ in range(3)] for _ in range(3)] for _ in range(n)]
    elif kind == "planar":
        # Everything in the plane z = 0: the wrenches span at most 3 dimensions.
        n = rng.choice([3, 4])
        points = [[rng.randint(-3, 3), rng.randint(-3, 3), 0] for _ in range(n)]
        directions = [[[rng.randint(-3, 3) or 1, rng.randint(-3, 3), 0] for _ in range(3)] for _ in range(n)]
    elif kind == "antipodal":
        # Two opposite contacts on a cube plus maybe a third: the boundary of force closure.
        axis = rng.randrange(3)
        a = [0, 0, 0]
        b = [0, 0, 0]
        a[axis], b[axis] = -1, 1
        normal_a = [-x for x in a]
        points = [a, b]
        spread = rng.choice([0, 1])
        directions = [pyramid(normal_a, spread, 3), pyramid(a, spread, 3)]
        if rng.random() < 0.5:
            c = [1 if i == (axis + 1) % 3 else 0 for i in range(3)]
            points.append(c)
            directions.append(pyramid([-x for x in c], 1, 3))
    else:
        # Contacts at face centres of the cube [-1, 1]^3 with integer pyramids: force
        # closure when the faces oppose each other enough, marginal or none otherwise.
        faces = rng.sample(range(6), rng.choice([3, 4]))
        points, directions = [], []
        for f in faces:
            p = [0, 0, 0]
            p[f % 3] = 1 if f < 3 else -1
            points.append(p)
            directions.append(pyramid([-x for x in p], rng.choice([0, 1]), 3))
    return kind, points, directions


def test_exact_verdicts_agree_with_an_independent_exact_lp_and_qhull_is_reported():
    rng = random.Random(20240615)
    counts = {}
    disagreements = []
    for i in range(GRASPS):
        kind, points, directions = random_grasp(rng)
        exact = cg.verdict(points, directions=directions)
        independent = exact_verdict(points, directions)
        assert exact.verdict == independent, (i, kind, points, directions)
        check_certificate(points, directions, exact.certificate)
        quality = qhull_quality(points, directions)
        qhull_fc = quality is not None and quality > 0
        counts[exact.verdict] = counts.get(exact.verdict, 0) + 1
        if qhull_fc != (exact.verdict == "force-closure"):
            disagreements.append((i, kind, exact.verdict, quality))
            # A disagreement is a boundary case: qhull could not build the hull, or its
            # margin is at rounding level.
            assert quality is None or abs(quality) < 1e-9, (i, kind, exact.verdict, quality)
    # The random grasps cover all three verdicts.
    assert set(counts) == {"force-closure", "marginal", "none"}, counts
    QHULL_REPORT.append(
        f"{GRASPS} random grasps, exact verdicts {dict(sorted(counts.items()))}; "
        f"the exact verdict agrees with the independent exact LP on all of them"
    )
    QHULL_REPORT.append(f"qhull disagrees with the exact verdict on {len(disagreements)}:")
    for i, kind, verdict, quality in disagreements:
        said = "hull failed" if quality is None else f"margin {quality:.3g}"
        QHULL_REPORT.append(f"  grasp {i} ({kind}): exact {verdict}, qhull {said}")
