// Genus >= 2 (paper §4): canonical basis, the hyperbolic metric carried to the refined mesh, the
// loops shortened in it, the fundamental domain laid out in the hyperbolic plane, the Fuchsian
// group, the atlases, the geodesic domain and a finite portion of the universal cover; with the
// quadruple-precision polish, the word path and other base points where the layout runs out of
// digits.
#include "structure_stages.hpp"

#include "erlangen/core/stopwatch.hpp"
#include "erlangen/topology/refined_metric.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <future>
#include <memory>

namespace erlangen::detail {

namespace {

struct Attempt {
  HyperbolicStructure h;
  bool atlas_built = false;
};

double reach_of(const HyperbolicLayout& layout) {
  double reach = 0;
  for (const HyperboloidPoint& p : layout.hyperboloid) reach = std::max(reach, std::acosh(std::max(1.0, p.z())));
  return reach;
}

BaseVertexAttempt attempt_summary(const Attempt& a) {
  BaseVertexAttempt s;
  s.base_vertex = a.h.basis.base_vertex;
  s.reach = a.h.reach;
  s.max_side_mismatch = a.h.group.max_side_mismatch;
  s.quad_lengths = a.h.quad_lengths;
  s.words = a.h.placement.has_value();
  s.atlas_built = a.atlas_built;
  if (a.atlas_built) {
    s.atlas_all_injective = a.h.atlas.all_injective;
    s.atlas_covers_every_face = a.h.atlas.covers_every_face;
    s.atlas_max_residual = a.h.atlas.max_residual();
  }
  return s;
}

// The cover and the geodesic domain of an attempt: they need its basis, domain, layout and group,
// not its atlas, so they are computed on a thread beside the atlas that decides whether the
// attempt is used.
struct CoverAndDomain {
  UniversalCover cover;
  GeodesicDomain geodesic;
};

CoverAndDomain cover_and_domain(const HyperbolicStructure& h, const CoverOptions& options) {
  const WordPlacement* placement = h.placement ? &*h.placement : nullptr;
  // On the words' placement or the layout's quad frames (geodesic_domain.hpp), so it misses only
  // where the group itself does.
  return {universal_cover(h.domain, h.layout, h.group, placement, options),
          geodesic_domain(h.domain, h.layout, h.group, placement)};
}

class HyperbolicPipeline {
 public:
  HyperbolicPipeline(SurfaceStructure& result, const StructureOptions& options)
      : result_(result),
        options_(options),
        log_(result, options),
        closed_(result.closed_mesh()),
        lengths_(result.closed_input_lengths()),
        metric_lengths_(result.closed_metric_lengths()) {}

  void run();

 private:
  std::unique_ptr<Attempt> attempt(std::optional<Index> base_vertex);
  void group_from_words(Attempt& a, const EdgeData<Quad>& refined);
  void words_when_needed(Attempt& a);
  bool meets_sides(const Attempt& a) const { return a.h.group.max_side_mismatch <= options_.side_target; }
  bool usable(Attempt& a);

