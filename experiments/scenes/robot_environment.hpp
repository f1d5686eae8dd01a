#pragma once
// Manipulator scenes: the `robot:` section of a scene file (format in experiments/README.md)
// turned into a joint-space Problem with the inertia metric and the sphere-based checker.
#include <memory>
#include <string>
#include <vector>

#include "experiments/scenes/environment.hpp"
#include "experiments/scenes/yaml_document.hpp"
#include "geometry/embree_scene.hpp"

namespace ritstar {

// Fills env (robot, metric, validity, problem bounds, start and goal) from the scene's `robot:`
// section; the committed obstacles become the checker's scene. metric_overrides may hold
// metric.type (diag | full) and metric.armature (one value, or one per joint). Throws InputError
// naming the file and key.
void load_robot_scene(const YamlNode& scene, const std::string& path, const KeyValues& metric_overrides,
                      std::unique_ptr<EmbreeScene> obstacles, Environment& env);

// A joint-space path as read back from a path.csv (experiments/app/results_io.hpp,
// read_path_csv): one configuration per row; `source` names the file in messages.
struct JointPath {
  std::string source;
  std::vector<std::vector<double>> rows;
};

// For `ritstar fk`: CSV rows `waypoint, link, x, y, z` with the world position of each link at
// each waypoint of the path. With no links given, the robot's end effectors: every leaf link below
// a movable joint. Throws InputError for a scene without a robot, an unknown link, or a row that
// does not hold one value per joint.
std::string link_positions_csv(const Environment& env, const JointPath& path, std::vector<std::string> links);

// For the report's manipulator plot: `frames` configurations evenly spaced in joint-space arc
// length along the path (start and goal included), each as its collision spheres in world
// coordinates: CSV rows `frame, s, sphere, body, x, y, z, r` (s in [0, 1], the arc-length
// fraction). Throws InputError as link_positions_csv does, and for frames < 2.
std::string sphere_frames_csv(const Environment& env, const JointPath& path, int frames);

}  // namespace ritstar
