#include "erlangen/render/surface_figure.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace erlangen::render {

namespace {

// A face or a loop edge with its depth along the view direction (larger is nearer).
struct Painted {
  double depth;
  std::size_t item;
};

Rgb shaded(double intensity) {
  // A light blue-grey surface colour scaled by the shading.
  const double base[3] = {196, 205, 222};
  Rgb c;
  for (int k = 0; k < 3; ++k) c[std::size_t(k)] = std::uint8_t(std::clamp(base[k] * intensity, 0.0, 255.0));
  return c;
}

// The orthographic view: screen axes and the directions towards the viewer and the light.
struct View {
  Vec3 view, light, right, up;
  Vec2 screen(const Vec3& p) const { return Vec2(p.dot(right), p.dot(up)); }
};

double mean_edge_length(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions) {
  double sum = 0;
  for (Index e = 0; e < mesh.edge_count(); ++e)
    sum += (positions[std::size_t(mesh.tail(2 * e))] - positions[std::size_t(mesh.head(2 * e))]).norm();
  return sum / double(std::max<Index>(1, mesh.edge_count()));
}

// Per face (b - a) x (c - a): the normal scaled by twice the area, computed once for the view,
// the culling and the shading.
std::vector<Vec3> face_area_normals(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions) {
  std::vector<Vec3> normals(std::size_t(mesh.face_count()));
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    const Vec3 &a = positions[std::size_t(t[0])], &b = positions[std::size_t(t[1])], &c = positions[std::size_t(t[2])];
    normals[std::size_t(f)] = (b - a).cross(c - a);
  }
  return normals;
}

// Faces as polygons painted back to front; each loop edge painted just in front of the faces
// beside it, so loops behind a handle stay hidden.
void draw_vector(Scene& scene, const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                 const std::vector<Vec3>& normals, const std::vector<SurfaceLoop>& loops, const View& v) {
  const Vec3 &view = v.view, &light = v.light;
  auto screen = [&](const Vec3& p) -> Vec2 { return v.screen(p); };
  std::vector<Item> items;
  std::vector<Painted> order;
  std::vector<char> front(std::size_t(mesh.face_count()), 0);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    const Vec3 &a = positions[std::size_t(t[0])], &b = positions[std::size_t(t[1])], &c = positions[std::size_t(t[2])];
    const Vec3& n = normals[std::size_t(f)];
    const double length = n.norm();
    if (!(length > 0) || n.dot(view) <= 0) continue;  // back face (or degenerate)
    front[std::size_t(f)] = 1;
    const double lambert = std::max(0.0, n.dot(light) / length);
    Style style;
    style.filled = true;
    style.fill = shaded(0.35 + 0.65 * lambert);
    style.stroke = style.fill;  // a hairline in the fill colour closes the seams between faces
    style.stroke_width = 0.5;
    items.emplace_back(Polygon{{screen(a), screen(b), screen(c)}, std::move(style)});
    order.push_back({(a + b + c).dot(view) / 3, items.size() - 1});
  }
  // Loop edges beside a visible face, in front of it: lifted by about one edge length, since a
  // neighbouring face's centroid can lie that much nearer than the edge's midpoint.
  const double lift = mean_edge_length(mesh, positions);
  for (std::size_t i = 0; i < loops.size(); ++i)
    for (Index h : loops[i].halfedges) {
      const Index f = mesh.face(h), g = mesh.face(HalfedgeMesh::twin(h));
      if (!(f != kInvalidIndex && front[std::size_t(f)]) && !(g != kInvalidIndex && front[std::size_t(g)])) continue;
      const Vec3 &a = positions[std::size_t(mesh.tail(h))], &b = positions[std::size_t(mesh.head(h))];
      Style style;
      style.stroke = categorical_color(int(i));
      style.stroke_width = 3.0;
      items.emplace_back(Polyline{{screen(a), screen(b)}, std::move(style)});
      order.push_back({(a + b).dot(view) / 2 + lift, items.size() - 1});
    }
  std::stable_sort(order.begin(), order.end(), [](const Painted& x, const Painted& y) { return x.depth < y.depth; });
  for (const Painted& p : order) scene.items.push_back(std::move(items[p.item]));
}

