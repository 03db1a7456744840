"""certify_grasp: exact, certified grasp verdicts for float grasp planners.

The exact oracle of certify-grasp (Ponce et al., IJRR 1997) as Python functions, over the
same Rust library as the ``certify-grasp`` command line:

- ``verdict``: the exact force-closure verdict of one grasp, with its certificate;
- ``quality``: the exact Ferrari-Canny epsilon of one grasp, with its certificate;
- ``decide``: the oracle over a claims file (grasps, or regions), as ``certify-grasp oracle``;
- ``plan``: planned, proved regions of an object, as ``certify-grasp plan``;
- ``check``: the independent proof checker, as ``certify-grasp check``.

Numbers are exact. A Python ``float`` (or numpy float64) is read as the dyadic rational it
is (every finite double is one), never rounded again; ``int``, ``fractions.Fraction`` and
strings such as ``"1/3"``, ``"0.1"`` (one tenth, exactly) or ``"1e-3"`` are accepted too.
NaN and infinities are refused. Exact results are ``fractions.Fraction``.

Errors are ``CertifyGraspError`` (a ``ValueError``) with the command line's message.
"""

import math
import os
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Dict, List, Optional

from . import _native
from ._native import CertifyGraspError

__all__ = [
    "CertifyGraspError",
    "GraspQuality",
    "GraspVerdict",
    "ProofCheck",
    "check",
    "decide",
    "plan",
    "quality",
    "repair",
    "verdict",
]


@dataclass(frozen=True)
class GraspVerdict:
    """The exact verdict of a grasp and its certificate.

    ``verdict`` is ``"force-closure"``, ``"marginal"`` or ``"none"`` for the primitive
    directions used (the inscribed pyramids of ``mu`` for normals); ``cones`` says what the
    certificate proves for the true Coulomb cones (``"force-closure"``,
    ``"not-force-closure"``, ``"none"`` or ``"undecided"``; ``None`` for explicit
    directions). ``certificate`` is a dict as ``certify-grasp fc --certificate`` writes it,
    numbers as ``Fraction``: ``basis`` and positive ``multipliers`` (force closure),
    ``equilibrium`` and ``separating`` (marginal), or ``separating`` (none).
    """

    verdict: str
    cones: Optional[str]
    contacts: int
    wrenches: int
    rank: int
    certificate: Dict[str, Any]


@dataclass(frozen=True)
class GraspQuality:
    """The exact Ferrari-Canny quality of a grasp (docs/FORMATS.md, "Quality").

    ``epsilon_squared`` (a ``Fraction``) is the squared radius of the largest ball about
    the origin inside the wrench set of ``metric``: ``"l1"`` (the hull of the union of the
    unit contact wrenches) or ``"linf"`` (the Minkowski sum of each contact's hull with the
    origin); 0 exactly when the grasp is not force closure. ``epsilon`` is its square root
    as a float, for display. Wrenches are ``(f, (x - centre) x f / torque_scale)``;
    ``forces`` are the forces used per contact (rational unit vectors strictly inside the
    cones for normals, the given directions otherwise). ``facets`` counts the hull's
    facets, ``closest_facet`` is the nearest one (``normal`` y with ``y . w <= 1``, and the
    hull points on it), and ``certificate`` is the checkable evidence as
    ``certify-grasp fc --quality --certificate`` writes it.
    """

    metric: str
    epsilon_squared: Fraction
    epsilon: float
    centre: List[Fraction]
    torque_scale: Fraction
    forces: List[List[List[Fraction]]]
    facets: int
    closest_facet: Optional[Dict[str, Any]]
    certificate: Dict[str, Any]


@dataclass(frozen=True)
class ProofCheck:
    """The checker's answer: ``verified`` with the ``claims`` it verified and the whole
    verified claim in ``lines`` (as ``certify-grasp check`` prints it), or not, with the
    ``reason`` (the first failure)."""

    verified: bool
    claims: List[str]
    lines: List[str]
    reason: Optional[str]


def verdict(points, normals=None, directions=None, mu=None, m=4) -> GraspVerdict:
    """The exact force-closure verdict of a grasp of hard-finger contacts.

    ``points``: n contact points, shape (n, 3) (a numpy array or nested sequences).
    Give exactly one of:

    - ``normals``: n inward normals (any non-zero length); each contact's forces are the
      rational ``m``-sided pyramid inscribed in the Coulomb cone of ``mu`` (strictly inside
      it), as for a ``normal`` contact of a contact file;
    - ``directions``: per contact, its primitive force directions (a (k, 3) array each, or an
      (n, k, 3) array), used as given (for instance a float tool's own pyramid edges).

    Every finite float64 is read exactly as the dyadic rational it is; ints, Fractions and
    strings such as ``"1/3"`` are accepted. ``mu`` > 0 is needed with ``normals``; ``m`` is
    3 to 64.
    """
    return GraspVerdict(**_native.verdict(points, normals, directions, mu, m))


