// Scenes and robots brought from elsewhere, through the `ritstar` program as a user meets it:
// MoveIt planning-scene files as obstacles (experiments/examples/moveit/) and a robot whose links
// are STL, COLLADA and OBJ meshes (experiments/examples/mesh_arm/) plan end to end, and malformed
// ones are refused with the file and line, exit code 2 and no output.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/binary_runner.hpp"

namespace ritstar {
namespace {
namespace fs = std::filesystem;

using test_support::Outcome;
using test_support::slurp;

const fs::path kExamples = fs::path(RITSTAR_SOURCE_DIR) / "experiments" / "examples";

// The one row of a single trial's trials.csv, by column name.
std::map<std::string, std::string> trial_row(const std::string& csv) {
  std::istringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::map<std::string, std::string> out;
  std::istringstream h(header), r(row);
  std::string name, value;
  while (std::getline(h, name, ',') && std::getline(r, value, ',')) out[name] = value;
  return out;
}

class ImportedScenes : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
    return path.string();
  }

  // A planning run that must succeed with a path that the exact check accepts.
  std::map<std::string, std::string> plan(const std::string& scene, const std::string& extra = "") {
    const std::string out = (dir_ / "out").string();
    const Outcome o = test_support::run_ritstar("plan --scene " + scene + " --planner rit --seed 3 --max-batches 15 " +
                                                extra + " --out " + out);
    EXPECT_EQ(o.exit_code, 0) << o.err;
    auto row = trial_row(slurp(out + "/trials.csv"));
    EXPECT_EQ(row["success"], "1") << o.out;
    EXPECT_EQ(row["path_valid_exact"], "1") << o.out;
    fs::remove_all(out);
    return row;
  }

