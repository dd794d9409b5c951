#include "erlangen/io/read_mesh.hpp"

#include "erlangen/core/error.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>

namespace erlangen {
namespace {

using Tri = Triangle;

// Runs `read` and checks it throws an InputError whose one-line message contains every part.
template <class F>
void expect_input_error(F read, std::initializer_list<std::string> parts) {
  try {
    read();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message: " << message;
  }
}

#define EXPECT_OBJ_ERROR(text, ...) expect_input_error([&] { read_obj(text, "bad.obj"); }, {__VA_ARGS__})
#define EXPECT_OFF_ERROR(text, ...) expect_input_error([&] { read_off(text, "bad.off"); }, {__VA_ARGS__})
#define EXPECT_PLY_ERROR(bytes, ...) expect_input_error([&] { read_ply(bytes, "bad.ply"); }, {__VA_ARGS__})
#define EXPECT_STL_ERROR(bytes, ...) expect_input_error([&] { read_stl(bytes, "bad.stl"); }, {__VA_ARGS__})

// ---------------------------------------------------------------------------------------- OBJ

TEST(ReadObj, TrianglesQuadsAndBookkeeping) {
  const PolygonSoup s = read_obj(
      "# comment\n"
      "mtllib x.mtl\n"
      "o thing\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 1 1 0\n"
      "v 0 1 0\n"
      "g group\n"
      "usemtl m\n"
      "s off\n"
      "f 1 2 3\n"
      "f 1 2 3 4   # a quad\n"
      "l 1 2\n"
      "p 1\n",
      "m.obj");
  EXPECT_EQ(s.source, "m.obj");
  ASSERT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.positions[2], Vec3(1, 1, 0));
  EXPECT_EQ(s.polygon_count, 2);
  EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(s.triangle_polygon, (std::vector<Index>{0, 1, 1}));
  EXPECT_EQ(s.triangle_line, (std::vector<long>{11, 12, 12}));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], "m.obj: 1 polygon with more than 3 sides was fan-triangulated");
  EXPECT_EQ(s.describe_triangle(2), "face 1 (line 12)");
}

TEST(ReadObj, OneWarningCountsAllPolygons) {
  const PolygonSoup s = read_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 2\nf 1 2 3 4\nf 1 2 3 4 5\n", "m.obj");
  EXPECT_EQ(s.triangles.size(), 5u);
  EXPECT_EQ(s.triangles[4], (Tri{0, 3, 4}));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], "m.obj: 2 polygons with more than 3 sides were fan-triangulated");
}

TEST(ReadObj, CornerFormsAndNegativeIndices) {
  const PolygonSoup s = read_obj(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 0 1 0\n"
      "vn 0 0 1\n"
      "vp 0.5\n"
      "f 1/1 2/2 3/3\n"
      "f 1//1 2//1 3//1\n"
      "f 1/1/1 2/2/1 3/3/1\n"
      "f -3 -2 -1\n"
      "f -3/-3/-1 -2/-2/-1 -1/-1/-1\n"
      "v 5 5 5\n"
      "f -4 -3 -1\n",
      "m.obj");
  ASSERT_EQ(s.triangles.size(), 6u);
  for (int t = 0; t < 5; ++t) EXPECT_EQ(s.triangles[t], (Tri{0, 1, 2})) << t;
  EXPECT_EQ(s.triangles[5], (Tri{0, 1, 3}));
  EXPECT_TRUE(s.warnings.empty());
}

TEST(ReadObj, VertexWeightAndColorsCrlfAndNoFinalNewline) {
  const PolygonSoup s =
      read_obj("v 0 0 0 1\r\nv 1 0 0 0.5 0.5 0.5\r\nv 0 1 0 1 1 1 1\r\nv +1e-3 -.5 2.\r\nf 1 2 3", "m.obj");
  ASSERT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.positions[3], Vec3(1e-3, -0.5, 2.0));
  EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 2}}));
  EXPECT_EQ(s.triangle_line[0], 5);
}

TEST(ReadObj, RepeatedVertexInAFaceIsKept) {
  const PolygonSoup s = read_obj("v 0 0 0\nv 1 0 0\nf 1 2 2\n", "m.obj");
  EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 1}}));
}

TEST(ReadObj, ForwardReferencesAreCheckedAgainstTheFinalCount) {
  const PolygonSoup s = read_obj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n", "m.obj");
  EXPECT_EQ(s.triangles.size(), 1u);
}

