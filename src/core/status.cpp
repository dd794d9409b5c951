#include "erlangen/core/status.hpp"

namespace erlangen {

const char* status_name(Status status) {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::NotConverged: return "not_converged";
    case Status::NoSolution: return "no_solution";
    case Status::PrecisionLost: return "precision_lost";
    case Status::InvalidInput: return "invalid_input";
    case Status::Failed: return "failed";
  }
  return "failed";
}

}  // namespace erlangen
