# Sec. IV-A: the whitening volume mismatch. The sampler draws from L^{-T} E, the hyperspheroid of
# the mean metric G_bar on the start-goal segment (core/search/sampler.cpp, mean_metric_whitening); the
# true Riemannian informed set of eq. (IR) is { x : d_R(x_s, x) + d_R(x, x_g) <= c }. On varying_3d,
# G(x) = diag(1, 3, 6) (1 + beta ||x - x_c||^2), for each beta both volumes are estimated by Monte
# Carlo, with c = cost_factor * d_R(x_s, x_g) (geodesics by polyline relaxation, K = segments and
# 2K to show the discretisation error; see experiments/README.md). Paper: median mismatch < 0.5 %
# (beta = 0), 2.7 % (beta = 1), 6.1 % (beta = 2); no number is given for beta = 0.5.
# `ritstar bench --config THIS [--quick] --out DIR`, then `ritstar report DIR`.
name: volume_mismatch
description: "Whitening volume mismatch (Sec. IV-A): vol(L^-T E) against the true Riemannian informed set"
report: volume_mismatch
env: varying_3d
betas: [0, 0.5, 1, 2]
cost_factors: [1.1]
protocol: {samples: 400000, sampler_samples: 100000, segments: 8, quadrature_nodes: 4, seed: 60}
quick: {samples: 20000, sampler_samples: 5000, segments: 4}
paper: {0: 0.5, 1: 2.7, 2: 6.1}
