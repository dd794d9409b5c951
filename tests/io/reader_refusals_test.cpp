// The readers' refusals that the bad-input corpus (tests/data/bad/) has no file for, one case per
// class of docs/input-errors.md: each is an InputError whose message is one line naming the file,
// the line (text formats) and the element.
#include "erlangen/core/error.hpp"
#include "erlangen/io/edge_lengths.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "erlangen/io/read_surface.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

namespace erlangen {
namespace {

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(accepted)";
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const std::string kOffTriangle = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
const std::string kPlyVertex =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";

TEST(IoRefusals, EveryReaderClassIsOneLocatedLine) {
  struct Case {
    MeshFormat format;
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {MeshFormat::Obj, "v 1 2 3 4 5 6 7 8\n", "m:1: vertex 0 has more than 7 values (expected x y z [w] [r g b])"},
      {MeshFormat::Obj, "v 1 2\n", "m:1: vertex 0 has 2 values (expected x y z [w] [r g b])"},
      {MeshFormat::Obj, kTriangle + "f 1 2 -4\n", "m:4: face 0 uses vertex index -4, but only 3 vertices are defined before it"},
      {MeshFormat::Obj, kTriangle + "f 1 2 x\n", "m:4: bad vertex reference 'x' in face 0"},
      {MeshFormat::Off, "# nothing\n\n", "m: no OFF header (only comments and blank lines)"},
      {MeshFormat::Off, "OFF\n", "m: file ends before the element counts (truncated?)"},
      {MeshFormat::Off, kOffTriangle + "x 0 1 2\n", "m:6: bad vertex count 'x' in face 0"},
      {MeshFormat::Off, kOffTriangle + "3 0 1 y\n", "m:6: bad vertex index 'y' in face 0"},
      {MeshFormat::Off, kOffTriangle + "3 0 1 2 0.5 0.5 0.5 1 9\n",
       "m:6: face 0 has unexpected values after its 3 vertex indices, starting at '9'"},
      {MeshFormat::Ply, "ply\nformat ascii 1.0\nformat ascii 1.0\n", "m:3: second format line"},
      {MeshFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float\n", "m:4: bad property line 'property float'"},
      {MeshFormat::Ply, kPlyVertex + "element vertex 3\nend_header\n", "m:7: second 'vertex' element"},
      {MeshFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\nend_header\n",
       "m:3: vertex property 'x' is a list"},
      {MeshFormat::Ply,
       kPlyVertex + "element face 1\nproperty list char int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n-1\n",
       "m:13: face 0 has -1 vertices (at least 3 needed)"},
      {MeshFormat::Ply, kPlyVertex + "property list char int extra\nend_header\n0 0 0 -1\n",
       "m:9: vertex 0 has a negative list length for 'extra'"},
      {MeshFormat::Stl, "solid x\nfoo\n", "m:2: expected 'facet' or 'endsolid', found 'foo'"},
      {MeshFormat::Stl, "solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nbar\n",
       "m:5: expected 'vertex' or 'endloop' in facet 0, found 'bar'"},
      {MeshFormat::Stl, "solid x\nfacet foo\n", "m:2: expected 'normal' in facet 0, found 'foo'"},
      {MeshFormat::Stl, "abc", "m: not an STL file: 3 bytes are too few for a binary STL header (84) and it does not "
                               "start with 'solid'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const std::string message = refusal([&] { read_mesh_bytes(c.text, c.format, "m"); });
    EXPECT_EQ(message, c.message);
  }
}

// The lengths file's own syntax (the checks against the mesh are tests/io/edge_lengths_test.cpp's).
TEST(IoRefusals, LengthsLinesAreLocated) {
  const Surface surface = surface_from_bytes(kTriangle + "f 1 2 3\n", MeshFormat::Obj, "m.obj");
  EXPECT_EQ(refusal([&] { edge_lengths_from_text("0 1 1\n0 1\n", "l.txt", surface); }),
            "l.txt:2: expected 'i j length', got '0 1'");
  EXPECT_EQ(refusal([&] { edge_lengths_from_text("a 1 2\n", "l.txt", surface); }),
            "l.txt:1: bad vertex index in 'a 1 2'");
  EXPECT_EQ(refusal([&] { edge_lengths_from_text("# i j length\n0 1 1.5x\n", "l.txt", surface); }),
            "l.txt:2: bad length '1.5x'");
}

// read_surface's sequence: the reader's warnings reach the callback before the builder refuses,
// and without a callback they lead the surface's warnings.
TEST(IoRefusals, ReaderWarningsPrecedeTheBuild) {
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  std::vector<std::string> seen;
  const Surface surface =
      surface_from_bytes(square, MeshFormat::Obj, "q.obj", {}, [&](const std::vector<std::string>& w) { seen = w; });
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_NE(seen[0].find("q.obj: "), std::string::npos) << seen[0];
  EXPECT_TRUE(surface.warnings.empty());
  EXPECT_EQ(surface_from_bytes(square, MeshFormat::Obj, "q.obj").warnings, seen);
  seen.clear();
  EXPECT_EQ(refusal([&] {
              surface_from_bytes("v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3 4\n", MeshFormat::Obj, "z.obj", {},
                                 [&](const std::vector<std::string>& w) { seen = w; });
            }),
            "z.obj:5: face 0 has zero area (its vertices are collinear or coincide)");
  EXPECT_EQ(seen.size(), 1u);
}

// Choosing a component: the choice's syntax, a component that does not exist, the kept one.
TEST(IoRefusals, ComponentChoices) {
  EXPECT_THROW(component_choice_from_string("x"), std::invalid_argument);
  EXPECT_THROW(component_choice_from_string("-1"), std::invalid_argument);
  const std::string two = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\nf 4 5 6\n";
  EXPECT_EQ(refusal([&] { surface_from_bytes(two, MeshFormat::Obj, "t.obj", component_choice_from_string("2")); }),
            "t.obj: component 2 does not exist: the mesh has 2 components (0..1)");
  const Surface kept = surface_from_bytes(two, MeshFormat::Obj, "t.obj", component_choice_from_string("largest"));
  ASSERT_FALSE(kept.warnings.empty());
  EXPECT_EQ(kept.warnings[0], "t.obj: kept component 0 (1 faces) of 2");
}

}  // namespace
}  // namespace erlangen
