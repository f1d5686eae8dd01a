#include "core/planners/settings.hpp"

#include <cmath>
#include <string>

#include "core/model/error.hpp"

namespace ritstar {

void CommonSettings::validate() const {
  if (batch_size < 1) throw InputError("batch_size", "must be at least 1, got " + std::to_string(batch_size));
  if (max_batches < 1) throw InputError("max_batches", "must be at least 1, got " + std::to_string(max_batches));
  if (!(time_limit_s > 0.0)) throw InputError("time_limit", "must be positive");
  if (!(radius_factor > 0.0) || !std::isfinite(radius_factor)) throw InputError("radius_factor", "must be positive");
  if (quadrature_nodes < 1 || quadrature_nodes > 256) throw InputError("quadrature_nodes", "must be in [1, 256]");
  if (cascade_bound_segments < 0 || cascade_bound_segments > 16)
    throw InputError("cascade_bound_segments", "must be in [0, 16]");
  if (cache_resolution < 2) throw InputError("cache_resolution", "must be at least 2");
  if (memory_limit_mb < 0)
    throw InputError("memory_limit_mb",
                     "must be 0 (half the physical memory) or more, got " + std::to_string(memory_limit_mb));
  if (!(carm.sigma > 0.0) || !std::isfinite(carm.sigma)) throw InputError("carm.sigma", "must be positive");
  if (!(carm.alpha >= 0.0) || !std::isfinite(carm.alpha)) throw InputError("carm.alpha", "must be non-negative");
  if (carm.update_every < 1) throw InputError("carm.update_every", "must be at least 1");
  if (!(carm.freeze_tolerance >= 0.0)) throw InputError("carm.freeze_tolerance", "must be non-negative");
  if (motion.checks_per_edge < 1) throw InputError("collision.checks_per_edge", "must be at least 1");
  if (!(motion.max_step > 0.0)) throw InputError("collision.max_step", "must be positive");
  if (!(path_check_grace_s >= 0.0) || !std::isfinite(path_check_grace_s))
    throw InputError("path_check_grace", "must be a finite number of seconds >= 0");
  if (report.quadrature_nodes < 1 || report.quadrature_nodes > 256)
    throw InputError("report.quadrature_nodes", "must be in [1, 256]");
  if (report.subdivisions < 1) throw InputError("report.subdivisions", "must be at least 1");
  refine.validate();
  if (refine_hand_back_max < 0)
    throw InputError("refine.hand_back_max", "must be 0 (all) or more, got " + std::to_string(refine_hand_back_max));
}

void BatchInformedSettings::validate() const {
  if (mean_metric_points < 1) throw InputError("mean_metric_points", "must be at least 1");
  if (threads < 0) throw InputError("threads", "must be 0 (all cores) or positive, got " + std::to_string(threads));
  if (edge_batch < 0 || edge_batch > 4096)
    throw InputError("edge_batch", "must be in [0, 4096] (0: automatic), got " + std::to_string(edge_batch));
  if (!(k_factor > 0.0) || !std::isfinite(k_factor)) throw InputError("k_factor", "must be positive");
  if (!(carm_order_weight >= 0.0) || !std::isfinite(carm_order_weight))
    throw InputError("carm_order_weight", "must be a finite weight >= 0");
}

void InformedRrtSettings::validate() const {
  if (!(goal_bias >= 0.0 && goal_bias <= 1.0)) throw InputError("rrt.goal_bias", "must be in [0, 1]");
  if (!std::isfinite(range) || range < 0.0)
    throw InputError("rrt.range", "must be a finite length >= 0 (0: 0.2 x the maximum extent)");
  if (!(rewire_factor > 0.0) || !std::isfinite(rewire_factor)) throw InputError("rrt.rewire_factor", "must be positive");
  if (!(prune_threshold >= 0.0 && prune_threshold <= 1.0)) throw InputError("rrt.prune_threshold", "must be in [0, 1]");
  if (sampling_attempts < 1) throw InputError("rrt.sampling_attempts", "must be at least 1");
}

void AitSettings::validate() const {
  if (!(rewire_factor > 0.0) || !std::isfinite(rewire_factor)) throw InputError("ait.rewire_factor", "must be positive");
}

void EitSettings::validate() const {
  if (!(rewire_factor > 0.0) || !std::isfinite(rewire_factor)) throw InputError("eit.rewire_factor", "must be positive");
  if (initial_sparse_checks < 1) throw InputError("eit.initial_sparse_checks", "must be at least 1");
}

void AptSettings::validate(int max_batch_size) const {
  if (min_batch_size < 1 || min_batch_size > max_batch_size)
    throw InputError("apt.min_batch_size", "must be in [1, batch_size], got " + std::to_string(min_batch_size));
  if (!(batch_sigmoid_steepness > 0.0) || !std::isfinite(batch_sigmoid_steepness))
    throw InputError("apt.batch_sigmoid_steepness", "must be positive");
  if (!(min_charge >= 0.0) || !(max_charge >= min_charge) || !std::isfinite(max_charge))
    throw InputError("apt.max_charge", "charges must satisfy 0 <= apt.min_charge <= apt.max_charge");
  if (!(charge_steepness > 0.0) || !std::isfinite(charge_steepness))
    throw InputError("apt.charge_steepness", "must be positive");
  if (force_passes < 1 || force_passes > 16) throw InputError("apt.force_passes", "must be in [1, 16]");
  if (connection == NeighbourConnection::kKNearest && on_demand_neighbours)
    throw InputError("apt.on_demand_neighbours",
                     "needs apt.connection = radius: the k-nearest graph keeps its lists from batch to batch");
  if (connection == NeighbourConnection::kKNearest && elliptical_neighbours)
    throw InputError("apt.connection",
                     "k_nearest needs apt.elliptical_neighbours = false: the elliptical module stretches the r-disc");
}

namespace {

// A thread's CPU clock sees only its own thread's work: a run on several threads would count a
// fraction of its work against its budget.
void check_clock_threads(const PlannerSettings& settings) {
  if (settings.clock == ClockKind::kThreadCpu && settings.bit.threads != 1)
    throw InputError("clock", "thread_cpu counts one thread's CPU time and needs threads=1, got threads=" +
                                  std::to_string(settings.bit.threads));
}

}  // namespace

void PlannerSettings::validate(PlannerFamily family) const {
  CommonSettings::validate();
  if (family_uses(family, SettingsPart::kBatchInformed)) {
    bit.validate();
    check_clock_threads(*this);
  }
  if (family_uses(family, SettingsPart::kInformedRrt)) rrt.validate();
  if (family_uses(family, SettingsPart::kAit)) ait.validate();
  if (family_uses(family, SettingsPart::kEit)) eit.validate();
  if (family_uses(family, SettingsPart::kApt)) apt.validate(batch_size);
}

void PlannerSettings::validate_every_part() const {
  CommonSettings::validate();
  bit.validate();
  check_clock_threads(*this);
  rrt.validate();
  ait.validate();
  eit.validate();
  apt.validate(batch_size);
}

}  // namespace ritstar
