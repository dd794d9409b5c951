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

}  // namespace

Scene surface_figure(const HalfedgeMesh& mesh, const std::vector<Vec3>& positions, const std::vector<SurfaceLoop>& loops,
                     const std::vector<std::string>& names, Index base_vertex, const SurfaceFigureOptions& options) {
  if (Index(positions.size()) != mesh.vertex_count()) throw std::invalid_argument("surface_figure: positions do not fit the mesh");
  if (names.size() != loops.size()) throw std::invalid_argument("surface_figure: one name per loop is needed");
  const Vec3 view = options.view_direction.normalized();
  const Vec3 light = options.light_direction.normalized();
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

  std::vector<Item> items;
  std::vector<Painted> order;
  std::vector<char> front(std::size_t(mesh.face_count()), 0);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    const Vec3 &a = positions[std::size_t(t[0])], &b = positions[std::size_t(t[1])], &c = positions[std::size_t(t[2])];
    const Vec3 n = (b - a).cross(c - a);
    const double length = n.norm();
    if (!(length > 0) || n.dot(view) <= 0) continue;  // back face (or degenerate)
    front[std::size_t(f)] = 1;
    const double lambert = std::max(0.0, n.dot(light) / length);
    Style style;
    style.filled = true;
    style.fill = shaded(0.35 + 0.65 * lambert);
    style.stroke = style.fill;  // a hairline in the fill colour closes the seams between faces
    style.stroke_width = 0.5;
    items.push_back(Polygon{{screen(a), screen(b), screen(c)}, style});
    order.push_back({(a + b + c).dot(view) / 3, items.size() - 1});
  }
  // Loop edges beside a visible face, in front of it: lifted by about one edge length, since a
  // neighbouring face's centroid can lie that much nearer than the edge's midpoint.
  double lift = 0;
  for (Index e = 0; e < mesh.edge_count(); ++e)
    lift += (positions[std::size_t(mesh.tail(2 * e))] - positions[std::size_t(mesh.head(2 * e))]).norm();
  lift /= double(std::max<Index>(1, mesh.edge_count()));
  for (std::size_t i = 0; i < loops.size(); ++i)
    for (Index h : loops[i].halfedges) {
      const Index f = mesh.face(h), g = mesh.face(HalfedgeMesh::twin(h));
      if (!(f != kInvalidIndex && front[std::size_t(f)]) && !(g != kInvalidIndex && front[std::size_t(g)])) continue;
      const Vec3 &a = positions[std::size_t(mesh.tail(h))], &b = positions[std::size_t(mesh.head(h))];
      Style style;
      style.stroke = categorical_color(int(i));
      style.stroke_width = 3.0;
      items.push_back(Polyline{{screen(a), screen(b)}, style});
      order.push_back({(a + b).dot(view) / 2 + lift, items.size() - 1});
    }
  std::stable_sort(order.begin(), order.end(), [](const Painted& x, const Painted& y) { return x.depth < y.depth; });
  for (const Painted& p : order) scene.items.push_back(std::move(items[p.item]));

  const double unit = 1.0 / pixels_per_unit(scene);  // world units per pixel
  // Labels at the nearest point of each loop (most likely visible), the base point, a legend.
  const double font = 18;
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const SurfaceLoop& loop = loops[i];
    if (loop.vertices.size() < 3) continue;
    Index best = loop.vertices[loop.vertices.size() / 2];
    for (std::size_t k = 1; k + 1 < loop.vertices.size(); ++k)
      if (positions[std::size_t(loop.vertices[k])].dot(view) > positions[std::size_t(best)].dot(view)) best = loop.vertices[k];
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
