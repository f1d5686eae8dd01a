#pragma once
// Reference optima for the planner tests (issue 12, item 4): the cost of the shortest path of a
// point among axis-aligned boxes, computed without the planners' machinery, so a planner's answer
// can be checked against it from both sides (never below it, and within a measured margin above).
//
// 2-D, Euclidean (visibility_graph_optimum): the shortest path among rectangles bends only at
// their corners, so Dijkstra over the visibility graph of start, goal and corners is exact.
//
// 3-D, constant SPD metric G (reference_optimum_3d): the cost of a segment with displacement D is
// sqrt(D^T G D) (eq. 9 is exact for a constant G), and a shortest path among boxes bends on box
// *edges*, anywhere along them, not only at vertices. Two stages:
//   1. a visibility graph whose nodes are start, goal, the box vertices and every box edge cut into
//      `subdivisions` equal pieces (the 16), Dijkstra over it -- an upper bound whose error
//      shrinks with the subdivision;
//   2. the best node sequence optimised continuously: each interior node slides along its box
//      edge, x_j = P_j + s_j (Q_j - P_j) with s_j in [0, 1]. For a fixed sequence of edges the
//      path cost sum_j ||x_{j+1} - x_j||_G is convex in s (a norm of an affine map, summed), so
//      coordinate descent with exact 1-D minimisation (the derivative is monotone) converges to
//      the sequence's optimum; a node that ends on a vertex may change to another edge at that
//      vertex, and a node whose neighbours see each other is dropped (triangle inequality), each
//      step taken only when it lowers the cost. The result is re-checked segment by segment.
// The result is the cost of a real free path (an upper bound of the optimum), and the optimum
// itself when stage 1 found the optimal edge sequence; the tests check that the value does not
// move with the subdivision.
//
// Touching boxes. Boxes that touch each other or the bounds leave no gap: the free space is the
// complement of the interior of the union of the boxes and of the outside of the bounds, so a
// segment along a face two boxes share, or through a zero-width slit, is blocked, while one along
// a face with free space on one side is free (the closure of the free space, where optima lie). A
// point is in that interior when each of the 8 orthants around it is covered by a box or by the
// outside of the bounds (for axis-aligned boxes the orthant cells decide it: the planes through
// the point split a small cube around it into them). Coordinates within kTouchTolerance of a
// plane count as on it, which absorbs the rounding of a point computed on a segment: a gap
// narrower than that counts as closed, and a corner shaved by less than it as missed (an error in
// cost of the same order, far below what the tests resolve).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "core/model/types.hpp"
#include "tests/support/box_problems.hpp"

