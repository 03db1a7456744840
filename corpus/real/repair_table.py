#!/usr/bin/env python3
"""What certify-grasp makes of each mesh here (standard library only).

For every *.stl / *.obj file next to this script (or the files given as arguments): does
`faces` read it as it is; does `repair` make it loadable (and how many faces the result
has); for the refused ones, does `repair --hull` (its exact convex hull); and what
`plan --top 10` at the default mu = 1/2 and pyramids finds on the first of these that loads,
within a time limit. Prints a Markdown table; every cell is what the binary printed or
measured, nothing is typed in by hand.

    python3 repair_table.py [--binary PATH] [--limit SECONDS] [FILE ...]

The binary defaults to ../../target/release/certify-grasp (build it with
`cargo build --release`); the limit (seconds of wall time per plan) to 120.
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run(binary, args, limit=None):
    """(exit code or None on timeout, stdout, stderr, wall seconds)."""
    start = time.monotonic()
    try:
        done = subprocess.run([binary] + args, capture_output=True, text=True, timeout=limit)
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        return None, out, "", time.monotonic() - start
    return done.returncode, done.stdout, done.stderr, time.monotonic() - start


def face_count(binary, path):
    """(faces after merging, convex) of a mesh `faces` reads, or the error's first line."""
    code, out, err, _ = run(binary, ["faces", path, "--json"])
    if code != 0:
        return None, err.strip().splitlines()[0] if err.strip() else "exit %s" % code
    data = json.loads(out)
    return data["face_count"], data.get("convex")


def short(text, width=90):
    text = text.replace("|", "\\|")
    return text if len(text) <= width else text[: width - 3] + "..."


def plan_cell(binary, path, limit):
    code, out, err, wall = run(binary, ["plan", path, "--top", "10", "--quiet", "--json"], limit)
    if code is None:
        return "not finished in %d s" % limit
    if code != 0:
        return short("exit %d: %s" % (code, err.strip().splitlines()[-1] if err.strip() else ""))
    result = json.loads(out)
    regions = result["regions"]
    if not regions:
        return "no region (%.0f s)" % wall
    best = regions[0]
    return "%d regions, best value %.3g (%.0f s)" % (len(regions), float_of(best["optimum"]), wall)


def float_of(text):
    if "/" in text:
        n, d = text.split("/")
        return int(n) / int(d)
    return float(text)


def main():
    args = sys.argv[1:]
    binary = os.path.join(HERE, "..", "..", "target", "release", "certify-grasp")
    limit = 120
    if "--binary" in args:
        i = args.index("--binary")
        binary = args[i + 1]
        del args[i : i + 2]
    if "--limit" in args:
        i = args.index("--limit")
        limit = int(args[i + 1])
        del args[i : i + 2]
    binary = os.path.abspath(binary)
    if not args:
        # The meshes here by their names, as the table shows them.
        os.chdir(HERE)
    files = args or sorted(f for f in os.listdir(HERE) if re.search(r"\.(stl|obj)$", f))
    print("| file | as is | after `repair` | after `repair --hull` | `plan --top 10` (mu = 1/2) on the first that loads |")
    print("|---|---|---|---|---|")
    scratch = tempfile.mkdtemp(prefix="repair-table-")
    for path in files:
        name = os.path.basename(path)
        cells = []
        loadable = None
        faces, convex = face_count(binary, path)
        if faces is not None:
            cells.append("loads: %d faces, convex %s" % (faces, "yes" if convex else "no"))
            loadable = path
        else:
            cells.append("refused: " + short(convex))
        for label, extra in [("repair", []), ("hull", ["--hull"])]:
            out_path = os.path.join(scratch, "%s.%s.off" % (name, label))
            code, _, err, wall = run(binary, ["repair", path, "-o", out_path] + extra)
            if code != 0:
                cells.append("refused: " + short(err.strip().splitlines()[0] if err.strip() else ""))
                continue
            faces, convex = face_count(binary, out_path)
            if faces is None:
                cells.append("written, but refused: " + short(convex))
                continue
            cells.append("%d faces, convex %s (%.1f s)" % (faces, "yes" if convex else "no", wall))
            if loadable is None:
                loadable = out_path
        cells.append(plan_cell(binary, loadable, limit) if loadable else "-")
        print("| `%s` | %s |" % (name, " | ".join(cells)))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
