// Mesh writers: OBJ (with texture coordinates and an optional material naming a texture image),
// PLY (binary little-endian or ascii, with vertex and face colours) and OFF.
#pragma once

#include "erlangen/mesh/polygon_soup.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace erlangen {

using Color = std::array<std::uint8_t, 3>;

// Optional per-element data written alongside positions and triangles. Empty vectors are omitted.
struct MeshAttributes {
  std::vector<std::array<double, 2>> texcoords;  // OBJ `vt` entries
  // #T corner indices into `texcoords`; empty means corner uses its vertex index (then texcoords
  // must have #V entries).
  std::vector<Triangle> texcoord_triangles;
  std::vector<Color> vertex_colors;  // #V, PLY only
  std::vector<Color> face_colors;    // #T, PLY only
  std::string texture_image;         // OBJ: image file the written .mtl uses as map_Kd
};

enum class PlyEncoding { BinaryLittleEndian, Ascii };

// Attributes a format cannot store are not written (OBJ: colours; OFF: everything but the mesh).
// Text output prints doubles in the shortest form that reads back bitwise equal.
// Each throws InputError when the file cannot be written or the attributes do not match the mesh.
void write_obj(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
               const MeshAttributes& attributes = {});
void write_ply(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
               const MeshAttributes& attributes = {}, PlyEncoding encoding = PlyEncoding::BinaryLittleEndian);
void write_off(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles);

// Dispatches on the extension (.obj .ply .off).
void write_mesh(const std::string& path, const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                const MeshAttributes& attributes = {});

}  // namespace erlangen
