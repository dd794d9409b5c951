#include "erlangen/io/group_json.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/hyperbolic/klein.hpp"
#include "erlangen/io/read_file.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace erlangen {

namespace {

using hyperbolic::Complex;
using hyperbolic::Mobius;

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& what) {
  throw InputError(location_prefix(file) + where + ": " + what);
}

Complex read_pair(const nlohmann::json& j, const std::string& file, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    fail(file, where, "expected [x, y], two numbers");
  const Complex c(j[0].get<double>(), j[1].get<double>());
  if (!std::isfinite(c.real()) || !std::isfinite(c.imag())) fail(file, where, "not finite");
  return c;
}

// nlohmann's parse message quotes the token it last read, whole and raw: a long string or number
// would make the message unbounded, and its control bytes (DEL is not escaped) would reach the
// terminal. The token is cut to its last 40 bytes, control bytes become '?', and the whole stays
// within 300 bytes, as every refusal's quote of the input (text_scanner.hpp's quote()).
std::string json_error_text(std::string s) {
  constexpr std::size_t kToken = 40, kWhole = 300;
  const std::string marker = "; last read: '";
  if (const std::size_t p = s.find(marker); p != std::string::npos) {
    const std::size_t begin = p + marker.size();
    std::size_t end = s.find("'; expected", begin);
    if (end == std::string::npos && s.back() == '\'') end = s.size() - 1;
    if (end != std::string::npos && end - begin > kToken) s.replace(begin, end - begin - kToken, "...");
  }
  for (char& c : s)
    if ((unsigned char)c < 0x20 || c == 0x7f) c = '?';
  if (s.size() > kWhole) s = s.substr(0, kWhole - 3) + "...";
  return s;
}

nlohmann::ordered_json pair(Complex c) { return {c.real(), c.imag()}; }

// a1, b1, …, ag, bg in that order, or an explanation.
std::string canonical_names_problem(const std::vector<PaperGenerator>& gens) {
  if (gens.size() % 2 != 0) return "an odd number of generators";
  for (std::size_t i = 0; i < gens.size(); ++i) {
    const std::string expected = std::string(i % 2 == 0 ? "a" : "b") + std::to_string(i / 2 + 1);
    if (gens[i].name != expected) return "generator " + std::to_string(i) + " should be named " + expected;
  }
  return "";
}

}  // namespace

PaperGroup paper_group_from_json(std::string_view text, const std::string& file) {
  if (text.size() > kMaxGroupFileBytes)
    throw InputError(location_prefix(file) + "the file holds " + std::to_string(text.size()) +
                     " bytes; a group file is at most 8 MB (some 80,000 generators)");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number beyond double's range
    throw InputError(location_prefix(file) + "not valid JSON: " + json_error_text(e.what()));
  }
  std::string root = "fuchsian_group";
  const nlohmann::json* list = &doc;
  if (doc.is_object()) {
    if (!doc.contains("fuchsian_group"))
      fail(file, "(top level)", "expected a list or an object with \"fuchsian_group\"");
    list = &doc["fuchsian_group"];
  } else {
    root = "";
  }
  if (!list->is_array()) fail(file, root.empty() ? "(top level)" : root, "expected a list of generators");
  if (list->empty()) fail(file, root.empty() ? "(top level)" : root, "no generators");
  PaperGroup result;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string at = root + "[" + std::to_string(i) + "]";
    const nlohmann::json& g = (*list)[i];
    if (!g.is_object()) fail(file, at, "expected an object with \"poincare\"");
    PaperGenerator gen;
    if (g.contains("name")) {
      if (!g["name"].is_string()) fail(file, at + ".name", "expected a string");
      gen.name = g["name"].get<std::string>();
    }
    if (!g.contains("poincare") || !g["poincare"].is_object())
      fail(file, at + ".poincare", "missing: expected {\"rotation\": [cos, sin], \"z0\": [x, y]}");
    const nlohmann::json& p = g["poincare"];
    if (!p.contains("rotation")) fail(file, at + ".poincare.rotation", "missing");
    if (!p.contains("z0")) fail(file, at + ".poincare.z0", "missing");
    Complex rotation = read_pair(p["rotation"], file, at + ".poincare.rotation");
    gen.map.z0 = read_pair(p["z0"], file, at + ".poincare.z0");
    if (!(std::abs(gen.map.z0) < 1))
      fail(file, at + ".poincare.z0",
           "|z0| = " + std::to_string(std::abs(gen.map.z0)) + ", must be < 1 (inside the disk)");
    const double r = std::abs(rotation);
    if (!(r > 1e-3))
      fail(file, at + ".poincare.rotation", "|rotation| = " + std::to_string(r) + ", must be e^{i theta} (unit length)");
    if (std::abs(r - 1) > 1e-6) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.9g", r);
      result.warnings.push_back(location_prefix(file) + at + ".poincare.rotation: |rotation| = " + buf +
                                ", renormalized to 1");
    }
    gen.map.rotation = rotation / r;
    result.generators.push_back(std::move(gen));
  }
  return result;
}

