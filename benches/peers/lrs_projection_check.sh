#!/usr/bin/env bash
# Cross-checks `certify-grasp project --method tuple` against lrs on bounded H-polytopes:
# lrs enumerates the vertices of P, they are projected by dropping the eliminated (last)
# coordinates, lrs computes the H-representation of their hull, and both descriptions are
# put in canonical form by certify-grasp (a zero column is added and eliminated, which
# changes nothing but canonicalises, equalities included) and compared byte for byte.
#
#   benches/peers/lrs_projection_check.sh KEEP P.ine [P2.ine ...]
#
# KEEP is the number of leading variables kept (8 for the concurrent-grasp polytopes P_s of
# `certify-grasp polytope`, whose last three variables are the focus point). Exit 1 if any
# file differs. Needs lrs (benches/peers/install.sh), python3 and a release build.
set -euo pipefail
keep=$1; shift
bin="$(dirname "$0")/../../target/release/certify-grasp"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
for input in "$@"; do
  dim=$(awk '/^begin/{getline; print $2 - 1; exit}' "$input")
  eliminate=$(seq -s, $((keep + 1)) "$dim")
  lrs "$input" > "$work/vertices.ext" 2>/dev/null
  python3 - "$work" "$keep" <<'PY'
import subprocess, sys
work, keep = sys.argv[1], int(sys.argv[2])
def body(text):
    lines = text.split('\n')
    b, e = lines.index('begin'), lines.index('end')
    head = [l for l in lines[:b] if l.strip() and not l.startswith('*')]
    rows = [l.split() for l in lines[b + 1:e] if l.strip() and not l.startswith('*')]
    return head, rows
_, rows = body(open(f'{work}/vertices.ext').read())
if any(r[0] != '1' for r in rows):
    sys.exit('the polytope has rays: only bounded polytopes are checked')
points = sorted({' '.join(r[:keep + 1]) for r in rows})
with open(f'{work}/points.ext', 'w') as f:
    f.write(f'V-representation\nbegin\n{len(points)} {keep + 1} rational\n')
    f.write('\n'.join(points) + '\nend\n')
hull = subprocess.run(['lrs', f'{work}/points.ext'], capture_output=True, text=True, check=True).stdout
head, rows = body(hull)
with open(f'{work}/hull.ine', 'w') as f:
    f.write('\n'.join(head + ['begin', f'{len(rows)} {keep + 2} rational']))
    f.write('\n' + '\n'.join(' '.join(r + ['0']) for r in rows) + '\nend\n')
PY
  "$bin" project "$work/hull.ine" --eliminate $((keep + 1)) --method tuple -o "$work/lrs.ine"
  "$bin" project "$input" --eliminate "$eliminate" --method tuple -o "$work/ours.ine"
  if diff <(grep -v '^\*' "$work/lrs.ine") <(grep -v '^\*' "$work/ours.ine") > /dev/null; then
    echo "$input: same as lrs"
  else
    echo "$input: DIFFERS from lrs"; status=1
  fi
done
exit $status
