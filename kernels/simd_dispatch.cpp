#include "kernels/simd_dispatch.hpp"

#include "hwy/highway.h"
#include "hwy/targets.h"

namespace ritstar::kernels {

std::string simd_target_name() {
  // The best target that is both compiled in and supported: what HWY_DYNAMIC_DISPATCH selects.
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  return targets.empty() ? std::string("none") : std::string(hwy::TargetName(targets.front()));
}

std::vector<std::string> simd_compiled_targets() {
  std::vector<std::string> names;
  for (const int64_t target : hwy::SupportedAndGeneratedTargets()) names.emplace_back(hwy::TargetName(target));
  return names;
}

bool simd_select_target_for_testing(const std::string& name) {
  hwy::SetSupportedTargetsForTest(0);  // back to what the CPU supports
  if (name.empty()) return true;
  for (const int64_t target : hwy::SupportedAndGeneratedTargets()) {
    if (name == hwy::TargetName(target)) {
      hwy::SetSupportedTargetsForTest(target);
      return true;
    }
  }
  return false;
}

}  // namespace ritstar::kernels
