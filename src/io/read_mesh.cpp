#include "erlangen/io/read_mesh.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/read_file.hpp"

#include "soup_builder.hpp"

#include <algorithm>
#include <filesystem>
#include <string_view>

namespace erlangen {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

MeshFormat mesh_format_from_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".stl") return MeshFormat::Stl;
  throw InputError(location_prefix(path) + "unknown mesh format '" + ext + "' (expected .obj, .off, .ply or .stl)");
}

PolygonSoup read_mesh(const std::string& path) {
  const MeshFormat format = mesh_format_from_path(path);
  const FileContents file = read_regular_file(path);
  return read_mesh_bytes(file.view(), format, path);
}

PolygonSoup read_mesh_bytes(std::string_view bytes, MeshFormat format, const std::string& source) {
  switch (format) {
    case MeshFormat::Obj: return read_obj(bytes, source);
    case MeshFormat::Off: return read_off(bytes, source);
    case MeshFormat::Ply: return read_ply(bytes, source);
    case MeshFormat::Stl: return read_stl(bytes, source);
  }
  throw InputError(location_prefix(source) + "unknown mesh format");
}

PolygonSoup soup_from_arrays(const std::string& source, std::vector<Vec3> positions,
                             std::span<const std::array<long long, 3>> triangles) {
  io_detail::SoupBuilder builder(source);
  for (std::size_t v = 0; v < positions.size(); ++v)
    io_detail::check_finite(positions[v], source, 0, "vertex", (long long)v);
  const long long vertex_count = (long long)positions.size();
  builder.soup().positions = std::move(positions);
  builder.reserve(0, triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Index corners[3];
    for (int k = 0; k < 3; ++k) {
      const long long v = triangles[t][std::size_t(k)];
      if (v < 0 || v >= vertex_count)
        io_detail::fail(source, 0, io_detail::index_out_of_range((long long)t, v, vertex_count));
      corners[k] = Index(v);
    }
    builder.add_polygon(corners, 3, 0);
  }
  return builder.finish(0);
}

}  // namespace erlangen
