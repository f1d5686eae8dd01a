#include "kernels/interpolation.hpp"

#include <cmath>

#include "kernels/quadrature.hpp"

namespace ritstar::kernels {

std::size_t grid_node_count(const RegularGrid& grid) noexcept {
  std::size_t count = 1;
  for (int i = 0; i < grid.dim; ++i) count *= static_cast<std::size_t>(grid.res);
  return count;
}

std::size_t grid_cell_count(const RegularGrid& grid) noexcept {
  std::size_t count = 1;
  for (int i = 0; i < grid.dim; ++i) count *= static_cast<std::size_t>(grid.res - 1);
  return count;
}

void grid_locate(const RegularGrid& grid, const double* x, int* cell, double* local) noexcept {
  const int cells = grid.res - 1;
  for (int i = 0; i < grid.dim; ++i) {
    const double span = grid.upper[i] - grid.lower[i];
    double s = (x[i] - grid.lower[i]) / span * cells;
    if (!(s >= 0.0)) s = 0.0;  // also catches NaN
    if (s > cells) s = cells;
    int c = static_cast<int>(std::floor(s));
    if (c >= cells) c = cells - 1;
    cell[i] = c;
    local[i] = s - c;
  }
}

std::size_t grid_corner_node(const RegularGrid& grid, const int* cell) noexcept {
  std::size_t index = 0;
  for (int i = 0; i < grid.dim; ++i) {
    index = index * static_cast<std::size_t>(grid.res) + static_cast<std::size_t>(cell[i]);
  }
  return index;
}

std::size_t grid_cell_index(const RegularGrid& grid, const int* cell) noexcept {
  std::size_t index = 0;
  for (int i = 0; i < grid.dim; ++i) {
    index = index * static_cast<std::size_t>(grid.res - 1) + static_cast<std::size_t>(cell[i]);
  }
  return index;
}

int multilinear_stencil(const RegularGrid& grid, const double* x, std::size_t* nodes,
                        double* weights) noexcept {
  constexpr int kMaxDim = 32;
  int cell[kMaxDim];
  double local[kMaxDim];
  std::size_t stride[kMaxDim];
  grid_locate(grid, x, cell, local);
  std::size_t s = 1;
  for (int i = grid.dim - 1; i >= 0; --i) {
    stride[i] = s;
    s *= static_cast<std::size_t>(grid.res);
  }
  const std::size_t base = grid_corner_node(grid, cell);
  const int corners = 1 << grid.dim;
  for (int c = 0; c < corners; ++c) {
    std::size_t node = base;
    double w = 1.0;
    for (int i = 0; i < grid.dim; ++i) {
      const bool high = (c >> (grid.dim - 1 - i)) & 1;
      if (high) {
        node += stride[i];
        w *= local[i];
      } else {
        w *= 1.0 - local[i];
      }
    }
    nodes[c] = node;
    weights[c] = w;
  }
  return corners;
}

double diagonal_grid_form(const RegularGrid& grid, const double* values, const double* x,
                          const double* delta) noexcept {
  constexpr int kMaxDim = 32;
  int cell[kMaxDim];
  double local[kMaxDim];
  std::size_t stride[kMaxDim];
  double interpolated[kMaxDim] = {};
  const int d = grid.dim;
  grid_locate(grid, x, cell, local);
  std::size_t s = 1;
  for (int i = d - 1; i >= 0; --i) {
    stride[i] = s;
    s *= static_cast<std::size_t>(grid.res);
  }
  const std::size_t base = grid_corner_node(grid, cell);
  for (int c = 0; c < 1 << d; ++c) {
    std::size_t node = base;
    double w = 1.0;  // multilinear_stencil's weight, factor by factor
    for (int i = 0; i < d; ++i) {
      if ((c >> (d - 1 - i)) & 1) {
        node += stride[i];
        w *= local[i];
      } else {
        w *= 1.0 - local[i];
      }
    }
    const double* corner = values + node * static_cast<std::size_t>(d);
    for (int a = 0; a < d; ++a) interpolated[a] += w * corner[a];
  }
  return quadratic_form_diagonal(interpolated, delta, d);
}

}  // namespace ritstar::kernels