TEST(ReadObj, Errors) {
  EXPECT_OBJ_ERROR("", "bad.obj: file is empty");
  EXPECT_OBJ_ERROR("# nothing\n\n", "bad.obj: no vertices or faces");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 abc 0\n", "bad.obj:2: bad number 'abc' in vertex 1");
  EXPECT_OBJ_ERROR("v 0 0\n", "bad.obj:1: vertex 0 has 2 values");
  EXPECT_OBJ_ERROR("v 0 0 0 0 0\n", "bad.obj:1: vertex 0 has 5 values");
  EXPECT_OBJ_ERROR("v 0 0 nan\n", "bad.obj:1: vertex 0 has a non-finite coordinate (nan)");
  EXPECT_OBJ_ERROR("v 0 -inf 0\n", "bad.obj:1: vertex 0 has a non-finite coordinate (-inf)");
  EXPECT_OBJ_ERROR("v 0 0 1e999\n", "bad.obj:1: bad number '1e999' in vertex 0");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 99\n",
                   "bad.obj:5: face 1 uses vertex index 99, but only 3 vertices are defined");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
                   "bad.obj:4: face 0: vertex index 0 is invalid (OBJ indices start at 1)");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nf -3 -2 -1\n", "bad.obj:3: face 0 uses vertex index -3", "defined before it");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nf 1 2\n", "bad.obj:3: face 0 has 2 vertices (at least 3 needed)");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n", "bad.obj:4: bad vertex reference 'x' in face 0");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n", "bad.obj:4: bad vertex reference '1/' in face 0");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n",
                   "bad.obj:5: face 0 uses texture coordinate index 2, but only 1 are defined");
  EXPECT_OBJ_ERROR("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n",
                   "bad.obj:4: face 0 uses normal index 1, but only 0 are defined");
  EXPECT_OBJ_ERROR("v 0 0 0\nvn 0 1\n", "bad.obj:2: normal 0 has 2 values (expected 3)");
  EXPECT_OBJ_ERROR("v 0 0 0\nvt 0 q\n", "bad.obj:2: bad number 'q' in texture coordinate 0");
  EXPECT_OBJ_ERROR("v 0 0 0\ncurv 0 1 1 2\n", "bad.obj:2: unknown OBJ statement 'curv'");
  EXPECT_OBJ_ERROR("v 0 0 0\nf 1 \\\n 2 3\n", "bad.obj:2: line continuation");
  EXPECT_OBJ_ERROR(std::string("v 0 0 0\nv 1\0 0 0\n", 16), "bad.obj:2: binary data in a text file");
}

// ---------------------------------------------------------------------------------------- OFF

TEST(ReadOff, PlainCountsOnNextLineCommentsAndPolygons) {
  const PolygonSoup s = read_off(
      "OFF\n# comment after the header\n\n5 3 0\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1 # apex\n"
      "3 0 1 4\n4 0 1 2 3\n3 2 3 4 255 0 0\n",
      "m.off");
  ASSERT_EQ(s.positions.size(), 5u);
  EXPECT_EQ(s.positions[4], Vec3(0.5, 0.5, 1));
  EXPECT_EQ(s.polygon_count, 3);
  EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 4}, {0, 1, 2}, {0, 2, 3}, {2, 3, 4}}));
  EXPECT_EQ(s.triangle_polygon, (std::vector<Index>{0, 1, 1, 2}));
  EXPECT_EQ(s.triangle_line, (std::vector<long>{10, 11, 11, 12}));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], "m.off: 1 polygon with more than 3 sides was fan-triangulated");
}

TEST(ReadOff, CountsOnHeaderLineCrlfNoFinalNewline) {
  const PolygonSoup s = read_off("OFF 3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2", "m.off");
  EXPECT_EQ(s.positions.size(), 3u);
  EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 2}}));
  EXPECT_EQ(s.triangle_line[0], 5);
}

TEST(ReadOff, ColoredVariantKeepsPositions) {
  const PolygonSoup s = read_off("COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2\n", "m.off");
  EXPECT_EQ(s.positions[1], Vec3(1, 0, 0));
  EXPECT_EQ(s.triangles.size(), 1u);
}

