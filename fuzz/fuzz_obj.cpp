// libFuzzer target: the OBJ reader and the surface validator, as the CLI runs them on a .obj file.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return erlangen::fuzz::mesh_input({reinterpret_cast<const char*>(data), size}, erlangen::MeshFormat::Obj, "fuzz.obj");
}
