#!/usr/bin/env bash
# CI runs every campaign config in quick mode: each must load, run, and render its report.
# usage: run_configs_quick.sh RITSTAR_BINARY SOURCE_DIR
set -euo pipefail
bin="$1"
src="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
status=0
for config in "$src"/experiments/configs/*.yaml; do
  name="$(basename "$config" .yaml)"
  echo "== $name"
  if ! "$bin" bench --config "$config" --quick --no-progress --out "$work/$name" > "$work/$name.log" 2>&1; then
    echo "FAILED: bench --config $config --quick"; cat "$work/$name.log"; status=1; continue
  fi
  if ! "$bin" report "$work/$name" --no-plots > "$work/$name.report.log" 2>&1; then
    echo "FAILED: report $name"; cat "$work/$name.report.log"; status=1; continue
  fi
  tail -n 3 "$work/$name.log"
done
exit $status
