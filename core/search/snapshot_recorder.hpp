#pragma once
// Opt-in snapshots of a batch-informed search (BIT*/RIT*, core/planners/batch_informed_trees.cpp) for the
// plots of `ritstar report`: the tree, the informed set and the CARM scale s(x) (Sec. IV-E) as
// they are at the end of chosen batches. Off unless PlannerSettings::snapshots points at a
// recorder (`ritstar plan --snapshots N`); the search then makes one call at the end of each
// batch and the recorder keeps batch 1 and every N-th. One recorder serves one run (not shared
// between threads). Recording reads the search's state; it changes nothing, so a run with
// snapshots gives the same result as one without.
#include <cstdint>
#include <vector>

#include "core/evaluation/carm.hpp"
#include "core/search/tree.hpp"
#include "core/model/types.hpp"

namespace ritstar {

// Which set a batch's samples were drawn from (Algorithm 1, line 3, and its guards in
// batch_informed_trees.cpp's sample_batch): every set is intersected with the bounds, and
// samples in collision are dropped.
enum class SampledSet {
  kUniform,   // the bounds (no solution yet: the cost is infinite)
  kWhitened,  // Sec. IV-A's whitened informed set { ||W (x - x_s)|| + ||W (x - x_g)|| <= cost }
  kFallback,  // the same with the sqrt(lambda_min) Euclidean W (eq. 15): the whitened set was empty
};

// The set the sampler drew the last batch from, exactly as it used it.
struct SampledRegion {
  SampledSet kind = SampledSet::kUniform;
  double cost = 0.0;  // the cost whose informed set was sampled (inf: kUniform)
  MatrixX whitening;  // the W of that sampler
};

struct SearchSnapshot {
  std::uint32_t batch = 0;
  // Internal best cost (under the current metric, CARM's scale included), inf before a solution.
  // Under CARM it can grow from batch to batch as the metric changes; it is not the sampled set's
  // cost in the admissible form (see `sampled`).
  double c_best = 0.0;
  SampledRegion sampled;  // the set this batch's samples were drawn from
  int dim = 0;
  std::vector<double> states;              // every state of the tree's store, row-major
  std::vector<std::int32_t> parent;        // tree parent index, -1 for none
  std::vector<StateStatus> status;
  int carm_updates = 0;
  // 2-D only: s(x) as L3 reads it (CollisionAdaptiveMetric::l3_scale) at field_res x field_res
  // points spanning the bounds, the first coordinate fastest; empty in other dimensions.
  int field_res = 0;
  std::vector<double> scale;
};

class SnapshotRecorder {
 public:
  // every >= 1: keep batch 1 and every batch divisible by `every`.
  explicit SnapshotRecorder(int every, int field_resolution = 64);
  virtual ~SnapshotRecorder() = default;
  // A recorder that keeps one snapshot, the tree of the last batch (also of a batch the run's stop
  // interrupted), without the 2-D field: what an OMPL planner's getPlannerData() returns
  // (ompl_adapter/rit_star.cpp).
  static SnapshotRecorder last_tree();
  bool keeps_last_only() const noexcept { return last_only_; }

  // Virtual so that a recorder can also follow the batches as they end (the OMPL planner's
  // "iterations" progress property); one call per batch.
  virtual void record(std::uint32_t batch, double c_best, const StateTree& tree, const CollisionAdaptiveMetric& carm,
                      const SampledRegion& sampled, const Bounds& bounds);
  const std::vector<SearchSnapshot>& snapshots() const noexcept { return snapshots_; }

 private:
  int every_;
  int field_resolution_;
  bool last_only_ = false;
  std::vector<SearchSnapshot> snapshots_;
};

}  // namespace ritstar
