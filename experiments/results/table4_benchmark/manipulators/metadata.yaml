program: "ritstar 0.1.0 (git 0bcca76)"
build: "Release  -O3 -DNDEBUG parallel=tbb"
cpu: "AMD EPYC"
threads: 2
host: "vm"
started: "2026-12-21T11:14:41Z"
peak_resident_kb: 17104
campaign: "table4_benchmark"
config: "/work/main/experiments/configs/table4_benchmark.yaml"
report: benchmark
quick: false
trials: 50
base_seed: 60
seeds: "trial i uses base_seed + i"
environments:
  - name: ur10_drill_6d
    source: "/work/main/experiments/environments/ur10_drill_6d.yaml"
  - name: tiago_bimanual_14d
    source: "/work/main/experiments/environments/tiago_bimanual_14d.yaml"
variants:
  - label: rit
    planner: rit
    ur10_drill_6d:
      metric: "G(q) = diag(M(q)) of ur10e_robotiq85 (CRBA), armature [1.2, 1.2, 1.2, 1.2, 1.2, 1.2]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      threads: 1
      edge_batch: 0
      resort_descendants: true
      riemannian_sampling: true
      mean_metric_points: 10
      informed_set: paper
      carm_order_weight: 0
      riemannian_neighbours: true
      radius_factor: 1
      connection: radius
      k_factor: 1
      riemannian_heuristic: true
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: true
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
    tiago_bimanual_14d:
      metric: "G(q) = diag(M(q)) of tiago_pro (CRBA), armature [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      threads: 1
      edge_batch: 0
      resort_descendants: true
      riemannian_sampling: true
      mean_metric_points: 10
      informed_set: paper
      carm_order_weight: 0
      riemannian_neighbours: true
      radius_factor: 1
      connection: radius
      k_factor: 1
      riemannian_heuristic: true
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: true
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
  - label: bit
    planner: bit
    ur10_drill_6d:
      metric: "G(q) = diag(M(q)) of ur10e_robotiq85 (CRBA), armature [1.2, 1.2, 1.2, 1.2, 1.2, 1.2]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      threads: 1
      edge_batch: 0
      resort_descendants: true
      riemannian_sampling: false
      mean_metric_points: 10
      informed_set: paper
      carm_order_weight: 0
      riemannian_neighbours: false
      radius_factor: 1.1
      connection: radius
      k_factor: 1
      riemannian_heuristic: false
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
    tiago_bimanual_14d:
      metric: "G(q) = diag(M(q)) of tiago_pro (CRBA), armature [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      threads: 1
      edge_batch: 0
      resort_descendants: true
      riemannian_sampling: false
      mean_metric_points: 10
      informed_set: paper
      carm_order_weight: 0
      riemannian_neighbours: false
      radius_factor: 1.1
      connection: radius
      k_factor: 1
      riemannian_heuristic: false
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
  - label: informed_rrt
    planner: informed_rrt
    ur10_drill_6d:
      metric: "G(q) = diag(M(q)) of ur10e_robotiq85 (CRBA), armature [1.2, 1.2, 1.2, 1.2, 1.2, 1.2]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      rrt.goal_bias: 0.05
      rrt.range: 0
      rrt.rewire_factor: 1.1
      rrt.k_nearest: true
      rrt.delay_collision_checking: true
      rrt.informed_sampling: true
      rrt.tree_pruning: true
      rrt.prune_threshold: 0.05
      rrt.pruned_measure: true
      rrt.new_state_rejection: false
      rrt.admissible_cost_to_come: true
      rrt.sampling_attempts: 100
    tiago_bimanual_14d:
      metric: "G(q) = diag(M(q)) of tiago_pro (CRBA), armature [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      rrt.goal_bias: 0.05
      rrt.range: 0
      rrt.rewire_factor: 1.1
      rrt.k_nearest: true
      rrt.delay_collision_checking: true
      rrt.informed_sampling: true
      rrt.tree_pruning: true
      rrt.prune_threshold: 0.05
      rrt.pruned_measure: true
      rrt.new_state_rejection: false
      rrt.admissible_cost_to_come: true
      rrt.sampling_attempts: 100
  - label: ait
    planner: ait
    ur10_drill_6d:
      metric: "G(q) = diag(M(q)) of ur10e_robotiq85 (CRBA), armature [1.2, 1.2, 1.2, 1.2, 1.2, 1.2]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      ait.use_k_nearest: true
      ait.rewire_factor: 1
      ait.use_graph_pruning: true
      ait.repair_reverse_search: true
    tiago_bimanual_14d:
      metric: "G(q) = diag(M(q)) of tiago_pro (CRBA), armature [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      ait.use_k_nearest: true
      ait.rewire_factor: 1
      ait.use_graph_pruning: true
      ait.repair_reverse_search: true
  - label: eit
    planner: eit
    ur10_drill_6d:
      metric: "G(q) = diag(M(q)) of ur10e_robotiq85 (CRBA), armature [1.2, 1.2, 1.2, 1.2, 1.2, 1.2]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      eit.use_k_nearest: true
      eit.rewire_factor: 1.001
      eit.use_graph_pruning: true
      eit.initial_sparse_checks: 1
      eit.rgg_counts_start_and_goal: false
    tiago_bimanual_14d:
      metric: "G(q) = diag(M(q)) of tiago_pro (CRBA), armature [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      eit.use_k_nearest: true
      eit.rewire_factor: 1.001
      eit.use_graph_pruning: true
      eit.initial_sparse_checks: 1
      eit.rgg_counts_start_and_goal: false
  - label: apt
    planner: apt
    ur10_drill_6d:
      metric: "G(q) = diag(M(q)) of ur10e_robotiq85 (CRBA), armature [1.2, 1.2, 1.2, 1.2, 1.2, 1.2]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      eit.rewire_factor: 1.001
      eit.use_graph_pruning: true
      eit.initial_sparse_checks: 1
      eit.rgg_counts_start_and_goal: false
      apt.connection: radius
      apt.adaptive_batch_size: true
      apt.min_batch_size: 1
      apt.batch_sigmoid_steepness: 10
      apt.elliptical_neighbours: true
      apt.max_charge: 1.9
      apt.min_charge: 0.1
      apt.charge_steepness: 6
      apt.force_passes: 3
    tiago_bimanual_14d:
      metric: "G(q) = diag(M(q)) of tiago_pro (CRBA), armature [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]"
      batch_size: 100
      max_batches: 200
      time_limit: 200
      budget: samples
      radius_factor: 1
      cascade: true
      cascade_deflation: directional
      cascade_bound_segments: 8
      quadrature_nodes: 10
      cache_resolution: 3
      clock: thread_cpu
      memory_limit_mb: 0
      carm.enabled: false
      carm.sigma: 0.1
      carm.alpha: 10
      carm.update_every: 15
      carm.freeze_tolerance: 0.001
      carm.scale: auto
      collision.mode: discrete
      collision.checks_per_edge: 10
      collision.max_step: 0.1
      collision.certify_solutions: auto
      path_check_grace: 1
      report.quadrature_nodes: 20
      report.subdivisions: 8
      refine: none
      refine.shortcut_pairs: 50
      refine.shortcut_rounds: 0
      refine.optimize_tolerance: 1e-07
      refine.optimize_max_sweeps: 400
      refine.optimize_levels: 4
      refine.optimize_max_segment: 0.05
      refine.hand_back: true
      refine.hand_back_max: 100
      eit.rewire_factor: 1.001
      eit.use_graph_pruning: true
      eit.initial_sparse_checks: 1
      eit.rgg_counts_start_and_goal: false
      apt.connection: radius
      apt.adaptive_batch_size: true
      apt.min_batch_size: 1
      apt.batch_sigmoid_steepness: 10
      apt.elliptical_neighbours: true
      apt.max_charge: 1.9
      apt.min_charge: 0.1
      apt.charge_steepness: 6
      apt.force_passes: 3