namespace ritstar::test_support {

// ---- 2-D, Euclidean, rectangles -------------------------------------------------------------

// True when the open segment a-b passes through the interior of the rectangle (slab test) shrunk
// by margin.
inline bool segment_enters_box(const double* a, const double* b, const Rect& box, double margin) {
  double t0 = 0.0, t1 = 1.0;
  const double lo[2] = {box.x0 + margin, box.y0 + margin};
  const double hi[2] = {box.x1 - margin, box.y1 - margin};
  for (int i = 0; i < 2; ++i) {
    const double delta = b[i] - a[i];
    if (std::abs(delta) < 1e-15) {
      if (a[i] <= lo[i] || a[i] >= hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / delta, tb = (hi[i] - a[i]) / delta;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return true;
}

// Dense Dijkstra from node 0 to node 1 of n nodes; the distance to node 1 (infinite when it is
// unreachable) and, in parent, each reached node's predecessor. edge(u, v, slack) is the cost of
// the edge u-v when there is one and it is below slack, else infinity: the slack lets an
// expensive test (visibility) be skipped for edges that could not improve a distance.
template <class EdgeCost>
double dense_dijkstra(std::size_t n, const EdgeCost& edge, std::vector<std::size_t>& parent) {
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<bool> done(n, false);
  parent.assign(n, n);
  dist[0] = 0.0;
  for (std::size_t iter = 0; iter < n; ++iter) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!done[i] && (u == n || dist[i] < dist[u])) u = i;
    if (u == n || !std::isfinite(dist[u]) || u == 1) break;
    done[u] = true;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double w = edge(u, v, dist[v] - dist[u]);
      if (dist[u] + w < dist[v]) {
        dist[v] = dist[u] + w;
        parent[v] = u;
      }
    }
  }
  return dist[1];
}

// The exact Euclidean shortest path among rectangles: Dijkstra over the visibility graph of
// start, goal and the rectangles' corners.
inline double visibility_graph_optimum(const VectorX& start, const VectorX& goal, const std::vector<Rect>& boxes) {
  std::vector<std::array<double, 2>> nodes = {{start[0], start[1]}, {goal[0], goal[1]}};
  for (const auto& b : boxes) {
    nodes.push_back({b.x0, b.y0});
    nodes.push_back({b.x1, b.y0});
    nodes.push_back({b.x0, b.y1});
    nodes.push_back({b.x1, b.y1});
  }
  const auto edge = [&](std::size_t u, std::size_t v, double) {
    for (const auto& b : boxes)
      if (segment_enters_box(nodes[u].data(), nodes[v].data(), b, 1e-12)) return std::numeric_limits<double>::infinity();
    return std::hypot(nodes[u][0] - nodes[v][0], nodes[u][1] - nodes[v][1]);
  };
  std::vector<std::size_t> parent;
  return dense_dijkstra(nodes.size(), edge, parent);
}

// ---- 3-D, constant SPD metric, boxes ---------------------------------------------------------

using Point3 = std::array<double, 3>;

struct Aabb {
  Point3 lo, hi;
};

struct ReferenceScene {
  Point3 lower{}, upper{};  // the bounds
  Point3 start{}, goal{};
  std::vector<Aabb> boxes;
  std::array<double, 9> g{1, 0, 0, 0, 1, 0, 0, 0, 1};  // G, row-major, SPD
};

struct ReferenceOptimum {
  double cost = std::numeric_limits<double>::infinity();        // after the continuous stage
  double graph_cost = std::numeric_limits<double>::infinity();  // stage 1 (Dijkstra) alone
  Path path;                  // the optimised path, start to goal (empty when none exists)
  std::size_t graph_nodes = 0;
  int descent_sweeps = 0;     // coordinate-descent sweeps of stage 2, summed over its restarts
  double kkt_residual = 0.0;  // largest projected derivative of the cost in the s_j at the end
  bool path_free = false;     // every segment of `path` passes reference_segment_free
};

constexpr double kTouchTolerance = 1e-12;

inline double metric_length(const ReferenceScene& scene, const Point3& a, const Point3& b) {
  const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double q = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) q += d[i] * scene.g[3 * i + j] * d[j];
  return std::sqrt(std::max(q, 0.0));
}

// True when m lies in the interior of the obstacle set (see the header comment): every orthant
// around m is covered by a box or lies outside the bounds.
inline bool reference_point_blocked(const ReferenceScene& scene, const Point3& m) {
  const double e = kTouchTolerance;
  for (int i = 0; i < 3; ++i)
    if (m[i] < scene.lower[i] - e || m[i] > scene.upper[i] + e) return true;
  for (int orthant = 0; orthant < 8; ++orthant) {
    bool covered = false;
    for (int i = 0; i < 3 && !covered; ++i) {
      const bool up = (orthant >> i) & 1;
      covered = up ? m[i] >= scene.upper[i] - e : m[i] <= scene.lower[i] + e;
    }
    for (std::size_t k = 0; k < scene.boxes.size() && !covered; ++k) {
      const Aabb& b = scene.boxes[k];
      bool inside = true;
      for (int i = 0; i < 3 && inside; ++i) {
        const bool up = (orthant >> i) & 1;
        inside = up ? (m[i] >= b.lo[i] - e && m[i] < b.hi[i] - e) : (m[i] > b.lo[i] + e && m[i] <= b.hi[i] + e);
      }
      covered = inside;
    }
    if (!covered) return false;
  }
  return true;
}

