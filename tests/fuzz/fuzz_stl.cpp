// libFuzzer target: the STL reader, ASCII and binary (geometry/mesh.hpp). Seeds:
// tests/fuzz/corpus/stl/.
#include "tests/fuzz/fuzz_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ritstar::fuzz::load_mesh_bytes(data, size, "fuzz-input.stl");
}
