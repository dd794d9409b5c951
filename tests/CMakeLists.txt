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
  core/quad_test.cpp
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
  generate/protrusion_test.cpp
  geometry/geodesic_distance_test.cpp
  geometry/mobius_centering_test.cpp
  geometry/triangle_geometry_test.cpp
  geometry/quad_triangle_geometry_test.cpp
  hyperbolic/klein_test.cpp
  hyperbolic/mobius_test.cpp
  io/bad_input_test.cpp
  io/edge_lengths_test.cpp
  io/group_json_test.cpp
  io/piecewise_file_test.cpp
  io/read_mesh_test.cpp
  io/reader_refusals_test.cpp
  io/write_mesh_test.cpp
  layout/flat_layout_test.cpp
  linalg/preconditioned_cg_test.cpp
  linalg/sparse_cholesky_test.cpp
  mesh/halfedge_mesh_test.cpp
  mesh/hostile_mesh_test.cpp
  mesh/surface_builder_test.cpp
  mesh/surgery_test.cpp
  render/canvas_test.cpp
  render/line_plot_test.cpp
  render/surface_figure_test.cpp
  render/universal_cover_figure_test.cpp
  render/viewer_page_test.cpp
  structure/flat_structure_test.cpp
  structure/structure_maps_test.cpp
  structure/fuchsian_group_test.cpp
  structure/word_group_test.cpp
  structure/projective_cube_atlas_test.cpp
  structure/atlas_test.cpp
  structure/geodesic_domain_test.cpp
  structure/group_word_test.cpp
  structure/group_invariance_test.cpp
  structure/high_genus_test.cpp
  structure/scale_invariance_test.cpp
  structure/surface_structure_test.cpp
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
target_link_libraries(erlangen_tests PRIVATE erlangen erlangen_generate erlangen_render GTest::gtest_main
                                             PkgConfig::CAIRO)  # cairo: the pixel tests read PNGs back
target_compile_definitions(erlangen_tests PRIVATE
  ERLANGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ERLANGEN_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes"
  ERLANGEN_CLI="$<TARGET_FILE:erlangen_cli>")
# ctest runs two tests at a time on the two cores: OpenBLAS's own threads would only contend
# with them (its idle threads spin), which made flows several times slower under load. For the
# same reason OpenMP's idle threads sleep instead of spinning between parallel loops: a spinning
# team takes the core the other test runs on (venus.off's structure: 22.9 s user -> 11.3 s).
set(test_properties TIMEOUT 600 ENVIRONMENT "OPENBLAS_NUM_THREADS=1" ENVIRONMENT_MODIFICATION "OMP_WAIT_POLICY=set:passive")

# Labels: every test has exactly one of (`ctest -L unit`, BENCHMARKS.md "CI time")
#   shared-meshes  reads ../shared/data/meshes (the real-mesh runs; skipped when it is absent)
#   cli            tests/app/: runs the erlangen executable as a subprocess, on generated meshes
#   unit           everything else: in process, built-in or tiny meshes, seconds
# The gtest filters below decide: shared-meshes first, cli is the app/ suites without those, unit
# is the rest, so each test is discovered once. A new test that reads the shared meshes must
# be added to shared_mesh_tests.
set(shared_mesh_tests
  SharedMeshes.* SharedMeshesFlow.* ReadMesh.SharedMeshes
  */StructureOnSharedMeshes.* */StructureOnSharedGenusZeroAndOne.*
  */SharedLargeClosedMeshes.* */DoublesOfLargeSharedMeshes.* CanonicalBasis.Shared* CanonicalBasis.DoublesOfShared*
  SphericalUniformization.Shared* FlatStructure.Shared* WordGroup.Shared*
  SphericalStructure.Shared* StructureFlat.Shared* StructureFlat.SkinnyTorusByDefault*
  StructureFlat.TorusKnotModulusConvergesUnderSubdivision
  StructureCommand.TriesTheWordsBeforeOtherBasePoints StructureCommand.RetriesOtherBasePointsWhenTheDirectPathMisses)
set(cli_tests CliBadInput.* CliBasis.* CliGenerate.* CliUsage.* FlowCommand.* GroupCommand.* SphericalStructure.*
              StructureCommand.* StructureFlat.*)
