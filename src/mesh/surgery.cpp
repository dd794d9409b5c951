#include "erlangen/mesh/surgery.hpp"

#include "erlangen/core/error.hpp"

#include <queue>

namespace erlangen {

CutMesh cut_along_edges(const HalfedgeMesh& mesh, const EdgeData<char>& cut) {
  // Each interior halfedge h names the corner at tail(h) in face(h). Walking counter-clockwise
  // around a vertex, the corner of h is separated from the previous corner by edge(h), so a new
  // wedge starts wherever edge(h) is cut or on the boundary.
  CutMesh result;
  std::vector<Index> corner_vertex(mesh.halfedge_count(), kInvalidIndex);
  for (Index v = 0; v < mesh.vertex_count(); ++v) {
    Index start = mesh.vertex_halfedge(v);
    if (!mesh.is_boundary_vertex(v)) {
      // Start right after a cut edge, if there is one, so no wedge wraps around the start.
      Index h = start;
      do {
        if (cut[HalfedgeMesh::edge(h)]) {
          start = h;
          break;
        }
        h = mesh.next_outgoing(h);
      } while (h != start);
    }
    Index wedge = kInvalidIndex;
    Index h = start;
    do {
      if (!mesh.is_boundary_halfedge(h)) {
        const Index e = HalfedgeMesh::edge(h);
        if (wedge == kInvalidIndex || cut[e] || mesh.is_boundary_edge(e)) {
          wedge = Index(result.original_vertex.size());
          result.original_vertex.push_back(v);
        }
        corner_vertex[h] = wedge;
      }
      h = mesh.next_outgoing(h);
    } while (h != start);
  }
  std::vector<Triangle> triangles(mesh.face_count());
  std::vector<Triangle> face_halfedges(mesh.face_count());
  std::vector<Index> halfedge_corner(mesh.halfedge_count(), kInvalidIndex);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Index h0 = mesh.face_halfedge(f), h1 = mesh.next(h0), h2 = mesh.next(h1);
    triangles[f] = {corner_vertex[h0], corner_vertex[h1], corner_vertex[h2]};
    face_halfedges[f] = {h0, h1, h2};
    for (int k = 0; k < 3; ++k) halfedge_corner[face_halfedges[f][k]] = 3 * f + k;
  }
  // Glue explicitly (not by vertex pairs), so a Delta-complex input cuts correctly too.
  std::vector<Index> corner_twin(3 * mesh.face_count(), kInvalidIndex);
  for (Index c = 0; c < Index(corner_twin.size()); ++c) {
    const Index h = face_halfedges[c / 3][c % 3];
    if (!cut[HalfedgeMesh::edge(h)]) corner_twin[c] = halfedge_corner[HalfedgeMesh::twin(h)];
  }
  result.mesh = HalfedgeMesh::from_glued_corners(triangles, Index(result.original_vertex.size()), corner_twin);
  // Interior halfedges correspond face by face; a new boundary halfedge maps to the twin of the
  // interior halfedge across from it.
  result.original_halfedge.assign(result.mesh.halfedge_count(), kInvalidIndex);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    Index h = result.mesh.face_halfedge(f);
    // from_triangles starts each face at its first corner.
    for (int k = 0; k < 3; ++k, h = result.mesh.next(h)) {
      result.original_halfedge[h] = face_halfedges[f][k];
      if (result.mesh.is_boundary_halfedge(HalfedgeMesh::twin(h)))
        result.original_halfedge[HalfedgeMesh::twin(h)] = HalfedgeMesh::twin(face_halfedges[f][k]);
    }
  }
  return result;
}

