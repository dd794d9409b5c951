#include "erlangen/structure/group_word.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace erlangen {

GroupWord reduced(GroupWord word) {
  GroupWord out;
  for (int letter : word) {
    if (!out.empty() && out.back() == -letter) out.pop_back();
    else out.push_back(letter);
  }
  return out;
}

GroupWord inverse(const GroupWord& word) {
  GroupWord out(word.rbegin(), word.rend());
  for (int& letter : out) letter = -letter;
  return out;
}

namespace {

std::string base_name(const std::string& label) {
  return label.size() > 3 && label.ends_with("^-1") ? label.substr(0, label.size() - 3) : label;
}

int generator_index(const FuchsianGroup& group, const std::string& name) {
  const auto it = std::find(group.names.begin(), group.names.end(), name);
  if (it == group.names.end()) throw std::invalid_argument("unknown generator '" + name + "'");
  return int(it - group.names.begin());
}

}  // namespace

GroupWord product(std::initializer_list<GroupWord> parts) {
  GroupWord w;
  for (const GroupWord& p : parts) w.insert(w.end(), p.begin(), p.end());
  return reduced(std::move(w));
}

Eigen::Matrix3d word_matrix(const FuchsianGroup& group, const GroupWord& word) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (int letter : word) {  // the first letter acts first
    const Eigen::Matrix3d& g = group.generators.at(std::size_t(std::abs(letter) - 1));
    m = (letter > 0 ? g : lorentz_inverse(g)) * m;
  }
  return m;
}

std::string word_string(const FuchsianGroup& group, const GroupWord& word) {
  if (word.empty()) return "1";
  std::string s;
  for (int letter : word)
    s += (s.empty() ? "" : " ") + group.names.at(std::size_t(std::abs(letter) - 1)) + (letter < 0 ? "^-1" : "");
  return s;
}

GroupWord parse_word(const FuchsianGroup& group, const std::string& text) {
  GroupWord w;
  std::istringstream in(text);
  for (std::string token; in >> token;) {
    if (token == "1") continue;
    const bool inv = token.ends_with("^-1");
    const int g = generator_index(group, inv ? token.substr(0, token.size() - 3) : token);
    w.push_back(inv ? -(g + 1) : g + 1);
  }
  return w;
}

GroupWord side_map_word(const FundamentalDomain& domain, const FuchsianGroup& group, int side) {
  const DomainSide& s = domain.sides.at(std::size_t(side));
  const std::string name = base_name(s.label);
  // eta(a_i) = T_{a_i^-1} and eta(b_i) = T_{b_i} (fuchsian_group.hpp).
  const int g = generator_index(group, name);
  if (name.front() == 'a') return {s.reversed ? g + 1 : -(g + 1)};  // T_{a_i^-1} = eta(a_i), T_{a_i} = eta(a_i)^-1
  return {s.reversed ? -(g + 1) : g + 1};                           // T_{b_i} = eta(b_i), T_{b_i^-1} = eta(b_i)^-1
}

QuadFrame quad_word_matrix(const FuchsianGroup& group, const GroupWord& word) {
  QuadFrame m = QuadFrame::Identity();
  for (int letter : word) {  // the first letter acts first
    const QuadFrame& g = group.quad_generators.at(std::size_t(std::abs(letter) - 1));
    m = (letter > 0 ? g : lorentz_inverse(g)) * m;
  }
  return m;
}

}  // namespace erlangen
