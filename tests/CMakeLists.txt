find_package(GTest REQUIRED)
include(GoogleTest)

# Each test file mirrors a source file; all are linked into one runner to keep build time low.
add_executable(erlangen_tests
  app/basis_command_test.cpp
  app/cli_test.cpp
  app/flow_command_test.cpp
  app/structure_command_test.cpp
  app/structure_word_path_test.cpp
  app/structure_flat_test.cpp
  app/structure_shared_genus01_test.cpp
  app/group_command_test.cpp
  app/spherical_structure_test.cpp
  flow/common_refinement_test.cpp
  flow/edge_paths_test.cpp
  flow/intrinsic_delaunay_test.cpp
  flow/quad_flat_metric_test.cpp
  flow/quad_polish_test.cpp
  flow/ricci_flow_test.cpp
  flow/shared_meshes_flow_test.cpp
  flow/spherical_uniformization_test.cpp
  flow/straightened_metric_test.cpp
  flow/vertex_scaling_test.cpp
  generate/builtin_surface_test.cpp
  geometry/geodesic_distance_test.cpp
  geometry/mobius_centering_test.cpp
  geometry/triangle_geometry_test.cpp
  geometry/quad_triangle_geometry_test.cpp
  hyperbolic/klein_test.cpp
  hyperbolic/mobius_test.cpp
  io/bad_input_test.cpp
  io/edge_lengths_test.cpp
  io/piecewise_file_test.cpp
  io/read_mesh_test.cpp
  io/write_mesh_test.cpp
  layout/flat_layout_test.cpp
  layout/quad_precision_test.cpp
  linalg/preconditioned_cg_test.cpp
  linalg/sparse_cholesky_test.cpp
  mesh/halfedge_mesh_test.cpp
  mesh/surface_builder_test.cpp
  mesh/surgery_test.cpp
  render/canvas_test.cpp
  render/line_plot_test.cpp
  render/surface_figure_test.cpp
  render/universal_cover_figure_test.cpp
  structure/flat_structure_test.cpp
  structure/structure_maps_test.cpp
  structure/fuchsian_group_test.cpp
  structure/word_group_test.cpp
  structure/projective_cube_atlas_test.cpp
  structure/atlas_test.cpp
  structure/geodesic_domain_test.cpp
  structure/group_invariance_test.cpp
  structure/high_genus_test.cpp
  structure/universal_cover_test.cpp
  test_support.cpp
  topology/canonical_basis_test.cpp
  topology/loop_shortening_test.cpp
  topology/mesh_report_test.cpp
  topology/refined_metric_test.cpp
  topology/shared_meshes_test.cpp
  topology/tutte_chord_test.cpp
)
target_include_directories(erlangen_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(erlangen_tests PRIVATE erlangen GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::CAIRO)  # cairo: the pixel tests read PNGs back
target_compile_definitions(erlangen_tests PRIVATE
  ERLANGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ERLANGEN_SHARED_MESH_DIR="${CMAKE_SOURCE_DIR}/../shared/data/meshes"
  ERLANGEN_CLI="$<TARGET_FILE:erlangen_cli>")
# ctest runs two tests at a time on the two cores: OpenBLAS's own threads would only contend
# with them (its idle threads spin), which made flows several times slower under load. For the
# same reason OpenMP's idle threads sleep instead of spinning between parallel loops: a spinning
# team takes the core the other test runs on (venus.off's structure: 22.9 s user -> 11.3 s).
gtest_discover_tests(erlangen_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                     ENVIRONMENT "OPENBLAS_NUM_THREADS=1"
                     ENVIRONMENT_MODIFICATION "OMP_WAIT_POLICY=set:passive")
add_dependencies(erlangen_tests erlangen_cli)  # the CLI tests run it
