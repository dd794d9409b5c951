// Hostile inputs found by mutation fuzzing (issue 20): every check is O(n log n) in the file's
// size and every refusal is one short line naming the problem and where.
#include "erlangen/core/error.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/mesh/surface_builder.hpp"
#include "erlangen/topology/mesh_report.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <numbers>

namespace erlangen {
namespace {

std::string refusal(const PolygonSoup& soup) {
  try {
    build_surface(soup);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// One triangle listed 30,000 times: comparing the faces around an edge pairwise held 4.5e8 pairs.
TEST(HostileMesh, OneTriangleListedManyTimes) {
  PolygonSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  soup.triangles.assign(30000, Triangle{0, 1, 2});
  EXPECT_EQ(analyze_mesh(soup).duplicate_faces, 29999);
  const std::string message = refusal(soup);
  EXPECT_NE(message.find("face 1 duplicates face 0 (29999 duplicate faces in all)"), std::string::npos) << message;
}

// One edge shared by 100,000 faces: a quadratic sort at its vertices, and a message listing every face.
TEST(HostileMesh, OneEdgeSharedByManyFaces) {
  PolygonSoup soup;
  soup.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  for (int i = 0; i < 100000; ++i) {
    soup.positions.push_back(Vec3(std::cos(i), std::sin(i), 1e-3 * i));
    soup.triangles.push_back({0, 1, Index(i + 2)});
  }
  const MeshReport report = analyze_mesh(soup);
  EXPECT_EQ(report.non_manifold_edges, 1);
  const std::string message = refusal(soup);
  EXPECT_NE(message.find("non-manifold edge (0, 1) is shared by 100000 faces: 0, 1, 2, 3 and 99996 more"),
            std::string::npos)
      << message.substr(0, 300);
  EXPECT_LT(message.size(), 200u);
}

// A polygon with 30,000 corners, fan-triangulated: refused for its first sliver, in one line.
TEST(HostileMesh, APolygonWithManyCorners) {
  const std::filesystem::path file = test::temp_dir("hostile_polygon") / "polygon.obj";
  {
    std::ofstream out(file);
    const int n = 30000;
    for (int i = 0; i < n; ++i)
      out << "v " << std::cos(2 * std::numbers::pi * i / n) << ' ' << std::sin(2 * std::numbers::pi * i / n) << " 0\n";
    out << 'f';
    for (int i = 1; i <= n; ++i) out << ' ' << i;
    out << '\n';
  }
  const PolygonSoup soup = read_mesh(file.string());
  EXPECT_EQ(soup.triangles.size(), 29998u);
  const std::string message = refusal(soup);
  EXPECT_NE(message.find("polygon.obj:30001: face 0 has zero area"), std::string::npos) << message;
}

// A PLY index is reported as the file wrote it, not through a double (2^63 - 1 came back as -2^63,
// 2^53 + 1 as 2^53).
TEST(HostileFiles, HugePlyIndicesAreQuotedExactly) {
  const std::filesystem::path dir = test::temp_dir("hostile_ply");
  for (const std::string index : {"9223372036854775807", "9007199254740993"}) {
    const std::filesystem::path file = dir / "big.ply";
    std::ofstream(file)
        << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 "
        << index << "\n";
    try {
      read_mesh(file.string());
      ADD_FAILURE() << index << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("big.ply:13: face 0 uses vertex index " + index + ", but only 3 vertices"),
                std::string::npos)
          << e.what();
    }
  }
}

// Files that are not regular files are refused before a byte is read: a FIFO would block forever,
// a device such as /dev/zero or /dev/urandom would grow the reader's buffer without bound.
TEST(HostileFiles, NonRegularFilesAreRefusedUpFront) {
  const std::filesystem::path dir = test::temp_dir("hostile_files");
  const std::filesystem::path fifo = dir / "fifo.obj", folder = dir / "folder.obj", device = dir / "zero.obj";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::filesystem::create_directory(folder);
  std::filesystem::create_symlink("/dev/zero", device);
  const auto message = [](const std::filesystem::path& path) -> std::string {
    try {
      read_mesh(path.string());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(message(fifo), fifo.string() + ": not a regular file (a FIFO)");
  EXPECT_EQ(message(folder), folder.string() + ": not a regular file (a directory)");
  EXPECT_EQ(message(device), device.string() + ": not a regular file (a character device)");
  // The lengths file and the group command's JSON go through the same reader.
  test::CliResult r = test::run_cli({"group", folder.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a regular file (a directory)"), std::string::npos) << r.err;
  r = test::run_cli({"group", fifo.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a regular file (a FIFO)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace erlangen
