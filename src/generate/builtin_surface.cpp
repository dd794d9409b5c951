// Dispatch, validation and naming for the built-in surfaces; the geometry is in one file per
// kind (sphere.cpp, torus.cpp, genus_surface.cpp, planar.cpp, pants.cpp).
//
// Face counts. Every kind has a family of resolutions and the generator takes the member whose
// face count is closest to target_faces:
//   sphere   20 n^2 (n-sected icosahedron); if that is more than 5% off, 8 n^2 (octahedron)
//            when closer. Within 10% for every target >= 1000.
//   torus    2 columns rows, rows even: within ~1% (rounding of one count).
//   genus    coarse * n^2, n = round(sqrt(target / (800 (g + 1)))), the coarse CGAL mesh resized
//            until within 3% (else the closest of 14 attempts); the angle bound drops from
//            30 to 25 degrees where 30 cannot get that coarse (genus 6-8 near 1000 faces).
//            Within 4% for every genus at 1000 faces.
//   disk     6 n^2: within 10% for targets >= 600.
//   annulus  2 columns bands: within ~1%.
//   pants    20 n^2 - 15 k^2 with 0.3 n <= k <= 0.5 n: within 10% for targets >= 1000 (9% at
//            1259 is the worst seen), within ~1% from 10k faces.
#include "erlangen/generate/builtin_surface.hpp"

#include "surface_kinds.hpp"

#include <numeric>
#include <cmath>
#include <stdexcept>

namespace erlangen {

namespace {

void validate(const SurfaceOptions& o) {
  if (o.target_faces < 100 || o.target_faces > 50'000'000)
    throw std::invalid_argument("target_faces must be in 100..50000000, got " + std::to_string(o.target_faces));
  switch (o.kind) {
    case SurfaceKind::Genus:
      if (o.genus < 2 || o.genus > 8)
        throw std::invalid_argument("genus must be in 2..8, got " + std::to_string(o.genus));
      break;
    case SurfaceKind::Torus:
      if (!(o.minor_radius > 0 && o.minor_radius < o.major_radius && std::isfinite(o.major_radius)))
        throw std::invalid_argument("torus radii must satisfy 0 < minor_radius < major_radius, got minor_radius " +
                                    std::to_string(o.minor_radius) + " and major_radius " +
                                    std::to_string(o.major_radius));
      break;
    case SurfaceKind::Annulus:
      if (!(o.inner_radius > 0 && o.inner_radius < 1))
        throw std::invalid_argument("inner_radius must be in (0, 1), got " + std::to_string(o.inner_radius));
      break;
    default: break;
  }
}

std::string description(const SurfaceOptions& o) {
  switch (o.kind) {
    case SurfaceKind::Sphere: return "unit sphere";
    case SurfaceKind::Torus:
      return "torus (R = " + std::to_string(o.major_radius) + ", r = " + std::to_string(o.minor_radius) + ")";
    case SurfaceKind::Genus: return "genus-" + std::to_string(o.genus) + " surface";
    case SurfaceKind::Disk: return "unit disk";
    case SurfaceKind::Annulus: return "annulus (inner radius " + std::to_string(o.inner_radius) + ")";
    case SurfaceKind::Pants: return "pair of pants";
  }
  return "surface";
}

}  // namespace

PolygonSoup generate_surface(const SurfaceOptions& options) {
  validate(options);
  const long target = options.target_faces;
  generate::TriangleMesh mesh;
  switch (options.kind) {
    case SurfaceKind::Sphere: mesh = generate::make_sphere(target); break;
    case SurfaceKind::Torus: mesh = generate::make_torus(target, options.major_radius, options.minor_radius); break;
    case SurfaceKind::Genus: mesh = generate::make_genus_surface(target, options.genus); break;
    case SurfaceKind::Disk: mesh = generate::make_disk(target); break;
    case SurfaceKind::Annulus: mesh = generate::make_annulus(target, options.inner_radius); break;
    case SurfaceKind::Pants: mesh = generate::make_pants(target); break;
  }

  PolygonSoup soup;
  const std::size_t T = mesh.triangles.size();
  soup.source = "built-in " + description(options) + " (" + std::to_string(T) + " faces)";
  soup.positions = std::move(mesh.positions);
  soup.triangles = std::move(mesh.triangles);
  soup.triangle_polygon.resize(T);
  std::iota(soup.triangle_polygon.begin(), soup.triangle_polygon.end(), Index(0));
  soup.triangle_line.assign(T, 0);
  soup.polygon_count = Index(T);
  return soup;
}

SurfaceKind surface_kind_from_name(const std::string& name) {
  for (SurfaceKind kind : {SurfaceKind::Sphere, SurfaceKind::Torus, SurfaceKind::Genus, SurfaceKind::Disk,
                           SurfaceKind::Annulus, SurfaceKind::Pants})
    if (surface_kind_name(kind) == name) return kind;
  throw std::invalid_argument("unknown surface kind '" + name +
                              "' (expected sphere, torus, genus, disk, annulus or pants)");
}

std::string surface_kind_name(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::Sphere: return "sphere";
    case SurfaceKind::Torus: return "torus";
    case SurfaceKind::Genus: return "genus";
    case SurfaceKind::Disk: return "disk";
    case SurfaceKind::Annulus: return "annulus";
    case SurfaceKind::Pants: return "pants";
  }
  return "unknown";
}

}  // namespace erlangen
