// What every fuzz target checks (fuzz/README.md). An input is either accepted or refused with an
// erlangen::Error, the exceptions the CLI prints as "erlangen: error: MESSAGE" with exit status 1;
// the message is one line of printable text of bounded length (a refusal quotes at most ~80
// bytes of the input and escapes control bytes). Anything else is a finding: another exception
// escapes (the CLI's "internal error", exit 3), a sanitizer report, a crash, a timeout or more
// memory than -rss_limit_mb (run_fuzz.sh's limits).
#pragma once

#include "erlangen/core/error.hpp"
#include "erlangen/io/read_surface.hpp"
#include "erlangen/topology/mesh_report.hpp"

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace erlangen::fuzz {

// A refusal's message is longer than this only when it echoes the input without bound.
inline constexpr std::size_t kMaxMessageBytes = 600;

[[noreturn]] inline void finding(const char* what, std::string_view message) {
  std::fprintf(stderr, "fuzz finding: %s: %.*s\n", what, int(std::min<std::size_t>(message.size(), 2000)),
               message.data());
  std::abort();
}

inline void check_message(std::string_view message) {
  if (message.empty()) finding("empty message", message);
  if (message.size() > kMaxMessageBytes) finding("message longer than kMaxMessageBytes", message);
  for (const char c : message)
    if ((unsigned char)c < 0x20 || c == 0x7f) finding("control byte in the message", message);
}

// Runs `f`; an erlangen::Error is a refusal (its message checked), other exceptions escape.
template <typename F>
bool accepted(F&& f) {
  try {
    f();
    return true;
  } catch (const Error& e) {
    check_message(e.what());
    return false;
  }
}

// A mesh file's bytes through what the CLI does with them: `info` (read_mesh_bytes, then
// analyze_mesh), `check`/`flow`/`structure` (surface_from_bytes's read and build), and the build
// with `--component largest` and with `--lengths` (no zero-area check). A surface the builder
// accepts must be what `info` reports: one orientable manifold component of the same genus.
inline int mesh_input(std::string_view bytes, MeshFormat format, const std::string& source) {
  PolygonSoup soup;
  if (!accepted([&] { soup = read_mesh_bytes(bytes, format, source); })) return 0;
  const MeshReport report = analyze_mesh(soup);
  Surface surface;
  if (accepted([&] { surface = surface_from_soup(soup); })) {
    const HalfedgeMesh& m = surface.mesh;
    const int genus = (2 - m.euler_characteristic() - m.boundary_loop_count()) / 2;
    if (report.components() != 1 || !report.manifold || !report.orientable || report.genus() != genus)
      finding("build_surface accepted what analyze_mesh reports as no single orientable surface of its genus",
              source);
  }
  SurfaceBuildOptions largest;
  largest.largest_component = true;
  largest.reject_degenerate_faces = false;
  accepted([&] { surface_from_soup(soup, largest); });
  return 0;
}

}  // namespace erlangen::fuzz
