// The whole job for one surface: its uniformization metric and the geometric structure that
// metric gives (Jin, Luo and Gu, "Computing surface hyperbolic structure and real projective
// structure", §4-§5), for every genus in one call.
//
//   genus 0  the conformal map to the unit sphere and its six-chart real projective atlas
//   genus 1  the flat metric, the fundamental parallelogram, the lattice and its modulus tau
//            (cross-checked by the holomorphic 1-form), the affine atlas
//   genus>=2 the hyperbolic metric, the canonical basis, the fundamental domain in the disk, the
//            Fuchsian group (SU(1,1) and Klein forms, relation checked), the geodesic domain, the
//            universal cover, the hyperbolic and Klein atlases
//
// A surface with boundary is replaced by its double, whose boundary curves become geodesics. The
// decisions that make this work on real meshes live here and nowhere else: the quadruple-precision
// polish when a domain reaches far, the Fuchsian group as words in a compact domain's side maps,
// other base points when the layout runs out of digits, the common refinement when the
// straightened input folds, and the acceptance targets. Clients (the CLI, Python) map their
// inputs onto StructureOptions and the result onto files (io/structure_json.hpp,
// render/structure_figures.hpp).
#pragma once

#include "erlangen/core/status.hpp"
#include "erlangen/flow/quad_flat_metric.hpp"
#include "erlangen/flow/quad_polish.hpp"
#include "erlangen/flow/spherical_uniformization.hpp"
#include "erlangen/flow/uniformization.hpp"
#include "erlangen/layout/hyperbolic_layout.hpp"
#include "erlangen/mesh/halfedge_mesh.hpp"
#include "erlangen/mesh/surgery.hpp"
#include "erlangen/structure/affine_atlas.hpp"
#include "erlangen/structure/atlas.hpp"
#include "erlangen/structure/flat_lattice.hpp"
#include "erlangen/structure/fuchsian_group.hpp"
#include "erlangen/structure/geodesic_domain.hpp"
#include "erlangen/structure/holomorphic_form.hpp"
#include "erlangen/structure/projective_cube_atlas.hpp"
#include "erlangen/structure/universal_cover.hpp"
#include "erlangen/structure/word_group.hpp"
#include "erlangen/topology/canonical_basis.hpp"
#include "erlangen/topology/fundamental_domain.hpp"
#include "erlangen/topology/loop_shortening.hpp"

#include <Eigen/Core>

#include <functional>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace erlangen {

// When the metric is polished and laid out in quadruple precision.
enum class QuadPrecision {
  // genus >= 2: a domain reaching beyond StructureOptions::double_metric_reach; genus 1: a double
  // atlas or lattice missing its targets; genus 0: a double layout missing 1e-10 (SphereQuadPrecision).
  WhenNeeded,
  Always,
};
const char* quad_precision_name(QuadPrecision);                   // "when-needed", "always"
QuadPrecision quad_precision_from_name(const std::string& name);  // throws InputError

// Where the Fuchsian group (genus >= 2) comes from.
enum class GroupPath {
  // The developed domain, and when that misses the side target beyond the double metric's reach,
  // words in a compact domain's side maps (word_group.hpp), before other base points are tried.
  WhenNeeded,
  Words,   // from the words always (with the quadruple-precision metric)
  Direct,  // from the developed domain only; other base points are tried when it misses
};
const char* group_path_name(GroupPath);                   // "when-needed", "words", "direct"
GroupPath group_path_from_name(const std::string& name);  // throws InputError

