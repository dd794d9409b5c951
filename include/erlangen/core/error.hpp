// Erlangen's exception hierarchy. Every error a user can cause is one of these, with a one-line
// message that names the problem and where it is (file:line, vertex or face index), so the CLI can
// print it as is and exit with status 1.
#pragma once

#include <stdexcept>
#include <string>

namespace erlangen {

// Base of every error Erlangen throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The file cannot be read as a mesh: unknown format, bad token, truncated data, bad counts,
// indices out of range, non-finite coordinates.
class InputError : public Error {
 public:
  using Error::Error;
};

// The mesh was read but is not a surface the requested computation can work on: non-manifold,
// non-orientable, several components, wrong genus for the task.
class TopologyError : public Error {
 public:
  using Error::Error;
};

// The geometry cannot be used: degenerate faces, lengths that violate the triangle inequality.
class GeometryError : public Error {
 public:
  using Error::Error;
};

// A computation did not reach its goal (a flow that did not converge); its partial result is
// reported, never passed on as good.
class SolverError : public Error {
 public:
  using Error::Error;
};

// "FILE:LINE: " when the line is known (line > 0), "FILE: " otherwise; used as the prefix of
// every message about a place in a file.
std::string location_prefix(const std::string& file, long line = 0);

}  // namespace erlangen
