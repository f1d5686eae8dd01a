// Unit tests of the geometry layer: meshes (geometry/mesh.hpp), the Embree scene
// (geometry/embree_scene.hpp) against brute-force analytic box computations, and the point-robot
// validity checker (geometry/point_robot.hpp) in continuous and discrete mode.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/error.hpp"
#include "core/model/rng.hpp"
#include "core/model/types.hpp"
#include "core/model/validity.hpp"
#include "geometry/embree_scene.hpp"
#include "geometry/mesh.hpp"
#include "geometry/point_robot.hpp"

namespace ritstar {
namespace {

using Vec3 = std::array<double, 3>;

// ----------------------------------------------------------------------------------------------
// Analytic boxes
// ----------------------------------------------------------------------------------------------

struct Box {
  Vec3 lo, hi;
  bool contains(const Vec3& p, double grow = 0.0) const {
    for (int i = 0; i < 3; ++i)
      if (!(p[i] >= lo[i] - grow && p[i] <= hi[i] + grow)) return false;
    return true;
  }
  Box grown(double e) const {
    Box b = *this;
    for (int i = 0; i < 3; ++i) {
      b.lo[i] -= e;
      b.hi[i] += e;
    }
    return b;
  }
  // Distance from p to the box's surface (p inside or outside).
  double surface_distance(const Vec3& p) const {
    if (contains(p)) {
      double d = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) d = std::min({d, p[i] - lo[i], hi[i] - p[i]});
      return d;
    }
    double sq = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = p[i] < lo[i] ? lo[i] - p[i] : (p[i] > hi[i] ? p[i] - hi[i] : 0.0);
      sq += e * e;
    }
    return std::sqrt(sq);
  }
};

// Parameters t in [0, 1] where the segment a -> b crosses the surface of the box (slab method);
// empty when it misses.
std::vector<double> surface_crossings(const Box& box, const Vec3& a, const Vec3& b) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double d = b[i] - a[i];
    if (d == 0.0) {
      if (a[i] < box.lo[i] || a[i] > box.hi[i]) return {};
      continue;
    }
    double ta = (box.lo[i] - a[i]) / d, tb = (box.hi[i] - a[i]) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return {};
  std::vector<double> out;
  if (t0 >= 0.0 && t0 <= 1.0) out.push_back(t0);
  if (t1 >= 0.0 && t1 <= 1.0 && t1 != t0) out.push_back(t1);
  return out;
}

// First surface crossing over all boxes, or -1.
double analytic_first_hit(const std::vector<Box>& boxes, const Vec3& a, const Vec3& b, double grow = 0.0) {
  double best = -1.0;
  for (const auto& box : boxes)
    for (double t : surface_crossings(box.grown(grow), a, b))
      if (best < 0.0 || t < best) best = t;
  return best;
}

bool analytic_inside(const std::vector<Box>& boxes, const Vec3& p, double grow = 0.0) {
  for (const auto& box : boxes)
    if (box.contains(p, grow)) return true;
  return false;
}

// Within eps of some box surface: the float-precision Embree answer is not decisive there.
bool near_surface(const std::vector<Box>& boxes, const Vec3& p, double eps) {
  for (const auto& box : boxes)
    if (box.surface_distance(p) < eps) return true;
  return false;
}

std::unique_ptr<EmbreeScene> scene_of(const std::vector<Box>& boxes) {
  auto scene = std::make_unique<EmbreeScene>();
  for (const auto& b : boxes) scene->add_mesh(make_box(b.lo, b.hi));
  scene->commit();
  return scene;
}

Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

Vec3 random_point(RandomStream& rng, double lo, double hi) { return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)}; }

std::vector<Box> random_boxes(RandomStream& rng, int count) {
  std::vector<Box> boxes;
  for (int k = 0; k < count; ++k) {
    Box b;
    for (int i = 0; i < 3; ++i) {
      b.lo[i] = rng.uniform(0.0, 0.8);
      b.hi[i] = b.lo[i] + rng.uniform(0.05, 0.4);
    }
    boxes.push_back(b);
  }
  return boxes;
}

// ----------------------------------------------------------------------------------------------
// Meshes
// ----------------------------------------------------------------------------------------------

std::array<double, 3> cross(const std::array<double, 3>& u, const std::array<double, 3>& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
}

