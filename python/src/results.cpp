#include "results.hpp"

#include "erlangen/hyperbolic/klein.hpp"
#include "erlangen/structure/structure_maps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace erlangen::python {

using namespace pybind11::literals;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::complex<double> to_complex(const QuadComplex& z) { return {double(z.re), double(z.im)}; }

// A 2 x 2 SU(1,1) matrix [[a, b], [conj b, conj a]] into out[0..3].
void write_su11(std::complex<double>* out, std::complex<double> a, std::complex<double> b) {
  out[0] = a, out[1] = b, out[2] = std::conj(b), out[3] = std::conj(a);
}

// The maps of a structure mesh in the input's numbering: per vertex the input vertex (-1 for a
// vertex a stage added), per face the input face, and per face whether it is on the mirror half.
py::dict mapped(const InputMesh& input, const StructureMeshMap& map) {
  auto vertex = index_array({py::ssize_t(map.vertex.size())});
  for (std::size_t v = 0; v < map.vertex.size(); ++v) vertex.mutable_data()[v] = input_vertex(input, map.vertex[v]);
  auto face = index_array({py::ssize_t(map.face.size())});
  for (std::size_t f = 0; f < map.face.size(); ++f) face.mutable_data()[f] = input_face(input, map.face[f]);
  py::object mirror = py::none();
  if (!map.mirror.empty()) {
    auto m = bool_array({py::ssize_t(map.mirror.size())});
    for (std::size_t f = 0; f < map.mirror.size(); ++f) m.mutable_data()[f] = map.mirror[f] != 0;
    mirror = m;
  }
  return py::dict("input_vertex"_a = vertex, "input_face"_a = face, "mirror"_a = mirror);
}

py::array_t<std::int64_t> faces_array(const HalfedgeMesh& mesh) {
  auto a = index_array({py::ssize_t(mesh.face_count()), 3});
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    for (int k = 0; k < 3; ++k) a.mutable_data()[3 * std::size_t(f) + std::size_t(k)] = t[std::size_t(k)];
  }
  return a;
}

// Per corner of each face of `mesh` (m x 3 x 2): the planar point of its vertex.
template <typename Point>
py::array_t<double> corners_array(const HalfedgeMesh& mesh, const Point& point) {
  auto a = real_array({py::ssize_t(mesh.face_count()), 3, 2});
  double* out = a.mutable_data();
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p = point(t[std::size_t(k)]);
      out[6 * std::size_t(f) + 2 * std::size_t(k)] = p.x();
      out[6 * std::size_t(f) + 2 * std::size_t(k) + 1] = p.y();
    }
  }
  return a;
}

template <typename Point>
py::array_t<double> vertices_array(Index count, const Point& point) {
  auto a = real_array({py::ssize_t(count), 2});
  for (Index v = 0; v < count; ++v) {
    const Eigen::Vector2d p = point(v);
    a.mutable_data()[2 * std::size_t(v)] = p.x(), a.mutable_data()[2 * std::size_t(v) + 1] = p.y();
  }
  return a;
}

// Per face of `faces` (of `mesh`): its corners' positions in the ascending vertex list `vertices`.
py::array_t<std::int64_t> chart_corners(const HalfedgeMesh& mesh, const std::vector<Index>& faces,
                                        const std::vector<Index>& vertices) {
  auto a = index_array({py::ssize_t(faces.size()), 3});
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const Triangle t = mesh.face_vertices(faces[k]);
    for (int c = 0; c < 3; ++c) {
      const auto it = std::lower_bound(vertices.begin(), vertices.end(), t[std::size_t(c)]);
      a.mutable_data()[3 * k + std::size_t(c)] =
          it != vertices.end() && *it == t[std::size_t(c)] ? std::int64_t(it - vertices.begin()) : std::int64_t(-1);
    }
  }
  return a;
}

