#include "erlangen/render/viewer_page.hpp"

#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/render/canvas.hpp"
#include "erlangen/render/viewer_sources.hpp"
#include "erlangen/structure/group_word.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <complex>
#include <cstdint>
#include <stdexcept>
#include <array>

namespace erlangen::render {

namespace {

// The big arrays are written by hand (floats in their shortest form); nlohmann's dump writes
// every double with 17 digits, three times the size at 1M faces.
struct Out {
  std::string text;
  void raw(std::string_view s) { text += s; }
  void number(double x, int precision) {
    char buffer[40];
    if (!std::isfinite(x)) x = 0;
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, precision);
    text.append(buffer, r.ptr);
  }
  void shortest(float x) {
    char buffer[40];
    if (!std::isfinite(x)) x = 0;
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
    text.append(buffer, r.ptr);
  }
  void integer(long long x) {
    char buffer[24];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
    text.append(buffer, r.ptr);
  }
  void key(std::string_view k) {
    text += '"';
    text += k;
    text += "\":";
  }
  void json(const nlohmann::json& j) { text += j.dump(); }
};

// The surface as the page draws it: the domain's disk mesh (its vertices on the cut doubled),
// each vertex with its place on the surface (3D), the surface vertex it is a copy of (for smooth
// normals across the cut) and its disk coordinates (Poincaré or flat).
struct DiskSurface {
  std::vector<Vec3> position;
  std::vector<Index> surface_vertex;
  std::vector<std::complex<double>> disk;
  std::vector<Triangle> faces;
  std::vector<char> boundary;  // per vertex: on the domain's boundary
  Index input_faces = 0;       // before decimation
};

// Vertex clustering down to about `max_faces` faces: the interior vertices of one cell of a 3D
// grid that are connected through interior edges inside that cell become one vertex (the first of
// them); the domain's boundary vertices stay, so the sides keep their places in the disk, and the
// two sides of the cut are never merged (they are connected only through the boundary). Faces
// with two corners in one cluster go; the cell grows until few enough faces are left.
DiskSurface decimated(const DiskSurface& in, Index max_faces) {
  const std::size_t n = in.position.size();
  Vec3 lo = Vec3::Constant(1e300);
  for (const Vec3& p : in.position) lo = lo.cwiseMin(p);
  double area = 0;
  for (const Triangle& t : in.faces)
    area += 0.5 * (in.position[t[1]] - in.position[t[0]]).cross(in.position[t[2]] - in.position[t[0]]).norm();
  // A cell of side h holds ~h^2 / (area / vertices) vertices; vertices ~ faces / 2.
  double h = std::sqrt(area / (0.5 * double(max_faces)));
  DiskSurface out;
  for (int attempt = 0; attempt < 16; ++attempt, h *= 1.25) {
    auto cell = [&](std::size_t v) {
      const Vec3 q = (in.position[v] - lo) / h;
      return std::array<long long, 3>{(long long)q.x(), (long long)q.y(), (long long)q.z()};
    };
    std::vector<Index> parent(n);
    for (std::size_t v = 0; v < n; ++v) parent[v] = Index(v);
    auto find = [&](Index v) {
      while (parent[std::size_t(v)] != v) v = parent[std::size_t(v)] = parent[std::size_t(parent[std::size_t(v)])];
      return v;
    };
    for (const Triangle& t : in.faces)
      for (int k = 0; k < 3; ++k) {
        const Index a = t[k], b = t[(k + 1) % 3];
        if (in.boundary[std::size_t(a)] || in.boundary[std::size_t(b)] || cell(std::size_t(a)) != cell(std::size_t(b)))
          continue;
        const Index ra = find(a), rb = find(b);
        if (ra != rb) parent[std::size_t(std::max(ra, rb))] = std::min(ra, rb);
      }
    out = DiskSurface{};
    out.input_faces = in.input_faces;
    std::vector<Index> cluster(n, kInvalidIndex);
    for (std::size_t v = 0; v < n; ++v) {
      const Index r = find(Index(v));
      if (cluster[std::size_t(r)] == kInvalidIndex) {
        cluster[std::size_t(r)] = Index(out.position.size());
        out.position.push_back(in.position[std::size_t(r)]);
        out.surface_vertex.push_back(in.surface_vertex[std::size_t(r)]);
        out.disk.push_back(in.disk[std::size_t(r)]);
        out.boundary.push_back(in.boundary[std::size_t(r)]);
      }
      cluster[v] = cluster[std::size_t(r)];
    }
    for (const Triangle& t : in.faces) {
      const Triangle c = {cluster[t[0]], cluster[t[1]], cluster[t[2]]};
      if (c[0] != c[1] && c[1] != c[2] && c[2] != c[0]) out.faces.push_back(c);
    }
    if (Index(out.faces.size()) <= max_faces) break;
  }
  return out;
}

std::vector<Vec3> refined_positions(const SurfaceStructure& s, const CanonicalBasis& basis) {
  std::vector<Vec3> x;
  if (s.closed_positions.empty()) return x;
  const HalfedgeMesh& closed = s.closed_mesh();
  x.reserve(basis.refined.input_point.size());
  for (const SurfacePoint& p : basis.refined.input_point) {
    const Triangle tri = closed.face_vertices(p.face);
    x.push_back(p.bary[0] * s.closed_positions[std::size_t(tri[0])] +
                p.bary[1] * s.closed_positions[std::size_t(tri[1])] +
                p.bary[2] * s.closed_positions[std::size_t(tri[2])]);
  }
  return x;
}

DiskSurface disk_surface(const FundamentalDomain& domain, const std::vector<Vec3>& refined,
                         const std::vector<std::complex<double>>& disk) {
  DiskSurface d;
  const Index n = domain.disk.vertex_count();
  d.position.reserve(std::size_t(n));
  for (Index v = 0; v < n; ++v) {
    const Index sv = domain.surface_vertex[std::size_t(v)];
    d.position.push_back(refined.empty() ? Vec3::Zero() : refined[std::size_t(sv)]);
    d.surface_vertex.push_back(sv);
  }
  d.disk = disk;
  d.faces = domain.disk.triangles();
  d.boundary.assign(std::size_t(n), 0);
  for (Index v : boundary_cycle(domain)) d.boundary[std::size_t(v)] = 1;
  d.input_faces = Index(d.faces.size());
  return d;
}

void write_surface(Out& o, const DiskSurface& d, bool has_positions) {
  o.key("surface");
  o.raw("{");
  o.key("has_positions");
  o.raw(has_positions ? "true" : "false");
  o.raw(",");
  o.key("positions");
  o.raw("[");
  for (std::size_t v = 0; v < d.position.size(); ++v)
    for (int k = 0; k < 3; ++k) {
      if (v || k) o.raw(",");
      o.shortest(float(d.position[v][k]));
    }
  o.raw("],");
  o.key("vertex");
  o.raw("[");
  for (std::size_t v = 0; v < d.surface_vertex.size(); ++v) {
    if (v) o.raw(",");
    o.integer(d.surface_vertex[v]);
  }
  o.raw("],");
  o.key("disk");
  o.raw("[");
  for (std::size_t v = 0; v < d.disk.size(); ++v) {
    if (v) o.raw(",");
    o.number(d.disk[v].real(), 10);
    o.raw(",");
    o.number(d.disk[v].imag(), 10);
  }
  o.raw("],");
  o.key("faces");
  o.raw("[");
  for (std::size_t f = 0; f < d.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      if (f || k) o.raw(",");
      o.integer(d.faces[f][k]);
    }
  o.raw("]},");
  o.key("decimation");
  if (Index(d.faces.size()) < d.input_faces) {
    o.json({{"input_faces", d.input_faces}, {"shown_faces", d.faces.size()}});
  } else {
    o.raw("null");
  }
  o.raw(",");
}

void write_points(Out& o, const std::vector<std::complex<double>>& points, int precision) {
  o.raw("[");
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) o.raw(",");
    o.number(points[i].real(), precision);
    o.raw(",");
    o.number(points[i].imag(), precision);
  }
  o.raw("]");
}

