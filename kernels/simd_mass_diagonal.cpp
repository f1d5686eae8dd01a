// Highway's foreach_target re-includes this file once per target; the scalar reference and the
// dispatch table are compiled once (HWY_ONCE). The order of every sum is Eigen's, as the header
// explains; the two implementations below must stay operation for operation the same.
#include "kernels/simd_mass_diagonal.hpp"

#include <cmath>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/simd_mass_diagonal.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"
#include "kernels/simd_batch-inl.h"

#ifndef RITSTAR_KERNELS_SIMD_MASS_DIAGONAL_ONCE_
#define RITSTAR_KERNELS_SIMD_MASS_DIAGONAL_ONCE_
namespace ritstar::kernels::detail {

// The composite masses m_b + sum of the masses below b, accumulated leaf to root in the order of
// KinematicTree::prepare (they do not depend on q).
inline void composite_masses(const MassTree& tree, double* out) noexcept {
  for (int b = 0; b < tree.bodies; ++b) out[b] = tree.mass[b];
  for (int b = tree.bodies - 1; b >= 1; --b)
    if (tree.parent[b] >= 1) out[tree.parent[b]] += out[b];
}

}  // namespace ritstar::kernels::detail
#endif  // RITSTAR_KERNELS_SIMD_MASS_DIAGONAL_ONCE_

HWY_BEFORE_NAMESPACE();
namespace ritstar::kernels::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// (t0 + t1) + t2: Eigen's packet order (row-major left factor, dot products, rows 0 and 1 of a
// column-major left factor).
template <class V>
HWY_INLINE V PacketSum(V t0, V t1, V t2) {
  return hn::Add(hn::Add(t0, t1), t2);
}

// Row i of a product whose left factor is column-major: rows 0 and 1 are one packet, row 2 is
// Eigen's scalar tree reduction t0 + (t1 + t2).
template <class V>
HWY_INLINE V ColumnMajorRow(int i, V t0, V t1, V t2) {
  return i < 2 ? hn::Add(hn::Add(t0, t1), t2) : hn::Add(t0, hn::Add(t1, t2));
}

// a x b, Eigen's cross for 3-vectors.
template <class V>
HWY_INLINE void Cross(const V* a, const V* b, V* out) {
  out[0] = hn::Sub(hn::Mul(a[1], b[2]), hn::Mul(a[2], b[1]));
  out[1] = hn::Sub(hn::Mul(a[2], b[0]), hn::Mul(a[0], b[2]));
  out[2] = hn::Sub(hn::Mul(a[0], b[1]), hn::Mul(a[1], b[0]));
}