// Per input vertex: `value(v)` of the surface vertex v that is it; NaN for input vertices the
// surface dropped (unreferenced). Only vertices below `count` (the surface's own, not a double's
// mirror copies) are taken.
template <typename Value>
py::array_t<double> per_input_vertex(const InputMesh& input, Index count, int width, const Value& value) {
  auto a = width == 1 ? real_array({py::ssize_t(input.input_vertices)})
                      : real_array({py::ssize_t(input.input_vertices), width});
  std::fill(a.mutable_data(), a.mutable_data() + a.size(), kNaN);
  const Index n = std::min<Index>(count, input.surface.mesh.vertex_count());
  for (Index v = 0; v < n; ++v) value(v, a.mutable_data() + std::size_t(width) * std::size_t(input_vertex(input, v)));
  return a;
}

py::object basis_record(const StructureResult& r, const CanonicalBasis& basis) {
  const StructureMeshMap map = refined_mesh_map(r.s);
  const std::vector<Vec3> positions = refined_positions(r.s);
  py::list loops;
  for (std::size_t i = 0; i < basis.loops.size(); ++i) {
    const SurfaceLoop& loop = basis.loops[i];
    auto vertices = index_array({py::ssize_t(loop.vertices.size())});
    for (std::size_t k = 0; k < loop.vertices.size(); ++k)
      vertices.mutable_data()[k] = input_vertex(*r.input, map.vertex[std::size_t(loop.vertices[k])]);
    py::object points = py::none();
    if (!positions.empty()) {
      std::vector<Vec3> p;
      for (Index v : loop.vertices) p.push_back(positions[std::size_t(v)]);
      points = points_array(p);
    }
    loops.append(record(py::dict("name"_a = basis.names[i], "vertices"_a = vertices, "points"_a = points,
                                 "length"_a = loop.length, "refined_vertices"_a = index_values(loop.vertices))));
  }
  return record(py::dict("names"_a = basis.names,
                         "base_vertex"_a = input_vertex(*r.input, map.vertex[std::size_t(basis.base_vertex)]),
                         "loops"_a = loops));
}

// The domain's shared part: its faces and the maps back to the input, and its vertices on the input.
py::dict domain_fields(const StructureResult& r, const FundamentalDomain& domain) {
  const StructureMeshMap refined = refined_mesh_map(r.s);
  StructureMeshMap map;
  map.face = refined.face;
  map.mirror = refined.mirror;
  for (Index v : domain.surface_vertex) map.vertex.push_back(refined.vertex[std::size_t(v)]);
  py::dict fields = mapped(*r.input, map);
  fields["faces"] = faces_array(domain.disk);
  const std::vector<Vec3> positions = refined_positions(r.s);
  if (positions.empty()) {
    fields["points"] = py::none();
  } else {
    std::vector<Vec3> points;
    for (Index v : domain.surface_vertex) points.push_back(positions[std::size_t(v)]);
    fields["points"] = points_array(points);
  }
  fields["refined_vertex"] = index_values(domain.surface_vertex);
  fields["boundary"] = index_values(boundary_cycle(domain));
  py::list sides;
  for (const DomainSide& side : domain.sides) {
    std::vector<Index> vertices;
    for (Index h : side.halfedges) vertices.push_back(domain.disk.tail(h));
    if (!side.halfedges.empty()) vertices.push_back(domain.disk.head(side.halfedges.back()));
    sides.append(
        record(py::dict("label"_a = side.label, "partner"_a = side.partner, "vertices"_a = index_values(vertices))));
  }
  fields["sides"] = sides;
  return fields;
}

}  // namespace

std::int64_t input_vertex(const InputMesh& input, Index surface_vertex) {
  if (surface_vertex < 0 || surface_vertex >= Index(input.surface.input_vertex.size())) return -1;
  return input.surface.input_vertex[std::size_t(surface_vertex)];
}

std::int64_t input_face(const InputMesh& input, Index surface_face) {
  if (surface_face < 0 || surface_face >= Index(input.surface.input_triangle.size())) return -1;
  return input.surface.input_triangle[std::size_t(surface_face)];
}

