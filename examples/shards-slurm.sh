#!/usr/bin/env bash
# A Slurm job array planning OBJECT in shards (one array task each), then a merge job.
#
#   N=16
#   jid=$(sbatch --parsable --array=0-$((N - 1)) examples/shards-slurm.sh plan OBJECT OUT --mu 1/4)
#   sbatch --dependency=afterok:${jid%%;*} examples/shards-slurm.sh merge "$N" OUT
#
# Task $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT runs
#   certify-grasp plan OBJECT --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --out OUT.shard-ID --resume
# on the task's CPUs. When Slurm ends a task at its time limit (SIGTERM), plan commits the
# records it finished and exits 143; `scontrol requeue` (or submitting the array again)
# resumes it. The merge job writes OUT: the result of one run. Run from the directory the
# object path is relative to (the manifests name it as given).
#SBATCH --job-name=certify-grasp
#SBATCH --cpus-per-task=2
#SBATCH --output=certify-grasp-%A_%a.log
set -euo pipefail
bin=${CERTIFY_GRASP:-certify-grasp}
mode=${1:?usage: shards-slurm.sh plan OBJECT OUT [plan options] | merge N OUT}
shift
case "$mode" in
  plan)
    object=$1
    out=$2
    shift 2
    : "${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=0-N-1}"
    : "${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=0-N-1}"
    if [[ -n ${SLURM_ARRAY_TASK_STEP:-} && ${SLURM_ARRAY_TASK_STEP} != 1 ]]; then
      echo "give the array as A-B without a step (:${SLURM_ARRAY_TASK_STEP}): task ids are shard numbers" >&2
      exit 2
    fi
    index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
    exec "$bin" plan "$object" --shard "$index/$SLURM_ARRAY_TASK_COUNT" \
      --out "$out.shard-$index" --resume --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
    ;;
  merge)
    n=$1
    out=$2
    dirs=()
    for ((i = 0; i < n; i++)); do dirs+=("$out.shard-$i"); done
    exec "$bin" merge "${dirs[@]}" --out "$out"
    ;;
  *)
    echo "unknown mode '$mode': plan or merge" >&2
    exit 2
    ;;
esac
