#include "erlangen/io/mesh_report_json.hpp"

namespace erlangen {

nlohmann::json mesh_report_json(const MeshReport& r, const std::string& source) {
  nlohmann::json j;
  j["source"] = source;
  j["vertices"] = r.vertices;
  j["referenced_vertices"] = r.referenced_vertices;
  j["edges"] = r.edges;
  j["faces"] = r.faces;
  j["polygons"] = r.polygons;
  j["components"] = r.components();
  j["component_faces"] = r.component_faces;
  j["boundary_loops"] = r.boundary_loop_lengths.size();
  j["boundary_loop_lengths"] = r.boundary_loop_lengths;
  j["boundary_loop_edges"] = r.boundary_loop_edges;
  j["euler_characteristic"] = r.euler_characteristic;
  if (auto g = r.genus()) j["genus"] = *g;
  else j["genus"] = nullptr;
  j["component_genus"] = r.component_genus;
  j["orientable"] = r.orientable;
  j["consistently_oriented"] = r.consistently_oriented;
  j["manifold"] = r.manifold;
  j["non_manifold_edges"] = r.non_manifold_edges;
  j["non_manifold_vertices"] = r.non_manifold_vertices;
  j["duplicate_faces"] = r.duplicate_faces;
  j["degenerate_faces"] = {{"repeated_index", r.repeated_index_faces}, {"zero_area", r.zero_area_faces}};
  j["min_angle_degrees"] = r.min_angle_degrees;
  j["max_angle_degrees"] = r.max_angle_degrees;
  j["bounding_box"] = {{"min", {r.bbox_min.x(), r.bbox_min.y(), r.bbox_min.z()}},
                       {"max", {r.bbox_max.x(), r.bbox_max.y(), r.bbox_max.z()}}};
  return j;
}

}  // namespace erlangen
