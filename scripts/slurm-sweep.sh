#!/usr/bin/env bash
# Run a cempack job file on Slurm as a job array: one array task per job line, then one
# dependent job that merges the sweep parts. Recipes: docs/batch.md.
#
# A job file is either `cempack sweep ... --emit-jobs` output (one JSON job per line) or
# `cempack generate --emit-jobs ...` output (one shell command line per DEM run).
#
#   scripts/slurm-sweep.sh submit JOBS OUTDIR [SBATCH_OPTION...]
#       submits the array (task k runs line k) and the merge job; the merged sweep is
#       OUTDIR/sweep.csv, the task logs OUTDIR/slurm-*.log.
#   scripts/slurm-sweep.sh task JOBS OUTDIR
#       the body of one array task: runs line $SLURM_ARRAY_TASK_ID (1-based, blank lines
#       not counted); a sweep line writes OUTDIR/part-NNNNNN.csv.
#   scripts/slurm-sweep.sh merge JOBS OUTDIR
#       joins the parts into OUTDIR/sweep.csv, in sweep order (checks that none is missing).
#
# The program run is $CEMPACK (default: cempack on the PATH).
set -euo pipefail

usage() {
  echo "usage: $0 submit|task|merge JOBS OUTDIR [SBATCH_OPTION...]" >&2
  exit 2
}
[ $# -ge 3 ] || usage
mode=$1 jobs=$2 out=$3
shift 3
cempack=${CEMPACK:-cempack}
[ -f "$jobs" ] || { echo "$0: job file $jobs: not found" >&2; exit 2; }

# Job lines without blank lines, so that line k is array task k.
job_lines() { grep -v '^[[:space:]]*$' "$jobs" || true; }
n_jobs=$(job_lines | wc -l)
n_sweep=$(job_lines | grep -c '^[[:space:]]*{' || true)

case $mode in
submit)
  [ "$n_jobs" -ge 1 ] || { echo "$0: $jobs has no job lines" >&2; exit 2; }
  mkdir -p "$out"
  array=$(sbatch --parsable --job-name=cempack-jobs --array="1-$n_jobs" \
    --output="$out/slurm-%A_%a.log" "$@" "$0" task "$jobs" "$out")
  array=${array%%;*}
  echo "array job $array: $n_jobs task(s)"
  if [ "$n_sweep" -ge 1 ]; then
    merge=$(sbatch --parsable --job-name=cempack-merge --dependency="afterok:$array" \
      --output="$out/slurm-merge-%j.log" "$@" "$0" merge "$jobs" "$out")
    echo "merge job ${merge%%;*}: writes $out/sweep.csv after the array succeeds"
  fi
  ;;
task)
  id=${SLURM_ARRAY_TASK_ID:?"task mode needs SLURM_ARRAY_TASK_ID (1..$n_jobs)"}
  if ! [[ $id =~ ^[0-9]+$ ]] || [ "$id" -lt 1 ] || [ "$id" -gt "$n_jobs" ]; then
    echo "$0: SLURM_ARRAY_TASK_ID=$id is not a line of $jobs (1..$n_jobs)" >&2
    exit 2
  fi
  line=$(job_lines | sed -n "${id}p")
  mkdir -p "$out"
  if [[ $line =~ ^[[:space:]]*\{ ]]; then
    part=$(printf '%s/part-%06d.csv' "$out" "$id")
    # Written under a temporary name, so that a killed task leaves no partial part.
    printf '%s\n' "$line" | "$cempack" sweep --jobs /dev/stdin --out "$part.tmp"
    mv "$part.tmp" "$part"
  else
    bash -c "$line"
  fi
  ;;
merge)
  [ "$n_sweep" -ge 1 ] || { echo "$0: $jobs has no sweep jobs: nothing to merge" >&2; exit 0; }
  shopt -s nullglob
  parts=("$out"/part-*.csv)
  if [ "${#parts[@]}" -ne "$n_sweep" ]; then
    echo "$0: ${#parts[@]} part(s) in $out for $n_sweep sweep job(s): run the missing tasks" >&2
    exit 1
  fi
  "$cempack" sweep --merge "${parts[@]}" --out "$out/sweep.csv"
  echo "merged ${#parts[@]} part(s) into $out/sweep.csv"
  ;;
*)
  usage
  ;;
esac