# The shared-mesh tests the sanitizer build runs too (label sanitize-subset, scripts/run.sh), among
# the cheapest under ASan (BENCHMARKS.md "CI time"): the readers on every shared file; genus 0
# (spot in process, cow through the CLI with flips and quad, the disk face.obj through its
# double); genus 1 (torus, torus_knot); genus >= 2 (genus2, eight); the basis of a double
# (mask.off); the flipping flow where circle packing fails (rocker_arm.off).
set(sanitize_subset_tests
  ReadMesh.SharedMeshes
  SphericalUniformization.SharedSpotMesh
  */StructureOnSharedGenusZeroAndOne.MeetTheTargets/cow
  */StructureOnSharedGenusZeroAndOne.MeetTheTargets/face
  */StructureOnSharedGenusZeroAndOne.MeetTheTargets/torus
  FlatStructure.SharedTorusKnotMethodsAgree
  */StructureOnSharedMeshes.MeetTheTargets/genus2
  */StructureOnSharedMeshes.MeetTheTargets/eight
  */DoublesOfLargeSharedMeshes.PassTheIndependentChecks/Mask
  SharedMeshesFlow.VertexScalingWithFlipsConvergesWhereCirclePackingFails)
list(JOIN shared_mesh_tests ":" shared_filter)
list(JOIN cli_tests ":" cli_filter)
list(JOIN sanitize_subset_tests ":" subset_filter)
gtest_discover_tests(erlangen_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${subset_filter}"
                     TEST_LIST erlangen_sanitize_subset PROPERTIES LABELS shared-meshes ${test_properties})
gtest_discover_tests(erlangen_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${shared_filter}-${subset_filter}"
                     PROPERTIES LABELS shared-meshes ${test_properties})
gtest_discover_tests(erlangen_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${cli_filter}-${shared_filter}"
                     PROPERTIES LABELS cli ${test_properties})
gtest_discover_tests(erlangen_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*-${shared_filter}:${cli_filter}"
                     PROPERTIES LABELS unit ${test_properties})
# A second label for the subset (a list cannot pass through gtest_discover_tests' PROPERTIES);
# ctest reads this after the discovered tests.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sanitize_subset_labels.cmake
     "foreach(t IN LISTS erlangen_sanitize_subset)\n"
     "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"shared-meshes;sanitize-subset\")\n"
     "endforeach()\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/sanitize_subset_labels.cmake)
add_dependencies(erlangen_tests erlangen_cli)  # the CLI tests run it

# The installed package: `cmake --install` into a prefix in the build tree, then a downstream
# project (tests/downstream) configured with find_package(erlangen), built and run.
add_test(NAME DownstreamPackage.FindPackageBuildAndRun
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream -DGENERATOR=${CMAKE_GENERATOR}
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run.cmake)
set_tests_properties(DownstreamPackage.FindPackageBuildAndRun PROPERTIES LABELS cli TIMEOUT 300
                     ENVIRONMENT "OPENBLAS_NUM_THREADS=1")

# The viewer (viewer/, docs/viewer.md): its maths (viewer/math.js) under `node --test` against the
# numbers of structure.json, and the page in Debian's headless chromium, driven over the DevTools
# protocol by Python's standard library (screenshots in viewer/browser/screenshots/). Both run
# `erlangen structure` on three small built-in surfaces first, and skip when node or chromium is missing.
find_program(ERLANGEN_PYTHON3 NAMES python3)
if(ERLANGEN_PYTHON3)
  add_test(NAME Viewer.NodeMaths
           COMMAND ${ERLANGEN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_viewer_tests.py node
                   --erlangen $<TARGET_FILE:erlangen_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/viewer)
  set_tests_properties(Viewer.NodeMaths PROPERTIES LABELS viewer SKIP_RETURN_CODE 77 TIMEOUT 120
                       ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
  add_test(NAME Viewer.Browser
           COMMAND ${ERLANGEN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_viewer_tests.py browser
                   --erlangen $<TARGET_FILE:erlangen_cli> --work ${CMAKE_CURRENT_BINARY_DIR}/viewer)
  set_tests_properties(Viewer.Browser PROPERTIES LABELS "viewer;browser" SKIP_RETURN_CODE 77 TIMEOUT 300
                       ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
endif()
