// canonical_basis(), the driver: a one-vertex loop system seeded by a tree-cotree (steps 1-6), its
// schema brought to the canonical word by cut and paste (7), the loops shortened (7b) and named
// (8), and the result verified independently (9). The refined mesh and its searches are in
// canonical_basis_refiner, the schema's words in canonical_basis_schema, the medial rays and
// diagonals in canonical_basis_routes.
#include "erlangen/topology/canonical_basis.hpp"

#include "canonical_basis_refiner.hpp"
#include "canonical_basis_routes.hpp"
#include "canonical_basis_schema.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/topology/basis_check.hpp"
#include "mesh_dijkstra.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace erlangen {

std::vector<std::string> generator_names(int genus) {
  std::vector<std::string> names;
  for (int i = 1; i <= genus; ++i) {
    names.push_back("a" + std::to_string(i));
    names.push_back("b" + std::to_string(i));
  }
  return names;
}

std::string relation_string(int genus) {
  std::string s;
  for (int i = 1; i <= genus; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    s += (s.empty() ? "" : " ") + a + " " + b + " " + a + "^-1 " + b + "^-1";
  }
  return s;
}

std::string canonical_basis_status_message(CanonicalBasisStatus status) {
  switch (status) {
    case CanonicalBasisStatus::Ok: return "ok";
    case CanonicalBasisStatus::NotClosed: return "the surface has boundary; take its double cover first";
    case CanonicalBasisStatus::GenusZero: return "the surface is a sphere: its fundamental group is trivial";
    case CanonicalBasisStatus::InvalidBaseVertex: return "the base vertex is out of range";
    case CanonicalBasisStatus::NotConnected: return "the surface is not connected";
    case CanonicalBasisStatus::Failed: return "the canonical basis could not be built";
  }
  return "unknown status";
}

Outcome CanonicalBasis::outcome() const {
  if (status == CanonicalBasisStatus::Ok) return Outcome::success();
  return Outcome::failure(
      status == CanonicalBasisStatus::Failed ? Status::Failed : Status::InvalidInput,
      "canonical basis: " + canonical_basis_status_message(status) + (reason.empty() ? "" : ": " + reason));
}

