// Helpers every reader uses to fill a PolygonSoup the same way: fan triangulation with one
// warning per file, finite coordinates, and vertex indices checked once all vertices are known.
#pragma once

#include "text_scanner.hpp"

#include "erlangen/mesh/polygon_soup.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace erlangen::io_detail {

inline std::string nonfinite_name(double x) {
  if (std::isnan(x)) return "nan";
  return x > 0 ? "inf" : "-inf";
}

// Throws when a coordinate is NaN or infinite; `kind` and `index` name the element ("vertex 7").
// The name is only built on failure: this runs once per vertex.
inline void check_finite(const Vec3& p, const std::string& source, long line, const char* kind, long long index) {
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(p[k]))
      fail(source, line,
           std::string(kind) + " " + std::to_string(index) + " has a non-finite coordinate (" + nonfinite_name(p[k]) +
               ")");
}

// "face 4 uses vertex index 99, but only 12 vertices are defined"; `index` as written in the file.
inline std::string index_out_of_range(long long polygon, long long index, long long vertex_count) {
  return "face " + std::to_string(polygon) + " uses vertex index " + std::to_string(index) + ", but only " +
         std::to_string(vertex_count) + (vertex_count == 1 ? " vertex is" : " vertices are") + " defined";
}

// "vertices", "faces", else "'name' elements": for "file ends after 3 of 8 vertices".
inline std::string plural(const std::string& element) {
  if (element == "vertex") return "vertices";
  if (element == "face") return "faces";
  return "'" + element + "' elements";
}

class SoupBuilder {
 public:
  explicit SoupBuilder(const std::string& source) { soup_.source = source; }

  PolygonSoup& soup() { return soup_; }

  void reserve(std::size_t vertices, std::size_t polygons) {
    soup_.positions.reserve(vertices);
    soup_.triangles.reserve(polygons);
    soup_.triangle_polygon.reserve(polygons);
    soup_.triangle_line.reserve(polygons);
  }

  // Adds one polygon of n >= 3 corners (0-based indices, not yet range-checked), fanned around
  // its first corner; `line` is 0 for binary files.
  void add_polygon(const Index* corners, std::size_t n, long line) {
    if (soup_.polygon_count == std::numeric_limits<Index>::max()) fail(soup_.source, line, "too many faces");
    const Index polygon = soup_.polygon_count++;
    if (n > 3) ++fanned_;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      soup_.triangles.push_back({corners[0], corners[k], corners[k + 1]});
      soup_.triangle_polygon.push_back(polygon);
      soup_.triangle_line.push_back(line);
    }
  }

  // Checks every index against the vertex count and adds the triangulation warning. `base` is
  // added to indices in messages so they read as in the file (1 for OBJ, 0 otherwise).
  PolygonSoup finish(int base) {
    const long long nv = static_cast<long long>(soup_.positions.size());
    for (std::size_t t = 0; t < soup_.triangles.size(); ++t) {
      for (Index v : soup_.triangles[t]) {
        if (v >= 0 && v < nv) continue;
        fail(soup_.source, soup_.triangle_line[t],
             index_out_of_range(soup_.triangle_polygon[t], static_cast<long long>(v) + base, nv));
      }
    }
    if (fanned_ > 0)
      soup_.warnings.push_back(
          location_prefix(soup_.source) + std::to_string(fanned_) +
          (fanned_ == 1 ? " polygon with more than 3 sides was" : " polygons with more than 3 sides were") +
          " fan-triangulated");
    return std::move(soup_);
  }

 private:
  PolygonSoup soup_;
  long long fanned_ = 0;
};

}  // namespace erlangen::io_detail