// ---- the metric ----

py::object metric_edges(const MetricResult& m) {
  const HalfedgeMesh& mesh = m.input->surface.mesh;
  auto a = index_array({py::ssize_t(mesh.edge_count()), 2});
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    std::int64_t i = input_vertex(*m.input, mesh.tail(h)), j = input_vertex(*m.input, mesh.head(h));
    if (i > j) std::swap(i, j);
    a.mutable_data()[2 * std::size_t(e)] = i, a.mutable_data()[2 * std::size_t(e) + 1] = j;
  }
  return a;
}

py::object metric_lengths(const MetricResult& m) {
  if (m.u->lengths_on_input.size() != m.input->surface.mesh.edge_count()) return py::none();
  return real_values(m.u->lengths_on_input.values);
}

py::object metric_u(const MetricResult& m) {
  const VertexData<double>& u = m.u->flow.u;
  return per_input_vertex(*m.input, u.size(), 1, [&](Index v, double* out) { *out = u[v]; });
}

py::object metric_history(const MetricResult& m) {
  py::list history;
  for (const FlowIterate& it : m.u->flow.history)
    history.append(py::dict("iteration"_a = it.iteration, "max_curvature_error"_a = it.max_curvature_error,
                            "energy"_a = it.energy, "step"_a = it.step, "seconds"_a = it.seconds));
  return history;
}

// ---- genus >= 2 ----

py::object structure_group(const StructureResult& r) {
  const HyperbolicStructure* h = r.s.hyperbolic();
  if (!h || !r.s.ok()) return py::none();
  const FuchsianGroup& group = h->group;
  const py::ssize_t n = py::ssize_t(group.generators.size());
  auto su11 = complex_array({n, 2, 2});
  auto klein = real_array({n, 3, 3});
  auto traces = real_array({n}), lengths = real_array({n});
  auto rotation = complex_array({n}), z0 = complex_array({n});
  for (py::ssize_t g = 0; g < n; ++g) {
    // As structure.json: from the quadruple-precision matrix.
    const Su11Lift lift = su11_lift(group.quad_generators[std::size_t(g)]);
    write_su11(su11.mutable_data() + 4 * g, lift.a, lift.b);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) klein.mutable_data()[9 * g + 3 * i + j] = group.generators[std::size_t(g)](i, j);
    traces.mutable_data()[g] = lift.trace;
    lengths.mutable_data()[g] = lift.translation_length;
    const std::complex<double> u = lift.a / std::abs(lift.a);
    rotation.mutable_data()[g] = u * u;
    z0.mutable_data()[g] = -lift.b / lift.a;
  }
  return record(py::dict("names"_a = group.names, "su11"_a = su11, "klein"_a = klein, "traces"_a = traces,
                         "translation_lengths"_a = lengths, "rotation"_a = rotation, "z0"_a = z0,
                         "relation_residual"_a = group.relation_residual,
                         "max_side_mismatch"_a = group.max_side_mismatch));
}

py::object structure_basis(const StructureResult& r) {
  if (!r.s.ok()) return py::none();
  const CanonicalBasis* basis = erlangen::structure_basis(r.s);
  return basis ? basis_record(r, *basis) : py::none();
}

