// Built-in test surfaces: near-equilateral triangle meshes of classic shapes at a requested face
// count, for demos, tests and benchmarks.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <string>

namespace erlangen {

enum class SurfaceKind {
  Sphere,   // unit sphere, genus 0
  Torus,    // torus of revolution with radii (major_radius, minor_radius), genus 1
  Genus,    // smooth closed surface of genus 2..8 (`genus`)
  Disk,     // planar unit disk, one boundary loop
  Annulus,  // planar annulus, radii inner_radius..1, two boundary loops
  Pants,    // pair of pants: sphere with three boundary loops
};

struct SurfaceOptions {
  SurfaceKind kind = SurfaceKind::Genus;
  long target_faces = 10000;  // the result has this many faces within a few percent; 1k..2M+
  int genus = 2;              // SurfaceKind::Genus only, 2..8
  double major_radius = 1.0;  // Torus
  double minor_radius = 0.4;  // Torus
  double inner_radius = 0.4;  // Annulus
};

// Positions and consistently (outward) oriented triangles; `source` describes the surface.
// Each kind has a family of resolutions and the one closest to target_faces is used; the
// per-kind rules (within 10% from 1000 faces) are listed in src/generate/builtin_surface.cpp.
// \throw std::invalid_argument for options out of range.
PolygonSoup generate_surface(const SurfaceOptions& options);

// "sphere", "torus", "genus", "disk", "annulus", "pants" <-> SurfaceKind.
SurfaceKind surface_kind_from_name(const std::string& name);  // \throw std::invalid_argument
std::string surface_kind_name(SurfaceKind kind);

}  // namespace erlangen
