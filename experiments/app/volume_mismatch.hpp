#pragma once
// The whitening volume-mismatch experiment of Sec. IV-A: how well the set the sampler draws from,
// the whitened hyperspheroid L^{-T} E (core/search/sampler.cpp with W = L^T from
// mean_metric_whitening), matches the true Riemannian informed set of eq. (IR),
//   I_R = { x in C : d_R(x_s, x) + d_R(x, x_g) <= c },
// on a scene whose metric varies in space (varying_3d, G(x) = G0 (1 + beta ||x - x_c||^2)).
// Run as `ritstar bench --config experiments/configs/volume_mismatch.yaml [--quick] --out DIR`
// (a config whose `report:` is volume_mismatch); `ritstar report DIR` renders its table.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "core/model/metric.hpp"
#include "core/model/types.hpp"
#include "kernels/gauss_legendre.hpp"

namespace ritstar {

// Geodesic distances d_R by relaxation of a K-segment polyline with fixed ends. The length of a
// segment is eq. (9) (GL-n along the straight piece); the polyline starts straight and its energy
// sum_i l_i^2 is minimised by preconditioned gradient descent with a backtracking line search
// (the energy, not the length, so that the waypoints cannot slide along the curve: its minimiser
// is the constant-speed polyline). Every accepted step lowers the energy, so the returned length
// never exceeds the straight edge's cost. The discretisation error shrinks as K grows (the
// experiment reports the change from K to 2K). The minimiser found is the one reached from the
// straight line: for the mild, smooth metrics of this experiment that is the geodesic.
class GeodesicSolver {
 public:
  GeodesicSolver(const MetricField& metric, int segments, int quadrature_nodes, int max_iterations = 60);

  // Cost of the straight segment a -> b split into `segments` pieces, each by GL-n.
  double straight_length(const double* a, const double* b) const;
  // The relaxed polyline's length (<= straight_length(a, b)).
  double distance(const double* a, const double* b) const;

  int segments() const noexcept { return segments_; }
  // Relaxations that stopped at max_iterations rather than converging (a diagnostic).
  mutable std::uint64_t relaxations = 0;
  mutable std::uint64_t unconverged = 0;

 private:
  double piece_length(const double* a, const double* b) const;
  const MetricField& metric_;
  int segments_;
  int dim_;
  int max_iterations_;
  kernels::QuadratureRule rule_;
};

// One row of volume_mismatch.csv: one (beta, cost factor).
struct VolumeMismatchRow {
  double beta = 0, cost_factor = 0, c = 0;
  double d_start_goal = 0;    // d_R(x_s, x_g), relaxed with 2K segments
  double whitened_c_min = 0;  // ||W (x_g - x_s)||, the whitened set's focal distance
  std::uint64_t samples = 0;  // uniform draws in the proposal box
  double proposal_volume = 0;
  double vol_whitened = 0, se_vol_whitened = 0;
  double vol_whitened_formula = 0;  // closed form of the hyperspheroid, NaN if it leaves the bounds
  double vol_true = 0, se_vol_true = 0;
  double vol_intersection = 0, se_vol_intersection = 0;
  double mismatch = 0, se_mismatch = 0;                  // |vol_W - vol_T| / vol_T
  double missed_fraction = 0, se_missed_fraction = 0;    // of the true set, outside the whitened set
  double outside_fraction = 0, se_outside_fraction = 0;  // of the whitened set, outside the true set
  std::uint64_t sampler_draws = 0;                       // drawn by InformedSampler::sample itself
  double sampler_outside_fraction = 0, se_sampler_outside_fraction = 0;
  int segments = 0;
  double vol_true_refined = 0;  // with 2K segments, the same draws
  double refinement_change = 0, se_refinement_change = 0;
  std::uint64_t relaxations = 0, unconverged = 0;
  // RIT*'s admissible form (core/search/admissible_set.hpp): the same whitened set at the
  // enlarged cost c' = admissible_factor * c, and the share of I_R it misses (zero by its
  // containment argument, up to the geodesic solver's discretisation).
  double admissible_factor = 0;
  double admissible_missed_fraction = 0, se_admissible_missed_fraction = 0;
};

struct VolumeMismatchConfig {
  std::string name = "volume_mismatch";
  std::string description;
  std::string config_file;
  std::string env = "varying_3d";
  std::vector<double> betas;
  std::vector<double> cost_factors;
  std::uint64_t samples = 200000;
  std::uint64_t sampler_samples = 50000;
  int segments = 8;
  int quadrature_nodes = 4;
  int max_iterations = 60;
  std::uint64_t seed = 60;
  bool quick = false;
  std::vector<std::pair<double, double>> paper;  // (beta, the paper's median mismatch in %)
};

// True when the YAML file is a volume-mismatch config (its `report:` is volume_mismatch).
bool is_volume_mismatch_config(const std::string& path);
// Reads and checks a config; throws InputError naming the file and key.
VolumeMismatchConfig load_volume_mismatch_config(const std::string& path, bool quick);
// Runs the experiment for every (beta, cost factor) and, when out_dir is not empty, writes
// volume_mismatch.csv, campaign.yaml and metadata.yaml there (after all rows are computed, every
// file atomically). Everything is validated before any work or output.
std::vector<VolumeMismatchRow> run_volume_mismatch(const VolumeMismatchConfig& config, const std::string& out_dir,
                                                   std::ostream& log);

const std::vector<std::string>& volume_mismatch_columns();
std::vector<std::string> volume_mismatch_fields(const VolumeMismatchRow& row);

}  // namespace ritstar
