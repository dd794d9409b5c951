#include "erlangen/io/read_mesh.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/read_file.hpp"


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
  const std::string_view bytes = file.view();
  switch (format) {
    case MeshFormat::Obj: return read_obj(bytes, path);
    case MeshFormat::Off: return read_off(bytes, path);
    case MeshFormat::Ply: return read_ply(bytes, path);
    case MeshFormat::Stl: return read_stl(bytes, path);
  }
  throw InputError(location_prefix(path) + "unknown mesh format");
}

}  // namespace erlangen
