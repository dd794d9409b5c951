// libFuzzer target: the PLY reader and the surface validator, as the CLI runs them on a .ply file;
// seeded with ascii files (fuzz_ply_binary.cpp aims at the binary encodings).
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return erlangen::fuzz::mesh_input({reinterpret_cast<const char*>(data), size}, erlangen::MeshFormat::Ply, "fuzz.ply");
}