def quality(
    points, normals=None, directions=None, mu=None, m=4, metric="l1", centre=None, torque_scale=None
) -> GraspQuality:
    """The exact Ferrari-Canny epsilon of a grasp of hard-finger contacts.

    ``points``, ``normals``, ``directions``, ``mu`` and ``m`` are as for ``verdict``; with
    ``normals`` the forces are rational unit vectors near the edges of the inscribed
    pyramid, each exactly strictly inside the cone. ``metric`` is ``"l1"`` or ``"linf"``.
    Torques are taken about ``centre`` (default: the contact points' centroid) and divided
    by ``torque_scale`` (default: the largest distance from the centre to a contact point,
    from below within 1/1000). Every number is read exactly, as for ``verdict``.
    """
    if metric not in ("l1", "linf"):
        raise CertifyGraspError(f"metric: {metric!r} is not 'l1' or 'linf'")
    return GraspQuality(
        **_native.quality(points, normals, directions, mu, m, metric, centre, torque_scale)
    )


def decide(claims, base=None) -> Dict[str, Any]:
    """The exact oracle over claims, as ``certify-grasp oracle --json`` (and ``--regions``).

    ``claims`` is the path of a claims file, or a dict shaped like one (docs/FORMATS.md):
    with ``"grasps"``, claims about single grasps; with ``"regions"``, claims about regions
    (boxes in our face coordinates, or rectangles in object coordinates on faces named by
    the mesh's polygon index or a point). In a dict, floats are read exactly, and relative
    object paths start from ``base`` (default: the current directory; for a file, the
    file's directory).

    Returns the report as a dict, exact numbers as ``Fraction``. For grasps: ``grasps``
    (per grasp ``name``, ``claimed``, ``exact``, ``cones``, ``agree``,
    ``refuted_for_cones``), ``confusion`` (``confusion[claimed][exact]``),
    ``disagreements``, ``refuted_for_cones``. For regions: ``regions`` with ``status``
    (``VERIFIED``, ``REFUTED``, ``UNDECIDED``) and the counterexample vertex.
    """
    if isinstance(claims, (bytes, os.PathLike)):
        claims = os.fsdecode(claims)
    return _native.decide(claims, None if base is None else _path(base, "base"))


def _argument(value) -> str:
    if isinstance(value, float) and math.isfinite(value):
        # The exact value of the double, as the command line reads p/q (NaN and the
        # infinities go to the command line as written, which refuses them).
        value = Fraction(value)
    return str(value)


def _path(value, what: str) -> str:
    try:
        return os.fsdecode(value)
    except TypeError:
        raise CertifyGraspError(
            f"{what}: expected a path (str, bytes or os.PathLike), found {type(value).__name__}"
        ) from None


def plan(object_path, mu, m, top=None, out=None, **options) -> Dict[str, Any]:
    """Plans and proves grasps of a polyhedron, as ``certify-grasp plan``.

    ``object_path``: an OFF, OBJ or STL file; ``mu``: the friction coefficient (exact:
    ``"1/4"``, ``Fraction(1, 4)`` or a float, read exactly); ``m``: the pyramid's sides;
    ``top``: keep the best ``top`` regions; ``out``: a directory for the records and one
    proof file per region (``certify-grasp check`` or ``check`` verifies them). Every other
    option of ``certify-grasp plan --help`` is a keyword: ``method="fm"``,
    ``pyramids="shrunk"``, ``threads=1`` (``--pyramids shrunk``, ``--threads 1``); the
    default pyramids are ``"best"``, as on the command line.

    Returns the plan's result (``result.json``) as a dict, exact numbers as ``Fraction``:
    ``manifest``, ``complete``, ``summary`` and ``regions``, best first.
    """
    args = [_path(object_path, "object_path"), "--mu", _argument(mu), "--cone", str(m), "--quiet"]
    if top is not None:
        args += ["--top", str(top)]
    if out is not None:
        args += ["--out", str(out)]
    known = set(_native.plan_options()) - {"mu", "cone", "top", "out", "help"}
    for key in options:
        if key.replace("_", "-") not in known:
            raise TypeError(
                f"plan() got an unexpected keyword argument '{key}' "
                f"(the options: {', '.join(sorted(k.replace('-', '_') for k in known))})"
            )
    for key, value in options.items():
        flag = "--" + key.replace("_", "-")
        if value is True:
            args.append(flag)
        elif value is not None and value is not False:
            args += [flag, _argument(value)]
    return _native.plan(args)


def repair(mesh_path, out_path, hull=False) -> Dict[str, Any]:
    """Repairs a mesh exactly, as ``certify-grasp repair MESH -o OUT.off``: equal vertices
    welded, zero-area and repeated polygons dropped, edges split at T-junctions, polygons
    oriented; no vertex moves. Writes ``out_path`` (an exact OFF file) and the report beside
    it (``OUT.repair.json``), and returns that report as a dict: both files' SHA-256 and
    ``changes``, every change with the input polygon it concerns. A mesh these changes do
    not make plannable raises ``CertifyGraspError`` naming the place. With ``hull=True``
    the mesh repaired is the exact convex hull of all its vertices (``--hull``: a convex
    decomposition becomes one solid), and the report has ``hull``.
    """
    if not isinstance(hull, bool):
        raise TypeError(f"hull must be True or False, not {hull!r}")
    return _native.repair(_path(mesh_path, "mesh_path"), _path(out_path, "out_path"), hull)


def check(proof_path, object=None) -> ProofCheck:
    """Verifies a proof file independently of the planner, as ``certify-grasp check``.

    ``object`` reads that object file instead of the one the proof names (its hash is still
    checked). A proof that is wrong, truncated or not a proof is not verified (``reason``
    says why); a file that cannot be read at all raises ``CertifyGraspError``.
    """
    result = _native.check(
        _path(proof_path, "proof_path"), None if object is None else _path(object, "object")
    )
    return ProofCheck(**result)