paper:
  - {env: random_world_2d, planner: rit, column: t_init_min, value: 0.013}
  - {env: random_world_2d, planner: rit, column: t_init_median, value: 0.02}
  - {env: random_world_2d, planner: rit, column: c_init_median, value: 0.9578}
  - {env: random_world_2d, planner: rit, column: c_final_median, value: 0.9135}
  - {env: random_world_2d, planner: bit, column: t_init_min, value: 0.0183}
  - {env: random_world_2d, planner: bit, column: t_init_median, value: 0.0308}
  - {env: random_world_2d, planner: bit, column: c_init_median, value: 0.9698}
  - {env: random_world_2d, planner: bit, column: c_final_median, value: 0.9108}
  - {env: random_world_2d, planner: informed_rrt, column: t_init_min, value: 0.0129}
  - {env: random_world_2d, planner: informed_rrt, column: t_init_median, value: 0.0289}
  - {env: random_world_2d, planner: informed_rrt, column: c_init_median, value: 0.9946}
  - {env: random_world_2d, planner: informed_rrt, column: c_final_median, value: 0.9165}
  - {env: random_world_2d, planner: ait, column: t_init_min, value: 0.0111}
  - {env: random_world_2d, planner: ait, column: t_init_median, value: 0.0217}
  - {env: random_world_2d, planner: ait, column: c_init_median, value: 1.0475}
  - {env: random_world_2d, planner: ait, column: c_final_median, value: 0.9116}
  - {env: random_world_2d, planner: eit, column: t_init_min, value: 0.0106}
  - {env: random_world_2d, planner: eit, column: t_init_median, value: 0.0162}
  - {env: random_world_2d, planner: eit, column: c_init_median, value: 1.0285}
  - {env: random_world_2d, planner: eit, column: c_final_median, value: 0.9124}
  - {env: random_world_2d, planner: apt, column: t_init_min, value: 0.0127}
  - {env: random_world_2d, planner: apt, column: t_init_median, value: 0.0189}
  - {env: random_world_2d, planner: apt, column: c_init_median, value: 1.0946}
  - {env: random_world_2d, planner: apt, column: c_final_median, value: 0.9225}
  - {env: diagonal_3d, planner: rit, column: t_init_min, value: 0.021}
  - {env: diagonal_3d, planner: rit, column: t_init_median, value: 0.04}
  - {env: diagonal_3d, planner: rit, column: c_init_median, value: 2.4923}
  - {env: diagonal_3d, planner: rit, column: c_final_median, value: 2.1608}
  - {env: diagonal_3d, planner: bit, column: t_init_min, value: 0.0476}
  - {env: diagonal_3d, planner: bit, column: t_init_median, value: 0.0698}
  - {env: diagonal_3d, planner: bit, column: c_init_median, value: 2.8167}
  - {env: diagonal_3d, planner: bit, column: c_final_median, value: 2.2027}
  - {env: diagonal_3d, planner: informed_rrt, column: t_init_min, value: 0.0312}
  - {env: diagonal_3d, planner: informed_rrt, column: t_init_median, value: 0.0464}
  - {env: diagonal_3d, planner: informed_rrt, column: c_init_median, value: 2.8263}
  - {env: diagonal_3d, planner: informed_rrt, column: c_final_median, value: 2.2278}
  - {env: diagonal_3d, planner: ait, column: t_init_min, value: 0.0236}
  - {env: diagonal_3d, planner: ait, column: t_init_median, value: 0.0433}
  - {env: diagonal_3d, planner: ait, column: c_init_median, value: 2.995}
  - {env: diagonal_3d, planner: ait, column: c_final_median, value: 2.2563}
  - {env: diagonal_3d, planner: eit, column: t_init_min, value: 0.0247}
  - {env: diagonal_3d, planner: eit, column: t_init_median, value: 0.0413}
  - {env: diagonal_3d, planner: eit, column: c_init_median, value: 2.8736}
  - {env: diagonal_3d, planner: eit, column: c_final_median, value: 2.2449}
  - {env: diagonal_3d, planner: apt, column: t_init_min, value: 0.0312}
  - {env: diagonal_3d, planner: apt, column: t_init_median, value: 0.0465}
  - {env: diagonal_3d, planner: apt, column: c_init_median, value: 2.7233}
  - {env: diagonal_3d, planner: apt, column: c_final_median, value: 2.4436}
  - {env: ur10_drill_6d, planner: rit, column: t_init_min, value: 0.0601}
  - {env: ur10_drill_6d, planner: rit, column: t_init_median, value: 0.0915}
  - {env: ur10_drill_6d, planner: rit, column: c_init_median, value: 1.9143}
  - {env: ur10_drill_6d, planner: rit, column: c_final_median, value: 1.4143}
  - {env: ur10_drill_6d, planner: bit, column: t_init_min, value: 0.0651}
  - {env: ur10_drill_6d, planner: bit, column: t_init_median, value: 0.082}
  - {env: ur10_drill_6d, planner: bit, column: c_init_median, value: 1.9415}
  - {env: ur10_drill_6d, planner: bit, column: c_final_median, value: 1.5415}
  - {env: ur10_drill_6d, planner: informed_rrt, column: t_init_min, value: 0.139}
  - {env: ur10_drill_6d, planner: informed_rrt, column: t_init_median, value: 0.2114}
  - {env: ur10_drill_6d, planner: informed_rrt, column: c_init_median, value: 1.9541}
  - {env: ur10_drill_6d, planner: informed_rrt, column: c_final_median, value: 1.6975}
  - {env: ur10_drill_6d, planner: ait, column: t_init_min, value: 0.0697}
  - {env: ur10_drill_6d, planner: ait, column: t_init_median, value: 0.1159}
  - {env: ur10_drill_6d, planner: ait, column: c_init_median, value: 2.7794}
  - {env: ur10_drill_6d, planner: ait, column: c_final_median, value: 1.4588}
  - {env: ur10_drill_6d, planner: eit, column: t_init_min, value: 0.0705}
  - {env: ur10_drill_6d, planner: eit, column: t_init_median, value: 0.1397}
  - {env: ur10_drill_6d, planner: eit, column: c_init_median, value: 2.7929}
  - {env: ur10_drill_6d, planner: eit, column: c_final_median, value: 1.453}
  - {env: ur10_drill_6d, planner: apt, column: t_init_min, value: 0.1391}
  - {env: ur10_drill_6d, planner: apt, column: t_init_median, value: 0.2126}
  - {env: ur10_drill_6d, planner: apt, column: c_init_median, value: 2.9256}
  - {env: ur10_drill_6d, planner: apt, column: c_final_median, value: 1.7536}
  - {env: tiago_bimanual_14d, planner: rit, column: t_init_min, value: 0.8135}
  - {env: tiago_bimanual_14d, planner: rit, column: t_init_median, value: 3.4255}
  - {env: tiago_bimanual_14d, planner: rit, column: c_init_median, value: 16.5747}
  - {env: tiago_bimanual_14d, planner: rit, column: c_final_median, value: 8.5778}
  - {env: tiago_bimanual_14d, planner: bit, column: t_init_min, value: 0.7657}
  - {env: tiago_bimanual_14d, planner: bit, column: t_init_median, value: 0.8834}
  - {env: tiago_bimanual_14d, planner: bit, column: c_init_median, value: 18.5069}
  - {env: tiago_bimanual_14d, planner: bit, column: c_final_median, value: 10.7092}
  - {env: tiago_bimanual_14d, planner: informed_rrt, column: t_init_min, value: 1.5915}
  - {env: tiago_bimanual_14d, planner: informed_rrt, column: t_init_median, value: 2.2198}
  - {env: tiago_bimanual_14d, planner: informed_rrt, column: c_init_median, value: 19.9509}
  - {env: tiago_bimanual_14d, planner: informed_rrt, column: c_final_median, value: 13.5773}
  - {env: tiago_bimanual_14d, planner: ait, column: t_init_min, value: 0.807}
  - {env: tiago_bimanual_14d, planner: ait, column: t_init_median, value: 1.4469}
  - {env: tiago_bimanual_14d, planner: ait, column: c_init_median, value: 18.8514}
  - {env: tiago_bimanual_14d, planner: ait, column: c_final_median, value: 11.0986}
  - {env: tiago_bimanual_14d, planner: eit, column: t_init_min, value: 0.8095}
  - {env: tiago_bimanual_14d, planner: eit, column: t_init_median, value: 1.4452}
  - {env: tiago_bimanual_14d, planner: eit, column: c_init_median, value: 19.8802}
  - {env: tiago_bimanual_14d, planner: eit, column: c_final_median, value: 11.4415}
  - {env: tiago_bimanual_14d, planner: apt, column: t_init_min, value: 1.6003}
  - {env: tiago_bimanual_14d, planner: apt, column: t_init_median, value: 2.2284}
  - {env: tiago_bimanual_14d, planner: apt, column: c_init_median, value: 19.8939}
  - {env: tiago_bimanual_14d, planner: apt, column: c_final_median, value: 14.0232}
