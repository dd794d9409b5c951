// The only translation unit that includes CGAL.
#include "implicit_surface_mesher.hpp"

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_with_circumcenter_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Robust_circumcenter_traits_3.h>
#include <CGAL/Surface_mesh_cell_base_3.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_vertex_base_3.h>
#include <CGAL/make_surface_mesh.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

namespace erlangen::generate {

namespace {

// CGAL's Surface_mesh_default_triangulation_3 with time-stamped vertices and cells. Without the
// stamps, handles compare by address, and the mesher's queue of bad facets (ordered by quality,
// then by cell handle) refines in an order that depends on the heap layout: the same call gave
// different meshes in the release and the sanitizer builds, and even after other allocations in
// one process. With Has_timestamp, Compact_container compares (and hashes) handles by creation
// order, as CGAL's Mesh_3 does for the same reason, so the mesh is a function of the input alone.
template <class Base>
class TimeStamped : public Base {
 public:
  using Has_timestamp = CGAL::Tag_true;
  template <class Tds>
  struct Rebind_TDS {
    using Other = TimeStamped<typename Base::template Rebind_TDS<Tds>::Other>;
  };
  using Base::Base;
  std::size_t time_stamp() const { return time_stamp_; }
  void set_time_stamp(const std::size_t& stamp) { time_stamp_ = stamp; }

 private:
  std::size_t time_stamp_ = std::size_t(-1);
};

using Kernel = CGAL::Robust_circumcenter_traits_3<CGAL::Exact_predicates_inexact_constructions_kernel>;
using VertexBase = TimeStamped<CGAL::Surface_mesh_vertex_base_3<Kernel>>;
using CellBase = TimeStamped<
    CGAL::Delaunay_triangulation_cell_base_with_circumcenter_3<Kernel, CGAL::Surface_mesh_cell_base_3<Kernel>>>;
using Tr = CGAL::Delaunay_triangulation_3<Kernel, CGAL::Triangulation_data_structure_3<VertexBase, CellBase>>;
using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
using Gt = Tr::Geom_traits;
using Point = Gt::Point_3;

// A surface point on the segment from an inside point a to an outside point b, by bisection.
Vec3 bisect(const std::function<double(const Vec3&)>& f, Vec3 a, Vec3 b) {
  for (int i = 0; i < 60; ++i) {
    const Vec3 m = 0.5 * (a + b);
    (f(m) < 0 ? a : b) = m;
  }
  return 0.5 * (a + b);
}

}  // namespace

TriangleMesh mesh_implicit_surface(const ImplicitSurface& surface, double facet_size, double min_angle_degrees) {
  const auto& f = surface.value;
  auto function = [&f](const Point& p) { return f(Vec3(p.x(), p.y(), p.z())); };
  using Function = decltype(function);
  const Point c(surface.center.x(), surface.center.y(), surface.center.z());
  const CGAL::Implicit_surface_3<Gt, Function> implicit(
      function, Gt::Sphere_3(c, surface.bounding_radius * surface.bounding_radius), 1e-6);

  // CGAL would pick initial points with its global random generator, so results would depend
  // on earlier calls; fixed rays (a Fibonacci set of directions) from every inside point instead.
  Tr triangulation;
  std::vector<Vec3> starts{surface.center};
  starts.insert(starts.end(), surface.seeds.begin(), surface.seeds.end());
  const int rays = 24;
  for (const Vec3& start : starts) {
    for (int k = 0; k < rays; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / rays;
      const double phi = k * std::numbers::pi * (3.0 - std::sqrt(5.0));
      const Vec3 dir(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
      // Twice the diameter away is outside the ball, hence outside the surface.
      const Vec3 p = bisect(f, start, surface.center + 2.0 * surface.bounding_radius * dir);
      triangulation.insert(Point(p.x(), p.y(), p.z()));
    }
  }

  C2t3 complex(triangulation);
  const CGAL::Surface_mesh_default_criteria_3<Tr> criteria(min_angle_degrees, facet_size, 0.3 * facet_size);
  CGAL::make_surface_mesh(complex, implicit, criteria, CGAL::Manifold_tag(), 0);

  TriangleMesh mesh;
  std::map<Tr::Vertex_handle, Index> index;
  for (auto v = complex.vertices_begin(); v != complex.vertices_end(); ++v) {
    index.emplace(v, Index(mesh.positions.size()));
    const Point& p = v->point();
    mesh.positions.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto facet = complex.facets_begin(); facet != complex.facets_end(); ++facet) {
    const Tr::Cell_handle cell = facet->first;
    const int opposite = facet->second;
    Triangle t{};
    for (int k = 0; k < 3; ++k) t[k] = index.at(cell->vertex(Tr::vertex_triple_index(opposite, k)));
    mesh.triangles.push_back(t);
  }
  if (mesh.triangles.empty()) throw std::runtime_error("implicit surface mesher produced no facets");
  return mesh;
}

}  // namespace erlangen::generate
