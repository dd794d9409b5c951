// A long thin tube grown out of a surface at one vertex, as scans have them (a tail, a finger, a
// thin handle): the vertex's star is replaced by a prism over its link, `length_over_radius` times
// as long as the link is wide, closed by a cone. Such a tube is conformally an annulus of modulus
// ~ length / (2 pi radius), so every uniformization metric shrinks its far end by ~ e^(-length/radius):
// the surfaces on which a flow or a layout meets the limits of double (and quadruple) precision.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

namespace erlangen {

// `vertex` must be an interior vertex of the triangle soup `surface` (a closed fan of faces,
// consistently oriented). Rings are spaced by the link's side length, so the tube's triangles are
// about equilateral. \throw std::invalid_argument otherwise.
PolygonSoup with_protrusion(const PolygonSoup& surface, Index vertex, double length_over_radius);

}  // namespace erlangen
