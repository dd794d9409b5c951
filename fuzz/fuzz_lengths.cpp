// libFuzzer target: the `--lengths` reader, as `erlangen flow MESH --lengths FILE` runs it: the
// mesh read and built without the zero-area check (the positions do not give the metric), then
// the input as the lengths file. The mesh is an octahedron on file vertices 1..6 with vertex 0
// unused, so that the file's indices differ from the surface's. A metric the reader accepts
// gives every edge a positive finite length and every face the triangle inequality.
#include "fuzz_support.hpp"

#include "erlangen/geometry/triangle_geometry.hpp"
#include "erlangen/io/edge_lengths.hpp"

#include <cmath>

namespace {

const erlangen::Surface& octahedron() {
  static const erlangen::Surface surface = [] {
    erlangen::SurfaceBuildOptions options;
    options.reject_degenerate_faces = false;
    return erlangen::surface_from_bytes(
        "v 9 9 9\nv 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n"
        "f 2 4 6\nf 4 3 6\nf 3 5 6\nf 5 2 6\nf 4 2 7\nf 3 4 7\nf 5 3 7\nf 2 5 7\n",
        erlangen::MeshFormat::Obj, "octahedron.obj", options);
  }();
  return surface;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace erlangen;
  const Surface& surface = octahedron();
  EdgeData<double> lengths;
  if (!fuzz::accepted([&] {
        lengths = edge_lengths_from_text({reinterpret_cast<const char*>(data), size}, "fuzz.txt", surface);
      }))
    return 0;
  const HalfedgeMesh& m = surface.mesh;
  for (Index e = 0; e < m.edge_count(); ++e)
    if (!(std::isfinite(lengths[e]) && lengths[e] > 0)) fuzz::finding("accepted a length that is not positive", "");
  for (Index f = 0; f < m.face_count(); ++f) {
    const Index h0 = m.face_halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    if (!satisfies_triangle_inequality(lengths[HalfedgeMesh::edge(h0)], lengths[HalfedgeMesh::edge(h1)],
                                       lengths[HalfedgeMesh::edge(h2)]))
      fuzz::finding("accepted lengths that violate the triangle inequality", "");
  }
  return 0;
}
