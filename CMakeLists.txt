cmake_minimum_required(VERSION 3.25)
project(erlangen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(ERLANGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ERLANGEN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ERLANGEN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

if(ERLANGEN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(CGAL 5.5 CONFIG REQUIRED)
find_package(CHOLMOD REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

set(ERLANGEN_WARNINGS -Wall -Wextra -Wpedantic -Wswitch -Wshadow=local)

add_library(erlangen STATIC
  src/core/error.cpp
  src/core/status.cpp
  src/flow/circle_packing.cpp
  src/flow/common_refinement.cpp
  src/flow/conformal_accuracy.cpp
  src/flow/conformal_problem.cpp
  src/flow/edge_paths.cpp
  src/flow/intrinsic_delaunay.cpp
  src/flow/quad_flat_metric.cpp
  src/flow/quad_polish.cpp
  src/flow/ricci_flow.cpp
  src/flow/spherical_uniformization.cpp
  src/flow/straightened_metric.cpp
  src/flow/uniformization.cpp
  src/flow/vertex_scaling.cpp
  src/generate/builtin_surface.cpp
  src/generate/genus_surface.cpp
  src/generate/pants.cpp
  src/generate/planar.cpp
  src/generate/sphere.cpp
  src/generate/subdivide.cpp
  src/generate/torus.cpp
  src/geometry/conformal_distortion.cpp
  src/geometry/edge_length_geometry.cpp
  src/geometry/geodesic_distance.cpp
  src/geometry/mobius_centering.cpp
  src/geometry/quad_triangle_geometry.cpp
  src/geometry/triangle_geometry.cpp
  src/hyperbolic/klein.cpp
  src/hyperbolic/mobius.cpp
  src/hyperbolic/poincare.cpp
  src/io/edge_lengths.cpp
  src/io/mesh_report_json.cpp
  src/io/metric_json.cpp
  src/io/structure_json.cpp
  src/io/piecewise_file.cpp
  src/io/read_mesh.cpp
  src/io/read_obj.cpp
  src/io/read_off.cpp
  src/io/read_ply.cpp
  src/io/read_stl.cpp
  src/io/write_mesh.cpp
  src/layout/flat_layout.cpp
  src/layout/hyperbolic_layout.cpp
  src/linalg/preconditioned_cg.cpp
  src/linalg/sparse_cholesky.cpp
  src/mesh/halfedge_mesh.cpp
  src/mesh/polygon_soup.cpp
  src/mesh/surface_builder.cpp
  src/mesh/surgery.cpp
  src/render/canvas.cpp
  src/structure/affine_atlas.cpp
  src/structure/flat_lattice.cpp
  src/structure/fuchsian_group.cpp
  src/structure/word_group.cpp
  src/structure/holomorphic_form.cpp
  src/structure/projective_cube_atlas.cpp
  src/structure/atlas.cpp
  src/structure/geodesic_domain.cpp
  src/structure/universal_cover.cpp
  src/structure/surface_structure.cpp
  src/structure/structure_maps.cpp
  src/structure/flat_structure.cpp
  src/structure/hyperbolic_structure.cpp
  src/structure/spherical_structure.cpp
  src/render/convergence_plot.cpp
  src/render/line_plot.cpp
  src/render/geodesic_domain_figure.cpp
  src/render/surface_figure.cpp
  src/render/universal_cover_figure.cpp
  src/render/structure_figures.cpp
  src/render/structure_outputs.cpp
  src/topology/basis_check.cpp
  src/topology/canonical_basis.cpp
  src/topology/fundamental_domain.cpp
  src/topology/loop_shortening.cpp
  src/topology/homotopy_basis.cpp
  src/topology/mesh_report.cpp
  src/topology/refined_metric.cpp
  src/topology/soup_topology.cpp
  src/topology/tutte_chord.cpp
)
target_include_directories(erlangen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# libquadmath (ships with GCC): __float128 transcendental functions for the quadruple-precision
# metric polish and layouts (quad_polish.hpp).
target_link_libraries(erlangen PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json quadmath PRIVATE CHOLMOD::CHOLMOD OpenMP::OpenMP_CXX)
set_source_files_properties(src/linalg/sparse_cholesky.cpp PROPERTIES COMPILE_DEFINITIONS ERLANGEN_HAVE_CHOLMOD)
target_compile_options(erlangen PRIVATE ${ERLANGEN_WARNINGS})

# CGAL's headers are heavy: only the one translation unit that meshes implicit surfaces sees them.
add_library(erlangen_cgal OBJECT src/generate/implicit_surface_mesher.cpp)
target_include_directories(erlangen_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(erlangen_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)
target_link_libraries(erlangen PRIVATE erlangen_cgal CGAL::CGAL)
# cairo rasterizes PNG figures; only src/render/*.cpp include it.
target_link_libraries(erlangen PRIVATE PkgConfig::CAIRO)

add_executable(erlangen_cli
  app/basis_command.cpp
  app/check_command.cpp
  app/cli_support.cpp
  app/flow_command.cpp
  app/generate_command.cpp
  app/group_command.cpp
  app/info_command.cpp
  app/main.cpp
  app/structure_command.cpp
)
set_target_properties(erlangen_cli PROPERTIES OUTPUT_NAME erlangen RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(erlangen_cli PRIVATE erlangen CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(erlangen_cli PRIVATE ${ERLANGEN_WARNINGS})

if(ERLANGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ERLANGEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(python)  # the Python module, when pybind11, Python 3 and NumPy are found (python/CMakeLists.txt)
