// libFuzzer target: binary PLY through the reader and the surface validator. A mutated header
// rarely stays a header whose counts and types fit its body, so the first three bytes choose one
// (byte 0: endianness and the property types; bytes 1, 2: the vertex and face counts) and the rest
// of the input is the body: the mutations land in the binary decoding. The PLY header parser is
// fuzz_ply_ascii's.
#include "fuzz_support.hpp"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return 0;
  static const char* const kCoordinate[] = {"float", "double", "int", "short"};
  static const char* const kCount[] = {"uchar", "ushort", "uint", "char"};
  static const char* const kIndex[] = {"int", "uint", "ushort", "uchar"};
  const unsigned choice = data[0];
  std::string file = "ply\nformat ";
  file += (choice & 1) ? "binary_big_endian" : "binary_little_endian";
  file += " 1.0\nelement vertex " + std::to_string(data[1]) + "\n";
  for (const char* axis : {"x", "y", "z"}) file += std::string("property ") + kCoordinate[(choice >> 1) & 3] + " " + axis + "\n";
  file += "element face " + std::to_string(data[2]) + "\nproperty list " + kCount[(choice >> 3) & 3] + " " +
          kIndex[(choice >> 5) & 3] + " vertex_indices\n";
  if (choice & 0x80) file += "property uchar red\n";  // a face property after the list
  file += "end_header\n";
  file.append(reinterpret_cast<const char*>(data) + 3, size - 3);
  return erlangen::fuzz::mesh_input(file, erlangen::MeshFormat::Ply, "fuzz.ply");
}
