#pragma once
// A conservative sphere cover of a triangle mesh's surface, for the robot collision model
// (KinematicTree) of a link whose collision geometry is a mesh: every point of every triangle, not
// only the vertices, lies in some sphere.
//
// Why it is conservative: a ball is convex, so a ball that holds the three corners of a triangle
// holds the whole triangle. The triangles are cut (midpoint subdivision, four children each) into
// pieces no longer than a quarter of the patch size sqrt(area / count); the pieces are grouped into
// `count` compact groups by recursive median splits of their centroids along the longest axis
// (a kd-tree with `count` leaves, so the groups are of equal piece counts); each group's sphere is
// centred at the middle of its corners' bounding box with the radius of its farthest corner
// (rounded up by a relative 1e-9). Every piece is then inside its group's sphere, and every
// triangle is the union of its pieces.
//
// What it does not cover: the inside of a closed mesh (only the surface). The manipulator checker
// also tests whether a sphere lies inside an obstacle, so a link inside an obstacle is caught; an
// obstacle wholly inside a link's mesh, touching no sphere, is not.
#include <Eigen/Core>
#include <vector>

#include "geometry/mesh.hpp"

namespace ritstar {

struct CoverSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// At most `count` spheres (fewer only when the subdivided mesh has fewer pieces), deterministic.
// `count` >= 1; the mesh needs at least one triangle.
std::vector<CoverSphere> cover_mesh_with_spheres(const TriangleMesh& mesh, int count);

}  // namespace ritstar
