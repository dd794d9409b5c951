#include "erlangen/topology/basis_check.hpp"

#include "erlangen/mesh/surgery.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <unordered_map>

namespace erlangen {

namespace {

// One pass of a loop through a vertex: the outgoing halfedges towards where it came from and
// where it goes.
struct Passage {
  Index back;  // twin of the incoming halfedge
  Index out;
};

}  // namespace

std::vector<std::vector<int>> algebraic_intersection_matrix(const HalfedgeMesh& mesh,
                                                            const std::vector<SurfaceLoop>& loops) {
  const int count = int(loops.size());
  std::vector<std::vector<int>> matrix(count, std::vector<int>(count, 0));
  // Every passage, grouped by vertex: crossings happen only where loops share a vertex.
  struct Visit {
    Index vertex;
    int loop;
    Passage passage;
  };
  std::vector<Visit> visits;
  for (int i = 0; i < count; ++i) {
    const SurfaceLoop& loop = loops[i];
    const std::size_t n = loop.halfedges.size();
    for (std::size_t k = 0; k < n; ++k)
      visits.push_back({loop.vertices[k], i, {HalfedgeMesh::twin(loop.halfedges[(k + n - 1) % n]), loop.halfedges[k]}});
  }
  std::sort(visits.begin(), visits.end(), [](const Visit& x, const Visit& y) {
    return x.vertex != y.vertex ? x.vertex < y.vertex : x.loop < y.loop;
  });
  std::unordered_map<Index, Index> position;  // outgoing halfedge -> its place counter-clockwise
  for (std::size_t first = 0, last; first < visits.size(); first = last) {
    const Index v = visits[first].vertex;
    for (last = first + 1; last < visits.size() && visits[last].vertex == v; ++last) {
    }
    if (visits[last - 1].loop == visits[first].loop) continue;  // one loop only
    position.clear();
    Index degree = 0;
    for (Index h = mesh.vertex_halfedge(v), start = h;;) {
      position[h] = degree++;
      if ((h = mesh.next_outgoing(h)) == start) break;
    }
    for (std::size_t p = first; p < last; ++p)
      for (std::size_t q = first; q < last; ++q) {
        const Visit &a = visits[p], &b = visits[q];
        if (a.loop == b.loop) continue;
        const Passage &x = a.passage, &y = b.passage;
        if (y.out == x.out || y.out == x.back || y.back == x.out || y.back == x.back)
          throw std::invalid_argument("algebraic_intersection: the loops share an edge at vertex " + std::to_string(v));
        // Places counter-clockwise from x.out; the left of x is strictly between x.out and x.back.
        auto place = [&](Index h) { return (position.at(h) - position.at(x.out) + degree) % degree; };
        const bool out_left = place(y.out) < place(x.back), back_left = place(y.back) < place(x.back);
        if (out_left && !back_left) matrix[a.loop][b.loop] += 1;  // b from the right (back) to the left (out)
        if (!out_left && back_left) matrix[a.loop][b.loop] -= 1;
      }
  }
  return matrix;
}

int algebraic_intersection(const HalfedgeMesh& mesh, const SurfaceLoop& a, const SurfaceLoop& b) {
  return algebraic_intersection_matrix(mesh, {a, b})[0][1];
}

std::string loop_system_defect(const HalfedgeMesh& mesh, const std::vector<SurfaceLoop>& loops, Index base) {
  // The loop owning each vertex and edge, -1 for none (arrays, not maps: at high genus the
  // loops hold a large share of the mesh).
  std::vector<int> vertex_owner(mesh.vertex_count(), -1), edge_owner(mesh.edge_count(), -1);
  for (int i = 0; i < int(loops.size()); ++i) {
    const SurfaceLoop& loop = loops[i];
    const std::string name = "loop " + std::to_string(i);
    if (loop.halfedges.empty() || loop.vertices.size() != loop.halfedges.size() + 1)
      return name + " is empty or malformed";
    if (loop.vertices.front() != base || loop.vertices.back() != base)
      return name + " does not start and end at the base";
    for (std::size_t k = 0; k < loop.halfedges.size(); ++k) {
      const Index h = loop.halfedges[k];
      if (h < 0 || h >= mesh.halfedge_count() || mesh.tail(h) != loop.vertices[k] ||
          mesh.head(h) != loop.vertices[k + 1])
        return name + " is not an edge path at step " + std::to_string(k);
      int& owner = edge_owner[HalfedgeMesh::edge(h)];
      if (owner >= 0)
        return name + " reuses edge " + std::to_string(HalfedgeMesh::edge(h)) + " of loop " + std::to_string(owner);
      owner = i;
    }
    for (std::size_t k = 1; k + 1 < loop.vertices.size(); ++k) {
      const Index v = loop.vertices[k];
      if (v == base) return name + " passes through the base in its interior";
      int& owner = vertex_owner[v];  // v is an end of a checked halfedge, so in range
      if (owner >= 0)
        return name + " meets " + (owner == i ? "itself" : "loop " + std::to_string(owner)) + " at vertex " +
               std::to_string(v);
      owner = i;
    }
  }
  return {};
}

CutReading read_cut_along_loops(const HalfedgeMesh& mesh, const std::vector<SurfaceLoop>& loops,
                                const std::vector<std::string>& names, Index base) {
  EdgeData<char> cut(mesh, 0);
  // Which loop, and in which direction, runs along each halfedge: +(i + 1) along loops[i],
  // -(i + 1) against it, 0 on no loop (the names are spelled out per side only).
  std::vector<int> along(mesh.halfedge_count(), 0);
  for (std::size_t i = 0; i < loops.size(); ++i)
    for (Index h : loops[i].halfedges) {
      cut[HalfedgeMesh::edge(h)] = 1;
      along[h] = int(i) + 1;
      along[HalfedgeMesh::twin(h)] = -(int(i) + 1);
    }
  auto token = [&](int letter) -> std::string {
    if (letter == 0) return "?";
    const std::string& name = names[std::abs(letter) - 1];
    return letter > 0 ? name : name + "^-1";
  };
  const CutMesh cm = cut_along_edges(mesh, cut);
  CutReading reading;
  reading.euler_characteristic = cm.mesh.euler_characteristic();
  reading.boundary_loop_count = cm.mesh.boundary_loop_count();
  connected_components(cm.mesh, &reading.component_count);
  if (reading.boundary_loop_count != 1) return reading;

  // Counter-clockwise: the interior halfedges along the boundary, against the boundary's next().
  const std::vector<Index> ccw = boundary_loop_interior_halfedges(cm.mesh, 0);
  // Start at a base copy, then cut into sides at every base copy.
  std::size_t first = 0;
  while (first < ccw.size() && cm.original_vertex[cm.mesh.tail(ccw[first])] != base) ++first;
  if (first == ccw.size()) return reading;
  std::vector<int> letters;
  for (std::size_t k = 0; k < ccw.size(); ++k) {
    const Index g = ccw[(first + k) % ccw.size()];
    const int letter = along[cm.original_halfedge[g]];
    if (cm.original_vertex[cm.mesh.tail(g)] == base) letters.push_back(letter);
    else if (letters.back() != letter) letters.back() = 0;  // a side that changes loops midway: not a polygon of loops
  }
  std::vector<std::string> word;
  for (int letter : letters) word.push_back(token(letter));
  std::size_t rotation = 0;
  if (!names.empty())
    for (std::size_t k = 0; k < word.size(); ++k)
      if (word[k] == names[0]) {
        rotation = k;
        break;
      }
  for (std::size_t k = 0; k < word.size(); ++k) reading.word.push_back(word[(rotation + k) % word.size()]);
  for (const auto& t : reading.word) reading.word_string += (reading.word_string.empty() ? "" : " ") + t;
  return reading;
}

}  // namespace erlangen
