#!/usr/bin/env sh
# Plans OBJECT in N shards run by GNU parallel (one job per core), then merges them into the
# plan directory OUT: the same result.json, proofs and records as one `plan --out OUT`.
#
#   examples/shards-parallel.sh OBJECT N OUT [plan options...]
#   examples/shards-parallel.sh corpus/objects/octahedron.off 4 octa --mu 1/4
#
# Shard i plans the quadruples of index i modulo N into OUT.shard-i/ with --resume, so a
# re-run after a failure or an interruption (SIGINT, SIGTERM) goes on where each shard
# stopped. The shards' own tables go to OUT.shards.log; the merged table to stdout.
# Environment: CERTIFY_GRASP (the binary, default `certify-grasp` on PATH), JOBS (parallel
# jobs, default one per core), THREADS (worker threads per shard, default 1).
set -eu
if [ "$#" -lt 3 ]; then
  echo "usage: $0 OBJECT N OUT [plan options...]" >&2
  exit 2
fi
object=$1
n=$2
out=$3
shift 3
bin=${CERTIFY_GRASP:-certify-grasp}
jobs=${JOBS:-100%}
threads=${THREADS:-1}
# -q quotes every word, so paths and options with spaces pass through; --halt stops the
# other shards as soon as one fails (exit 2: bad input).
seq 0 $((n - 1)) | parallel -q --jobs "$jobs" --halt now,fail=1 \
  "$bin" plan "$object" --shard "{}/$n" --out "$out.shard-{}" --resume --quiet \
  --threads "$threads" "$@" >"$out.shards.log"
shards=$(seq 0 $((n - 1)) | sed "s|^|$out.shard-|")
# shellcheck disable=SC2086 # one word per shard directory
"$bin" merge $shards --out "$out"
