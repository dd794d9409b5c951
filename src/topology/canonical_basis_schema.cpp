#include "canonical_basis_schema.hpp"

#include <algorithm>
#include <cstdlib>

namespace erlangen::basis_detail {

Schema trace_schema(const HalfedgeMesh& m, const std::vector<std::vector<Index>>& loops) {
  Schema s;
  for (int i = 0; i < int(loops.size()); ++i) {
    s.dart[loops[i].front()] = i + 1;
    s.dart[HalfedgeMesh::twin(loops[i].back())] = -(i + 1);
  }
  const Index start = loops[0].front();
  Index out = start;
  do {
    const int letter = s.dart.at(out);
    s.word.push_back(letter);
    s.out_dart.push_back(out);
    const auto& loop = loops[std::abs(letter) - 1];
    const Index arrive = letter > 0 ? HalfedgeMesh::twin(loop.back()) : loop.front();
    // Keep the disk on the left: leave by the next loop end clockwise from the arrival.
    out = m.prev_outgoing(arrive);
    while (!s.dart.count(out)) out = m.prev_outgoing(out);
  } while (out != start && s.word.size() <= 4 * loops.size());
  return s;
}

int position(const std::vector<int>& word, int letter) {
  const auto it = std::find(word.begin(), word.end(), letter);
  if (it == word.end()) throw Failure("schema: letter missing");
  return int(it - word.begin());
}

std::vector<int> rotated(const std::vector<int>& word, int r) {
  std::vector<int> out(word.size());
  for (std::size_t k = 0; k < word.size(); ++k) out[k] = word[(k + r) % word.size()];
  return out;
}

bool cyclically_equal(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t r = 0; r < a.size(); ++r)
    if (rotated(a, int(r)) == b) return true;
  return a.empty();
}

std::string word_text(const std::vector<int>& w) {
  std::string s;
  for (int x : w) s += (s.empty() ? "" : " ") + std::to_string(x);
  return s;
}

void append(std::vector<int>& w, const std::vector<int>& word, int from, int to) {
  for (int k = from; k < to; ++k) w.push_back(word[k]);
}

}  // namespace erlangen::basis_detail
