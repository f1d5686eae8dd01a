#pragma once
#include <Eigen/Dense>
#include <cstdint>
#include <vector>

namespace ritstar {

using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;

// An axis-aligned box of configurations.
struct Bounds {
  VectorX lower;
  VectorX upper;
  int dim() const noexcept { return static_cast<int>(lower.size()); }
  double volume() const noexcept { return (upper - lower).prod(); }
  bool contains(const double* x) const noexcept {
    for (int i = 0; i < dim(); ++i) {
      if (!(x[i] >= lower[i] && x[i] <= upper[i])) return false;
    }
    return true;
  }
};

// A path as consecutive configurations, row-major (waypoints x dim).
struct Path {
  int dim = 0;
  std::vector<double> waypoints;
  std::size_t size() const noexcept { return dim ? waypoints.size() / static_cast<std::size_t>(dim) : 0; }
  const double* at(std::size_t i) const noexcept { return waypoints.data() + i * static_cast<std::size_t>(dim); }
};

}  // namespace ritstar
