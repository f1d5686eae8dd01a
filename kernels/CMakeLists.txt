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
# One include root for every wing: the source tree, or include/ritstar of an installation.
target_include_directories(ritstar_kernels PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ritstar>)
add_dependencies(ritstar_kernels ritstar_layering)
# The engine is C++20 (CMAKE_CXX_STANDARD); a user of the installed package needs only C++17, the
# standard its public headers keep (ompl_adapter/public_headers_cxx17.cpp checks it).
target_compile_features(ritstar_kernels PRIVATE cxx_std_20 INTERFACE cxx_std_17)
# Google Highway: run-time dispatch over x86-64 targets (third_party_notes/highway.md). PRIVATE:
# no public header of ours includes it.
target_link_libraries(ritstar_kernels PRIVATE hwy::hwy)
