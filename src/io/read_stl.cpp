// STL, ascii and binary. STL stores every facet with its own three corners, so corners are welded
// into shared vertices when their coordinates are bitwise equal: no tolerance, nothing guessed.
#include "soup_builder.hpp"
#include "text_scanner.hpp"

#include "erlangen/io/read_mesh.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace erlangen {
namespace {

using io_detail::fail;
using io_detail::quote;

struct BitsKey {
  std::uint64_t x, y, z;
  bool operator==(const BitsKey&) const = default;
};

struct BitsHash {
  std::size_t operator()(const BitsKey& k) const {
    // splitmix-style mixing: coordinates of neighbouring vertices differ only in low bits.
    auto mix = [](std::uint64_t h) {
      h ^= h >> 30;
      h *= 0xbf58476d1ce4e5b9ULL;
      h ^= h >> 27;
      h *= 0x94d049bb133111ebULL;
      return h ^ (h >> 31);
    };
    return mix(k.x ^ mix(k.y ^ mix(k.z)));
  }
};

// Maps positions to vertex indices, adding each new position to the soup.
class Welder {
 public:
  Welder(PolygonSoup& soup, std::size_t expected) : soup_(soup) { index_.reserve(expected); }

  Index vertex(const Vec3& p) {
    const BitsKey key{std::bit_cast<std::uint64_t>(p.x()), std::bit_cast<std::uint64_t>(p.y()),
                      std::bit_cast<std::uint64_t>(p.z())};
    const auto [it, inserted] = index_.try_emplace(key, Index(soup_.positions.size()));
    if (inserted) soup_.positions.push_back(p);
    return it->second;
  }

 private:
  PolygonSoup& soup_;
  std::unordered_map<BitsKey, Index, BitsHash> index_;
};

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return (x | 0x20) == (y | 0x20); });
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (io_detail::is_space(bytes[i]) || bytes[i] == '\n')) ++i;
  const std::string_view rest = bytes.substr(i);
  return rest.size() >= 5 && iequals(rest.substr(0, 5), "solid") &&
         (rest.size() == 5 || io_detail::is_space(rest[5]) || rest[5] == '\n');
}

std::uint32_t load_u32_le(const char* p) {
  unsigned char b[4];
  std::memcpy(b, p, 4);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
}

float load_f32_le(const char* p) { return std::bit_cast<float>(load_u32_le(p)); }

PolygonSoup read_binary(std::string_view bytes, const std::string& source) {
  const std::uint64_t n = load_u32_le(bytes.data() + 80);
  const std::uint64_t expected = 84 + 50 * n;
  if (bytes.size() < expected)
    fail(source, 0,
         "file ends in facet " + std::to_string((bytes.size() - 84) / 50) + " of " + std::to_string(n) +
             " (truncated?)");
  if (bytes.size() > expected)
    fail(source, 0,
         std::to_string(bytes.size() - expected) + " bytes of data after the last of " + std::to_string(n) + " facets");
  io_detail::SoupBuilder builder(source);
  builder.reserve(n / 2 + 3, n);
  Welder welder(builder.soup(), n / 2 + 3);
  for (std::uint64_t f = 0; f < n; ++f) {
    const char* p = bytes.data() + 84 + 50 * f + 12;  // past the normal
    Index corners[3];
    for (int c = 0; c < 3; ++c) {
      const Vec3 v(load_f32_le(p + 12 * c), load_f32_le(p + 12 * c + 4), load_f32_le(p + 12 * c + 8));
      io_detail::check_finite(v, source, 0, "facet", static_cast<long long>(f));
      corners[c] = welder.vertex(v);
    }
    builder.add_polygon(corners, 3, 0);
  }
  return builder.finish(0);
}

// The whitespace-separated words of an ascii STL, with their line numbers.
class Words {
 public:
  Words(std::string_view text, const std::string& source) : lines_(text, source), tokens_("") {}

  // The next word, or empty at the end of the file.
  std::string_view next() {
    for (;;) {
      const std::string_view w = tokens_.next();
      if (!w.empty()) return w;
      std::string_view line;
      if (!lines_.next(line)) return {};
      tokens_ = io_detail::Tokens(line);
    }
  }
  long line() const { return lines_.line_number(); }
  // Drops the rest of the current line (the free-form name after solid and endsolid).
  void skip_rest_of_line() { tokens_ = io_detail::Tokens(""); }

