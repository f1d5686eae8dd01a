campaign: "volume_mismatch"
config: "/work/main/experiments/configs/volume_mismatch.yaml"
report: volume_mismatch
quick: false
environment: varying_3d
source: "/work/main/experiments/environments/varying_3d.yaml"
betas: [0, 0.5, 1, 2]
cost_factors: [1.1]
samples: 400000
sampler_samples: 100000
segments: 8
quadrature_nodes: 4
max_iterations: 60
mean_metric_points: 10
base_seed: 60
seeds: "every (beta, cost factor) draws from RandomStream(base_seed, kVolumeMismatch): common random numbers"
paper:
  - {env: varying_3d, planner: "beta=0", column: mismatch_median_pct, value: 0.5}
  - {env: varying_3d, planner: "beta=1", column: mismatch_median_pct, value: 2.7}
  - {env: varying_3d, planner: "beta=2", column: mismatch_median_pct, value: 6.1}
