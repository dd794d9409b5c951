// Internal: coarse meshing of a smooth implicit surface with CGAL's surface mesher. This header
// deliberately does not include CGAL; only implicit_surface_mesher.cpp does.
#pragma once

#include "surface_kinds.hpp"

#include <functional>
#include <vector>

namespace erlangen::generate {

struct ImplicitSurface {
  std::function<double(const Vec3&)> value;  // < 0 inside, > 0 outside, 0 on the surface
  Vec3 center;                               // inside (value < 0): centre of the bounding ball
  double bounding_radius = 1.0;              // the surface lies strictly inside the ball
  // Further inside points: rays from each find initial surface points, so every part of the
  // surface is seeded, not only what is visible from `center`.
  std::vector<Vec3> seeds;
};

// A closed manifold mesh of {value = 0} with facets of circumradius <= facet_size and corner
// angles >= min_angle_degrees (CGAL's surface mesher, Manifold_tag). Orientation is whatever CGAL
// produced; the caller orients it. Deterministic: initial points come from fixed rays, not
// CGAL's global random generator, and handles are ordered by creation, not by address.
// \throw std::runtime_error if the mesher yields no facets.
TriangleMesh mesh_implicit_surface(const ImplicitSurface& surface, double facet_size, double min_angle_degrees = 30.0);

}  // namespace erlangen::generate
