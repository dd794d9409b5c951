#include "erlangen/structure/universal_cover.hpp"

#include "erlangen/core/stopwatch.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace erlangen {

namespace {

using Complex = std::complex<double>;

Complex to_double(const QuadComplex& z) { return {double(z.re), double(z.im)}; }

// A boundary vertex of the domain as the image of the origin under an SU(1,1) element (its
// frame), kept both in quad and rounded to double.
struct VertexFrame {
  QuadSu11 quad;
  Complex a, b;
};

// (g V)(0) = B / conj(A) with A = g.a V.a + g.b conj(V.b), B = g.a V.b + g.b conj(V.a).
// In double when the entries' product stays below 1e3: the result then keeps ~eps 1e3, 2e-13,
// in the disk, below the side maps' own mismatch, which covers the tiles of near domains at a
// fraction of libgcc's software quad. Beyond it the product cancels from |g| |V| (up to
// e^reach) and is formed in quad.
Complex image_of_vertex(const QuadSu11& g, const Complex& ga, const Complex& gb, const VertexFrame& v) {
  if (std::abs(ga) * std::abs(v.a) < 1e3) {
    const Complex A = ga * v.a + gb * std::conj(v.b), B = ga * v.b + gb * std::conj(v.a);
    return B / std::conj(A);
  }
  const QuadSu11 p = g * v.quad;
  const Quad n = p.a.re * p.a.re + p.a.im * p.a.im;
  // b / conj(a) = b a / |a|^2
  return {double((p.b.re * p.a.re - p.b.im * p.a.im) / n), double((p.b.re * p.a.im + p.b.im * p.a.re) / n)};
}

std::vector<Complex> tile_boundary(const QuadSu11& g, const std::vector<VertexFrame>& frames) {
  const Complex ga = to_double(g.a), gb = to_double(g.b);
  std::vector<Complex> out;
  out.reserve(frames.size());
  for (const VertexFrame& v : frames) out.push_back(image_of_vertex(g, ga, gb, v));
  return out;
}

// The same at the sampled vertices only.
std::vector<Complex> tile_sample(const QuadSu11& g, const std::vector<VertexFrame>& frames,
                                 const std::vector<std::size_t>& sample) {
  const Complex ga = to_double(g.a), gb = to_double(g.b);
  std::vector<Complex> out;
  out.reserve(sample.size());
  for (std::size_t i : sample) out.push_back(image_of_vertex(g, ga, gb, frames[i]));
  return out;
}

double drawn_size(const std::vector<Complex>& points) {
  double x0 = 2, x1 = -2, y0 = 2, y1 = -2;
  for (const Complex& z : points) {
    x0 = std::min(x0, z.real()), x1 = std::max(x1, z.real());
    y0 = std::min(y0, z.imag()), y1 = std::max(y1, z.imag());
  }
  return std::max(x1 - x0, y1 - y0);
}

// Tiles are told apart by their sampled boundary vertex nearest the disk's centre: its index and its
// position, bucketed at 1e-6 and compared to 1e-8 in the neighbouring buckets. The copies of one
// element agree to the placement's ~1e-12; two elements' images of one vertex lie a hyperbolic
// distance >= the surface's injectivity radius apart (~0.05 on the built-in surfaces), which at
// the pruning's smallest tiles near the circle (1 - |z| ~ 1e-5) is still >= 1e-7 in the disk.
class TileIndex {
 public:
  explicit TileIndex(std::vector<std::size_t> sample) : sample_(std::move(sample)) {}
  // `points`: a tile's boundary at the sampled vertices.
  int find(const std::vector<Complex>& points, const std::vector<CoverTile>& tiles) const {
    const auto [i, z] = nearest(points);
    const auto [bx, by] = bucket(z);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = buckets_.find(key(i, bx + dx, by + dy));
        if (it == buckets_.end()) continue;
        for (int t : it->second)
          if (std::abs(tiles[std::size_t(t)].boundary[sample_[i]] - z) < 1e-8) return t;
      }
    return -1;
  }
  void add(const std::vector<Complex>& points, int tile) {
    const auto [i, z] = nearest(points);
    const auto [bx, by] = bucket(z);
    buckets_[key(i, bx, by)].push_back(tile);
  }

 private:
  static std::pair<std::size_t, Complex> nearest(const std::vector<Complex>& boundary) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < boundary.size(); ++i)
      if (std::norm(boundary[i]) < std::norm(boundary[best])) best = i;
    return {best, boundary[best]};
  }
  static std::pair<long long, long long> bucket(Complex z) {
    return {std::llround(std::floor(z.real() * 1e6)), std::llround(std::floor(z.imag() * 1e6))};
  }
  static std::uint64_t key(std::size_t i, long long bx, long long by) {
    // |bx|, |by| <= 1e6 + 1 fit 21 bits each; the vertex index the remaining 22.
    return (std::uint64_t(i) << 42) ^ (std::uint64_t(bx + (1 << 20)) << 21) ^ std::uint64_t(by + (1 << 20));
  }
  std::vector<std::size_t> sample_;
  std::unordered_map<std::uint64_t, std::vector<int>> buckets_;
};

}  // namespace

