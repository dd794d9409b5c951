#include "erlangen/structure/affine_atlas.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace erlangen {

namespace {

// A chart from disk faces, each moved by a translation: vertex copies that disagree (by more
// than a thousandth of |w1|, far above layout error and far below any lattice vector) are dropped.
template <typename Real>
AffineChart make_chart(const std::string& name, const FundamentalDomain& domain,
                       const std::vector<PlanarPoint<Real>>& position,
                       const std::vector<std::pair<Index, PlanarPoint<Real>>>& placed_faces, double scale) {
  using Point = PlanarPoint<Real>;
  const HalfedgeMesh& disk = domain.disk;
  std::unordered_map<Index, Point> coordinate;
  std::unordered_map<Index, char> conflict;
  for (const auto& [f, t] : placed_faces)
    for (Index dv : disk.face_vertices(f)) {
      const Index v = domain.surface_vertex[dv];
      const Point p = position[dv] + t;
      const auto [it, inserted] = coordinate.emplace(v, p);
      if (!inserted && double((it->second - p).squaredNorm()) > 1e-6 * scale * scale) conflict[v] = 1;
    }
  AffineChart chart;
  chart.name = name;
  std::vector<Index> vertices;
  for (const auto& [v, p] : coordinate)
    if (!conflict.count(v)) vertices.push_back(v);
  std::sort(vertices.begin(), vertices.end());
  for (Index v : vertices) {
    const Point& p = coordinate.at(v);
    chart.vertices.push_back(v), chart.coordinates.emplace_back(double(p.x()), double(p.y()));
  }
  std::vector<char> seen(disk.face_count(), 0);
  for (const auto& [f, t] : placed_faces) {
    if (seen[f]) continue;
    seen[f] = 1;
    const Triangle tri = disk.face_vertices(f);
    Point q[3];
    bool inside = true;
    for (int k = 0; k < 3 && inside; ++k) {
      const Index v = domain.surface_vertex[tri[k]];
      inside = coordinate.count(v) && !conflict.count(v);
      if (inside) q[k] = coordinate.at(v);
    }
    if (!inside) continue;
    const Point u = q[1] - q[0], w = q[2] - q[0];
    if (u.x() * w.y() - u.y() * w.x() <= 0) {
      chart.folded_faces.push_back(f);
      continue;
    }
    chart.faces.push_back(f);
  }
  std::sort(chart.faces.begin(), chart.faces.end());
  std::sort(chart.folded_faces.begin(), chart.folded_faces.end());
  return chart;
}

// Disk faces with a vertex among `vertices`.
std::vector<Index> faces_touching(const HalfedgeMesh& disk, const std::vector<char>& vertices) {
  std::vector<Index> faces;
  for (Index f = 0; f < disk.face_count(); ++f)
    for (Index v : disk.face_vertices(f))
      if (vertices[v]) {
        faces.push_back(f);
        break;
      }
  return faces;
}

template <typename Real>
AffineAtlas atlas_from_positions(const FundamentalDomain& domain, const std::vector<PlanarPoint<Real>>& position,
                                 const FlatLattice& lattice) {
  using Point = PlanarPoint<Real>;
  // The deck translation m w1 + n w2 in the positions' precision.
  const auto deck = [&](const std::array<long long, 2>& mn) -> Point {
    return exact_lattice_vector(lattice, mn).template cast<Real>();
  };
  const auto rounded = [](const Point& p) -> Eigen::Vector2d { return {double(p.x()), double(p.y())}; };
  const HalfedgeMesh& disk = domain.disk;
  const double scale = std::abs(lattice.w1);
  AffineAtlas atlas;
  {
    std::vector<std::pair<Index, Point>> all;
    for (Index f = 0; f < disk.face_count(); ++f) all.emplace_back(f, Point::Zero());
    atlas.charts.push_back(make_chart<Real>("domain", domain, position, all, scale));
  }
  auto side_vertex_mask = [&](const DomainSide& side) {
    std::vector<char> mask(disk.vertex_count(), 0);
    for (Index h : side.halfedges) mask[disk.tail(h)] = mask[disk.head(h)] = 1;
    return mask;
  };
  for (std::size_t s = 0; s < domain.sides.size(); ++s) {
    const DomainSide& side = domain.sides[s];
    if (side.reversed) continue;
    const DomainSide& partner = domain.sides[side.partner];
    // Snap to the lattice vector it is (to rounding), so every chart uses exact deck translations.
    const Point side_deck =
        deck(nearest_lattice_vector(lattice, rounded(lattice.side_translation[s].template cast<Real>())));
    std::vector<std::pair<Index, Point>> placed;
    for (Index f : faces_touching(disk, side_vertex_mask(side))) placed.emplace_back(f, Point::Zero());
    for (Index f : faces_touching(disk, side_vertex_mask(partner))) placed.emplace_back(f, side_deck);
    atlas.charts.push_back(make_chart<Real>("side " + side.label, domain, position, placed, scale));
  }
  {
    // Every copy of the base vertex moved onto the first one (the start of side a1).
    const Index base = domain.surface_vertex[disk.tail(domain.sides[0].halfedges[0])];
    const Point c0 = position[disk.tail(domain.sides[0].halfedges[0])];
    std::vector<std::pair<Index, Point>> placed;
    for (Index f = 0; f < disk.face_count(); ++f)
      for (Index dv : disk.face_vertices(f))
        if (domain.surface_vertex[dv] == base) {
          placed.emplace_back(f, deck(nearest_lattice_vector(lattice, rounded(Point(c0 - position[dv])))));
          break;
        }
    atlas.charts.push_back(make_chart<Real>("corner", domain, position, placed, scale));
  }

  std::vector<char> covered(disk.face_count(), 0);
  for (const AffineChart& chart : atlas.charts) {
    for (Index f : chart.faces) covered[f] = 1;
    atlas.folded_faces += Index(chart.folded_faces.size());
    if (!chart.folded_faces.empty() && atlas.first_folded_face == kInvalidIndex)
      atlas.first_folded_face = chart.folded_faces.front();
  }
  atlas.uncovered_faces = Index(std::count(covered.begin(), covered.end(), 0));
  const auto first_uncovered = std::find(covered.begin(), covered.end(), 0);
  if (first_uncovered != covered.end()) atlas.first_uncovered_face = Index(first_uncovered - covered.begin());

  for (int i = 0; i < int(atlas.charts.size()); ++i)
    for (int j = i + 1; j < int(atlas.charts.size()); ++j) {
      const AffineChart &a = atlas.charts[i], &b = atlas.charts[j];
      std::map<std::array<long long, 2>, AffineTransition> by_vector;
      std::size_t q = 0;
      for (std::size_t p = 0; p < a.vertices.size(); ++p) {
        while (q < b.vertices.size() && b.vertices[q] < a.vertices[p]) ++q;
        if (q == b.vertices.size() || b.vertices[q] != a.vertices[p]) continue;
        const Eigen::Vector2d d = b.coordinates[q] - a.coordinates[p];
        const std::array<long long, 2> mn = nearest_lattice_vector(lattice, d);
        AffineTransition& tr = by_vector[mn];
        tr.from = i, tr.to = j, tr.lattice = mn;
        tr.matrix = affine_translation(lattice_vector(lattice, mn));
        ++tr.shared_vertices;
        tr.max_residual = std::max(tr.max_residual, (d - lattice_vector(lattice, mn)).norm() / scale);
      }
      for (const auto& [mn, tr] : by_vector) {
        atlas.transitions.push_back(tr);
        atlas.max_transition_residual = std::max(atlas.max_transition_residual, tr.max_residual);
      }
    }
  return atlas;
}

}  // namespace

AffineAtlas affine_atlas(const FundamentalDomain& domain, const std::vector<Eigen::Vector2d>& position,
                         const FlatLattice& lattice) {
  return atlas_from_positions<double>(domain, position, lattice);
}

AffineAtlas affine_atlas(const FundamentalDomain& domain, const std::vector<QuadPoint2>& position,
                         const FlatLattice& lattice) {
  return atlas_from_positions<Quad>(domain, position, lattice);
}

Outcome AffineAtlas::outcome() const {
  if (uncovered_faces == 0 && folded_faces == 0) return Outcome::success();
  return Outcome::failure(Status::PrecisionLost, "the flat atlas lost precision: " + std::to_string(uncovered_faces) +
                                                     " faces in no chart and " + std::to_string(folded_faces) +
                                                     " folded in a chart");
}

}  // namespace erlangen
