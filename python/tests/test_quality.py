"""The exact Ferrari-Canny epsilon (``quality``) against a GraspIt-style float epsilon
(scipy's qhull over the same wrenches), on random grasps: where the exact grasp is force
closure and qhull's epsilon is clearly positive they agree to 1e-9 relative; where it is
not, epsilon is 0 exactly. Where qhull says otherwise (a positive epsilon on a grasp that
is not force closure, or a failed hull) is reported at the end of the run."""

import random
from fractions import Fraction

import numpy as np
import pytest

import certify_grasp as cg
from conftest import QHULL_REPORT
from test_qhull_comparison import qhull_quality, random_grasp

GRASPS = 100


def test_quality_agrees_with_qhull_and_is_zero_exactly_without_force_closure():
    rng = random.Random(20261225)
    closure, compared, worst, zero_but_positive = 0, 0, 0.0, []
    for i in range(GRASPS):
        kind, points, directions = random_grasp(rng)
        exact = cg.verdict(points, directions=directions)
        q = cg.quality(points, directions=directions, centre=[0, 0, 0], torque_scale=1)
        assert isinstance(q.epsilon_squared, Fraction)
        assert (q.epsilon_squared > 0) == (exact.verdict == "force-closure"), (i, kind)
        float_epsilon = qhull_quality(points, directions)
        if exact.verdict == "force-closure":
            closure += 1
            if float_epsilon is not None and float_epsilon > 1e-6:
                compared += 1
                worst = max(worst, abs(q.epsilon - float_epsilon) / float_epsilon)
        elif float_epsilon is not None and float_epsilon > 0:
            zero_but_positive.append((i, kind, exact.verdict, float_epsilon))
    assert closure > 10 and compared > 10, (closure, compared)
    assert worst < 1e-9, worst
    QHULL_REPORT.append(
        f"quality: {GRASPS} random grasps, {closure} force closure, {compared} compared with "
        f"qhull's epsilon: largest relative difference {worst:.2e}"
    )
    QHULL_REPORT.append(
        f"quality: qhull gives a positive epsilon on {len(zero_but_positive)} grasps that are "
        "not force closure (exact epsilon 0):"
    )
    for i, kind, verdict, e in zero_but_positive:
        QHULL_REPORT.append(f"  grasp {i} ({kind}): exact {verdict}, qhull epsilon {e:.3g}")


def test_unit_forces_are_unit_and_linf_is_at_least_l1():
    points = [[-1, -1, -1], [-1, 1, 1], [1, -1, 1], [1, 1, -1]]
    normals = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
    l1 = cg.quality(points, normals=normals, mu="1/2", m=3)
    linf = cg.quality(points, normals=normals, mu="1/2", m=3, metric="linf")
    for contact in l1.forces:
        for f in contact:
            assert sum(x * x for x in f) == 1
    assert linf.epsilon_squared >= l1.epsilon_squared > 0
    assert l1.certificate["kind"] == "hull"
    # The default frame: the centroid (the origin here) and the farthest contact point.
    assert l1.centre == [0, 0, 0]
    assert abs(float(l1.torque_scale) - 3 ** 0.5) < 3 ** 0.5 / 1000


def test_bad_arguments_are_errors():
    with pytest.raises(cg.CertifyGraspError, match="metric"):
        cg.quality([[0, 0, 0]], normals=[[0, 0, 1]], mu=1, metric="l2")
    with pytest.raises(cg.CertifyGraspError, match="torque"):
        cg.quality([[0, 0, 0]], normals=[[0, 0, 1]], mu=1)
    with pytest.raises(cg.CertifyGraspError, match="torque_scale"):
        cg.quality([[0, 0, 0], [1, 0, 0]], normals=[[1, 0, 0], [-1, 0, 0]], mu=1, torque_scale=0)
