// Everything `erlangen structure` writes for a result, into one folder: the figures
// (structure_figures.hpp), the meshes (sphere.obj, common_refinement.obj and its face list),
// atlas.json (genus >= 2), viewer.html (viewer_page.hpp) and structure.json last (docs/structure.md).
#pragma once

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/structure/surface_structure.hpp"

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace erlangen::render {

struct StructureOutputOptions {
  bool figures = true;
  // viewer.html (render/viewer_page.hpp), linking the other outputs.
  bool viewer = true;
  // Above this many faces the viewer shows a decimated surface (ViewerOptions::max_faces).
  Index viewer_max_faces = 300000;
  // Genus 0: the input's vertex positions, for the viewer's area distortion colour map (optional).
  std::span<const Vec3> input_positions;
  // Stages the caller timed before the structure (e.g. "load"), added to the JSON's seconds.
  std::map<std::string, double> seconds;
  // When the caller's run started: the JSON's total ("structure" at genus 1, "total" at genus 0).
  Stopwatch started;
};

// Writes the outputs of an ok result into `folder` (created when missing); returns the files'
// names in structure.json's order. \throw Error when a file cannot be written;
// std::invalid_argument for a result that is not ok.
std::vector<std::string> write_structure_outputs(const SurfaceStructure& s, const std::filesystem::path& folder,
                                                 const StructureOutputOptions& options = {});

}  // namespace erlangen::render
