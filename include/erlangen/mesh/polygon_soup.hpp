// The raw content of a mesh file: positions and triangles exactly as read, before any check of
// topology. Readers produce it; `build_surface` (surface_builder.hpp) turns it into a HalfedgeMesh
// or says precisely why it cannot.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace erlangen {

using Index = std::int32_t;
inline constexpr Index kInvalidIndex = -1;
using Vec3 = Eigen::Vector3d;
using Triangle = std::array<Index, 3>;

struct PolygonSoup {
  std::string source;               // file name, for messages
  std::vector<Vec3> positions;      // #V, every vertex of the file (referenced or not)
  std::vector<Triangle> triangles;  // #T, 0-based vertex indices; polygons fan-triangulated
  // Per triangle: the 0-based index of the polygon it came from in the file, and the 1-based line
  // of that polygon in a text file (0 for binary files). Used to name faces in messages.
  std::vector<Index> triangle_polygon;
  std::vector<long> triangle_line;
  Index polygon_count = 0;  // faces as stored in the file
  std::vector<std::string> warnings;

  // "face 12 (line 40)" or "face 12" when the line is unknown; names a triangle in messages by the
  // file's own polygon numbering.
  std::string describe_triangle(Index t) const;
};

}  // namespace erlangen