TEST(ReadOff, Errors) {
  EXPECT_OFF_ERROR("", "bad.off: file is empty");
  EXPECT_OFF_ERROR("OFX\n3 1 0\n", "bad.off:1: not an OFF file: header is 'OFX'");
  EXPECT_OFF_ERROR("OFF\nx y z\n", "bad.off:2: bad element counts 'x y z'");
  EXPECT_OFF_ERROR("OFF\n3 -1 0\n", "bad.off:2: bad element counts '3 -1 0'");
  EXPECT_OFF_ERROR("OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n", "bad.off: file ends after 3 of 8 vertices (truncated?)");
  EXPECT_OFF_ERROR("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "bad.off: file ends after 1 of 2 faces (truncated?)");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n",
                   "bad.off:5: vertex 2 has a non-finite coordinate (nan)");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n",
                   "bad.off:5: vertex 2 has a non-finite coordinate (inf)");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1\n3 0 1 2\n", "bad.off:5: vertex 2 has 2 values (expected 3)");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0 7\n3 0 1 2\n", "bad.off:5: vertex 2 has 4 values (expected 3)");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 a 0\n3 0 1 2\n", "bad.off:5: bad number 'a' in vertex 2");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                   "bad.off:6: face 0 uses vertex index 3, but only 3 vertices are defined");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "bad.off:6: face 0 uses vertex index -1");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "bad.off:6: face 0 has 2 vertices (at least 3 needed)");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "bad.off:6: face 0 lists 3 of its 4 vertices");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 q\n", "bad.off:6: face 0 has unexpected values");
  EXPECT_OFF_ERROR("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n\n3 0 1 2\n",
                   "bad.off:7: 2 more lines after the last face");
  EXPECT_OFF_ERROR(std::string("OFF\n3 1 0\n0 0 0\n\x01\x02\0", 18), "bad.off:4: binary data in a text file");
}

// ---------------------------------------------------------------------------------------- PLY

const char* const kAsciiPly =
    "ply\r\n"
    "format ascii 1.0\r\n"
    "comment made by hand\r\n"
    "obj_info nothing\r\n"
    "element vertex 4\r\n"
    "property float x\r\n"
    "property float32 y\r\n"
    "property double z\r\n"
    "property float nx\r\n"
    "property float ny\r\n"
    "property float nz\r\n"
    "property uchar red\r\n"
    "property uint8 green\r\n"
    "property uchar blue\r\n"
    "element face 2\r\n"
    "property list uchar int vertex_index\r\n"
    "property list uchar float texcoord\r\n"
    "element edge 1\r\n"
    "property int vertex1\r\n"
    "property int vertex2\r\n"
    "property list ushort short extra\r\n"
    "end_header\r\n"
    "0 0 0 0 0 1 255 0 0\r\n"
    "1 0 0.25 0 0 1 0 255 0\r\n"
    "1 1 0 0 0 1 0 0 255\r\n"
    "0 1 0 0 0 1 9 9 9\r\n"
    "3 0 1 2 6 0 0 1 0 1 1\r\n"
    "4 0 1 2 3 0\r\n"
    "0 1 3 -1 -2 -3\r\n";

TEST(ReadPly, AsciiWithExtraPropertiesAndElements) {
  const PolygonSoup s = read_ply(kAsciiPly, "m.ply");
  ASSERT_EQ(s.positions.size(), 4u);
  EXPECT_EQ(s.positions[1], Vec3(1, 0, 0.25));
  EXPECT_EQ(s.polygon_count, 2);
  EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(s.triangle_polygon, (std::vector<Index>{0, 1, 1}));
  EXPECT_EQ(s.triangle_line, (std::vector<long>{27, 28, 28}));
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0], "m.ply: 1 polygon with more than 3 sides was fan-triangulated");
}

// Builds binary PLY bodies in either byte order.
class Bytes {
 public:
  explicit Bytes(bool big_endian) : big_(big_endian) {}
  template <class T>
  Bytes& put(T x) {
    char raw[sizeof(T)];
    std::memcpy(raw, &x, sizeof(T));
    if (big_ != (std::endian::native == std::endian::big)) std::reverse(raw, raw + sizeof(T));
    s_.append(raw, sizeof(T));
    return *this;
  }
  const std::string& str() const { return s_; }

 private:
  bool big_;
  std::string s_;
};

