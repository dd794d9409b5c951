cmake_minimum_required(VERSION 3.25)
project(erlangen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(ERLANGEN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Tests and benchmarks are only for a build of Erlangen itself, not when it is a subproject.
option(ERLANGEN_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(ERLANGEN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
# The libFuzzer targets of fuzz/ (clang only; scripts/fuzz.sh).
option(ERLANGEN_FUZZ "Build the libFuzzer targets (fuzz/; needs clang)" OFF)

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

# Three static libraries a downstream project picks from (installed as erlangen::erlangen,
# erlangen::generate, erlangen::render; erlangenConfig.cmake.in): the core, which needs neither of
# the others, the built-in surfaces (CGAL) and the figures (cairo), which both need the core.
# Position-independent so that a shared module (a Python extension) can link them.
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
  src/io/group_json.cpp
  src/io/mesh_report_json.cpp
  src/io/metric_json.cpp
  src/io/structure_json.cpp
  src/io/piecewise_file.cpp
  src/io/read_file.cpp
  src/io/read_mesh.cpp
  src/io/read_obj.cpp
  src/io/read_off.cpp
  src/io/read_ply.cpp
  src/io/read_stl.cpp
  src/io/read_surface.cpp
  src/io/write_mesh.cpp
  src/layout/flat_layout.cpp
  src/layout/hyperbolic_layout.cpp
  src/linalg/preconditioned_cg.cpp
  src/linalg/sparse_cholesky.cpp
  src/mesh/halfedge_mesh.cpp
  src/mesh/polygon_soup.cpp
  src/mesh/surface_builder.cpp
  src/mesh/surgery.cpp
  src/structure/affine_atlas.cpp
  src/structure/flat_lattice.cpp
  src/structure/fuchsian_group.cpp
  src/structure/group_word.cpp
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
  src/topology/basis_check.cpp
  src/topology/canonical_basis.cpp
  src/topology/canonical_basis_refiner.cpp
  src/topology/canonical_basis_routes.cpp
  src/topology/canonical_basis_schema.cpp
  src/topology/fundamental_domain.cpp
  src/topology/loop_shortening.cpp
  src/topology/homotopy_basis.cpp
  src/topology/mesh_report.cpp
  src/topology/refined_metric.cpp
  src/topology/soup_topology.cpp
  src/topology/tutte_chord.cpp
)
add_library(erlangen::erlangen ALIAS erlangen)
target_include_directories(erlangen PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(erlangen PUBLIC cxx_std_20)
# libquadmath (ships with GCC): __float128 transcendental functions for the quadruple-precision
# metric polish and layouts (core/quad.hpp includes quadmath.h). nlohmann_json: the core
# writes the JSON documents. CHOLMOD and OpenMP stay out of the headers; being a static library,
# the export still lists them (as $<LINK_ONLY:...>) for the final link.
target_link_libraries(erlangen PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json quadmath
                               PRIVATE CHOLMOD::CHOLMOD OpenMP::OpenMP_CXX)
set_source_files_properties(src/linalg/sparse_cholesky.cpp PROPERTIES COMPILE_DEFINITIONS ERLANGEN_HAVE_CHOLMOD)
target_compile_options(erlangen PRIVATE ${ERLANGEN_WARNINGS})

# CGAL's headers are heavy and need their own flags (-frounding-math): only the one translation
# unit that meshes implicit surfaces sees them; the library takes its object file and passes CGAL's
# libraries (GMP, MPFR) on to the final link only, without CGAL's compile options.
add_library(erlangen_cgal OBJECT src/generate/implicit_surface_mesher.cpp)
target_include_directories(erlangen_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(erlangen_cgal PRIVATE CGAL::CGAL Eigen3::Eigen)
add_library(erlangen_generate STATIC
  src/generate/builtin_surface.cpp
  src/generate/genus_surface.cpp
  src/generate/pants.cpp
  src/generate/planar.cpp
  src/generate/protrusion.cpp
  src/generate/sphere.cpp
  src/generate/subdivide.cpp
  src/generate/torus.cpp
  $<TARGET_OBJECTS:erlangen_cgal>
)
add_library(erlangen::generate ALIAS erlangen_generate)
target_link_libraries(erlangen_generate PUBLIC erlangen INTERFACE $<LINK_ONLY:CGAL::CGAL>)
target_compile_options(erlangen_generate PRIVATE ${ERLANGEN_WARNINGS})

# cairo rasterizes PNG figures; only src/render/canvas.cpp includes it.
add_library(erlangen_render STATIC
  src/render/canvas.cpp
  src/render/convergence_plot.cpp
  src/render/geodesic_domain_figure.cpp
  src/render/line_plot.cpp
  src/render/surface_figure.cpp
  src/render/universal_cover_figure.cpp
  src/render/structure_figures.cpp
  src/render/structure_outputs.cpp
  src/render/viewer_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/erlangen/render/viewer_sources.hpp
)
add_library(erlangen::render ALIAS erlangen_render)
target_link_libraries(erlangen_render PUBLIC erlangen PRIVATE PkgConfig::CAIRO)
# viewer.html's sources (viewer/), embedded into the library as byte arrays at build time.
set(ERLANGEN_VIEWER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.html ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css
    ${CMAKE_CURRENT_SOURCE_DIR}/viewer/math.js ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/erlangen/render/viewer_sources.hpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/erlangen/render/viewer_sources.hpp
          "-DSOURCES=${ERLANGEN_VIEWER_SOURCES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_viewer.cmake
  DEPENDS ${ERLANGEN_VIEWER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_viewer.cmake
  COMMENT "Embedding viewer/ into viewer_sources.hpp" VERBATIM)
target_include_directories(erlangen_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(erlangen_render PRIVATE ${ERLANGEN_WARNINGS})

set_target_properties(erlangen erlangen_cgal erlangen_generate erlangen_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
set_target_properties(erlangen_generate PROPERTIES EXPORT_NAME generate)
set_target_properties(erlangen_render PROPERTIES EXPORT_NAME render)
if(ERLANGEN_SANITIZE)
  # An installed sanitized build needs the sanitizer runtimes in whatever links it.
  target_link_options(erlangen INTERFACE -fsanitize=address,undefined)
endif()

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
set_target_properties(erlangen_cli PROPERTIES OUTPUT_NAME erlangen RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(erlangen_cli PRIVATE erlangen erlangen_generate erlangen_render CLI11::CLI11)
target_compile_options(erlangen_cli PRIVATE ${ERLANGEN_WARNINGS})

# The package: `find_package(erlangen)` then link erlangen::erlangen (and erlangen::generate,
# erlangen::render); README "Use as a library".
set(ERLANGEN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/erlangen)
install(TARGETS erlangen erlangen_generate erlangen_render EXPORT erlangenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS erlangen_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT erlangenTargets NAMESPACE erlangen:: DESTINATION ${ERLANGEN_CMAKE_DIR})
configure_package_config_file(cmake/erlangenConfig.cmake.in ${PROJECT_BINARY_DIR}/erlangenConfig.cmake
                              INSTALL_DESTINATION ${ERLANGEN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/erlangenConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/erlangenConfig.cmake ${PROJECT_BINARY_DIR}/erlangenConfigVersion.cmake
              cmake/FindCHOLMOD.cmake
        DESTINATION ${ERLANGEN_CMAKE_DIR})

if(ERLANGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ERLANGEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(ERLANGEN_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(python)  # the Python module, when pybind11, Python 3 and NumPy are found (python/CMakeLists.txt)
