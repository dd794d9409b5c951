#include "erlangen/io/edge_lengths.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/read_file.hpp"

#include "text_scanner.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unordered_map>

namespace erlangen {

namespace {

std::uint64_t pair_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// The next whitespace-separated token of `line` from `pos`, or empty.
std::string_view next_token(std::string_view line, std::size_t& pos) {
  while (pos < line.size() && (line[pos] == ' ' || line[pos] == '\t' || line[pos] == '\r')) ++pos;
  const std::size_t begin = pos;
  while (pos < line.size() && line[pos] != ' ' && line[pos] != '\t' && line[pos] != '\r') ++pos;
  return line.substr(begin, pos - begin);
}

template <typename T>
bool parse(std::string_view token, T& value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

}  // namespace

EdgeData<double> read_edge_lengths(const std::string& path, const Surface& surface) {
  const FileContents file = read_regular_file(path);
  const std::string_view text = file.view();

  const HalfedgeMesh& mesh = surface.mesh;
  std::unordered_map<std::uint64_t, Index> edge_of;
  edge_of.reserve(2 * mesh.edge_count());
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    edge_of.emplace(pair_key(surface.input_vertex[mesh.tail(h)], surface.input_vertex[mesh.head(h)]), e);
  }
  EdgeData<double> lengths(mesh, -1.0);
  std::vector<long> given_at(mesh.edge_count(), 0);
  long line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    std::size_t pos = 0;
    const std::string_view ti = next_token(line, pos);
    if (ti.empty()) continue;
    const std::string_view tj = next_token(line, pos), tl = next_token(line, pos), extra = next_token(line, pos);
    // Built only for a message: a string per line would be most of the reading time.
    const auto where = [&] { return location_prefix(path, line_number); };
    Index i = 0, j = 0;
    double length = 0;
    if (tj.empty() || tl.empty() || !extra.empty())
      throw InputError(where() + "expected 'i j length', got " + io_detail::quote(line));
    if (!parse(ti, i) || !parse(tj, j)) throw InputError(where() + "bad vertex index in " + io_detail::quote(line));
    if (!parse(tl, length)) throw InputError(where() + "bad length " + io_detail::quote(tl));
    const auto it = edge_of.find(pair_key(i, j));
    if (it == edge_of.end())
      throw InputError(where() + "(" + std::to_string(i) + ", " + std::to_string(j) + ") is not an edge of the mesh");
    if (!std::isfinite(length) || length <= 0)
      throw InputError(where() + "the length of edge (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") must be positive and finite, not " + std::string(tl));
    if (given_at[it->second] > 0)
      throw InputError(where() + "edge (" + std::to_string(i) + ", " + std::to_string(j) + ") is given twice (first at line " +
                       std::to_string(given_at[it->second]) + ")");
    given_at[it->second] = line_number;
    lengths[it->second] = length;
  }
  Index missing = 0, first_missing = kInvalidIndex;
  for (Index e = 0; e < mesh.edge_count(); ++e)
    if (given_at[e] == 0) {
      if (missing++ == 0) first_missing = e;
    }
  if (missing > 0) {
    const Index h = HalfedgeMesh::edge_halfedge(first_missing);
    throw InputError(location_prefix(path) + std::to_string(missing) + " of " + std::to_string(mesh.edge_count()) +
                     " edges have no length, e.g. (" + std::to_string(surface.input_vertex[mesh.tail(h)]) + ", " +
                     std::to_string(surface.input_vertex[mesh.head(h)]) + ")");
  }
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    const double a = lengths[HalfedgeMesh::edge(h0)], b = lengths[HalfedgeMesh::edge(h1)], c = lengths[HalfedgeMesh::edge(h2)];
    if (!satisfies_triangle_inequality(a, b, c)) {
      char message[160];
      std::snprintf(message, sizeof message, "lengths %.17g, %.17g, %.17g violate the triangle inequality", a, b, c);
      throw GeometryError(location_prefix(path) + "face " + std::to_string(surface.input_triangle[f]) + " (vertices " +
                          std::to_string(surface.input_vertex[mesh.tail(h0)]) + ", " +
                          std::to_string(surface.input_vertex[mesh.tail(h1)]) + ", " +
                          std::to_string(surface.input_vertex[mesh.tail(h2)]) + "): " + message);
    }
  }
  return lengths;
}

void write_edge_lengths(const std::string& path, const Surface& surface, const EdgeData<double>& lengths) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (!out) throw InputError(location_prefix(path) + "cannot open for writing");
  std::fprintf(out, "# i j length: uniformization edge lengths, 0-based vertex indices of %s\n", surface.source.c_str());
  const HalfedgeMesh& mesh = surface.mesh;
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    Index a = surface.input_vertex[mesh.tail(h)], b = surface.input_vertex[mesh.head(h)];
    if (a > b) std::swap(a, b);
    std::fprintf(out, "%d %d %.17g\n", a, b, lengths[e]);
  }
  if (std::fclose(out) != 0) throw InputError(location_prefix(path) + "write failed");
}

}  // namespace erlangen