// True when no point of the closed segment a-b lies in the interior of the obstacle set. Along
// the segment, the side of every box and bounds plane is constant between consecutive crossing
// parameters, so testing the ends and each piece's midpoint decides the whole segment.
inline bool reference_segment_free(const ReferenceScene& scene, const Point3& a, const Point3& b) {
  const double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  // Fast rejection: the open segment crosses a box shrunk by the tolerance (slab test).
  for (const Aabb& box : scene.boxes) {
    double t0 = 0.0, t1 = 1.0;
    bool misses = false;
    for (int i = 0; i < 3 && !misses; ++i) {
      const double lo = box.lo[i] + kTouchTolerance, hi = box.hi[i] - kTouchTolerance;
      if (d[i] == 0.0) {
        misses = a[i] <= lo || a[i] >= hi;
        continue;
      }
      double ta = (lo - a[i]) / d[i], tb = (hi - a[i]) / d[i];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      misses = t0 >= t1;
    }
    if (!misses) return false;
  }
  std::vector<double> cuts = {0.0, 1.0};
  const auto add_plane = [&](int i, double value) {
    if (d[i] == 0.0) return;
    const double t = (value - a[i]) / d[i];
    if (t > 0.0 && t < 1.0) cuts.push_back(t);
  };
  for (int i = 0; i < 3; ++i) {
    add_plane(i, scene.lower[i]);
    add_plane(i, scene.upper[i]);
    for (const Aabb& box : scene.boxes) {
      add_plane(i, box.lo[i]);
      add_plane(i, box.hi[i]);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  const auto at = [&](double t) { return Point3{a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]}; };
  if (reference_point_blocked(scene, a) || reference_point_blocked(scene, b)) return false;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (cuts[k + 1] - cuts[k] < 1e-14) continue;
    if (reference_point_blocked(scene, at(0.5 * (cuts[k] + cuts[k + 1])))) return false;
  }
  return true;
}

namespace reference_detail {

struct Edge {
  Point3 p, q;
};

struct Node {
  Point3 x;
  std::vector<std::size_t> edges;  // box edges the node lies on (three at a vertex)
};

inline Point3 lerp(const Point3& p, const Point3& q, double s) {
  if (s == 1.0) return q;  // exactly, so a slider at an end is on the vertex
  return {p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1]), p[2] + s * (q[2] - p[2])};
}

// Interior node of a path being optimised: it slides along edges[edge].
struct Slider {
  std::size_t edge;
  double s;
};

class SequenceOptimiser {
 public:
  SequenceOptimiser(const ReferenceScene& scene, const std::vector<Edge>& edges) : scene_(scene), edges_(edges) {}

  Point3 position(const Slider& v) const { return lerp(edges_[v.edge].p, edges_[v.edge].q, v.s); }

  std::vector<Point3> points(const std::vector<Slider>& sliders) const {
    std::vector<Point3> pts = {scene_.start};
    for (const auto& v : sliders) pts.push_back(position(v));
    pts.push_back(scene_.goal);
    return pts;
  }

