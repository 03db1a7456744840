"""Writes graspit.json: Ferrari-Canny epsilons as a GraspIt-style float tool
computes them (unit pyramid edges in float64, the wrench hull by scipy's qhull, epsilon the
distance to its nearest facet), for `certify-grasp oracle --quality`. Torques about the
origin, torque scale 1. Run with a Python that has numpy and scipy."""

import json
from fractions import Fraction

import numpy as np
from scipy.spatial import ConvexHull


def unit_pyramid(normal, mu, m):
    n = np.array(normal, dtype=float)
    n /= np.linalg.norm(n)
    t1 = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    t1 /= np.linalg.norm(t1)
    t2 = np.cross(n, t1)
    edges = []
    for j in range(m):
        a = (2 * j + 1) * np.pi / m
        e = n + mu * (np.cos(a) * t1 + np.sin(a) * t2)
        edges.append(e / np.linalg.norm(e))
    return edges


def epsilon(points, edge_lists):
    w = [np.concatenate([e, np.cross(p, e)]) for p, es in zip(points, edge_lists) for e in es]
    hull = ConvexHull(np.array(w))
    return float(np.min(-hull.equations[:, -1]))


def exact(x):
    """The double x exactly, as p/q (what the tool computed with, not its decimal)."""
    return str(Fraction(float(x)))


def grasp(name, points, normals, mu=0.5, m=4):
    edges = [unit_pyramid(n, mu, m) for n in normals]
    return {
        "name": name,
        "epsilon": repr(epsilon(np.array(points, dtype=float), edges)),
        "contacts": [
            {"point": [exact(x) for x in p], "edges": [[exact(x) for x in e] for e in es]}
            for p, es in zip(points, edges)
        ],
    }


third = 1 / 3
claims = {
    "tool": "GraspIt-style epsilon: float64 unit pyramids (mu 0.5, m 4), scipy qhull",
    "metric": "l1",
    "centre": ["0", "0", "0"],
    "torque_scale": "1",
    "grasps": [
        grasp(
            "tetrahedron face centres",
            [[-third] * 3, [-third, third, third], [third, -third, third], [third, third, -third]],
            [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]],
        ),
        grasp(
            "cube, four side faces",
            [[1, 0.2, 0], [-1, -0.2, 0], [0.3, 1, 0.1], [-0.3, -1, -0.1]],
            [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0]],
        ),
        grasp(
            "cube, three faces and a corner push (no closure)",
            [[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1]],
            [[-1, 0, 0], [0, -1, 0], [0, 0, -1], [-1, -1, -1]],
        ),
    ],
}
with open("graspit.json", "w") as f:
    json.dump(claims, f, indent=1)
    f.write("\n")