CanonicalBasis canonical_basis(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                               const CanonicalBasisOptions& options) {
  using namespace basis_detail;
  CanonicalBasis result;
  auto fail = [&](CanonicalBasisStatus status, const std::string& detail = {}) {
    result.status = status;
    result.reason = canonical_basis_status_message(status) + (detail.empty() ? "" : ": " + detail);
    result.loops.clear();
    result.names.clear();
    return result;
  };
  // The base and its distances; the tree-cotree itself is needed only from the root below.
  if (mesh.boundary_loop_count() > 0) return fail(CanonicalBasisStatus::NotClosed);
  if (options.base_vertex && (*options.base_vertex < 0 || *options.base_vertex >= mesh.vertex_count()))
    return fail(CanonicalBasisStatus::InvalidBaseVertex, std::to_string(*options.base_vertex));
  const Index base = result.base_vertex =
      options.base_vertex ? *options.base_vertex : default_base_vertex(mesh, lengths);
  const std::vector<double> distance = detail::shortest_path_tree(mesh, lengths, base).distance;
  for (double d : distance)
    if (!std::isfinite(d)) return fail(CanonicalBasisStatus::NotConnected);
  const int g = result.genus = (2 - int(mesh.euler_characteristic())) / 2;
  if (g == 0) return fail(CanonicalBasisStatus::GenusZero);

  // The cut graph that seeds the starting system comes from a tree-cotree rooted as far from the
  // base as possible: every ray of the starting system leaves the base, and a cut graph passing
  // next to the base would funnel all of them through one thin lane beside it.
  Index root = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v)
    if (distance[v] > distance[root]) root = v;
  const HomotopyBasis seed = homotopy_basis(mesh, lengths, {root});
  if (seed.status != HomotopyBasisStatus::Ok || seed.genus != g)
    return fail(CanonicalBasisStatus::Failed, "the seed tree-cotree failed: " + seed.reason);

  try {
    Refiner R(mesh, lengths);
    HalfedgeMesh& m = R.r.mesh;
    auto outgoing = [&](Index v) {
      std::vector<Index> out;
      const Index start = m.vertex_halfedge(v);
      Index h = start;
      do out.push_back(h), h = m.next_outgoing(h);
      while (h != start);
      return out;
    };

    // 1. The cut graph: tree and generator edges, pruned of the tree branches that lead nowhere.
    std::vector<Index> degree(m.vertex_count(), 0);
    for (Index e = 0; e < m.edge_count(); ++e) {
      R.wall[e] = seed.tree_edge[e] || !seed.cotree_edge[e];
      if (R.wall[e]) ++degree[m.tail(2 * e)], ++degree[m.head(2 * e)];
    }
    std::vector<Index> leaves;
    for (Index v = 0; v < m.vertex_count(); ++v)
      if (degree[v] == 1) leaves.push_back(v);
    while (!leaves.empty()) {
      const Index v = leaves.back();
      leaves.pop_back();
      if (degree[v] != 1) continue;
      for (Index h : outgoing(v))
        if (R.wall[HalfedgeMesh::edge(h)]) {
          R.wall[HalfedgeMesh::edge(h)] = 0;
          --degree[v];
          if (--degree[m.head(h)] == 1) leaves.push_back(m.head(h));
          break;
        }
    }

    // 2. A target point in the middle of each generator edge; each loop of the starting system
    // will cross the cut graph there once.
    std::vector<Index> target_vertex, target_halfedge;  // target_halfedge: a wall half leaving it
    for (Index e : seed.generator_edges) {
      const Index e0 = m.edge_count();
      target_vertex.push_back(R.split(e));
      target_halfedge.push_back(2 * e0);
    }

    // 3. Push the cut graph off the base: split the edges at the base, then replace the wall
    // edges at the base by the arc of its link that skips the widest gap between them.
    bool base_on_cut = false;
    for (Index h : outgoing(base)) base_on_cut = base_on_cut || R.wall[HalfedgeMesh::edge(h)];
    if (base_on_cut) {
      for (Index h : outgoing(base)) R.split(HalfedgeMesh::edge(h));
      const std::vector<Index> ring = outgoing(base);
      const int n = int(ring.size());
      std::vector<int> walls;
      for (int j = 0; j < n; ++j)
        if (R.wall[HalfedgeMesh::edge(ring[j])]) walls.push_back(j);
      int widest = 0, width = -1;
      for (int s = 0; s < int(walls.size()); ++s) {
        const int next = walls[(s + 1) % walls.size()];
        const int gap = ((next - walls[s]) % n + n) % n + (walls.size() == 1 ? n : 0);
        if (gap > width) width = gap, widest = s;
      }
      const int from = walls[(widest + 1) % walls.size()], to = walls[widest];
      for (int j : walls) R.wall[HalfedgeMesh::edge(ring[j])] = 0;
      for (int j = from; j % n != to; ++j) R.wall[HalfedgeMesh::edge(m.next(ring[j % n]))] = 1;
    }
    for (Index e = 0; e < m.edge_count(); ++e)
      if (R.wall[e]) R.blocked[m.tail(2 * e)] = R.blocked[m.head(2 * e)] = 1;
    if (R.blocked[base]) throw Failure("the cut graph still passes through the base vertex");
    R.blocked[base] = 1;

    // 4. The order of the target sides along the boundary of the disk left by the cut graph.
    std::vector<std::pair<int, int>> order;  // (target, side): side 0 left of target_halfedge
    {
      const CutMesh cm = cut_along_edges(m, EdgeData<char>(R.wall));
      if (cm.mesh.euler_characteristic() != 1 || cm.mesh.boundary_loop_count() != 1)
        throw Failure("the tree-cotree cut graph does not cut the surface into one disk");
      std::unordered_map<Index, std::pair<int, int>> side_of;
      for (int i = 0; i < int(target_halfedge.size()); ++i) {
        side_of[target_halfedge[i]] = {i, 0};
        side_of[HalfedgeMesh::twin(target_halfedge[i])] = {i, 1};
      }
      const Index start = cm.mesh.boundary_loop_halfedge(0);
      Index h = start;
      do {
        const auto it = side_of.find(cm.original_halfedge[HalfedgeMesh::twin(h)]);
        if (it != side_of.end()) order.push_back(it->second);
        h = cm.mesh.prev(h);
      } while (h != start);
      if (order.size() != 2 * target_vertex.size()) throw Failure("a generator edge is missing from the cut boundary");
    }

    // 5. Disjoint rays from the base to both sides of every target, spread out from the base
    // instead of running side by side: bisecting frontier paths (medial_rays), or, should
    // those fail, the straight segments of one Tutte embedding of the disk.
    std::vector<Index> all_blocked;
    for (Index v = 0; v < m.vertex_count(); ++v)
      if (R.blocked[v]) all_blocked.push_back(v);
    R.split_chords(all_blocked);
    // Side 0 is the wedge counter-clockwise from target_halfedge (a wall, never split), side 1
    // the one clockwise.
    auto corner = [&](int k) -> Index {
      const auto [i, side] = order[k];
      return side == 0 ? target_halfedge[i] : m.next(HalfedgeMesh::twin(target_halfedge[i]));
    };
    std::vector<std::array<std::vector<Index>, 2>> rays(target_vertex.size());
    const std::vector<char> wall_before = R.wall, blocked_before = R.blocked;
    bool medial = !options.tutte_routes;
    if (medial) try {
        const std::vector<std::vector<Index>> found = medial_rays(R, base, int(order.size()), corner);
        for (std::size_t k = 0; k < order.size(); ++k) rays[order[k].first][order[k].second] = found[k];
      } catch (const Failure&) {
        medial = false;
      }
    if (!medial) {
      // Raising split no wall edge, so the walls before are those edges; later edges are free.
      R.wall = wall_before, R.blocked = blocked_before;
      R.wall.resize(m.edge_count(), 0), R.blocked.resize(m.vertex_count(), 0);
      R.embed_corners();
      for (std::size_t k = 0; k < order.size(); ++k) {
        std::vector<Index> path = R.straight_ray(base, corner(int(k)));
        R.raise(path);
        rays[order[k].first][order[k].second] = std::move(path);
      }
      R.corner.clear();
    }
    // 6. The starting one-vertex system: ray to the left side, back from the right side.
    std::vector<std::vector<Index>> loops(target_vertex.size());
    for (std::size_t i = 0; i < loops.size(); ++i) {
      loops[i] = rays[i][0];
      for (auto it = rays[i][1].rbegin(); it != rays[i][1].rend(); ++it) loops[i].push_back(HalfedgeMesh::twin(*it));
    }
    std::fill(R.wall.begin(), R.wall.end(), 0);
    std::fill(R.blocked.begin(), R.blocked.end(), 0);
    R.blocked[base] = 1;
    for (const auto& loop : loops) R.raise(loop);

    // 7. Cut and paste until the schema is a product of commutators.
    const int n = 4 * g;
    auto schema = [&]() {
      Schema s = trace_schema(m, loops);
      if (int(s.word.size()) != n)
        throw Failure("the loop system does not cut the surface into one disk (" + std::to_string(s.word.size()) +
                      " sides on the first face, expected " + std::to_string(n) + ")");
      return s;
    };
    // Replaces loop `slot` by a new loop from corner i to corner j (indices into s.out_dart).
    auto paste = [&](const Schema& s, int i, int j, int slot, const std::vector<int>& predicted) {
      const std::vector<Index> old = loops[slot];
      auto replace = [&](std::vector<Index> path) {
        R.lower(loops[slot]);
        R.blocked[base] = 1;
        loops[slot] = std::move(path);
        R.raise(loops[slot]);
        return schema();
      };
      ++result.cut_and_paste_steps;
      if (std::vector<Index> path =
              options.tutte_routes ? std::vector<Index>{} : medial_diagonal(R, base, loops, s, i, j);
          !path.empty()) {
        Schema after = replace(std::move(path));
        if (cyclically_equal(after.word, predicted)) return after;
        replace(old);  // raising the medial path split no edge of the old loop
      }
      Schema after = replace(R.chord({s.out_dart[i]}, s.out_dart[j]));
      if (!cyclically_equal(after.word, predicted))
        throw Failure("cut and paste gave the schema " + word_text(after.word) + ", expected " + word_text(predicted));
      return after;
    };
    std::set<int> done;  // slots already in a commutator block
    std::vector<std::pair<int, int>> blocks;
    for (Schema s = schema();;) {
      // Every new loop runs beside the sides it replaces, so loops grow and crowd with each
      // step: pick the linked pair x ... y ... x^-1 ... y^-1 that needs the fewest pastes, then
      // the one with the fewest sides under the first diagonal.
      // Positions in the word rotated to `start` come from one table of the letters' places
      // (O(n^2) per step instead of O(n^3), n = 4g).
      std::unordered_map<int, int> place;
      for (int k = 0; k < n; ++k) place[s.word[k]] = k;
      int p = -1, sy = -1, best_score = std::numeric_limits<int>::max();
      for (int start = 0; start < n; ++start) {
        if (done.count(std::abs(s.word[start]) - 1)) continue;
        auto rotated_position = [&](int letter) -> int {
          const auto it = place.find(letter);
          if (it == place.end()) throw Failure("schema: letter missing");
          return ((it->second - start) % n + n) % n;
        };
        const int qx = rotated_position(-s.word[start]);
        for (int k = 1; k < qx; ++k) {
          const int qk = rotated_position(-s.word[(start + k) % n]);
          if (qk < qx) continue;
          const bool first = !(k == 1 && qx == 2);
          const bool second = first ? (qk - qx - 1) + (qx - k - 1) > 0 : qk > 3;
          const int score = 1000 * (int(first) + int(second)) + (first ? qx - 2 : 0);
          if (score < best_score) best_score = score, p = start, sy = k;
        }
      }
      if (p < 0) {
        if (done.size() == std::size_t(2 * g)) break;
        throw Failure("schema " + word_text(s.word) + " has an unlinked letter");
      }
      std::vector<int> w = rotated(s.word, p);
      const int x = w[0], q = position(w, -x);
      if (!(sy == 1 && q == 2)) {
        // x B y C x^-1 D y^-1 E: diagonal d from after x to before x^-1, glued along y, gives
        // x d x^-1 D C d^-1 B E.
        const int y = w[sy], qy = position(w, -y), slot = std::abs(y) - 1, d = slot + 1;
        std::vector<int> predicted{x, d, -x};
        append(predicted, w, q + 1, qy);
        append(predicted, w, sy + 1, q);
        predicted.push_back(-d);
        append(predicted, w, 1, sy);
        append(predicted, w, qy + 1, n);
        s = paste(s, (1 + p) % n, (q + p) % n, slot, predicted);
      }
      // x d x^-1 F d^-1 G: diagonal e from before x^-1 to after d^-1, glued along x, gives
      // F d^-1 e^-1 d e G.
      p = position(s.word, x);
      w = rotated(s.word, p);
      if (w[2] != -x) throw Failure("schema " + word_text(s.word) + " lost the x d x^-1 pattern");
      const int d = w[1], qd = position(w, -d);
      if (qd == 3) {
        blocks.push_back({x, d});
      } else {
        const int slot = std::abs(x) - 1, e = slot + 1;
        std::vector<int> predicted;
        append(predicted, w, 3, qd);
        for (int letter : {-d, -e, d, e}) predicted.push_back(letter);
        append(predicted, w, qd + 1, n);
        s = paste(s, (2 + p) % n, (qd + 1 + p) % n, slot, predicted);
        blocks.push_back({-d, -e});
      }
      done.insert(std::abs(blocks.back().first) - 1);
      done.insert(std::abs(blocks.back().second) - 1);
    }

    // 7b. Shorten. Cut-and-paste lengthens loops (each diagonal runs along the sides it
    // replaces), and long loops make generators of long translation length, whose matrices
    // (entries ~e^length) are out of reach of double precision in the Fuchsian group. The other
    // 2g - 1 loops cut the surface into an annulus that this loop crosses from a corner on one
    // boundary to a corner on the other; any simple path between the same two corners gives the
    // same schema, so the shortest one may replace it. It differs from the old loop by twists
    // about the annulus' core (for b_i that is a_i, and vice versa), so alternating over the two
    // loops of a handle acts like Euclid's algorithm on the pair. A path is kept only when shorter.
    auto loop_length = [&](const std::vector<Index>& path) {
      double l = 0;
      for (Index h : path) l += R.r.lengths[HalfedgeMesh::edge(h)];
      return l;
    };
    auto wedge = [&](Index out) {  // the halfedges leaving the base between the walls around `out`
      std::vector<Index> w{out};
      for (Index h = m.next_outgoing(out); h != out && !R.wall[HalfedgeMesh::edge(h)]; h = m.next_outgoing(h))
        w.push_back(h);
      for (Index h = m.prev_outgoing(out); h != out && !R.wall[HalfedgeMesh::edge(h)]; h = m.prev_outgoing(h))
        w.push_back(h);
      return w;
    };
    {
      const std::vector<int> word_before = schema().word;
      // A loop is routed again only when another one changed since its last routing: with the
      // same walls the search would find the same path.
      int version = 0;
      std::vector<int> routed_at(2 * g, -1);
      // An unbounded route may search the whole annulus, so a pass costs up to 2g times the mesh;
      // from genus 8 on (16 meshes a pass) each loop is rerouted within a band of rings around
      // itself instead, which finds the local shortcuts but not a far-away twist.
      constexpr int kBandedShorteningGenus = 8, kShorteningBand = 16;
      const bool banded = g >= kBandedShorteningGenus;
      for (int pass = 0; pass < 3; ++pass) {
        bool shortened = false;
        for (int slot = 0; slot < 2 * g; ++slot) {
          if (routed_at[slot] == version) continue;
          const std::vector<Index> old = loops[slot];
          R.lower(old);
          R.blocked[base] = 1;
          const std::vector<Index> sources = wedge(old.front());
          std::vector<Index> targets;
          for (Index h : wedge(HalfedgeMesh::twin(old.back()))) targets.push_back(HalfedgeMesh::twin(h));
          std::vector<Index> around;
          if (banded)
            for (Index h : old) around.push_back(m.head(h));
          std::vector<Index> path = R.route(sources, targets, around, banded ? kShorteningBand : 0);
          if (!path.empty() && loop_length(path) < (1 - 1e-9) * loop_length(old)) {
            loops[slot] = std::move(path);
            shortened = true;
            ++version;
          }
          routed_at[slot] = version;
          R.raise(loops[slot]);
        }
        if (!shortened) break;
      }
      R.forget_hops();
      const Schema after = schema();
      if (!cyclically_equal(after.word, word_before))
        throw Failure("shortening the loops changed the schema " + word_text(word_before) + " into " +
                      word_text(after.word));
    }

    // 8. Name the loops in the order their blocks appear on the boundary.
    const Schema s = schema();
    int start = -1;
    for (int k = 0; k < n && start < 0; ++k)
      for (const auto& [a, b] : blocks)
        if (s.word[k] == a && s.word[(k + 1) % n] == b && s.word[(k + 2) % n] == -a && s.word[(k + 3) % n] == -b)
          start = k;
    if (start < 0) throw Failure("final schema " + word_text(s.word) + " is not a product of commutators");
    const std::vector<int> w = rotated(s.word, start);
    const std::vector<std::string> names = generator_names(g);
    for (int k = 0; k < n / 2; ++k) {
      const int letter = w[4 * (k / 2) + k % 2];
      SurfaceLoop loop;
      loop.vertices.push_back(base);
      for (Index h : loops[std::abs(letter) - 1]) {
        loop.halfedges.push_back(h);
        loop.vertices.push_back(m.head(h));
        loop.length += R.r.lengths[HalfedgeMesh::edge(h)];
      }
      result.loops.push_back(letter > 0 ? loop : reversed(loop));
      result.names.push_back(names[k]);
    }
    result.refined = std::move(R.r);
  } catch (const Failure& failure) {
    return fail(CanonicalBasisStatus::Failed, failure.what());
  }

  // 9. Independent verification before anything is returned as canonical.
  const HalfedgeMesh& rm = result.refined.mesh;
  if (const std::string defect = loop_system_defect(rm, result.loops, base); !defect.empty())
    return fail(CanonicalBasisStatus::Failed, defect);
  const CutReading reading = read_cut_along_loops(rm, result.loops, result.names, base);
  if (reading.euler_characteristic != 1 || reading.boundary_loop_count != 1 || reading.component_count != 1)
    return fail(CanonicalBasisStatus::Failed, "cutting along the loops does not leave one disk");
  if (reading.word_string != relation_string(g))
    return fail(CanonicalBasisStatus::Failed, "the cut boundary reads " + reading.word_string);
  const std::vector<std::vector<int>> intersections = algebraic_intersection_matrix(rm, result.loops);
  for (int i = 0; i < 2 * g; ++i)
    for (int j = i + 1; j < 2 * g; ++j) {
      const int expected = (i % 2 == 0 && j == i + 1) ? 1 : 0;
      const int got = intersections[i][j];
      if (got != expected)
        return fail(CanonicalBasisStatus::Failed, "<" + result.names[i] + ", " + result.names[j] + "> = " +
                                                      std::to_string(got) + ", expected " + std::to_string(expected));
    }
  return result;
}

}  // namespace erlangen
