// The breadth-first walk over the faces of a topological disk that every development follows
// (flat with frames, flat positions in double / long double / quad, hyperbolic frames): each
// face is entered once, across an edge from a face entered before it, so the spanning tree of
// faces is the same whatever is developed along it and errors grow with its depth alike.
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"

#include <queue>
#include <vector>

namespace erlangen {

// Calls visit(from, into) once for every face of `disk` but `root_face`, in breadth-first order:
// `from` is a halfedge of a face already entered and `into` = twin(from) the halfedge of the new
// face across their shared edge. The root face itself is the caller's to place first.
template <typename Visit>
void for_each_face_breadth_first(const HalfedgeMesh& disk, Index root_face, Visit&& visit) {
  std::vector<char> done(disk.face_count(), 0);
  std::queue<Index> queue;
  done[root_face] = 1;
  queue.push(root_face);
  while (!queue.empty()) {
    const Index f = queue.front();
    queue.pop();
    Index h = disk.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = disk.next(h)) {
      const Index t = HalfedgeMesh::twin(h);
      const Index g = disk.face(t);
      if (g == kInvalidIndex || done[g]) continue;
      done[g] = 1;
      visit(h, t);
      queue.push(g);
    }
  }
}

}  // namespace erlangen
