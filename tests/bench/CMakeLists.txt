# Benchmark programs (docs/performance.md): programs that print numbers, not tests.
#   vecsym_bench        times `vecsym detect` on drawings, generated scenes, a seeded openclipart
#                       sample and star polygons, prints the tables
#   vecsym_bench_scene  writes a generated scene of N elements or a star polygon {N/k} (also handy
#                       for profiling)
# The test scene generator is compiled in directly (vecsym_test_main would pull Catch2's main).
add_executable(vecsym_bench_scene
  scene_main.cpp
  generated_scene.cpp
  scene_layout.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/scenes.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/star_polygon.cpp)
target_include_directories(vecsym_bench_scene PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vecsym_bench_scene PRIVATE vecsym_core)
vecsym_warnings(vecsym_bench_scene)

add_executable(vecsym_bench
  bench_main.cpp
  machine.cpp
  measure.cpp
  process.cpp
  real_series.cpp
  scene_layout.cpp
  stage_table.cpp
  star_series.cpp
  stats.cpp
  table.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/star_polygon.cpp)
target_include_directories(vecsym_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(vecsym_bench PRIVATE vecsym_core CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(vecsym_bench PRIVATE
  VECSYM_BENCH_EXE="$<TARGET_FILE:vecsym>"
  VECSYM_BENCH_SCENE_EXE="$<TARGET_FILE:vecsym_bench_scene>"
  VECSYM_BENCH_INKEX_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/inkex_noop.py")
add_dependencies(vecsym_bench vecsym vecsym_bench_scene)
vecsym_warnings(vecsym_bench)
