#pragma once
// The two manipulator environments of Sec. V-A, for the suites that run on both (the environments'
// own tests and the planners' on them).

namespace ritstar::test_support {

struct EnvCase {
  const char* name;
  int dim;
  double paper_kappa;
};

inline constexpr EnvCase kManipulatorScenes[] = {{"ur10_drill_6d", 6, 12.0}, {"tiago_bimanual_14d", 14, 18.0}};

}  // namespace ritstar::test_support
