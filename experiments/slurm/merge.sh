#!/usr/bin/env bash
# The last step of a campaign run with ritstar_array.sbatch: merges OUT_DIR/shard-* into
# OUT_DIR/merged (`ritstar merge`), once every trial of the campaign is there; a missing shard or
# trial is an error (exit 2) naming how many are missing, and nothing is written. Re-running it
# after re-submitted tasks finished replaces OUT_DIR/merged.
#
#   bash experiments/slurm/merge.sh results/table4
#
# RITSTAR_BIN names the program (default: build/ritstar in the current directory).
set -euo pipefail
out="${1:?usage: merge.sh OUT_DIR (the directory given to ritstar_array.sbatch)}"
bin="${RITSTAR_BIN:-$(pwd)/build/ritstar}"
shopt -s nullglob
shard_dirs=("$out"/shard-*)
if ((${#shard_dirs[@]} == 0)); then
  echo "merge.sh: error: $out holds no shard-* directories (run ritstar_array.sbatch first)" >&2
  exit 2
fi
staging="$out/merged.partial.$$"
trap 'rm -rf "$staging"' EXIT
"$bin" merge --out "$staging" "${shard_dirs[@]}" > "$staging.log" 2>&1 || {
  cat "$staging.log" >&2
  rm -f "$staging.log"
  exit 2
}
summary="$(grep -E '^merged [0-9]+ of [0-9]+ trials' "$staging.log")"
rm -f "$staging.log"
read -r _ have _ want _ <<< "$summary"
if ((have != want)); then
  echo "merge.sh: error: $out holds $have of the campaign's $want trials; re-submit the tasks that failed" \
       "(sbatch --array=... with the same SHARDS) and merge again" >&2
  exit 2
fi
rm -rf "$out/merged"
mv "$staging" "$out/merged"
echo "merged $have trials into $out/merged"