  double cost(const std::vector<Slider>& sliders) const {
    const auto pts = points(sliders);
    double c = 0.0;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) c += metric_length(scene_, pts[k], pts[k + 1]);
    return c;
  }

  // d/ds of ||x - a||_G + ||b - x||_G at x = P + s (Q - P).
  double derivative(const Point3& a, const Point3& b, const Edge& e, double s) const {
    const Point3 x = lerp(e.p, e.q, s);
    const double u[3] = {e.q[0] - e.p[0], e.q[1] - e.p[1], e.q[2] - e.p[2]};
    double ga = 0.0, gb = 0.0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        ga += u[i] * scene_.g[3 * i + j] * (x[j] - a[j]);
        gb += u[i] * scene_.g[3 * i + j] * (b[j] - x[j]);
      }
    const double la = metric_length(scene_, a, x), lb = metric_length(scene_, x, b);
    return (la > 0.0 ? ga / la : 0.0) - (lb > 0.0 ? gb / lb : 0.0);
  }

  // Coordinate descent to convergence; returns the sweeps taken.
  int descend(std::vector<Slider>& sliders) const {
    int sweep = 0;
    for (; sweep < 200000; ++sweep) {
      double largest_move = 0.0;
      for (std::size_t j = 0; j < sliders.size(); ++j) {
        const Point3 a = j == 0 ? scene_.start : position(sliders[j - 1]);
        const Point3 b = j + 1 == sliders.size() ? scene_.goal : position(sliders[j + 1]);
        const Edge& e = edges_[sliders[j].edge];
        // The 1-D cost is convex: its derivative is nondecreasing, so bisection finds the
        // minimiser on [0, 1] (an end when the derivative does not change sign).
        double s;
        if (derivative(a, b, e, 0.0) >= 0.0) {
          s = 0.0;
        } else if (derivative(a, b, e, 1.0) <= 0.0) {
          s = 1.0;
        } else {
          double lo = 0.0, hi = 1.0;
          for (int it = 0; it < 80 && hi - lo > 1e-16; ++it) {
            const double mid = 0.5 * (lo + hi);
            (derivative(a, b, e, mid) < 0.0 ? lo : hi) = mid;
          }
          s = 0.5 * (lo + hi);
        }
        // Every iterate stays free: a move whose two segments are not free is shortened to the
        // farthest free point on the way (bisection; the cost falls along the whole way, by
        // convexity), which is where a path pressed against touching boxes stops.
        const double from = sliders[j].s;
        const auto free_at = [&](double t) {
          const Point3 x = lerp(e.p, e.q, t);
          return reference_segment_free(scene_, a, x) && reference_segment_free(scene_, x, b);
        };
        if (!free_at(s)) {
          double lo = 0.0, hi = 1.0;  // fractions of the move
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (free_at(from + mid * (s - from)) ? lo : hi) = mid;
          }
          // A move the boxes stop within 1e-9 of where it started (a slider on a vertex where
          // its edge leads into blocked space) is not taken, so the slider stays exactly on the
          // vertex and may change to another of its edges there.
          s = lo * std::abs(s - from) < 1e-9 ? from : from + lo * (s - from);
        }
        largest_move = std::max(largest_move, std::abs(s - from));
        sliders[j].s = s;
      }
      if (largest_move < 1e-14) break;
    }
    return sweep + 1;
  }

  // The violations of the first-order conditions, |derivative| at an interior s, its
  // wrong-signed part at an end: the largest (sum = false) or their sum.
  double kkt_residual(const std::vector<Slider>& sliders, bool sum = false) const {
    double r = 0.0, total = 0.0;
    for (std::size_t j = 0; j < sliders.size(); ++j) {
      const Point3 a = j == 0 ? scene_.start : position(sliders[j - 1]);
      const Point3 b = j + 1 == sliders.size() ? scene_.goal : position(sliders[j + 1]);
      const double g = derivative(a, b, edges_[sliders[j].edge], sliders[j].s);
      const double v = sliders[j].s <= 0.0 ? std::max(-g, 0.0) : sliders[j].s >= 1.0 ? std::max(g, 0.0) : std::abs(g);
      r = std::max(r, v);
      total += v;
    }
    return sum ? total : r;
  }

  bool all_free(const std::vector<Slider>& sliders) const {
    const auto pts = points(sliders);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k)
      if (!reference_segment_free(scene_, pts[k], pts[k + 1])) return false;
    return true;
  }

 private:
  const ReferenceScene& scene_;
  const std::vector<Edge>& edges_;
};

}  // namespace reference_detail

