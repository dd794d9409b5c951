#include "erlangen/mesh/polygon_soup.hpp"

namespace erlangen {

std::string PolygonSoup::describe_triangle(Index t) const {
  const Index polygon = t < Index(triangle_polygon.size()) ? triangle_polygon[t] : t;
  std::string s = "face " + std::to_string(polygon);
  if (t < Index(triangle_line.size()) && triangle_line[t] > 0) s += " (line " + std::to_string(triangle_line[t]) + ")";
  return s;
}

}  // namespace erlangen
