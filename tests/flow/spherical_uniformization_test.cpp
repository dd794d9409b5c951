// The map to the sphere against answers known independently: the round sphere's own vertices
// (the input is already a discrete conformal image of itself), the exact discrete conformal class
// (lambda~ - lambda = u_i + u_j), independence of the puncture, and symmetry.
#include "erlangen/flow/spherical_uniformization.hpp"

#include "../sphere_test_support.hpp"
#include "../test_support.hpp"
#include "erlangen/core/error.hpp"
#include "erlangen/io/read_mesh.hpp"
#include "../test_meshes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

namespace erlangen {
namespace {

SphericalUniformization map_to_sphere(const test::SphereInput& in, std::optional<Index> puncture = {}) {
  SphericalUniformizationOptions options;
  options.puncture_vertex = puncture;
  options.positions = in.surface.positions;
  return uniformize_sphere(in.surface.mesh, in.lengths, options);
}

TEST(SphericalUniformization, RoundSphereMapsToItselfUpToARotation) {
  // The built-in sphere is inscribed in the unit sphere, so its own vertices are a solution;
  // the solution is unique up to Möbius maps and the centering leaves only a rotation.
  const test::SphereInput in = test::ellipsoid(2000);
  const SphericalUniformization map = map_to_sphere(in);
  ASSERT_TRUE(map.converged()) << map.reason;
  const MobiusCentering input_centred = mobius_center(in.surface.positions, vertex_areas(in.surface.mesh, in.lengths));
  const test::OrthogonalFit fit = test::fit_orthogonal_map(input_centred.points, map.positions);
  EXPECT_LT(fit.max_residual, 1e-9);
  EXPECT_NEAR(fit.map.determinant(), 1.0, 1e-12);  // orientation kept
  EXPECT_LT(map.angle_distortion.max, 1e-8);
  EXPECT_LT(map.max_log_cross_ratio_error, 1e-9);
  EXPECT_LE(map.centroid.norm(), 1e-12);
}

// The quad path, forced where double suffices: the polish drives the double flow's residual to
// quad rounding, and the map is the double path's to the double path's own accuracy (observed on
// this mesh: curvature 4.3e-15 -> 2.6e-30, layout 3.6e-29 against ~1e-15 in double).
TEST(SphericalUniformization, QuadPathOnTheRoundSphere) {
  const test::SphereInput in = test::ellipsoid(2000);
  SphericalUniformizationOptions options;
  options.positions = in.surface.positions;
  const SphericalUniformization in_double = uniformize_sphere(in.surface.mesh, in.lengths, options);
  ASSERT_TRUE(in_double.converged()) << in_double.reason;
  EXPECT_FALSE(in_double.quad_precision);
  EXPECT_LE(in_double.max_layout_edge_error, options.max_double_layout_error);
  EXPECT_EQ(in_double.quad_polish_steps, 0);

  options.quad_precision = SphereQuadPrecision::Always;
  const SphericalUniformization in_quad = uniformize_sphere(in.surface.mesh, in.lengths, options);
  ASSERT_TRUE(in_quad.converged()) << in_quad.reason;
  EXPECT_TRUE(in_quad.quad_precision);
  EXPECT_EQ(in_quad.double_layout_edge_error, in_double.max_layout_edge_error);
  EXPECT_GT(in_quad.flat_curvature_in_quad, 1e-17);  // the double flow's residual, seen in quad
  EXPECT_LE(in_quad.polished_flat_curvature, 1e-28);
  EXPECT_GE(in_quad.quad_polish_steps, 1);
  EXPECT_LT(in_quad.max_layout_edge_error, 1e-24);
  // Both centred maps are the same up to a rotation (the same puncture, so the same one).
  const test::OrthogonalFit fit = test::fit_orthogonal_map(in_double.positions, in_quad.positions);
  EXPECT_LT(fit.max_residual, 1e-11);
  EXPECT_LT(in_quad.max_log_cross_ratio_error, 1e-12);
}

TEST(SphericalUniformization, EggStaysInItsDiscreteConformalClass) {
  const test::SphereInput in = test::egg(2000);
  const SphericalUniformization map = map_to_sphere(in);
  ASSERT_TRUE(map.converged()) << map.reason;
  const HalfedgeMesh& mesh = in.surface.mesh;
  for (const Vec3& x : map.positions) EXPECT_NEAR(x.norm(), 1.0, 1e-14);
  EXPECT_LT(map.max_log_cross_ratio_error, 1e-9);
  // u_i from one face at each vertex, then lambda~_ij - lambda_ij = u_i + u_j on every edge.
  auto d = [&](Index h) {
    return 2 * std::log(map.image_lengths[HalfedgeMesh::edge(h)] / in.lengths[HalfedgeMesh::edge(h)]);
  };
  std::vector<double> u(mesh.vertex_count());
  for (Index v = 0; v < mesh.vertex_count(); ++v) {
    const Index h = mesh.vertex_halfedge(v);  // v -> j in face v j k
    u[v] = (d(h) + d(mesh.prev(h)) - d(mesh.next(h))) / 2;
  }
  double worst = 0;
  for (Index e = 0; e < mesh.edge_count(); ++e) {
    const Index h = HalfedgeMesh::edge_halfedge(e);
    worst = std::max(worst, std::abs(d(h) - u[mesh.tail(h)] - u[mesh.head(h)]));
  }
  EXPECT_LT(worst, 1e-9);
  // Centred with the input's vertex areas as masses, recomputed here.
  const std::vector<double> w = vertex_areas(mesh, in.lengths);
  Vec3 c = Vec3::Zero();
  double total = 0;
  for (Index v = 0; v < mesh.vertex_count(); ++v) c += w[v] * map.positions[v], total += w[v];
  EXPECT_LT((c / total).norm(), 1e-12);
  EXPECT_GT(map.centering_iterations, 0);
  EXPECT_GT(map.angle_distortion.mean, 1e-4);  // an egg is not a sphere: angles do change
}

TEST(SphericalUniformization, AngleErrorShrinksWithRefinement) {
  // Discrete conformal maps converge to the smooth conformal map, which keeps angles: the
  // per-corner angle error must fall as the mesh is refined.
  const SphericalUniformization coarse = map_to_sphere(test::egg(1280));
  ASSERT_TRUE(coarse.converged()) << coarse.reason;
  const SphericalUniformization fine = map_to_sphere(test::egg(5120));
  ASSERT_TRUE(fine.converged()) << fine.reason;
  EXPECT_LT(fine.angle_distortion.mean, 0.6 * coarse.angle_distortion.mean)
      << coarse.angle_distortion.mean << " -> " << fine.angle_distortion.mean;
  EXPECT_LT(fine.angle_distortion.rms, 0.6 * coarse.angle_distortion.rms);
}

TEST(SphericalUniformization, PunctureDoesNotChangeTheCentredMap) {
  // The solution is unique up to Möbius maps: another puncture must give the same centred map up
  // to a rotation.
  const test::SphereInput in = test::egg(1280);
  const SphericalUniformization a = map_to_sphere(in);
  ASSERT_TRUE(a.converged()) << a.reason;
  const SphericalUniformization b = map_to_sphere(in, 0);
  ASSERT_TRUE(b.converged()) << b.reason;
  EXPECT_NE(a.puncture_vertex, b.puncture_vertex);
  EXPECT_LT(test::fit_orthogonal_map(a.positions, b.positions).max_residual, 1e-9);
}

TEST(SphericalUniformization, SymmetricInputKeepsItsSymmetry) {
  // The egg and its mesh are symmetric under x -> -x; the image must be symmetric under a
  // reflection carrying each vertex to its mirror vertex.
  const test::SphereInput in = test::egg(1280);
  const std::vector<Vec3>& p = in.surface.positions;
  std::map<std::array<long long, 3>, Index> by_position;
  auto key = [](const Vec3& x) {
    return std::array<long long, 3>{std::llround(x.x() * 1e9), std::llround(x.y() * 1e9), std::llround(x.z() * 1e9)};
  };
  for (Index v = 0; v < Index(p.size()); ++v) by_position[key(p[v])] = v;
  const SphericalUniformization map = map_to_sphere(in);
  ASSERT_TRUE(map.converged()) << map.reason;
  std::vector<Vec3> mirrored;
  for (Index v = 0; v < Index(p.size()); ++v) {
    const auto it = by_position.find(key(Vec3(-p[v].x(), p[v].y(), p[v].z())));
    ASSERT_NE(it, by_position.end());
    mirrored.push_back(map.positions[it->second]);
  }
  const test::OrthogonalFit fit = test::fit_orthogonal_map(map.positions, mirrored, true);
  EXPECT_LT(fit.max_residual, 1e-9);
  EXPECT_NEAR(fit.map.determinant(), -1.0, 1e-12);
}

// A built-in sphere with every fourth face split at a point `apex` of the way from one of its edges
// to the opposite corner (4% unless told): a degree-3 vertex, a sliver with an angle near pi
// there, and two thin triangles. The fixed triangulation has no solution (the slivers must
// degenerate on the way).
test::SphereInput sphere_with_slivers(long faces, double apex = 0.04, double stretch = 1) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Sphere;
  options.target_faces = faces;
  PolygonSoup soup = generate_surface(options);
  for (Vec3& x : soup.positions) x.z() *= stretch;  // a cigar for stretch > 1
  std::vector<Triangle> triangles;
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Triangle t = soup.triangles[f];
    if (f % 4 != 0) {
      triangles.push_back(t);
      continue;
    }
    const Vec3 a = soup.positions[t[0]], b = soup.positions[t[1]], c = soup.positions[t[2]];
    const Index n = Index(soup.positions.size());
    soup.positions.push_back(0.5 * (1 - apex) * (a + b) + apex * c);
    triangles.push_back({t[0], t[1], n});
    triangles.push_back({t[1], t[2], n});
    triangles.push_back({t[2], t[0], n});
  }
  soup.triangles = triangles;
  test::number_faces(soup);
  test::SphereInput in{build_surface(soup), {}};
  in.lengths = edge_lengths_from_positions(in.surface.mesh, in.surface.positions);
  return in;
}

