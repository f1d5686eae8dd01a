#!/usr/bin/env bash
# Quick start, second command: install what is missing, build, and run every test -- in Release,
# then again in a build with AddressSanitizer and UndefinedBehaviorSanitizer; then the Slurm, TSan,
# installed-package and libFuzzer passes of scripts/ci/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs="$(nproc)"

echo "== Release build and tests =="
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

echo "== AddressSanitizer + UndefinedBehaviorSanitizer build and tests =="
# -O1 -g1 (line tables only) keeps the instrumented build and its runs within CI's budget and the
# reports readable; OMPL's planners are tested in the Release pass only (see below), so the bridge
# is not built here.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DRITSTAR_SANITIZE=ON \
  -DRITSTAR_BUILD_BENCH=OFF -DRITSTAR_WITH_OMPL=OFF > /dev/null
cmake --build build-sanitize -j"$jobs"
# Under the sanitizers code runs about ten times slower. The abstract planner suite of the slow
# baselines, OMPL's planners (an uninstrumented library at OMPL's speed) and the quick runs of every
# config already ran in the Release pass above, as did the abstract suite of RIT*'s ablation variants
# (the same planner with one setting changed); everything else, including the abstract suite of
# RIT* and BIT*, runs again here. So do the reference-optimum tests, but not the planners' runs
# against the reference (whole planner runs of hundreds of batches, already covered above) nor the
# Monte Carlo containment checks of the admissible informed set on the slower fields (one, on the
# general field, stays), nor the two descendant re-sorting tests that run whole campaigns of
# planner runs (the one that checks the search with the fix off stays).
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs" \
  -E "^Planners/EveryPlanner[.].*/(informed_rrt|ait|eit|apt|rit_euclidean_sampling|rit_no_cascade|rit_no_carm)( |\$)|Ompl|ConfigsQuick|^Planners/TowardsTheReference[.]|^ReferenceOptimum[.](UnderAFullSpdMetric|BoundsThePlanners)|^AdmissibleInformedBound[.]ContainsTheInformedSetOfA(Conformal|Diagonal)Field|^DescendantResorting[.](NoVertexBelowTheBestCostIsLeftUnexpanded|SameResultsAtAnyThreadCount)$"
bash scripts/ci/outputs.sh build/ritstar
bash scripts/ci/tsan.sh
bash scripts/ci/omplplanner.sh build
bash scripts/ci/fuzz.sh
