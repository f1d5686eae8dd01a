// The SIMD dispatch (kernels/simd_dispatch.hpp): a target is selected, and a request for an unknown
// one changes nothing.
#include <gtest/gtest.h>

#include <string>

#include "kernels/simd_dispatch.hpp"

namespace ritstar {
namespace {

TEST(SimdDispatch, ReportsATarget) {
  EXPECT_FALSE(kernels::simd_target_name().empty());
  EXPECT_NE(kernels::simd_target_name(), "none");
  EXPECT_FALSE(kernels::simd_compiled_targets().empty());
  const std::string best = kernels::simd_target_name();
  EXPECT_FALSE(kernels::simd_select_target_for_testing("no such target"));
  EXPECT_EQ(kernels::simd_target_name(), best);
}

}  // namespace
}  // namespace ritstar
