// Wavefront OBJ: positions and faces; texture coordinates, normals and grouping statements are
// parsed (so that indices into them can be checked) or skipped, never guessed at.
#include "soup_builder.hpp"
#include "text_scanner.hpp"

#include "erlangen/io/read_mesh.hpp"

#include <limits>
#include <vector>

namespace erlangen {
namespace {

using io_detail::fail;
using io_detail::quote;

// One face corner "v", "v/t", "v//n" or "v/t/n"; zero means "not given".
struct Corner {
  long long v = 0, t = 0, n = 0;
};

bool parse_corner(std::string_view token, Corner& c) {
  c = {};
  const std::size_t s1 = token.find('/');
  if (!io_detail::parse_integer(token.substr(0, s1), c.v)) return false;
  if (s1 == std::string_view::npos) return true;
  const std::string_view rest = token.substr(s1 + 1);
  const std::size_t s2 = rest.find('/');
  const std::string_view t = rest.substr(0, s2);
  if (!t.empty() && (!io_detail::parse_integer(t, c.t) || c.t == 0)) return false;
  if (s2 == std::string_view::npos) return !t.empty();
  const std::string_view n = rest.substr(s2 + 1);
  return io_detail::parse_integer(n, c.n) && c.n != 0;
}

// An index into texture coordinates or normals: negative ones resolve against the count so far;
// positive ones are checked at the end (forward references are tolerated, dangling ones are not).
struct AttributeRefs {
  const char* name;  // "texture coordinate", "normal"
  long long count = 0;
  long long max_index = 0;
  long max_line = 0;
  long long max_polygon = 0;

  void use(long long index, long long polygon, const std::string& source, long line) {
    if (index < 0) {
      if (count + index < 0)
        fail(source, line,
             "face " + std::to_string(polygon) + " uses " + name + " index " + std::to_string(index) + ", but only " +
                 std::to_string(count) + " are defined before it");
    } else if (index > max_index) {
      max_index = index;
      max_line = line;
      max_polygon = polygon;
    }
  }

  void check(const std::string& source) const {
    if (max_index > count)
      fail(source, max_line,
           "face " + std::to_string(max_polygon) + " uses " + name + " index " + std::to_string(max_index) +
               ", but only " + std::to_string(count) + " are defined");
  }
};

bool is_ignored_statement(std::string_view k) {
  return k == "g" || k == "o" || k == "s" || k == "mtllib" || k == "usemtl" || k == "l" || k == "p";
}

// Counts the numbers of a `vt`/`vn`/`vp` line, which are checked for syntax only.
// `kind` and `index` name the element in messages ("normal 3").
int count_numbers(io_detail::Tokens& tokens, const std::string& source, long line, const char* kind, long long index,
                  int min, int max) {
  int n = 0;
  double value;
  for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next(), ++n)
    if (!io_detail::parse_double(tok, value))
      fail(source, line, "bad number " + quote(tok) + " in " + kind + " " + std::to_string(index));
  if (n < min || n > max)
    fail(source, line,
         std::string(kind) + " " + std::to_string(index) + " has " + std::to_string(n) + " values (expected " +
             std::to_string(min) + (min == max ? "" : " to " + std::to_string(max)) + ")");
  return n;
}

}  // namespace

PolygonSoup read_obj(std::string_view text, const std::string& source) {
  if (text.empty()) fail(source, 0, "file is empty");
  io_detail::SoupBuilder builder(source);
  PolygonSoup& soup = builder.soup();
  // A rough guess (one vertex line is ~30 bytes, twice as many faces) saves most reallocations.
  builder.reserve(text.size() / 90, text.size() / 45);

  AttributeRefs texcoords{"texture coordinate"}, normals{"normal"};
  long long parameter_vertices = 0;
  std::vector<Index> corners;
  bool any_statement = false;

  io_detail::LineScanner lines(text, source);
  std::string_view line;
  while (lines.next(line)) {
    const long ln = lines.line_number();
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    io_detail::Tokens tokens(line);
    const std::string_view keyword = tokens.next();
    if (keyword.empty()) continue;
    any_statement = true;
    if (line.back() == '\\') fail(source, ln, "line continuation with '\\' is not supported");

    if (keyword == "v") {
      const auto vertex = static_cast<long long>(soup.positions.size());
      auto what = [&] { return "vertex " + std::to_string(vertex); };
      double values[7];
      int n = 0;
      for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next(), ++n) {
        if (n == 7) fail(source, ln, what() + " has more than 7 values (expected x y z [w] [r g b])");
        if (!io_detail::parse_double(tok, values[n])) fail(source, ln, "bad number " + quote(tok) + " in " + what());
      }
      if (n != 3 && n != 4 && n != 6 && n != 7)
        fail(source, ln, what() + " has " + std::to_string(n) + " values (expected x y z [w] [r g b])");
      if (soup.positions.size() == std::size_t(std::numeric_limits<Index>::max()))
        fail(source, ln, "too many vertices");
      const Vec3 p(values[0], values[1], values[2]);
      io_detail::check_finite(p, source, ln, "vertex", vertex);
      soup.positions.push_back(p);
    } else if (keyword == "f") {
      const long long polygon = soup.polygon_count;
      const long long nv = static_cast<long long>(soup.positions.size());
      corners.clear();
      Corner c;
      for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next()) {
        if (!parse_corner(tok, c))
          fail(source, ln, "bad vertex reference " + quote(tok) + " in face " + std::to_string(polygon));
        long long v = c.v;
        if (v == 0)
          fail(source, ln, "face " + std::to_string(polygon) + ": vertex index 0 is invalid (OBJ indices start at 1)");
        if (v < 0) {
          if (nv + v < 0)
            fail(source, ln,
                 "face " + std::to_string(polygon) + " uses vertex index " + std::to_string(v) + ", but only " +
                     std::to_string(nv) + " vertices are defined before it");
          v = nv + v;
        } else {
          // Checked against the final vertex count by finish(); only the narrowing is checked here.
          if (v > std::numeric_limits<Index>::max()) fail(source, ln, io_detail::index_out_of_range(polygon, v, nv));
          v = v - 1;
        }
        if (c.t != 0) texcoords.use(c.t, polygon, source, ln);
        if (c.n != 0) normals.use(c.n, polygon, source, ln);
        corners.push_back(static_cast<Index>(v));
      }
      if (corners.size() < 3)
        fail(source, ln,
             "face " + std::to_string(polygon) + " has " + std::to_string(corners.size()) +
                 (corners.size() == 1 ? " vertex" : " vertices") + " (at least 3 needed)");
      builder.add_polygon(corners.data(), corners.size(), ln);
    } else if (keyword == "vt") {
      count_numbers(tokens, source, ln, "texture coordinate", texcoords.count++, 1, 3);
    } else if (keyword == "vn") {
      count_numbers(tokens, source, ln, "normal", normals.count++, 3, 3);
    } else if (keyword == "vp") {
      count_numbers(tokens, source, ln, "parameter-space vertex", parameter_vertices++, 1, 3);
    } else if (!is_ignored_statement(keyword)) {
      fail(source, ln, "unknown OBJ statement " + quote(keyword));
    }
  }
  if (!any_statement) fail(source, 0, "no vertices or faces (only comments and blank lines)");
  texcoords.check(source);
  normals.check(source);
  return builder.finish(1);
}

}  // namespace erlangen