// Signed area of the spherical triangle abc on the unit sphere (Van Oosterom and Strackee).
double spherical_triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double det = a.dot(b.cross(c));
  return 2 * std::atan2(det, 1 + a.dot(b) + b.dot(c) + c.dot(a));
}

TEST(SphericalUniformization, AdversarialMeshNeedsTheFlippingFlow) {
  const test::SphereInput in = sphere_with_slivers(400);
  const HalfedgeMesh& mesh = in.surface.mesh;
  SphericalUniformizationOptions options;
  options.positions = in.surface.positions;
  options.flips = SphereFlipPolicy::WhenBlocked;  // the fixed flow first: it must fail
  const SphericalUniformization map = uniformize_sphere(mesh, in.lengths, options);
  ASSERT_TRUE(map.converged()) << map.reason;
  EXPECT_TRUE(map.delaunay_flips);
  EXPECT_NE(map.fixed_flow_failure.find("line_search_failed"), std::string::npos) << map.fixed_flow_failure;
  EXPECT_GT(map.flow.flips, 0);
  for (const Vec3& x : map.positions) EXPECT_NEAR(x.norm(), 1.0, 1e-14);
  EXPECT_LE(map.centroid.norm(), 1e-12);
  EXPECT_EQ(map.inverted_faces, 0);
  // Degree 1 and no overlap: the signed spherical areas of the faces add up to 4 pi.
  double area = 0;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    area += spherical_triangle_area(map.positions[t[0]], map.positions[t[1]], map.positions[t[2]]);
  }
  EXPECT_NEAR(area, 4 * std::numbers::pi, 1e-9);
  // Exact where the input's triangles survive in T'; some do not.
  EXPECT_GT(map.cross_ratio_edges, 0);  // observed 387 of 882
  EXPECT_LT(map.cross_ratio_edges, mesh.edge_count());
  EXPECT_LT(map.max_log_cross_ratio_error, 1e-9);
  EXPECT_LT(map.max_layout_edge_error, 1e-9);
}