py::object structure_domain(const StructureResult& r) {
  if (!r.s.ok()) return py::none();
  if (const HyperbolicStructure* h = r.s.hyperbolic()) {
    const HyperbolicLayout& layout = h->layout;
    py::dict fields = domain_fields(r, h->domain);
    const auto poincare = [&](Index v) {
      return Eigen::Vector2d(layout.poincare[std::size_t(v)].real(), layout.poincare[std::size_t(v)].imag());
    };
    const auto klein = [&](Index v) {
      const HyperboloidPoint& p = layout.hyperboloid[std::size_t(v)];
      return Eigen::Vector2d(p.x() / p.z(), p.y() / p.z());
    };
    fields["poincare"] = corners_array(h->domain.disk, poincare);
    fields["klein"] = corners_array(h->domain.disk, klein);
    fields["vertex_poincare"] = vertices_array(h->domain.disk.vertex_count(), poincare);
    fields["vertex_klein"] = vertices_array(h->domain.disk.vertex_count(), klein);
    return record(fields);
  }
  if (const FlatStructure* f = r.s.flat()) {
    py::dict fields = domain_fields(r, f->domain);
    const auto flat = [&](Index v) { return f->position[std::size_t(v)]; };
    fields["flat"] = corners_array(f->domain.disk, flat);
    fields["vertex_flat"] = vertices_array(f->domain.disk.vertex_count(), flat);
    return record(fields);
  }
  return py::none();
}

