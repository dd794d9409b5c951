#include "erlangen/io/read_mesh.hpp"

#include "erlangen/core/error.hpp"

#include "soup_builder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string_view>

namespace erlangen {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// A file's bytes. Not a std::string: its zero fill costs as much as the read itself for large
// meshes, and the readers only need a string_view.
struct FileBytes {
  std::unique_ptr<char[]> data;
  std::size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};

[[noreturn]] void fail_errno(const std::string& path, const char* what, int error) {
  throw InputError(location_prefix(path) + what + " (" + std::strerror(error) + ")");
}

// The whole file: one fstat and, for a regular file, one read.
FileBytes read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail_errno(path, "cannot open", errno);
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail_errno(path, "cannot open", errno);
  if (S_ISDIR(st.st_mode)) fail_errno(path, "cannot open", EISDIR);
  FileBytes bytes;
  std::size_t capacity = static_cast<std::size_t>(std::max<off_t>(st.st_size, 0)) + 1;
  bytes.data.reset(new char[capacity]);  // uninitialized on purpose
  // read() may return less than asked (signals, pipes, very large files) and the file may have
  // grown since fstat, so read until EOF; the spare byte detects growth without a second buffer.
  for (;;) {
    if (bytes.size == capacity) {
      capacity *= 2;
      std::unique_ptr<char[]> bigger(new char[capacity]);
      std::memcpy(bigger.get(), bytes.data.get(), bytes.size);
      bytes.data = std::move(bigger);
    }
    const ssize_t n = ::read(fd, bytes.data.get() + bytes.size, capacity - bytes.size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail_errno(path, "cannot read", errno);
    }
    if (n == 0) break;
    bytes.size += std::size_t(n);
  }
  return bytes;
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
  const FileBytes file = read_file(path);
  const std::string_view bytes = file.view();
  switch (format) {
    case MeshFormat::Obj: return read_obj(bytes, path);
    case MeshFormat::Off: return read_off(bytes, path);
    case MeshFormat::Ply: return read_ply(bytes, path);
    case MeshFormat::Stl: return read_stl(bytes, path);
  }
  throw InputError(location_prefix(path) + "unknown mesh format");
}

PolygonSoup soup_from_arrays(const std::string& source, std::vector<Vec3> positions,
                             std::span<const std::array<long long, 3>> triangles) {
  io_detail::SoupBuilder builder(source);
  for (std::size_t v = 0; v < positions.size(); ++v) io_detail::check_finite(positions[v], source, 0, "vertex", (long long)v);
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
