// The whitening volume-mismatch experiment (Sec. IV-A): the geodesic solver against closed-form
// distances, the Monte Carlo volumes against the hyperspheroid formula and against each other, and
// the command line in quick mode.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/model/error.hpp"
#include "experiments/app/volume_mismatch.hpp"
#include "core/model/metric_fields.hpp"
#include "tests/support/binary_runner.hpp"

namespace ritstar {
namespace {
namespace fs = std::filesystem;

// The Poincare half-plane, G(x) = I / x_1^2 on x_1 > 0: its geodesics are half-circles and
// d((a, y1), (b, y2)) = arccosh(1 + ((a - b)^2 + (y1 - y2)^2) / (2 y1 y2)), so the straight edge
// is strictly longer than the geodesic whenever the points are not vertically aligned.
class HalfPlaneMetric final : public MetricField {
 public:
  HalfPlaneMetric() : MetricField(2) {}
  void evaluate(const double* x, double* out) const noexcept override {
    const double f = 1.0 / (x[1] * x[1]);
    out[0] = f, out[1] = 0.0, out[2] = 0.0, out[3] = f;
  }
  EigenBounds eigen_bounds(const double*, const double* hi) const override {
    return {1.0 / (hi[1] * hi[1]), 1e300};
  }
  std::string describe() const override { return "half-plane"; }
};

TEST(Geodesic, MatchesTheHalfPlaneDistance) {
  const HalfPlaneMetric metric;
  const double a[2] = {0.0, 1.0}, b[2] = {1.0, 1.0};
  const double exact = std::acosh(1.0 + 1.0 / 2.0);  // 0.9624, against the straight edge's 1
  GeodesicSolver coarse(metric, 8, 4), fine(metric, 32, 4);
  EXPECT_NEAR(coarse.straight_length(a, b), 1.0, 1e-12);
  const double d8 = coarse.distance(a, b), d32 = fine.distance(a, b);
  EXPECT_LT(d32, 1.0 - 0.03);
  EXPECT_NEAR(d32, exact, 2e-4);
  // Refining the polyline moves it towards the geodesic from above.
  EXPECT_GE(d8, d32 - 1e-9);
  EXPECT_LT(std::abs(d8 - exact), 5e-3);
  EXPECT_EQ(fine.unconverged, 0u);
}

TEST(Geodesic, IsTheStraightCostForAConstantMetric) {
  MatrixX g(3, 3);
  g << 2.0, 0.3, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0, 4.0;
  const ConstantMetric metric(g);
  const double a[3] = {0.1, 0.2, 0.3}, b[3] = {0.7, -0.4, 0.9};
  VectorX delta(3);
  delta << 0.6, -0.6, 0.6;
  const double exact = std::sqrt(delta.dot(g * delta));
  GeodesicSolver solver(metric, 8, 4);
  EXPECT_NEAR(solver.straight_length(a, b), exact, 1e-12);
  EXPECT_NEAR(solver.distance(a, b), exact, 1e-9);
}

VolumeMismatchConfig quick_config() {
  return load_volume_mismatch_config(std::string(RITSTAR_SOURCE_DIR) + "/experiments/configs/volume_mismatch.yaml", true);
}

TEST(VolumeMismatch, QuickRunIsConsistent) {
  const VolumeMismatchConfig config = quick_config();
  std::ostringstream log;
  const auto rows = run_volume_mismatch(config, "", log);
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& r : rows) {
    SCOPED_TRACE("beta = " + std::to_string(r.beta));
    EXPECT_GT(r.vol_whitened, 0.0);
    EXPECT_GT(r.vol_true, 0.0);
    EXPECT_LE(r.vol_intersection, std::min(r.vol_whitened, r.vol_true) + 1e-15);
    // The hyperspheroid lies inside the unit cube here, so its closed-form volume is what the
    // Monte Carlo estimates.
    ASSERT_TRUE(std::isfinite(r.vol_whitened_formula));
    EXPECT_LT(std::abs(r.vol_whitened - r.vol_whitened_formula), 4.0 * r.se_vol_whitened);
    // Two estimates of the share of the whitened set outside I_R: uniform draws in a box, and the
    // planner's sampler itself.
    const double se = std::hypot(r.se_outside_fraction, r.se_sampler_outside_fraction);
    EXPECT_LT(std::abs(r.outside_fraction - r.sampler_outside_fraction), 4.0 * se + 1e-12);
    EXPECT_GE(r.d_start_goal, 0.0);
    EXPECT_NEAR(r.c, 1.1 * r.d_start_goal, 1e-12);
    // RIT*'s admissible set contains I_R at every beta (core/search/admissible_set.hpp).
    EXPECT_GE(r.admissible_factor, 1.0);
    EXPECT_EQ(r.admissible_missed_fraction, 0.0);
  }
  // beta = 0: G is constant, mean-metric whitening is exact and the two sets coincide.
  EXPECT_EQ(rows[0].beta, 0.0);
  EXPECT_LT(rows[0].mismatch, 3.0 * rows[0].se_mismatch + 1e-9);
  EXPECT_LT(rows[0].missed_fraction, 1e-9);
  EXPECT_LT(rows[0].outside_fraction, 1e-9);
  EXPECT_NEAR(rows[0].d_start_goal, 0.8, 1e-12);  // sqrt(0.8^2 * 1): along the x axis, G_11 = 1
  // beta = 2: the metric varies; the whitened set misses part of I_R measurably.
  EXPECT_GT(rows[3].mismatch, 3.0 * rows[3].se_mismatch);
  EXPECT_GT(rows[3].missed_fraction, 0.0);
  EXPECT_EQ(rows[0].admissible_factor, 1.0);  // exact for a constant G
  EXPECT_GT(rows[3].admissible_factor, 1.0);
}

// At c = 1.1 d_R the whitened set lies inside I_R, so the comparison above of the two
// outside-fraction estimates compares zeros. With a looser cost bound part of the whitened set
// falls outside I_R, and the planner's sampler must see the share the box estimate sees.
TEST(VolumeMismatch, SamplerSeesTheOutsideShareTheBoxEstimateSees) {
  VolumeMismatchConfig config = quick_config();
  config.betas = {2.0};
  config.cost_factors = {1.5};
  std::ostringstream log;
  const auto rows = run_volume_mismatch(config, "", log);
  ASSERT_EQ(rows.size(), 1u);
  const auto& r = rows[0];
  EXPECT_GT(r.outside_fraction, 5.0 * r.se_outside_fraction);
  EXPECT_GT(r.sampler_outside_fraction, 5.0 * r.se_sampler_outside_fraction);
  const double se = std::hypot(r.se_outside_fraction, r.se_sampler_outside_fraction);
  EXPECT_LT(std::abs(r.outside_fraction - r.sampler_outside_fraction), 4.0 * se);
}

TEST(VolumeMismatch, BadConfigNamesTheKey) {
  const fs::path dir = fs::temp_directory_path() / ("ritstar_vm_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "bad.yaml").string();
  std::ofstream(path) << "report: volume_mismatch\nenv: varying_3d\nbetas: [0, -1]\ncost_factors: [1.1]\n";
  try {
    load_volume_mismatch_config(path, false);
    ADD_FAILURE() << "a negative beta was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("betas"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

int run(const std::string& arguments) { return test_support::run_ritstar(arguments).exit_code; }

TEST(VolumeMismatch, CommandLineQuickModeAndReport) {
  const fs::path dir = fs::temp_directory_path() / ("ritstar_vm_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string config = std::string(RITSTAR_SOURCE_DIR) + "/experiments/configs/volume_mismatch.yaml";
  // Campaign flags do not apply: exit code 2 and nothing written.
  EXPECT_EQ(run("bench --config " + config + " --quick --trials 3 --out " + (dir / "x").string()), 2);
  EXPECT_FALSE(fs::exists(dir / "x"));
  ASSERT_EQ(run("bench --config " + config + " --quick --out " + (dir / "vm").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "vm" / "volume_mismatch.csv"));
  EXPECT_TRUE(fs::exists(dir / "vm" / "metadata.yaml"));
  ASSERT_EQ(run("report " + (dir / "vm").string()), 0);
  std::ifstream md(dir / "vm" / "report" / "report.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("beta = 2"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("(paper 2.7)"), std::string::npos) << text.str();
  EXPECT_TRUE(fs::exists(dir / "vm" / "report" / "tables.tex"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ritstar
