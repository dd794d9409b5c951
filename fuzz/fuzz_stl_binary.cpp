// libFuzzer target: binary STL through the reader and the surface validator. The input after its
// first byte is the facet data; it is framed by an 80-byte header and a facet count that matches
// the data's length (50 bytes a facet), or is one more or one fewer (byte 0 chooses), so that the
// mutations land in the facets and in the count check rather than in the 84-byte preamble.
#include "fuzz_support.hpp"

#include <cstring>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::uint32_t facets = std::uint32_t((size - 1) / 50) + std::uint32_t(data[0] % 3) - 1;
  std::string file(80, '\0');
  file.replace(0, 6, "binary");
  unsigned char count[4];
  for (int k = 0; k < 4; ++k) count[k] = (unsigned char)(facets >> (8 * k));  // little-endian
  file.append(reinterpret_cast<const char*>(count), 4);
  file.append(reinterpret_cast<const char*>(data) + 1, size - 1);
  return erlangen::fuzz::mesh_input(file, erlangen::MeshFormat::Stl, "fuzz.stl");
}
