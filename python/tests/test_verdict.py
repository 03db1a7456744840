"""verdict(): exact reading of floats, the three verdicts with checked certificates, errors."""

from fractions import Fraction

import numpy as np
import pytest

import certify_grasp as cg
from exact_lp import check_certificate, exact_verdict

# The regular tetrahedron's face centres with inward normals: the normals meet at the
# centre, so the grasp is in force closure for any mu > 0.
CENTRES = np.array([[-1, -1, -1], [-1, 1, 1], [1, -1, 1], [1, 1, -1]], dtype=float) / 3
INWARD = -3 * CENTRES


def test_face_centres_of_a_tetrahedron_are_in_force_closure():
    v = cg.verdict(CENTRES, normals=INWARD, mu="1/2")
    assert v.verdict == "force-closure"
    assert v.cones == "force-closure"
    assert (v.contacts, v.wrenches, v.rank) == (4, 16, 6)
    assert all(isinstance(x, Fraction) and x > 0 for x in v.certificate["multipliers"])


def test_an_antipodal_pair_is_marginal_and_never_force_closure():
    v = cg.verdict([[0, 0.5, 0.5], [1, 0.5, 0.5]], normals=[[1, 0, 0], [-1, 0, 0]], mu=0.5)
    assert v.verdict == "marginal"
    # Two contacts cannot resist a torque about their axis, whatever the cones.
    assert v.cones == "not-force-closure"


def test_floats_are_read_exactly_as_the_doubles_they_are():
    # Forces along the line y = x. As doubles, 0.1 + 0.2 != 0.3: the second contact is
    # off the line by 2^-54, so the forces cannot balance (none); with the point exactly
    # on the line they balance (marginal). A tolerance would call both marginal.
    d = [[[1, 1, 0]], [[-1, -1, 0]]]
    assert cg.verdict([[0, 0, 0], [0.3, 0.3, 0]], directions=d).verdict == "marginal"
    assert cg.verdict([[0, 0, 0], [0.3, 0.1 + 0.2, 0]], directions=d).verdict == "none"
    # "0.3" is three tenths exactly, Fraction(0.3) the double: both on the line y = x.
    assert cg.verdict([[0, 0, 0], ["0.3", "3/10", 0]], directions=d).verdict == "marginal"
    assert cg.verdict([[0, 0, 0], [Fraction(0.3), 0.3, 0]], directions=d).verdict == "marginal"
    assert cg.verdict([[0, 0, 0], ["0.3", 0.3, 0]], directions=d).verdict == "none"


def test_numpy_inputs_of_every_float_width_up_to_double():
    for dtype in (np.float16, np.float32, np.float64):
        v = cg.verdict(CENTRES.astype(dtype), normals=INWARD.astype(dtype), mu=np.float64(0.5))
        assert v.verdict == "force-closure"
    v = cg.verdict(CENTRES.tolist(), normals=INWARD.astype(np.int64), mu=Fraction(1, 2), m=8)
    assert v.wrenches == 32


