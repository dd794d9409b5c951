// What the Python module's results hold (the library's results and the validated input, whose
// maps put every array in the input's numbering) and the records made from them.
#pragma once

#include "arrays.hpp"

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/flow/uniformization.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/structure/surface_structure.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace erlangen::python {

// The validated input: the surface the library computed on, and the input's own counts.
struct InputMesh {
  Surface surface;
  Index input_vertices = 0;  // rows of V (or the file's vertices), the numbering of every output
  Index input_faces = 0;     // rows of F (or the file's triangles)
  bool has_positions = true;
  std::string source;  // names the mesh in messages
};

// uniformize()'s result, or the metric inside a structure (then `owner` keeps it alive).
struct MetricResult {
  std::shared_ptr<const InputMesh> input;
  std::shared_ptr<const void> owner;
  const Uniformization* u = nullptr;
  double tolerance = 1e-10;
  MetricSource source = MetricSource::Positions;
  Outcome outcome;  // Uniformization::usable_metric() on the input's own edges
};

// structure()'s result.
struct StructureResult {
  std::shared_ptr<const InputMesh> input;
  SurfaceStructure s;
  double load_seconds = 0;                  // reading and validating the input, as the CLI's "load"
  Stopwatch started;                        // when structure() was called: write()'s totals count from here
  std::vector<std::string> files;           // what the last write() wrote, for to_dict()
  std::map<std::string, py::object> cache;  // records made once, on first access
};

// Input numbering: a surface vertex's input vertex (kInvalidIndex stays -1) and a surface face's.
std::int64_t input_vertex(const InputMesh& input, Index surface_vertex);
std::int64_t input_face(const InputMesh& input, Index surface_face);

// The records of docs/python.md; each returns None where the genus has no such thing.
py::object metric_edges(const MetricResult& m);    // E x 2
py::object metric_lengths(const MetricResult& m);  // E
py::object metric_u(const MetricResult& m);        // per input vertex
py::object metric_history(const MetricResult& m);  // list of dicts

py::object structure_group(const StructureResult& r);
py::object structure_basis(const StructureResult& r);
py::object structure_domain(const StructureResult& r);
py::object structure_atlas(const StructureResult& r);
py::object structure_cover(const StructureResult& r);
py::object structure_geodesic_domain(const StructureResult& r);
py::object structure_lattice(const StructureResult& r);
py::object structure_sphere(const StructureResult& r);
py::object structure_points(const StructureResult& r);
py::object structure_distortion(const StructureResult& r);

}  // namespace erlangen::python
