# Thread scaling inside one run (issue 6): RIT* with settings.bit.threads = 1 and 2 on the 3-D and
# 14-D benchmarks. Every result except the timings is identical between the two variants (the
# lookahead prepares edges in parallel and decides them in queue order), so the wall times are
# directly comparable. Run the campaign itself on one thread so that trials do not compete:
#   ./build/ritstar bench --config experiments/configs/scaling.yaml --threads 1 --out results/scaling
name: scaling
description: "Thread scaling inside one RIT* run: wall time at 1 and 2 threads"
report: scaling
envs: [diagonal_3d, tiago_bimanual_14d]
variants:
  - {label: threads_1, planner: rit, set: [threads=1]}
  - {label: threads_2, planner: rit, set: [threads=2]}
protocol: {trials: 10, seed: 60, max_batches: 100, time_limit: 200}
quick: {trials: 1, max_batches: 10, time_limit: 30}
