"""What `certify_grasp.verdict` costs from Python against the same work in Rust.

Run from the repository root, with the package installed:

    python python/bench/bench_verdict.py

It writes random four-finger grasps (float64 points and normals, mu 1/2, m 4) to
target/verdict-grasps.json, times `certify_grasp.verdict` on numpy arrays (CPU time, best of
5 rounds, so that other work on a shared machine does not count),
runs `cargo bench --bench verdict_call` on the same grasps (the same library calls from Rust,
including the exact reading of every float64) and prints both and their ratio.
"""

import json
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import certify_grasp as cg

REPO = Path(__file__).resolve().parents[2]
GRASPS = 200
ROUNDS = 5


def grasps(rng):
    """Contacts near the regular tetrahedron's face centres, normals roughly inward."""
    centres = np.array([[-1, -1, -1], [-1, 1, 1], [1, -1, 1], [1, 1, -1]], dtype=float) / 3
    out = []
    for _ in range(GRASPS):
        points = centres + rng.normal(scale=0.1, size=(4, 3))
        normals = -3 * centres + rng.normal(scale=0.3, size=(4, 3))
        out.append({"points": points, "normals": normals, "mu": 0.5, "m": 4})
    return out


def main():
    rng = np.random.default_rng(15)
    cases = grasps(rng)
    path = REPO / "target" / "verdict-grasps.json"
    path.parent.mkdir(exist_ok=True)
    path.write_text(json.dumps([
        {"points": g["points"].tolist(), "normals": g["normals"].tolist(), "mu": g["mu"], "m": g["m"]}
        for g in cases
    ]))
    best = float("inf")
    names = []
    for _ in range(ROUNDS):
        start = time.process_time()
        names = [cg.verdict(g["points"], normals=g["normals"], mu=g["mu"], m=g["m"]).verdict for g in cases]
        best = min(best, time.process_time() - start)
    python_us = best / GRASPS * 1e6
    counts = {v: names.count(v) for v in ("force-closure", "marginal", "none")}
    print(f"python: {GRASPS} grasps, best of {ROUNDS}: {python_us:.1f} us CPU per grasp {counts}")
    rust = subprocess.run(
        ["cargo", "bench", "--quiet", "--bench", "verdict_call", "--", str(path)],
        cwd=REPO, capture_output=True, text=True, check=True,
    ).stdout.strip()
    print(rust)
    rust_us = float(re.search(r"([0-9.]+) us CPU per grasp", rust).group(1))
    rust_counts = re.search(r"force-closure (\d+), marginal (\d+), none (\d+)", rust).groups()
    if tuple(int(c) for c in rust_counts) != tuple(counts.values()):
        sys.exit("the verdicts differ between Python and Rust")
    print(f"ratio python / rust: {python_us / rust_us:.2f}")


if __name__ == "__main__":
    main()
