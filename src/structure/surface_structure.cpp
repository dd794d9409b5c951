#include "erlangen/structure/surface_structure.hpp"

#include "structure_stages.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/core/stopwatch.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"

#include <string>

namespace erlangen {

const char* quad_precision_name(QuadPrecision q) { return q == QuadPrecision::Always ? "always" : "when-needed"; }

QuadPrecision quad_precision_from_name(const std::string& name) {
  if (name == "when-needed") return QuadPrecision::WhenNeeded;
  if (name == "always") return QuadPrecision::Always;
  throw InputError("unknown quad precision '" + name + "' (when-needed, always)");
}

const char* group_path_name(GroupPath p) {
  switch (p) {
    case GroupPath::WhenNeeded: return "when-needed";
    case GroupPath::Words: return "words";
    case GroupPath::Direct: return "direct";
  }
  return "when-needed";
}

GroupPath group_path_from_name(const std::string& name) {
  if (name == "when-needed") return GroupPath::WhenNeeded;
  if (name == "words") return GroupPath::Words;
  if (name == "direct") return GroupPath::Direct;
  throw InputError("unknown group path '" + name + "' (when-needed, words, direct)");
}

const HalfedgeMesh& SurfaceStructure::closed_mesh() const {
  if (!metric) throw std::logic_error("SurfaceStructure::closed_mesh: genus >= 1 only");
  return metric->uses_common_refinement() ? metric->refinement->mesh : metric->mesh;
}

const EdgeData<double>& SurfaceStructure::closed_input_lengths() const {
  if (!metric) throw std::logic_error("SurfaceStructure::closed_input_lengths: genus >= 1 only");
  return metric->uses_common_refinement() ? metric->refinement->input_lengths : metric->input_lengths;
}

const EdgeData<double>& SurfaceStructure::closed_metric_lengths() const {
  if (!metric) throw std::logic_error("SurfaceStructure::closed_metric_lengths: genus >= 1 only");
  return metric->uses_common_refinement() ? metric->refinement->lengths : metric->mesh_lengths;
}

namespace detail {

void uniformize_for_structure(SurfaceStructure& result, const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                              std::span<const Vec3> positions, const StructureOptions& options) {
  const StageLog log(result, options);
  log.stage(result.genus == 1 ? "Ricci flow (flat)" : "Ricci flow");
  const Stopwatch clock;
  UniformizationOptions uniform;
  uniform.scheme = options.scheme.value_or(ConformalScheme::VertexScaling);
  uniform.flow = options.flow;
  // On the closed mesh itself, then carried to each refined one exactly: the refinement's
  // slivers would distort a circle-packing fit, slow Newton down and (genus 1) bend the double's
  // mirror line.
  result.metric = uniformize(mesh, lengths, uniform);
  log.add_seconds("flow", clock.seconds());
  require(result.metric->usable_metric(/*accepts_refinement=*/true));
  const Uniformization& metric = *result.metric;
  if (positions.empty()) return;
  std::vector<Vec3> closed_positions;
  closed_positions.reserve(std::size_t(metric.mesh.vertex_count()));
  for (Index v = 0; v < metric.mesh.vertex_count(); ++v)
    closed_positions.push_back(
        positions[std::size_t(metric.double_cover ? metric.double_cover->original_vertex[v] : v)]);
  // Where straightening the input's edges folds faces, the rest runs on the common refinement of
  // the input and the flipped triangulation, which carries the final metric exactly.
  if (metric.uses_common_refinement())
    closed_positions = common_refinement_positions(*metric.refinement, metric.mesh, closed_positions);
  result.closed_positions = std::move(closed_positions);
}

}  // namespace detail

SurfaceStructure surface_structure(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                   const StructureOptions& options, std::span<const Vec3> positions) {
  if (mesh.face_count() == 0) throw InputError("the surface has no faces");
  if (lengths.size() != mesh.edge_count())
    throw InputError("the lengths are given for " + std::to_string(lengths.size()) + " edges, the surface has " +
                     std::to_string(mesh.edge_count()));
  if (!positions.empty() && positions.size() != std::size_t(mesh.vertex_count()))
    throw InputError("the positions are given for " + std::to_string(positions.size()) + " vertices, the surface has " +
                     std::to_string(mesh.vertex_count()));
  for (const auto& [what, vertex] :
       {std::pair{"base vertex", options.base_vertex}, std::pair{"puncture vertex", options.puncture_vertex}})
    if (vertex && (*vertex < 0 || *vertex >= mesh.vertex_count()))
      throw InputError("the " + std::string(what) + " " + std::to_string(*vertex) +
                       " is not a vertex of the surface (it has " + std::to_string(mesh.vertex_count()) + " vertices)");

  SurfaceStructure result;
  // The structure does not depend on the scale; far from 1 the lengths and positions are divided
  // by a power of two (exactly) so that no square or product of lengths over- or underflows.
  result.length_scale = normalizing_length_scale(lengths);
  EdgeData<double> scaled_lengths;
  std::vector<Vec3> scaled_positions;
  if (result.length_scale != 1) {
    scaled_lengths = lengths;
    for (double& l : scaled_lengths) l /= result.length_scale;
    scaled_positions.assign(positions.begin(), positions.end());
    for (Vec3& p : scaled_positions) p /= result.length_scale;
  }
  const EdgeData<double>& metric = result.length_scale != 1 ? scaled_lengths : lengths;
  const std::span<const Vec3> placed = result.length_scale != 1 ? std::span<const Vec3>(scaled_positions) : positions;
  result.vertices = mesh.vertex_count();
  result.faces = mesh.face_count();
  result.boundary_loops = mesh.boundary_loop_count();
  result.doubled = result.boundary_loops > 0;
  result.tolerance = options.flow.tolerance;
  result.metric_source = positions.empty() ? MetricSource::Lengths : options.metric_source;
  // The double of a surface with Euler characteristic chi has 2 chi (its boundary circles add
  // nothing), so genus 1 - chi; a closed surface has genus (2 - chi) / 2.
  const int chi = mesh.euler_characteristic();
  result.genus = result.doubled ? 1 - chi : (2 - chi) / 2;
  if (options.puncture_vertex && result.genus != 0)
    throw InputError("the puncture vertex applies to genus 0 only, this surface has genus " +
                     std::to_string(result.genus));
  if (result.genus == 0 && options.scheme == ConformalScheme::CirclePacking)
    throw InputError(
        "the circle-packing scheme: genus 0 is mapped to the sphere by vertex scaling only; use vertex-scaling "
        "(flips) or vertex-scaling-fixed, or leave the scheme out");
  if (result.genus < 0)
    throw InputError("the surface has Euler characteristic " + std::to_string(chi) + ", no orientable genus");

  try {
    if (result.genus == 0) {
      detail::spherical_structure(result, mesh, metric, placed, options);
    } else {
      detail::uniformize_for_structure(result, mesh, metric, placed, options);
      if (result.genus == 1) detail::flat_structure(result, options);
      else detail::hyperbolic_structure(result, options);
    }
    result.status = Status::Ok;
  } catch (const detail::StageFailure& failure) {
    result.status = failure.outcome.status;
    result.reason = failure.outcome.reason;
  }
  return result;
}

}  // namespace erlangen
