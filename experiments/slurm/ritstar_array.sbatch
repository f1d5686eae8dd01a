#!/usr/bin/env bash
# One campaign over a Slurm job array: SHARDS disjoint slices of the campaign (`ritstar bench
# --shard i/SHARDS`), one per array task, each in its own directory OUT_DIR/shard-i. SHARDS is
# given on the command line, never taken from the array's size, so that re-submitting any subset
# of the tasks (`--array=2`, `--array=3,5`) runs the same slices again and each resumes where it
# stopped (its finished trials are kept). Task ids may start at 0 or at 1: task i (1 <= i <= SHARDS)
# runs slice i, and task 0 runs slice SHARDS.
#
#   sbatch --array=1-8 experiments/slurm/ritstar_array.sbatch experiments/configs/table4_benchmark.yaml results/table4 8
#   sbatch --array=2 experiments/slurm/ritstar_array.sbatch experiments/configs/table4_benchmark.yaml results/table4 8
#   # when all tasks are done (or as a job: sbatch --dependency=afterok:JOBID --wrap "bash merge.sh results/table4"):
#   bash experiments/slurm/merge.sh results/table4      # -> results/table4/merged
#   ./build/ritstar report results/table4/merged
#
# Extra arguments after SHARDS go to `ritstar bench` (e.g. --quick). RITSTAR_BIN names the program
# (default: build/ritstar in the directory sbatch was run from). A task whose slice another task is
# running at the same time is refused (the results directory is locked) and exits 2.
#SBATCH --job-name=ritstar
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=24:00:00
#SBATCH --output=ritstar-%A_%a.out
set -euo pipefail
usage="usage: sbatch --array=1-SHARDS ritstar_array.sbatch CONFIG OUT_DIR SHARDS [extra bench flags]"
config="${1:?$usage}"
out="${2:?$usage}"
shards="${3:?$usage}"
shift 3
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "ritstar_array.sbatch: error: SHARDS must be a positive integer, got '$shards'" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=1-$shards (or 0-$((shards - 1)))}"
task="$SLURM_ARRAY_TASK_ID"
if ((task < 0 || task > shards)); then
  echo "ritstar_array.sbatch: error: array task $task is outside 0..$shards (SHARDS = $shards)" >&2
  exit 2
fi
index=$((task == 0 ? shards : task))
root="${SLURM_SUBMIT_DIR:-$(pwd)}"
bin="${RITSTAR_BIN:-$root/build/ritstar}"
exec "$bin" bench --config "$config" --shard "${index}/${shards}" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --no-progress --out "$out/shard-${index}" "$@"
