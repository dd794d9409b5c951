// A canonical basis {a1, b1, ..., ag, bg} of the fundamental group of a closed orientable surface
// of genus g >= 1: simple edge loops through one base vertex, pairwise meeting only there, such
// that cutting along them leaves one disk whose boundary reads a1 b1 a1^-1 b1^-1 ... ag bg ag^-1 bg^-1.
//
// Paper: Jin, Luo, Yau, Gu, "Computing surface hyperbolic structure and real projective
// structure", §2.4 and §4.1 step 1. The starting system comes from the greedy tree-cotree of
// Erickson and Whittlesey (SODA 2005, see homotopy_basis.hpp); the normal form is reached by
// cut-and-paste on the polygonal schema (the classical classification proof, e.g. Massey,
// "Algebraic Topology: An Introduction", ch. 1 §7), every step carried out on the mesh as a new
// loop through the middle of the current disk: along the frontier between the parts nearer to
// either boundary arc it separates (a Tutte chord when that fails). The starting system's rays
// are placed the same way, each bisecting the region between two earlier ones (straight rays
// of a Tutte embedding when that fails). Both keep loops apart at any genus (shortest paths
// hug the earlier loops and crowd). The
// mesh is refined by edge splits where loops cross edges or would otherwise share edges or
// vertices; the flat metric of every input triangle is preserved exactly.
#pragma once

#include "erlangen/core/status.hpp"

#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/mesh_data.hpp"
#include "erlangen/topology/homotopy_basis.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace erlangen {

// Where a vertex of the refined mesh lies on the input mesh. Always: `face` and barycentric
// coordinates `bary` with respect to face_vertices(face) of the input. In addition, an input
// vertex has `input_vertex`, and a point inside an input edge has `input_halfedge` with the
// parameter t in (0, 1) from its tail to its head.
struct SurfacePoint {
  Index face = kInvalidIndex;
  std::array<double, 3> bary{0, 0, 0};
  Index input_vertex = kInvalidIndex;
  Index input_halfedge = kInvalidIndex;
  double t = 0;
};

// The input mesh refined by edge splits. Vertices 0..n-1 are the input vertices.
struct RefinedMesh {
  HalfedgeMesh mesh;
  EdgeData<double> lengths;               // intrinsic: halves of a split edge get half its length,
                                          // new edges the median of their triangle
  std::vector<Index> input_face;          // refined face -> the input face containing it
  std::vector<SurfacePoint> input_point;  // refined vertex -> its place on the input
};

struct CanonicalBasisOptions {
  std::optional<Index> base_vertex;  // an input vertex; none: default_base_vertex()
  // Route every ray and cut-and-paste diagonal along a Tutte embedding (the fallbacks taken when
  // a frontier path fails) instead of trying the frontier path first: slower (a sparse solve per
  // route) and for tests of the fallbacks, which no test surface takes on its own.
  bool tutte_routes = false;
};

enum class CanonicalBasisStatus { Ok, NotClosed, GenusZero, InvalidBaseVertex, NotConnected, Failed };
std::string canonical_basis_status_message(CanonicalBasisStatus status);

struct CanonicalBasis {
  CanonicalBasisStatus status = CanonicalBasisStatus::Ok;
  std::string reason;  // empty when Ok
  int genus = 0;
  Index base_vertex = kInvalidIndex;  // the same index in the input and the refined mesh
  RefinedMesh refined;
  // On refined.mesh, in the order a1, b1, a2, b2, ...; names holds "a1", "b1", ...
  std::vector<SurfaceLoop> loops;
  std::vector<std::string> names;
  int cut_and_paste_steps = 0;  // loops replaced while bringing the schema to normal form
  // Ok, or "canonical basis: MESSAGE: REASON" (InvalidInput for a surface or base vertex the basis
  // does not apply to, Failed otherwise).
  Outcome outcome() const;
};

// Computes the canonical basis, or a status other than Ok with the reason; a result with status
// Ok has been verified independently (basis_check.hpp): simple loops meeting only at the base, one
// disk after cutting, the canonical word on its boundary and <ai, bj> = delta_ij,
// <ai, aj> = <bi, bj> = 0. Cost: a few Dijkstra runs per loop, each stopping once its end is
// settled and touching only the vertices it reaches; a cut-and-paste diagonal is searched in a
// band of rings along the shorter of its two arcs, and the shortening's hop distances to the
// loops are updated around the loops that change (from genus 8 on its reroutes keep to a band
// around the old loop too). So roughly O(n log n + L log L) for n refined vertices and L the
// total length of the loops produced, though a diagonal whose band holds no path falls back to
// labelling the whole disk (and to a sparse Cholesky solve of size n per Tutte embedding).
CanonicalBasis canonical_basis(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                               const CanonicalBasisOptions& options = {});

// "a1", "b1", ..., "ag", "bg".
std::vector<std::string> generator_names(int genus);
// "a1 b1 a1^-1 b1^-1 a2 b2 a2^-1 b2^-1 ..." (one space between letters).
std::string relation_string(int genus);

}  // namespace erlangen
