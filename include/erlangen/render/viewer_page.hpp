// viewer.html: one self-contained interactive page for a SurfaceStructure (docs/viewer.md), with
// the surface in 3D (WebGL2) beside the disk (genus >= 2: the universal cover's tiles in the
// Poincaré / Klein / upper half-plane model; genus 1: the flat cover; genus 0: the sphere), and a
// texture on the surface invariant under the deck group, so the cut's seams do not show. The
// page's sources are viewer/*.html, *.css, *.js in the repository, embedded at build time; the
// data goes in as one inlined JSON payload. Nothing is fetched when the page is opened.
#pragma once

#include "erlangen/structure/surface_structure.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace erlangen::render {

struct ViewerOptions {
  // Above this many faces the page shows a decimated copy of the surface (vertex clustering,
  // cut sides kept apart) with about this many faces, and says so.
  Index max_faces = 300000;
  // The other outputs, linked from the page (names relative to the page's folder).
  std::vector<std::string> files;
  // Headline numbers shown in the panel: structure.json's document (io/structure_json.hpp), whose
  // summary fields (flow, seconds, group, lattice, ...) are copied in; null: the counts of `s` only.
  const nlohmann::json* structure_json = nullptr;
  // Genus 0, when the sphere's closed mesh is the input (not subdivided, not a double): the input's
  // vertex positions give the area distortion colour map; empty: the page offers chart colours only.
  std::span<const Vec3> input_positions;
};

// What the page shows of `s` (an ok result), as the JSON text the page reads (docs/viewer.md).
std::string viewer_payload(const SurfaceStructure& s, const ViewerOptions& options = {});
// The whole page. \throw std::invalid_argument for a result that is not ok.
std::string viewer_page(const SurfaceStructure& s, const ViewerOptions& options = {});
// viewer_page() written to `path`. \throw Error when it cannot be written.
void write_viewer_page(const SurfaceStructure& s, const std::filesystem::path& path, const ViewerOptions& options = {});

}  // namespace erlangen::render