UniversalCover universal_cover(const FundamentalDomain& domain, const HyperbolicLayout& layout,
                               const FuchsianGroup& group, const WordPlacement* placement,
                               const CoverOptions& options) {
  const Stopwatch clock;
  UniversalCover cover;
  cover.placement = placement ? "words" : "layout";
  const HalfedgeMesh& disk = domain.disk;

  // The boundary cycle side by side (boundary_cycle()'s order), each vertex with the frame of
  // the side halfedge leaving it, the one vertex_positions() and the side maps use.
  std::vector<VertexFrame> frames;
  std::vector<std::size_t> side_offset;
  for (const DomainSide& side : domain.sides) {
    side_offset.push_back(frames.size());
    for (Index h : side.halfedges) {
      VertexFrame v;
      if (placement)
        v.quad = placement->face_element[std::size_t(disk.face(h))] *
                 su11_from_lorentz(placement->compact_frame[std::size_t(h)]);
      else v.quad = su11_from_lorentz(layout.halfedge_frame[std::size_t(h)]);
      v.a = to_double(v.quad.a), v.b = to_double(v.quad.b);
      frames.push_back(v);
    }
  }
  cover.corners = side_offset;
  const std::size_t cycle = frames.size();
  if (cycle == 0 || cycle >= (std::size_t(1) << 22))
    throw std::invalid_argument("universal_cover: domain boundary of " + std::to_string(cycle) + " vertices");

  // Letters l = 2g (eta(names[g])) and 2g + 1 (its inverse), the GroupWord letters g + 1 and
  // -(g + 1). The tile of word w times T_X is its neighbour across its side X, and T_X is the
  // one-letter word side_map_word(X) (group_word.hpp).
  const std::size_t G = group.generators.size();
  std::vector<QuadSu11> letter(2 * G);
  std::vector<int> letter_side(2 * G, -1);
  auto word_letter = [](std::size_t l) { return l % 2 ? -int(l / 2 + 1) : int(l / 2 + 1); };
  for (std::size_t g = 0; g < G; ++g) {
    letter[2 * g] = su11_from_lorentz(group.quad_generators[g]);
    letter[2 * g + 1] = inverse(letter[2 * g]);
  }
  for (std::size_t s = 0; s < domain.sides.size(); ++s) {
    const int x = side_map_word(domain, group, int(s)).front();
    letter_side[2 * std::size_t(std::abs(x) - 1) + (x < 0 ? 1 : 0)] = int(s);
  }
  for (std::size_t l = 0; l < 2 * G; ++l)
    if (letter_side[l] < 0)
      throw std::invalid_argument("universal_cover: the domain has no side for " +
                                  word_string(group, {word_letter(l)}));

  auto shared_side_mismatch = [&](const CoverTile& t, const CoverTile& u, int s) -> double {
    const DomainSide& side = domain.sides[std::size_t(s)];
    const std::size_t n = side.halfedges.size(), os = side_offset[std::size_t(s)],
                      op = side_offset[std::size_t(side.partner)];
    double worst = 0;
    // Side vertex k is glued to the partner's vertex n - k (fuchsian_group.cpp).
    for (std::size_t k = 0; k <= n; ++k)
      worst = std::max(worst, std::abs(t.boundary[(os + k) % cycle] - u.boundary[(op + n - k) % cycle]));
    return worst;
  };

  {
    CoverTile domain_tile;
    domain_tile.map = Eigen::Matrix3d::Identity();
    domain_tile.boundary = tile_boundary(domain_tile.element, frames);
    cover.tiles.push_back(std::move(domain_tile));
  }
  // Candidates are told apart and sized on a sample, the corners and every 32nd vertex: most are
  // copies or too small, and each full boundary costs a quad product per vertex on a far-reaching
  // domain. The sample
  // misses at most 31 consecutive vertices of a tile, a stretch far below the size threshold for
  // tiles near it.
  std::vector<std::size_t> sample;
  for (std::size_t i = 0, k = 0; i < cycle; ++i) {
    const bool corner = k < side_offset.size() && side_offset[k] == i;
    if (corner) ++k;
    if (corner || i % 32 == 0) sample.push_back(i);
  }
  auto sampled = [&](const std::vector<Complex>& boundary) -> std::vector<Complex> {
    std::vector<Complex> out;
    for (std::size_t i : sample) out.push_back(boundary[i]);
    return out;
  };
  TileIndex index(sample);
  index.add(sampled(cover.tiles[0].boundary), 0);
  std::size_t begin = 0;
  for (int layer = 1; layer <= options.layers; ++layer) {
    const std::size_t end = cover.tiles.size();
    for (std::size_t t = begin; t < end; ++t)
      for (std::size_t l = 0; l < 2 * G; ++l) {
        const int x = word_letter(l);
        const GroupWord& parent = cover.tiles[t].word;
        if (!parent.empty() && parent.front() == -x) continue;  // freely reduced
        const QuadSu11 element = cover.tiles[t].element * letter[l];
        std::vector<Complex> points = tile_sample(element, frames, sample);
        ++cover.candidates;
        int u = index.find(points, cover.tiles);
        if (u < 0) {
          if (drawn_size(points) < options.min_tile_size) continue;
          CoverTile tile;
          tile.element = element;
          tile.map = lorentz_from_su11(element).cast<double>();
          tile.word = {x};  // element = E(parent) M(x) = word_matrix(x parent)
          tile.word.insert(tile.word.end(), parent.begin(), parent.end());
          tile.layer = layer;
          tile.boundary = tile_boundary(element, frames);
          u = int(cover.tiles.size());
          index.add(points, u);
          cover.tiles.push_back(std::move(tile));
        }
        ++cover.shared_sides;
        cover.max_shared_side_mismatch =
            std::max(cover.max_shared_side_mismatch,
                     shared_side_mismatch(cover.tiles[t], cover.tiles[std::size_t(u)], letter_side[l]));
      }
    begin = end;
  }
  cover.seconds = clock.seconds();
  return cover;
}

}  // namespace erlangen
