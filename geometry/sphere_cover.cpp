#include "geometry/sphere_cover.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/model/error.hpp"

namespace ritstar {

namespace {

using Piece = std::array<Eigen::Vector3d, 3>;

// Cuts a triangle into four by its edge midpoints until its longest edge is at most `edge`, or
// the depth limit is reached (the pieces then stay larger, which changes tightness, never cover).
void subdivide(const Piece& t, double edge, int depth, std::vector<Piece>& out) {
  const double longest = std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()});
  if (longest <= edge || depth == 0) {
    out.push_back(t);
    return;
  }
  const Eigen::Vector3d a = 0.5 * (t[0] + t[1]), b = 0.5 * (t[1] + t[2]), c = 0.5 * (t[2] + t[0]);
  subdivide({t[0], a, c}, edge, depth - 1, out);
  subdivide({a, t[1], b}, edge, depth - 1, out);
  subdivide({c, b, t[2]}, edge, depth - 1, out);
  subdivide({a, b, c}, edge, depth - 1, out);
}

CoverSphere sphere_of(const std::vector<Piece>& pieces, const std::vector<std::size_t>& order, std::size_t begin,
                      std::size_t end) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::size_t i = begin; i < end; ++i)
    for (const Eigen::Vector3d& v : pieces[order[i]]) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  CoverSphere s;
  s.centre = 0.5 * (lo + hi);
  for (std::size_t i = begin; i < end; ++i)
    for (const Eigen::Vector3d& v : pieces[order[i]]) s.radius = std::max(s.radius, (v - s.centre).norm());
  // Rounding up: the distances above are computed in floating point, a point of the piece must
  // not fall outside by a rounding error.
  s.radius = s.radius * (1.0 + 1e-9) + 1e-12;
  return s;
}

// Splits pieces order[begin, end) into `count` groups (a kd-tree on the centroids) and appends
// each group's sphere.
void split(const std::vector<Piece>& pieces, const std::vector<Eigen::Vector3d>& centroids,
           std::vector<std::size_t>& order, std::size_t begin, std::size_t end, int count,
           std::vector<CoverSphere>& out) {
  if (count <= 1 || end - begin <= 1) {
    out.push_back(sphere_of(pieces, order, begin, end));
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (std::size_t i = begin; i < end; ++i)
    lo = lo.cwiseMin(centroids[order[i]]), hi = hi.cwiseMax(centroids[order[i]]);
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int left = count / 2;
  const std::size_t n = end - begin;
  // Pieces in proportion to the spheres on each side (at least one piece each).
  const std::size_t middle =
      begin + std::clamp<std::size_t>(n * static_cast<std::size_t>(left) / static_cast<std::size_t>(count), 1, n - 1);
  // Ties broken by index, so the groups do not depend on the library's nth_element.
  std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(begin),
                   order.begin() + static_cast<std::ptrdiff_t>(middle),
                   order.begin() + static_cast<std::ptrdiff_t>(end), [&](std::size_t x, std::size_t y) {
                     const double cx = centroids[x][axis], cy = centroids[y][axis];
                     return cx < cy || (cx == cy && x < y);
                   });
  // A side with fewer pieces than spheres needs no more spheres than pieces.
  const int spheres_left = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(left), middle - begin));
  const int spheres_right =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(count - spheres_left), end - middle));
  split(pieces, centroids, order, begin, middle, spheres_left, out);
  split(pieces, centroids, order, middle, end, spheres_right, out);
}

}  // namespace

std::vector<CoverSphere> cover_mesh_with_spheres(const TriangleMesh& mesh, int count) {
  if (count < 1) throw InputError("mesh sphere count", "must be at least 1");
  if (mesh.triangles.empty()) throw InputError("mesh sphere cover", "the mesh has no triangles");
  std::vector<Piece> triangles;
  double area = 0.0;
  for (const auto& t : mesh.triangles) {
    Piece p;
    for (int k = 0; k < 3; ++k) {
      const auto& v = mesh.vertices[t[static_cast<std::size_t>(k)]];
      p[static_cast<std::size_t>(k)] = Eigen::Vector3d(v[0], v[1], v[2]);
    }
    area += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    triangles.push_back(p);
  }
  // Pieces a quarter of a sphere's patch long, so the groups are compact; at most 2^16 pieces
  // (a longer edge bound where the mesh would need more).
  double edge = 0.25 * std::sqrt(area / count);
  if (!(edge > 0.0)) edge = std::numeric_limits<double>::infinity();  // degenerate triangles: no cuts
  std::vector<Piece> pieces;
  for (int attempt = 0;; ++attempt) {
    pieces.clear();
    for (const Piece& t : triangles) subdivide(t, edge, 8, pieces);
    if (pieces.size() <= (1u << 16) || attempt == 8) break;
    edge *= 2.0;
  }
  std::vector<Eigen::Vector3d> centroids;
  centroids.reserve(pieces.size());
  for (const Piece& p : pieces) centroids.push_back((p[0] + p[1] + p[2]) / 3.0);
  std::vector<std::size_t> order(pieces.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<CoverSphere> out;
  split(pieces, centroids, order, 0, pieces.size(), count, out);
  return out;
}

}  // namespace ritstar