std::string binary_ply(bool big_endian, double first_x = 0.0) {
  std::string header = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\n"
                       "element vertex 4\n"
                       "property double x\nproperty float y\nproperty short z\nproperty uchar red\n"
                       "element material 1\nproperty list uint int ids\nproperty float shininess\n"
                       "element face 2\n"
                       "property uchar flags\n"
                       "property list uint8 uint vertex_indices\n"
                       "property list int16 double weights\n"
                       "end_header\n";
  Bytes b(big_endian);
  const double xs[4] = {first_x, 1.5, 1.5, 0.0};
  const float ys[4] = {0.f, 0.f, 2.25f, 2.25f};
  for (int i = 0; i < 4; ++i) b.put(xs[i]).put(ys[i]).put(std::int16_t(i == 2 ? -7 : 0)).put(std::uint8_t(200));
  b.put(std::uint32_t(2)).put(std::int32_t(5)).put(std::int32_t(6)).put(0.5f);
  b.put(std::uint8_t(1)).put(std::uint8_t(3)).put(std::uint32_t(0)).put(std::uint32_t(1)).put(std::uint32_t(2));
  b.put(std::int16_t(1)).put(1.0);
  b.put(std::uint8_t(0))
      .put(std::uint8_t(4))
      .put(std::uint32_t(0))
      .put(std::uint32_t(1))
      .put(std::uint32_t(2))
      .put(std::uint32_t(3));
  b.put(std::int16_t(0));
  return header + b.str();
}

TEST(ReadPly, BinaryLittleAndBigEndianWithMixedTypes) {
  for (bool big : {false, true}) {
    SCOPED_TRACE(big ? "big endian" : "little endian");
    const PolygonSoup s = read_ply(binary_ply(big, 0.1), "m.ply");
    ASSERT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.positions[0], Vec3(0.1, 0, 0));
    EXPECT_EQ(s.positions[2], Vec3(1.5, 2.25, -7));
    EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 1, 2}, {0, 2, 3}}));
    EXPECT_EQ(s.triangle_polygon, (std::vector<Index>{0, 1, 1}));
    EXPECT_EQ(s.triangle_line, (std::vector<long>{0, 0, 0}));
    EXPECT_EQ(s.warnings.size(), 1u);
  }
}

std::string ply_header(const std::string& format, const std::string& elements) {
  return "ply\nformat " + format + " 1.0\n" + elements + "end_header\n";
}

const std::string kTriangleElements =
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\n";

TEST(ReadPly, HeaderErrors) {
  EXPECT_PLY_ERROR("", "bad.ply: file is empty");
  EXPECT_PLY_ERROR("plx\n", "bad.ply:1: not a PLY file");
  EXPECT_PLY_ERROR("ply\nelement vertex 3\nend_header\n", "bad.ply:2: missing format line before 'element vertex 3'");
  EXPECT_PLY_ERROR("ply\nformat binary_middle_endian 1.0\nend_header\n",
                   "bad.ply:2: unknown PLY format 'binary_middle_endian'");
  EXPECT_PLY_ERROR("ply\nformat ascii 2.0\nend_header\n", "bad.ply:2: unsupported PLY version '2.0'");
  EXPECT_PLY_ERROR(ply_header("ascii", "element vertex 3\nproperty int64 x\n"),
                   "bad.ply:4: unsupported property type 'int64'");
  EXPECT_PLY_ERROR(ply_header("ascii", "element vertex 3\nproperty list uchar long x\n"),
                   "bad.ply:4: unsupported property type 'long'");
  EXPECT_PLY_ERROR(ply_header("ascii", "element vertex 3\nproperty list float int x\n"),
                   "bad.ply:4: list count type 'float' is not an integer type");
  EXPECT_PLY_ERROR(ply_header("ascii", "element vertex x\n"), "bad.ply:3: bad element line 'element vertex x'");
  EXPECT_PLY_ERROR(ply_header("ascii", "property float x\n"), "bad.ply:3: property before the first element");
  EXPECT_PLY_ERROR(ply_header("ascii", "elephant 3\n"), "bad.ply:3: unknown PLY header line 'elephant 3'");
  EXPECT_PLY_ERROR("ply\nformat ascii 1.0\nelement vertex 0\n", "bad.ply: header has no end_header line");
  EXPECT_PLY_ERROR(ply_header("ascii", "element face 0\nproperty list uchar int vertex_indices\n"),
                   "bad.ply: no 'vertex' element");
  EXPECT_PLY_ERROR(ply_header("ascii", "element vertex 0\nproperty float x\nproperty float y\n"),
                   "bad.ply:3: vertex element has no 'z' property");
  EXPECT_PLY_ERROR(ply_header("ascii",
                              "element vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                              "element face 0\nproperty list uchar int corners\n"),
                   "bad.ply:7: face element has no 'vertex_indices' or 'vertex_index' list");
  EXPECT_PLY_ERROR(ply_header("ascii",
                              "element vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                              "element face 0\nproperty list uchar float vertex_indices\n"),
                   "bad.ply:7: face list 'vertex_indices' does not have an integer item type");
}

TEST(ReadPly, AsciiBodyErrors) {
  const std::string h = ply_header("ascii", kTriangleElements);  // 9 header lines
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n", "bad.ply: file ends after 0 of 1 faces (truncated?)");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0\n", "bad.ply: file ends after 2 of 3 vertices (truncated?)");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "bad.ply:14: 1 more line after the last face");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0 5\n0 1 0\n3 0 1 2\n", "bad.ply:11: vertex 1 has more values than its properties");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "bad.ply:11: vertex 1 has too few values");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "bad.ply:11: bad number 'x' in vertex 1");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0\n0 nan 0\n3 0 1 2\n", "bad.ply:12: vertex 2 has a non-finite coordinate (nan)");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
                   "bad.ply:13: face 0 uses vertex index 3, but only 3 vertices are defined");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n", "bad.ply:13: bad integer '1.5' in face 0");
  EXPECT_PLY_ERROR(h + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "bad.ply:13: face 0 has 2 vertices (at least 3 needed)");
}

