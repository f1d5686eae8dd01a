#pragma once
// Multilinear interpolation on a regular grid of res points per axis (the metric cache of
// Sec. IV-C / V-A). Values are stored per node in row-major node order (last axis fastest).
#include <cstddef>

namespace ritstar::kernels {

struct RegularGrid {
  int dim = 0;
  int res = 0;                   // nodes per axis (>= 2)
  const double* lower = nullptr; // dim values
  const double* upper = nullptr; // dim values
};

// Number of nodes res^dim and of cells (res-1)^dim.
std::size_t grid_node_count(const RegularGrid& grid) noexcept;
std::size_t grid_cell_count(const RegularGrid& grid) noexcept;

// Cell coordinates of x per axis (clamped to the grid) and the local coordinate in [0, 1].
void grid_locate(const RegularGrid& grid, const double* x, int* cell, double* local) noexcept;

// Flattened node index of the cell's lowest corner.
std::size_t grid_corner_node(const RegularGrid& grid, const int* cell) noexcept;
// Flattened cell index.
std::size_t grid_cell_index(const RegularGrid& grid, const int* cell) noexcept;

// The 2^dim corner nodes and multilinear weights for x. Writes 2^dim entries to each output
// and returns that count. Weights are non-negative and sum to one, so an interpolated value is a
// convex combination of node values: this is what makes the per-cell bounds of the cache valid
// for interpolated metrics.
int multilinear_stencil(const RegularGrid& grid, const double* x, std::size_t* nodes,
                        double* weights) noexcept;

// Delta^T G~(x) Delta for a diagonal field stored per node (values[node * dim + a] = G_aa, nodes
// as above), G~ its multilinear interpolation. Each diagonal entry is interpolated first, over
// the corners in multilinear_stencil's order with its weights, and the form is then
// quadratic_form_diagonal's. This exact sequence of IEEE operations is the contract that the
// SIMD kernels of simd_quadrature.hpp reproduce bit for bit on every target, so that a batch of
// edges and one edge at a time reach the same cascade decisions (Sec. IV-C).
double diagonal_grid_form(const RegularGrid& grid, const double* values, const double* x,
                          const double* delta) noexcept;

}  // namespace ritstar::kernels