TEST(Mesh, MakeBoxIsAClosedOutwardOrientedBox) {
  const Vec3 lo{-1.0, 0.5, 2.0}, hi{3.0, 1.5, 2.25};
  const TriangleMesh mesh = make_box(lo, hi);
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  // Every corner once.
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner{(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]};
    int found = 0;
    for (const auto& v : mesh.vertices)
      found += v[0] == static_cast<float>(corner[0]) && v[1] == static_cast<float>(corner[1]) && v[2] == static_cast<float>(corner[2]);
    EXPECT_EQ(found, 1) << "corner " << c;
  }
  const Vec3 centre{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  double area = 0.0;
  std::map<std::pair<unsigned, unsigned>, int> directed_edges;
  for (const auto& t : mesh.triangles) {
    std::array<std::array<double, 3>, 3> p{};
    for (int k = 0; k < 3; ++k) {
      ASSERT_LT(t[k], 8u);
      for (int i = 0; i < 3; ++i) p[k][i] = mesh.vertices[t[k]][i];
    }
    const auto n = cross({p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]},
                         {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]});
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    ASSERT_GT(len, 0.0);
    area += 0.5 * len;
    double outward = 0.0;
    for (int i = 0; i < 3; ++i) outward += n[i] * ((p[0][i] + p[1][i] + p[2][i]) / 3.0 - centre[i]);
    EXPECT_GT(outward, 0.0) << "triangle faces inwards";
    for (int k = 0; k < 3; ++k) ++directed_edges[{t[k], t[(k + 1) % 3]}];
  }
  const double dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
  EXPECT_NEAR(area, 2.0 * (dx * dy + dy * dz + dx * dz), 1e-9);
  // Closed and consistently oriented: every directed edge once, its reverse once.
  for (const auto& [edge, count] : directed_edges) {
    EXPECT_EQ(count, 1);
    EXPECT_EQ(directed_edges.count({edge.second, edge.first}), 1u);
  }
}

TEST(Mesh, TransformMeshScalesThenTranslates) {
  TriangleMesh mesh = make_box({0.0, 0.0, 0.0}, {1.0, 2.0, 3.0});
  transform_mesh(mesh, 2.0, {10.0, -1.0, 0.5});
  float max_x = -1e9f, min_y = 1e9f, max_z = -1e9f;
  for (const auto& v : mesh.vertices) {
    max_x = std::max(max_x, v[0]);
    min_y = std::min(min_y, v[1]);
    max_z = std::max(max_z, v[2]);
  }
  EXPECT_FLOAT_EQ(max_x, 12.0f);
  EXPECT_FLOAT_EQ(min_y, -1.0f);
  EXPECT_FLOAT_EQ(max_z, 6.5f);
}

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ritstar_test_geometry_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const auto path = (dir_ / name).string();
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
  }
  static void expect_input_error(const std::string& path, const std::string& what) {
    try {
      load_mesh(path);
      ADD_FAILURE() << what << ": loaded without error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.input(), path) << what;
      EXPECT_FALSE(e.problem().empty()) << what;
    } catch (const std::exception& e) {
      ADD_FAILURE() << what << ": wrong exception type: " << e.what();
    }
  }

  std::filesystem::path dir_;
};

std::string binary_stl(const std::string& header_text, const std::vector<std::array<std::array<float, 3>, 3>>& tris) {
  std::string bytes(80, ' ');
  std::memcpy(bytes.data(), header_text.data(), std::min<std::size_t>(header_text.size(), 80));
  const auto count = static_cast<std::uint32_t>(tris.size());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0.0f, 0.0f, 1.0f};
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    for (const auto& v : t) bytes.append(reinterpret_cast<const char*>(v.data()), 12);
    bytes.append(2, '\0');
  }
  return bytes;
}

