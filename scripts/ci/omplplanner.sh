#!/usr/bin/env bash
# CI step of issue 15: the installed package from an outside project. Installs the Release build
# (build/, made by scripts/test.sh) into a temporary prefix, configures and builds
# examples/ompl_consumer against it alone (find_package(ritstar), ritstar::ompl), and runs its
# program, which plans with RIT* through OMPL's API and prints the cost.
set -euo pipefail
cd "$(dirname "$0")/../.."
build="${1:-build}"
if ! grep -q "^RITSTAR_WITH_OMPL:BOOL=ON" "$build/CMakeCache.txt"; then
  echo "omplplanner: $build was configured without OMPL; skipping the outside-project test"
  exit 0
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo "== The installed package from an outside project (examples/ompl_consumer) =="
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S examples/ompl_consumer -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null
cmake --build "$work/consumer" -j"$(nproc)" > /dev/null
output="$("$work/consumer/plan_with_ritstar" 2> /dev/null)"
echo "$output"
# The program's last line: "RIT* cost <c>" with a finite positive c.
echo "$output" | tail -n 1 | grep -Eq '^RIT\* cost [0-9]+(\.[0-9]+)?$' || {
  echo "omplplanner: examples/ompl_consumer did not print its cost" >&2
  exit 1
}