  SurfaceStructure& result_;
  const StructureOptions& options_;
  const StageLog log_;
  const HalfedgeMesh& closed_;
  const EdgeData<double>& lengths_;         // the input metric on closed_
  const EdgeData<double>& metric_lengths_;  // the hyperbolic metric on closed_
  // The metric polished in quadruple precision, computed once when first needed (a domain that
  // reaches less never needs it and pays nothing).
  std::optional<QuadPolishedMetric> polished_;
};

// The group and the domain's placement from words in the side maps of a compact domain (the
// surface cut along short loops), for domains reaching beyond quad's eps e^(2 reach) (word_group.hpp).
// `refined`: the polished metric on the attempt's refined mesh.
void HyperbolicPipeline::group_from_words(Attempt& a, const EdgeData<Quad>& refined) {
  log_.stage("Fuchsian group as words in the side maps of a compact domain");
  const Stopwatch clock;
  WordGroup words = word_group(a.h.basis.refined.mesh, refined, a.h.domain);
  log_.add_seconds("word_group", clock.seconds());
  char line[200];
  std::snprintf(line, sizeof line, "word group: sides %.2g, relation %.2g (compact domain reach %.1f, words up to %g)",
                words.group.max_side_mismatch, words.group.relation_residual, words.compact_reach,
                words.max_word_length);
  log_.stage(line);
  WordGroupReport report;
  report.outcome = {words.ok ? Status::Ok : Status::Failed, words.reason};
  report.compact_base_vertex = words.compact_base_vertex;
  report.compact_reach = words.compact_reach;
  report.crossing_runs = words.crossing_runs;
  report.max_crossing_mismatch = words.max_crossing_mismatch;
  report.max_word_length = words.max_word_length;
  report.max_side_mismatch = words.group.max_side_mismatch;
  report.relation_residual = words.group.relation_residual;
  report.seconds = words.seconds;
  const bool force_words = options_.group_path == GroupPath::Words;
  if (words.ok && (force_words || words.group.max_side_mismatch < a.h.group.max_side_mismatch)) {
    a.h.group = std::move(words.group);
    a.h.layout = std::move(words.canonical_layout);
    a.h.placement = std::move(words.placement);
    a.h.reach = reach_of(a.h.layout);
    report.used = true;
  }
  a.h.word_group = std::move(report);
}

// Basis, metric on the refined mesh, loops shortened, layout and group for one base point.
std::unique_ptr<Attempt> HyperbolicPipeline::attempt(std::optional<Index> base_vertex) {
  auto a = std::make_unique<Attempt>();
  HyperbolicStructure& h = a->h;
  log_.stage("canonical basis");
  Stopwatch clock;
  CanonicalBasisOptions basis_options;
  basis_options.base_vertex = base_vertex;
  h.basis = canonical_basis(closed_, lengths_, basis_options);
  require(h.basis.outcome());
  h.refined_lengths = refined_hyperbolic_lengths(h.basis.refined, closed_, metric_lengths_);
  log_.add_seconds("basis", clock.seconds());
  // The basis was shortened in the input's metric; in the hyperbolic one its loops can be far
  // longer than needed, and the domain's reach costs the layout ~eps e^(2 reach) (see
  // loop_shortening.hpp). The refined mesh is unchanged, so the metric stays valid.
  log_.stage("shortening the loops in the hyperbolic metric");
  clock.restart();
  h.shortening = shorten_loops(h.basis, h.refined_lengths);
  h.basis.loops = h.shortening.loops;
  log_.add_seconds("loop_shortening", clock.seconds());
  log_.stage("layout and Fuchsian group");
  clock.restart();
  h.domain = fundamental_domain(h.basis);
  const FundamentalDomain& domain = h.domain;
  const auto edge_length = [&](Index e) { return h.refined_lengths[HalfedgeMesh::edge(domain.surface_halfedge[e])]; };
  h.layout = layout_hyperbolic_disk(domain.disk, edge_length);
  h.group = fuchsian_group(domain, h.layout, edge_length);
  h.reach = reach_of(h.layout);
  log_.add_seconds("layout_and_group", clock.seconds());
  const bool force_words = options_.group_path == GroupPath::Words;
  if (h.reach > options_.double_metric_reach || options_.quad_precision == QuadPrecision::Always || force_words) {
    if (!polished_) {
      log_.stage("polishing the metric in quadruple precision");
      polished_ = polish_hyperbolic_metric(closed_, metric_lengths_);
      log_.add_seconds("quad_polish", polished_->seconds);
      if (!polished_->converged) log_.warn(polished_->outcome().reason + "; the double metric is laid out");
    }
    if (polished_->converged) {
      log_.stage("layout and Fuchsian group from the quadruple-precision metric");
      clock.restart();
      const EdgeData<Quad> refined = refined_hyperbolic_lengths(h.basis.refined, closed_, polished_->lengths);
      std::vector<Quad> halfedge_length(std::size_t(domain.disk.halfedge_count()));
      for (Index e = 0; e < domain.disk.halfedge_count(); ++e)
        halfedge_length[std::size_t(e)] = refined[HalfedgeMesh::edge(domain.surface_halfedge[e])];
      h.layout = layout_hyperbolic_disk(domain.disk, halfedge_length);
      h.group = fuchsian_group(domain, h.layout, halfedge_length);
      h.quad_lengths = true;
      h.reach = reach_of(h.layout);
      log_.add_seconds("quad_layout_and_group", clock.seconds());
      if (force_words) group_from_words(*a, refined);
    }
  }
  return a;
}

// A domain developed in quad that still misses ran out of digits by its reach (quad frames keep
// ~eps_quad e^(2 reach)): the words keep ~eps_quad e^reach and cost one compact layout, where
// another base point costs a whole quad relayout.
void HyperbolicPipeline::words_when_needed(Attempt& a) {
  if (meets_sides(a) || !a.h.quad_lengths || a.h.word_group || options_.group_path == GroupPath::Direct) return;
  group_from_words(a, refined_hyperbolic_lengths(a.h.basis.refined, closed_, polished_->lengths));
}

// The atlas of an attempt whose sides meet the target, and whether it is one: charts that fold or
// miss faces, or transitions that miss, send the run on to another base point like the sides (the
// words keep the group at any reach, the charts' Klein coordinates only to ~35 from their
// origins, even in quad).
bool HyperbolicPipeline::usable(Attempt& a) {
  if (!meets_sides(a)) return false;
  if (!a.atlas_built) {
    log_.stage("atlases");
    const Stopwatch clock;
    a.h.atlas = hyperbolic_atlas(a.h.domain, a.h.layout, a.h.group, a.h.placement ? &*a.h.placement : nullptr);
    a.atlas_built = true;
    log_.add_seconds("atlas", clock.seconds());
  }
  return a.h.atlas.outcome(options_.side_target).ok();
}

void HyperbolicPipeline::run() {
  const auto attempt_at = [&](std::optional<Index> base_vertex) {
    std::unique_ptr<Attempt> a = attempt(base_vertex);
    words_when_needed(*a);
    return a;
  };
  std::unique_ptr<Attempt> chosen = attempt_at(options_.base_vertex);
  // Declared after `chosen`, so that leaving by an exception waits for the thread before the
  // attempt it reads is freed.
  std::future<CoverAndDomain> beside;
  const Attempt* beside_for = nullptr;
  const auto start_beside = [&](const Attempt& a) {
    log_.stage("universal cover and geodesic domain (beside the atlas)");
    beside = std::async(std::launch::async, cover_and_domain, std::cref(a.h), options_.cover);
    beside_for = &a;
  };
  std::vector<BaseVertexAttempt> attempts;
  if (meets_sides(*chosen)) start_beside(*chosen);
  const bool first_usable = usable(*chosen);
  // The thread reads the attempt, which another base point may replace: its result is dropped
  // (and computed again should it stay the chosen one, which then warns or fails).
  if (!first_usable && beside.valid()) {
    beside.wait();
    beside_for = nullptr;
  }
  attempts.push_back(attempt_summary(*chosen));
  // Paired sides that still do not match, or an atlas that is none, mean the layout ran out of
  // digits (domains of high genus reach far into the disk; the reach swings with the base point).
  // Unless the caller chose the base point, try a few other central ones and keep the first
  // usable one, or the best sides.
  if (!options_.base_vertex && !first_usable) {
    const std::vector<Index> candidates = base_vertex_candidates(closed_, lengths_, options_.base_vertex_candidates);
    for (std::size_t c = 1; c < candidates.size() && !usable(*chosen); ++c) {
      char line[200];
      std::snprintf(line, sizeof line, "side mismatch %.2g%s (reach %.1f); trying base vertex %d",
                    chosen->h.group.max_side_mismatch, meets_sides(*chosen) ? ", the atlas is none" : "",
                    chosen->h.reach, int(candidates[c]));
      log_.stage(line);
      std::unique_ptr<Attempt> next = attempt_at(candidates[c]);
      const bool next_usable = usable(*next);
      attempts.push_back(attempt_summary(*next));
      if (next_usable || (!meets_sides(*chosen) && next->h.group.max_side_mismatch < chosen->h.group.max_side_mismatch))
        chosen = std::move(next);
    }
  }
  const auto keep_chosen = [&] {
    if (beside.valid()) beside.wait();
    HyperbolicStructure& h = result_.geometry.emplace<HyperbolicStructure>(std::move(chosen->h));
    h.attempts = std::move(attempts);
    if (polished_) {
      h.quad_polish = std::move(polished_);
      h.quad_polish->lengths = {};
    }
    return std::ref(h);
  };
  const FuchsianGroup& group = chosen->h.group;
  if (!(group.max_side_mismatch <= options_.side_refusal)) {
    const double mismatch = group.max_side_mismatch, reach = chosen->h.reach;
    const std::size_t tried = attempts.size();
    keep_chosen();
    fail(Status::PrecisionLost,
         "the layout lost precision: paired sides of the fundamental domain mismatch by " + std::to_string(mismatch) +
             " (hyperbolic distance; the domain reaches " + std::to_string(reach) + " from its centre" +
             (tried > 1 ? ", the best of " + std::to_string(tried) + " base points" : std::string()) +
             "); try a finer mesh or another base vertex");
  }
  char warning[300];
  for (const auto& [what, value] :
       {std::pair<const char*, double>{"paired sides mismatch", group.max_side_mismatch},
        std::pair<const char*, double>{"the relation's residual is", group.relation_residual}}) {
    if (!(value > options_.side_target)) continue;
    std::snprintf(warning, sizeof warning, "%s %.2g, above the %s target", what, value,
                  target_text(options_.side_target).c_str());
    log_.warn(warning);
  }
  if (!chosen->atlas_built) {
    // Sides between the target and the refusal: the atlas was not needed to choose.
    if (beside_for != chosen.get()) start_beside(*chosen);
    usable(*chosen);
  }
  if (beside_for != chosen.get()) {
    log_.stage("universal cover and geodesic domain");
    if (beside.valid()) beside.wait();
    beside = std::async(std::launch::deferred, cover_and_domain, std::cref(chosen->h), options_.cover);
  }
  CoverAndDomain extras = beside.get();
  HyperbolicStructure& h = keep_chosen();
  h.cover_options = options_.cover;
  h.cover = std::move(extras.cover);
  h.geodesic = std::move(extras.geodesic);
  // As for the sides: charts that fold or transitions that miss by more than the refusal are no
  // atlas (seen at genus 6 with a far-reaching base point); between the target and that, kept
  // with a warning.
  const Outcome atlas = h.atlas.outcome(options_.side_refusal);
  if (!atlas.ok()) {
    // Charts hold their points in double coordinates about their origins, which resolve a face
    // down to ~1e-16 (e^-36) of the domain's size: a metric whose scale factors span more (a long
    // protrusion: e^(-length/radius)) has faces below that, and no base point or mesh helps.
    const VertexData<double>& u = result_.metric->flow.u;
    double span = 0;
    if (u.size() > 0) span = *std::max_element(u.begin(), u.end()) - *std::min_element(u.begin(), u.end());
    char why[300];
    if (span > 30)
      std::snprintf(
          why, sizeof why,
          " (the metric's scale factors span e^%.0f, a long protrusion: its smallest faces are below what double "
          "coordinates resolve at the domain's scale)",
          span);
    else
      std::snprintf(why, sizeof why,
                    " (the domain reaches %.2f from its centre); try a finer mesh or another base vertex", h.reach);
    fail(atlas.status, atlas.reason + why);
  }
  if (h.atlas.max_residual() > options_.side_target) {
    std::snprintf(warning, sizeof warning, "the atlas's transitions miss by %.2g, above the %s target",
                  h.atlas.max_residual(), target_text(options_.side_target).c_str());
    log_.warn(warning);
  }
  if (!(h.geodesic.max_side_mismatch <= options_.side_target)) {
    std::snprintf(
        warning, sizeof warning,
        "the geodesic domain's paired sides mismatch by %.2g, above the %s target (placed from the %s at reach %.1f); "
        "poincare_geodesic.svg is unreliable",
        h.geodesic.max_side_mismatch, target_text(options_.side_target).c_str(),
        h.placement ? "words" : "layout's frames", h.reach);
    log_.warn(warning);
  }
}

}  // namespace

void hyperbolic_structure(SurfaceStructure& result, const StructureOptions& options) {
  HyperbolicPipeline(result, options).run();
}

}  // namespace erlangen::detail
