// `erlangen group FILE.json`: completes a published Fuchsian group (the paper's (e^{iθ}, z0) form)
// with its SU(1,1) and Klein matrices, traces, translation lengths and the canonical relation's
// residual. Schema: docs/group.md.
#include "cli_support.hpp"
#include "commands.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/read_file.hpp"
#include "erlangen/hyperbolic/klein.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace erlangen::cli {

namespace {

using hyperbolic::Complex;
using hyperbolic::Mobius;

struct Generator {
  nlohmann::json name;  // string or null
  Complex rotation, z0;
};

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

std::vector<Generator> read_generators(const std::string& file, std::vector<std::string>& warnings) {
  const FileContents contents = read_regular_file(file);
  // A generator takes ~100 bytes of JSON and ~50 times that as a parsed document: a bound on the
  // file keeps memory and time bounded.
  constexpr std::size_t kMaxBytes = std::size_t(8) << 20;
  if (contents.size > kMaxBytes)
    throw InputError(location_prefix(file) + "the file holds " + std::to_string(contents.size >> 20) +
                     " MB; a group file is at most 8 MB (some 80,000 generators)");
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(contents.view());
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number beyond double's range
    throw InputError(location_prefix(file) + "not valid JSON: " + e.what());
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
  std::vector<Generator> result;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string at = root + "[" + std::to_string(i) + "]";
    const nlohmann::json& g = (*list)[i];
    if (!g.is_object()) fail(file, at, "expected an object with \"poincare\"");
    Generator gen;
    if (g.contains("name")) {
      if (!g["name"].is_string()) fail(file, at + ".name", "expected a string");
      gen.name = g["name"];
    }
    if (!g.contains("poincare") || !g["poincare"].is_object())
      fail(file, at + ".poincare", "missing: expected {\"rotation\": [cos, sin], \"z0\": [x, y]}");
    const nlohmann::json& p = g["poincare"];
    if (!p.contains("rotation")) fail(file, at + ".poincare.rotation", "missing");
    if (!p.contains("z0")) fail(file, at + ".poincare.z0", "missing");
    gen.rotation = read_pair(p["rotation"], file, at + ".poincare.rotation");
    gen.z0 = read_pair(p["z0"], file, at + ".poincare.z0");
    if (!(std::abs(gen.z0) < 1))
      fail(file, at + ".poincare.z0", "|z0| = " + std::to_string(std::abs(gen.z0)) + ", must be < 1 (inside the disk)");
    const double r = std::abs(gen.rotation);
    if (!(r > 1e-3))
      fail(file, at + ".poincare.rotation",
           "|rotation| = " + std::to_string(r) + ", must be e^{i theta} (unit length)");
    if (std::abs(r - 1) > 1e-6) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.9g", r);
      warnings.push_back(location_prefix(file) + at + ".poincare.rotation: |rotation| = " + buf +
                         ", renormalized to 1");
    }
    gen.rotation /= r;
    result.push_back(gen);
  }
  return result;
}

nlohmann::ordered_json pair(Complex c) { return {c.real(), c.imag()}; }

// a1, b1, …, ag, bg in that order, or an explanation.
std::string canonical_names_problem(const std::vector<Generator>& gens) {
  if (gens.size() % 2 != 0) return "an odd number of generators";
  for (std::size_t i = 0; i < gens.size(); ++i) {
    const std::string expected = std::string(i % 2 == 0 ? "a" : "b") + std::to_string(i / 2 + 1);
    if (!gens[i].name.is_string() || gens[i].name.get<std::string>() != expected)
      return "generator " + std::to_string(i) + " should be named " + expected;
  }
  return "";
}

}  // namespace

Action add_group_command(CLI::App& app, const GlobalOptions& global) {
  auto file = std::make_shared<std::string>();
  app.add_option("file", *file,
                 "JSON: {\"fuchsian_group\": [{\"name\", \"poincare\": {\"rotation\", \"z0\"}}, ...]} or the bare list")
      ->required();
  return [file, &global]() {
    std::vector<std::string> warnings;
    const std::vector<Generator> gens = read_generators(*file, warnings);
    print_warnings(warnings, global);

    nlohmann::ordered_json out;
    out["source"] = *file;
    std::vector<Mobius> maps;
    for (const Generator& g : gens) {
      const Mobius m = Mobius::from_paper(g.rotation, g.z0);
      maps.push_back(m);
      nlohmann::ordered_json j;
      j["name"] = g.name;
      j["poincare"] = {{"rotation", pair(g.rotation)}, {"z0", pair(g.z0)}};
      const auto s = m.matrix();
      j["su11"] = {{pair(s[0][0]), pair(s[0][1])}, {pair(s[1][0]), pair(s[1][1])}};
      const Eigen::Matrix3d k = hyperbolic::klein_matrix(m);
      j["klein"] = nlohmann::json::array();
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
    std::cout << out.dump(2) << "\n";
    return 0;
  };
}

}  // namespace erlangen::cli