TEST(ReadPly, BinaryBodyErrorsNameTheElement) {
  const std::string h = ply_header("binary_little_endian", kTriangleElements);
  Bytes b(false);
  b.put(0.f).put(0.f).put(0.f).put(1.f).put(0.f).put(0.f);
  EXPECT_PLY_ERROR(h + b.str(), "bad.ply: file ends in vertex 2 of 3 (truncated?)");
  b.put(0.f).put(std::nanf("")).put(0.f);
  EXPECT_PLY_ERROR(h + b.str(), "bad.ply: vertex 2 has a non-finite coordinate (nan)");
  Bytes ok(false);
  ok.put(0.f).put(0.f).put(0.f).put(1.f).put(0.f).put(0.f).put(0.f).put(1.f).put(0.f);
  EXPECT_PLY_ERROR(h + ok.str(), "bad.ply: file ends in face 0 of 1 (truncated?)");
  Bytes bad_index = ok;
  bad_index.put(std::uint8_t(3)).put(0).put(1).put(7);
  EXPECT_PLY_ERROR(h + bad_index.str(), "bad.ply: face 0 uses vertex index 7, but only 3 vertices are defined");
  Bytes too_few = ok;
  too_few.put(std::uint8_t(2)).put(0).put(1);
  EXPECT_PLY_ERROR(h + too_few.str(), "bad.ply: face 0 has 2 vertices (at least 3 needed)");
  Bytes extra = ok;
  extra.put(std::uint8_t(3)).put(0).put(1).put(2).put(std::uint8_t(0));
  EXPECT_PLY_ERROR(h + extra.str(), "bad.ply: 1 bytes of data after the last face");
  Bytes good = ok;
  good.put(std::uint8_t(3)).put(0).put(1).put(2);
  EXPECT_EQ(read_ply(h + good.str(), "ok.ply").triangles, (std::vector<Tri>{{0, 1, 2}}));
}

// ---------------------------------------------------------------------------------------- STL

const char* const kAsciiStl =
    "solid square made by hand\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 1 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "  FACET NORMAL 0 0 1\r\n"
    "    OUTER LOOP\r\n"
    "      VERTEX 0 0 0\r\n"
    "      VERTEX 1 1 0\r\n"
    "      VERTEX 0 1 0\r\n"
    "    ENDLOOP\r\n"
    "  ENDFACET\r\n"
    "endsolid square made by hand\n"
    "solid second\n"
    "facet normal nan nan nan\n outer loop\n vertex 5 5 5\n vertex 1 1 0\n vertex 0 1 0\n endloop\n endfacet\n"
    "endsolid";

TEST(ReadStl, AsciiWeldsBitwiseEqualCorners) {
  const PolygonSoup s = read_stl(kAsciiStl, "m.stl");
  EXPECT_EQ(s.positions.size(), 5u);
  EXPECT_EQ(s.polygon_count, 3);
  EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}, {4, 2, 3}}));
  EXPECT_EQ(s.triangle_line, (std::vector<long>{2, 9, 18}));
  EXPECT_EQ(s.positions[4], Vec3(5, 5, 5));
  EXPECT_TRUE(s.warnings.empty());
}

