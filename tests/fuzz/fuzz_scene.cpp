// libFuzzer target: the scene loader (experiments/scenes/environment.hpp) on a scene file's text,
// as `ritstar plan --scene FILE` loads it: the YAML document, the metric, the obstacles (meshes
// included) into Embree, and for a `robot:` section the URDF, the kinematic tree, the checker and
// the inertia metric. The seeds are the shipped scenes (experiments/environments/).
#include "experiments/scenes/environment.hpp"
#include "tests/fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Named as a file beside the shipped scenes, so that their relative URDF paths (../robots/)
  // resolve as they do for the shipped files.
  static const std::string path = std::string(RITSTAR_SOURCE_DIR) + "/experiments/environments/fuzz-input.yaml";
  return ritstar::fuzz::expect_only_input_errors(
      [&] { const auto env = ritstar::load_scene_text(ritstar::fuzz::input_text(data, size), path); });
}