// What a drawn refinement must be, whatever the mesh: closed of genus 0, every piece facing
// outward (the quad test of inverted_faces, and again on the double positions by signed spherical
// area), the pieces covering the sphere once (signed areas add up to 4 pi), the input's vertices
// where the map put them, and each input face tiled by pieces touching its three corners.
void expect_valid_sphere_refinement(const HalfedgeMesh& mesh, const SphericalUniformization& map) {
  ASSERT_TRUE(map.refinement.has_value());
  ASSERT_TRUE(map.refinement_used) << map.refinement->disk.reason;
  const SphereRefinement& r = *map.refinement;
  EXPECT_EQ(map.inverted_faces, r.inverted_pieces);
  EXPECT_EQ(r.inverted_pieces, 0);
  EXPECT_EQ(r.mesh.boundary_loop_count(), 0);
  EXPECT_EQ(r.mesh.euler_characteristic(), 2);
  EXPECT_EQ(r.mesh.vertex_count(), mesh.vertex_count() + Index(r.disk.crossings.size()));
  EXPECT_GT(r.disk.crossings.size(), 0u);
  EXPECT_LE(r.disk.max_curvature_error, 1e-10 * 2 * std::numbers::pi);
  for (Index v = 0; v < mesh.vertex_count(); ++v) ASSERT_EQ(r.positions[v], map.positions[v]) << v;
  double max_radius_error = 0, area = 0, smallest = 1;
  for (const Vec3& x : r.positions) max_radius_error = std::max(max_radius_error, std::abs(x.norm() - 1));
  EXPECT_LT(max_radius_error, 1e-15);
  std::vector<std::vector<Index>> corners(mesh.face_count());
  for (Index f = 0; f < r.mesh.face_count(); ++f) {
    const Triangle t = r.mesh.face_vertices(f);
    const double a = spherical_triangle_area(r.positions[t[0]], r.positions[t[1]], r.positions[t[2]]);
    area += a;
    smallest = std::min(smallest, a);
    for (Index v : t)
      if (v < mesh.vertex_count()) corners[r.input_face[f]].push_back(v);
  }
  EXPECT_NEAR(area, 4 * std::numbers::pi, 1e-9);
  EXPECT_GE(smallest, 0.0);  // 0: a piece too small for double positions
  for (Index f = 0; f < mesh.face_count(); ++f) {
    std::vector<Index> c = corners[f];
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    Triangle t = mesh.face_vertices(f);
    std::sort(t.begin(), t.end());
    ASSERT_EQ(c, std::vector<Index>(t.begin(), t.end())) << "input face " << f;
  }
}

