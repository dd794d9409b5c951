// erlangen._erlangen: the Python binding of the library (docs/python.md). A thin layer: arrays
// in (checked and converted), one library call with the GIL released, results out as NumPy
// arrays in the input's vertex and face numbering. No algorithm lives here.
#include "arrays.hpp"
#include "results.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/generate/builtin_surface.hpp"
#include "erlangen/geometry/edge_length_geometry.hpp"
#include "erlangen/io/edge_lengths.hpp"
#include "erlangen/io/mesh_report_json.hpp"
#include "erlangen/io/metric_json.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/io/structure_json.hpp"
#include "erlangen/render/structure_outputs.hpp"
#include "erlangen/topology/mesh_report.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace erlangen::python {

using namespace pybind11::literals;

namespace {

// The module's exception types (set at import).
PyObject* input_error_type = nullptr;
PyObject* topology_error_type = nullptr;
PyObject* geometry_error_type = nullptr;
PyObject* solver_error_type = nullptr;
PyObject* warning_type = nullptr;

bool is_path(const py::handle& x) { return py::isinstance<py::str>(x) || py::hasattr(x, "__fspath__"); }

std::string fspath(const py::handle& x) { return py::module_::import("os").attr("fspath")(x).cast<std::string>(); }

void warn(const std::string& message) {
  if (PyErr_WarnEx(warning_type, message.c_str(), 2) != 0) throw py::error_already_set();
}

// A not-ok result as erlangen.SolverError with the one-line message, carrying status, reason and
// the result itself.
[[noreturn]] void raise_solver_error(const std::string& message, const Outcome& outcome, py::object result) {
  py::object error = py::reinterpret_borrow<py::object>(solver_error_type)(message);
  error.attr("status") = status_name(outcome.status);
  error.attr("reason") = outcome.reason;
  error.attr("result") = std::move(result);
  PyErr_SetObject(solver_error_type, error.ptr());
  throw py::error_already_set();
}

// The input as a PolygonSoup: a mesh file (V a path, F None) or the arrays V (None for an
// intrinsic metric: then only F's vertex count) and F.
PolygonSoup input_soup(const py::object& V, const py::object& F, const std::string& source, bool& has_positions) {
  has_positions = true;
  if (!V.is_none() && is_path(V)) {
    if (!F.is_none()) throw py::type_error("give either a mesh file or the arrays V and F, not a file and F");
    const std::string path = fspath(V);
    py::gil_scoped_release release;
    return read_mesh(path);
  }
  if (F.is_none()) throw py::type_error("F (the m x 3 triangles) is required when V is not a mesh file");
  const std::vector<std::array<long long, 3>> triangles = triangles_from(F);
  std::vector<Vec3> positions;
  if (V.is_none()) {
    has_positions = false;
    long long count = 0;
    for (const auto& t : triangles)
      for (long long v : t) count = std::max(count, v + 1);
    if (count > std::numeric_limits<Index>::max())
      refuse(location_prefix(source) + "F holds a vertex index beyond any mesh");
    positions.assign(std::size_t(count), Vec3::Zero());
  } else {
    positions = positions_from(V);
  }
  py::gil_scoped_release release;
  return soup_from_arrays(source, std::move(positions), triangles);
}

// The validated input and its metric (the positions' lengths, a lengths file, or rows).
struct LoadedInput {
  std::shared_ptr<InputMesh> input;
  EdgeData<double> lengths;
  std::vector<std::string> warnings;  // the reader's and the builder's
};

LoadedInput load_input(const py::object& V, const py::object& F, const py::object& lengths, const py::object& component,
                       std::string source) {
  if (!V.is_none() && is_path(V)) source = fspath(V);
  LoadedInput loaded;
  auto input = std::make_shared<InputMesh>();
  input->source = source;
  bool has_positions = true;
  const PolygonSoup soup = input_soup(V, F, source, has_positions);
  input->has_positions = has_positions;
  input->input_vertices = Index(soup.positions.size());
  input->input_faces = Index(soup.triangles.size());
  if (!has_positions && lengths.is_none())
    refuse(location_prefix(source) +
           "without V (positions) the metric must be given as lengths= ('i j length' rows or a file)");
  SurfaceBuildOptions options;
  if (!component.is_none()) {
    const std::string text = py::str(component).cast<std::string>();
    try {
      options = component_choice_from_string(text);
    } catch (const std::invalid_argument&) {
      refuse(location_prefix(source) + "component must be 'largest' or a component number (0 is the largest), not " +
             py::repr(component).cast<std::string>());
    }
  }
  options.component_choice_hint = "component=N (0 is the largest) or component='largest'";
  // With lengths given the positions only place figures: flat faces in them are no error.
  options.reject_degenerate_faces = lengths.is_none();
  {
    py::gil_scoped_release release;
    input->surface = build_surface(soup, options);
  }
  loaded.warnings = soup.warnings;
  loaded.warnings.insert(loaded.warnings.end(), input->surface.warnings.begin(), input->surface.warnings.end());
  if (!has_positions) input->surface.positions.clear();
  if (lengths.is_none()) {
    py::gil_scoped_release release;
    loaded.lengths = edge_lengths_from_positions(input->surface.mesh, input->surface.positions);
  } else if (is_path(lengths)) {
    const std::string path = fspath(lengths);
    py::gil_scoped_release release;
    loaded.lengths = read_edge_lengths(path, input->surface);
  } else {
    const std::vector<EdgeLengthRow> rows = length_rows_from(lengths);
    try {
      py::gil_scoped_release release;
      loaded.lengths = edge_lengths_from_rows(input->surface, rows);
    } catch (const InputError& e) {
      throw InputError(location_prefix(source) + e.what());
    } catch (const GeometryError& e) {
      throw GeometryError(location_prefix(source) + e.what());
    }
  }
  loaded.input = std::move(input);
  return loaded;
}

FlowMethod flow_method_from(const std::string& name) {
  if (name == "newton") return FlowMethod::Newton;
  if (name == "gradient") return FlowMethod::Gradient;
  refuse("unknown method '" + name + "' (newton, gradient)");
}

// The flow options every call shares, checked as the CLI's flags are.
FlowOptions flow_options(const std::string& method, double tolerance, int max_iterations,
                         const py::object& on_iteration, const py::object*& callback) {
  FlowOptions options;
  options.method = flow_method_from(method);
  if (!(tolerance > 0) || !std::isfinite(tolerance)) refuse("tolerance must be positive and finite");
  if (max_iterations < 0) refuse("max_iterations must be 0 (the method's default) or positive");
  options.tolerance = tolerance;
  options.max_iterations = max_iterations;
  callback = on_iteration.is_none() ? nullptr : &on_iteration;
  if (callback) {
    // Called with the GIL released: take it for the call. The lambda holds a pointer, never a
    // copy of the Python object (the library copies its options without the GIL).
    options.on_iteration = [callback](const FlowIterate& it) {
      py::gil_scoped_acquire acquire;
      (*callback)(py::dict("iteration"_a = it.iteration, "max_curvature_error"_a = it.max_curvature_error,
                           "energy"_a = it.energy, "step"_a = it.step, "seconds"_a = it.seconds));
    };
  }
  return options;
}

// An input vertex index given as an option, as the surface's vertex.
Index surface_vertex_option(const InputMesh& input, long long vertex, const char* name) {
  const auto& file_vertex = input.surface.input_vertex;
  const auto found = vertex < 0 || vertex > std::numeric_limits<Index>::max()
                         ? file_vertex.end()
                         : std::find(file_vertex.begin(), file_vertex.end(), Index(vertex));
  if (found == file_vertex.end())
    refuse(location_prefix(input.source) + name + "=" + std::to_string(vertex) +
           " is not a vertex of the surface (it has " + std::to_string(input.surface.mesh.vertex_count()) +
           " vertices)");
  return Index(found - file_vertex.begin());
}

py::object metric_object(std::shared_ptr<MetricResult> m) { return py::cast(std::move(m)); }

// ---- the module's functions ----

py::tuple read_mesh_arrays(const py::object& path) {
  const std::string file = fspath(path);
  PolygonSoup soup;
  {
    py::gil_scoped_release release;
    soup = read_mesh(file);
  }
  for (const std::string& w : soup.warnings) warn(w);
  auto F = index_array({py::ssize_t(soup.triangles.size()), 3});
  for (std::size_t t = 0; t < soup.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) F.mutable_data()[3 * t + std::size_t(k)] = soup.triangles[t][std::size_t(k)];
  return py::make_tuple(points_array(soup.positions), F);
}

py::object info(const py::object& V, const py::object& F, const std::string& source) {
  if (V.is_none()) refuse("info() needs V: the report includes angles and the bounding box");
  bool has_positions = true;
  const std::string name = is_path(V) ? fspath(V) : source;
  const PolygonSoup soup = input_soup(V, F, name, has_positions);
  for (const std::string& w : soup.warnings) warn(w);
  std::string text;
  {
    py::gil_scoped_release release;
    text = mesh_report_json(analyze_mesh(soup), name).dump();
  }
  return from_json_text(text);
}

py::tuple generate(const std::string& kind, long faces, int genus, double major_radius, double minor_radius,
                   double inner_radius) {
  SurfaceOptions options;
  PolygonSoup soup;
  try {
    options.kind = surface_kind_from_name(kind);
    options.target_faces = faces;
    options.genus = genus;
    options.major_radius = major_radius;
    options.minor_radius = minor_radius;
    options.inner_radius = inner_radius;
    py::gil_scoped_release release;
    soup = generate_surface(options);
  } catch (const std::invalid_argument& e) {
    refuse(e.what());
  }
  auto F = index_array({py::ssize_t(soup.triangles.size()), 3});
  for (std::size_t t = 0; t < soup.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) F.mutable_data()[3 * t + std::size_t(k)] = soup.triangles[t][std::size_t(k)];
  return py::make_tuple(points_array(soup.positions), F);
}

py::object uniformize_call(const py::object& V, const py::object& F, const py::object& lengths,
                           const std::string& scheme, const std::string& method, double tolerance, int max_iterations,
                           const py::object& component, const py::object& on_iteration, bool check,
                           const std::string& source) {
  UniformizationOptions options;
  options.scheme = conformal_scheme_from_name(scheme);
  const py::object* callback = nullptr;
  options.flow = flow_options(method, tolerance, max_iterations, on_iteration, callback);
  LoadedInput loaded = load_input(V, F, lengths, component, source);
  const InputMesh& input = *loaded.input;
  const HalfedgeMesh& mesh = input.surface.mesh;
  const int chi = mesh.euler_characteristic();
  const int genus = mesh.boundary_loop_count() > 0 ? 1 - chi : (2 - chi) / 2;
  if (genus <= 0)
    refuse(location_prefix(input.source) +
           "uniformize() computes flat and hyperbolic metrics; this surface has genus 0" +
           (mesh.boundary_loop_count() > 0 ? " (a disk: its double is a sphere)" : "") +
           ": structure() maps it to the sphere");
  auto u = std::make_shared<Uniformization>();
  {
    py::gil_scoped_release release;
    *u = uniformize(mesh, loaded.lengths, options);
  }
  auto m = std::make_shared<MetricResult>();
  m->input = loaded.input;
  m->owner = u;
  m->u = u.get();
  m->tolerance = tolerance;
  m->source = input.has_positions && lengths.is_none() ? MetricSource::Positions : MetricSource::Lengths;
  m->outcome = u->usable_metric(/*accepts_refinement=*/false);
  for (const std::string& w : loaded.warnings) warn(w);
  py::object result = metric_object(m);
  if (check && !m->outcome.ok())
    raise_solver_error(location_prefix(input.source) + m->outcome.reason, m->outcome, result);
  return result;
}

py::object structure_call(const py::object& V, const py::object& F, const py::object& lengths, const py::object& scheme,
                          const std::string& method, double tolerance, int max_iterations,
                          const py::object& base_vertex, const py::object& puncture_vertex,
                          const std::string& quad_precision, const std::string& group_path, int layers,
                          double min_tile_size, const py::object& progress, const py::object& on_iteration,
                          const py::object& component, bool check, const std::string& source) {
  const Stopwatch started;
  StructureOptions options;
  if (!scheme.is_none()) options.scheme = conformal_scheme_from_name(scheme.cast<std::string>());
  const py::object* iteration_callback = nullptr;
  options.flow = flow_options(method, tolerance, max_iterations, on_iteration, iteration_callback);
  options.quad_precision = quad_precision_from_name(quad_precision);
  options.group_path = group_path_from_name(group_path);
  if (layers < 0 || layers > 6) refuse("layers must be in 0..6, not " + std::to_string(layers));
  if (!(min_tile_size >= 1e-6 && min_tile_size <= 1.0)) refuse("min_tile_size must be in [1e-6, 1]");
  options.cover = {layers, min_tile_size};
  const py::object* progress_callback = progress.is_none() ? nullptr : &progress;
  if (progress_callback)
    options.progress = [progress_callback](std::string_view stage, double) {
      py::gil_scoped_acquire acquire;
      (*progress_callback)(std::string(stage));
    };

  LoadedInput loaded = load_input(V, F, lengths, component, source);
  auto result = std::make_shared<StructureResult>();
  result->input = loaded.input;
  result->started = started;
  const InputMesh& input = *loaded.input;
  if (!base_vertex.is_none())
    options.base_vertex = surface_vertex_option(input, base_vertex.cast<long long>(), "base_vertex");
  if (!puncture_vertex.is_none())
    options.puncture_vertex = surface_vertex_option(input, puncture_vertex.cast<long long>(), "puncture_vertex");
  options.metric_source = lengths.is_none() ? MetricSource::Positions : MetricSource::Lengths;
  result->load_seconds = started.seconds();
  try {
    py::gil_scoped_release release;
    result->s = surface_structure(input.surface.mesh, loaded.lengths, options, input.surface.positions);
  } catch (const InputError& e) {
    throw InputError(location_prefix(input.source) + e.what());
  }
  std::vector<std::string> warnings = loaded.warnings;
  warnings.insert(warnings.end(), result->s.warnings.begin(), result->s.warnings.end());
  result->s.warnings = std::move(warnings);
  const Outcome outcome = result->s.outcome();
  py::object object = py::cast(result);
  if (check && !outcome.ok()) raise_solver_error(location_prefix(input.source) + outcome.reason, outcome, object);
  return object;
}

// structure.json's document: the result's stage times with the load and the run's total added
// as the CLI adds them (write() adds the figures' time), and the files the last write() wrote.
std::string structure_document(const StructureResult& r) {
  const SurfaceStructure& s = r.s;
  if (!s.ok()) raise_solver_error(location_prefix(r.input->source) + s.reason, s.outcome(), py::none());
  std::map<std::string, double> seconds = s.seconds;
  seconds["load"] += r.load_seconds;
  if (!seconds.count("figures")) seconds["figures"] = 0;
  if (s.flat()) seconds["structure"] = r.started.seconds();
  if (s.spherical()) seconds["total"] = r.started.seconds();
  return structure_json(s, r.files, seconds).dump();
}

// Records are made once per result, on first access.
template <typename Make>
py::object cached(StructureResult& r, const char* key, const Make& make) {
  auto it = r.cache.find(key);
  if (it == r.cache.end()) it = r.cache.emplace(key, make(r)).first;
  return it->second;
}

// OpenBLAS (CHOLMOD's BLAS, and NumPy's on Debian) on one thread unless the user chose, as the
// CLI runs it (app/main.cpp): its idle threads spin beside the OpenMP loops, and a threaded BLAS
// rounds the supernodal factorization differently, so that the numbers would differ from the CLI's.
void single_threaded_blas() {
  if (std::getenv("OPENBLAS_NUM_THREADS")) return;
  void* openblas = ::dlopen("libopenblas.so.0", RTLD_LAZY | RTLD_NOLOAD);
  if (!openblas) return;
  if (auto set_threads = reinterpret_cast<void (*)(int)>(::dlsym(openblas, "openblas_set_num_threads"))) set_threads(1);
  ::dlclose(openblas);
}

std::string geometry_name(const SurfaceStructure& s) {
  if (s.spherical() || s.genus == 0) return "spherical";
  if (s.metric) return background_name(s.metric->background);
  return s.genus == 1 ? background_name(Background::Euclidean) : background_name(Background::Hyperbolic);
}

}  // namespace

}  // namespace erlangen::python

