// The sphere cover of a mesh surface (geometry/sphere_cover.hpp): conservative on random points of
// every triangle (not only the vertices), at most the requested count, deterministic; on random
// triangle soups, a box, slivers and the shipped example meshes (STL, COLLADA, OBJ).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/model/error.hpp"
#include "core/model/rng.hpp"
#include "geometry/mesh.hpp"
#include "geometry/sphere_cover.hpp"

namespace ritstar {
namespace {

Eigen::Vector3d vertex(const TriangleMesh& mesh, unsigned i) {
  const auto& v = mesh.vertices[i];
  return {v[0], v[1], v[2]};
}

// Every corner and `samples` uniform random points of every triangle lie in some sphere.
void expect_conservative(const TriangleMesh& mesh, const std::vector<CoverSphere>& cover, RandomStream& rng,
                         int samples, const std::string& what) {
  int failures = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d a = vertex(mesh, mesh.triangles[t][0]), b = vertex(mesh, mesh.triangles[t][1]),
                          c = vertex(mesh, mesh.triangles[t][2]);
    for (int k = -3; k < samples; ++k) {
      // k < 0: the corners; otherwise a uniform point (the square-root rule).
      Eigen::Vector3d p = k == -3 ? a : k == -2 ? b : c;
      if (k >= 0) {
        const double r1 = std::sqrt(rng.uniform01()), r2 = rng.uniform01();
        p = (1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c;
      }
      bool covered = false;
      for (const CoverSphere& s : cover) covered = covered || (p - s.centre).norm() <= s.radius;
      if (!covered && ++failures <= 3) ADD_FAILURE() << what << ": triangle " << t << " point " << p.transpose();
    }
  }
  EXPECT_EQ(failures, 0) << what;
}

TriangleMesh random_soup(RandomStream& rng, int triangles, double size) {
  TriangleMesh mesh;
  for (int t = 0; t < triangles; ++t) {
    const Eigen::Vector3d centre(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    for (int k = 0; k < 3; ++k)
      mesh.vertices.push_back({static_cast<float>(centre.x() + rng.uniform(-size, size)),
                               static_cast<float>(centre.y() + rng.uniform(-size, size)),
                               static_cast<float>(centre.z() + rng.uniform(-size, size))});
    const unsigned base = static_cast<unsigned>(3 * t);
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  return mesh;
}

TEST(SphereCover, EveryPointOfEveryTriangleIsCovered) {
  RandomStream rng(15, StreamId::kTesting);
  std::vector<std::pair<std::string, TriangleMesh>> meshes = {
      {"box", make_box({-0.3, -0.1, 0.0}, {0.5, 0.1, 0.05})},
      {"small soup", random_soup(rng, 5, 0.3)},
      {"large soup", random_soup(rng, 60, 0.8)},
  };
  // Slivers: long thin triangles, and one with its corners on a line (zero area).
  TriangleMesh slivers;
  slivers.vertices = {{0, 0, 0}, {2, 0, 0}, {1, 1e-3f, 0}, {0, 0, 1}, {1, 0, 1}, {2, 0, 1}};
  slivers.triangles = {{0, 1, 2}, {3, 4, 5}};
  meshes.emplace_back("slivers", slivers);
  for (const char* file : {"upper_arm.stl", "forearm.dae", "hand.obj"})
    meshes.emplace_back(file,
                        load_mesh(std::string(RITSTAR_SOURCE_DIR) + "/experiments/examples/mesh_arm/meshes/" + file));
  for (const auto& [name, mesh] : meshes) {
    for (int count : {1, 2, 7, 32, 100}) {
      const std::vector<CoverSphere> cover = cover_mesh_with_spheres(mesh, count);
      EXPECT_LE(static_cast<int>(cover.size()), count) << name;
      EXPECT_GE(cover.size(), 1u) << name;
      expect_conservative(mesh, cover, rng, 200, name + " with " + std::to_string(count) + " spheres");
    }
  }
}

TEST(SphereCover, GivesTheRequestedCountAndTightensWithIt) {
  // A 0.8 x 0.2 x 0.05 box: one sphere must reach its far corners; 32 spheres are far smaller.
  const TriangleMesh box = make_box({-0.3, -0.1, 0.0}, {0.5, 0.1, 0.05});
  const auto largest = [](const std::vector<CoverSphere>& cover) {
    double r = 0.0;
    for (const CoverSphere& s : cover) r = std::max(r, s.radius);
    return r;
  };
  const auto one = cover_mesh_with_spheres(box, 1);
  const auto many = cover_mesh_with_spheres(box, 32);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(many.size(), 32u);
  EXPECT_NEAR(one[0].radius, 0.5 * std::sqrt(0.8 * 0.8 + 0.2 * 0.2 + 0.05 * 0.05), 1e-6);
  EXPECT_LT(largest(many), 0.25 * one[0].radius);
  // Deterministic: the same mesh gives the same spheres.
  const auto again = cover_mesh_with_spheres(box, 32);
  for (std::size_t i = 0; i < many.size(); ++i) {
    EXPECT_EQ(many[i].centre, again[i].centre);
    EXPECT_EQ(many[i].radius, again[i].radius);
  }
}

TEST(SphereCover, RefusesBadInput) {
  EXPECT_THROW(cover_mesh_with_spheres(make_box({0, 0, 0}, {1, 1, 1}), 0), InputError);
  EXPECT_THROW(cover_mesh_with_spheres(TriangleMesh{}, 4), InputError);
}

}  // namespace
}  // namespace ritstar
