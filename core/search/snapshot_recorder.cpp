#include "core/search/snapshot_recorder.hpp"

#include "core/model/error.hpp"

namespace ritstar {

SnapshotRecorder::SnapshotRecorder(int every, int field_resolution)
    : every_(every), field_resolution_(field_resolution) {
  if (every < 1) throw InputError("--snapshots", "must be at least 1 (a snapshot every N batches)");
  if (field_resolution < 2) throw InputError("snapshot field resolution", "must be at least 2");
}

SnapshotRecorder SnapshotRecorder::last_tree() {
  SnapshotRecorder recorder(1);
  recorder.last_only_ = true;
  return recorder;
}

void SnapshotRecorder::record(std::uint32_t batch, double c_best, const StateTree& tree,
                              const CollisionAdaptiveMetric& carm, const SampledRegion& sampled, const Bounds& bounds) {
  if (batch != 1 && batch % static_cast<std::uint32_t>(every_) != 0) return;
  SearchSnapshot s;
  s.batch = batch;
  s.c_best = c_best;
  s.sampled = sampled;
  s.dim = bounds.dim();
  s.states = tree.states();
  s.parent.resize(tree.size());
  s.status.resize(tree.size());
  for (std::uint32_t i = 0; i < tree.size(); ++i) {
    s.parent[i] = tree.parent(i);
    s.status[i] = tree.status(i);
  }
  s.carm_updates = carm.updates();
  if (last_only_) {
    snapshots_.assign(1, std::move(s));
    return;
  }
  if (s.dim == 2) {
    s.field_res = field_resolution_;
    const int n = field_resolution_;
    s.scale.reserve(static_cast<std::size_t>(n * n));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x[2] = {bounds.lower[0] + (bounds.upper[0] - bounds.lower[0]) * i / (n - 1),
                             bounds.lower[1] + (bounds.upper[1] - bounds.lower[1]) * j / (n - 1)};
        s.scale.push_back(carm.active() ? carm.l3_scale(x) : 1.0);
      }
  }
  snapshots_.push_back(std::move(s));
}

}  // namespace ritstar