// The sliver sphere stretched to a cigar (z x 3, slivers 1% from the edge, 1000 faces): the map
// squeezes the cigar's ends, the flipping flow converges, and the input's faces drawn straight
// between the exact vertex positions fold (observed 40; on the round sliver sphere none, at any
// sliver height down to 1e-4); drawn as the common refinement, none does.
TEST(SphericalUniformization, RefinementUnfoldsTheStraightDrawingOfSlivers) {
  const test::SphereInput in = sphere_with_slivers(1000, 0.01, 3);
  const HalfedgeMesh& mesh = in.surface.mesh;
  SphericalUniformizationOptions options;
  options.positions = in.surface.positions;
  options.flips = SphereFlipPolicy::Always;  // the fixed flow fails here (slivers), as with WhenBlocked
  options.refine_when_folded = false;
  const SphericalUniformization straight = uniformize_sphere(mesh, in.lengths, options);
  ASSERT_TRUE(straight.converged()) << straight.reason;
  EXPECT_FALSE(straight.refinement.has_value());
  EXPECT_EQ(straight.inverted_faces, straight.straight_inverted_faces);
  EXPECT_GE(straight.straight_inverted_faces, 20);
  options.refine_when_folded = true;
  const SphericalUniformization map = uniformize_sphere(mesh, in.lengths, options);
  ASSERT_TRUE(map.converged()) << map.reason;
  EXPECT_GT(map.flow.flips, 0);
  EXPECT_EQ(map.straight_inverted_faces, straight.straight_inverted_faces);
  expect_valid_sphere_refinement(mesh, map);
  // The refinement changes nothing of the map at the input's vertices, nor its measures.
  for (Index v = 0; v < mesh.vertex_count(); ++v) EXPECT_EQ(map.positions[v], straight.positions[v]);
  EXPECT_EQ(map.max_log_cross_ratio_error, straight.max_log_cross_ratio_error);
  EXPECT_EQ(map.angle_distortion.mean, straight.angle_distortion.mean);
}