std::string binary_stl(const std::string& header80, const std::vector<std::array<float, 9>>& facets,
                       std::uint32_t count) {
  std::string s = header80;
  s.resize(80, ' ');
  Bytes b(false);
  b.put(count);
  for (const auto& f : facets) {
    b.put(0.f).put(0.f).put(1.f);
    for (float x : f) b.put(x);
    b.put(std::uint16_t(0));
  }
  return s + b.str();
}

const std::vector<std::array<float, 9>> kSquare = {{0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 0, 1, 1, 0, 0, 1, 0}};

TEST(ReadStl, BinaryEvenWhenTheHeaderStartsWithSolid) {
  for (const std::string header : {"binary header", "solid but really binary"}) {
    SCOPED_TRACE(header);
    const PolygonSoup s = read_stl(binary_stl(header, kSquare, 2), "m.stl");
    EXPECT_EQ(s.positions.size(), 4u);
    EXPECT_EQ(s.triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}}));
    EXPECT_EQ(s.triangle_line, (std::vector<long>{0, 0}));
    EXPECT_EQ(s.positions[2], Vec3(1, 1, 0));
  }
  // -0.0 and 0.0 differ bitwise, so they are not welded.
  const PolygonSoup s =
      read_stl(binary_stl("", {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {-0.f, 0, 0, 1, 0, 0, 0, 1, 0}}, 2), "m.stl");
  EXPECT_EQ(s.positions.size(), 4u);
}

TEST(ReadStl, Errors) {
  EXPECT_STL_ERROR("", "bad.stl: file is empty");
  EXPECT_STL_ERROR(binary_stl("x", kSquare, 3), "bad.stl: file ends in facet 2 of 3 (truncated?)");
  EXPECT_STL_ERROR(binary_stl("x", kSquare, 2).substr(0, 84 + 50 + 20),
                   "bad.stl: file ends in facet 1 of 2 (truncated?)");
  EXPECT_STL_ERROR(binary_stl("solid x", kSquare, 5), "bad.stl: file ends in facet 2 of 5 (truncated?)");
  EXPECT_STL_ERROR(binary_stl("x", kSquare, 1), "bad.stl: 50 bytes of data after the last of 1 facets");
  EXPECT_STL_ERROR(binary_stl("x", {{0, 0, 0, 1, 0, 0, 1, std::nanf(""), 0}}, 1),
                   "bad.stl: facet 0 has a non-finite coordinate (nan)");
  EXPECT_STL_ERROR("hello", "bad.stl: not an STL file");
  const std::string ascii = kAsciiStl;
  EXPECT_STL_ERROR(ascii.substr(0, ascii.find("vertex 1 1 0")), "bad.stl: file ends in facet 0 (truncated?)");
  EXPECT_STL_ERROR("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 q 0\n",
                   "bad.stl:6: bad number 'q' in facet 0");
  EXPECT_STL_ERROR("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 inf 0\n",
                   "bad.stl:6: facet 0 has a non-finite coordinate (inf)");
  EXPECT_STL_ERROR("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n",
                   "bad.stl:2: facet 0 has 2 vertices (at least 3 needed)");
  EXPECT_STL_ERROR("solid x\nfacet normal 0 0 1\nouter loops\n",
                   "bad.stl:3: expected 'loop' in facet 0, found 'loops'");
  EXPECT_STL_ERROR("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\n",
                   "bad.stl: file ends in facet 0 (truncated?)");
  EXPECT_STL_ERROR("solid x\n", "bad.stl: file ends before 'endsolid' (truncated?)");
  EXPECT_STL_ERROR("solid x\nendsolid x\nfacet\n", "bad.stl:3: expected 'solid' after 'endsolid', found 'facet'");
}

// --------------------------------------------------------------------------------- read_mesh

