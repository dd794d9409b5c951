#include "erlangen/io/read_surface.hpp"

namespace erlangen {

Surface surface_from_soup(const PolygonSoup& soup, const SurfaceBuildOptions& options,
                          const ReaderWarnings& reader_warnings) {
  if (reader_warnings) reader_warnings(soup.warnings);
  Surface surface = build_surface(soup, options);
  if (!reader_warnings) surface.warnings.insert(surface.warnings.begin(), soup.warnings.begin(), soup.warnings.end());
  return surface;
}

Surface surface_from_bytes(std::string_view bytes, MeshFormat format, const std::string& source,
                           const SurfaceBuildOptions& options, const ReaderWarnings& reader_warnings) {
  return surface_from_soup(read_mesh_bytes(bytes, format, source), options, reader_warnings);
}

Surface read_surface(const std::string& path, const SurfaceBuildOptions& options,
                     const ReaderWarnings& reader_warnings) {
  return surface_from_soup(read_mesh(path), options, reader_warnings);
}

}  // namespace erlangen
