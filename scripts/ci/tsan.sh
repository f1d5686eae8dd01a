#!/usr/bin/env bash
# ThreadSanitizer pass (issue 14): a build with -fsanitize=thread and the std::thread backend of
# core/model/parallel.hpp (RITSTAR_PARALLEL_BACKEND=threads), so that every synchronisation the
# engine uses is one TSan sees; Debian's oneTBB is not instrumented, and a TBB build reports races
# through every TBB task. Our code does not link TBB in this build; Embree still loads libtbb for
# its BVH builds and gets a one-thread device (geometry/embree_scene.cpp), so no TBB worker thread
# takes part. It runs the tests that use threads inside a run (edge preparation, CARM sums,
# re-costing), then parallel campaigns of the program with two planner
# threads per trial; any report fails (halt_on_error, exit code 66). The campaigns' non-timing
# columns must equal the TBB Release build's (build/ritstar, scripts/test.sh's first pass): the
# two backends give bit-identical trials.
#
# Cost, cold (`CCACHE_DISABLE=1 /usr/bin/time bash scripts/ci/tsan.sh`, build-tsan/ removed first):
# 335 s user + 48 s sys of CPU, build and runs together (1110 s of wall time on the shared 2-core
# machine at a load of 8 to 13, so about 3 to 4 minutes on 2 free cores).
#
# usage: bash scripts/ci/tsan.sh   (after the Release pass; builds build-tsan/)
set -euo pipefail
cd "$(dirname "$0")/../.."
jobs="$(nproc)"
release=build/ritstar
if [ ! -x "$release" ]; then
  echo "error: $release is missing: run the Release build first (scripts/test.sh does)" >&2
  exit 2
fi

echo "== ThreadSanitizer build (std::thread backend) and threaded runs =="
# -O1 -g1 as the ASan pass has it; only the program and the test binaries run below are built.
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -g1" -DRITSTAR_SANITIZE_THREAD=ON \
  -DRITSTAR_PARALLEL_BACKEND=threads -DRITSTAR_BUILD_BENCH=OFF -DRITSTAR_WITH_OMPL=OFF > /dev/null
cmake --build build-tsan -j"$jobs" --target ritstar_tsan_pass

# Our binary links no TBB (Embree's libtbb comes in as Embree's own dependency only).
if readelf -d build-tsan/ritstar | grep -q 'NEEDED.*libtbb'; then
  echo "error: build-tsan/ritstar links libtbb directly" >&2
  exit 1
fi

export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1"
export RITSTAR_DATA_DIR="$PWD/experiments/environments"
build-tsan/tests/test_parallel
# CARM's exact sums over a pool of two workers against one thread.
build-tsan/tests/test_carm --gtest_filter='Carm.ExactSumsAreTheSameOnTwoWorkers'
# Threads inside a run, on RIT*/BIT* (the planners with a threads setting): edge batches through
# the SIMD cascade, CARM's updates, the re-costing after an update, path refinement. RIT*'s
# SameResultsAtOneAndTwoThreadsInsideARun is left to the Release pass: under TSan it takes
# 5 minutes (exact CARM sums over every collision point), and the same code runs in its refined
# test here, in test_carm above and in the campaigns below.
build-tsan/tests/test_planner --gtest_filter='Planners/EveryPlanner.SameResultsAtOneAndTwoThreadsInsideARun/bit:Planners/EveryPlanner.RefinedRunsAreBitIdenticalForASeedAndAtAnyThreadCount/rit:Planners/EveryPlanner.RefinedRunsAreBitIdenticalForASeedAndAtAnyThreadCount/bit'
build-tsan/tests/test_k_nearest_connection --gtest_filter='*SameSeedGivesTheSameRunAtOneAndTwoThreads/rit:*SameSeedGivesTheSameRunAtOneAndTwoThreads/bit'
# Parallel campaigns, through the program (test_runner's campaign at 1 and 2 threads runs the same
# runner code for three times as long, so it stays in the Release pass): two trials at a time, two
# planner threads in each, on the point robots (the issue's command) and on both manipulators
# (their checkers prepare collisions in parallel).
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
campaign() {  # campaign BINARY DIR
  "$1" bench --envs varying_3d,random_world_2d --planners rit,bit --trials 2 --threads 2 --set threads=2 \
    --max-batches 25 --time-limit 1000 --no-progress --out "$2/point" > /dev/null
  "$1" bench --envs ur10_drill_6d,tiago_bimanual_14d --planners rit --trials 2 --threads 2 --set threads=2 \
    --max-batches 3 --time-limit 1000 --no-progress --out "$2/manipulators" > /dev/null
}
campaign build-tsan/ritstar "$out/threads"
campaign "$release" "$out/tbb"
python3 scripts/compare-results.py "$out/tbb" "$out/threads"
echo "ThreadSanitizer: no report; the std::thread and TBB backends gave the same trials"