// Per-target bodies are not noexcept (Highway's dispatch table holds plain function pointers);
// the public wrapper is.
void MassDiagonals(const MassTree& tree, const double* q, std::size_t q_stride, std::size_t n, double* out,
                   std::size_t out_stride) {
  const int nb = tree.bodies;
  if (nb < 2 || nb > kMaxMassTreeBodies) return;
  const int dof = nb - 1;
  // At most 4 lanes: L3 asks for the 10 nodes of one edge, which fill 3 vectors of 4 but waste 6
  // of 16 lanes of 8, and the AMD EPYC of bench/README.md runs AVX-512 at 256 bits per cycle
  // anyway (BM_MassDiagonals10 measured 8 lanes slower than 4 there).
  using D = hn::CappedTag<double, 4>;
  const D tag;
  using V = hn::Vec<D>;
  const std::size_t lanes = hn::Lanes(tag);
  double composite_mass[kMaxMassTreeBodies];
  detail::composite_masses(tree, composite_mass);
  const auto set = [&](double x) { return hn::Set(tag, x); };
  ForEachBlock<D>(
      n, {InRows{q, dof}}, q_stride, {OutRows{out, dof}}, out_stride,
      [&](const double* const* src, std::size_t s, double* const* dst, std::size_t os, std::size_t, std::size_t) {
        // Body poses (KinematicTree::body_poses), rotations row-major.
        V rot[kMaxMassTreeBodies][9], pos[kMaxMassTreeBodies][3];
        // Per body, then composite (KinematicTree::prepare): rotational inertia about the
        // world origin, first moment, and the joint's motion vector S = [w; v].
        V inertia[kMaxMassTreeBodies][9], moment[kMaxMassTreeBodies][3];
        V s_angular[kMaxMassTreeBodies][3], s_linear[kMaxMassTreeBodies][3];
        HWY_ALIGN double angle[kBatchMaxLanes], cosine[kBatchMaxLanes], sine[kBatchMaxLanes];
        for (int e = 0; e < 9; ++e) rot[0][e] = set(tree.base_rotation[e]);
        for (int e = 0; e < 3; ++e) pos[0][e] = set(tree.base_position[e]);
        for (int b = 1; b < nb; ++b) {
          const V* rp = rot[tree.parent[b]];
          const V* pp = pos[tree.parent[b]];
          const double* tr = tree.tree_rotation + 9 * b;
          const double* tt = tree.tree_translation + 3 * b;
          const double* ax = tree.axis + 3 * b;
          V joint[9];
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j)
              joint[3 * i + j] =
                  ColumnMajorRow(i, hn::Mul(rp[3 * i], set(tr[j])), hn::Mul(rp[3 * i + 1], set(tr[3 + j])),
                                 hn::Mul(rp[3 * i + 2], set(tr[6 + j])));
            pos[b][i] =
                hn::Add(pp[i], ColumnMajorRow(i, hn::Mul(rp[3 * i], set(tt[0])), hn::Mul(rp[3 * i + 1], set(tt[1])),
                                              hn::Mul(rp[3 * i + 2], set(tt[2]))));
          }
          const V qb = hn::LoadU(tag, src[0] + static_cast<std::size_t>(b - 1) * s);
          if (tree.prismatic[b]) {
            const V v[3] = {hn::Mul(set(ax[0]), qb), hn::Mul(set(ax[1]), qb), hn::Mul(set(ax[2]), qb)};
            for (int i = 0; i < 3; ++i) {
              for (int j = 0; j < 3; ++j) rot[b][3 * i + j] = joint[3 * i + j];
              pos[b][i] =
                  hn::Add(pos[b][i], ColumnMajorRow(i, hn::Mul(joint[3 * i], v[0]), hn::Mul(joint[3 * i + 1], v[1]),
                                                    hn::Mul(joint[3 * i + 2], v[2])));
            }
          } else {
            // Rodrigues, R = c I + s [a]x + (1 - c) a a^T, as axis_rotation forms it.
            hn::Store(qb, tag, angle);
            for (std::size_t j = 0; j < lanes; ++j) {
              cosine[j] = std::cos(angle[j]);
              sine[j] = std::sin(angle[j]);
            }
            const V c = hn::Load(tag, cosine), sn = hn::Load(tag, sine);
            const V t = hn::Sub(set(1.0), c);
            const V x = set(ax[0]), y = set(ax[1]), z = set(ax[2]);
            const V tx = hn::Mul(t, x), ty = hn::Mul(t, y), tz = hn::Mul(t, z);
            const V r[9] = {hn::Add(c, hn::Mul(tx, x)),
                            hn::Sub(hn::Mul(tx, y), hn::Mul(sn, z)),
                            hn::Add(hn::Mul(tx, z), hn::Mul(sn, y)),
                            hn::Add(hn::Mul(tx, y), hn::Mul(sn, z)),
                            hn::Add(c, hn::Mul(ty, y)),
                            hn::Sub(hn::Mul(ty, z), hn::Mul(sn, x)),
                            hn::Sub(hn::Mul(tx, z), hn::Mul(sn, y)),
                            hn::Add(hn::Mul(ty, z), hn::Mul(sn, x)),
                            hn::Add(c, hn::Mul(tz, z))};
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j)
                rot[b][3 * i + j] = ColumnMajorRow(i, hn::Mul(joint[3 * i], r[j]), hn::Mul(joint[3 * i + 1], r[3 + j]),
                                                   hn::Mul(joint[3 * i + 2], r[6 + j]));
          }
          // The body's spatial inertia about the world origin (the rotation is row-major
          // here, as prepare maps it).
          const V* rb = rot[b];
          const V* p = pos[b];
          const double* cm = tree.com + 3 * b;
          const double* in = tree.inertia + 9 * b;
          const V m = set(tree.mass[b]);
          V com[3], k[9], a[3];
          for (int i = 0; i < 3; ++i) {
            com[i] = hn::Add(PacketSum(hn::Mul(rb[3 * i], set(cm[0])), hn::Mul(rb[3 * i + 1], set(cm[1])),
                                       hn::Mul(rb[3 * i + 2], set(cm[2]))),
                             p[i]);
            moment[b][i] = hn::Mul(m, com[i]);
            for (int j = 0; j < 3; ++j)
              k[3 * i + j] = PacketSum(hn::Mul(rb[3 * i], set(in[j])), hn::Mul(rb[3 * i + 1], set(in[3 + j])),
                                       hn::Mul(rb[3 * i + 2], set(in[6 + j])));
            a[i] = PacketSum(hn::Mul(rb[3 * i], set(ax[0])), hn::Mul(rb[3 * i + 1], set(ax[1])),
                             hn::Mul(rb[3 * i + 2], set(ax[2])));
          }
          const V squared = PacketSum(hn::Mul(com[0], com[0]), hn::Mul(com[1], com[1]), hn::Mul(com[2], com[2]));
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
              // (R I) R^T + m (|c|^2 I - c c^T).
              const V rotated = ColumnMajorRow(i, hn::Mul(k[3 * i], rb[3 * j]), hn::Mul(k[3 * i + 1], rb[3 * j + 1]),
                                               hn::Mul(k[3 * i + 2], rb[3 * j + 2]));
              const V parallel = hn::Sub(i == j ? squared : hn::Zero(tag), hn::Mul(com[i], com[j]));
              inertia[b][3 * i + j] = hn::Add(rotated, hn::Mul(m, parallel));
            }
          }
          if (tree.prismatic[b]) {
            for (int i = 0; i < 3; ++i) {
              s_angular[b][i] = hn::Zero(tag);
              s_linear[b][i] = a[i];
            }
          } else {
            for (int i = 0; i < 3; ++i) s_angular[b][i] = a[i];
            Cross(p, a, s_linear[b]);
          }
        }
        // Composite inertias, leaf to root.
        for (int b = nb - 1; b >= 1; --b) {
          const int parent = tree.parent[b];
          if (parent < 1) continue;
          for (int e = 0; e < 3; ++e) moment[parent][e] = hn::Add(moment[parent][e], moment[b][e]);
          for (int e = 0; e < 9; ++e) inertia[parent][e] = hn::Add(inertia[parent][e], inertia[b][e]);
        }
        // M_ii = S_i^T Ic_i S_i + armature_i, Ic = [[I, [h]x], [-[h]x, m]].
        for (int b = 1; b < nb; ++b) {
          const V* sa = s_angular[b];
          const V* sl = s_linear[b];
          const V* in = inertia[b];
          V cross_linear[3], cross_angular[3], f_angular[3], f_linear[3];
          Cross(moment[b], sl, cross_linear);
          Cross(moment[b], sa, cross_angular);
          const V m = set(composite_mass[b]);
          for (int i = 0; i < 3; ++i) {
            f_angular[i] = hn::Add(ColumnMajorRow(i, hn::Mul(in[3 * i], sa[0]), hn::Mul(in[3 * i + 1], sa[1]),
                                                  hn::Mul(in[3 * i + 2], sa[2])),
                                   cross_linear[i]);
            f_linear[i] = hn::Sub(hn::Mul(m, sl[i]), cross_angular[i]);
          }
          const V diagonal = hn::Add(
              hn::Add(
                  PacketSum(hn::Mul(sa[0], f_angular[0]), hn::Mul(sa[1], f_angular[1]), hn::Mul(sa[2], f_angular[2])),
                  PacketSum(hn::Mul(sl[0], f_linear[0]), hn::Mul(sl[1], f_linear[1]), hn::Mul(sl[2], f_linear[2]))),
              set(tree.armature[b - 1]));
          hn::StoreU(diagonal, tag, dst[0] + static_cast<std::size_t>(b - 1) * os);
        }
      });
}

}  // namespace ritstar::kernels::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace ritstar::kernels {