 private:
  io_detail::LineScanner lines_;
  io_detail::Tokens tokens_;
};

PolygonSoup read_ascii(std::string_view text, const std::string& source) {
  io_detail::SoupBuilder builder(source);
  builder.reserve(text.size() / 500, text.size() / 250);
  Welder welder(builder.soup(), text.size() / 500);
  Words words(text, source);
  std::vector<Index> corners;
  long long facet = 0;

  auto expect = [&](std::string_view want, const std::string& context) {
    const std::string_view w = words.next();
    if (w.empty()) fail(source, 0, "file ends " + context + " (truncated?)");
    if (!iequals(w, want))
      fail(source, words.line(), "expected '" + std::string(want) + "' " + context + ", found " + quote(w));
  };
  auto number = [&](const std::string& context) {
    const std::string_view w = words.next();
    if (w.empty()) fail(source, 0, "file ends " + context + " (truncated?)");
    double x;
    if (!io_detail::parse_double(w, x)) fail(source, words.line(), "bad number " + quote(w) + " " + context);
    return x;
  };

  std::string_view w = words.next();
  if (!iequals(w, "solid")) fail(source, words.line(), "not an ascii STL file: expected 'solid', found " + quote(w));
  words.skip_rest_of_line();
  // Several solids may follow each other; facets are only allowed inside one.
  bool in_solid = true;
  for (;;) {
    w = words.next();
    if (w.empty()) {
      if (in_solid) fail(source, 0, "file ends before 'endsolid' (truncated?)");
      break;
    }
    if (!in_solid) {
      if (!iequals(w, "solid")) fail(source, words.line(), "expected 'solid' after 'endsolid', found " + quote(w));
      words.skip_rest_of_line();
      in_solid = true;
      continue;
    }
    if (iequals(w, "endsolid")) {
      words.skip_rest_of_line();
      in_solid = false;
      continue;
    }
    if (!iequals(w, "facet")) fail(source, words.line(), "expected 'facet' or 'endsolid', found " + quote(w));
    const long facet_line = words.line();
    const std::string in_facet = "in facet " + std::to_string(facet);  // short: fits SSO
    expect("normal", in_facet);
    for (int k = 0; k < 3; ++k) number("in the normal of facet " + std::to_string(facet));
    expect("outer", in_facet);
    expect("loop", in_facet);
    corners.clear();
    for (;;) {
      const std::string_view v = words.next();
      if (v.empty()) fail(source, 0, "file ends " + in_facet + " (truncated?)");
      if (iequals(v, "endloop")) break;
      if (!iequals(v, "vertex"))
        fail(source, words.line(), "expected 'vertex' or 'endloop' " + in_facet + ", found " + quote(v));
      const long vertex_line = words.line();
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = number(in_facet);
      io_detail::check_finite(p, source, vertex_line, "facet", facet);
      corners.push_back(welder.vertex(p));
    }
    if (corners.size() < 3)
      fail(source, facet_line,
           "facet " + std::to_string(facet) + " has " + std::to_string(corners.size()) +
               (corners.size() == 1 ? " vertex" : " vertices") + " (at least 3 needed)");
    expect("endfacet", in_facet);
    builder.add_polygon(corners.data(), corners.size(), facet_line);
    ++facet;
  }
  return builder.finish(0);
}

}  // namespace

PolygonSoup read_stl(std::string_view bytes, const std::string& source) {
  if (bytes.empty()) fail(source, 0, "file is empty");
  // Binary files may begin with "solid" too, so the exact binary size decides first; a file that
  // starts with "solid" but has NUL bytes early on is a damaged binary file, not text.
  const bool size_matches =
      bytes.size() >= 84 && bytes.size() == 84 + 50 * std::uint64_t(load_u32_le(bytes.data() + 80));
  if (size_matches) return read_binary(bytes, source);
  const bool has_nul = bytes.substr(0, 512).find('\0') != std::string_view::npos;
  if (starts_with_solid(bytes) && !(has_nul && bytes.size() >= 84)) return read_ascii(bytes, source);
  if (bytes.size() < 84)
    fail(source, 0,
         "not an STL file: " + std::to_string(bytes.size()) +
             " bytes are too few for a binary STL header (84) and it does not start with 'solid'");
  return read_binary(bytes, source);
}

}  // namespace erlangen
