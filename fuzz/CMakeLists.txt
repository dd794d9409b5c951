# libFuzzer targets for every reader (fuzz/README.md; scripts/fuzz.sh builds and runs them): clang
# only (-DCMAKE_CXX_COMPILER=clang++ -DERLANGEN_FUZZ=ON). The targets are instrumented for
# coverage, AddressSanitizer and UndefinedBehaviorSanitizer; the library sources the readers need
# are compiled once into an object library with the same instrumentation (fuzzer-no-link: the
# coverage hooks without libFuzzer's main), not the whole library: the rest of it (the flow, the
# structure) is never reached from a reader and would only lengthen the build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "ERLANGEN_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# -Wshadow=local is GCC's spelling; clang has no local-only variant.
set(fuzz_warnings -Wall -Wextra -Wpedantic)
set(fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The readers, the lengths and group readers, and what they call: the validator and builder
# (surface_builder, soup_topology, halfedge_mesh), `info`'s report, and the Möbius maps the
# group's completion computes.
add_library(erlangen_fuzz_io OBJECT
  ${PROJECT_SOURCE_DIR}/src/core/error.cpp
  ${PROJECT_SOURCE_DIR}/src/geometry/edge_length_geometry.cpp
  ${PROJECT_SOURCE_DIR}/src/geometry/triangle_geometry.cpp
  ${PROJECT_SOURCE_DIR}/src/hyperbolic/klein.cpp
  ${PROJECT_SOURCE_DIR}/src/hyperbolic/mobius.cpp
  ${PROJECT_SOURCE_DIR}/src/hyperbolic/poincare.cpp
  ${PROJECT_SOURCE_DIR}/src/io/edge_lengths.cpp
  ${PROJECT_SOURCE_DIR}/src/io/group_json.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_file.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_mesh.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_obj.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_off.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_ply.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_stl.cpp
  ${PROJECT_SOURCE_DIR}/src/io/read_surface.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/halfedge_mesh.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/polygon_soup.cpp
  ${PROJECT_SOURCE_DIR}/src/mesh/surface_builder.cpp
  ${PROJECT_SOURCE_DIR}/src/topology/mesh_report.cpp
  ${PROJECT_SOURCE_DIR}/src/topology/soup_topology.cpp
)
target_include_directories(erlangen_fuzz_io PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(erlangen_fuzz_io PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(erlangen_fuzz_io PUBLIC ${fuzz_sanitizers} PRIVATE -fsanitize=fuzzer-no-link ${fuzz_warnings})

set(fuzz_targets obj off ply_ascii ply_binary stl_ascii stl_binary lengths group)
foreach(name IN LISTS fuzz_targets)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE erlangen_fuzz_io)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${fuzz_warnings})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer ${fuzz_sanitizers})
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  list(APPEND fuzz_executables fuzz_${name})
endforeach()
add_custom_target(erlangen_fuzz DEPENDS ${fuzz_executables})
