// Writers check everything before they open the file, build its text in memory and write it with
// one call (write_obj in pieces of 1 MB: piecewise_file.hpp), and throw on a failed write, so a
// half-written mesh is never left unnoticed. Text numbers use std::to_chars' shortest round-trip
// form: reading a written file gives back bitwise-equal doubles.
#include "erlangen/io/write_mesh.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/piecewise_file.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <utility>

namespace erlangen {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(location_prefix(path) + what);
}

void append_number(std::string& out, double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

void append_number(std::string& out, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

template <class T>
void append_le(std::string& out, T x) {
  char raw[sizeof(T)];
  std::memcpy(raw, &x, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(raw, raw + sizeof(T));
  out.append(raw, sizeof(T));
}

// The checks every writer needs: finite positions and triangles indexing existing vertices.
void check_mesh(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!positions[i].allFinite()) fail(path, "cannot write vertex " + std::to_string(i) + ": non-finite coordinate");
  const auto nv = static_cast<long long>(positions.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
    for (Index v : triangles[t])
      if (v < 0 || v >= nv)
        fail(path, "cannot write triangle " + std::to_string(t) + ": vertex index " + std::to_string(v) +
                       " is not in [0, " + std::to_string(nv) + ")");
}

void check_size(const std::string& path, const char* what, std::size_t size, std::size_t expected, const char* of) {
  if (size != 0 && size != expected)
    fail(path, std::string("cannot write: ") + std::to_string(size) + " " + what + " given for " +
                   std::to_string(expected) + " " + of);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// "PREFIXx y z\n" with round-trip precision.
void append_position_line(std::string& out, const char* prefix, const Vec3& p) {
  out += prefix;
  append_number(out, p.x());
  out += ' ';
  append_number(out, p.y());
  out += ' ';
  append_number(out, p.z());
  out += '\n';
}

}  // namespace

void write_obj(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
               const MeshAttributes& attributes) {
  check_mesh(path, positions, triangles);
  const auto& tc = attributes.texcoords;
  const auto& tct = attributes.texcoord_triangles;
  check_size(path, "texture coordinate triangles", tct.size(), triangles.size(), "triangles");
  if (!tc.empty() && tct.empty()) check_size(path, "texture coordinates", tc.size(), positions.size(), "vertices");
  if (!tct.empty() && tc.empty())
    fail(path, "cannot write: texture coordinate triangles given without texture coordinates");
  for (std::size_t t = 0; t < tct.size(); ++t)
    for (Index i : tct[t])
      if (i < 0 || std::size_t(i) >= tc.size())
        fail(path, "cannot write triangle " + std::to_string(t) + ": texture coordinate index " + std::to_string(i) +
                       " is not in [0, " + std::to_string(tc.size()) + ")");
  for (std::size_t i = 0; i < tc.size(); ++i)
    if (!std::isfinite(tc[i][0]) || !std::isfinite(tc[i][1]))
      fail(path, "cannot write texture coordinate " + std::to_string(i) + ": non-finite value");

  std::string mtl_name;
  if (!attributes.texture_image.empty()) {
    const std::filesystem::path obj(path);
    std::filesystem::path mtl = obj;
    mtl.replace_extension(".mtl");
    std::string material = "newmtl material0\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nillum 1\nmap_Kd ";
    material += attributes.texture_image;
    material += "\n";
    write_text_file(mtl.string(), std::move(material));
    mtl_name = mtl.filename().string();
  }
  PiecewiseFile file(path);
  std::string& out = file.text;
  out += "# written by erlangen\n";
  if (!mtl_name.empty()) out += "mtllib " + mtl_name + "\n";
  for (const Vec3& p : positions) {
    append_position_line(out, "v ", p);
    file.flush_when_full();
  }
  for (const auto& uv : tc) {
    out += "vt ";
    append_number(out, uv[0]);
    out += ' ';
    append_number(out, uv[1]);
    out += '\n';
    file.flush_when_full();
  }
  if (!attributes.texture_image.empty()) out += "usemtl material0\n";
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    out += 'f';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_number(out, static_cast<long long>(triangles[t][k]) + 1);
      if (!tc.empty()) {
        out += '/';
        append_number(out, static_cast<long long>(tct.empty() ? triangles[t][k] : tct[t][k]) + 1);
      }
    }
    out += '\n';
    file.flush_when_full();
  }
  file.close();
}

void write_ply(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
               const MeshAttributes& attributes, PlyEncoding encoding) {
  check_mesh(path, positions, triangles);
  const auto& vc = attributes.vertex_colors;
  const auto& fc = attributes.face_colors;
  check_size(path, "vertex colors", vc.size(), positions.size(), "vertices");
  check_size(path, "face colors", fc.size(), triangles.size(), "triangles");
  const bool ascii = encoding == PlyEncoding::Ascii;

  std::string out;
  out += "ply\n";
  out += ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
  out += "comment written by erlangen\n";
  out += "element vertex " + std::to_string(positions.size()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (!vc.empty()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(triangles.size()) + "\n";
  out += "property list uchar int vertex_indices\n";
  if (!fc.empty()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  out.reserve(out.size() + positions.size() * (ascii ? 72 : 27) + triangles.size() * (ascii ? 36 : 16));

  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& p = positions[i];
    if (ascii) {
      for (int k = 0; k < 3; ++k) {
        if (k) out += ' ';
        append_number(out, p[k]);
      }
      for (std::size_t k = 0; k < 3 && !vc.empty(); ++k) {
        out += ' ';
        append_number(out, static_cast<long long>(vc[i][k]));
      }
      out += '\n';
    } else {
      for (int k = 0; k < 3; ++k) append_le(out, p[k]);
      if (!vc.empty()) out.append(reinterpret_cast<const char*>(vc[i].data()), 3);
    }
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (ascii) {
      out += '3';
      for (Index v : triangles[t]) {
        out += ' ';
        append_number(out, static_cast<long long>(v));
      }
      for (std::size_t k = 0; k < 3 && !fc.empty(); ++k) {
        out += ' ';
        append_number(out, static_cast<long long>(fc[t][k]));
      }
      out += '\n';
    } else {
      out += char(3);
      for (Index v : triangles[t]) append_le(out, static_cast<std::int32_t>(v));
      if (!fc.empty()) out.append(reinterpret_cast<const char*>(fc[t].data()), 3);
    }
  }
  write_text_file(path, std::move(out));
}

void write_off(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
  check_mesh(path, positions, triangles);
  std::string out;
  out.reserve(positions.size() * 60 + triangles.size() * 30 + 64);
  out += "OFF\n" + std::to_string(positions.size()) + " " + std::to_string(triangles.size()) + " 0\n";
  for (const Vec3& p : positions) append_position_line(out, "", p);
  for (const Triangle& t : triangles) {
    out += '3';
    for (Index v : t) {
      out += ' ';
      append_number(out, static_cast<long long>(v));
    }
    out += '\n';
  }
  write_text_file(path, std::move(out));
}

void write_mesh(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                const MeshAttributes& attributes) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return write_obj(path, positions, triangles, attributes);
  if (ext == ".ply") return write_ply(path, positions, triangles, attributes);
  if (ext == ".off") return write_off(path, positions, triangles);
  fail(path, "unknown mesh format '" + ext + "' for writing (expected .obj, .off or .ply)");
}

}  // namespace erlangen