// A z-buffer at the figure's resolution (one sample per pixel centre, nearest face wins), for
// meshes whose polygons would take seconds to paint; loop edges drawn on top where the z-buffer
// shows them in front (within the same lift as the painter's version).
void draw_raster(Scene& scene, const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                 const std::vector<Vec3>& normals, const std::vector<SurfaceLoop>& loops, const View& v) {
  const int W = scene.width, H = scene.height;
  const double unit = 1.0 / pixels_per_unit(scene);
  // World coordinates of the image corners (to_pixel is a uniform scale plus a shift).
  const Vec2 origin = to_pixel(scene, Vec2(scene.view.x_min, scene.view.y_min));
  auto world = [&](double px, double py) {
    return Vec2(scene.view.x_min + (px - origin.x()) * unit, scene.view.y_min - (py - origin.y()) * unit);
  };
  std::vector<double> depth(std::size_t(W) * std::size_t(H), -std::numeric_limits<double>::infinity());
  Image image{world(0, H), world(W, 0), W, H, std::vector<Rgb>(std::size_t(W) * std::size_t(H), scene.background)};
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    const Vec3 &a = positions[std::size_t(t[0])], &b = positions[std::size_t(t[1])], &c = positions[std::size_t(t[2])];
    const Vec3& n = normals[std::size_t(f)];
    const double length = n.norm();
    if (!(length > 0) || n.dot(v.view) <= 0) continue;
    const Rgb color = shaded(0.35 + 0.65 * std::max(0.0, n.dot(v.light) / length));
    const Vec2 p[3] = {to_pixel(scene, v.screen(a)), to_pixel(scene, v.screen(b)), to_pixel(scene, v.screen(c))};
    const double z[3] = {a.dot(v.view), b.dot(v.view), c.dot(v.view)};
    const double area = (p[1] - p[0]).x() * (p[2] - p[0]).y() - (p[1] - p[0]).y() * (p[2] - p[0]).x();
    if (area == 0) continue;
    const int x0 = std::max(0, int(std::floor(std::min({p[0].x(), p[1].x(), p[2].x()}))));
    const int x1 = std::min(W - 1, int(std::ceil(std::max({p[0].x(), p[1].x(), p[2].x()}))));
    const int y0 = std::max(0, int(std::floor(std::min({p[0].y(), p[1].y(), p[2].y()}))));
    const int y1 = std::min(H - 1, int(std::ceil(std::max({p[0].y(), p[1].y(), p[2].y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 q(x + 0.5, y + 0.5);
        double w[3];
        for (int k = 0; k < 3; ++k) {
          const Vec2 &e0 = p[(k + 1) % 3], &e1 = p[(k + 2) % 3];
          w[k] = ((e1 - e0).x() * (q - e0).y() - (e1 - e0).y() * (q - e0).x()) / area;
        }
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        const double d = w[0] * z[0] + w[1] * z[1] + w[2] * z[2];
        const std::size_t i = std::size_t(y) * std::size_t(W) + std::size_t(x);
        if (d > depth[i]) depth[i] = d, image.pixels[i] = color;
      }
  }
  scene.items.push_back(std::move(image));
  const double lift = mean_edge_length(mesh, positions);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    Style style;
    style.stroke = categorical_color(int(l));
    style.stroke_width = 3.0;
    Polyline run{{}, style};  // consecutive visible edges as one polyline
    auto flush = [&] {
      if (run.points.size() >= 2) scene.items.push_back(run);
      run.points.clear();
    };
    for (Index h : loops[l].halfedges) {
      const Vec3 &a = positions[std::size_t(mesh.tail(h))], &b = positions[std::size_t(mesh.head(h))];
      const Vec2 m = to_pixel(scene, v.screen(0.5 * (a + b)));
      const int x = int(m.x()), y = int(m.y());
      const bool inside = x >= 0 && y >= 0 && x < W && y < H;
      if (!inside || 0.5 * (a + b).dot(v.view) + lift < depth[std::size_t(y) * std::size_t(W) + std::size_t(x)]) {
        flush();
        continue;
      }
      if (run.points.empty()) run.points.push_back(v.screen(a));
      run.points.push_back(v.screen(b));
    }
    flush();
  }
}

}  // namespace

Scene surface_figure(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions,
                     const std::vector<SurfaceLoop>& loops, const std::vector<std::string>& names, Index base_vertex,
                     const SurfaceFigureOptions& options) {
  if (Index(positions.size()) != mesh.vertex_count())
    throw std::invalid_argument("surface_figure: positions do not fit the mesh");
  if (names.size() != loops.size()) throw std::invalid_argument("surface_figure: one name per loop is needed");
  Vec3 view = options.view_direction.normalized();
  Vec3 light = options.light_direction.normalized();
  const std::vector<Vec3> normals = face_area_normals(mesh, positions);
  // Look at the side where the loops meet: from the opposite side when the base point faces away.
  if (base_vertex >= 0 && base_vertex < mesh.vertex_count() && mesh.vertex_halfedge(base_vertex) != kInvalidIndex) {
    Vec3 normal = Vec3::Zero();
    const Index first = mesh.vertex_halfedge(base_vertex);
    Index h = first;
    do {
      if (const Index f = mesh.face(h); f != kInvalidIndex) normal += normals[std::size_t(f)];
      h = mesh.next_outgoing(h);
    } while (h != first);
    if (normal.dot(view) < 0) view = -view, light = -light;
  }
  // Screen axes: "up" is the world z axis made orthogonal to the view (y when looking along z).
  const Vec3 up_hint = std::abs(view.z()) > 0.99 ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
  const Vec3 right = up_hint.cross(view).normalized();
  const Vec3 up = view.cross(right);
  auto screen = [&](const Vec3& p) -> Vec2 { return Vec2(p.dot(right), p.dot(up)); };

  Scene scene;
  scene.width = options.width;
  scene.height = options.height;
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min, y_min = x_min, y_max = -x_min;
  for (const Vec3& p : positions) {
    const Vec2 s = screen(p);
    x_min = std::min(x_min, s.x()), x_max = std::max(x_max, s.x());
    y_min = std::min(y_min, s.y()), y_max = std::max(y_max, s.y());
  }
  const double margin = 0.06 * std::max(x_max - x_min, y_max - y_min);
  scene.view = {x_min - margin, y_min - 2 * margin, x_max + margin, y_max + margin};  // room for the legend below

  const Index front_faces =
      Index(std::count_if(normals.begin(), normals.end(), [&](const Vec3& n) { return n.dot(view) > 0; }));
  if (front_faces > options.max_vector_faces) {
    draw_raster(scene, mesh, positions, normals, loops, {view, light, right, up});
  } else {
    draw_vector(scene, mesh, positions, normals, loops, {view, light, right, up});
  }

  const double unit = 1.0 / pixels_per_unit(scene);  // world units per pixel
  // Labels at the nearest point of each loop (most likely visible), the base point, a legend.
  const double font = 18;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const SurfaceLoop& loop = loops[i];
    if (loop.vertices.size() < 3) continue;
    Index best = loop.vertices[loop.vertices.size() / 2];
    for (std::size_t k = 1; k + 1 < loop.vertices.size(); ++k)
      if (positions[std::size_t(loop.vertices[k])].dot(view) > positions[std::size_t(best)].dot(view))
        best = loop.vertices[k];
    Text label;
    label.position = screen(positions[std::size_t(best)]);
    label.text = names[i];
    label.size = font;
    label.bold = true;
    label.anchor = TextAnchor::Middle;
    label.baseline = TextBaseline::Bottom;
    label.color = categorical_color(int(i));
    scene.items.push_back(label);
  }
  if (base_vertex >= 0 && base_vertex < mesh.vertex_count()) {
    Style style;
    style.filled = true;
    style.fill = {0, 0, 0};
    style.stroke_width = 0;
    scene.items.push_back(Circle{screen(positions[std::size_t(base_vertex)]), 5 * unit, style});
  }
  double x = scene.view.x_min + 20 * unit;
  const double y = scene.view.y_min + 20 * unit;
  for (std::size_t i = 0; i < names.size(); ++i) {
    Style style;
    style.stroke = categorical_color(int(i));
    style.stroke_width = 4.0;
    scene.items.push_back(Polyline{{Vec2(x, y + 6 * unit), Vec2(x + 24 * unit, y + 6 * unit)}, style});
    Text label;
    label.position = Vec2(x + 30 * unit, y);
    label.text = names[i];
    label.size = font;
    label.color = categorical_color(int(i));
    scene.items.push_back(label);
    x += (40 + text_width(names[i], font)) * unit;
  }
  return scene;
}

}  // namespace erlangen::render
