#pragma once
// The OBJ and STL fuzz targets' shared body: a mesh file's bytes through the mesh reader
// (geometry/mesh.hpp) into an Embree scene, as a scene's `mesh:` obstacle is loaded
// (experiments/scenes/environment.cpp).
#include "geometry/embree_scene.hpp"
#include "geometry/mesh.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace ritstar::fuzz {

inline int load_mesh_bytes(const std::uint8_t* data, std::size_t size, const char* file_name) {
  return expect_only_input_errors([&] {
    TriangleMesh mesh = parse_mesh(input_text(data, size), file_name);
    transform_mesh(mesh, 1.0, {0.0, 0.0, 0.0});
    EmbreeScene scene;
    scene.add_mesh(mesh);
    scene.commit();
  });
}

}  // namespace ritstar::fuzz