struct StructureOptions {
  // None: vertex scaling with intrinsic Delaunay flips (genus 0: the fixed triangulation first and
  // the flips when it is blocked). Genus 0 refuses circle packing.
  std::optional<ConformalScheme> scheme;
  FlowOptions flow;  // method, tolerance, iteration limit, per-iteration callback
  MetricSource metric_source = MetricSource::Positions;
  std::optional<Index> base_vertex;      // of the mesh: the basis' base point (genus >= 1)
  std::optional<Index> puncture_vertex;  // of the mesh: genus 0, the vertex sent to the pole
  QuadPrecision quad_precision = QuadPrecision::WhenNeeded;
  GroupPath group_path = GroupPath::WhenNeeded;
  CoverOptions cover;  // genus >= 2: the universal cover's word length and smallest tile
  // Acceptance (hyperbolic distance for genus >= 2, relative to |w1| for genus 1): paired sides,
  // atlas transitions and the geodesic domain's sides meet `side_target`, or the structure is
  // computed again from another base point; beyond `side_refusal` it is refused, in between it is
  // returned with a warning.
  double side_target = 1e-9;
  double side_refusal = 1e-6;
  // A curvature residual K moves a vertex at reach d by ~K sinh(d) (quad_polish.hpp): the double
  // metric's K ~ 5e-15 keeps the targets up to d ~ 10, beyond which the quad path is taken.
  double double_metric_reach = 10;
  // Base points tried when the first misses (genus >= 2, no base_vertex given), the first included.
  int base_vertex_candidates = 5;
  // Genus 1: warn when the lattice's tau and the holomorphic form's differ by more than this, relative.
  double modulus_gap_warning = 1e-2;
  // Called at each stage with its name and, where known, the fraction done (negative: unknown).
  std::function<void(std::string_view stage, double fraction)> progress;
};

// One base point tried (genus >= 2).
struct BaseVertexAttempt {
  Index base_vertex = kInvalidIndex;
  double reach = 0;
  double max_side_mismatch = 0;
  bool quad_lengths = false;
  bool words = false;  // the group came from the word path
  bool atlas_built = false;
  bool atlas_all_injective = false, atlas_covers_every_face = false;
  double atlas_max_residual = 0;
};

// The word path's run for the chosen base point (word_group.hpp), without its arrays.
struct WordGroupReport {
  Outcome outcome;  // the word group's own (its reason unprefixed)
  Index compact_base_vertex = kInvalidIndex;
  double compact_reach = 0;
  int crossing_runs = 0;
  double max_crossing_mismatch = 0;
  double max_word_length = 0;
  double max_side_mismatch = 0, relation_residual = 0;
  double seconds = 0;
  bool used = false;  // its group replaced the developed domain's
};

struct HyperbolicStructure {
  CanonicalBasis basis;              // on the closed mesh, refined; loops shortened in the metric
  EdgeData<double> refined_lengths;  // the hyperbolic metric on basis.refined.mesh
  LoopShortening shortening;
  FundamentalDomain domain;
  HyperbolicLayout layout;
  FuchsianGroup group;
  double reach = 0;                               // the domain's largest distance from its centre
  bool quad_lengths = false;                      // laid out from the metric polished in quadruple precision
  std::optional<QuadPolishedMetric> quad_polish;  // its lengths released once laid out
  std::optional<WordGroupReport> word_group;
  std::optional<WordPlacement> placement;  // when the group came as words
  HyperbolicAtlas atlas;
  CoverOptions cover_options;  // the options `cover` was made with
  UniversalCover cover;
  GeodesicDomain geodesic;
  std::vector<BaseVertexAttempt> attempts;  // in order; the chosen one's fields are the ones above
};

// A boundary curve of the input on its flat double (genus 1).
struct FlatBoundaryCurve {
  std::vector<Index> halfedges;  // of basis.refined.mesh, the original half on their left, in order
  double length = 0;             // flat
  bool closed = false;
  double max_geodesic_curvature = 0;  // |pi - angle sum over the original half| at its vertices
  std::vector<Index> vertices;        // the input's vertices along it
};

struct FlatStructure {
  CanonicalBasis basis;
  FundamentalDomain domain;
  std::vector<Eigen::Vector2d> position;  // per disk vertex, centred; from quad when quad_precision
  FlatLattice lattice;
  AffineAtlas atlas;
  HolomorphicFormModulus holomorphic;
  double tau_gap = 0;  // |tau - tau_form| / |tau_form|, both reduced
  bool quad_precision = false;
  std::string double_shortfall;  // why the double layout was not kept (empty: it was)
  double double_layout_edge_error = 0, layout_edge_error = 0;
  std::optional<QuadFlatMetric> quad_polish;  // its lengths released once laid out
  // A double: per face of basis.refined.mesh whether it is on the original half, and the
  // original half's boundary curves.
  std::vector<char> original_face;
  std::vector<FlatBoundaryCurve> boundary_curves;
};

// A boundary curve of the input on its spherical double (genus 0).
struct SphereBoundaryCurve {
  std::vector<Index> vertices;       // of the double, in order
  Vec3 plane_normal = Vec3::Zero();  // of the great circle it lies on, towards the original half
  double max_distance_from_great_circle = 0;
  Index original_faces_on_normal_side = 0;
  double max_mirror_symmetry_error = 0;  // the reflection in that plane against each vertex's copy
};

