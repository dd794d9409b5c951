#include "erlangen/render/structure_outputs.hpp"

#include "erlangen/io/piecewise_file.hpp"
#include "erlangen/io/structure_json.hpp"
#include "erlangen/io/write_mesh.hpp"
#include "erlangen/render/structure_figures.hpp"
#include "erlangen/render/viewer_page.hpp"

#include <future>
#include <stdexcept>

namespace erlangen::render {

namespace {

// The sphere and, where it was drawn on it, the common refinement of the punctured disk and the
// flipped triangulation (its puncture's star in no final face: -1).
std::vector<std::string> write_sphere_meshes(const SphericalStructure& sphere, const std::filesystem::path& folder) {
  write_obj((folder / "sphere.obj").string(), sphere.map.positions, sphere.closed.triangles());
  std::vector<std::string> files = {"sphere.obj"};
  if (!sphere.map.refinement_used) return files;
  const SphereRefinement& refinement = *sphere.map.refinement;
  write_obj((folder / "common_refinement.obj").string(), refinement.positions, refinement.mesh.triangles());
  PiecewiseFile faces((folder / "common_refinement_faces.txt").string());
  faces.text +=
      "# per face of common_refinement.obj: the input face (of the closed mesh the flow ran on) and the final "
      "triangulation's face of the punctured disk it lies in (-1: the puncture's star)\n";
  for (Index f = 0; f < refinement.mesh.face_count(); ++f) {
    const Index final_face =
        refinement.final_face[std::size_t(f)] == kInvalidIndex ? -1 : refinement.final_face[std::size_t(f)];
    faces.text += std::to_string(refinement.input_face[std::size_t(f)]) + ' ' + std::to_string(final_face) + '\n';
    faces.flush_when_full();
  }
  faces.close();
  files.push_back("common_refinement.obj");
  files.push_back("common_refinement_faces.txt");
  return files;
}

}  // namespace

std::vector<std::string> write_structure_outputs(const SurfaceStructure& s, const std::filesystem::path& folder,
                                                 const StructureOutputOptions& options) {
  if (!s.ok()) throw std::invalid_argument("write_structure_outputs: the structure failed: " + s.reason);
  std::filesystem::create_directories(folder);
  std::map<std::string, double> seconds = s.seconds;
  for (const auto& [stage, t] : options.seconds) seconds[stage] += t;
  std::vector<std::string> files;
  // The figures are drawn on a second thread beside the meshes and atlas.json (tens of MB on a
  // large mesh); the future is waited for before anything it reads goes, even when this thread
  // throws.
  std::future<std::pair<std::vector<std::string>, double>> figures;
  if (options.figures)
    figures = std::async(std::launch::async, [&] {
      const Stopwatch clock;
      std::vector<std::string> names = write_structure_figures(s, folder);
      return std::pair{std::move(names), clock.seconds()};
    });
  std::vector<std::string> meshes;
  if (const SphericalStructure* sphere = s.spherical()) {
    meshes = write_sphere_meshes(*sphere, folder);
  } else if (s.metric->uses_common_refinement()) {
    meshes = write_common_refinement(folder, *s.metric->refinement, s.closed_positions);
  }
  if (const HyperbolicStructure* h = s.hyperbolic()) write_atlas_json((folder / "atlas.json").string(), h->atlas);
  std::vector<std::string> figure_files;
  if (figures.valid()) {
    auto [names, figure_seconds] = figures.get();
    figure_files = std::move(names);
    seconds["figures"] = figure_seconds;
  } else {
    seconds["figures"] = 0;
  }
  // structure.json's order: the sphere's figures before its meshes, the other genera's
  // refinement before their figures.
  if (s.spherical()) {
    files = figure_files;
    files.insert(files.end(), meshes.begin(), meshes.end());
  } else {
    files = meshes;
    files.insert(files.end(), figure_files.begin(), figure_files.end());
  }
  if (s.hyperbolic()) files.push_back("atlas.json");
  if (options.viewer) files.push_back("viewer.html");
  files.push_back("structure.json");
  if (s.flat()) seconds["structure"] = options.started.seconds();
  if (s.spherical()) seconds["total"] = options.started.seconds();
  const nlohmann::json document = structure_json(s, files, seconds);
  if (options.viewer) {
    ViewerOptions viewer;
    viewer.max_faces = options.viewer_max_faces;
    viewer.files = files;
    viewer.structure_json = &document;
    viewer.input_positions = options.input_positions;
    write_viewer_page(s, folder / "viewer.html", viewer);
  }
  write_text_file((folder / "structure.json").string(), document.dump(2) + "\n");
  return files;
}

}  // namespace erlangen::render
