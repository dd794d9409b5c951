// One way for every result that can fail to say whether it succeeded: a Status from one
// vocabulary and a reason. Each result type that can fail (the flow, the canonical basis, the map
// to the sphere, the word group, the common refinement, the straightening, the atlases, the whole
// structure) makes its Outcome in one place, its outcome() member, from its own detailed fields.
#pragma once

#include <string>

namespace erlangen {

enum class Status {
  Ok,
  NotConverged,   // an iteration stopped before its tolerance (limit reached, line search failed)
  NoSolution,     // the problem has no solution in this setting (a scheme without guaranteed existence)
  PrecisionLost,  // computed, but rounding kept it from its targets (far-reaching layouts, folded charts)
  InvalidInput,   // the surface or the options are not what this computation needs
  Failed,         // any other failure of a stage; the reason says which and why
};

// "ok", "not_converged", "no_solution", "precision_lost", "invalid_input", "failed"
const char* status_name(Status status);

struct Outcome {
  Status status = Status::Ok;
  std::string reason;  // empty when ok; otherwise one line naming what failed and why

  bool ok() const { return status == Status::Ok; }
  static Outcome success() { return {}; }
  static Outcome failure(Status status, std::string reason) { return {status, std::move(reason)}; }
};

}  // namespace erlangen