void write_loops(Out& o, const CanonicalBasis& basis, const std::vector<Vec3>& refined) {
  o.key("loops");
  o.raw("[");
  for (std::size_t l = 0; l < basis.loops.size() && !refined.empty(); ++l) {
    if (l) o.raw(",");
    const Rgb c = categorical_color(int(l));
    o.raw("{");
    o.key("name");
    o.json(basis.names[l]);
    o.raw(",");
    o.key("color");
    o.json({c[0], c[1], c[2]});
    o.raw(",");
    o.key("points");
    o.raw("[");
    const std::vector<Index>& vs = basis.loops[l].vertices;
    for (std::size_t i = 0; i <= vs.size() && !vs.empty(); ++i)
      for (int k = 0; k < 3; ++k) {
        if (i || k) o.raw(",");
        o.shortest(float(refined[std::size_t(vs[i % vs.size()])][k]));
      }
    o.raw("]}");
  }
  o.raw("],");
  o.key("base_point");
  if (refined.empty()) {
    o.raw("null");
  } else {
    const Vec3& b = refined[std::size_t(basis.base_vertex)];
    o.json({b.x(), b.y(), b.z()});
  }
  o.raw(",");
}

// The domain's boundary (full precision) and its sides as runs of it.
void write_domain(Out& o, const FundamentalDomain& domain, const std::vector<std::complex<double>>& disk) {
  const std::vector<Index> cycle = boundary_cycle(domain);
  std::vector<std::complex<double>> points;
  points.reserve(cycle.size());
  for (Index v : cycle) points.push_back(disk[std::size_t(v)]);
  o.key("domain");
  o.raw("{");
  o.key("boundary");
  write_points(o, points, 17);
  o.raw(",");
  nlohmann::json sides = nlohmann::json::array();
  std::size_t start = 0;
  for (const DomainSide& side : domain.sides) {
    sides.push_back(
        {{"label", side.label}, {"partner", side.partner}, {"start", start}, {"count", side.halfedges.size()}});
    start += side.halfedges.size();
  }
  o.key("sides");
  o.json(sides);
  o.raw("},");
}