DoubleCover double_cover(const HalfedgeMesh& mesh) {
  if (mesh.boundary_loop_count() == 0)
    throw TopologyError("the double cover needs a surface with boundary; this one is closed");
  DoubleCover result;
  const Index n = mesh.vertex_count();
  result.original_vertex.resize(n);
  for (Index v = 0; v < n; ++v) result.original_vertex[v] = v;
  std::vector<Index> mirror(n);
  for (Index v = 0; v < n; ++v) {
    if (mesh.is_boundary_vertex(v)) {
      mirror[v] = v;
    } else {
      mirror[v] = Index(result.original_vertex.size());
      result.original_vertex.push_back(v);
    }
  }
  // Face f keeps corner k on halfedge h_k; mirror face F + f = (t0, t2, t1) has the reversed
  // halfedge of h_k as corner 2 - k. Interior edges glue within each copy, boundary edges glue
  // a face to its own mirror. Gluing explicitly keeps edges joining two boundary vertices apart.
  const Index F = mesh.face_count();
  std::vector<Triangle> triangles;
  triangles.reserve(2 * F);
  std::vector<Index> halfedge_corner(mesh.halfedge_count(), kInvalidIndex);
  for (Index f = 0; f < F; ++f) {
    triangles.push_back(mesh.face_vertices(f));
    Index h = mesh.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = mesh.next(h)) halfedge_corner[h] = 3 * f + k;
  }
  for (Index f = 0; f < F; ++f) {
    const Triangle t = mesh.face_vertices(f);
    triangles.push_back({mirror[t[0]], mirror[t[2]], mirror[t[1]]});
  }
  auto mirror_corner = [&](Index c) { return 3 * (F + c / 3) + (2 - c % 3); };
  std::vector<Index> corner_twin(6 * F);
  for (Index f = 0; f < F; ++f) {
    Index h = mesh.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = mesh.next(h)) {
      const Index c = 3 * f + k;
      const Index twin = HalfedgeMesh::twin(h);
      if (mesh.is_boundary_halfedge(twin)) {
        corner_twin[c] = mirror_corner(c);
        corner_twin[mirror_corner(c)] = c;
      } else {
        corner_twin[c] = halfedge_corner[twin];
        corner_twin[mirror_corner(c)] = mirror_corner(halfedge_corner[twin]);
      }
    }
  }
  result.mesh = HalfedgeMesh::from_glued_corners(triangles, Index(result.original_vertex.size()), corner_twin);
  result.original_face_count = mesh.face_count();
  // Corner c of the double (from_glued_corners starts face g at its corner 0) lies on the edge
  // of the input corner it was made from.
  std::vector<Index> corner_edge(3 * F);
  for (Index f = 0; f < F; ++f) {
    Index h = mesh.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = mesh.next(h)) corner_edge[3 * f + k] = HalfedgeMesh::edge(h);
  }
  result.original_edge.assign(result.mesh.edge_count(), kInvalidIndex);
  for (Index g = 0; g < 2 * F; ++g) {
    Index h = result.mesh.face_halfedge(g);
    for (int k = 0; k < 3; ++k, h = result.mesh.next(h)) {
      const Index input_corner = g < F ? 3 * g + k : 3 * (g - F) + (2 - k);
      result.original_edge[HalfedgeMesh::edge(h)] = corner_edge[input_corner];
    }
  }
  result.original_face.resize(2 * mesh.face_count());
  result.face_is_mirror.assign(2 * mesh.face_count(), 0);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    result.original_face[f] = result.original_face[f + mesh.face_count()] = f;
    result.face_is_mirror[f + mesh.face_count()] = 1;
  }
  return result;
}

std::vector<Index> boundary_loop_interior_halfedges(const HalfedgeMesh& mesh, Index loop) {
  std::vector<Index> ccw;
  const Index start = mesh.boundary_loop_halfedge(loop);
  Index h = start;
  do {
    ccw.push_back(HalfedgeMesh::twin(h));
    h = mesh.prev(h);
  } while (h != start);
  return ccw;
}

FaceData<Index> connected_components(const HalfedgeMesh& mesh, Index* component_count) {
  FaceData<Index> label(mesh, kInvalidIndex);
  Index count = 0;
  std::queue<Index> queue;
  for (Index seed = 0; seed < mesh.face_count(); ++seed) {
    if (label[seed] != kInvalidIndex) continue;
    label[seed] = count;
    queue.push(seed);
    while (!queue.empty()) {
      const Index f = queue.front();
      queue.pop();
      Index h = mesh.face_halfedge(f);
      for (int k = 0; k < 3; ++k, h = mesh.next(h)) {
        const Index g = mesh.face(HalfedgeMesh::twin(h));
        if (g != kInvalidIndex && label[g] == kInvalidIndex) {
          label[g] = count;
          queue.push(g);
        }
      }
    }
    ++count;
  }
  if (component_count) *component_count = count;
  return label;
}

Index central_face(const HalfedgeMesh& disk) {
  std::vector<char> seen(disk.face_count(), 0);
  std::queue<Index> queue;
  for (Index f = 0; f < disk.face_count(); ++f) {
    Index h = disk.face_halfedge(f);
    for (int k = 0; k < 3; ++k, h = disk.next(h))
      if (disk.is_boundary_halfedge(HalfedgeMesh::twin(h)) && !seen[f]) seen[f] = 1, queue.push(f);
  }
  if (queue.empty()) queue.push(0), seen[0] = 1;
  Index last = 0;
  while (!queue.empty()) {
    last = queue.front();
    queue.pop();
    Index h = disk.face_halfedge(last);
    for (int k = 0; k < 3; ++k, h = disk.next(h)) {
      const Index g = disk.face(HalfedgeMesh::twin(h));
      if (g != kInvalidIndex && !seen[g]) seen[g] = 1, queue.push(g);
    }
  }
  return last;
}

}  // namespace erlangen