py::object structure_atlas(const StructureResult& r) {
  if (!r.s.ok()) return py::none();
  if (const HyperbolicStructure* h = r.s.hyperbolic()) {
    const HyperbolicAtlas& atlas = h->atlas;
    const HalfedgeMesh& refined = h->basis.refined.mesh;
    py::list charts, transitions;
    for (const AtlasChart& c : atlas.charts) {
      auto poincare = real_array({py::ssize_t(c.coordinates.size()), 2});
      auto klein = real_array({py::ssize_t(c.coordinates.size()), 3});
      for (std::size_t k = 0; k < c.coordinates.size(); ++k) {
        const std::complex<double> z = hyperboloid_to_poincare(c.coordinates[k]);
        poincare.mutable_data()[2 * k] = z.real(), poincare.mutable_data()[2 * k + 1] = z.imag();
        const Eigen::Vector3d x = klein_homogeneous(c.coordinates[k]);
        for (int i = 0; i < 3; ++i) klein.mutable_data()[3 * k + std::size_t(i)] = x[i];
      }
      charts.append(record(py::dict("name"_a = c.name, "faces"_a = index_values(c.faces),
                                    "vertices"_a = index_values(c.vertices), "poincare"_a = poincare, "klein"_a = klein,
                                    "corners"_a = chart_corners(refined, c.faces, c.vertices),
                                    "origin"_a = matrix_array(c.origin.cast<double>()), "injective"_a = c.injective,
                                    "seam_mismatch"_a = c.seam_mismatch)));
    }
    for (const AtlasTransition& t : atlas.transitions) {
      const Su11Lift lift = su11_lift(t.quad_map);
      auto su11 = complex_array({2, 2});
      write_su11(su11.mutable_data(), lift.a, lift.b);
      transitions.append(record(py::dict(
          "source"_a = t.from, "target"_a = t.to, "word"_a = word_string(h->group, t.word),
          "klein"_a = matrix_array(t.map), "su11"_a = su11, "shared_faces"_a = t.shared_faces,
          "shared_vertices"_a = t.shared_vertices, "residual"_a = t.residual, "klein_residual"_a = t.klein_residual)));
    }
    return record(py::dict("kind"_a = "hyperbolic", "charts"_a = charts, "transitions"_a = transitions,
                           "covers_every_face"_a = atlas.covers_every_face, "all_injective"_a = atlas.all_injective,
                           "max_transition_residual"_a = atlas.max_transition_residual,
                           "max_klein_transition_residual"_a = atlas.max_klein_transition_residual));
  }
  if (const FlatStructure* f = r.s.flat()) {
    const HalfedgeMesh& refined = f->basis.refined.mesh;
    py::list charts, transitions;
    for (const AffineChart& c : f->atlas.charts) {
      // The chart's vertices in ascending order for the corner table (they are listed as placed).
      std::vector<std::size_t> order(c.vertices.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
      std::sort(order.begin(), order.end(),
                [&](std::size_t a, std::size_t b) { return c.vertices[a] < c.vertices[b]; });
      std::vector<Index> vertices;
      std::vector<Eigen::Vector2d> coordinates;
      for (std::size_t k : order) vertices.push_back(c.vertices[k]), coordinates.push_back(c.coordinates[k]);
      charts.append(
          record(py::dict("name"_a = c.name, "faces"_a = index_values(c.faces), "vertices"_a = index_values(vertices),
                          "flat"_a = points_array(coordinates), "corners"_a = chart_corners(refined, c.faces, vertices),
                          "folded_faces"_a = index_values(c.folded_faces))));
    }
    for (const AffineTransition& t : f->atlas.transitions) {
      auto lattice = index_array({2});
      lattice.mutable_data()[0] = t.lattice[0], lattice.mutable_data()[1] = t.lattice[1];
      transitions.append(record(py::dict("source"_a = t.from, "target"_a = t.to, "lattice"_a = lattice,
                                         "matrix"_a = matrix_array(t.matrix), "shared_vertices"_a = t.shared_vertices,
                                         "residual"_a = t.max_residual)));
    }
    return record(py::dict("kind"_a = "affine", "charts"_a = charts, "transitions"_a = transitions,
                           "max_transition_residual"_a = f->atlas.max_transition_residual,
                           "uncovered_faces"_a = f->atlas.uncovered_faces, "folded_faces"_a = f->atlas.folded_faces));
  }
  if (const SphericalStructure* sp = r.s.spherical()) {
    const ProjectiveCubeAtlas& atlas = sp->atlas;
    py::list charts, transitions;
    for (const CubeChart& c : atlas.charts) {
      auto axis = real_array({3});
      for (int i = 0; i < 3; ++i) axis.mutable_data()[i] = c.axis[i];
      charts.append(record(py::dict("name"_a = c.name, "axis"_a = axis, "projection"_a = matrix_array(c.projection),
                                    "faces"_a = index_values(c.faces), "flipped_faces"_a = c.flipped_faces)));
    }
    for (const ChartTransition& t : atlas.transitions)
      transitions.append(record(py::dict("source"_a = t.from, "target"_a = t.to, "matrix"_a = matrix_array(t.matrix),
                                         "shared_vertices"_a = t.shared_vertices, "residual"_a = t.max_residual)));
    std::vector<Index> face_chart(atlas.face_chart.values.begin(), atlas.face_chart.values.end());
    return record(py::dict("kind"_a = "projective_cube", "charts"_a = charts, "transitions"_a = transitions,
                           "face_chart"_a = index_values(face_chart),
                           "max_transition_residual"_a = atlas.max_transition_residual));
  }
  return py::none();
}

py::object structure_cover(const StructureResult& r) {
  const HyperbolicStructure* h = r.s.hyperbolic();
  if (!h || !r.s.ok()) return py::none();
  const std::vector<CoverTile>& tiles = h->cover.tiles;
  const py::ssize_t n = py::ssize_t(tiles.size());
  auto su11 = complex_array({n, 2, 2});
  auto klein = real_array({n, 3, 3});
  auto layers = index_array({n});
  py::list words, boundaries;
  for (py::ssize_t k = 0; k < n; ++k) {
    const CoverTile& t = tiles[std::size_t(k)];
    write_su11(su11.mutable_data() + 4 * k, to_complex(t.element.a), to_complex(t.element.b));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) klein.mutable_data()[9 * k + 3 * i + j] = t.map(i, j);
    layers.mutable_data()[k] = t.layer;
    words.append(word_string(h->group, t.word));  // group_word.hpp's convention, "1" for the domain
    auto boundary = complex_array({py::ssize_t(t.boundary.size())});
    std::copy(t.boundary.begin(), t.boundary.end(), boundary.mutable_data());
    boundaries.append(boundary);
  }
  return record(py::dict("words"_a = words, "su11"_a = su11, "klein"_a = klein, "layers"_a = layers,
                         "boundaries"_a = boundaries,
                         "max_shared_side_mismatch"_a = h->cover.max_shared_side_mismatch));
}

