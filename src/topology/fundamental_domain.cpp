#include "erlangen/topology/fundamental_domain.hpp"

#include "erlangen/mesh/surgery.hpp"

#include <stdexcept>
#include <unordered_map>

namespace erlangen {

FundamentalDomain fundamental_domain(const CanonicalBasis& basis) {
  if (basis.status != CanonicalBasisStatus::Ok)
    throw std::invalid_argument("fundamental_domain: the basis was not computed: " + basis.reason);
  const HalfedgeMesh& mesh = basis.refined.mesh;
  EdgeData<char> cut(mesh, 0);
  std::unordered_map<Index, std::pair<int, bool>> along;  // surface halfedge -> (loop, reversed)
  for (int i = 0; i < int(basis.loops.size()); ++i)
    for (Index h : basis.loops[i].halfedges) {
      cut[HalfedgeMesh::edge(h)] = 1;
      along[h] = {i, false};
      along[HalfedgeMesh::twin(h)] = {i, true};
    }
  CutMesh cm = cut_along_edges(mesh, cut);
  FundamentalDomain domain;
  if (cm.mesh.boundary_loop_count() != 1 || cm.mesh.euler_characteristic() != 1)
    throw std::invalid_argument("fundamental_domain: the cut is not a disk");

  const std::vector<Index> ccw = boundary_loop_interior_halfedges(cm.mesh, 0);
  std::vector<DomainSide> sides;
  const std::size_t L = ccw.size();
  std::size_t first = 0;
  while (first < L && cm.original_vertex[cm.mesh.tail(ccw[first])] != basis.base_vertex) ++first;
  for (std::size_t k = 0; k < L; ++k) {
    const Index g = ccw[(first + k) % L];
    if (cm.original_vertex[cm.mesh.tail(g)] == basis.base_vertex) {
      const auto [loop, rev] = along.at(cm.original_halfedge[g]);
      sides.push_back({basis.names[loop] + (rev ? "^-1" : ""), loop, rev, {}, -1});
    }
    sides.back().halfedges.push_back(g);
  }
  if (sides.size() != 2 * basis.loops.size())
    throw std::invalid_argument("fundamental_domain: the boundary has " + std::to_string(sides.size()) + " sides");
  std::size_t a1 = 0;
  while (a1 < sides.size() && !(sides[a1].loop == 0 && !sides[a1].reversed)) ++a1;
  for (std::size_t k = 0; k < sides.size(); ++k) domain.sides.push_back(std::move(sides[(a1 + k) % sides.size()]));
  for (std::size_t k = 0; k < domain.sides.size(); ++k)
    for (std::size_t j = 0; j < domain.sides.size(); ++j)
      if (j != k && domain.sides[j].loop == domain.sides[k].loop) domain.sides[k].partner = int(j);
  domain.disk = std::move(cm.mesh);
  domain.surface_vertex = std::move(cm.original_vertex);
  domain.surface_halfedge = std::move(cm.original_halfedge);
  return domain;
}

std::string boundary_word(const FundamentalDomain& domain) {
  std::string s;
  for (const DomainSide& side : domain.sides) s += (s.empty() ? "" : " ") + side.label;
  return s;
}

std::vector<Index> boundary_cycle(const FundamentalDomain& domain) {
  std::vector<Index> cycle;
  for (const DomainSide& side : domain.sides)
    for (Index h : side.halfedges) cycle.push_back(domain.disk.tail(h));
  return cycle;
}

}  // namespace erlangen
