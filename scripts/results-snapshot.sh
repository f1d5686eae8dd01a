#!/usr/bin/env bash
# Runs every campaign config in quick mode and the README's quick-start and batch-limited
# planner runs into OUT_DIR, so that scripts/compare-results.py can check that a change left every
# non-timing result bit for bit as it was. usage: results-snapshot.sh RITSTAR_BINARY OUT_DIR [ARGS...]
# ARGS (e.g. --set resort_descendants=false) are passed to every bench command.
set -euo pipefail
bin="$1"
out="$2"
shift 2
src="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$out"
for config in "$src"/experiments/configs/*.yaml; do
  name="$(basename "$config" .yaml)"
  # The volume-mismatch experiment runs no planner and takes no settings.
  if grep -q '^report: *volume_mismatch' "$config"; then extra=(); else extra=("$@"); fi
  "$bin" bench --config "$config" --quick --no-progress "${extra[@]}" --out "$out/$name" > "$out/$name.log" 2>&1
done
"$bin" bench --envs random_world_2d,diagonal_3d,varying_3d --planners rit --trials 10 --no-progress "$@" \
  --out "$out/quickstart" > "$out/quickstart.log" 2>&1
# Every planner on every low-dimensional scene, batch-limited so that timing cannot change them.
"$bin" bench --envs random_world_2d,diagonal_3d,varying_3d --planners rit,bit,informed_rrt,ait,eit,apt,rit_no_carm \
  --trials 2 --max-batches 40 --time-limit 1000 --no-progress "$@" --out "$out/planners" > "$out/planners.log" 2>&1
echo "snapshot written to $out"
