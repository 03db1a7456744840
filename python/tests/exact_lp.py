"""An exact force-closure decision in pure Python (fractions), independent of the library:
Gaussian elimination for the rank and a phase-I simplex with Bland's rule for feasibility.
The tests compare ``certify_grasp.verdict`` with it."""

from fractions import Fraction
from typing import List, Sequence

Vector = List[Fraction]


def cross(p: Sequence[Fraction], f: Sequence[Fraction]) -> Vector:
    return [
        p[1] * f[2] - p[2] * f[1],
        p[2] * f[0] - p[0] * f[2],
        p[0] * f[1] - p[1] * f[0],
    ]


def wrenches(points, directions) -> List[Vector]:
    """The primitive wrenches (f, p x f), contact by contact, direction by direction."""
    out = []
    for p, ds in zip(points, directions):
        p = [Fraction(x) for x in p]
        for d in ds:
            f = [Fraction(x) for x in d]
            out.append(f + cross(p, f))
    return out


def rank(rows: List[Vector]) -> int:
    m = [list(r) for r in rows]
    r = 0
    cols = len(m[0]) if m else 0
    for c in range(cols):
        pivot = next((i for i in range(r, len(m)) if m[i][c] != 0), None)
        if pivot is None:
            continue
        m[r], m[pivot] = m[pivot], m[r]
        for i in range(len(m)):
            if i != r and m[i][c] != 0:
                k = m[i][c] / m[r][c]
                m[i] = [a - k * b for a, b in zip(m[i], m[r])]
        r += 1
    return r


def feasible(a: List[Vector], b: Vector) -> bool:
    """Whether some x >= 0 has a x = b: phase I of the simplex method (minimise the sum of
    artificial variables), Bland's rule so that it terminates."""
    m, n = len(a), len(a[0])
    rows = []
    for i in range(m):
        sign = -1 if b[i] < 0 else 1
        rows.append([sign * x for x in a[i]] + [Fraction(int(j == i)) for j in range(m)] + [sign * b[i]])
    basis = [n + i for i in range(m)]
    total = n + m

    def cost(j: int) -> int:
        return 1 if j >= n else 0

    while True:
        entering = None
        for j in range(total):
            reduced = cost(j) - sum(cost(basis[i]) * rows[i][j] for i in range(m))
            if reduced < 0:
                entering = j
                break
        if entering is None:
            break
        leave = None
        for i in range(m):
            if rows[i][entering] > 0:
                ratio = rows[i][-1] / rows[i][entering]
                if leave is None or ratio < leave[0] or (ratio == leave[0] and basis[i] < basis[leave[1]]):
                    leave = (ratio, i)
        # Phase I is bounded below by 0, so some row limits the entering variable.
        _, r = leave
        p = rows[r][entering]
        rows[r] = [x / p for x in rows[r]]
        for i in range(m):
            if i != r and rows[i][entering] != 0:
                k = rows[i][entering]
                rows[i] = [x - k * y for x, y in zip(rows[i], rows[r])]
        basis[r] = entering
    return sum(rows[i][-1] for i in range(m) if basis[i] >= n) == 0


def exact_verdict(points, directions) -> str:
    """force-closure: rank 6 and a strictly positive combination equal to zero (lambda >= 1
    after scaling); marginal: a non-negative, non-zero combination equal to zero; none."""
    w = wrenches(points, directions)
    columns = [[w[j][i] for j in range(len(w))] for i in range(6)]
    if rank(w) == 6:
        # lambda = 1 + mu, mu >= 0: W mu = -W 1.
        minus_sum = [-sum(row) for row in columns]
        if feasible(columns, minus_sum):
            return "force-closure"
    one = [Fraction(1)] * len(w)
    if feasible(columns + [one], [Fraction(0)] * 6 + [Fraction(1)]):
        return "marginal"
    return "none"


def check_certificate(points, directions, certificate) -> None:
    """Asserts that a certificate proves its verdict for these wrenches, exactly."""
    w = wrenches(points, directions)
    combine = lambda lam: [sum(l * wj[i] for l, wj in zip(lam, w)) for i in range(6)]
    dot = lambda h, wj: sum(a * b for a, b in zip(h, wj))
    kind = certificate["verdict"]
    if kind == "force-closure":
        lam = certificate["multipliers"]
        assert len(lam) == len(w) and all(x > 0 for x in lam)
        assert combine(lam) == [0] * 6
        assert rank([w[j] for j in certificate["basis"]]) == 6
    elif kind == "marginal":
        lam = certificate["equilibrium"]
        assert all(x >= 0 for x in lam) and any(x > 0 for x in lam)
        assert combine(lam) == [0] * 6
        h = certificate["separating"]
        assert any(x != 0 for x in h) and all(dot(h, wj) >= 0 for wj in w)
    else:
        h = certificate["separating"]
        assert all(dot(h, wj) > 0 for wj in w)
