// Words in the generators of a surface group, and the group elements they stand for.
//
// A GroupWord lists letters: +(g+1) for the generator eta(names[g]) of a FuchsianGroup, -(g+1)
// for its inverse. It is read in the paper's convention (§4.3), letters in the order they act:
//   eta(l1 l2 ... ln) = eta(ln) o ... o eta(l1),  so  word_matrix(l1 ... ln) = M(ln) ... M(l1)
// with M(l) the generator's Lorentz matrix (inverted for a negative letter). Hence
// word_matrix(u v) = word_matrix(v) word_matrix(u), and a letter put in front of w multiplies on
// the right: word_matrix(l w) = word_matrix(w) M(l). The side map T_X (carrying side X^-1 onto
// X) is the one-letter word side_map_word(X), with eta(a_i) = T_{a_i^-1} and eta(b_i) = T_{b_i}
// (fuchsian_group.hpp): the tile across side X of the tile of w is the tile of (letter of X) w.
#pragma once

#include "erlangen/core/quad.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/topology/fundamental_domain.hpp"

#include <Eigen/Core>

#include <initializer_list>
#include <string>
#include <vector>

namespace erlangen {

using GroupWord = std::vector<int>;

// Free reduction (cancels adjacent x x^-1).
GroupWord reduced(GroupWord word);
// The inverse element's word: the letters reversed and negated.
GroupWord inverse(const GroupWord& word);
// The freely reduced concatenation of `parts` in order: eta(product({u, v})) = eta(v) o eta(u).
GroupWord product(std::initializer_list<GroupWord> parts);

// eta(word) as a Lorentz matrix.
Eigen::Matrix3d word_matrix(const FuchsianGroup& group, const GroupWord& word);
// The same from the group's quadruple-precision generators.
QuadFrame quad_word_matrix(const FuchsianGroup& group, const GroupWord& word);

// Letters joined by spaces ("a1 b2^-1"); "1" for the empty word.
std::string word_string(const FuchsianGroup& group, const GroupWord& word);
// The inverse of word_string. \throw std::invalid_argument for an unknown letter.
GroupWord parse_word(const FuchsianGroup& group, const std::string& text);

// The side map T_X of domain side `side` (it carries the partner side onto it) as a word:
// T_{a_i^-1} = eta(a_i), T_{a_i} = eta(a_i)^-1, T_{b_i} = eta(b_i), T_{b_i^-1} = eta(b_i)^-1.
// \throw std::invalid_argument when the side's name is not a generator of `group`.
GroupWord side_map_word(const FundamentalDomain& domain, const FuchsianGroup& group, int side);

}  // namespace erlangen
