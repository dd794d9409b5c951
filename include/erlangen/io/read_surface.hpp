// From a mesh file to a Surface every algorithm can trust, the one way `erlangen check`, `flow`,
// `basis` and `structure` take it and the fuzz targets (fuzz/) exercise it: the file's reader
// (read_mesh.hpp), then the validator and builder (build_surface, surface_builder.hpp).
#pragma once

#include "erlangen/io/read_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace erlangen {

// Receives the reader's warnings (polygons fan-triangulated, ...) before the build, so that a
// caller reports them even when the build refuses the mesh.
using ReaderWarnings = std::function<void(const std::vector<std::string>&)>;

// read_mesh(path), then build_surface(soup, options). Without `reader_warnings` the reader's
// warnings come first in the result's warnings.
// \throw InputError (the reader's refusals), TopologyError or GeometryError (the builder's).
Surface read_surface(const std::string& path, const SurfaceBuildOptions& options = {},
                     const ReaderWarnings& reader_warnings = {});

// The same on a file's bytes already in memory; `source` names them in messages.
Surface surface_from_bytes(std::string_view bytes, MeshFormat format, const std::string& source,
                           const SurfaceBuildOptions& options = {}, const ReaderWarnings& reader_warnings = {});

// The build step of both, on a soup already read.
Surface surface_from_soup(const PolygonSoup& soup, const SurfaceBuildOptions& options = {},
                          const ReaderWarnings& reader_warnings = {});

}  // namespace erlangen
