// Strict mesh readers. Each reader turns a file's bytes into a PolygonSoup or throws InputError
// with a one-line message naming the file, the line (text formats) or element (binary formats) and
// the problem. Nothing is repaired silently: polygons with more than three sides are
// fan-triangulated and reported in PolygonSoup::warnings. Messages number elements (vertex, face,
// facet) from 0 in file order, like PolygonSoup::describe_triangle, and quote index values as
// written in the file (so OBJ indices read 1-based).
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <array>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace erlangen {

enum class MeshFormat { Obj, Off, Ply, Stl };

// The format named by the file's extension (case-insensitive: .obj .off .ply .stl).
// \throw InputError for any other extension.
MeshFormat mesh_format_from_path(const std::string& path);

// Reads the whole file (read_regular_file) and dispatches on the extension (read_mesh_bytes).
// \throw InputError when the file cannot be opened, is empty or is not a valid mesh of its format.
PolygonSoup read_mesh(const std::string& path);

// The reader of `format` on a file's bytes already in memory; `source` names them in messages.
PolygonSoup read_mesh_bytes(std::string_view bytes, MeshFormat format, const std::string& source);

// Readers from memory; `source` names the data in messages. OFF accepts "OFF" headers with the
// counts on the header line or the next one, '#' comments and CRLF line ends; OBJ accepts v/vt/vn
// face indices and negative (relative) indices; PLY accepts ascii, binary_little_endian and
// binary_big_endian with any scalar property types; STL accepts ascii and binary and welds
// vertices whose coordinates are bitwise equal.
PolygonSoup read_obj(std::string_view text, const std::string& source);
PolygonSoup read_off(std::string_view text, const std::string& source);
PolygonSoup read_ply(std::string_view bytes, const std::string& source);
PolygonSoup read_stl(std::string_view bytes, const std::string& source);

// A mesh already in memory (the Python module's V and F): the readers' checks, each message
// naming `source`: "SOURCE: vertex 3 has a non-finite coordinate (nan)", "SOURCE: face 4 uses
// vertex index 99, but only 12 vertices are defined". Triangles are numbered as given.
PolygonSoup soup_from_arrays(const std::string& source, std::vector<Vec3> positions,
                             std::span<const std::array<long long, 3>> triangles);

}  // namespace erlangen