nlohmann::json su11_array(std::complex<double> a, std::complex<double> b) {
  return {a.real(), a.imag(), b.real(), b.imag()};
}

nlohmann::json matrix_json(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return rows;
}

void write_hyperbolic(Out& o, const SurfaceStructure& s, const HyperbolicStructure& h, const ViewerOptions& options) {
  const std::vector<Vec3> refined = refined_positions(s, h.basis);
  DiskSurface d = disk_surface(h.domain, refined, h.layout.poincare);
  if (refined.empty()) d = DiskSurface{};  // no positions: no 3D view, no surface arrays
  if (Index(d.faces.size()) > options.max_faces) d = decimated(d, options.max_faces);
  write_surface(o, d, !refined.empty());
  write_loops(o, h.basis, refined);
  write_domain(o, h.domain, h.layout.poincare);
  nlohmann::json generators = nlohmann::json::array();
  for (std::size_t g = 0; g < h.group.generators.size(); ++g) {
    const Su11Lift lift = su11_lift(h.group.quad_generators[g]);
    generators.push_back({{"name", h.group.names[g]},
                          {"su11", su11_array(lift.a, lift.b)},
                          {"klein", matrix_json(h.group.generators[g])},
                          {"translation_length", lift.translation_length}});
  }
  o.key("generators");
  o.json(generators);
  o.raw(",");
  o.key("tiles");
  o.raw("[");
  for (std::size_t t = 0; t < h.cover.tiles.size(); ++t) {
    const CoverTile& tile = h.cover.tiles[t];
    if (t) o.raw(",");
    const std::complex<double> a(double(tile.element.a.re), double(tile.element.a.im));
    const std::complex<double> b(double(tile.element.b.re), double(tile.element.b.im));
    o.json({{"word", word_string(h.group, tile.word)},
            {"letters", tile.word},
            {"layer", tile.layer},
            {"su11", su11_array(a, b)},
            {"klein", matrix_json(tile.map)}});
    o.text.pop_back();  // the boundary goes into the same object
    o.raw(",");
    // The boundary thinned to points 1e-3 apart in the disk, its corners kept (where side k starts).
    std::vector<char> corner(tile.boundary.size(), 0);
    for (std::size_t c : h.cover.corners)
      if (c < corner.size()) corner[c] = 1;
    std::vector<std::complex<double>> kept;
    nlohmann::json corners = nlohmann::json::array();
    for (std::size_t i = 0; i < tile.boundary.size(); ++i) {
      if (corner[i]) corners.push_back(kept.size());
      if (corner[i] || kept.empty() || std::abs(tile.boundary[i] - kept.back()) >= 1e-3)
        kept.push_back(tile.boundary[i]);
    }
    o.key("corners");
    o.json(corners);
    o.raw(",");
    o.key("boundary");
    write_points(o, kept, 9);
    o.raw("}");
  }
  o.raw("],");
  nlohmann::json corners = nlohmann::json::array();
  for (const HyperboloidPoint& p : h.geodesic.corners) {
    const std::complex<double> z = hyperboloid_to_poincare(p);
    corners.push_back({z.real(), z.imag()});
  }
  o.key("geodesic");
  o.json({{"corners", corners}, {"labels", h.geodesic.labels}});
  o.raw(",");
}

