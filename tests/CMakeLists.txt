find_package(GTest REQUIRED)
include(GoogleTest)

# Each test file mirrors a source file; all are linked into one runner to keep build time low.
add_executable(erlangen_tests
  app/cli_test.cpp
  generate/builtin_surface_test.cpp
  geometry/triangle_geometry_test.cpp
  mesh/halfedge_mesh_test.cpp
  mesh/surface_builder_test.cpp
  mesh/surgery_test.cpp
  test_support.cpp
  topology/mesh_report_test.cpp
  topology/shared_meshes_test.cpp
)
target_link_libraries(erlangen_tests PRIVATE erlangen GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(erlangen_tests PRIVATE
  ERLANGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ERLANGEN_SHARED_MESH_DIR="${CMAKE_SOURCE_DIR}/../shared/data/meshes"
  ERLANGEN_CLI="$<TARGET_FILE:erlangen_cli>")
gtest_discover_tests(erlangen_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The canonical basis tests alone, linkable while the IO module (read_mesh) is not merged into
# this branch; once src/io/read_mesh.cpp exists the shared-mesh tests use the real reader.
# TODO(main session): move topology/canonical_basis_test.cpp into erlangen_tests after the merge.
if(EXISTS ${CMAKE_SOURCE_DIR}/src/io/read_mesh.cpp)
  set(ERLANGEN_HAVE_READ_MESH 1)
else()
  set(ERLANGEN_HAVE_READ_MESH 0)
endif()
add_executable(erlangen_basis_tests topology/canonical_basis_test.cpp test_support.cpp)
target_link_libraries(erlangen_basis_tests PRIVATE erlangen GTest::gtest_main)
target_compile_definitions(erlangen_basis_tests PRIVATE
  ERLANGEN_HAVE_READ_MESH=${ERLANGEN_HAVE_READ_MESH}
  ERLANGEN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ERLANGEN_SHARED_MESH_DIR="${CMAKE_SOURCE_DIR}/../shared/data/meshes"
  ERLANGEN_CLI="${CMAKE_BINARY_DIR}/erlangen")
gtest_discover_tests(erlangen_basis_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