TEST(ReadMesh, FormatFromPath) {
  EXPECT_EQ(mesh_format_from_path("a.obj"), MeshFormat::Obj);
  EXPECT_EQ(mesh_format_from_path("dir.x/A.OFF"), MeshFormat::Off);
  EXPECT_EQ(mesh_format_from_path("a.b.Ply"), MeshFormat::Ply);
  EXPECT_EQ(mesh_format_from_path("a.stl"), MeshFormat::Stl);
  expect_input_error([] { mesh_format_from_path("m.xyz"); },
                     {"m.xyz: unknown mesh format '.xyz' (expected .obj, .off, .ply or .stl)"});
  expect_input_error([] { mesh_format_from_path("noext"); }, {"noext: unknown mesh format ''"});
}

TEST(ReadMesh, FileErrors) {
  const auto dir = test::temp_dir("read_mesh_errors");
  const std::string missing = (dir / "missing.obj").string();
  expect_input_error([&] { read_mesh(missing); }, {missing + ": cannot open (No such file or directory)"});
  const std::string empty = (dir / "empty.ply").string();
  std::ofstream(empty).close();
  expect_input_error([&] { read_mesh(empty); }, {empty + ": file is empty"});
  const std::string directory = (dir / "folder.off").string();
  std::filesystem::create_directory(directory);
  expect_input_error([&] { read_mesh(directory); }, {directory + ": not a regular file (a directory)"});
}

TEST(ReadMesh, ReadsAFileAndNamesIt) {
  const auto dir = test::temp_dir("read_mesh_file");
  const std::string path = (dir / "t.OBJ").string();
  std::ofstream(path, std::ios::binary) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const PolygonSoup s = read_mesh(path);
  EXPECT_EQ(s.source, path);
  EXPECT_EQ(s.triangles.size(), 1u);
}

// ---------------------------------------------------------------------------- shared meshes

TEST(ReadMesh, SharedMeshes) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/data/meshes is absent";
  const std::map<std::string, std::pair<std::size_t, Index>> known = {{"horse.ply", {48485, 96966}},
                                                                      {"cow.off", {2762, 5520}},
                                                                      {"bunny_open.obj", {35947, 69451}},
                                                                      {"rocker_arm.off", {10044, 20088}},
                                                                      {"feline_900k.ply", {448792, 897588}},
                                                                      {"spot.obj", {2930, 5856}},
                                                                      {"camel_head.off", {11381, 22704}},
                                                                      {"max_planck.off", {12556, 25108}},
                                                                      {"bob.obj", {5344, 10688}}};
  std::size_t read = 0, checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".obj" && ext != ".off" && ext != ".ply") continue;
    SCOPED_TRACE(entry.path().filename().string());
    PolygonSoup s;
    ASSERT_NO_THROW(s = read_mesh(entry.path().string()));
    ++read;
    EXPECT_FALSE(s.positions.empty());
    EXPECT_GT(s.polygon_count, 0);
    EXPECT_EQ(s.triangle_polygon.size(), s.triangles.size());
    EXPECT_EQ(s.triangle_line.size(), s.triangles.size());
    const auto it = known.find(entry.path().filename().string());
    if (it == known.end()) continue;
    ++checked;
    EXPECT_EQ(s.positions.size(), it->second.first);
    EXPECT_EQ(s.polygon_count, it->second.second);
  }
  EXPECT_GE(read, 50u);
  EXPECT_EQ(checked, known.size());
}

// ------------------------------------------------------------------------------ in memory

TEST(SoupFromArrays, ChecksAsTheReadersDo) {
  const std::vector<std::array<long long, 3>> triangles = {{0, 1, 2}, {0, 2, 3}};
  std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const PolygonSoup soup = soup_from_arrays("quad", positions, triangles);
  EXPECT_EQ(soup.source, "quad");
  EXPECT_EQ(soup.triangles.size(), 2u);
  EXPECT_EQ(soup.polygon_count, 2);
  EXPECT_EQ(soup.describe_triangle(1), "face 1");
  EXPECT_TRUE(soup.warnings.empty());
  expect_input_error(
      [&] {
        soup_from_arrays("quad", positions, {{{0, 1, 4}}});
      },
      {"quad: face 0 uses vertex index 4, but only 4 vertices are defined"});
  expect_input_error(
      [&] {
        soup_from_arrays("quad", positions, {{{0, -1, 2}}});
      },
      {"quad: face 0 uses vertex index -1, but only 4 vertices are defined"});
  positions[2].y() = std::numeric_limits<double>::quiet_NaN();
  expect_input_error([&] { soup_from_arrays("quad", positions, triangles); },
                     {"quad: vertex 2 has a non-finite coordinate (nan)"});
}

}  // namespace
}  // namespace erlangen