TEST(SphericalUniformization, FlipsChangeNothingWhereNoneAreNeeded) {
  // On the egg the fixed flow converges and its triangulation stays Delaunay: flipping from the
  // start gives the same map, exact on every edge.
  const test::SphereInput in = test::egg(1280);
  SphericalUniformizationOptions options;
  options.positions = in.surface.positions;
  options.flips = SphereFlipPolicy::Always;
  const SphericalUniformization flipping = uniformize_sphere(in.surface.mesh, in.lengths, options);
  ASSERT_TRUE(flipping.converged()) << flipping.reason;
  const SphericalUniformization fixed = map_to_sphere(in);
  ASSERT_TRUE(fixed.converged()) << fixed.reason;
  EXPECT_FALSE(fixed.delaunay_flips);
  EXPECT_EQ(flipping.flow.flips, 0);
  EXPECT_EQ(flipping.cross_ratio_edges, in.surface.mesh.edge_count());
  EXPECT_LT(test::fit_orthogonal_map(fixed.positions, flipping.positions).max_residual, 1e-12);
}

TEST(SphericalUniformization, RetriesAtTheNextPunctureWhenTheFlowFails) {
  // On the sliver sphere about half the punctures fail even with flips (a sliver's long side on
  // the puncture's link cannot flip). Put one of them first: the retry must report it and give the
  // map of the good puncture, which is the same centred map up to a rotation.
  const test::SphereInput in = sphere_with_slivers(200);
  const HalfedgeMesh& mesh = in.surface.mesh;
  SphericalUniformizationOptions options;
  options.positions = in.surface.positions;
  options.flips = SphereFlipPolicy::Always;
  Index bad = kInvalidIndex;
  for (Index v = 0; v < 10 && bad == kInvalidIndex; ++v) {  // observed: vertex 0 already fails
    options.puncture_vertex = v;
    if (!uniformize_sphere(mesh, in.lengths, options).flow.converged()) bad = v;
  }
  ASSERT_NE(bad, kInvalidIndex) << "no failing puncture among the first 10 vertices";
  const Index good = choose_puncture_vertex(mesh, in.lengths);
  options.puncture_vertex = good;
  const SphericalUniformization direct = uniformize_sphere(mesh, in.lengths, options);
  ASSERT_TRUE(direct.converged()) << direct.reason;

  options.puncture_vertex.reset();
  options.flips = SphereFlipPolicy::WhenBlocked;
  options.puncture_candidates = {bad, good};
  const SphericalUniformization map = uniformize_sphere(mesh, in.lengths, options);
  ASSERT_TRUE(map.converged()) << map.reason;
  EXPECT_EQ(map.puncture_attempts, 2);
  EXPECT_EQ(map.puncture_vertex, good);
  EXPECT_TRUE(map.delaunay_flips);
  EXPECT_NE(map.earlier_punctures_failure.find("puncture " + std::to_string(bad) + ": "), std::string::npos)
      << map.earlier_punctures_failure;
  EXPECT_NE(map.earlier_punctures_failure.find("did not converge"), std::string::npos) << map.earlier_punctures_failure;
  EXPECT_LE(map.centroid.norm(), 1e-12);
  EXPECT_LT(test::fit_orthogonal_map(direct.positions, map.positions).max_residual, 1e-9);
  double area = 0;
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const Triangle t = mesh.face_vertices(f);
    area += spherical_triangle_area(map.positions[t[0]], map.positions[t[1]], map.positions[t[2]]);
  }
  EXPECT_NEAR(area, 4 * std::numbers::pi, 1e-9);
  // Out of range candidates are refused, naming the vertex.
  options.puncture_candidates = {mesh.vertex_count()};
  EXPECT_THROW(uniformize_sphere(mesh, in.lengths, options), std::invalid_argument);
}