HWY_EXPORT(MassDiagonals);

namespace simd {

void mass_diagonals(const MassTree& tree, const double* q, std::size_t q_stride, std::size_t n, double* out,
                    std::size_t out_stride) noexcept {
  HWY_DYNAMIC_DISPATCH(MassDiagonals)(tree, q, q_stride, n, out, out_stride);
}

}  // namespace simd

namespace scalar {
namespace {

double packet_sum(double t0, double t1, double t2) noexcept {
  return (t0 + t1) + t2;
}

double column_major_row(int i, double t0, double t1, double t2) noexcept {
  return i < 2 ? (t0 + t1) + t2 : t0 + (t1 + t2);
}

void cross(const double* a, const double* b, double* out) noexcept {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

void mass_diagonals(const MassTree& tree, const double* q, std::size_t q_stride, std::size_t n, double* out,
                    std::size_t out_stride) noexcept {
  const int nb = tree.bodies;
  if (nb < 2 || nb > kMaxMassTreeBodies) return;
  double composite_mass[kMaxMassTreeBodies];
  detail::composite_masses(tree, composite_mass);
  double rot[kMaxMassTreeBodies][9], pos[kMaxMassTreeBodies][3];
  double inertia[kMaxMassTreeBodies][9], moment[kMaxMassTreeBodies][3];
  double s_angular[kMaxMassTreeBodies][3], s_linear[kMaxMassTreeBodies][3];
  for (std::size_t item = 0; item < n; ++item) {
    for (int e = 0; e < 9; ++e) rot[0][e] = tree.base_rotation[e];
    for (int e = 0; e < 3; ++e) pos[0][e] = tree.base_position[e];
    for (int b = 1; b < nb; ++b) {
      const double* rp = rot[tree.parent[b]];
      const double* pp = pos[tree.parent[b]];
      const double* tr = tree.tree_rotation + 9 * b;
      const double* tt = tree.tree_translation + 3 * b;
      const double* ax = tree.axis + 3 * b;
      double joint[9];
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
          joint[3 * i + j] =
              column_major_row(i, rp[3 * i] * tr[j], rp[3 * i + 1] * tr[3 + j], rp[3 * i + 2] * tr[6 + j]);
        pos[b][i] = pp[i] + column_major_row(i, rp[3 * i] * tt[0], rp[3 * i + 1] * tt[1], rp[3 * i + 2] * tt[2]);
      }
      const double qb = q[static_cast<std::size_t>(b - 1) * q_stride + item];
      if (tree.prismatic[b]) {
        const double v[3] = {ax[0] * qb, ax[1] * qb, ax[2] * qb};
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) rot[b][3 * i + j] = joint[3 * i + j];
          pos[b][i] =
              pos[b][i] + column_major_row(i, joint[3 * i] * v[0], joint[3 * i + 1] * v[1], joint[3 * i + 2] * v[2]);
        }
      } else {
        const double c = std::cos(qb), sn = std::sin(qb), t = 1.0 - c;
        const double x = ax[0], y = ax[1], z = ax[2];
        const double r[9] = {c + t * x * x,      t * x * y - sn * z, t * x * z + sn * y,
                             t * x * y + sn * z, c + t * y * y,      t * y * z - sn * x,
                             t * x * z - sn * y, t * y * z + sn * x, c + t * z * z};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            rot[b][3 * i + j] =
                column_major_row(i, joint[3 * i] * r[j], joint[3 * i + 1] * r[3 + j], joint[3 * i + 2] * r[6 + j]);
      }
      const double* rb = rot[b];
      const double* p = pos[b];
      const double* cm = tree.com + 3 * b;
      const double* in = tree.inertia + 9 * b;
      const double m = tree.mass[b];
      double com[3], k[9], a[3];
      for (int i = 0; i < 3; ++i) {
        com[i] = packet_sum(rb[3 * i] * cm[0], rb[3 * i + 1] * cm[1], rb[3 * i + 2] * cm[2]) + p[i];
        moment[b][i] = m * com[i];
        for (int j = 0; j < 3; ++j)
          k[3 * i + j] = packet_sum(rb[3 * i] * in[j], rb[3 * i + 1] * in[3 + j], rb[3 * i + 2] * in[6 + j]);
        a[i] = packet_sum(rb[3 * i] * ax[0], rb[3 * i + 1] * ax[1], rb[3 * i + 2] * ax[2]);
      }
      const double squared = packet_sum(com[0] * com[0], com[1] * com[1], com[2] * com[2]);
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          const double rotated =
              column_major_row(i, k[3 * i] * rb[3 * j], k[3 * i + 1] * rb[3 * j + 1], k[3 * i + 2] * rb[3 * j + 2]);
          const double parallel = (i == j ? squared : 0.0) - com[i] * com[j];
          inertia[b][3 * i + j] = rotated + m * parallel;
        }
      }
      if (tree.prismatic[b]) {
        for (int i = 0; i < 3; ++i) {
          s_angular[b][i] = 0.0;
          s_linear[b][i] = a[i];
        }
      } else {
        for (int i = 0; i < 3; ++i) s_angular[b][i] = a[i];
        cross(p, a, s_linear[b]);
      }
    }
    for (int b = nb - 1; b >= 1; --b) {
      const int parent = tree.parent[b];
      if (parent < 1) continue;
      for (int e = 0; e < 3; ++e) moment[parent][e] += moment[b][e];
      for (int e = 0; e < 9; ++e) inertia[parent][e] += inertia[b][e];
    }
    for (int b = 1; b < nb; ++b) {
      const double* sa = s_angular[b];
      const double* sl = s_linear[b];
      const double* in = inertia[b];
      double cross_linear[3], cross_angular[3], f_angular[3], f_linear[3];
      cross(moment[b], sl, cross_linear);
      cross(moment[b], sa, cross_angular);
      for (int i = 0; i < 3; ++i) {
        f_angular[i] =
            column_major_row(i, in[3 * i] * sa[0], in[3 * i + 1] * sa[1], in[3 * i + 2] * sa[2]) + cross_linear[i];
        f_linear[i] = composite_mass[b] * sl[i] - cross_angular[i];
      }
      out[static_cast<std::size_t>(b - 1) * out_stride + item] =
          (packet_sum(sa[0] * f_angular[0], sa[1] * f_angular[1], sa[2] * f_angular[2]) +
           packet_sum(sl[0] * f_linear[0], sl[1] * f_linear[1], sl[2] * f_linear[2])) +
          tree.armature[b - 1];
    }
  }
}

}  // namespace scalar

}  // namespace ritstar::kernels
#endif  // HWY_ONCE
