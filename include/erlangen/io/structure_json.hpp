// structure.json and atlas.json from a SurfaceStructure (docs/structure.md), and the common
// refinement's files.
#pragma once

#include "erlangen/structure/surface_structure.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace erlangen {

// The document structure.json holds for an ok result: topology, geometry, flow, and per genus the
// map to the sphere, the lattice or the Fuchsian group, the atlases; `files` the outputs written
// beside it, `seconds` the stage times (the result's, with what the caller timed added).
nlohmann::json structure_json(const SurfaceStructure& s, const std::vector<std::string>& files,
                              const std::map<std::string, double>& seconds);

// atlas.json (genus >= 2): per chart its faces, vertices and their Poincaré and Klein coordinates,
// written piecewise (it grows with the mesh and is never held in memory at once). \throw Error
// when the file cannot be written.
void write_atlas_json(const std::string& path, const HyperbolicAtlas& atlas);

// common_refinement.obj (the refinement's vertices at `positions`) and
// common_refinement_faces.txt (per face: the input face and the final triangulation's face);
// returns the files' names.
std::vector<std::string> write_common_refinement(const std::filesystem::path& folder, const CommonRefinement& r,
                                                 const std::vector<Vec3>& positions);

}  // namespace erlangen
