// Point-robot motion checks, one Embree ray at a time versus 16-wide ray packets
// (geometry/point_robot.hpp: check_motion versus check_motions), in continuous mode with first
// hits (CARM learning, Sec. IV-E) and without (validity alone: occlusion rays). The batches are
// what a planner's expansion produces: a valid state and the edges to its `size` nearest valid
// neighbours among 1000 uniform valid samples (an RGG batch). Figures in bench/README.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/search/neighbours.hpp"
#include "core/model/rng.hpp"
#include "core/model/validity.hpp"
#include "experiments/scenes/environment.hpp"
#include "geometry/point_robot.hpp"

namespace {
using namespace ritstar;

struct EdgeBatches {
  std::unique_ptr<Environment> env;
  int d = 0;
  std::vector<double> states;  // row-major valid samples
  // Per batch, `size` (from, to) pairs of pointers into states.
  std::vector<std::vector<const double*>> from, to;
};

constexpr std::size_t kSamples = 1000;
constexpr std::size_t kBatches = 256;

EdgeBatches make_batches(const char* env_name, int size) {
  if (std::getenv("RITSTAR_DATA_DIR") == nullptr) setenv("RITSTAR_DATA_DIR", RITSTAR_DATA_DIR_DEFAULT, 1);
  EdgeBatches batches;
  batches.env = load_builtin_environment(env_name);
  const ValidityChecker& checker = *batches.env->problem.validity;
  const Bounds& bounds = batches.env->problem.bounds;
  const int d = checker.dim();
  batches.d = d;
  RandomStream rng(77, StreamId::kTesting);
  std::vector<double> x(static_cast<std::size_t>(d));
  while (batches.states.size() < kSamples * static_cast<std::size_t>(d)) {
    for (int i = 0; i < d; ++i) x[i] = rng.uniform(bounds.lower[i], bounds.upper[i]);
    if (checker.is_state_valid(x.data())) batches.states.insert(batches.states.end(), x.begin(), x.end());
  }
  std::vector<std::uint32_t> ids(kSamples);
  for (std::size_t i = 0; i < kSamples; ++i) ids[i] = static_cast<std::uint32_t>(i);
  NeighbourIndex index;
  index.build(batches.states.data(), ids.data(), kSamples, d);
  std::vector<std::uint32_t> near;
  for (std::size_t v = 0; v < kBatches; ++v) {
    const double* centre = batches.states.data() + v * static_cast<std::size_t>(d);
    index.knn_search(centre, static_cast<std::size_t>(size) + 1, near);  // the first is v itself
    batches.from.emplace_back();
    batches.to.emplace_back();
    for (std::size_t k = 1; k < near.size(); ++k) {
      batches.from.back().push_back(centre);
      batches.to.back().push_back(batches.states.data() + near[k] * static_cast<std::size_t>(d));
    }
  }
  return batches;
}

// How a batch is checked: a check_motion loop; the batch entry check_motions (packets from 6
// edges on); or always one Embree packet, at the scene level (to measure where packets win).
enum class Path { kSingle, kBatch, kPacket };

void BM_PointRobotMotions(benchmark::State& state, const char* env_name, Path path, bool with_hits) {
  const int size = static_cast<int>(state.range(0));
  const EdgeBatches batches = make_batches(env_name, size);
  const ValidityChecker& checker = *batches.env->problem.validity;
  const auto* robot = dynamic_cast<const PointRobotChecker*>(&checker);
  if (robot == nullptr) {
    state.SkipWithError("not a point-robot environment");
    return;
  }
  MotionCheckSettings settings;
  settings.mode = CollisionMode::kContinuous;
  std::vector<MotionCheck> out(static_cast<std::size_t>(size));
  std::vector<double> hits(static_cast<std::size_t>(size * batches.d));
  double* hit_rows = with_hits ? hits.data() : nullptr;
  std::array<double, 3> from3[EmbreeScene::kPacketWidth], to3[EmbreeScene::kPacketWidth];
  double t[EmbreeScene::kPacketWidth];
  bool blocked[EmbreeScene::kPacketWidth];
  std::size_t b = 0, invalid = 0, edges = 0;
  for (auto _ : state) {
    const auto& from = batches.from[b % kBatches];
    const auto& to = batches.to[b % kBatches];
    const int count = static_cast<int>(from.size());
    switch (path) {
      case Path::kSingle:
        for (int i = 0; i < count; ++i)
          out[i] = checker.check_motion(from[i], to[i], settings, with_hits ? hit_rows + i * batches.d : nullptr);
        break;
      case Path::kBatch:
        checker.check_motions(from.data(), to.data(), count, settings, out.data(), hit_rows);
        break;
      case Path::kPacket:
        for (int i = 0; i < count; ++i) {
          from3[i] = {from[i][0], from[i][1], batches.d == 3 ? from[i][2] : 0.0};
          to3[i] = {to[i][0], to[i][1], batches.d == 3 ? to[i][2] : 0.0};
        }
        if (with_hits) {
          robot->scene().first_hits(from3, to3, count, t);
          for (int i = 0; i < count; ++i) out[i].valid = t[i] < 0.0;
        } else {
          robot->scene().segments_blocked(from3, to3, count, blocked);
          for (int i = 0; i < count; ++i) out[i].valid = !blocked[i];
        }
        break;
    }
    for (int i = 0; i < count; ++i) invalid += !out[i].valid;
    edges += static_cast<std::size_t>(count);
    ++b;
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(edges));
  state.counters["invalid_share"] = static_cast<double>(invalid) / static_cast<double>(std::max<std::size_t>(edges, 1));
}

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

[[maybe_unused]] const bool registered = [] {
  for (const char* env : {"random_world_2d", "diagonal_3d"})
    for (const bool with_hits : {true, false})
      for (const auto& [path, path_name] : {std::pair{Path::kSingle, "single"}, std::pair{Path::kBatch, "check_motions"},
                                            std::pair{Path::kPacket, "packet"}}) {
        const std::string name =
            std::string("Collision/") + env + (with_hits ? "/first_hit/" : "/occluded/") + path_name;
        benchmark::RegisterBenchmark(name.c_str(), BM_PointRobotMotions, env, path, with_hits)
            ->Arg(4)
            ->Arg(6)
            ->Arg(8)
            ->Arg(16)
            ->ArgName("batch")
            ->Unit(benchmark::kMicrosecond)
            ->ComputeStatistics("min", minimum);
      }
  return true;
}();

}  // namespace
