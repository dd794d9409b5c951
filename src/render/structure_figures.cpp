#include "erlangen/render/structure_figures.hpp"

#include "erlangen/io/write_mesh.hpp"
#include "erlangen/render/geodesic_domain_figure.hpp"
#include "erlangen/render/surface_figure.hpp"
#include "erlangen/render/universal_cover_figure.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <future>
#include <tuple>

namespace erlangen::render {

namespace {

Rgb lighter(Rgb c) {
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
std::vector<std::pair<int, Polygon>> region_outlines(const HalfedgeMesh& mesh, const std::vector<int>& colour_class,
                                                     const std::function<Vec2(Index)>& screen) {
  auto on_boundary = [&](Index h) {
    const int c = colour_class[std::size_t(mesh.face(h))];
    return c >= 0 && colour_class[std::size_t(mesh.face(HalfedgeMesh::twin(h)))] != c;
  };
  std::vector<char> used(std::size_t(mesh.halfedge_count()), 0);
  std::vector<std::tuple<double, int, Polygon>> outer;
  for (Index h0 = 0; h0 < mesh.halfedge_count(); ++h0) {
    if (used[std::size_t(h0)] || !on_boundary(h0)) continue;
    Polygon loop;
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
      const Vec2 &p = loop.points[i], &q = loop.points[(i + 1) % loop.points.size()];
      twice_area += p.x() * q.y() - p.y() * q.x();
    }
    if (twice_area > 0) outer.emplace_back(twice_area, colour_class[std::size_t(mesh.face(h0))], std::move(loop));
  }
  std::sort(outer.begin(), outer.end(), [](const auto& a, const auto& b) { return std::get<0>(a) > std::get<0>(b); });
  std::vector<std::pair<int, Polygon>> result;
  for (auto& [area, c, loop] : outer) result.emplace_back(c, std::move(loop));
  return result;
}

// Orthographic view from direction `toward_viewer`; faces turned away are culled and the rest
// drawn far to near (painter's order), coloured by chart; a doubled surface's mirror half
// (`mirror_face`, empty when not doubled) is drawn lighter and its boundary curves black. Large
// meshes are drawn as the outlines of their colour regions (region_outlines).
Scene sphere_scene(const HalfedgeMesh& mesh, const std::vector<Vec3>& x, const ProjectiveCubeAtlas& atlas,
                   const std::vector<char>& mirror_face, const std::vector<std::vector<Index>>& curves) {
  const Vec3 d = Vec3(1.0, 0.8, 0.6).normalized();
  const Vec3 right = Vec3::UnitZ().cross(d).normalized();
  const Vec3 up = d.cross(right);
  auto project = [&](const Vec3& p) { return Vec2(right.dot(p), up.dot(p)); };
  Scene scene;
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
  auto colour_class = [&](Index f) {
    return 2 * atlas.face_chart[f] + (!mirror_face.empty() && mirror_face[f] ? 1 : 0);
  };
  auto colour_of = [](int c) {
    const Rgb colour = categorical_color(c / 2);
    return c % 2 ? lighter(colour) : colour;
  };
  auto filled = [](Polygon& polygon, Rgb colour) {
    polygon.style.filled = true;
    polygon.style.fill = colour;
    polygon.style.stroke = colour;  // closes the anti-aliasing seams between neighbours
    polygon.style.stroke_width = 0.4;
  };
  // Above as many front faces as the surface figure draws one by one (its options' default
  // max_vector_faces), each colour region is drawn as one polygon instead of one polygon per
  // face: on a large mesh the faces are a pixel or two wide, and one polygon each would make
  // an SVG of tens of MB showing nothing more.
  if (visible.size() > std::size_t(SurfaceFigureOptions{}.max_vector_faces)) {
    std::vector<int> face_class(std::size_t(mesh.face_count()), -1);
    for (const auto& [depth, f] : visible) face_class[std::size_t(f)] = colour_class(f);
    for (auto& [c, outline] : region_outlines(mesh, face_class, [&](Index v) -> Vec2 { return project(x[v]); })) {
      filled(outline, colour_of(c));
      scene.items.push_back(std::move(outline));
    }
  } else {
    std::sort(visible.begin(), visible.end());
    for (const auto& [depth, f] : visible) {
      Polygon face;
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
      Polyline segment;
      segment.points = {project(a), project(b)};
      segment.style.stroke_width = 2.5;
      scene.items.push_back(segment);
    }
  Circle rim;
  rim.radius = 1.0;
  rim.style.stroke_width = 1.5;
  scene.items.push_back(rim);
  Text title;
  title.position = {-1.18, 1.27};
  title.text = "Spherical image, six projective charts (central projection onto the cube's faces)";
  title.size = 17;
  scene.items.push_back(title);
  for (int k = 0; k < 6; ++k) {
    Text label;
    label.position = {-1.18 + 0.4 * k, 1.17};
    label.text = "chart " + atlas.charts[k].name;
    label.size = 16;
    label.bold = true;
    label.color = categorical_color(k);
    scene.items.push_back(label);
  }
  if (!mirror_face.empty()) {
    Text note;
    note.position = {-1.18, -1.2};
    note.text = "saturated: the original surface; light: its mirror copy; black: the boundary";
    note.size = 15;
    scene.items.push_back(note);
  }
  return scene;
}

// The domain as a planar mesh, textured with a figure whose view box is the texture square.
void write_textured_domain(const std::string& path, const HalfedgeMesh& disk,
                           const std::vector<Eigen::Vector2d>& planar_points, const ViewBox& texture,
                           const std::string& image) {
  std::vector<Vec3> planar;
  MeshAttributes attributes;
  planar.reserve(planar_points.size());
  attributes.texcoords.reserve(planar_points.size());
  for (const Eigen::Vector2d& p : planar_points) {
    planar.push_back(Vec3(p.x(), p.y(), 0));
    attributes.texcoords.push_back({(p.x() - texture.x_min) / (texture.x_max - texture.x_min),
                                    (p.y() - texture.y_min) / (texture.y_max - texture.y_min)});
  }
  attributes.texture_image = image;
  write_obj(path, planar, disk.triangles(), attributes);
}

std::vector<std::string> write_hyperbolic_figures(const SurfaceStructure& s, const HyperbolicStructure& h,
                                                  const std::filesystem::path& folder) {
  const CanonicalBasis& basis = h.basis;
  const FundamentalDomain& domain = h.domain;
  const HyperbolicLayout& layout = h.layout;
  const FuchsianGroup& group = h.group;
  const HalfedgeMesh& closed = s.closed_mesh();
  const bool surface = !s.closed_positions.empty();
  // The outputs below are independent of each other and serial (cairo's drawing, zlib's deflate
  // of 1000-pixel images, the OBJ text): the surface figure and the two domain meshes are written
  // on a second thread beside the three disk figures. The future is destroyed before anything it
  // reads, so it is waited for even when this thread throws.
  std::future<void> beside = std::async(std::launch::async, [&] {
    if (surface) {
      // The refined vertices placed on the closed mesh by their barycentric coordinates.
      std::vector<Vec3> refined_positions;
      refined_positions.reserve(basis.refined.input_point.size());
      for (const SurfacePoint& p : basis.refined.input_point) {
        const Triangle tri = closed.face_vertices(p.face);
        refined_positions.push_back(p.bary[0] * s.closed_positions[std::size_t(tri[0])] +
                                    p.bary[1] * s.closed_positions[std::size_t(tri[1])] +
                                    p.bary[2] * s.closed_positions[std::size_t(tri[2])]);
      }
      const Scene figure =
          surface_figure(basis.refined.mesh, refined_positions, basis.loops, basis.names, basis.base_vertex);
      write_png(figure, (folder / "surface.png").string());
      // Small: one polygon per visible face, or for large meshes one embedded image.
      write_svg(figure, (folder / "surface.svg").string());
    }
    // The domain as a planar mesh in each disk, textured with that disk's figure (the figure's
    // square [-1.05, 1.05]^2 is the texture's [0, 1]^2).
    for (bool klein : {false, true}) {
      std::vector<Eigen::Vector2d> planar;
      planar.reserve(std::size_t(domain.disk.vertex_count()));
      for (Index v = 0; v < domain.disk.vertex_count(); ++v) {
        const HyperboloidPoint& p = layout.hyperboloid[v];
        planar.push_back(klein ? Eigen::Vector2d(p.x() / p.z(), p.y() / p.z())
                               : Eigen::Vector2d(layout.poincare[v].real(), layout.poincare[v].imag()));
      }
      write_textured_domain((folder / (klein ? "domain_klein.obj" : "domain_poincare.obj")).string(), domain.disk,
                            planar, {-1.05, -1.05, 1.05, 1.05}, klein ? "klein.png" : "poincare.png");
    }
  });
  std::vector<std::string> files;
  if (surface) files = {"surface.png", "surface.svg"};
  {
    const Scene figure = geodesic_domain_figure(h.cover, h.geodesic, group);
    write_svg(figure, (folder / "poincare_geodesic.svg").string());
    write_png(figure, (folder / "poincare_geodesic.png").string());
    files.push_back("poincare_geodesic.svg");
    files.push_back("poincare_geodesic.png");
  }
  for (bool klein : {false, true}) {
    const Scene figure =
        universal_cover_figure(h.cover.tiles, domain, layout, klein ? DiskModel::Klein : DiskModel::Poincare, group);
    const std::string stem = klein ? "klein" : "poincare";
    write_svg(figure, (folder / (stem + ".svg")).string());
    write_png(figure, (folder / (stem + ".png")).string());
    files.push_back(stem + ".svg");
    files.push_back(stem + ".png");
  }
  beside.get();
  for (const char* name : {"domain_poincare.obj", "domain_klein.obj"}) files.push_back(name);
  return files;
}

}  // namespace

Scene sphere_figure(const SphericalStructure& sphere) {
  std::vector<char> mirror_face;
  const HalfedgeMesh& drawn = sphere.drawn_mesh();
  if (sphere.double_cover)
    for (Index f = 0; f < drawn.face_count(); ++f)
      mirror_face.push_back(sphere.unsubdivided_face(sphere.map.refinement_used
                                                         ? sphere.map.refinement->input_face[std::size_t(f)]
                                                         : f) >= sphere.double_cover->original_face_count);
  std::vector<std::vector<Index>> curves;
  for (const SphereBoundaryCurve& c : sphere.boundary_curves) curves.push_back(c.vertices);
  return sphere_scene(drawn, sphere.drawn_positions(), sphere.atlas, mirror_face, curves);
}

Scene flat_cover_figure(const FlatStructure& flat, bool doubled) {
  const FundamentalDomain& domain = flat.domain;
  const CanonicalBasis& basis = flat.basis;
  const FlatLattice& lattice = flat.lattice;
  const std::vector<Eigen::Vector2d>& position = flat.position;
  const std::vector<char>& original_face = flat.original_face;
  const std::vector<Index> cycle = boundary_cycle(domain);
  const std::complex<double> w1 = lattice.w1, w2 = lattice.w2;
  auto shift_of = [&](int m, int n) -> Eigen::Vector2d {
    const std::complex<double> z = double(m) * w1 + double(n) * w2;
    return {z.real(), z.imag()};
  };
  double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (int m = -1; m <= 1; ++m)
    for (int n = -1; n <= 1; ++n)
      for (Index v : cycle) {
        const Eigen::Vector2d p = position[std::size_t(v)] + shift_of(m, n);
        x_min = std::min(x_min, p.x()), x_max = std::max(x_max, p.x());
        y_min = std::min(y_min, p.y()), y_max = std::max(y_max, p.y());
      }
  // A square view (the image is square), so the texture's [0, 1]^2 is the view box.
  const double half = 0.52 * std::max(x_max - x_min, y_max - y_min);
  const double cx = 0.5 * (x_min + x_max), cy = 0.5 * (y_min + y_max);
  Scene scene;
  scene.view = {cx - half, cy - half, cx + half, cy + half};
  scene.width = scene.height = 1000;
  int tile = 0;
  for (int m = -1; m <= 1; ++m)
    for (int n = -1; n <= 1; ++n, ++tile) {
      Polygon polygon;
      for (Index v : cycle) polygon.points.push_back(position[std::size_t(v)] + shift_of(m, n));
      const bool centre = m == 0 && n == 0;
      polygon.style.filled = true;
      polygon.style.fill = centre ? Rgb{250, 250, 250} : categorical_color(tile % 10);
      polygon.style.opacity = centre ? 1.0 : 0.55;
      polygon.style.stroke = {40, 40, 40};
      polygon.style.stroke_width = centre ? 2.5 : 0.8;
      scene.items.push_back(polygon);
    }
  // The original half's boundary curves (geodesics of the double: straight in every tile).
  for (Index h = 0; h < domain.disk.halfedge_count() && doubled; ++h) {
    if (domain.disk.is_boundary_halfedge(h)) continue;
    const Index sh = domain.surface_halfedge[h];
    const Index f = basis.refined.mesh.face(sh), g = basis.refined.mesh.face(HalfedgeMesh::twin(sh));
    if (!(original_face[std::size_t(f)] && !original_face[std::size_t(g)])) continue;
    for (int m = -1; m <= 1; ++m)
      for (int n = -1; n <= 1; ++n) {
        Polyline segment;
        segment.points = {position[std::size_t(domain.disk.tail(h))] + shift_of(m, n),
                          position[std::size_t(domain.disk.head(h))] + shift_of(m, n)};
        segment.style.stroke = {200, 30, 30};
        segment.style.stroke_width = 2.0;
        scene.items.push_back(segment);
      }
  }
  for (const DomainSide& side : domain.sides) {
    const Index mid = domain.disk.tail(side.halfedges[side.halfedges.size() / 2]);
    Text label;
    label.position = position[std::size_t(mid)] * 0.85;  // pulled towards the centre of mass (the origin)
    label.text = side.label;
    label.size = 16;
    label.anchor = TextAnchor::Middle;
    label.baseline = TextBaseline::Middle;
    label.bold = true;
    scene.items.push_back(label);
  }
  Text title;
  title.position = {cx - 0.98 * half, cy + 0.96 * half};
  char text[160];
  std::snprintf(text, sizeof text, "flat torus: 3x3 tiles of the universal cover, tau = %.6f + %.6f i",
                lattice.reduced.tau.real(), lattice.reduced.tau.imag());
  title.text = text;
  title.size = 18;
  scene.items.push_back(title);
  return scene;
}

std::vector<std::string> write_structure_figures(const SurfaceStructure& s, const std::filesystem::path& folder) {
  if (const HyperbolicStructure* h = s.hyperbolic()) return write_hyperbolic_figures(s, *h, folder);
  if (const FlatStructure* flat = s.flat()) {
    const Scene scene = flat_cover_figure(*flat, s.doubled);
    write_svg(scene, (folder / "flat_cover.svg").string());
    write_png(scene, (folder / "flat_cover.png").string());
    write_textured_domain((folder / "domain_flat.obj").string(), flat->domain.disk, flat->position, scene.view,
                          "flat_cover.png");
    return {"flat_cover.svg", "flat_cover.png", "domain_flat.obj"};
  }
  if (const SphericalStructure* sphere = s.spherical()) {
    const Scene figure = sphere_figure(*sphere);
    write_svg(figure, (folder / "sphere.svg").string());
    write_png(figure, (folder / "sphere.png").string());
    return {"sphere.svg", "sphere.png"};
  }
  return {};
}

}  // namespace erlangen::render
