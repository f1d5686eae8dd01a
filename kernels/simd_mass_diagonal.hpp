#pragma once
// diag(M(q)) of a fixed-base kinematic tree for a batch of configurations, SIMD across the batch
// (one lane per configuration): the composite-rigid-body recursion of
// KinematicTree::mass_diagonal (geometry/robot_kinematics.cpp; Featherstone, Rigid Body Dynamics
// Algorithms, Sec. 6.2, in world coordinates) over plain arrays, for the metric G(q) = diag(M(q))
// of the manipulator scenes (Sec. V-A), which L3 evaluates at every Gauss-Legendre node.
//
// Both the scalar reference and the SIMD kernel repeat, operation for operation, what the Eigen
// code of KinematicTree::mass_diagonal evaluates (Eigen 3.4 with SSE2, no fused multiply-add), so
// all three agree bit for bit (tests/kernels/test_simd_mass_diagonal.cpp,
// tests/geometry/test_robot_kinematics.cpp). The sums of three products follow Eigen's order:
//   - a product whose left factor is column-major (Eigen::Matrix3d, or the temporary of a nested
//     product) forms rows 0 and 1 as one packet, (a0 b0 + a1 b1) + a2 b2, and row 2 by its scalar
//     tree reduction, a0 b0 + (a1 b1 + a2 b2);
//   - a product whose left factor is row-major (the row-major rotations of the pose arrays), a dot
//     product and a squared norm are (a0 b0 + a1 b1) + a2 b2 throughout.
// sin and cos are std::sin and std::cos per configuration, as in the scalar code.
//
// Configurations and results are structure-of-arrays: joint j of configuration k at
// q[j * q_stride + k], M_ii at out[i * out_stride + k]. simd:: dispatches at run time
// (kernels/simd_dispatch.hpp); scalar:: is the reference with the same signature.
#include <cstddef>

#include "kernels/simd_dispatch.hpp"

namespace ritstar::kernels {

// The most bodies (the fixed root and one per degree of freedom) the kernels take; a larger tree
// is not evaluated (nothing is written).
constexpr int kMaxMassTreeBodies = kMaxBatchDim + 1;

// The constant data of the tree, body by body (body 0 is the fixed root, every other body moves
// with its own joint, DOF b - 1, and parent[b] < b). Matrices are 3 x 3 row-major.
struct MassTree {
  int bodies = 0;
  const int* parent = nullptr;               // per body (body 0's is ignored)
  const unsigned char* prismatic = nullptr;  // per body: 1 for a prismatic joint, 0 for a revolute one
  const double* base_rotation = nullptr;     // 9: world pose of the root body
  const double* base_position = nullptr;     // 3
  const double* tree_rotation = nullptr;     // 9 per body: parent body frame -> joint frame
  const double* tree_translation = nullptr;  // 3 per body
  const double* axis = nullptr;              // 3 per body, unit, in the joint frame
  const double* mass = nullptr;              // per body
  const double* com = nullptr;               // 3 per body, in the body frame
  const double* inertia = nullptr;           // 9 per body, about the COM, body axes
  const double* armature = nullptr;          // per DOF (bodies - 1), added to M_ii
};

#define RITSTAR_KERNELS_MASS_DIAGONAL_DECLARATIONS                                                             \
  void mass_diagonals(const MassTree& tree, const double* q, std::size_t q_stride, std::size_t n, double* out, \
                      std::size_t out_stride) noexcept;

namespace scalar {
RITSTAR_KERNELS_MASS_DIAGONAL_DECLARATIONS
}  // namespace scalar

namespace simd {
RITSTAR_KERNELS_MASS_DIAGONAL_DECLARATIONS
}  // namespace simd

#undef RITSTAR_KERNELS_MASS_DIAGONAL_DECLARATIONS

}  // namespace ritstar::kernels