TEST(SphericalUniformization, RetriesAtTheNextPunctureWhenTheDrawingIsInverted) {
  // The sliver cigar at 400 faces: at some punctures the flipping flow converges but the drawn
  // sphere keeps faces facing its centre (observed: puncture 6, 79 pieces of the refinement after
  // its splits near the pole; a face of the puncture's star, the input's own chord triangle, can
  // be one). Put such a puncture first: the retry must report it and keep the map of a puncture
  // that draws nothing inverted (observed: 8).
  const test::SphereInput in = sphere_with_slivers(400, 0.01, 3);
  const HalfedgeMesh& mesh = in.surface.mesh;
  SphericalUniformizationOptions options;
  options.positions = in.surface.positions;
  options.flips = SphereFlipPolicy::Always;
  Index bad = kInvalidIndex, good = kInvalidIndex;
  Index bad_inverted = 0;
  std::string bad_drawing;
  for (Index v = 0; v < mesh.vertex_count() && (bad == kInvalidIndex || good == kInvalidIndex); ++v) {
    options.puncture_vertex = v;
    const SphericalUniformization map = uniformize_sphere(mesh, in.lengths, options);
    if (!map.converged()) continue;
    if (map.inverted_faces > 0 && bad == kInvalidIndex) {
      bad = v, bad_inverted = map.inverted_faces;
      bad_drawing = !map.refinement       ? "straight"
                    : map.refinement_used ? "refined"
                                          : "straight, refinement failed: " + map.refinement->disk.reason;
    }
    if (map.inverted_faces == 0 && good == kInvalidIndex) good = v;
  }
  ASSERT_NE(bad, kInvalidIndex) << "no puncture with an inverted face";
  ASSERT_NE(good, kInvalidIndex);
  options.puncture_vertex.reset();
  options.puncture_candidates = {bad, good};
  const SphericalUniformization map = uniformize_sphere(mesh, in.lengths, options);
  ASSERT_TRUE(map.converged()) << map.reason;
  EXPECT_EQ(map.puncture_attempts, 2);
  EXPECT_EQ(map.puncture_vertex, good);
  EXPECT_EQ(map.inverted_faces, 0);
  EXPECT_NE(map.earlier_punctures_failure.find("puncture " + std::to_string(bad) + ": " + std::to_string(bad_inverted) +
                                               " faces of the drawn sphere face its centre"),
            std::string::npos)
      << map.earlier_punctures_failure;
  EXPECT_LE(map.centroid.norm(), 1e-12);
  // Both inverted: the one with fewer inverted faces (here the same puncture twice: the first).
  options.puncture_candidates = {bad, bad};
  const SphericalUniformization twice = uniformize_sphere(mesh, in.lengths, options);
  EXPECT_EQ(twice.puncture_attempts, 2);
  EXPECT_EQ(twice.puncture_vertex, bad);
  EXPECT_EQ(twice.inverted_faces, bad_inverted);
  std::printf("sliver cigar: puncture %d draws %d inverted faces (%s), retried at %d: %lld\n", int(bad),
              int(bad_inverted), bad_drawing.c_str(), int(good), static_cast<long long>(map.inverted_faces));
}

TEST(SphericalUniformization, RefusesOtherTopologies) {
  SurfaceOptions options;
  options.kind = SurfaceKind::Torus;
  options.target_faces = 1000;
  const Surface torus = build_surface(generate_surface(options));
  EXPECT_THROW(uniformize_sphere(torus.mesh, edge_lengths_from_positions(torus.mesh, torus.positions)), TopologyError);
}

TEST(SphericalUniformization, SharedSpotMesh) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "spot.obj")) GTEST_SKIP() << "shared meshes absent";
  const Surface s = build_surface(read_mesh((dir / "spot.obj").string()));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  SphericalUniformizationOptions options;
  options.positions = s.positions;
  const SphericalUniformization map = uniformize_sphere(s.mesh, lengths, options);
  ASSERT_TRUE(map.converged()) << map.reason;
  EXPECT_LT(map.max_log_cross_ratio_error, 1e-8);
  EXPECT_LE(map.centroid.norm(), 1e-12);
}