jobs:
  - ur10_drill_6d__rit__0.csv
  - ur10_drill_6d__rit__1.csv
  - ur10_drill_6d__rit__2.csv
  - ur10_drill_6d__rit__3.csv
  - ur10_drill_6d__rit__4.csv
  - ur10_drill_6d__rit__5.csv
  - ur10_drill_6d__rit__6.csv
  - ur10_drill_6d__rit__7.csv
  - ur10_drill_6d__rit__8.csv
  - ur10_drill_6d__rit__9.csv
  - ur10_drill_6d__rit__10.csv
  - ur10_drill_6d__rit__11.csv
  - ur10_drill_6d__rit__12.csv
  - ur10_drill_6d__rit__13.csv
  - ur10_drill_6d__rit__14.csv
  - ur10_drill_6d__rit__15.csv
  - ur10_drill_6d__rit__16.csv
  - ur10_drill_6d__rit__17.csv
  - ur10_drill_6d__rit__18.csv
  - ur10_drill_6d__rit__19.csv
  - ur10_drill_6d__rit__20.csv
  - ur10_drill_6d__rit__21.csv
  - ur10_drill_6d__rit__22.csv
  - ur10_drill_6d__rit__23.csv
  - ur10_drill_6d__rit__24.csv
  - ur10_drill_6d__rit__25.csv
  - ur10_drill_6d__rit__26.csv
  - ur10_drill_6d__rit__27.csv
  - ur10_drill_6d__rit__28.csv
  - ur10_drill_6d__rit__29.csv
  - ur10_drill_6d__rit__30.csv
  - ur10_drill_6d__rit__31.csv
  - ur10_drill_6d__rit__32.csv
  - ur10_drill_6d__rit__33.csv
  - ur10_drill_6d__rit__34.csv
  - ur10_drill_6d__rit__35.csv
  - ur10_drill_6d__rit__36.csv
  - ur10_drill_6d__rit__37.csv
  - ur10_drill_6d__rit__38.csv
  - ur10_drill_6d__rit__39.csv
  - ur10_drill_6d__rit__40.csv
  - ur10_drill_6d__rit__41.csv
  - ur10_drill_6d__rit__42.csv
  - ur10_drill_6d__rit__43.csv
  - ur10_drill_6d__rit__44.csv
  - ur10_drill_6d__rit__45.csv
  - ur10_drill_6d__rit__46.csv
  - ur10_drill_6d__rit__47.csv
  - ur10_drill_6d__rit__48.csv
  - ur10_drill_6d__rit__49.csv
  - ur10_drill_6d__bit__0.csv
  - ur10_drill_6d__bit__1.csv
  - ur10_drill_6d__bit__2.csv
  - ur10_drill_6d__bit__3.csv
  - ur10_drill_6d__bit__4.csv
  - ur10_drill_6d__bit__5.csv
  - ur10_drill_6d__bit__6.csv
  - ur10_drill_6d__bit__7.csv
  - ur10_drill_6d__bit__8.csv
  - ur10_drill_6d__bit__9.csv
  - ur10_drill_6d__bit__10.csv
  - ur10_drill_6d__bit__11.csv
  - ur10_drill_6d__bit__12.csv
  - ur10_drill_6d__bit__13.csv
  - ur10_drill_6d__bit__14.csv
  - ur10_drill_6d__bit__15.csv
  - ur10_drill_6d__bit__16.csv
  - ur10_drill_6d__bit__17.csv
  - ur10_drill_6d__bit__18.csv
  - ur10_drill_6d__bit__19.csv
  - ur10_drill_6d__bit__20.csv
  - ur10_drill_6d__bit__21.csv
  - ur10_drill_6d__bit__22.csv
  - ur10_drill_6d__bit__23.csv
  - ur10_drill_6d__bit__24.csv
  - ur10_drill_6d__bit__25.csv
  - ur10_drill_6d__bit__26.csv
  - ur10_drill_6d__bit__27.csv
  - ur10_drill_6d__bit__28.csv
  - ur10_drill_6d__bit__29.csv
  - ur10_drill_6d__bit__30.csv
  - ur10_drill_6d__bit__31.csv
  - ur10_drill_6d__bit__32.csv
  - ur10_drill_6d__bit__33.csv
  - ur10_drill_6d__bit__34.csv
  - ur10_drill_6d__bit__35.csv
  - ur10_drill_6d__bit__36.csv
  - ur10_drill_6d__bit__37.csv
  - ur10_drill_6d__bit__38.csv
  - ur10_drill_6d__bit__39.csv
  - ur10_drill_6d__bit__40.csv
  - ur10_drill_6d__bit__41.csv
  - ur10_drill_6d__bit__42.csv
  - ur10_drill_6d__bit__43.csv
  - ur10_drill_6d__bit__44.csv
  - ur10_drill_6d__bit__45.csv
  - ur10_drill_6d__bit__46.csv
  - ur10_drill_6d__bit__47.csv
  - ur10_drill_6d__bit__48.csv
  - ur10_drill_6d__bit__49.csv
  - ur10_drill_6d__informed_rrt__0.csv
  - ur10_drill_6d__informed_rrt__1.csv
  - ur10_drill_6d__informed_rrt__2.csv
  - ur10_drill_6d__informed_rrt__3.csv
  - ur10_drill_6d__informed_rrt__4.csv
  - ur10_drill_6d__informed_rrt__5.csv
  - ur10_drill_6d__informed_rrt__6.csv
  - ur10_drill_6d__informed_rrt__7.csv
  - ur10_drill_6d__informed_rrt__8.csv
  - ur10_drill_6d__informed_rrt__9.csv
  - ur10_drill_6d__informed_rrt__10.csv
  - ur10_drill_6d__informed_rrt__11.csv
  - ur10_drill_6d__informed_rrt__12.csv
  - ur10_drill_6d__informed_rrt__13.csv
  - ur10_drill_6d__informed_rrt__14.csv
  - ur10_drill_6d__informed_rrt__15.csv
  - ur10_drill_6d__informed_rrt__16.csv
  - ur10_drill_6d__informed_rrt__17.csv
  - ur10_drill_6d__informed_rrt__18.csv
  - ur10_drill_6d__informed_rrt__19.csv
  - ur10_drill_6d__informed_rrt__20.csv
  - ur10_drill_6d__informed_rrt__21.csv
  - ur10_drill_6d__informed_rrt__22.csv
  - ur10_drill_6d__informed_rrt__23.csv
  - ur10_drill_6d__informed_rrt__24.csv
  - ur10_drill_6d__informed_rrt__25.csv
  - ur10_drill_6d__informed_rrt__26.csv
  - ur10_drill_6d__informed_rrt__27.csv
  - ur10_drill_6d__informed_rrt__28.csv
  - ur10_drill_6d__informed_rrt__29.csv
  - ur10_drill_6d__informed_rrt__30.csv
  - ur10_drill_6d__informed_rrt__31.csv
  - ur10_drill_6d__informed_rrt__32.csv
  - ur10_drill_6d__informed_rrt__33.csv
  - ur10_drill_6d__informed_rrt__34.csv
  - ur10_drill_6d__informed_rrt__35.csv
  - ur10_drill_6d__informed_rrt__36.csv
  - ur10_drill_6d__informed_rrt__37.csv
  - ur10_drill_6d__informed_rrt__38.csv
  - ur10_drill_6d__informed_rrt__39.csv
  - ur10_drill_6d__informed_rrt__40.csv
  - ur10_drill_6d__informed_rrt__41.csv
  - ur10_drill_6d__informed_rrt__42.csv
  - ur10_drill_6d__informed_rrt__43.csv
  - ur10_drill_6d__informed_rrt__44.csv
  - ur10_drill_6d__informed_rrt__45.csv
  - ur10_drill_6d__informed_rrt__46.csv
  - ur10_drill_6d__informed_rrt__47.csv
  - ur10_drill_6d__informed_rrt__48.csv
  - ur10_drill_6d__informed_rrt__49.csv
  - ur10_drill_6d__ait__0.csv
  - ur10_drill_6d__ait__1.csv
  - ur10_drill_6d__ait__2.csv
  - ur10_drill_6d__ait__3.csv
  - ur10_drill_6d__ait__4.csv
  - ur10_drill_6d__ait__5.csv
  - ur10_drill_6d__ait__6.csv
  - ur10_drill_6d__ait__7.csv
  - ur10_drill_6d__ait__8.csv
  - ur10_drill_6d__ait__9.csv
  - ur10_drill_6d__ait__10.csv
  - ur10_drill_6d__ait__11.csv
  - ur10_drill_6d__ait__12.csv
  - ur10_drill_6d__ait__13.csv
  - ur10_drill_6d__ait__14.csv
  - ur10_drill_6d__ait__15.csv
  - ur10_drill_6d__ait__16.csv
  - ur10_drill_6d__ait__17.csv
  - ur10_drill_6d__ait__18.csv
  - ur10_drill_6d__ait__19.csv
  - ur10_drill_6d__ait__20.csv
  - ur10_drill_6d__ait__21.csv
  - ur10_drill_6d__ait__22.csv
  - ur10_drill_6d__ait__23.csv
  - ur10_drill_6d__ait__24.csv
  - ur10_drill_6d__ait__25.csv
  - ur10_drill_6d__ait__26.csv
  - ur10_drill_6d__ait__27.csv
  - ur10_drill_6d__ait__28.csv
  - ur10_drill_6d__ait__29.csv
  - ur10_drill_6d__ait__30.csv
  - ur10_drill_6d__ait__31.csv
  - ur10_drill_6d__ait__32.csv
  - ur10_drill_6d__ait__33.csv
  - ur10_drill_6d__ait__34.csv
  - ur10_drill_6d__ait__35.csv
  - ur10_drill_6d__ait__36.csv
  - ur10_drill_6d__ait__37.csv
  - ur10_drill_6d__ait__38.csv
  - ur10_drill_6d__ait__39.csv
  - ur10_drill_6d__ait__40.csv
  - ur10_drill_6d__ait__41.csv
  - ur10_drill_6d__ait__42.csv
  - ur10_drill_6d__ait__43.csv
  - ur10_drill_6d__ait__44.csv
  - ur10_drill_6d__ait__45.csv
  - ur10_drill_6d__ait__46.csv
  - ur10_drill_6d__ait__47.csv
  - ur10_drill_6d__ait__48.csv
  - ur10_drill_6d__ait__49.csv
  - ur10_drill_6d__eit__0.csv
  - ur10_drill_6d__eit__1.csv
  - ur10_drill_6d__eit__2.csv
  - ur10_drill_6d__eit__3.csv
  - ur10_drill_6d__eit__4.csv
  - ur10_drill_6d__eit__5.csv
  - ur10_drill_6d__eit__6.csv
  - ur10_drill_6d__eit__7.csv
  - ur10_drill_6d__eit__8.csv
  - ur10_drill_6d__eit__9.csv
  - ur10_drill_6d__eit__10.csv
  - ur10_drill_6d__eit__11.csv
  - ur10_drill_6d__eit__12.csv
  - ur10_drill_6d__eit__13.csv
  - ur10_drill_6d__eit__14.csv
  - ur10_drill_6d__eit__15.csv
  - ur10_drill_6d__eit__16.csv
  - ur10_drill_6d__eit__17.csv
  - ur10_drill_6d__eit__18.csv
  - ur10_drill_6d__eit__19.csv
  - ur10_drill_6d__eit__20.csv
  - ur10_drill_6d__eit__21.csv
  - ur10_drill_6d__eit__22.csv
  - ur10_drill_6d__eit__23.csv
  - ur10_drill_6d__eit__24.csv
  - ur10_drill_6d__eit__25.csv
  - ur10_drill_6d__eit__26.csv
  - ur10_drill_6d__eit__27.csv
  - ur10_drill_6d__eit__28.csv
  - ur10_drill_6d__eit__29.csv
  - ur10_drill_6d__eit__30.csv
  - ur10_drill_6d__eit__31.csv
  - ur10_drill_6d__eit__32.csv
  - ur10_drill_6d__eit__33.csv
  - ur10_drill_6d__eit__34.csv
  - ur10_drill_6d__eit__35.csv
  - ur10_drill_6d__eit__36.csv
  - ur10_drill_6d__eit__37.csv
  - ur10_drill_6d__eit__38.csv
  - ur10_drill_6d__eit__39.csv
  - ur10_drill_6d__eit__40.csv
  - ur10_drill_6d__eit__41.csv
  - ur10_drill_6d__eit__42.csv
  - ur10_drill_6d__eit__43.csv
  - ur10_drill_6d__eit__44.csv
  - ur10_drill_6d__eit__45.csv
  - ur10_drill_6d__eit__46.csv
  - ur10_drill_6d__eit__47.csv
  - ur10_drill_6d__eit__48.csv
  - ur10_drill_6d__eit__49.csv
  - ur10_drill_6d__apt__0.csv
  - ur10_drill_6d__apt__1.csv
  - ur10_drill_6d__apt__2.csv
  - ur10_drill_6d__apt__3.csv
  - ur10_drill_6d__apt__4.csv
  - ur10_drill_6d__apt__5.csv
  - ur10_drill_6d__apt__6.csv
  - ur10_drill_6d__apt__7.csv
  - ur10_drill_6d__apt__8.csv
  - ur10_drill_6d__apt__9.csv
  - ur10_drill_6d__apt__10.csv
  - ur10_drill_6d__apt__11.csv
  - ur10_drill_6d__apt__12.csv
  - ur10_drill_6d__apt__13.csv
  - ur10_drill_6d__apt__14.csv
  - ur10_drill_6d__apt__15.csv
  - ur10_drill_6d__apt__16.csv
  - ur10_drill_6d__apt__17.csv
  - ur10_drill_6d__apt__18.csv
  - ur10_drill_6d__apt__19.csv
  - ur10_drill_6d__apt__20.csv
  - ur10_drill_6d__apt__21.csv
  - ur10_drill_6d__apt__22.csv
  - ur10_drill_6d__apt__23.csv
  - ur10_drill_6d__apt__24.csv
  - ur10_drill_6d__apt__25.csv
  - ur10_drill_6d__apt__26.csv
  - ur10_drill_6d__apt__27.csv
  - ur10_drill_6d__apt__28.csv
  - ur10_drill_6d__apt__29.csv
  - ur10_drill_6d__apt__30.csv
  - ur10_drill_6d__apt__31.csv
  - ur10_drill_6d__apt__32.csv
  - ur10_drill_6d__apt__33.csv
  - ur10_drill_6d__apt__34.csv
  - ur10_drill_6d__apt__35.csv
  - ur10_drill_6d__apt__36.csv
  - ur10_drill_6d__apt__37.csv
  - ur10_drill_6d__apt__38.csv
  - ur10_drill_6d__apt__39.csv
  - ur10_drill_6d__apt__40.csv
  - ur10_drill_6d__apt__41.csv
  - ur10_drill_6d__apt__42.csv
  - ur10_drill_6d__apt__43.csv
  - ur10_drill_6d__apt__44.csv
  - ur10_drill_6d__apt__45.csv
  - ur10_drill_6d__apt__46.csv
  - ur10_drill_6d__apt__47.csv
  - ur10_drill_6d__apt__48.csv
  - ur10_drill_6d__apt__49.csv
  - tiago_bimanual_14d__rit__0.csv
  - tiago_bimanual_14d__rit__1.csv
  - tiago_bimanual_14d__rit__2.csv
  - tiago_bimanual_14d__rit__3.csv
  - tiago_bimanual_14d__rit__4.csv
  - tiago_bimanual_14d__rit__5.csv
  - tiago_bimanual_14d__rit__6.csv
  - tiago_bimanual_14d__rit__7.csv
  - tiago_bimanual_14d__rit__8.csv
  - tiago_bimanual_14d__rit__9.csv
  - tiago_bimanual_14d__rit__10.csv
  - tiago_bimanual_14d__rit__11.csv
  - tiago_bimanual_14d__rit__12.csv
  - tiago_bimanual_14d__rit__13.csv
  - tiago_bimanual_14d__rit__14.csv
  - tiago_bimanual_14d__rit__15.csv
  - tiago_bimanual_14d__rit__16.csv
  - tiago_bimanual_14d__rit__17.csv
  - tiago_bimanual_14d__rit__18.csv
  - tiago_bimanual_14d__rit__19.csv
  - tiago_bimanual_14d__rit__20.csv
  - tiago_bimanual_14d__rit__21.csv
  - tiago_bimanual_14d__rit__22.csv
  - tiago_bimanual_14d__rit__23.csv
  - tiago_bimanual_14d__rit__24.csv
  - tiago_bimanual_14d__rit__25.csv
  - tiago_bimanual_14d__rit__26.csv
  - tiago_bimanual_14d__rit__27.csv
  - tiago_bimanual_14d__rit__28.csv
  - tiago_bimanual_14d__rit__29.csv
  - tiago_bimanual_14d__rit__30.csv
  - tiago_bimanual_14d__rit__31.csv
  - tiago_bimanual_14d__rit__32.csv
  - tiago_bimanual_14d__rit__33.csv
  - tiago_bimanual_14d__rit__34.csv
  - tiago_bimanual_14d__rit__35.csv
  - tiago_bimanual_14d__rit__36.csv
  - tiago_bimanual_14d__rit__37.csv
  - tiago_bimanual_14d__rit__38.csv
  - tiago_bimanual_14d__rit__39.csv
  - tiago_bimanual_14d__rit__40.csv
  - tiago_bimanual_14d__rit__41.csv
  - tiago_bimanual_14d__rit__42.csv
  - tiago_bimanual_14d__rit__43.csv
  - tiago_bimanual_14d__rit__44.csv
  - tiago_bimanual_14d__rit__45.csv
  - tiago_bimanual_14d__rit__46.csv
  - tiago_bimanual_14d__rit__47.csv
  - tiago_bimanual_14d__rit__48.csv
  - tiago_bimanual_14d__rit__49.csv
  - tiago_bimanual_14d__bit__0.csv
  - tiago_bimanual_14d__bit__1.csv
  - tiago_bimanual_14d__bit__2.csv
  - tiago_bimanual_14d__bit__3.csv
  - tiago_bimanual_14d__bit__4.csv
  - tiago_bimanual_14d__bit__5.csv
  - tiago_bimanual_14d__bit__6.csv
  - tiago_bimanual_14d__bit__7.csv
  - tiago_bimanual_14d__bit__8.csv
  - tiago_bimanual_14d__bit__9.csv
  - tiago_bimanual_14d__bit__10.csv
  - tiago_bimanual_14d__bit__11.csv
  - tiago_bimanual_14d__bit__12.csv
  - tiago_bimanual_14d__bit__13.csv
  - tiago_bimanual_14d__bit__14.csv
  - tiago_bimanual_14d__bit__15.csv
  - tiago_bimanual_14d__bit__16.csv
  - tiago_bimanual_14d__bit__17.csv
  - tiago_bimanual_14d__bit__18.csv
  - tiago_bimanual_14d__bit__19.csv
  - tiago_bimanual_14d__bit__20.csv
  - tiago_bimanual_14d__bit__21.csv
  - tiago_bimanual_14d__bit__22.csv
  - tiago_bimanual_14d__bit__23.csv
  - tiago_bimanual_14d__bit__24.csv
  - tiago_bimanual_14d__bit__25.csv
  - tiago_bimanual_14d__bit__26.csv
  - tiago_bimanual_14d__bit__27.csv
  - tiago_bimanual_14d__bit__28.csv
  - tiago_bimanual_14d__bit__29.csv
  - tiago_bimanual_14d__bit__30.csv
  - tiago_bimanual_14d__bit__31.csv
  - tiago_bimanual_14d__bit__32.csv
  - tiago_bimanual_14d__bit__33.csv
  - tiago_bimanual_14d__bit__34.csv
  - tiago_bimanual_14d__bit__35.csv
  - tiago_bimanual_14d__bit__36.csv
  - tiago_bimanual_14d__bit__37.csv
  - tiago_bimanual_14d__bit__38.csv
  - tiago_bimanual_14d__bit__39.csv
  - tiago_bimanual_14d__bit__40.csv
  - tiago_bimanual_14d__bit__41.csv
  - tiago_bimanual_14d__bit__42.csv
  - tiago_bimanual_14d__bit__43.csv
  - tiago_bimanual_14d__bit__44.csv
  - tiago_bimanual_14d__bit__45.csv
  - tiago_bimanual_14d__bit__46.csv
  - tiago_bimanual_14d__bit__47.csv
  - tiago_bimanual_14d__bit__48.csv
  - tiago_bimanual_14d__bit__49.csv
  - tiago_bimanual_14d__informed_rrt__0.csv
  - tiago_bimanual_14d__informed_rrt__1.csv
  - tiago_bimanual_14d__informed_rrt__2.csv
  - tiago_bimanual_14d__informed_rrt__3.csv
  - tiago_bimanual_14d__informed_rrt__4.csv
  - tiago_bimanual_14d__informed_rrt__5.csv
  - tiago_bimanual_14d__informed_rrt__6.csv
  - tiago_bimanual_14d__informed_rrt__7.csv
  - tiago_bimanual_14d__informed_rrt__8.csv
  - tiago_bimanual_14d__informed_rrt__9.csv
  - tiago_bimanual_14d__informed_rrt__10.csv
  - tiago_bimanual_14d__informed_rrt__11.csv
  - tiago_bimanual_14d__informed_rrt__12.csv
  - tiago_bimanual_14d__informed_rrt__13.csv
  - tiago_bimanual_14d__informed_rrt__14.csv
  - tiago_bimanual_14d__informed_rrt__15.csv
  - tiago_bimanual_14d__informed_rrt__16.csv
  - tiago_bimanual_14d__informed_rrt__17.csv
  - tiago_bimanual_14d__informed_rrt__18.csv
  - tiago_bimanual_14d__informed_rrt__19.csv
  - tiago_bimanual_14d__informed_rrt__20.csv
  - tiago_bimanual_14d__informed_rrt__21.csv
  - tiago_bimanual_14d__informed_rrt__22.csv
  - tiago_bimanual_14d__informed_rrt__23.csv
  - tiago_bimanual_14d__informed_rrt__24.csv
  - tiago_bimanual_14d__informed_rrt__25.csv
  - tiago_bimanual_14d__informed_rrt__26.csv
  - tiago_bimanual_14d__informed_rrt__27.csv
  - tiago_bimanual_14d__informed_rrt__28.csv
  - tiago_bimanual_14d__informed_rrt__29.csv
  - tiago_bimanual_14d__informed_rrt__30.csv
  - tiago_bimanual_14d__informed_rrt__31.csv
  - tiago_bimanual_14d__informed_rrt__32.csv
  - tiago_bimanual_14d__informed_rrt__33.csv
  - tiago_bimanual_14d__informed_rrt__34.csv
  - tiago_bimanual_14d__informed_rrt__35.csv
  - tiago_bimanual_14d__informed_rrt__36.csv
  - tiago_bimanual_14d__informed_rrt__37.csv
  - tiago_bimanual_14d__informed_rrt__38.csv
  - tiago_bimanual_14d__informed_rrt__39.csv
  - tiago_bimanual_14d__informed_rrt__40.csv
  - tiago_bimanual_14d__informed_rrt__41.csv
  - tiago_bimanual_14d__informed_rrt__42.csv
  - tiago_bimanual_14d__informed_rrt__43.csv
  - tiago_bimanual_14d__informed_rrt__44.csv
  - tiago_bimanual_14d__informed_rrt__45.csv
  - tiago_bimanual_14d__informed_rrt__46.csv
  - tiago_bimanual_14d__informed_rrt__47.csv
  - tiago_bimanual_14d__informed_rrt__48.csv
  - tiago_bimanual_14d__informed_rrt__49.csv
  - tiago_bimanual_14d__ait__0.csv
  - tiago_bimanual_14d__ait__1.csv
  - tiago_bimanual_14d__ait__2.csv
  - tiago_bimanual_14d__ait__3.csv
  - tiago_bimanual_14d__ait__4.csv
  - tiago_bimanual_14d__ait__5.csv
  - tiago_bimanual_14d__ait__6.csv
  - tiago_bimanual_14d__ait__7.csv
  - tiago_bimanual_14d__ait__8.csv
  - tiago_bimanual_14d__ait__9.csv
  - tiago_bimanual_14d__ait__10.csv
  - tiago_bimanual_14d__ait__11.csv
  - tiago_bimanual_14d__ait__12.csv
  - tiago_bimanual_14d__ait__13.csv
  - tiago_bimanual_14d__ait__14.csv
  - tiago_bimanual_14d__ait__15.csv
  - tiago_bimanual_14d__ait__16.csv
  - tiago_bimanual_14d__ait__17.csv
  - tiago_bimanual_14d__ait__18.csv
  - tiago_bimanual_14d__ait__19.csv
  - tiago_bimanual_14d__ait__20.csv
  - tiago_bimanual_14d__ait__21.csv
  - tiago_bimanual_14d__ait__22.csv
  - tiago_bimanual_14d__ait__23.csv
  - tiago_bimanual_14d__ait__24.csv
  - tiago_bimanual_14d__ait__25.csv
  - tiago_bimanual_14d__ait__26.csv
  - tiago_bimanual_14d__ait__27.csv
  - tiago_bimanual_14d__ait__28.csv
  - tiago_bimanual_14d__ait__29.csv
  - tiago_bimanual_14d__ait__30.csv
  - tiago_bimanual_14d__ait__31.csv
  - tiago_bimanual_14d__ait__32.csv
  - tiago_bimanual_14d__ait__33.csv
  - tiago_bimanual_14d__ait__34.csv
  - tiago_bimanual_14d__ait__35.csv
  - tiago_bimanual_14d__ait__36.csv
  - tiago_bimanual_14d__ait__37.csv
  - tiago_bimanual_14d__ait__38.csv
  - tiago_bimanual_14d__ait__39.csv
  - tiago_bimanual_14d__ait__40.csv
  - tiago_bimanual_14d__ait__41.csv
  - tiago_bimanual_14d__ait__42.csv
  - tiago_bimanual_14d__ait__43.csv
  - tiago_bimanual_14d__ait__44.csv
  - tiago_bimanual_14d__ait__45.csv
  - tiago_bimanual_14d__ait__46.csv
  - tiago_bimanual_14d__ait__47.csv
  - tiago_bimanual_14d__ait__48.csv
  - tiago_bimanual_14d__ait__49.csv
  - tiago_bimanual_14d__eit__0.csv
  - tiago_bimanual_14d__eit__1.csv
  - tiago_bimanual_14d__eit__2.csv
  - tiago_bimanual_14d__eit__3.csv
  - tiago_bimanual_14d__eit__4.csv
  - tiago_bimanual_14d__eit__5.csv
  - tiago_bimanual_14d__eit__6.csv
  - tiago_bimanual_14d__eit__7.csv
  - tiago_bimanual_14d__eit__8.csv
  - tiago_bimanual_14d__eit__9.csv
  - tiago_bimanual_14d__eit__10.csv
  - tiago_bimanual_14d__eit__11.csv
  - tiago_bimanual_14d__eit__12.csv
  - tiago_bimanual_14d__eit__13.csv
  - tiago_bimanual_14d__eit__14.csv
  - tiago_bimanual_14d__eit__15.csv
  - tiago_bimanual_14d__eit__16.csv
  - tiago_bimanual_14d__eit__17.csv
  - tiago_bimanual_14d__eit__18.csv
  - tiago_bimanual_14d__eit__19.csv
  - tiago_bimanual_14d__eit__20.csv
  - tiago_bimanual_14d__eit__21.csv
  - tiago_bimanual_14d__eit__22.csv
  - tiago_bimanual_14d__eit__23.csv
  - tiago_bimanual_14d__eit__24.csv
  - tiago_bimanual_14d__eit__25.csv
  - tiago_bimanual_14d__eit__26.csv
  - tiago_bimanual_14d__eit__27.csv
  - tiago_bimanual_14d__eit__28.csv
  - tiago_bimanual_14d__eit__29.csv
  - tiago_bimanual_14d__eit__30.csv
  - tiago_bimanual_14d__eit__31.csv
  - tiago_bimanual_14d__eit__32.csv
  - tiago_bimanual_14d__eit__33.csv
  - tiago_bimanual_14d__eit__34.csv
  - tiago_bimanual_14d__eit__35.csv
  - tiago_bimanual_14d__eit__36.csv
  - tiago_bimanual_14d__eit__37.csv
  - tiago_bimanual_14d__eit__38.csv
  - tiago_bimanual_14d__eit__39.csv
  - tiago_bimanual_14d__eit__40.csv
  - tiago_bimanual_14d__eit__41.csv
  - tiago_bimanual_14d__eit__42.csv
  - tiago_bimanual_14d__eit__43.csv
  - tiago_bimanual_14d__eit__44.csv
  - tiago_bimanual_14d__eit__45.csv
  - tiago_bimanual_14d__eit__46.csv
  - tiago_bimanual_14d__eit__47.csv
  - tiago_bimanual_14d__eit__48.csv
  - tiago_bimanual_14d__eit__49.csv
  - tiago_bimanual_14d__apt__0.csv
  - tiago_bimanual_14d__apt__1.csv
  - tiago_bimanual_14d__apt__2.csv
  - tiago_bimanual_14d__apt__3.csv
  - tiago_bimanual_14d__apt__4.csv
  - tiago_bimanual_14d__apt__5.csv
  - tiago_bimanual_14d__apt__6.csv
  - tiago_bimanual_14d__apt__7.csv
  - tiago_bimanual_14d__apt__8.csv
  - tiago_bimanual_14d__apt__9.csv
  - tiago_bimanual_14d__apt__10.csv
  - tiago_bimanual_14d__apt__11.csv
  - tiago_bimanual_14d__apt__12.csv
  - tiago_bimanual_14d__apt__13.csv
  - tiago_bimanual_14d__apt__14.csv
  - tiago_bimanual_14d__apt__15.csv
  - tiago_bimanual_14d__apt__16.csv
  - tiago_bimanual_14d__apt__17.csv
  - tiago_bimanual_14d__apt__18.csv
  - tiago_bimanual_14d__apt__19.csv
  - tiago_bimanual_14d__apt__20.csv
  - tiago_bimanual_14d__apt__21.csv
  - tiago_bimanual_14d__apt__22.csv
  - tiago_bimanual_14d__apt__23.csv
  - tiago_bimanual_14d__apt__24.csv
  - tiago_bimanual_14d__apt__25.csv
  - tiago_bimanual_14d__apt__26.csv
  - tiago_bimanual_14d__apt__27.csv
  - tiago_bimanual_14d__apt__28.csv
  - tiago_bimanual_14d__apt__29.csv
  - tiago_bimanual_14d__apt__30.csv
  - tiago_bimanual_14d__apt__31.csv
  - tiago_bimanual_14d__apt__32.csv
  - tiago_bimanual_14d__apt__33.csv
  - tiago_bimanual_14d__apt__34.csv
  - tiago_bimanual_14d__apt__35.csv
  - tiago_bimanual_14d__apt__36.csv
  - tiago_bimanual_14d__apt__37.csv
  - tiago_bimanual_14d__apt__38.csv
  - tiago_bimanual_14d__apt__39.csv
  - tiago_bimanual_14d__apt__40.csv
  - tiago_bimanual_14d__apt__41.csv
  - tiago_bimanual_14d__apt__42.csv
  - tiago_bimanual_14d__apt__43.csv
  - tiago_bimanual_14d__apt__44.csv
  - tiago_bimanual_14d__apt__45.csv
  - tiago_bimanual_14d__apt__46.csv
  - tiago_bimanual_14d__apt__47.csv
  - tiago_bimanual_14d__apt__48.csv
  - tiago_bimanual_14d__apt__49.csv
