#include "erlangen/io/write_mesh.hpp"

#include "erlangen/core/error.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "test_meshes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

namespace erlangen {
namespace {

template <class F>
void expect_input_error(F write, std::initializer_list<std::string> parts) {
  try {
    write();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message: " << message;
  }
}

// Coordinates chosen to break any writer that does not print the shortest round-trip form.
struct Mesh {
  std::vector<Vec3> positions = {{0.1, 1.0 / 3.0, -2.0 / 7.0},
                                 {1e-300, -1.7976931348623157e308, 5e-324},
                                 {-0.0, 123456789.123456789, std::nextafter(1.0, 2.0)},
                                 {3.141592653589793, -2.718281828459045, 1e22}};
  std::vector<Triangle> triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 2}};
};

void expect_bitwise_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i][k]), std::bit_cast<std::uint64_t>(b[i][k]))
          << "vertex " << i << " coordinate " << k << ": " << a[i][k] << " vs " << b[i][k];
}

TEST(WriteMesh, OffRoundTripIsBitwiseExact) {
  const Mesh m;
  const auto path = test::temp_dir("write_off") / "m.off";
  write_off(path.string(), m.positions, m.triangles);
  const PolygonSoup s = read_mesh(path.string());
  expect_bitwise_equal(m.positions, s.positions);
  EXPECT_EQ(s.triangles, m.triangles);
  EXPECT_EQ(test::slurp(path).substr(0, 10), "OFF\n4 3 0\n");
}

TEST(WriteMesh, ObjRoundTripIsBitwiseExact) {
  const Mesh m;
  const auto path = test::temp_dir("write_obj") / "m.obj";
  write_obj(path.string(), m.positions, m.triangles);
  const PolygonSoup s = read_mesh(path.string());
  expect_bitwise_equal(m.positions, s.positions);
  EXPECT_EQ(s.triangles, m.triangles);
  EXPECT_EQ(test::slurp(path).find("vt"), std::string::npos);
}

// write_obj hands its text to the file in 1 MB pieces: a mesh of several pieces, with texture
// coordinates, reads back bitwise, and the pieces join whole lines.
TEST(WriteMesh, ObjOfManyPiecesRoundTripsBitwise) {
  const PolygonSoup torus = test::grid_torus(150, 150);  // 22500 vertices, 45000 triangles
  MeshAttributes a;
  for (const Vec3& p : torus.positions) a.texcoords.push_back({p.x() / 3.0, p.y() / 7.0});
  a.texture_image = "texture.png";
  const auto path = test::temp_dir("write_obj_pieces") / "m.obj";
  write_obj(path.string(), torus.positions, torus.triangles, a);
  const std::string text = test::slurp(path);
  ASSERT_GT(text.size(), std::size_t(3) << 20);
  const PolygonSoup s = read_mesh(path.string());
  expect_bitwise_equal(torus.positions, s.positions);
  EXPECT_EQ(s.triangles, torus.triangles);
  std::size_t vt = 0;
  for (std::size_t at = text.find("\nvt "); at != std::string::npos; at = text.find("\nvt ", at + 1)) ++vt;
  EXPECT_EQ(vt, torus.positions.size());
  EXPECT_EQ(text.substr(text.size() - 1), "\n");
}

TEST(WriteMesh, ObjWithPerVertexTexcoords) {
  const Mesh m;
  MeshAttributes a;
  a.texcoords = {{0, 0}, {1, 0}, {0.5, 1}, {0.25, 0.125}};
  const auto path = test::temp_dir("write_obj_vt") / "m.obj";
  write_obj(path.string(), m.positions, m.triangles, a);
  const std::string text = test::slurp(path);
  EXPECT_NE(text.find("\nvt 0.5 1\n"), std::string::npos);
  EXPECT_NE(text.find("\nf 1/1 3/3 4/4\n"), std::string::npos);
  EXPECT_EQ(text.find("mtllib"), std::string::npos);
  const PolygonSoup s = read_mesh(path.string());  // also checks the vt indices are in range
  EXPECT_EQ(s.triangles, m.triangles);
}

TEST(WriteMesh, ObjWithSeparateTexcoordTrianglesAndTexture) {
  const Mesh m;
  MeshAttributes a;
  a.texcoords = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}};
  a.texcoord_triangles = {{0, 1, 2}, {0, 2, 3}, {4, 3, 2}};
  a.texture_image = "checker.png";
  const auto dir = test::temp_dir("write_obj_mtl");
  const auto path = dir / "textured.obj";
  write_obj(path.string(), m.positions, m.triangles, a);
  const std::string text = test::slurp(path);
  EXPECT_NE(text.find("mtllib textured.mtl\n"), std::string::npos);
  EXPECT_NE(text.find("usemtl material0\n"), std::string::npos);
  EXPECT_NE(text.find("\nf 2/5 4/4 3/3\n"), std::string::npos);
  const std::string mtl = test::slurp(dir / "textured.mtl");
  EXPECT_NE(mtl.find("newmtl material0\n"), std::string::npos);
  EXPECT_NE(mtl.find("map_Kd checker.png\n"), std::string::npos);
  const PolygonSoup s = read_mesh(path.string());
  expect_bitwise_equal(m.positions, s.positions);
  EXPECT_EQ(s.triangles, m.triangles);
}