py::object structure_geodesic_domain(const StructureResult& r) {
  const HyperbolicStructure* h = r.s.hyperbolic();
  if (!h || !r.s.ok()) return py::none();
  const GeodesicDomain& g = h->geodesic;
  auto corners = complex_array({py::ssize_t(g.corners.size())});
  for (std::size_t k = 0; k < g.corners.size(); ++k) corners.mutable_data()[k] = hyperboloid_to_poincare(g.corners[k]);
  return record(py::dict("corners"_a = corners, "labels"_a = g.labels,
                         "interior_angles"_a = real_values(g.interior_angles), "area"_a = g.area,
                         "max_side_mismatch"_a = g.max_side_mismatch));
}

// ---- genus 1 ----

py::object structure_lattice(const StructureResult& r) {
  const FlatStructure* f = r.s.flat();
  if (!f || !r.s.ok()) return py::none();
  const FlatLattice& lattice = f->lattice;
  const HolomorphicFormModulus& form = f->holomorphic;
  const auto& M = lattice.reduced.matrix;
  // As structure.json: the reduced periods c w2 + d w1 and a w2 + b w1.
  const std::complex<double> reduced_w1 = double(M[1][0]) * lattice.w2 + double(M[1][1]) * lattice.w1;
  const std::complex<double> reduced_w2 = double(M[0][0]) * lattice.w2 + double(M[0][1]) * lattice.w1;
  auto periods = complex_array({2}), reduced = complex_array({2});
  periods.mutable_data()[0] = lattice.w1, periods.mutable_data()[1] = lattice.w2;
  reduced.mutable_data()[0] = reduced_w1, reduced.mutable_data()[1] = reduced_w2;
  auto sl2z = index_array({2, 2});
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) sl2z.mutable_data()[2 * i + j] = M[std::size_t(i)][std::size_t(j)];
  return record(py::dict("tau"_a = lattice.reduced.tau, "tau_unreduced"_a = lattice.tau, "periods"_a = periods,
                         "reduced_periods"_a = reduced, "sl2z"_a = sl2z, "tau_holomorphic_form"_a = form.reduced.tau,
                         "tau_gap"_a = f->tau_gap, "max_side_mismatch"_a = lattice.max_side_mismatch,
                         "max_rotation_error"_a = lattice.max_rotation_error));
}

// ---- genus 0 ----

py::object structure_sphere(const StructureResult& r) {
  const SphericalStructure* sp = r.s.spherical();
  if (!sp || !r.s.ok()) return py::none();
  py::dict fields = mapped(*r.input, sphere_mesh_map(r.s));
  fields["faces"] = faces_array(sp->drawn_mesh());
  fields["points"] = points_array(sp->drawn_positions());
  fields["common_refinement"] = sp->map.refinement_used;
  fields["puncture_vertex"] = input_vertex(*r.input, sp->map.puncture_vertex);
  return record(fields);
}

py::object structure_points(const StructureResult& r) {
  const SphericalStructure* sp = r.s.spherical();
  if (!sp || !r.s.ok()) return py::none();
  const std::vector<Vec3>& x = sp->map.positions;
  return per_input_vertex(*r.input, Index(x.size()), 3, [&](Index v, double* out) {
    for (int c = 0; c < 3; ++c) out[c] = x[std::size_t(v)][c];
  });
}

py::object structure_distortion(const StructureResult& r) {
  const SphericalStructure* sp = r.s.spherical();
  if (!sp || !r.s.ok()) return py::none();
  const SphericalUniformization& map = sp->map;
  return record(py::dict("angle_error_mean"_a = map.angle_distortion.mean,
                         "angle_error_max"_a = map.angle_distortion.max, "angle_error_rms"_a = map.angle_distortion.rms,
                         "max_log_cross_ratio_error"_a = map.max_log_cross_ratio_error,
                         "inverted_faces"_a = map.inverted_faces, "centroid_norm"_a = map.centroid.norm()));
}

}  // namespace erlangen::python
