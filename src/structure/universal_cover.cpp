#include "erlangen/structure/universal_cover.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace erlangen {

std::vector<CoverTile> cover_tiles(const FuchsianGroup& group, int layers, double max_radius) {
  std::vector<CoverTile> tiles = {{Eigen::Matrix3d::Identity(), "", 0}};
  // Tiles are told apart by where they send the centre, rounded to 1e-6 (far coarser than the
  // layout's error, far finer than a tile).
  std::map<std::pair<long long, long long>, int> seen;
  auto key = [](const Eigen::Matrix3d& m) -> std::pair<long long, long long> {
    const std::complex<double> z = hyperboloid_to_poincare(m.col(2));
    return {std::llround(z.real() * 1e6), std::llround(z.imag() * 1e6)};
  };
  seen[key(tiles[0].map)] = 0;
  std::size_t begin = 0;
  for (int layer = 1; layer <= layers; ++layer) {
    const std::size_t end = tiles.size();
    for (std::size_t t = begin; t < end; ++t)
      for (std::size_t g = 0; g < group.generators.size(); ++g)
        for (bool inverse : {false, true}) {
          const Eigen::Matrix3d step = inverse ? lorentz_inverse(group.generators[g]) : group.generators[g];
          const Eigen::Matrix3d m = tiles[t].map * step;
          if (std::abs(hyperboloid_to_poincare(m.col(2))) > max_radius) continue;
          if (!seen.emplace(key(m), int(tiles.size())).second) continue;
          tiles.push_back({m, tiles[t].word + (tiles[t].word.empty() ? "" : " ") + group.names[g] + (inverse ? "^-1" : ""), layer});
        }
    begin = end;
  }
  return tiles;
}

}  // namespace erlangen