PaperGroup read_paper_group(const std::string& path) {
  const FileContents contents = read_regular_file(path);
  return paper_group_from_json(contents.view(), path);
}

nlohmann::ordered_json completed_group_json(const PaperGroup& group, const std::string& source) {
  const std::vector<PaperGenerator>& gens = group.generators;
  nlohmann::ordered_json out;
  out["source"] = source;
  std::vector<Mobius> maps;
  for (const PaperGenerator& g : gens) {
    const Mobius m = Mobius::from_paper(g.map);
    maps.push_back(m);
    nlohmann::ordered_json j;
    j["name"] = g.name ? nlohmann::ordered_json(*g.name) : nlohmann::ordered_json(nullptr);
    j["poincare"] = {{"rotation", pair(g.map.rotation)}, {"z0", pair(g.map.z0)}};
    const auto s = m.matrix();
    j["su11"] = {{pair(s[0][0]), pair(s[0][1])}, {pair(s[1][0]), pair(s[1][1])}};
    const Eigen::Matrix3d k = hyperbolic::klein_matrix(m);
    j["klein"] = nlohmann::ordered_json::array();
    for (int r = 0; r < 3; ++r) j["klein"].push_back({k(r, 0), k(r, 1), k(r, 2)});
    j["trace"] = m.trace();
    j["translation_length"] = m.translation_length();
    j["hyperbolic"] = m.is_hyperbolic();
    out["fuchsian_group"].push_back(j);
  }
  std::string relation;
  for (std::size_t i = 0; i < gens.size(); i += 2) {
    const std::string a = "a" + std::to_string(i / 2 + 1), b = "b" + std::to_string(i / 2 + 1);
    relation += (relation.empty() ? "" : " ") + a + " " + b + " " + a + "^-1 " + b + "^-1";
  }
  const std::string problem = canonical_names_problem(gens);
  double residual = 0;
  bool representable = true;
  try {
    if (problem.empty()) residual = hyperbolic::canonical_relation(maps).distance_to_identity();
  } catch (const std::invalid_argument&) {
    representable = false;  // the product's entries grew past what double keeps in SU(1,1)
  }
  if (problem.empty() && (!representable || !std::isfinite(residual))) {
    out["relation"] = relation;
    out["relation_residual"] = nullptr;
    out["relation_note"] =
        "the product of the " + std::to_string(gens.size()) +
        " maps in the relation cannot be evaluated in double precision (its SU(1,1) entries grow until "
        "|a|^2 - |b|^2 = 1 is lost to rounding or overflow)";
  } else if (problem.empty()) {
    out["relation"] = relation;
    out["relation_residual"] = residual;
  } else {
    out["relation"] = nullptr;
    out["relation_residual"] = nullptr;
    out["relation_note"] = "no canonical relation: " + problem + " (names must be a1, b1, ..., ag, bg in order)";
  }
  out["relation_convention"] =
      "eta(g1 g2 ... gn) = eta(gn) o ... o eta(g1); residual = min over +-I of the max |entry| of the "
      "normalized SU(1,1) product minus +-I";
  return out;
}

}  // namespace erlangen
