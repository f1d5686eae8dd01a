// libFuzzer target: the OBJ reader (geometry/mesh.hpp). Seeds: tests/fuzz/corpus/obj/.
#include "tests/fuzz/fuzz_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ritstar::fuzz::load_mesh_bytes(data, size, "fuzz-input.obj");
}