PYBIND11_MODULE(_erlangen, m) {
  using namespace erlangen;
  using namespace erlangen::python;
  single_threaded_blas();
  m.doc() = "Erlangen's library: uniformization metrics and geometric structures of triangle meshes (docs/python.md)";

  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<TopologyError> topology_error(m, "TopologyError", input_error.ptr());
  static py::exception<GeometryError> geometry_error(m, "GeometryError", input_error.ptr());
  static py::exception<SolverError> solver_error(m, "SolverError", PyExc_RuntimeError);
  input_error_type = input_error.ptr();
  topology_error_type = topology_error.ptr();
  geometry_error_type = geometry_error.ptr();
  solver_error_type = solver_error.ptr();
  warning_type = PyErr_NewException("erlangen.ErlangenWarning", PyExc_UserWarning, nullptr);
  m.attr("ErlangenWarning") = py::reinterpret_steal<py::object>(warning_type);
  for (const char* name : {"InputError", "TopologyError", "GeometryError", "SolverError", "ErlangenWarning"})
    m.attr(name).attr("__module__") = "erlangen";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error_type, e.what());
    } catch (const TopologyError& e) {
      PyErr_SetString(topology_error_type, e.what());
    } catch (const GeometryError& e) {
      PyErr_SetString(geometry_error_type, e.what());
    } catch (const erlangen::Error& e) {  // SolverError and any other the library raises on purpose
      PyErr_SetString(solver_error_type, e.what());
    }
  });

  m.def("read_mesh", &read_mesh_arrays, "path"_a,
        "Read a mesh file (.obj, .off, .ply, .stl) as (V, F): V (n, 3) float64 positions, F (m, 3) int64 triangles "
        "(polygons fan-triangulated, with a warning).");
  m.def(
      "info", &info, "V"_a, "F"_a = py::none(), py::kw_only(), "source"_a = "mesh",
      "Counts, topology and quality of a mesh as `erlangen info --json` reports them (docs/info.md); V may be a file.");
  m.def("generate", &generate, "kind"_a, py::kw_only(), "faces"_a = 10000, "genus"_a = 2, "major_radius"_a = 1.0,
        "minor_radius"_a = 0.4, "inner_radius"_a = 0.4,
        "A built-in surface (sphere, torus, genus, disk, annulus, pants) as (V, F), as `erlangen generate` writes it.");
  m.def("uniformize", &uniformize_call, "V"_a, "F"_a = py::none(), py::kw_only(), "lengths"_a = py::none(),
        "scheme"_a = "vertex-scaling", "method"_a = "newton", "tolerance"_a = 1e-10, "max_iterations"_a = 0,
        "component"_a = py::none(), "on_iteration"_a = py::none(), "check"_a = true, "source"_a = "mesh",
        "The uniformization metric (flat for genus 1, hyperbolic for genus >= 2; a surface with boundary through its "
        "double).");
  m.def("structure", &structure_call, "V"_a, "F"_a = py::none(), py::kw_only(), "lengths"_a = py::none(),
        "scheme"_a = py::none(), "method"_a = "newton", "tolerance"_a = 1e-10, "max_iterations"_a = 0,
        "base_vertex"_a = py::none(), "puncture_vertex"_a = py::none(), "quad_precision"_a = "when-needed",
        "group_path"_a = "when-needed", "layers"_a = 3, "min_tile_size"_a = 0.01, "progress"_a = py::none(),
        "on_iteration"_a = py::none(), "component"_a = py::none(), "check"_a = true, "source"_a = "mesh",
        "The geometric structure of the surface, every genus: what `erlangen structure` computes (docs/python.md).");

  py::class_<MetricResult, std::shared_ptr<MetricResult>>(m, "Uniformization",
                                                          "The result of uniformize() (docs/python.md)")
      .def_property_readonly("edges", &metric_edges, "(E, 2) int64: each edge's input vertices, i < j")
      .def_property_readonly("lengths", &metric_lengths,
                             "(E,) float64: the uniformization metric on `edges` (None when not usable)")
      .def_property_readonly("u", &metric_u,
                             "(n,) float64 per input vertex: the flow's log scale factor (NaN: dropped vertex)")
      .def_property_readonly(
          "curvature",
          [](const MetricResult& r) {
            const VertexData<double>& k = r.u->flow.curvature;
            std::vector<double> per_vertex(std::size_t(r.input->input_vertices),
                                           std::numeric_limits<double>::quiet_NaN());
            for (Index v = 0; v < std::min(k.size(), r.input->surface.mesh.vertex_count()); ++v)
              per_vertex[std::size_t(input_vertex(*r.input, v))] = k[v];
            return real_values(per_vertex);
          },
          "(n,) float64 per input vertex: the final curvature K (NaN: dropped vertex)")
      .def_property_readonly("geometry",
                             [](const MetricResult& r) { return std::string(background_name(r.u->background)); })
      .def_property_readonly("scheme",
                             [](const MetricResult& r) { return std::string(conformal_scheme_name(r.u->scheme)); })
      .def_property_readonly("genus", [](const MetricResult& r) { return r.u->genus; })
      .def_property_readonly("doubled", [](const MetricResult& r) { return bool(r.u->double_cover); })
      .def_property_readonly("converged", [](const MetricResult& r) { return r.u->flow.converged(); })
      .def_property_readonly("flow_status",
                             [](const MetricResult& r) { return std::string(flow_status_name(r.u->flow.status)); })
      .def_property_readonly("max_curvature_error", [](const MetricResult& r) { return r.u->flow.max_curvature_error; })
      .def_property_readonly("iterations", [](const MetricResult& r) { return r.u->flow.iterations; })
      .def_property_readonly("flips", [](const MetricResult& r) { return r.u->flow.flips; })
      .def_property_readonly("seconds", [](const MetricResult& r) { return r.u->flow.seconds; })
      .def_property_readonly("history", &metric_history)
      .def_property_readonly("status", [](const MetricResult& r) { return std::string(status_name(r.outcome.status)); })
      .def_property_readonly("reason", [](const MetricResult& r) { return r.outcome.reason; })
      .def(
          "to_dict",
          [](const MetricResult& r) { return from_json_text(uniformization_json(*r.u, r.tolerance, r.source).dump()); },
          "metric.json's document (docs/metric.md)")
      .def(
          "write_lengths",
          [](const MetricResult& r, const py::object& path) {
            if (r.u->lengths_on_input.size() != r.input->surface.mesh.edge_count())
              raise_solver_error(location_prefix(r.input->source) +
                                     "no uniformization metric on the input's edges: " + r.outcome.reason,
                                 r.outcome, py::none());
            const std::string file = fspath(path);
            py::gil_scoped_release release;
            write_edge_lengths(file, r.input->surface, r.u->lengths_on_input);
          },
          "path"_a, "Write the metric as `erlangen flow` writes lengths.txt ('i j length' rows)")
      .def("__repr__", [](const MetricResult& r) {
        return "<erlangen.Uniformization " + std::string(background_name(r.u->background)) + ", " +
               status_name(r.outcome.status) + ", " + std::to_string(r.u->flow.iterations) + " iterations>";
      });

  py::class_<StructureResult, std::shared_ptr<StructureResult>>(m, "Structure",
                                                                "The result of structure() (docs/python.md)")
      .def_property_readonly("genus", [](const StructureResult& r) { return r.s.genus; })
      .def_property_readonly("status", [](const StructureResult& r) { return std::string(status_name(r.s.status)); })
      .def_property_readonly("reason", [](const StructureResult& r) { return r.s.reason; })
      .def_property_readonly("ok", [](const StructureResult& r) { return r.s.ok(); })
      .def_property_readonly("warnings", [](const StructureResult& r) { return r.s.warnings; })
      .def_property_readonly("seconds",
                             [](const StructureResult& r) {
                               std::map<std::string, double> seconds = r.s.seconds;
                               seconds["load"] += r.load_seconds;
                               return seconds;
                             })
      .def_property_readonly("geometry", [](const StructureResult& r) { return geometry_name(r.s); })
      .def_property_readonly("doubled", [](const StructureResult& r) { return r.s.doubled; })
      .def_property_readonly("vertices", [](const StructureResult& r) { return r.s.vertices; })
      .def_property_readonly("faces", [](const StructureResult& r) { return r.s.faces; })
      .def_property_readonly("metric",
                             [](const std::shared_ptr<StructureResult>& r) -> py::object {
                               if (!r->s.metric) return py::none();
                               auto metric = std::make_shared<MetricResult>();
                               metric->input = r->input;
                               metric->owner = r;
                               metric->u = &*r->s.metric;
                               metric->tolerance = r->s.tolerance;
                               metric->source = r->s.metric_source;
                               metric->outcome = r->s.metric->usable_metric(/*accepts_refinement=*/false);
                               return metric_object(metric);
                             })
      .def_property_readonly("relation",
                             [](const StructureResult& r) -> py::object {
                               if (!r.s.hyperbolic() || !r.s.ok()) return py::none();
                               return py::str(relation_string(r.s.genus));
                             })
      .def_property_readonly("relation_residual",
                             [](const StructureResult& r) -> py::object {
                               if (!r.s.hyperbolic() || !r.s.ok()) return py::none();
                               return py::float_(r.s.hyperbolic()->group.relation_residual);
                             })
      .def_property_readonly("group", [](StructureResult& r) { return cached(r, "group", structure_group); })
      .def_property_readonly("basis", [](StructureResult& r) { return cached(r, "basis", structure_basis); })
      .def_property_readonly("domain", [](StructureResult& r) { return cached(r, "domain", structure_domain); })
      .def_property_readonly("atlas", [](StructureResult& r) { return cached(r, "atlas", structure_atlas); })
      .def_property_readonly("cover", [](StructureResult& r) { return cached(r, "cover", structure_cover); })
      .def_property_readonly("geodesic_domain",
                             [](StructureResult& r) { return cached(r, "geodesic_domain", structure_geodesic_domain); })
      .def_property_readonly("lattice", [](StructureResult& r) { return cached(r, "lattice", structure_lattice); })
      .def_property_readonly("sphere", [](StructureResult& r) { return cached(r, "sphere", structure_sphere); })
      .def_property_readonly("points", [](StructureResult& r) { return cached(r, "points", structure_points); })
      .def_property_readonly("distortion",
                             [](StructureResult& r) { return cached(r, "distortion", structure_distortion); })
      .def(
          "to_dict", [](const StructureResult& r) { return from_json_text(structure_document(r)); },
          "structure.json's document (docs/structure.md)")
      .def(
          "write",
          [](StructureResult& r, const py::object& folder, bool figures, bool viewer) {
            if (!r.s.ok()) raise_solver_error(location_prefix(r.input->source) + r.s.reason, r.s.outcome(), py::none());
            const std::string path = fspath(folder);
            render::StructureOutputOptions options;
            options.figures = figures;
            options.viewer = viewer;
            options.seconds["load"] = r.load_seconds;
            options.started = r.started;
            std::vector<std::string> files;
            {
              py::gil_scoped_release release;
              files = render::write_structure_outputs(r.s, path, options);
            }
            r.files = files;
            return files;
          },
          "folder"_a, py::kw_only(), "figures"_a = true, "viewer"_a = true,
          "Write every output `erlangen structure -o FOLDER` writes (structure.json last; viewer=False: no "
          "viewer.html, as --no-viewer); returns the files' names")
      .def("__repr__", [](const StructureResult& r) {
        return "<erlangen.Structure genus " + std::to_string(r.s.genus) + ", " + geometry_name(r.s) + ", " +
               status_name(r.s.status) + ">";
      });
}