TEST(SphericalUniformization, SharedCowIsExactInQuad) {
  // cow.off's map squeezes legs and tail to faces below 1e-15 of the sphere. In double the layout
  // kept its edges to 2.4e-2 and the cross ratios to 5e-2; the flow's double residual alone leaves
  // them at ~3e-8 (laid out in quad without the polish); polished and laid out in quad they are
  // at rounding level. Observed: layout 1.1e-27, cross ratios 1.8e-14 on 2902 edges, curvature
  // 3.5e-13 -> 1.3e-32 in 2 steps, 6 inverted faces (79 before, most of them
  // the cancelling det(a, b, c) orientation test).
  const auto dir = test::shared_mesh_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "cow.off")) GTEST_SKIP() << "shared meshes absent";
  const Surface s = build_surface(read_mesh((dir / "cow.off").string()));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  SphericalUniformizationOptions options;
  options.positions = s.positions;
  const SphericalUniformization map = uniformize_sphere(s.mesh, lengths, options);
  ASSERT_TRUE(map.converged()) << map.reason;
  EXPECT_TRUE(map.delaunay_flips);
  EXPECT_GT(map.flat_curvature_in_quad, 1e-16);  // the double flow's residual, seen in quad
  EXPECT_LE(map.polished_flat_curvature, 1e-28);
  EXPECT_GE(map.quad_polish_steps, 1);
  EXPECT_LT(map.max_layout_edge_error, 1e-24);
  EXPECT_GT(map.cross_ratio_edges, 2000);
  EXPECT_LT(map.max_log_cross_ratio_error, 1e-12);
  EXPECT_LE(map.straight_inverted_faces, 12);
  EXPECT_EQ(map.inverted_faces, 0);  // drawn as the common refinement
  EXPECT_LE(map.centroid.norm(), 1e-12);
}

// cheburashka.off after flips: the straight drawing folds 1 face, the refinement none, and the
// measures on the input's vertices keep their values (observed before the refinement: cross
// ratios 7.1e-15, mean angle error 0.051 rad).
TEST(SphericalUniformization, SharedCheburashkaDrawnWithoutFolds) {
  const auto dir = test::shared_mesh_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "cheburashka.off")) GTEST_SKIP() << "shared meshes absent";
  const Surface s = build_surface(read_mesh((dir / "cheburashka.off").string()));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  SphericalUniformizationOptions options;
  options.positions = s.positions;
  options.flips = SphereFlipPolicy::Always;  // the fixed flow is blocked here anyway; this skips it
  // The double layout's edge error sits near the 1e-10 that sends a map to quad (1.8e-10 before
  // the flow's 2 pi bias fix and trust-region steps; below it after, when the double path's cross
  // ratios are 6.8e-11), so the path "when needed" takes moves with the flow's last digits; the
  // bounds below are the quad path's.
  options.quad_precision = SphereQuadPrecision::Always;
  const SphericalUniformization map = uniformize_sphere(s.mesh, lengths, options);
  ASSERT_TRUE(map.converged()) << map.reason;
  EXPECT_TRUE(map.quad_precision);
  EXPECT_TRUE(map.delaunay_flips);
  EXPECT_GE(map.straight_inverted_faces, 1);
  expect_valid_sphere_refinement(s.mesh, map);
  EXPECT_LT(map.max_log_cross_ratio_error, 1e-12);
  EXPECT_LT(map.angle_distortion.mean, 0.1);
  EXPECT_LE(map.centroid.norm(), 1e-12);
}

TEST(SphericalUniformization, SharedScanFromLengthsAlone) {
  // max_planck.off has near-degenerate faces that the fast-marching inversion turns inside out,
  // so the start is pulled towards the input metric (start_blend < 1); the map must still be the
  // one from positions, up to a rotation.
  const auto dir = test::shared_mesh_dir();
  if (dir.empty() || !std::filesystem::exists(dir / "max_planck.off")) GTEST_SKIP() << "shared meshes absent";
  const Surface s = build_surface(read_mesh((dir / "max_planck.off").string()));
  const EdgeData<double> lengths = edge_lengths_from_positions(s.mesh, s.positions);
  SphericalUniformizationOptions with_positions;
  with_positions.positions = s.positions;
  const SphericalUniformization a = uniformize_sphere(s.mesh, lengths, with_positions);
  ASSERT_TRUE(a.converged()) << a.reason;
  const SphericalUniformization b = uniformize_sphere(s.mesh, lengths);
  ASSERT_TRUE(b.converged()) << b.reason;
  EXPECT_EQ(a.start_blend, 1.0);
  EXPECT_LT(b.start_blend, 1.0);
  EXPECT_EQ(a.puncture_vertex, b.puncture_vertex);
  // Observed: t = 1/2, 7 and 10 Newton steps, images equal to 1.9e-14.
  EXPECT_LT(test::fit_orthogonal_map(a.positions, b.positions).max_residual, 1e-11);
  EXPECT_NEAR(b.angle_distortion.mean, a.angle_distortion.mean, 1e-9 * a.angle_distortion.mean);
}

}  // namespace
}  // namespace erlangen
