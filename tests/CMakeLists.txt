# tests: *_test.cpp need no GL; *_gltest.cpp render through the headless EGL context.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(furlab_tests
  fur_params_test.cpp
  param_parse_test.cpp
  mesh_test.cpp
  shader_source_test.cpp
  shader_log_test.cpp
  cli_test.cpp
  readme_test.cpp
  front_faces_test.cpp
  screen_rect_test.cpp
  view_area_test.cpp
  preview_scale_test.cpp
  noise_test.cpp
  ui_test.cpp
  preset_test.cpp
  shader_watch_test.cpp
  shader_params_test.cpp
  shader_documents_test.cpp
  input_queue_test.cpp
  shader_editor_ui_test.cpp
  shader_snapshot_test.cpp
)
target_link_libraries(furlab_tests PRIVATE furlab_cli GTest::gtest_main)

add_executable(furlab_gltests
  gl_environment.cpp
  fur_function_gltest.cpp
  render_gltest.cpp
  shader_build_gltest.cpp
  cli_render_gltest.cpp
  antialias_gltest.cpp
  look_gltest.cpp
  library_gltest.cpp
  reload_gltest.cpp
)
target_link_libraries(furlab_gltests PRIVATE furlab_cli GTest::gtest)

# The editor in a real window under Xvfb (installed by scripts/install-deps).
add_executable(furlab_editor_tests editor_smoke_test.cpp)
target_link_libraries(furlab_editor_tests PRIVATE furlab_renderer GTest::gtest_main)
add_dependencies(furlab_editor_tests furlab)

foreach(t furlab_tests furlab_gltests furlab_editor_tests)
  target_compile_definitions(${t} PRIVATE
    FURLAB_TEST_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
    FURLAB_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FURLAB_TEST_BINARY="$<TARGET_FILE:furlab>")
endforeach()

# Leaks inside Mesa's llvmpipe and LLVM are not ours to fix; the suppressions name them.
set(test_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
gtest_discover_tests(furlab_tests PROPERTIES ENVIRONMENT "${test_env}" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(furlab_gltests PROPERTIES ENVIRONMENT "${test_env}" DISCOVERY_TIMEOUT 60)
gtest_discover_tests(furlab_editor_tests PROPERTIES ENVIRONMENT "${test_env}" DISCOVERY_TIMEOUT 60)

# CPU benchmarks (Google Benchmark). ctest runs them once, briefly, so they keep
# building and running; their figures come from running the binary by hand.
find_package(benchmark REQUIRED)
add_executable(furlab_cpu_bench cpu_bench.cpp)
target_link_libraries(furlab_cpu_bench PRIVATE furlab_renderer benchmark::benchmark)
add_test(NAME cpu_bench_runs COMMAND furlab_cpu_bench --benchmark_min_time=0.01)
set_tests_properties(cpu_bench_runs PROPERTIES ENVIRONMENT "${test_env}")
