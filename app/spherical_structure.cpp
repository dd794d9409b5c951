#include "spherical_structure.hpp"

#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/core/error.hpp"
#include "erlangen/flow/spherical_uniformization.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/render/surface_figure.hpp"
#include "erlangen/structure/projective_cube_atlas.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <future>
#include <numeric>
#include <tuple>

namespace erlangen::cli {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

nlohmann::json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

render::Rgb lighter(render::Rgb c) {
  for (auto& channel : c) channel = std::uint8_t((int(channel) + 255) / 2);
  return c;
}

// The outlines of the regions of equally coloured front faces (`colour_class` per face, -1 for
// faces not drawn), as projected polygons, each with its class. Each boundary halfedge (its face
// in the region, its twin's face not) is followed to the next one around its head, which makes
// closed loops with the region on their left; loops of negative area are the holes. The front of
// an image inscribed in the sphere projects one-to-one to the screen, so the regions tile the
// visible disk and a region inside another's hole has the smaller outline: painting the outer
// outlines largest first gives every pixel the colour of the face over it.
std::vector<std::pair<int, render::Polygon>> region_outlines(const HalfedgeMesh& mesh, const std::vector<int>& colour_class,
                                                             const std::function<render::Vec2(Index)>& screen) {
  auto on_boundary = [&](Index h) {
    const int c = colour_class[std::size_t(mesh.face(h))];
    return c >= 0 && colour_class[std::size_t(mesh.face(HalfedgeMesh::twin(h)))] != c;
  };
  std::vector<char> used(std::size_t(mesh.halfedge_count()), 0);
  std::vector<std::tuple<double, int, render::Polygon>> outer;
  for (Index h0 = 0; h0 < mesh.halfedge_count(); ++h0) {
    if (used[std::size_t(h0)] || !on_boundary(h0)) continue;
    render::Polygon loop;
    double twice_area = 0;
    Index h = h0;
    do {
      used[std::size_t(h)] = 1;
      loop.points.push_back(screen(mesh.tail(h)));
      Index next = mesh.next(h);  // the region's halfedges out of head(h), turning until one leaves it
      while (!on_boundary(next)) next = mesh.next(HalfedgeMesh::twin(next));
      h = next;
    } while (h != h0);
    for (std::size_t i = 0; i < loop.points.size(); ++i) {
      const render::Vec2 &p = loop.points[i], &q = loop.points[(i + 1) % loop.points.size()];
      twice_area += p.x() * q.y() - p.y() * q.x();
    }
    if (twice_area > 0) outer.emplace_back(twice_area, colour_class[std::size_t(mesh.face(h0))], std::move(loop));
  }
  std::sort(outer.begin(), outer.end(), [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  std::vector<std::pair<int, render::Polygon>> result;
  for (auto& [area, c, loop] : outer) result.emplace_back(c, std::move(loop));
  return result;
}

// Orthographic view from direction `toward_viewer`; faces turned away are culled and the rest
// drawn far to near (painter's order), coloured by chart; a doubled surface's mirror half
// (`mirror_face`, empty when not doubled) is drawn lighter and its boundary curves black. Large
// meshes are drawn as the outlines of their colour regions (region_outlines).
render::Scene sphere_figure(const HalfedgeMesh& mesh, const std::vector<Vec3>& x, const ProjectiveCubeAtlas& atlas,
                            const std::vector<char>& mirror_face, const std::vector<std::vector<Index>>& curves) {
  const Vec3 d = Vec3(1.0, 0.8, 0.6).normalized();
  const Vec3 right = Vec3::UnitZ().cross(d).normalized();
  const Vec3 up = d.cross(right);
  auto project = [&](const Vec3& p) { return render::Vec2(right.dot(p), up.dot(p)); };
  render::Scene scene;
  scene.view = {-1.2, -1.25, 1.2, 1.35};
  scene.width = 900;
  scene.height = 975;
  std::vector<std::pair<double, Index>> visible;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    const Vec3 normal = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
    if (normal.dot(d) <= 0) continue;
    visible.emplace_back(d.dot(x[t[0]] + x[t[1]] + x[t[2]]), f);
  }
  // A face's colour class: its chart, and whether it is on the mirror half (drawn lighter).
  auto colour_class = [&](Index f) { return 2 * atlas.face_chart[f] + (!mirror_face.empty() && mirror_face[f] ? 1 : 0); };
  auto colour_of = [](int c) {
    const render::Rgb colour = render::categorical_color(c / 2);
    return c % 2 ? lighter(colour) : colour;
  };
  auto filled = [](render::Polygon& polygon, render::Rgb colour) {
    polygon.style.filled = true;
    polygon.style.fill = colour;
    polygon.style.stroke = colour;  // closes the anti-aliasing seams between neighbours
    polygon.style.stroke_width = 0.4;
  };
  // Above as many front faces as the surface figure draws one by one (its options' default
  // max_vector_faces), each colour region is drawn as one polygon instead of one polygon per
  // face: at 1M faces the faces are ~2 pixels wide and 500k polygons made a 59 MB SVG.
  if (visible.size() > std::size_t(render::SurfaceFigureOptions{}.max_vector_faces)) {
    std::vector<int> face_class(std::size_t(mesh.face_count()), -1);
    for (const auto& [depth, f] : visible) face_class[std::size_t(f)] = colour_class(f);
    for (auto& [c, outline] : region_outlines(mesh, face_class, [&](Index v) -> render::Vec2 { return project(x[v]); })) {
      filled(outline, colour_of(c));
      scene.items.push_back(std::move(outline));
    }
  } else {
    std::sort(visible.begin(), visible.end());
    for (const auto& [depth, f] : visible) {
      render::Polygon face;
      for (Index v : mesh.face_vertices(f)) face.points.push_back(project(x[v]));
      filled(face, colour_of(colour_class(f)));
      scene.items.push_back(face);
    }
  }
  for (const std::vector<Index>& curve : curves)
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const Vec3& a = x[curve[i]];
      const Vec3& b = x[curve[(i + 1) % curve.size()]];
      if (a.dot(d) <= 0 || b.dot(d) <= 0) continue;
      render::Polyline segment;
      segment.points = {project(a), project(b)};
      segment.style.stroke_width = 2.5;
      scene.items.push_back(segment);
    }
  render::Circle rim;
  rim.radius = 1.0;
  rim.style.stroke_width = 1.5;
  scene.items.push_back(rim);
  render::Text title;
  title.position = {-1.18, 1.27};
  title.text = "Spherical image, six projective charts (central projection onto the cube's faces)";
  title.size = 17;
  scene.items.push_back(title);
  for (int k = 0; k < 6; ++k) {
    render::Text label;
    label.position = {-1.18 + 0.4 * k, 1.17};
    label.text = "chart " + atlas.charts[k].name;
    label.size = 16;
    label.bold = true;
    label.color = render::categorical_color(k);
    scene.items.push_back(label);
  }
  if (!mirror_face.empty()) {
    render::Text note;
    note.position = {-1.18, -1.2};
    note.text = "saturated: the original surface; light: its mirror copy; black: the boundary";
    note.size = 15;
    scene.items.push_back(note);
  }
  return scene;
}

}  // namespace

