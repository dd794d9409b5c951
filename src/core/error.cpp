#include "erlangen/core/error.hpp"

namespace erlangen {

std::string location_prefix(const std::string& file, long line) {
  if (line > 0) return file + ":" + std::to_string(line) + ": ";
  return file + ": ";
}

}  // namespace erlangen