void write_flat(Out& o, const SurfaceStructure& s, const FlatStructure& flat, const ViewerOptions& options) {
  const std::vector<Vec3> refined = refined_positions(s, flat.basis);
  std::vector<std::complex<double>> disk;
  disk.reserve(flat.position.size());
  for (const Eigen::Vector2d& p : flat.position) disk.emplace_back(p.x(), p.y());
  DiskSurface d = disk_surface(flat.domain, refined, disk);
  if (refined.empty()) d = DiskSurface{};
  if (Index(d.faces.size()) > options.max_faces) d = decimated(d, options.max_faces);
  write_surface(o, d, !refined.empty());
  write_loops(o, flat.basis, refined);
  write_domain(o, flat.domain, disk);
  const FlatLattice& l = flat.lattice;
  o.key("lattice");
  o.json({{"w1", {l.w1.real(), l.w1.imag()}},
          {"w2", {l.w2.real(), l.w2.imag()}},
          {"tau", {l.reduced.tau.real(), l.reduced.tau.imag()}}});
  o.raw(",");
}

void write_spherical(Out& o, const SphericalStructure& sphere, const ViewerOptions& options) {
  const HalfedgeMesh& mesh = sphere.drawn_mesh();
  const std::vector<Vec3>& x = sphere.drawn_positions();
  std::vector<Triangle> faces = mesh.triangles();
  std::vector<int> chart(faces.size());
  for (std::size_t f = 0; f < faces.size(); ++f) chart[f] = sphere.atlas.face_chart[Index(f)];
  // Area distortion, per face of the input: log of (its image's share of the sphere) / (its share
  // of the input's area); a piece of the common refinement gets its input face's value. Needs the
  // sphere's closed mesh to be the input itself (not subdivided, not a double).
  std::vector<double> distortion;
  const bool plain = sphere.subdivisions == 0 && !sphere.double_cover;
  const auto& p = options.input_positions;
  if (plain && p.size() == std::size_t(sphere.closed.vertex_count())) {
    const std::vector<Triangle> input = sphere.closed.triangles();
    auto area = [](const Vec3& a, const Vec3& b, const Vec3& c) { return 0.5 * (b - a).cross(c - a).norm(); };
    std::vector<double> input_area(input.size()), image_area(input.size(), 0.0);
    double input_total = 0, image_total = 0;
    for (std::size_t f = 0; f < input.size(); ++f) {
      const Triangle& t = input[f];
      input_area[f] = area(p[t[0]], p[t[1]], p[t[2]]);
      input_total += input_area[f];
    }
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const Triangle& t = faces[f];
      const std::size_t in = sphere.map.refinement_used ? std::size_t(sphere.map.refinement->input_face[f]) : f;
      const double a = area(x[t[0]], x[t[1]], x[t[2]]);
      if (in < image_area.size()) image_area[in] += a;
      image_total += a;
    }
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const std::size_t in = sphere.map.refinement_used ? std::size_t(sphere.map.refinement->input_face[f]) : f;
      const double share_in = in < input_area.size() ? input_area[in] / input_total : 0;
      const double share_image = in < image_area.size() ? image_area[in] / image_total : 0;
      distortion.push_back(share_in > 0 && share_image > 0 ? std::log(share_image / share_in) : 0.0);
    }
  }
  const Index input_faces = Index(faces.size());
  // Above max_faces: every k-th face (the sphere's faces are small and even; the page says so).
  if (Index(faces.size()) > options.max_faces) {
    const std::size_t step = (faces.size() + std::size_t(options.max_faces) - 1) / std::size_t(options.max_faces);
    std::vector<Triangle> kept_faces;
    std::vector<int> kept_chart;
    std::vector<double> kept_distortion;
    for (std::size_t f = 0; f < faces.size(); f += step) {
      kept_faces.push_back(faces[f]);
      kept_chart.push_back(chart[f]);
      if (!distortion.empty()) kept_distortion.push_back(distortion[f]);
    }
    faces = std::move(kept_faces), chart = std::move(kept_chart), distortion = std::move(kept_distortion);
  }
  o.key("sphere");
  o.raw("{");
  o.key("positions");
  o.raw("[");
  for (std::size_t v = 0; v < x.size(); ++v)
    for (int k = 0; k < 3; ++k) {
      if (v || k) o.raw(",");
      o.shortest(float(x[v][k]));
    }
  o.raw("],");
  o.key("faces");
  o.raw("[");
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      if (f || k) o.raw(",");
      o.integer(faces[f][k]);
    }
  o.raw("],");
  o.key("chart");
  o.json(chart);
  o.raw(",");
  o.key("distortion");
  if (distortion.empty()) {
    o.raw("null");
  } else {
    o.raw("[");
    for (std::size_t f = 0; f < distortion.size(); ++f) {
      if (f) o.raw(",");
      o.number(distortion[f], 4);
    }
    o.raw("]");
  }
  o.raw(",");
  nlohmann::json charts = nlohmann::json::array();
  for (int k = 0; k < 6; ++k) {
    const Rgb c = categorical_color(k);
    charts.push_back({{"name", sphere.atlas.charts[std::size_t(k)].name}, {"color", {c[0], c[1], c[2]}}});
  }
  o.key("charts");
  o.json(charts);
  o.raw("},");
  o.key("decimation");
  if (Index(faces.size()) < input_faces) {
    o.json({{"input_faces", input_faces}, {"shown_faces", faces.size()}});
  } else {
    o.raw("null");
  }
  o.raw(",");
}

