find_package(benchmark REQUIRED)

add_executable(bench_io bench_io.cpp)
target_link_libraries(bench_io PRIVATE erlangen erlangen_generate benchmark::benchmark)
target_compile_options(bench_io PRIVATE ${ERLANGEN_WARNINGS})
target_compile_definitions(bench_io PRIVATE
  ERLANGEN_BENCH_DEFAULT_MESH="${PROJECT_SOURCE_DIR}/../shared/data/meshes/feline_900k.ply")

add_executable(bench_flow bench_flow.cpp)
target_link_libraries(bench_flow PRIVATE erlangen erlangen_generate benchmark::benchmark)
target_compile_options(bench_flow PRIVATE ${ERLANGEN_WARNINGS})

add_executable(bench_basis bench_basis.cpp)
target_link_libraries(bench_basis PRIVATE erlangen erlangen_generate benchmark::benchmark)
target_compile_options(bench_basis PRIVATE ${ERLANGEN_WARNINGS})
target_compile_definitions(bench_basis PRIVATE
  ERLANGEN_BENCH_SHARED_MESHES="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# The whole structure job against one factorization (bench/structure_table.sh runs it per input).
add_executable(bench_structure bench_structure.cpp)
target_link_libraries(bench_structure PRIVATE erlangen erlangen_generate erlangen_render)
target_compile_options(bench_structure PRIVATE ${ERLANGEN_WARNINGS})
