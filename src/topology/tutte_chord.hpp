// Internal to the topology stages: an edge path across a disk that follows a straight chord of
// its Tutte embedding. The canonical basis routes every new loop this way: in a convex embedding
// the chord between two boundary points keeps to the middle of the disk, so loops added one after
// another do not squeeze into ever thinner lanes beside the earlier ones (which shortest paths
// do: they hug the walls).
#pragma once

#include "erlangen/mesh/halfedge_mesh.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace erlangen::detail {

// Tutte's embedding of the component of `disk` holding vertex `seed`: the boundary on the unit
// circle by arc length (`length` of a disk halfedge), counter-clockwise faces, the interior by
// the uniform barycentric system (always an embedding, Floater 1997, even with chords since
// the circle is strictly convex). `failure` is non-empty when the component is not a disk.
struct DiskEmbedding {
  std::vector<Eigen::Vector2d> position;  // per disk vertex (zero outside the component)
  std::vector<char> member, boundary;     // per disk vertex
  Index faces = 0;                        // of the component
  std::string failure;
};
DiskEmbedding tutte_embedding(const HalfedgeMesh& disk, Index seed,
                              const std::function<double(Index halfedge)>& length);

struct ChordPath {
  std::vector<Index> halfedges;  // of the disk, from `from` to `to`; empty on failure
  std::string failure;           // why, when empty
};

// `disk` may have several components; the one containing `to` is used. It must be a disk (one
// boundary loop, Euler characteristic 1); `to` lies on its boundary. `from` lists candidate
// start vertices (copies of one vertex); the one in that component is used, on its boundary or
// inside. The chord is the straight segment in tutte_embedding(). The path visits, for every
// edge the chord crosses, an endpoint of that edge inside the disk (consecutive choices share a
// face, so they are joined by an edge), with cycles removed: it stays in the strip of faces the
// chord crosses, so it is homotopic to the chord. Needs an interior endpoint on every crossed
// edge: split the edges joining two boundary vertices first.
ChordPath tutte_chord_path(const HalfedgeMesh& disk, const std::vector<Index>& from, Index to,
                           const std::function<double(Index halfedge)>& length);

}  // namespace erlangen::detail