// The reference optimum of a 3-D box scene under its constant metric (header comment); cost is
// infinite when the boxes separate start from goal.
inline ReferenceOptimum reference_optimum_3d(const ReferenceScene& scene, int subdivisions = 16) {
  using namespace reference_detail;
  ReferenceOptimum out;
  // Box edges (12 per box: 4 along each axis) and their subdivision points; nodes are merged by
  // exact position (boxes that share an edge give the same points), so a vertex knows all its edges.
  std::vector<Edge> edges;
  std::vector<Node> nodes = {{scene.start, {}}, {scene.goal, {}}};
  std::map<Point3, std::size_t> index;
  const auto add_node = [&](const Point3& x, std::size_t edge) {
    const auto [it, fresh] = index.emplace(x, nodes.size());
    if (fresh) nodes.push_back({x, {}});
    nodes[it->second].edges.push_back(edge);
  };
  for (const Aabb& box : scene.boxes)
    for (int axis = 0; axis < 3; ++axis)
      for (int corner = 0; corner < 4; ++corner) {
        Point3 p{}, q{};
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        p[axis] = box.lo[axis];
        q[axis] = box.hi[axis];
        p[u] = q[u] = (corner & 1) ? box.hi[u] : box.lo[u];
        p[v] = q[v] = (corner & 2) ? box.hi[v] : box.lo[v];
        edges.push_back({p, q});
        for (int k = 0; k <= subdivisions; ++k)
          add_node(k == subdivisions ? q : lerp(p, q, static_cast<double>(k) / subdivisions), edges.size() - 1);
      }
  // Nodes inside the obstacle set (on faces two boxes share, inside another box) can be on no path.
  std::vector<Node> kept = {nodes[0], nodes[1]};
  for (std::size_t i = 2; i < nodes.size(); ++i)
    if (!reference_point_blocked(scene, nodes[i].x)) kept.push_back(nodes[i]);
  nodes = std::move(kept);
  index.clear();
  for (std::size_t i = 2; i < nodes.size(); ++i) index.emplace(nodes[i].x, i);
  out.graph_nodes = nodes.size();
  if (reference_point_blocked(scene, scene.start) || reference_point_blocked(scene, scene.goal)) return out;

  // Stage 1: Dijkstra; visibility is tested only for an edge that would lower a distance.
  const std::size_t n = nodes.size();
  std::vector<std::size_t> parent;
  const auto edge = [&](std::size_t u, std::size_t v, double slack) {
    const double w = metric_length(scene, nodes[u].x, nodes[v].x);
    return w < slack && reference_segment_free(scene, nodes[u].x, nodes[v].x) ? w : std::numeric_limits<double>::infinity();
  };
  out.graph_cost = dense_dijkstra(n, edge, parent);
  if (!std::isfinite(out.graph_cost)) return out;

  // Stage 2: the node sequence as sliders on their first edge.
  std::vector<Slider> sliders;
  for (std::size_t v = parent[1]; v != 0; v = parent[v]) {
    const Edge& e = edges[nodes[v].edges.front()];
    double s = 0.0, len = 0.0;
    for (int i = 0; i < 3; ++i) {
      s += (nodes[v].x[i] - e.p[i]) * (e.q[i] - e.p[i]);
      len += (e.q[i] - e.p[i]) * (e.q[i] - e.p[i]);
    }
    sliders.push_back({nodes[v].edges.front(), len > 0.0 ? s / len : 0.0});
  }
  std::reverse(sliders.begin(), sliders.end());
  const SequenceOptimiser opt(scene, edges);
  // The graph's path itself is free; every candidate below must stay free to be accepted.
  // A candidate is taken when it costs less, or the same with smaller first-order residuals:
  // at a vertex where the path's own edge points into a blocked region (touching boxes), the
  // descent along it is refused, and another edge at the vertex states the same optimum with
  // its multiplier on the bounds of s.
  std::vector<Slider> best = sliders;
  double best_cost = opt.cost(best), best_residual = opt.kkt_residual(best, true);
  // A path with fewer nodes is taken at equal cost (a node on a straight leg adds nothing).
  const auto consider = [&](std::vector<Slider> candidate) {
    out.descent_sweeps += opt.descend(candidate);
    const double c = opt.cost(candidate), r = opt.kkt_residual(candidate, true);
    const bool fewer = candidate.size() < best.size();
    const bool better = c < best_cost - 1e-15 || (c <= best_cost + 1e-15 && (fewer || r < best_residual - 1e-12));
    if (better && opt.all_free(candidate)) {
      best = std::move(candidate);
      best_cost = c;
      best_residual = r;
      return true;
    }
    return false;
  };
  consider(best);
  for (bool improved = true; improved;) {
    improved = false;
    // Drop a node whose neighbours see each other.
    for (std::size_t j = 0; j < best.size() && !improved; ++j) {
      std::vector<Slider> fewer = best;
      fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(j));
      improved = consider(std::move(fewer));
    }
    // A node on a vertex (or one that started on a vertex) may continue along another edge there.
    for (std::size_t j = 0; j < best.size() && !improved; ++j) {
      const Point3 x = opt.position(best[j]);
      const auto it = index.find(x);
      if (it == index.end()) continue;
      for (const std::size_t e : nodes[it->second].edges) {
        if (e == best[j].edge || (edges[e].p != x && edges[e].q != x)) continue;  // x must end e
        std::vector<Slider> other = best;
        other[j].edge = e;
        other[j].s = edges[e].p == x ? 0.0 : 1.0;
        improved = consider(std::move(other));
        if (improved) break;
      }
    }
  }
  out.cost = best_cost;
  out.kkt_residual = opt.kkt_residual(best);
  out.path_free = opt.all_free(best);
  out.path.dim = 3;
  for (const Point3& x : opt.points(best)) out.path.waypoints.insert(out.path.waypoints.end(), x.begin(), x.end());
  return out;
}

}  // namespace ritstar::test_support