struct SphericalStructure {
  HalfedgeMesh closed;  // the input, or its double, subdivided `subdivisions` times
  // A mesh with fewer than 12 vertices is first subdivided at its edges' midpoints (exactly, in
  // its metric) until it has that many: the punctured disk needs vertices off the puncture's star
  // and the charts faces smaller than a hemisphere. The first vertices stay the input's (or the
  // double's); face_origin maps a face of `closed` to the one it lies in (empty: not subdivided).
  int subdivisions = 0;
  std::vector<Index> face_origin;
  std::optional<DoubleCover> double_cover;
  SphereFlipPolicy flip_policy = SphereFlipPolicy::WhenBlocked;
  SphericalUniformization map;
  ProjectiveCubeAtlas atlas;  // on drawn_mesh()
  std::vector<SphereBoundaryCurve> boundary_curves;
  // The mesh the atlas and the figure use: the common refinement when the map's straight drawing
  // folds (map.refinement_used), else `closed`; and its vertices on the sphere.
  const HalfedgeMesh& drawn_mesh() const { return map.refinement_used ? map.refinement->mesh : closed; }
  const std::vector<Vec3>& drawn_positions() const {
    return map.refinement_used ? map.refinement->positions : map.positions;
  }
  // The face of the input (or its double) a face of `closed` lies in.
  Index unsubdivided_face(Index f) const { return face_origin.empty() ? f : face_origin[std::size_t(f)]; }
};

struct SurfaceStructure {
  Status status = Status::Failed;
  std::string reason;  // empty when ok
  std::vector<std::string> warnings;
  int genus = 0;  // of the closed surface (the double's for a surface with boundary)
  // The input's counts.
  Index vertices = 0, faces = 0, boundary_loops = 0;
  bool doubled = false;
  double tolerance = 0;  // the flow's, as given
  // The lengths and positions were divided by this power of two before anything else
  // (normalizing_length_scale(): 1 unless the median edge lies beyond 2^+-32); Euclidean lengths,
  // areas and periods (genus 1) and closed_positions are in its units.
  double length_scale = 1;
  MetricSource metric_source = MetricSource::Positions;
  // genus >= 1: the flow on the input (its double cover inside it for a surface with boundary).
  std::optional<Uniformization> metric;
  std::variant<std::monostate, SphericalStructure, FlatStructure, HyperbolicStructure> geometry;
  // genus >= 1: the closed surface the stages after the flow ran on, its vertices on the input
  // (empty without positions). A double shows its two sheets on top of each other.
  std::vector<Vec3> closed_positions;
  // Stage wall times, by stage name (the JSON's `seconds`).
  std::map<std::string, double> seconds;

  bool ok() const { return status == Status::Ok; }
  Outcome outcome() const { return {status, reason}; }
  const SphericalStructure* spherical() const { return std::get_if<SphericalStructure>(&geometry); }
  const FlatStructure* flat() const { return std::get_if<FlatStructure>(&geometry); }
  const HyperbolicStructure* hyperbolic() const { return std::get_if<HyperbolicStructure>(&geometry); }
  // genus >= 1: the closed mesh the basis was built on (metric->mesh, or its common refinement
  // with the input where the straightened input folds), its input metric and uniformization metric.
  const HalfedgeMesh& closed_mesh() const;
  const EdgeData<double>& closed_input_lengths() const;
  const EdgeData<double>& closed_metric_lengths() const;
};

// The structure of the surface `mesh` with edge lengths `lengths` (every orientable genus; a
// surface with boundary through its double). `positions`, per vertex of `mesh` (optional), place
// the figures and, with MetricSource::Positions, start the genus-0 flow. Never returns an
// unconverged or imprecise result as ok: check `status` and `reason`; the stages computed before
// a failure are kept. \throw InputError for options that do not fit the surface (a vertex out of
// range, a puncture vertex at genus >= 1, circle packing at genus 0, sizes that do not match).
SurfaceStructure surface_structure(const HalfedgeMesh& mesh, const EdgeData<double>& lengths,
                                   const StructureOptions& options = {}, std::span<const Vec3> positions = {});

}  // namespace erlangen
