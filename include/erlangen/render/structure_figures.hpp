// The figures of a SurfaceStructure (paper Figs. 2-5), and the domain meshes textured with them.
//   genus 0   sphere.svg/.png: the spherical image coloured by cube chart (a double's mirror half
//             lighter, its boundary curves black)
//   genus 1   flat_cover.svg/.png: 3x3 tiles of the universal cover; domain_flat.obj
//   genus>=2  surface.svg/.png (the loops on the surface; needs positions), poincare.svg/.png and
//             klein.svg/.png (the universal cover), poincare_geodesic.svg/.png (the geodesic
//             domain); domain_poincare.obj and domain_klein.obj
#pragma once

#include "erlangen/render/canvas.hpp"
#include "erlangen/structure/surface_structure.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace erlangen::render {

// The spherical image seen from a fixed direction, coloured by chart.
Scene sphere_figure(const SphericalStructure& sphere);
// The 3x3 block of the flat cover (a double's boundary curves red); the scene's square view box
// is the texture square of domain_flat.obj.
Scene flat_cover_figure(const FlatStructure& flat, bool doubled);

// Writes every figure of an ok result (and the domain meshes textured with them) into `folder`;
// returns the names written, in the order structure.json lists them. Serial drawing is spread
// over two threads. \throw Error when a file cannot be written.
std::vector<std::string> write_structure_figures(const SurfaceStructure& s, const std::filesystem::path& folder);

}  // namespace erlangen::render