TEST_F(MeshFiles, LoadsObjWithPolygonsNegativeIndicesAndSlashes) {
  const std::string obj =
      "# a comment\n"
      "o thing\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 1 1 0\n"
      "v 0 1 0\n"
      "vn 0 0 1\n"
      "vt 0.5 0.5\n"
      "f 1 2 3\n"             // a triangle
      "f 1/1/1 3/1/1 4//1\n"  // slash syntax
      "v 0 0 2\n"
      "v 1 0 2\n"
      "v 1 1 2\n"
      "v 0 1 2\n"
      "v 0.5 1.5 2\n"
      "f -5 -4 -3 -2\n"       // a quad by negative indices: vertices 5..8
      "f 5 6 7 9 8\n"         // a pentagon
      "s off\n"
      "usemtl x\n";
  const TriangleMesh mesh = load_mesh(write("shape.obj", obj));
  ASSERT_EQ(mesh.vertices.size(), 9u);
  EXPECT_FLOAT_EQ(mesh.vertices[8][0], 0.5f);
  EXPECT_FLOAT_EQ(mesh.vertices[8][1], 1.5f);
  EXPECT_FLOAT_EQ(mesh.vertices[8][2], 2.0f);
  const std::vector<std::array<unsigned, 3>> expected = {
      {0, 1, 2}, {0, 2, 3},             // triangle, slash triangle
      {4, 5, 6}, {4, 6, 7},             // quad fanned from its first vertex
      {4, 5, 6}, {4, 6, 8}, {4, 8, 7},  // pentagon fanned
  };
  ASSERT_EQ(mesh.triangles.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(mesh.triangles[i], expected[i]) << "triangle " << i;
  // The extension is matched case-insensitively.
  EXPECT_EQ(load_mesh(write("SHAPE.OBJ", obj)).triangles.size(), expected.size());
}

TEST_F(MeshFiles, LoadsObjWithWindowsLineEndingsAndTabs) {
  const std::string obj = "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv\t0\t0\t1\r\nf 1 2 3\r\nf\t1 3\t4\r\n";
  const TriangleMesh mesh = load_mesh(write("crlf.obj", obj));
  ASSERT_EQ(mesh.vertices.size(), 4u);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[1], (std::array<unsigned, 3>{0, 2, 3}));
  EXPECT_FLOAT_EQ(mesh.vertices[3][2], 1.0f);
}

TEST_F(MeshFiles, LoadedBoxMeshWorksInTheScene) {
  // A unit box written as an OBJ of six quads, loaded and queried.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";
  EmbreeScene scene;
  scene.add_mesh(load_mesh(write("box.obj", obj)));
  scene.commit();
  EXPECT_TRUE(scene.inside({0.5, 0.5, 0.5}));
  EXPECT_TRUE(scene.inside({0.9, 0.1, 0.2}));
  EXPECT_FALSE(scene.inside({1.5, 0.5, 0.5}));
  EXPECT_FALSE(scene.inside({-0.1, 0.5, 0.5}));
  EXPECT_NEAR(scene.first_hit({-1.0, 0.5, 0.5}, {1.0, 0.5, 0.5}), 0.5, 1e-6);
}

TEST_F(MeshFiles, LoadsAsciiStl) {
  const std::string stl =
      "solid test\n"
      "  facet normal 0 0 1\n    outer loop\n"
      "      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n"
      "    endloop\n  endfacet\n"
      "  facet normal 0 0 -1\n    outer loop\n"
      "      vertex 0 0 1.5\n      vertex 0 1 1.5\n      vertex -2.5e-1 0 1.5\n"
      "    endloop\n  endfacet\n"
      "endsolid test\n";
  const TriangleMesh mesh = load_mesh(write("a.stl", stl));
  ASSERT_EQ(mesh.triangles.size(), 2u);
  ASSERT_EQ(mesh.vertices.size(), 6u);
  EXPECT_FLOAT_EQ(mesh.vertices[5][0], -0.25f);
  EXPECT_FLOAT_EQ(mesh.vertices[5][2], 1.5f);
  EXPECT_EQ(mesh.triangles[1], (std::array<unsigned, 3>{3, 4, 5}));
}

TEST_F(MeshFiles, LoadsBinaryStlEvenWhenTheHeaderSaysSolid) {
  const std::vector<std::array<std::array<float, 3>, 3>> tris = {
      {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
      {{{0, 0, 1}, {0, 1, 1}, {1, 0, 1}}},
      {{{-3.5f, 2, 0.25f}, {1, 1, 1}, {2, 2, 2}}},
  };
  for (const std::string header : {"binary header", "solid but really binary"}) {
    const TriangleMesh mesh = load_mesh(write("b.STL", binary_stl(header, tris)));
    ASSERT_EQ(mesh.triangles.size(), 3u) << header;
    ASSERT_EQ(mesh.vertices.size(), 9u) << header;
    for (std::size_t t = 0; t < 3; ++t)
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(mesh.vertices[mesh.triangles[t][k]], tris[t][k]) << header;
      }
  }
}