def test_explicit_directions_give_a_certificate_an_independent_check_accepts():
    # Three contacts of a triangular prism's side faces, each with three directions.
    points = [[1, 0, 0], [-1, 1, 0], [-1, -1, 0]]
    directions = [
        [[-2, 0, 1], [-2, 1, -1], [-2, -1, -1]],
        [[1, -1, 1], [1, -1, -1], [2, -1, 0]],
        [[1, 1, 1], [1, 1, -1], [2, 1, 0]],
    ]
    v = cg.verdict(points, directions=directions)
    assert v.cones is None
    assert v.verdict == exact_verdict(points, directions)
    check_certificate(points, directions, v.certificate)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(points=[[0, 0, float("nan")]], normals=[[1, 0, 0]], mu=1), "points[0][2]: NaN is not a finite number"),
        (dict(points=[[0, 0, float("inf")]], normals=[[1, 0, 0]], mu=1), "points[0][2]: inf is not a finite number"),
        (dict(points=[[0, 0, 0]], normals=[[0, 0, 0]], mu=1), "contacts[0].normal: the zero vector has no direction"),
        (dict(points=[[0, 0, 0]], normals=[[1, 0, 0]]), 'needs "mu"'),
        (dict(points=[[0, 0, 0]], normals=[[1, 0, 0]], mu="0"), "must be > 0"),
        (dict(points=[[0, 0, 0]], normals=[[1, 0, 0]], mu=1, m=2), "between 3 and 64"),
        (dict(points=[[0, 0, 0]], normals=[[1, 0, 0]], mu=1, m=65), "between 3 and 64"),
        (dict(points=[[0, 0, 0]], normals=[[1, 0, 0]], mu="half"), "'half' is not a number"),
        (dict(points=[[0, 0]], normals=[[1, 0, 0]], mu=1), "points[0]: expected 3 coordinates"),
        (dict(points=[[0, 0, 0]], normals=[[1, 0, 0], [1, 0, 0]], mu=1), "1 points but 2 normals"),
        (dict(points=[[0, 0, 0]], mu=1), "exactly one of normals or directions"),
        (dict(points=[[0, 0, 0]], normals=[[1, 0, 0]], directions=[[[1, 0, 0]]]), "exactly one"),
        (dict(points=[[0, 0, 0]], directions=[[[0, 0, 0]]]), "contacts[0].edges[0]: the zero vector"),
        (dict(points=[[0, 0, 0]], directions=[[]]), "contacts[0].edges: the list is empty"),
        (dict(points=[], normals=[], mu=1), "contacts: the list is empty"),
        (dict(points=[[True, 0, 0]], normals=[[1, 0, 0]], mu=1), "bool"),
        (dict(points=[[None, 0, 0]], normals=[[1, 0, 0]], mu=1), "found NoneType"),
        (dict(points="abc", normals=[[1, 0, 0]], mu=1), "points: expected a sequence"),
        (dict(points=[[0, 0, 1j]], normals=[[1, 0, 0]], mu=1), "found complex"),
    ],
)
def test_bad_input_raises_certify_grasp_error_with_its_place(kwargs, message):
    with pytest.raises(cg.CertifyGraspError) as e:
        cg.verdict(**kwargs)
    assert message in str(e.value)


def test_wider_than_double_numpy_floats_are_refused():
    wide = np.array([[0.0, 0.0, 0.0]], dtype=np.longdouble)
    if wide.dtype.itemsize <= 8:
        pytest.skip("longdouble is a double on this platform")
    with pytest.raises(cg.CertifyGraspError, match="do not fit a double"):
        cg.verdict(wide, normals=[[1, 0, 0]], mu=1)


def test_the_error_is_a_value_error():
    assert issubclass(cg.CertifyGraspError, ValueError)


@pytest.mark.parametrize("m", [2**70, -(2**70), "4", 4.0, True])
def test_a_bad_m_is_a_certify_grasp_error(m):
    with pytest.raises(cg.CertifyGraspError, match="^m: "):
        cg.verdict(CENTRES, normals=INWARD, mu="1/2", m=m)


def test_a_dyadic_float_and_the_decimal_it_prints_as_give_different_verdicts():
    # Two opposite forces along the line from (0, 0, 0) to (10, 1, 0): with 1/10 exactly
    # their lines coincide (equilibrium, marginal); the double 0.1 is 1/10 + 2^-54 / 10,
    # so the lines are parallel and distinct (no equilibrium). A verdict that rounded the
    # float to 1/10 would say marginal.
    points = [[0, 0, 0], [10, 1, 0]]
    assert Fraction(0.1) != Fraction(1, 10)
    assert cg.verdict(points, directions=[[[1, "0.1", 0]], [[-1, "-0.1", 0]]]).verdict == "marginal"
    v = cg.verdict(points, directions=[[[1, 0.1, 0]], [[-1, -0.1, 0]]])
    assert v.verdict == "none"
    assert Fraction(1, 36028797018963968) in v.certificate["separating"]


class _ItemIsItself:
    dtype = np.dtype("f8")

    def item(self):
        return self


class _ToListIsItself:
    dtype = np.dtype("f8")

    def tolist(self):
        return self


def test_array_likes_that_return_themselves_are_errors_not_crashes():
    # Each recursed until the stack overflowed and killed the interpreter (SIGSEGV).
    with pytest.raises(cg.CertifyGraspError, match=r"points\[0\]\[0\]: _ItemIsItself.item\(\)"):
        cg.verdict([[_ItemIsItself(), 0, 0]], normals=[[1, 0, 0]], mu=1)
    with pytest.raises(cg.CertifyGraspError, match=r"_ToListIsItself.tolist\(\) is not a list"):
        cg.verdict(_ToListIsItself(), normals=[[1, 0, 0]], mu=1)
