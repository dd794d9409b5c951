// Object File Format: "OFF", the counts "V F [E]", V vertex lines, F face lines "n i0 .. in-1".
// The C/N/ST prefixed variants are read too; their extra vertex values (colours, normals,
// texture coordinates) are checked as numbers and dropped.
#include "soup_builder.hpp"
#include "text_scanner.hpp"

#include "erlangen/io/read_mesh.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace erlangen {
namespace {

using io_detail::fail;
using io_detail::quote;

// True for "OFF" with an optional prefix made of the letters S, T, C and N (e.g. "COFF", "STOFF").
bool is_off_keyword(std::string_view k, bool& has_extra_vertex_values) {
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF") return false;
  const std::string_view prefix = k.substr(0, k.size() - 3);
  for (char c : prefix)
    if (c != 'S' && c != 'T' && c != 'C' && c != 'N') return false;
  has_extra_vertex_values = !prefix.empty();
  return true;
}

// Next line with content, comments removed; false at the end of the file.
bool next_content_line(io_detail::LineScanner& lines, std::string_view& line) {
  while (lines.next(line)) {
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (!io_detail::Tokens(line).at_end()) return true;
  }
  return false;
}

}  // namespace

PolygonSoup read_off(std::string_view text, const std::string& source) {
  if (text.empty()) fail(source, 0, "file is empty");
  io_detail::LineScanner lines(text, source);
  std::string_view line;

  if (!next_content_line(lines, line)) fail(source, 0, "no OFF header (only comments and blank lines)");
  io_detail::Tokens header(line);
  const std::string_view keyword = header.next();
  bool extra_vertex_values = false;
  if (!is_off_keyword(keyword, extra_vertex_values))
    fail(source, lines.line_number(), "not an OFF file: header is " + quote(keyword));

  // The counts follow on the header line or on the next line with content.
  std::string_view counts_text = header.rest();
  long counts_line = lines.line_number();
  if (counts_text.empty()) {
    if (!next_content_line(lines, line)) fail(source, 0, "file ends before the element counts (truncated?)");
    counts_text = io_detail::Tokens(line).rest();
    counts_line = lines.line_number();
  }
  long long counts[3] = {0, 0, 0};
  {
    io_detail::Tokens tokens(counts_text);
    int n = 0;
    bool ok = true;
    for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next(), ++n)
      if (n >= 3 || !io_detail::parse_integer(tok, counts[n]) || counts[n] < 0) ok = false;
    if (!ok || n < 2 || counts[0] > std::numeric_limits<Index>::max() || counts[1] > std::numeric_limits<Index>::max())
      fail(source, counts_line, "bad element counts " + quote(counts_text) + " (expected 'vertices faces edges')");
  }
  const long long nv = counts[0], nf = counts[1];

  io_detail::SoupBuilder builder(source);
  PolygonSoup& soup = builder.soup();
  // Do not trust huge counts for the allocation; a truncated file must fail, not exhaust memory.
  const std::size_t cap = text.size() / 4;
  builder.reserve(std::min<std::size_t>(nv, cap), std::min<std::size_t>(nf, cap));

  for (long long i = 0; i < nv; ++i) {
    if (!next_content_line(lines, line))
      fail(source, 0, "file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices (truncated?)");
    const long ln = lines.line_number();
    io_detail::Tokens tokens(line);
    double xyz[3];
    int n = 0;
    for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next(), ++n) {
      double value;
      if (!io_detail::parse_double(tok, value))
        fail(source, ln, "bad number " + quote(tok) + " in vertex " + std::to_string(i));
      if (n < 3) xyz[n] = value;
    }
    if (n < 3 || (n > 3 && !extra_vertex_values))
      fail(source, ln, "vertex " + std::to_string(i) + " has " + std::to_string(n) + " values (expected 3)");
    const Vec3 p(xyz[0], xyz[1], xyz[2]);
    io_detail::check_finite(p, source, ln, "vertex", i);
    soup.positions.push_back(p);
  }

  std::vector<Index> corners;
  for (long long f = 0; f < nf; ++f) {
    if (!next_content_line(lines, line))
      fail(source, 0, "file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated?)");
    const long ln = lines.line_number();
    io_detail::Tokens tokens(line);
    long long size = 0;
    const std::string_view size_token = tokens.next();
    if (!io_detail::parse_integer(size_token, size))
      fail(source, ln, "bad vertex count " + quote(size_token) + " in face " + std::to_string(f));
    if (size < 3)
      fail(source, ln,
           "face " + std::to_string(f) + " has " + std::to_string(size) + (size == 1 ? " vertex" : " vertices") +
               " (at least 3 needed)");
    corners.clear();
    for (long long k = 0; k < size; ++k) {
      const std::string_view tok = tokens.next();
      if (tok.empty())
        fail(source, ln,
             "face " + std::to_string(f) + " lists " + std::to_string(k) + " of its " + std::to_string(size) +
                 " vertices");
      long long v;
      if (!io_detail::parse_integer(tok, v))
        fail(source, ln, "bad vertex index " + quote(tok) + " in face " + std::to_string(f));
      if (v < 0 || v >= nv) fail(source, ln, io_detail::index_out_of_range(f, v, nv));
      corners.push_back(static_cast<Index>(v));
    }
    // OFF allows a colour after the indices: up to four numbers.
    int extra = 0;
    for (std::string_view tok = tokens.next(); !tok.empty(); tok = tokens.next(), ++extra) {
      double value;
      if (extra == 4 || !io_detail::parse_double(tok, value))
        fail(source, ln,
             "face " + std::to_string(f) + " has unexpected values after its " + std::to_string(size) +
                 " vertex indices, starting at " + quote(tok));
    }
    builder.add_polygon(corners.data(), corners.size(), ln);
  }

  if (next_content_line(lines, line)) {
    const long first = lines.line_number();
    long extra = 1;
    while (next_content_line(lines, line)) ++extra;
    fail(source, first,
         std::to_string(extra) + (extra == 1 ? " more line" : " more lines") +
             (nf > 0 ? " after the last face" : " after the last vertex"));
  }
  return builder.finish(0);
}

}  // namespace erlangen
