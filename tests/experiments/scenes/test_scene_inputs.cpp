// Scene inputs the fuzzing of the scene loader turned up (tests/fuzz/, regression inputs in
// tests/fuzz/corpus/scene/): each is refused with an InputError that names the file, the section
// and the line, instead of escaping as a yaml-cpp error or silently dropping an obstacle.
#include <gtest/gtest.h>

#include <string>

#include "core/model/error.hpp"
#include "experiments/scenes/environment.hpp"

namespace ritstar {
namespace {

const std::string kSquare =
    "bounds: {lower: [-1, -1], upper: [1, 1]}\n"
    "start: [-0.9, -0.9]\n"
    "goal: [0.9, 0.9]\n";

// The InputError of loading `text` as scene.yaml in the shipped scenes' folder.
InputError refusal(const std::string& text) {
  try {
    load_scene_text(text, std::string(RITSTAR_SOURCE_DIR) + "/experiments/environments/scene.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", "");
}

TEST(SceneInputs, AKeyThatIsNotANameIsRefusedWithItsLine) {
  const InputError list_key = refusal(kSquare + "planner: {[collision.max_step]: 0.05}\n");
  EXPECT_NE(std::string(list_key.what()).find("scene.yaml: planner"), std::string::npos) << list_key.what();
  EXPECT_NE(list_key.problem().find("expected a name as key (line 4), got a list"), std::string::npos)
      << list_key.problem();
  const InputError null_key = refusal(kSquare + "planner:\n  ~: 1\n");
  EXPECT_NE(null_key.problem().find("(line 5), got a null"), std::string::npos) << null_key.problem();
}

TEST(SceneInputs, ObstaclesBeyondSinglePrecisionAreRefused) {
  const InputError box = refusal(kSquare + "obstacles:\n  - box: {min: [-1e308, 0.1], max: [1e308, 0.2]}\n");
  EXPECT_NE(std::string(box.what()).find("obstacles[0].box (line 5)"), std::string::npos) << box.what();
  EXPECT_NE(box.problem().find("single-precision"), std::string::npos) << box.problem();
  // The largest float is accepted.
  EXPECT_NO_THROW(
      load_scene_text(kSquare + "obstacles:\n  - box: {min: [-3.4e38, 0.1], max: [3.4e38, 0.2]}\n", "scene.yaml"));

  const std::string mesh = "obstacles:\n  - mesh: {file: ../../tests/fuzz/corpus/obj/cube_quads.obj, ";
  const InputError scaled = refusal(kSquare + mesh + "scale: 1e300}\n");
  EXPECT_NE(std::string(scaled.what()).find("obstacles[0].mesh (line 5)"), std::string::npos) << scaled.what();
  EXPECT_NE(refusal(kSquare + mesh + "translate: [0, 0, 1e39]}\n").problem().find("single-precision"),
            std::string::npos);
  const InputError zero = refusal(kSquare + mesh + "scale: 0}\n");
  EXPECT_NE(std::string(zero.what()).find("obstacles[0].mesh.scale (line 5)"), std::string::npos) << zero.what();
}

}  // namespace
}  // namespace ritstar
