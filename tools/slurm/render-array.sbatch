#!/bin/bash
# Renders one chunk of a hashire frame sequence per Slurm array task.
#
#   sbatch --array=0-15 tools/slurm/render-array.sbatch SCRIPT PATTERN [RENDER OPTIONS...]
#
# e.g.
#   HASHIRE=$PWD/build/tools/hashire sbatch --array=0-15 --cpus-per-task=8 \
#     tools/slurm/render-array.sbatch scenes/demo.txt "$PWD/out/demo.####.exr" --png --spp 64
#
# Array task I renders `hashire render SCRIPT -o PATTERN --chunk I/N RENDER OPTIONS...`: the I-th of
# N contiguous parts of the frame range (of the --frames range, if one is given), so the array's
# indices must be 0..N-1. Frames are written atomically and, with --resume, a task that is run again
# (after a failure, a preemption, a timeout) skips frames whose files are complete and were made with
# the same settings, so resubmitting the same command finishes a sequence.
#
# Arguments (positional, after the batch script's name):
#   SCRIPT              the command script (default: $HASHIRE_SCRIPT)
#   PATTERN             the output pattern, `####` or `%04d` is the frame number; use an absolute
#                       path or submit from the folder it is relative to (default: $HASHIRE_OUTPUT)
#   RENDER OPTIONS...   passed to `hashire render` as they are, after $HASHIRE_RENDER_OPTS
# Environment (sbatch passes the submitting shell's environment to the job by default):
#   HASHIRE             the hashire executable (default: `hashire` on PATH)
#   HASHIRE_CHUNKS      N, the number of chunks. Default: the array's size, allowed only when the
#                       array is the whole 0..N-1; set it when you submit a subset, e.g.
#                       HASHIRE_CHUNKS=16 sbatch --array=3,7 ... to redo chunks 3 and 7 of 16
#   HASHIRE_RENDER_OPTS extra render options, split on spaces (e.g. "--width 640 --height 360 -q")
#   HASHIRE_RESUME      auto (default): pass --resume when this hashire has it; 1: require it;
#                       0: leave it out (every frame of the chunk is rendered and overwritten)
# Unless the options contain --threads, the render uses --threads $SLURM_CPUS_PER_TASK (Slurm does
# not always confine a task to its CPUs; the image does not depend on the thread count).
#
# The #SBATCH lines below are defaults; options given to sbatch on its command line win.
#SBATCH --job-name=hashire-render
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --output=hashire-render-%A_%a.log
set -euo pipefail

fail() { echo "render-array: error: $*" >&2; exit 2; }

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  fail "SLURM_ARRAY_TASK_ID is not set: submit this as a job array, e.g." \
       "sbatch --array=0-15 render-array.sbatch SCRIPT PATTERN [RENDER OPTIONS...]"
fi

script=${1:-${HASHIRE_SCRIPT:-}}
pattern=${2:-${HASHIRE_OUTPUT:-}}
[ $# -gt 0 ] && shift
[ $# -gt 0 ] && shift
[ -n "$script" ] || fail "no command script: give it as the first argument or in HASHIRE_SCRIPT"
[ -n "$pattern" ] || fail "no output pattern: give it as the second argument or in HASHIRE_OUTPUT"

hashire=${HASHIRE:-hashire}
command -v "$hashire" >/dev/null || fail "hashire executable '$hashire' not found (set HASHIRE)"

task=$SLURM_ARRAY_TASK_ID
if [ -n "${HASHIRE_CHUNKS:-}" ]; then
  chunks=$HASHIRE_CHUNKS
else
  count=${SLURM_ARRAY_TASK_COUNT:-}
  if [ -z "$count" ] || [ "${SLURM_ARRAY_TASK_MIN:-}" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-}" != $((count - 1)) ]; then
    fail "the array is not 0..N-1 (min ${SLURM_ARRAY_TASK_MIN:-?}, max ${SLURM_ARRAY_TASK_MAX:-?}," \
         "count ${count:-?}): set HASHIRE_CHUNKS=N, the number of chunks the sequence is split into"
  fi
  chunks=$count
fi
[[ "$chunks" =~ ^[1-9][0-9]*$ ]] || fail "HASHIRE_CHUNKS must be a whole number >= 1, not '$chunks'"
[ "$task" -lt "$chunks" ] || fail "array task $task is outside chunks 0..$((chunks - 1))"

# shellcheck disable=SC2206  # HASHIRE_RENDER_OPTS is split on spaces on purpose
options=(${HASHIRE_RENDER_OPTS:-} "$@")

case ${HASHIRE_RESUME:-auto} in
  0|no|off) ;;
  1|yes|on) options+=(--resume) ;;
  auto) if [[ $("$hashire" render --help 2>/dev/null) == *--resume* ]]; then options+=(--resume); fi ;;
  *) fail "HASHIRE_RESUME must be auto, 1 or 0, not '$HASHIRE_RESUME'" ;;
esac

has_threads=0
for o in "${options[@]}"; do
  case $o in --threads|--threads=*) has_threads=1 ;; esac
done
if [ "$has_threads" = 0 ] && [ -n "${SLURM_CPUS_PER_TASK:-}" ]; then
  options+=(--threads "$SLURM_CPUS_PER_TASK")
fi

command=("$hashire" render "$script" -o "$pattern" --chunk "$task/$chunks" "${options[@]}")
echo "render-array: job ${SLURM_ARRAY_JOB_ID:-?}_$task on $(hostname -s), chunk $task/$chunks:" \
     "$(printf '%q ' "${command[@]}")"
start=$(date +%s)
status=0
"${command[@]}" || status=$?
echo "render-array: chunk $task/$chunks exited with $status after $(($(date +%s) - start)) s"
exit "$status"
