// `erlangen group`'s input and output (docs/group.md): a published Fuchsian group in the paper's
// form φ(z) = e^{iθ}(z − z0)/(1 − z̄0 z), read from JSON with every refusal naming the file and the
// JSON path, and its completion (SU(1,1) and Klein matrices, traces, translation lengths, the
// canonical relation's residual) as the document the command prints.
#pragma once

#include "erlangen/hyperbolic/mobius.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace erlangen {

struct PaperGenerator {
  std::optional<std::string> name;
  hyperbolic::PaperMobius map;  // rotation renormalized to unit length, |z0| < 1
};

struct PaperGroup {
  std::vector<PaperGenerator> generators;  // at least one
  std::vector<std::string> warnings;       // "FILE: fuchsian_group[0].poincare.rotation: ... renormalized to 1"
};

// A group file's text at most this long (some 80,000 generators): a parsed document takes ~50
// times its text, so the bound keeps memory and time bounded whatever the file holds.
inline constexpr std::size_t kMaxGroupFileBytes = std::size_t(8) << 20;

// \throw InputError "SOURCE: not valid JSON: ...", "SOURCE: fuchsian_group[1].poincare.z0: ..."
//        for text that is not a group as docs/group.md describes it, or longer than kMaxGroupFileBytes.
PaperGroup paper_group_from_json(std::string_view text, const std::string& source);
// The same from a file (read_regular_file's refusals first).
PaperGroup read_paper_group(const std::string& path);

// The document `erlangen group` prints: "source", "fuchsian_group" (each generator completed),
// "relation", "relation_residual" (null with a "relation_note" when the names are not
// a1, b1, ..., ag, bg or the product is beyond double precision), "relation_convention".
// Never throws for a group paper_group_from_json returned.
nlohmann::ordered_json completed_group_json(const PaperGroup& group, const std::string& source);

}  // namespace erlangen
