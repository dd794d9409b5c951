#include "erlangen/io/read_mesh.hpp"

#include "erlangen/core/error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace erlangen {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// The whole file in one string: one fstat and (for regular files) one read.
std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(location_prefix(path) + "cannot open (" + std::strerror(errno) + ")");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(location_prefix(path) + "cannot open (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw InputError(location_prefix(path) + "cannot open (" + std::strerror(EISDIR) + ")");
  std::string bytes(static_cast<std::size_t>(std::max<off_t>(st.st_size, 0)), '\0');
  std::size_t got = 0;
  // read() may return less than asked (signals, pipes, very large files), and a file may grow
  // after fstat; keep reading until EOF, probing with a small buffer once the size is reached.
  char probe[4096];
  for (;;) {
    const bool full = got == bytes.size();
    const ssize_t n = full ? ::read(fd, probe, sizeof probe) : ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(location_prefix(path) + "cannot read (" + std::strerror(errno) + ")");
    }
    if (n == 0) break;
    if (full) bytes.append(probe, std::size_t(n));
    got += std::size_t(n);
  }
  bytes.resize(got);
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
  const std::string bytes = read_file(path);
  switch (format) {
    case MeshFormat::Obj: return read_obj(bytes, path);
    case MeshFormat::Off: return read_off(bytes, path);
    case MeshFormat::Ply: return read_ply(bytes, path);
    case MeshFormat::Stl: return read_stl(bytes, path);
  }
  throw InputError(location_prefix(path) + "unknown mesh format");
}

}  // namespace erlangen