// The headline numbers: structure.json's document without its large arrays.
nlohmann::json summary_of(const nlohmann::json& structure) {
  nlohmann::json summary = nlohmann::json::object();
  for (const auto& [key, value] : structure.items()) {
    if (key == "atlas" || key == "hyperbolic_atlas" || key == "affine_atlas") continue;
    if (value.dump().size() > 20000) continue;
    summary[key] = value;
  }
  return summary;
}

}  // namespace

std::string viewer_payload(const SurfaceStructure& s, const ViewerOptions& options) {
  if (!s.ok()) throw std::invalid_argument("viewer_payload: the structure failed: " + s.reason);
  Out o;
  o.raw("{");
  o.key("format");
  o.raw("1,");
  o.key("geometry");
  o.json(s.hyperbolic() ? "hyperbolic" : s.flat() ? "flat" : "spherical");
  o.raw(",");
  o.key("genus");
  o.integer(s.genus);
  o.raw(",");
  o.key("input");
  o.json({{"vertices", s.vertices}, {"faces", s.faces}, {"boundary_loops", s.boundary_loops}, {"doubled", s.doubled}});
  o.raw(",");
  o.key("files");
  o.json(options.files);
  o.raw(",");
  o.key("summary");
  o.json(options.structure_json ? summary_of(*options.structure_json) : nlohmann::json::object());
  o.raw(",");
  if (const HyperbolicStructure* h = s.hyperbolic()) write_hyperbolic(o, s, *h, options);
  if (const FlatStructure* flat = s.flat()) write_flat(o, s, *flat, options);
  if (const SphericalStructure* sphere = s.spherical()) write_spherical(o, *sphere, options);
  o.key("max_faces");
  o.integer(options.max_faces);
  o.raw("}");
  return std::move(o.text);
}

namespace {

void replace_marker(std::string& page, std::string_view marker, std::string_view text) {
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("viewer.html lacks the marker " + std::string(marker));
  page.replace(at, marker.size(), text);
}

// The ES modules as one inline module script: math.js with its `export ` keywords dropped, then
// viewer.js without its import lines (the page has no module loader for inline modules).
std::string inline_script() {
  std::string script;
  auto lines = [&](std::string_view source, bool drop_imports) {
    std::size_t start = 0;
    bool in_import = false;  // an import statement runs to its line with " from '"
    while (start < source.size()) {
      std::size_t end = source.find('\n', start);
      if (end == std::string_view::npos) end = source.size();
      std::string_view line = source.substr(start, end - start);
      start = end + 1;
      if (drop_imports && (in_import || line.starts_with("import "))) {
        in_import = line.find(" from '") == std::string_view::npos;
        continue;
      }
      if (line.starts_with("export ")) line.remove_prefix(7);
      script.append(line);
      script += '\n';
    }
  };
  lines(viewer_sources::math_js, false);
  lines(viewer_sources::viewer_js, true);
  return script;
}

}  // namespace

std::string viewer_page(const SurfaceStructure& s, const ViewerOptions& options) {
  std::string payload = viewer_payload(s, options);
  // Inside <script>: "</" would end the element.
  for (std::size_t at = payload.find("</"); at != std::string::npos; at = payload.find("</", at + 2))
    payload.replace(at, 2, "<\\/");
  std::string page(viewer_sources::viewer_html);
  replace_marker(page, "/*ERLANGEN_STYLE*/", viewer_sources::viewer_css);
  replace_marker(page, "/*ERLANGEN_SCRIPT*/", inline_script());
  replace_marker(page, "/*ERLANGEN_DATA*/", payload);
  return page;
}

void write_viewer_page(const SurfaceStructure& s, const std::filesystem::path& path, const ViewerOptions& options) {
  write_text_file(path.string(), viewer_page(s, options));
}

}  // namespace erlangen::render