TEST_F(MeshFiles, RejectsBadInputWithInputError) {
  expect_input_error((dir_ / "missing.obj").string(), "missing file");
  expect_input_error(write("tri.ply", "ply\n"), "unsupported extension");
  expect_input_error(write("noextension", "v 0 0 0\n"), "no extension");
  expect_input_error(write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"), "index past the end");
  expect_input_error(write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"), "index 0");
  expect_input_error(write("negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"), "negative index too far back");
  expect_input_error(write("token.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n"), "non-numeric index");
  expect_input_error(write("trailing.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2q 3\n"), "trailing garbage");
  expect_input_error(write("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"), "face with two vertices");
  expect_input_error(write("short.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "vertex with two numbers");
  expect_input_error(write("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "NaN coordinate");
  expect_input_error(write("inf.obj", "v 0 inf 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "infinite coordinate");
  expect_input_error(write("overflow.obj", "v 0 0 1e39\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "float overflow");
  expect_input_error(write("empty.obj", ""), "empty file");
  expect_input_error(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "vertices but no faces");
  expect_input_error(write("empty.stl", "solid nothing\nendsolid nothing\n"), "ASCII STL without facets");
  expect_input_error(write("partial.stl", "solid x\nfacet\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n"),
                     "ASCII STL facet with two vertices");
  expect_input_error(write("nan_ascii.stl", "solid x\nfacet\nouter loop\nvertex 0 0 0\nvertex nan 0 0\nvertex 0 1 0\n"),
                     "ASCII STL NaN");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  expect_input_error(write("nan.stl", binary_stl("bin", {{{{0, 0, 0}, {1, nan, 0}, {0, 1, 0}}}})), "binary STL NaN");
  expect_input_error(write("inf.stl", binary_stl("bin", {{{{0, 0, 0}, {1, 0, 0}, {0, 1, -inf}}}})), "binary STL infinity");
  std::string truncated = binary_stl("bin", {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}});
  truncated.resize(truncated.size() - 7);
  expect_input_error(write("truncated.stl", truncated), "truncated binary STL");
  expect_input_error(write("tiny.stl", "abc"), "binary STL shorter than its header");
  expect_input_error(write("zero.stl", binary_stl("bin", {})), "binary STL with zero triangles");
}

// ----------------------------------------------------------------------------------------------
// EmbreeScene
// ----------------------------------------------------------------------------------------------

TEST(EmbreeScene, EmptySceneIsFree) {
  EmbreeScene scene;
  scene.commit();
  EXPECT_EQ(scene.geometry_count(), 0u);
  EXPECT_FALSE(scene.inside({0.5, 0.5, 0.5}));
  EXPECT_LT(scene.first_hit({0, 0, 0}, {1, 1, 1}), 0.0);
  EXPECT_FALSE(scene.segment_blocked({0, 0, 0}, {1, 1, 1}));
}

TEST(EmbreeScene, InsideMatchesBruteForceForOverlappingBoxes) {
  RandomStream rng(1, StreamId::kTesting);
  for (int trial = 0; trial < 5; ++trial) {
    auto boxes = random_boxes(rng, 8);
    // Force genuine overlaps and a nested pair: a point in the overlap is inside two solids, so
    // a parity count over the whole scene would call it outside.
    boxes.push_back(Box{{0.2, 0.2, 0.2}, {0.6, 0.6, 0.6}});
    boxes.push_back(Box{{0.4, 0.4, 0.4}, {0.8, 0.8, 0.8}});
    boxes.push_back(Box{{0.45, 0.1, 0.1}, {0.55, 0.2, 0.3}});  // nested inside the next one
    boxes.push_back(Box{{0.3, 0.0, 0.0}, {0.7, 0.35, 0.4}});
    const auto scene = scene_of(boxes);
    EXPECT_EQ(scene->geometry_count(), boxes.size());
    int checked = 0, inside = 0, multiply_covered = 0;
    for (int p = 0; p < 4000; ++p) {
      const Vec3 x = random_point(rng, -0.1, 1.3);
      if (near_surface(boxes, x, 1e-4)) continue;
      ++checked;
      const bool expected = analytic_inside(boxes, x);
      int cover = 0;
      for (const auto& b : boxes) cover += b.contains(x);
      multiply_covered += cover >= 2;
      inside += expected;
      EXPECT_EQ(scene->inside(x), expected) << "(" << x[0] << ", " << x[1] << ", " << x[2] << ") covered by " << cover;
    }
    EXPECT_GT(checked, 3800);
    EXPECT_GT(inside, 200);
    EXPECT_GT(multiply_covered, 20);
    // The overlap and the nested box explicitly.
    EXPECT_TRUE(scene->inside({0.5, 0.5, 0.5}));
    EXPECT_TRUE(scene->inside({0.5, 0.15, 0.2}));
  }
}

TEST(EmbreeScene, FirstHitAndBlockedMatchBruteForce) {
  RandomStream rng(2, StreamId::kTesting);
  int hits = 0, misses = 0, checked = 0, from_inside = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const auto boxes = random_boxes(rng, 10);
    const auto scene = scene_of(boxes);
    for (int s = 0; s < 2000; ++s) {
      const Vec3 a = random_point(rng, -0.2, 1.2);
      // Mix long and short segments.
      Vec3 b = random_point(rng, -0.2, 1.2);
      if (s % 3 == 0) b = lerp(a, b, 0.1);
      const double length = distance(a, b);
      if (length < 1e-3) continue;
      // Skip segments whose answer changes when every box grows or shrinks by 1e-4 (grazing an
      // edge, or an end within float precision of a face).
      const double eps = 1e-4;
      const double t = analytic_first_hit(boxes, a, b);
      const double t_grown = analytic_first_hit(boxes, a, b, eps);
      const double t_shrunk = analytic_first_hit(boxes, a, b, -eps);
      if ((t < 0) != (t_grown < 0) || (t < 0) != (t_shrunk < 0)) continue;
      if (t >= 0 && (std::abs(t_grown - t) * length > 10 * eps || std::abs(t_shrunk - t) * length > 10 * eps)) continue;
      if (near_surface(boxes, a, eps) || near_surface(boxes, b, eps)) continue;
      ++checked;
      from_inside += analytic_inside(boxes, a);
      const double got = scene->first_hit(a, b);
      if (t < 0) {
        ++misses;
        EXPECT_LT(got, 0.0) << "segment should be free";
        EXPECT_FALSE(scene->segment_blocked(a, b));
      } else {
        ++hits;
        EXPECT_GE(got, 0.0) << "segment should hit at t = " << t;
        EXPECT_LE(got, 1.0);
        EXPECT_NEAR(got * length, t * length, 1e-5) << "first hit";
        EXPECT_TRUE(scene->segment_blocked(a, b));
      }
    }
  }
  EXPECT_GT(checked, 9000);
  EXPECT_GT(hits, 2000);
  EXPECT_GT(misses, 2000);
  EXPECT_GT(from_inside, 100);  // segments starting inside a solid hit its surface from within
}

// Packets answer exactly as single rays do, segment for segment (same float rays, so the same
// hits), for counts below, at and above the packet width; no segment is skipped as grazing.
TEST(EmbreeScene, PacketQueriesEqualSingleQueries) {
  RandomStream rng(3, StreamId::kTesting);
  int hits = 0, total = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const auto boxes = random_boxes(rng, 10);
    const auto scene = scene_of(boxes);
    for (const int count : {1, 5, 15, 16, 17, 40, 64}) {
      std::vector<Vec3> a(static_cast<std::size_t>(count)), b(static_cast<std::size_t>(count));
      const Vec3 hub = random_point(rng, -0.2, 1.2);
      for (int i = 0; i < count; ++i) {
        // Alternately a fan from one origin (a vertex and its neighbours) and unrelated segments.
        a[i] = count % 2 == 0 ? hub : random_point(rng, -0.2, 1.2);
        b[i] = i % 3 == 0 ? lerp(a[i], random_point(rng, -0.2, 1.2), 0.1) : random_point(rng, -0.2, 1.2);
      }
      std::vector<double> t(static_cast<std::size_t>(count), 9.0);
      std::unique_ptr<bool[]> blocked(new bool[static_cast<std::size_t>(count)]);
      scene->first_hits(a.data(), b.data(), count, t.data());
      scene->segments_blocked(a.data(), b.data(), count, blocked.get());
      for (int i = 0; i < count; ++i) {
        ++total;
        const double single = scene->first_hit(a[i], b[i]);
        hits += single >= 0.0;
        EXPECT_EQ(t[i], single) << "segment " << i << " of " << count;
        EXPECT_EQ(blocked[i], scene->segment_blocked(a[i], b[i])) << "segment " << i << " of " << count;
        EXPECT_EQ(blocked[i], single >= 0.0) << "segment " << i << " of " << count;
      }
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(total - hits, 200);
  EmbreeScene empty;
  empty.commit();
  const Vec3 a[2] = {{0, 0, 0}, {1, 1, 1}}, b[2] = {{1, 1, 1}, {0, 0, 0}};
  double t[2] = {5, 5};
  bool blocked[2] = {true, true};
  empty.first_hits(a, b, 2, t);
  empty.segments_blocked(a, b, 2, blocked);
  EXPECT_LT(t[0], 0.0);
  EXPECT_LT(t[1], 0.0);
  EXPECT_FALSE(blocked[0] || blocked[1]);
}

// ----------------------------------------------------------------------------------------------
// PointRobotChecker
// ----------------------------------------------------------------------------------------------

Bounds unit_bounds(int d) { return Bounds{VectorX::Zero(d), VectorX::Ones(d)}; }

TEST(PointRobot, RejectsUnsupportedDimensions) {
  EXPECT_THROW(PointRobotChecker(1, unit_bounds(1), std::make_unique<EmbreeScene>()), std::invalid_argument);
  EXPECT_THROW(PointRobotChecker(4, unit_bounds(4), std::make_unique<EmbreeScene>()), std::invalid_argument);
}

// 2-D obstacles are prisms through the plane z = 0.
std::vector<Box> random_rectangles(RandomStream& rng, int count) {
  std::vector<Box> boxes = random_boxes(rng, count);
  for (auto& b : boxes) {
    b.lo[2] = -1.0;
    b.hi[2] = 1.0;
  }
  return boxes;
}

Vec3 lift(const double* x, int d) { return {x[0], x[1], d == 3 ? x[2] : 0.0}; }

class PointRobotModes : public ::testing::TestWithParam<int> {};

TEST_P(PointRobotModes, StateValidity) {
  const int d = GetParam();
  RandomStream rng(10 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 6) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  EXPECT_EQ(checker.dim(), d);
  int invalid = 0;
  for (int p = 0; p < 3000; ++p) {
    double x[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < d; ++i) x[i] = rng.uniform(-0.1, 1.1);
    const Vec3 q = lift(x, d);
    if (near_surface(boxes, q, 1e-4)) continue;
    bool in_bounds = true;
    for (int i = 0; i < d; ++i) in_bounds &= x[i] >= 0.0 && x[i] <= 1.0;
    const bool expected = in_bounds && !analytic_inside(boxes, q);
    invalid += !expected;
    EXPECT_EQ(checker.is_state_valid(x), expected);
  }
  EXPECT_GT(invalid, 300);
}

TEST_P(PointRobotModes, ContinuousFirstHitIsOnASurfaceAndThePrefixIsFree) {
  const int d = GetParam();
  RandomStream rng(20 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 8) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  MotionCheckSettings settings;
  settings.mode = CollisionMode::kContinuous;
  int collisions = 0, free_edges = 0;
  for (int s = 0; s < 3000; ++s) {
    double a[3] = {0.0, 0.0, 0.0}, b[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < d; ++i) {
      a[i] = rng.uniform(0.0, 1.0);
      b[i] = rng.uniform(0.0, 1.0);
    }
    const Vec3 la = lift(a, d), lb = lift(b, d);
    if (!checker.is_state_valid(a) || !checker.is_state_valid(b)) continue;  // ends must be valid
    if (near_surface(boxes, la, 1e-4) || near_surface(boxes, lb, 1e-4)) continue;
    const double length = distance(la, lb);
    const double t = analytic_first_hit(boxes, la, lb);
    const double t_grown = analytic_first_hit(boxes, la, lb, 1e-4), t_shrunk = analytic_first_hit(boxes, la, lb, -1e-4);
    if ((t < 0) != (t_grown < 0) || (t < 0) != (t_shrunk < 0)) continue;  // grazing
    double hit[3] = {-7.0, -7.0, -7.0};
    const MotionCheck check = checker.check_motion(a, b, settings, hit);
    EXPECT_EQ(check.checks, 1u);
    if (t < 0) {
      ++free_edges;
      EXPECT_TRUE(check.valid);
      EXPECT_FALSE(check.has_hit);
      continue;
    }
    ++collisions;
    ASSERT_FALSE(check.valid);
    ASSERT_TRUE(check.has_hit);
    const Vec3 h = lift(hit, d);
    // The hit lies on the segment...
    double along = 0.0;
    for (int i = 0; i < d; ++i) along += (hit[i] - a[i]) * (b[i] - a[i]);
    along /= length * length;
    EXPECT_NEAR(distance(h, lerp(la, lb, along)), 0.0, 1e-9);
    // ...on the surface of some box...
    double surface = std::numeric_limits<double>::infinity();
    for (const auto& box : boxes) surface = std::min(surface, box.surface_distance(h));
    EXPECT_LT(surface, 1e-5);
    EXPECT_NEAR(along * length, t * length, 1e-5);
    // ...and everything before it is free.
    for (int k = 0; k < 50; ++k) {
      const double u = (along - 2e-4 / length) * k / 49.0;
      if (u <= 0.0) break;
      double x[3] = {0.0, 0.0, 0.0};
      for (int i = 0; i < d; ++i) x[i] = a[i] + u * (b[i] - a[i]);
      EXPECT_TRUE(checker.is_state_valid(x)) << "prefix state at u = " << u << " (hit at " << along << ")";
    }
    // Without an output buffer the collision is still reported.
    const MotionCheck blind = checker.check_motion(a, b, settings, nullptr);
    EXPECT_FALSE(blind.valid);
    EXPECT_FALSE(blind.has_hit);
  }
  EXPECT_GT(collisions, 300);
  EXPECT_GT(free_edges, 300);
}

// The batch entry gives, motion for motion, what check_motion gives, in both modes, with and
// without first hits, for batch sizes around the packet width.
TEST_P(PointRobotModes, CheckMotionsEqualsCheckMotionOneByOne) {
  const int d = GetParam();
  RandomStream rng(40 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 8) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  int invalid = 0, total = 0;
  for (const CollisionMode mode : {CollisionMode::kContinuous, CollisionMode::kDiscrete}) {
    MotionCheckSettings settings;
    settings.mode = mode;
    for (const int count : {1, 5, 7, 16, 21, 23, 48}) {
      std::vector<double> from(static_cast<std::size_t>(count * d)), to(static_cast<std::size_t>(count * d));
      std::vector<const double*> a, b;
      for (int k = 0; k < count; ++k) {
        do {
          for (int i = 0; i < d; ++i) from[k * d + i] = rng.uniform(0.0, 1.0);
        } while (!checker.is_state_valid(&from[k * d]));
        do {
          for (int i = 0; i < d; ++i) to[k * d + i] = rng.uniform(0.0, 1.0);
        } while (!checker.is_state_valid(&to[k * d]));
        a.push_back(&from[k * d]);
        b.push_back(&to[k * d]);
      }
      std::vector<MotionCheck> batch(static_cast<std::size_t>(count)), blind(static_cast<std::size_t>(count));
      std::vector<double> hits(static_cast<std::size_t>(count * d), -7.0);
      checker.check_motions(a.data(), b.data(), count, settings, batch.data(), hits.data());
      checker.check_motions(a.data(), b.data(), count, settings, blind.data(), nullptr);
      for (int k = 0; k < count; ++k) {
        ++total;
        double hit[3] = {-7.0, -7.0, -7.0};
        const MotionCheck single = checker.check_motion(a[k], b[k], settings, hit);
        invalid += !single.valid;
        EXPECT_EQ(batch[k].valid, single.valid) << k;
        EXPECT_EQ(batch[k].has_hit, single.has_hit) << k;
        EXPECT_EQ(batch[k].checks, single.checks) << k;
        for (int i = 0; i < d; ++i) EXPECT_EQ(hits[k * d + i], hit[i]) << k;  // untouched rows stay -7
        const MotionCheck single_blind = checker.check_motion(a[k], b[k], settings, nullptr);
        EXPECT_EQ(blind[k].valid, single_blind.valid) << k;
        EXPECT_FALSE(blind[k].has_hit);
        EXPECT_EQ(blind[k].checks, single_blind.checks) << k;
      }
    }
  }
  EXPECT_GT(invalid, 50);
  EXPECT_GT(total - invalid, 50);
}

TEST_P(PointRobotModes, DiscreteChecksTheRightStatesAndReportsTheFirstCollidingOne) {
  const int d = GetParam();
  RandomStream rng(30 + static_cast<std::uint64_t>(d), StreamId::kTesting);
  const auto boxes = d == 3 ? random_boxes(rng, 8) : random_rectangles(rng, 6);
  PointRobotChecker checker(d, unit_bounds(d), scene_of(boxes));
  MotionCheckSettings settings;
  settings.mode = CollisionMode::kDiscrete;
  settings.checks_per_edge = 10;
  settings.max_step = 0.05;
  int collisions = 0, free_edges = 0, long_edges = 0;
  for (int s = 0; s < 3000; ++s) {
    double a[3] = {0.0, 0.0, 0.0}, b[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < d; ++i) {
      a[i] = rng.uniform(0.0, 1.0);
      b[i] = rng.uniform(0.0, 1.0);
    }
    if (s % 4 == 0)
      for (int i = 0; i < d; ++i) b[i] = a[i] + 0.1 * (b[i] - a[i]);  // short: n_c states
    if (!checker.is_state_valid(a) || !checker.is_state_valid(b)) continue;
    double length = 0.0;
    for (int i = 0; i < d; ++i) length += (b[i] - a[i]) * (b[i] - a[i]);
    length = std::sqrt(length);
    const double ratio = length / settings.max_step;
    if (std::abs(ratio - std::round(ratio)) < 1e-9) continue;  // avoid ceil() ties
    const int steps = std::max(10, static_cast<int>(std::ceil(ratio)));
    long_edges += steps > 10;
    // The states after a, b included, and the first one inside an obstacle.
    int first = 0;
    bool ambiguous = false;
    for (int k = 1; k <= steps; ++k) {
      double x[3] = {0.0, 0.0, 0.0};
      for (int i = 0; i < d; ++i) x[i] = a[i] + (static_cast<double>(k) / steps) * (b[i] - a[i]);
      const Vec3 q = lift(x, d);
      if (near_surface(boxes, q, 1e-4)) {
        ambiguous = true;
        break;
      }
      if (analytic_inside(boxes, q)) {
        first = k;
        break;
      }
    }
    if (ambiguous) continue;
    double hit[3] = {-7.0, -7.0, -7.0};
    const MotionCheck check = checker.check_motion(a, b, settings, hit);
    if (first == 0) {
      ++free_edges;
      EXPECT_TRUE(check.valid);
      EXPECT_FALSE(check.has_hit);
      EXPECT_EQ(check.checks, static_cast<std::uint32_t>(steps)) << "length " << length;
    } else {
      ++collisions;
      EXPECT_FALSE(check.valid);
      EXPECT_TRUE(check.has_hit);
      EXPECT_EQ(check.checks, static_cast<std::uint32_t>(first));
      for (int i = 0; i < d; ++i) EXPECT_NEAR(hit[i], a[i] + (static_cast<double>(first) / steps) * (b[i] - a[i]), 1e-12);
    }
  }
  EXPECT_GT(collisions, 200);
  EXPECT_GT(free_edges, 200);
  EXPECT_GT(long_edges, 200);
}

TEST(PointRobot, DiscreteModeFindsObstacleBetweenCoarseStatesOnlyWithFineSteps) {
  // A thin wall at x in [0.52, 0.53] between two valid ends: with n_c = 2 and a huge l_max the
  // two checked states (t = 0.5, 1) miss it; with l_max = 0.005 the 200 states find it.
  const std::vector<Box> wall = {Box{{0.52, -1.0, -1.0}, {0.53, 2.0, 2.0}}};
  PointRobotChecker checker(2, unit_bounds(2), scene_of(wall));
  const double a[2] = {0.0, 0.5}, b[2] = {1.0, 0.5};
  MotionCheckSettings coarse;
  coarse.mode = CollisionMode::kDiscrete;
  coarse.checks_per_edge = 2;
  coarse.max_step = 10.0;
  const MotionCheck miss = checker.check_motion(a, b, coarse, nullptr);
  EXPECT_TRUE(miss.valid);
  EXPECT_EQ(miss.checks, 2u);
  MotionCheckSettings fine = coarse;
  fine.max_step = 0.0049;  // ceil(1 / 0.0049) = 205 states
  double hit[2];
  const MotionCheck found = checker.check_motion(a, b, fine, hit);
  EXPECT_FALSE(found.valid);
  EXPECT_TRUE(found.has_hit);
  EXPECT_GE(hit[0], 0.52);
  EXPECT_LE(hit[0], 0.53);
  EXPECT_EQ(found.checks, static_cast<std::uint32_t>(std::ceil(hit[0] * 205 - 1e-9)));
  // The continuous mode finds the wall's face exactly.
  MotionCheckSettings exact;
  exact.mode = CollisionMode::kContinuous;
  const MotionCheck face = checker.check_motion(a, b, exact, hit);
  EXPECT_FALSE(face.valid);
  EXPECT_NEAR(hit[0], 0.52, 1e-6);
  EXPECT_NEAR(hit[1], 0.5, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Dims, PointRobotModes, ::testing::Values(2, 3));

}  // namespace
}  // namespace ritstar