int run_spherical_structure(const SurfaceWithMetric& input, const SurfaceInput& source, const FlowFlags& flags, const SphereFlags& sphere,
                            const std::filesystem::path& out, const GlobalOptions& global, nlohmann::json seconds,
                            Clock::time_point start) {
  auto progress = [&](const std::string& stage) {
    if (!global.quiet) std::fprintf(stderr, "structure: %s\n", stage.c_str());
  };
  const HalfedgeMesh& surface = input.surface.mesh;
  const bool doubled = surface.boundary_loop_count() > 0;
  HalfedgeMesh closed = surface;
  EdgeData<double> lengths = input.lengths;
  std::optional<DoubleCover> dc;
  SphericalUniformizationOptions options;
  if (sphere.always_quad) options.quad_precision = SphereQuadPrecision::Always;
  options.flow = flow_options(flags, global);
  // --scheme chooses the flip policy; without it the fixed triangulation is tried first.
  if (flags.scheme_given) {
    if (flags.scheme == "circle-packing")
      throw TopologyError(location_prefix(source.mesh_path) + "--scheme circle-packing: genus 0 is mapped to the sphere by vertex scaling only; use "
                       "vertex-scaling (flips) or vertex-scaling-fixed, or leave --scheme out");
    options.flips = flags.scheme == "vertex-scaling" ? SphereFlipPolicy::Always : SphereFlipPolicy::Never;
  }
  if (doubled) {
    dc = double_cover(surface);
    closed = dc->mesh;
    lengths = EdgeData<double>(closed);
    for (Index e = 0; e < closed.edge_count(); ++e) lengths[e] = input.lengths[dc->original_edge[e]];
    // A boundary vertex as the puncture keeps the double's mirror symmetry exact (double vertex
    // v is input vertex v, surgery.hpp).
    std::vector<Index> boundary;
    for (Index v = 0; v < surface.vertex_count(); ++v)
      if (surface.is_boundary_vertex(v)) boundary.push_back(v);
    options.puncture_vertex = choose_puncture_vertex(closed, lengths, boundary);
  }

  if (sphere.puncture_vertex) {
    // A vertex of the file; the double's vertex v is the surface's vertex v (surgery.hpp).
    const auto& file_vertex = input.surface.input_vertex;
    const auto found = std::find(file_vertex.begin(), file_vertex.end(), Index(*sphere.puncture_vertex));
    if (found == file_vertex.end())
      throw InputError(location_prefix(source.mesh_path) + "--puncture-vertex " + std::to_string(*sphere.puncture_vertex) +
                       " is not a vertex of the surface (it has " + std::to_string(surface.vertex_count()) + " vertices)");
    options.puncture_vertex = Index(found - file_vertex.begin());
  }

  if (flags.lengths_path.empty()) {
    options.positions.resize(closed.vertex_count());
    for (Index v = 0; v < closed.vertex_count(); ++v)
      options.positions[v] = input.surface.positions[doubled ? dc->original_vertex[v] : v];
  }
  progress("conformal map to the sphere");
  Clock::time_point t = Clock::now();
  const SphericalUniformization map = uniformize_sphere(closed, lengths, options);
  end_progress(global);
  seconds["spherical_map"] = since(t);
  seconds["spherical_map_quad"] = map.quad_seconds;
  if (!map.converged())
    throw SolverError(location_prefix(source.mesh_path) + "the map to the sphere failed: " + map.reason);

  // After flips whose straight drawing folds, the atlas and the figure run on the common
  // refinement, where every input edge is drawn along its true curve (SphereRefinement); its
  // first vertices are the input's, so the boundary curves below keep their indices.
  const SphereRefinement* refinement = map.refinement_used ? &*map.refinement : nullptr;
  const HalfedgeMesh& drawn = refinement ? refinement->mesh : closed;
  const std::vector<Vec3>& drawn_positions = refinement ? refinement->positions : map.positions;
  seconds["refinement"] = map.refinement ? nlohmann::json(map.refinement->seconds) : nlohmann::json(nullptr);
  if (map.refinement && !map.refinement_used && !global.quiet)
    std::fprintf(stderr, "warning: %sthe common refinement failed (%s); the input's faces are drawn straight, %lld of them inverted\n",
                 location_prefix(source.mesh_path).c_str(), map.refinement->disk.reason.c_str(),
                 static_cast<long long>(map.straight_inverted_faces));

  progress("projective atlas");
  t = Clock::now();
  const ProjectiveCubeAtlas atlas = projective_cube_atlas(drawn, drawn_positions);
  seconds["atlas"] = since(t);

  // The boundary curves of a doubled surface (as double vertices) and the plane each lies in.
  std::vector<std::vector<Index>> curves;
  nlohmann::json double_json;
  if (doubled) {
    nlohmann::json curves_json = nlohmann::json::array();
    for (Index b = 0; b < surface.boundary_loop_count(); ++b) {
      std::vector<Index> curve;
      const Index first = surface.boundary_loop_halfedge(b);
      Index h = first;
      do {
        curve.push_back(surface.tail(h));
        h = surface.next(h);
      } while (h != first);
      Eigen::Matrix3d moment = Eigen::Matrix3d::Zero();
      for (Index v : curve) moment += map.positions[v] * map.positions[v].transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moment);
      Vec3 normal = eigen.eigenvectors().col(0);
      // Orient the normal towards the original half.
      double side = 0;
      for (Index f = 0; f < dc->original_face_count; ++f)
        for (Index v : closed.face_vertices(f)) side += normal.dot(map.positions[v]);
      if (side < 0) normal = -normal;
      double off_plane = 0;
      for (Index v : curve) off_plane = std::max(off_plane, std::abs(normal.dot(map.positions[v])));
      Index faces_on_side = 0;
      for (Index f = 0; f < dc->original_face_count; ++f) {
        const Triangle tri = closed.face_vertices(f);
        faces_on_side += normal.dot(map.positions[tri[0]] + map.positions[tri[1]] + map.positions[tri[2]]) > 0;
      }
      // Mirror symmetry: the reflection in that plane should swap each vertex with its copy.
      const Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity() - 2 * normal * normal.transpose();
      double mirror_error = 0;
      for (Index w = surface.vertex_count(); w < closed.vertex_count(); ++w)
        mirror_error = std::max(mirror_error, (reflection * map.positions[dc->original_vertex[w]] - map.positions[w]).norm());
      curves_json.push_back({{"vertices", curve},
                             {"plane_normal", vec_json(normal)},
                             {"max_distance_from_great_circle", off_plane},
                             {"original_faces_on_normal_side", faces_on_side},
                             {"max_mirror_symmetry_error", mirror_error}});
      curves.push_back(std::move(curve));
    }
    double_json = {{"genus", 0},
                   {"vertices", closed.vertex_count()},
                   {"faces", closed.face_count()},
                   {"original_faces", dc->original_face_count},
                   {"original_face_range", {0, dc->original_face_count}},
                   {"boundary_curves", curves_json}};
  }

  progress("figures");
  t = Clock::now();
  nlohmann::json files = nlohmann::json::array();
  std::vector<char> mirror_face;
  if (doubled)
    for (Index f = 0; f < drawn.face_count(); ++f)
      mirror_face.push_back((refinement ? refinement->input_face[f] : f) >= dc->original_face_count);
  // The OBJ is written in a second thread beside the figure (at 1M faces each takes seconds,
  // mostly formatting numbers); get() rethrows a failed write.
  std::future<void> sphere_obj = std::async(std::launch::async, [&] {
    write_obj((out / "sphere.obj").string(), map.positions, closed.triangles());
  });
  const render::Scene figure = sphere_figure(drawn, drawn_positions, atlas, mirror_face, curves);
  render::write_svg(figure, (out / "sphere.svg").string());
  render::write_png(figure, (out / "sphere.png").string());
  sphere_obj.get();
  files.push_back("sphere.svg");
  files.push_back("sphere.png");
  files.push_back("sphere.obj");
  if (refinement) {
    // As at genus >= 1 (cli_support.hpp), with the sphere's positions; the star of the puncture
    // is in no T' face of the disk: -1.
    write_obj((out / "common_refinement.obj").string(), refinement->positions, refinement->mesh.triangles());
    PiecewiseFile faces((out / "common_refinement_faces.txt").string());
    faces.text += "# per face of common_refinement.obj: the input face (of the closed mesh the flow ran on) and the final "
                  "triangulation's face of the punctured disk it lies in (-1: the puncture's star)\n";
    for (Index f = 0; f < refinement->mesh.face_count(); ++f) {
      const Index final_face = refinement->final_face[f] == kInvalidIndex ? -1 : refinement->final_face[f];
      faces.text += std::to_string(refinement->input_face[f]) + ' ' + std::to_string(final_face) + '\n';
      faces.flush_when_full();
    }
    faces.close();
    files.push_back("common_refinement.obj");
    files.push_back("common_refinement_faces.txt");
  }
  seconds["figures"] = since(t);

  nlohmann::json j;
  j["topology"] = {{"vertices", surface.vertex_count()},
                   {"faces", surface.face_count()},
                   {"genus", 0},
                   {"boundary_loops", surface.boundary_loop_count()},
                   {"doubled", doubled}};
  j["geometry"] = "spherical";
  nlohmann::json flow = flow_summary_json(map.flow);
  flow.erase("history");
  flow["scheme"] = conformal_scheme_name(map.delaunay_flips ? ConformalScheme::VertexScaling : ConformalScheme::VertexScalingFixed);
  flow["flip_policy"] = sphere_flip_policy_name(options.flips);
  flow["fixed_flow_failure"] = map.fixed_flow_failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(map.fixed_flow_failure);
  flow["tolerance"] = flags.tolerance;
  flow["metric_source"] = flags.lengths_path.empty() ? "positions" : "lengths";
  flow["puncture_vertex"] = map.puncture_vertex;
  flow["puncture_attempts"] = map.puncture_attempts;
  flow["earlier_punctures_failure"] =
      map.earlier_punctures_failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(map.earlier_punctures_failure);
  flow["link_vertices"] = map.link_vertices;
  flow["start_blend"] = map.start_blend;
  flow["quad_polish"] = {{"used", map.quad_precision},
                         {"double_layout_edge_error", map.double_layout_edge_error},
                         {"initial_max_curvature", map.flat_curvature_in_quad},
                         {"max_curvature", map.polished_flat_curvature},
                         {"max_correction", map.quad_polish_correction},
                         {"steps", map.quad_polish_steps}};
  if (map.refinement) {
    nlohmann::json r = common_refinement_json(map.refinement->disk, map.refinement_used);
    // The closed refinement (the disk's and the puncture's star), which the atlas and figure use.
    r["sphere_vertices"] = map.refinement->mesh.vertex_count();
    r["sphere_faces"] = map.refinement->mesh.face_count();
    r["inverted_pieces"] = map.refinement->inverted_pieces;
    r["subdivided_pieces"] = map.refinement->subdivided_pieces;
    r["subdivision_rounds"] = map.refinement->subdivision_rounds;
    r["seconds"] = map.refinement->seconds;
    flow["common_refinement"] = r;
  } else {
    flow["common_refinement"] = nullptr;  // not needed: no flips, or the straight drawing folds nowhere
  }
  j["flow"] = flow;
  j["conformal_map"] = {{"angle_error", {{"mean", map.angle_distortion.mean},
                                         {"max", map.angle_distortion.max},
                                         {"rms", map.angle_distortion.rms}}},
                        {"max_log_cross_ratio_error", map.max_log_cross_ratio_error},
                        {"cross_ratio_edges", map.cross_ratio_edges},
                        {"interior_edges", closed.edge_count()},
                        {"inverted_faces", map.inverted_faces},
                        {"straight_inverted_faces", map.straight_inverted_faces},
                        {"drawn_on", refinement ? "common_refinement" : "input"},
                        {"centroid", vec_json(map.centroid)},
                        {"centroid_norm", map.centroid.norm()},
                        {"centering_iterations", map.centering_iterations},
                        {"max_layout_edge_error", map.max_layout_edge_error}};
  nlohmann::json charts = nlohmann::json::array();
  for (const CubeChart& chart : atlas.charts)
    charts.push_back({{"name", chart.name},
                      {"axis", vec_json(chart.axis)},
                      {"projection", matrix_json(chart.projection)},
                      {"faces", chart.faces.size()},
                      {"vertices", chart.vertex_count},
                      {"flipped_faces", chart.flipped_faces}});
  nlohmann::json transitions = nlohmann::json::array();
  for (const ChartTransition& transition : atlas.transitions)
    transitions.push_back({{"from", atlas.charts[transition.from].name},
                           {"to", atlas.charts[transition.to].name},
                           {"matrix", matrix_json(transition.matrix)},
                           {"shared_vertices", transition.shared_vertices},
                           {"max_residual", transition.max_residual}});
  j["atlas"] = {{"kind", "projective_cube"},
                {"surface", refinement ? "common_refinement" : "input"},
                {"charts", charts},
                {"transitions", transitions},
                {"max_transition_residual", atlas.max_transition_residual}};
  if (doubled) j["double"] = double_json;
  files.push_back("structure.json");
  j["files"] = files;
  seconds["total"] = since(start);
  j["seconds"] = seconds;
  write_text_file((out / "structure.json").string(), j.dump(2) + "\n");
  if (!global.quiet)
    std::printf("%s: genus 0%s, spherical, %lld flips, %lld inverted faces%s, angle error mean %.3g max %.3g rad, cross-ratio error %.2g, atlas residual %.2g, %.2f s\n",
                out.string().c_str(), doubled ? " (double)" : "", static_cast<long long>(map.flow.flips), static_cast<long long>(map.inverted_faces),
                refinement ? " (common refinement)" : "", map.angle_distortion.mean,
                map.angle_distortion.max, map.max_log_cross_ratio_error, atlas.max_transition_residual, since(start));
  return 0;
}

}  // namespace erlangen::cli