TEST(WriteMesh, PlyBinaryAndAsciiRoundTrip) {
  const Mesh m;
  for (PlyEncoding encoding : {PlyEncoding::BinaryLittleEndian, PlyEncoding::Ascii}) {
    const bool ascii = encoding == PlyEncoding::Ascii;
    SCOPED_TRACE(ascii ? "ascii" : "binary");
    const auto path = test::temp_dir(ascii ? "write_ply_ascii" : "write_ply_binary") / "m.ply";
    write_ply(path.string(), m.positions, m.triangles, {}, encoding);
    const std::string bytes = test::slurp(path);
    EXPECT_NE(bytes.find(ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n"), std::string::npos);
    const PolygonSoup s = read_mesh(path.string());
    expect_bitwise_equal(m.positions, s.positions);
    EXPECT_EQ(s.triangles, m.triangles);
  }
}

TEST(WriteMesh, PlyColorsHeaderSizeAndValues) {
  const Mesh m;
  MeshAttributes a;
  a.vertex_colors = {{{255, 0, 0}}, {{0, 255, 0}}, {{0, 0, 255}}, {{1, 2, 3}}};
  a.face_colors = {{{10, 20, 30}}, {{40, 50, 60}}, {{70, 80, 90}}};
  const auto dir = test::temp_dir("write_ply_colors");

  const auto binary = dir / "b.ply";
  write_ply(binary.string(), m.positions, m.triangles, a);
  const std::string bytes = test::slurp(binary);
  const std::string end = "end_header\n";
  const std::size_t body = bytes.find(end) + end.size();
  const std::string header = bytes.substr(0, body);
  EXPECT_NE(header.find("element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                        "property uchar red\nproperty uchar green\nproperty uchar blue\n"),
            std::string::npos);
  EXPECT_NE(header.find("element face 3\nproperty list uchar int vertex_indices\n"
                        "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n"),
            std::string::npos);
  EXPECT_EQ(bytes.size(), body + 4 * (24 + 3) + 3 * (1 + 12 + 3));
  EXPECT_EQ(std::uint8_t(bytes[body + 27 * 3 + 24 + 2]), 3);        // blue of vertex 3
  EXPECT_EQ(std::uint8_t(bytes[body + 27 * 4 + 16 + 13 + 1]), 50);  // green of face 1
  const PolygonSoup s = read_mesh(binary.string());                 // colours are skipped as extra properties
  expect_bitwise_equal(m.positions, s.positions);
  EXPECT_EQ(s.triangles, m.triangles);

  const auto ascii = dir / "a.ply";
  write_ply(ascii.string(), m.positions, m.triangles, a, PlyEncoding::Ascii);
  const std::string text = test::slurp(ascii);
  EXPECT_NE(text.find(" 1 2 3\n"), std::string::npos);
  EXPECT_NE(text.find("\n3 0 2 3 40 50 60\n"), std::string::npos);
  expect_bitwise_equal(m.positions, read_mesh(ascii.string()).positions);
}

TEST(WriteMesh, DispatchOnExtension) {
  const Mesh m;
  const auto dir = test::temp_dir("write_mesh_dispatch");
  for (const char* name : {"m.obj", "m.PLY", "m.off"}) {
    SCOPED_TRACE(name);
    write_mesh((dir / name).string(), m.positions, m.triangles);
    const PolygonSoup s = read_mesh((dir / name).string());
    expect_bitwise_equal(m.positions, s.positions);
    EXPECT_EQ(s.triangles, m.triangles);
  }
  EXPECT_EQ(test::slurp(dir / "m.PLY").substr(0, 36), "ply\nformat binary_little_endian 1.0\n");
  const std::string stl = (dir / "m.stl").string();
  expect_input_error([&] { write_mesh(stl, m.positions, m.triangles); }, {stl + ": unknown mesh format '.stl'"});
}

TEST(WriteMesh, Errors) {
  const Mesh m;
  const auto dir = test::temp_dir("write_mesh_errors");
  const std::string obj = (dir / "m.obj").string(), ply = (dir / "m.ply").string();
  MeshAttributes a;
  a.texcoords = {{0, 0}};
  expect_input_error([&] { write_obj(obj, m.positions, m.triangles, a); },
                     {obj + ": cannot write: 1 texture coordinates given for 4 vertices"});
  a.texcoord_triangles = {{0, 0, 0}};
  expect_input_error([&] { write_obj(obj, m.positions, m.triangles, a); },
                     {obj + ": cannot write: 1 texture coordinate triangles given for 3 triangles"});
  a.texcoord_triangles = {{0, 0, 0}, {0, 0, 0}, {0, 1, 0}};
  expect_input_error([&] { write_obj(obj, m.positions, m.triangles, a); },
                     {obj + ": cannot write triangle 2: texture coordinate index 1 is not in [0, 1)"});
  MeshAttributes c;
  c.vertex_colors = {{{1, 2, 3}}};
  expect_input_error([&] { write_ply(ply, m.positions, m.triangles, c); },
                     {ply + ": cannot write: 1 vertex colors given for 4 vertices"});
  c.vertex_colors.clear();
  c.face_colors = {{{1, 2, 3}}};
  expect_input_error([&] { write_ply(ply, m.positions, m.triangles, c); },
                     {ply + ": cannot write: 1 face colors given for 3 triangles"});
  auto bad = m.triangles;
  bad[1][2] = 4;
  expect_input_error([&] { write_off((dir / "m.off").string(), m.positions, bad); },
                     {"cannot write triangle 1: vertex index 4 is not in [0, 4)"});
  auto nan = m.positions;
  nan[2].y() = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { write_ply(ply, nan, m.triangles); }, {"cannot write vertex 2: non-finite coordinate"});
  const std::string unwritable = (dir / "no_such_dir" / "m.off").string();
  expect_input_error([&] { write_off(unwritable, m.positions, m.triangles); },
                     {unwritable + ": cannot write (No such file or directory)"});
}

}  // namespace
}  // namespace erlangen
