# Plain-array numerical kernels. Knows nothing of planners; depends on nothing of ours.
add_library(ritstar_kernels STATIC
  gauss_legendre.cpp
  quadrature.cpp
  interpolation.cpp
  kde.cpp
  kde_index.cpp
  hyperspheroid.cpp
  simd_dispatch.cpp
  simd_distances.cpp
  simd_quadrature.cpp
  simd_kde.cpp
  simd_transforms.cpp
  simd_mass_diagonal.cpp)
target_include_directories(ritstar_kernels PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(ritstar_kernels ritstar_layering)
target_compile_features(ritstar_kernels PUBLIC cxx_std_20)
# Google Highway: run-time dispatch over x86-64 targets (third_party_notes/highway.md). PRIVATE:
# no public header of ours includes it.
target_link_libraries(ritstar_kernels PRIVATE hwy::hwy)
