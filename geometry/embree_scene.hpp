#pragma once
// A static scene of triangle meshes behind Embree 3 (the engine's only Embree include is in the
// .cpp). Queries are const and thread-safe once the scene is committed.
#include <array>
#include <memory>

#include "geometry/mesh.hpp"

namespace ritstar {

class EmbreeScene {
 public:
  EmbreeScene();
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Each mesh is one geometry; an inside test treats each geometry as one closed solid.
  void add_mesh(const TriangleMesh& mesh);
  void commit();
  std::size_t geometry_count() const noexcept;

  // Parameter t in [0, 1] of the first surface hit along the segment a -> b, or a negative value
  // when the segment is free (a ray with tfar at the segment's end).
  double first_hit(const std::array<double, 3>& a, const std::array<double, 3>& b) const noexcept;
  // True when some surface crosses the segment a -> b (an occlusion query, cheaper).
  bool segment_blocked(const std::array<double, 3>& a, const std::array<double, 3>& b) const noexcept;

  // Batch forms of first_hit and segment_blocked: out[i] is the single query's answer for the
  // segment a[i] -> b[i], i < count. Traced kPacketWidth segments at a time as one Embree ray
  // packet (rtcIntersect16, rtcOccluded16): the rays are set up as the single queries set theirs,
  // so the answers agree (tests/geometry/test_embree_scene.cpp checks that); whether a packet is faster than
  // count single rays is measured in bench/README.md, "Collision: single vs packet queries".
  static constexpr int kPacketWidth = 16;
  void first_hits(const std::array<double, 3>* a, const std::array<double, 3>* b, int count,
                  double* out) const noexcept;
  void segments_blocked(const std::array<double, 3>* a, const std::array<double, 3>* b, int count,
                        bool* out) const noexcept;
  // True when p lies inside one of the solids: the crossings of a fixed ray with each geometry
  // are counted separately (parity per solid), so overlapping obstacles are handled.
  bool inside(const std::array<double, 3>& p) const noexcept;

  // Sphere queries (Embree point queries; the manipulator checker's robot spheres). True when some
  // triangle has a point within `radius` of `centre` (the closed ball touches a surface); a ball
  // wholly inside a solid touches nothing, which callers settle with inside().
  bool sphere_touches(const std::array<double, 3>& centre, double radius) const noexcept;
  // Distance from p to the nearest triangle, or max_distance when none is closer.
  double surface_distance(const std::array<double, 3>& p, double max_distance) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ritstar