  // Bad input: exit code 2, a message naming `needle`, and no output directory.
  void expect_rejected(const std::string& scene, const std::string& needle) {
    const std::string out = (dir_ / "out").string();
    const Outcome o =
        test_support::run_ritstar("plan --scene " + scene + " --planner rit --max-batches 2 --out " + out);
    EXPECT_EQ(o.exit_code, 2) << o.err;
    EXPECT_NE(o.err.find("ritstar: error:"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find(needle), std::string::npos) << "message should name '" << needle << "': " << o.err;
    EXPECT_FALSE(fs::exists(out));
  }

  const test_support::ScratchDir scratch_{"ritstar_imported"};
  const fs::path dir_ = scratch_.path();
};

TEST_F(ImportedScenes, MoveItSceneWithEveryShapeInBothLayoutsPlans) {
  // Boxes, spheres, cylinders, cones and meshes, in the newer layout (object poses) and the older.
  const auto row = plan((kExamples / "moveit" / "point_robot_3d.yaml").string());
  // The pillar (a sphere of radius 0.2 about the segment's midpoint) blocks the straight line.
  const double straight = std::sqrt(0.9 * 0.9 + 1.8 * 1.8);
  EXPECT_GT(std::stod(row.at("c_final")), 1.01 * straight);
}

TEST_F(ImportedScenes, MoveItShapesAreObstacles) {
  // A start inside each kind of shape is refused as in collision: the shapes are solids where
  // MoveIt puts them (object pose, then shape pose).
  const std::string scene_file = (kExamples / "moveit" / "every_shape.scene").string();
  const std::string old_file = (kExamples / "moveit" / "every_shape_old_layout.scene").string();
  for (const auto& [file, point] : std::vector<std::pair<std::string, std::string>>{
           {scene_file, "[0.5, 0.0, 0.5]"},       // the pillar's sphere
           {scene_file, "[0.5, 0.0, 0.95]"},      // its cylinder, above the sphere
           {scene_file, "[0.3, -0.5, 0.5]"},      // the cone, turned about x
           {scene_file, "[0.72, 0.53, 0.33]"},    // the tetrahedron
           {scene_file, "[0.75, -0.3, 0.65]"},    // the box
           {old_file, "[0.23, 0.62, 0.22]"},      // the older layout's box
           {old_file, "[0.8, 0.2, 0.85]"},        // sphere
           {old_file, "[0.2, 0.3, 0.88]"},        // cylinder
           {old_file, "[0.5, 0.7, 0.2]"},         // cone
           {old_file, "[0.33, -0.17, 0.13]"}}) {  // mesh
    const std::string scene =
        write("inside.yaml", "bounds: {lower: [0, -1, 0], upper: [1, 1, 1]}\nstart: " + point +
                                 "\ngoal: [0.95, 0.9, 0.5]\nobstacles:\n  - moveit_scene: {file: " + file + "}\n");
    expect_rejected(scene, "start");
  }
}

TEST_F(ImportedScenes, MalformedMoveItScenesNameTheFileAndLine) {
  const auto scene_with = [&](const std::string& scene_text, const std::string& entry_extra = "") {
    write("bad.scene", scene_text);
    return write("uses_bad.yaml",
                 "bounds: {lower: [0, 0, 0], upper: [1, 1, 1]}\nstart: [0.1, 0.1, 0.1]\ngoal: [0.9, 0.9, 0.9]\n"
                 "obstacles:\n  - moveit_scene: {file: bad.scene" +
                     entry_extra + "}\n");
  };
  const std::string bad = (dir_ / "bad.scene").string();
  expect_rejected(scene_with("s\n* floor\n1\nplane\n0 0 1 0\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n"),
                  bad + ": line 4: object 'floor' has a plane, which is not supported");
  expect_rejected(scene_with("s\n* o\n1\nbox\n0.1 0.2 high\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n"),
                  bad + ": line 5: expected the z size of box in object 'o', got 'high'");
  expect_rejected(scene_with("s\n* o\n1\nsphere\n0.1\n0.5 0.5 0.5\n0 0 0 1\n0 0 0 0\n"), "no `.` terminator");
  expect_rejected(scene_with("s\n* o\n1\ncapsule\n0.1 0.2\n.\n"), bad + ": line 4: unknown shape type 'capsule'");
  // The obstacle entry's own keys are checked strictly.
  expect_rejected(scene_with("s\n.\n", ", segmnts: 8"), "unknown key 'segmnts'");
  expect_rejected(scene_with("s\n* o\n1\nsphere\n0.1\n0.5 0.5 0.5\n0 0 0 1\n0 0 0 0\n.\n", ", segments: 2"),
                  "segments (line 5): must be in [4, 1024]");
  expect_rejected(scene_with("s\n.\n"), "the MoveIt scene has no shapes");
  expect_rejected(write("missing.yaml",
                        "bounds: {lower: [0, 0, 0], upper: [1, 1, 1]}\nstart: [0.1, 0.1, 0.1]\n"
                        "goal: [0.9, 0.9, 0.9]\nobstacles:\n  - moveit_scene: {file: nowhere.scene}\n"),
                  "nowhere.scene: cannot read the MoveIt scene file");
  expect_rejected(write("flat.yaml",
                        "bounds: {lower: [0, 0], upper: [1, 1]}\nstart: [0.1, 0.1]\ngoal: [0.9, 0.9]\n"
                        "obstacles:\n  - moveit_scene: {file: bad.scene}\n"),
                  "MoveIt scenes are 3-D");
}

TEST_F(ImportedScenes, RobotWithMeshLinksPlans) {
  const std::string scene = (kExamples / "mesh_arm" / "mesh_arm.yaml").string();
  plan(scene);
  // The pillar is in the way of the straight joint-space motion: with the elbow held straight the
  // planner finds no path (the meshes' spheres collide with it), so the spheres are where the
  // meshes are.
  const std::string text = slurp(scene);
  const std::string urdf = (kExamples / "mesh_arm" / "mesh_arm.urdf").string();
  std::string fixed = text;
  fixed.replace(fixed.find("urdf: mesh_arm.urdf"), std::string("urdf: mesh_arm.urdf").size(),
                "urdf: " + urdf + "\n  fixed_joints: {elbow: 0.0}");
  fixed.replace(fixed.find("start: [-1.2, 0.3]"), std::string("start: [-1.2, 0.3]").size(), "start: [-1.2]");
  fixed.replace(fixed.find("goal: [1.2, -0.3]"), std::string("goal: [1.2, -0.3]").size(), "goal: [1.2]");
  const std::string out = (dir_ / "out").string();
  const Outcome o = test_support::run_ritstar("plan --scene " + write("fixed.yaml", fixed) +
                                              " --planner rit --seed 3 --max-batches 5 --out " + out);
  EXPECT_EQ(o.exit_code, 1) << o.err;  // the program's answer for "no solution"
  EXPECT_EQ(trial_row(slurp(out + "/trials.csv"))["success"], "0") << o.out;
}

TEST_F(ImportedScenes, MalformedRobotMeshesNameTheFileAndLine) {
  const fs::path arm = kExamples / "mesh_arm";
  // The arm's URDF, with one mesh replaced.
  const auto robot_with = [&](const std::string& mesh_uri) {
    std::string urdf = slurp((arm / "mesh_arm.urdf").string());
    const std::string original = "meshes/upper_arm.stl";
    urdf.replace(urdf.find(original), original.size(), mesh_uri);
    write("arm.urdf", urdf);
    return write("arm.yaml", "robot:\n  urdf: arm.urdf\n  package_paths: [" + kExamples.string() +
                                 "]\nstart: [-1.2, 0.3]\ngoal: [1.2, -0.3]\n");
  };
  fs::copy(arm / "meshes", dir_ / "meshes");
  const std::string urdf = (dir_ / "arm.urdf").string();
  write("meshes/bad.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0\n");
  expect_rejected(robot_with("meshes/bad.stl"),
                  urdf + ": line 19: link upper_arm: collision mesh: " + (dir_ / "meshes" / "bad.stl").string() +
                      ": line 5: an ASCII STL vertex needs three numbers");
  write("meshes/bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  expect_rejected(robot_with("meshes/bad.obj"), "bad.obj: line 3: face index 7 out of range");
  write("meshes/bad.dae", "<COLLADA version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh>");
  expect_rejected(robot_with("meshes/bad.dae"), urdf + ": line 19: link upper_arm: collision mesh: " +
                                                    (dir_ / "meshes" / "bad.dae").string() + ": cannot read the mesh");
  expect_rejected(robot_with("package://nowhere/meshes/upper_arm.stl"),
                  urdf + ": line 19: link upper_arm: mesh 'package://nowhere/meshes/upper_arm.stl' not found");
  // Malformed XML: TinyXML's line (urdfdom itself names none).
  expect_rejected(robot_with("meshes/upper_arm.stl\"/><broken"), urdf + ": line 19: not a valid URDF");
  // The scene's own keys.
  std::string scene = slurp((arm / "mesh_arm.yaml").string());
  scene.replace(scene.find("mesh_spheres: 24"), std::string("mesh_spheres: 24").size(), "mesh_spheres: 0");
  scene.replace(scene.find("urdf: mesh_arm.urdf"), std::string("urdf: mesh_arm.urdf").size(),
                "urdf: " + (arm / "mesh_arm.urdf").string());
  expect_rejected(write("zero.yaml", scene), "robot.mesh_spheres (line 7): must be in [1, 4096]");
}

}  // namespace
}  // namespace ritstar
