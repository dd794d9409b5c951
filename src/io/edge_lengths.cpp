#include "erlangen/io/edge_lengths.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/read_file.hpp"

#include "text_scanner.hpp"
#include "erlangen/geometry/triangle_geometry.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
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

// The checks and messages shared by the file and the rows: one entry at a time, then the edges
// with no length and the triangle inequality. `unit` names an entry's place in messages ("line"
// or "row").
class LengthCollector {
 public:
  LengthCollector(const Surface& surface, const char* unit)
      : surface_(surface), unit_(unit), lengths_(surface.mesh, -1.0) {
    const HalfedgeMesh& mesh = surface.mesh;
    edge_of_.reserve(2 * mesh.edge_count());
    for (Index e = 0; e < mesh.edge_count(); ++e) {
      const Index h = HalfedgeMesh::edge_halfedge(e);
      edge_of_.emplace(pair_key(surface.input_vertex[mesh.tail(h)], surface.input_vertex[mesh.head(h)]), e);
    }
    given_at_.assign(std::size_t(mesh.edge_count()), -1);
  }

  // Entry number `at` (a line number or a row index) gives `length` to edge (i, j); `where()`
  // prefixes its messages, `length_text()` is the length as written.
  template <typename Where, typename LengthText>
  void add(long long i, long long j, double length, long at, const Where& where, const LengthText& length_text) {
    constexpr long long largest = std::numeric_limits<Index>::max();
    const bool in_range = i >= 0 && j >= 0 && i <= largest && j <= largest;
    const auto it = in_range ? edge_of_.find(pair_key(Index(i), Index(j))) : edge_of_.end();
    if (it == edge_of_.end())
      throw InputError(where() + "(" + std::to_string(i) + ", " + std::to_string(j) + ") is not an edge of the mesh");
    if (!std::isfinite(length) || length <= 0)
      throw InputError(where() + "the length of edge (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") must be positive and finite, not " + length_text());
    if (given_at_[std::size_t(it->second)] >= 0)
      throw InputError(where() + "edge (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") is given twice (first at " + unit_ + " " +
                       std::to_string(given_at_[std::size_t(it->second)]) + ")");
    given_at_[std::size_t(it->second)] = at;
    lengths_[it->second] = length;
  }

  // Every edge has its length and every face satisfies the triangle inequality; `prefix` starts
  // the messages.
  EdgeData<double> finish(const std::string& prefix) {
    const HalfedgeMesh& mesh = surface_.mesh;
    Index missing = 0, first_missing = kInvalidIndex;
    for (Index e = 0; e < mesh.edge_count(); ++e)
      if (given_at_[std::size_t(e)] < 0) {
        if (missing++ == 0) first_missing = e;
      }
    if (missing > 0) {
      const Index h = HalfedgeMesh::edge_halfedge(first_missing);
      throw InputError(prefix + std::to_string(missing) + " of " + std::to_string(mesh.edge_count()) +
                       " edges have no length, e.g. (" + std::to_string(surface_.input_vertex[mesh.tail(h)]) + ", " +
                       std::to_string(surface_.input_vertex[mesh.head(h)]) + ")");
    }
    for (Index f = 0; f < mesh.face_count(); ++f) {
      const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
      const double a = lengths_[HalfedgeMesh::edge(h0)], b = lengths_[HalfedgeMesh::edge(h1)],
                   c = lengths_[HalfedgeMesh::edge(h2)];
      if (!satisfies_triangle_inequality(a, b, c)) {
        char message[160];
        std::snprintf(message, sizeof message, "lengths %.17g, %.17g, %.17g violate the triangle inequality", a, b, c);
        throw GeometryError(prefix + "face " + std::to_string(surface_.input_triangle[f]) + " (vertices " +
                            std::to_string(surface_.input_vertex[mesh.tail(h0)]) + ", " +
                            std::to_string(surface_.input_vertex[mesh.tail(h1)]) + ", " +
                            std::to_string(surface_.input_vertex[mesh.tail(h2)]) + "): " + message);
      }
    }
    return std::move(lengths_);
  }

 private:
  const Surface& surface_;
  const char* unit_;
  EdgeData<double> lengths_;
  std::unordered_map<std::uint64_t, Index> edge_of_;
  std::vector<long> given_at_;  // per edge: the entry that gave its length, -1 when none has
};

}  // namespace

EdgeData<double> read_edge_lengths(const std::string& path, const Surface& surface) {
  const FileContents file = read_regular_file(path);
  return edge_lengths_from_text(file.view(), path, surface);
}

EdgeData<double> edge_lengths_from_text(std::string_view text, const std::string& path, const Surface& surface) {
  LengthCollector collector(surface, "line");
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
    collector.add(i, j, length, line_number, where, [&] { return std::string(tl.substr(0, 40)); });
  }
  return collector.finish(location_prefix(path));
}

EdgeData<double> edge_lengths_from_rows(const Surface& surface, std::span<const EdgeLengthRow> rows) {
  LengthCollector collector(surface, "row");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const EdgeLengthRow& row = rows[k];
    collector.add(
        row.i, row.j, row.length, long(k), [k] { return "lengths row " + std::to_string(k) + ": "; },
        [&row] {
          char text[40];
          return std::string(text, std::to_chars(text, text + sizeof text, row.length).ptr);
        });
  }
  return collector.finish("lengths: ");
}

void write_edge_lengths(const std::string& path, const Surface& surface, const EdgeData<double>& lengths) {
  std::FILE* out = std::fopen(path.c_str(), "w");
  if (!out) throw InputError(location_prefix(path) + "cannot open for writing");
  std::fprintf(out, "# i j length: uniformization edge lengths, 0-based vertex indices of %s\n",
               surface.source.c_str());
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
