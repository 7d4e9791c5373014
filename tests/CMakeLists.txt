# tests: unit/ needs no GL; gl/ renders through the headless EGL context; window/ runs
# the editor in a real window under Xvfb, driven with xdotool.
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(furlab_tests
  import_worker_setup.cpp
  unit/atomic_file_test.cpp
  unit/file_read_test.cpp
  unit/file_browser_test.cpp
  unit/fur_params_test.cpp
  unit/color_space_test.cpp
  unit/coats_test.cpp
  unit/look_revision_test.cpp
  unit/field_visit_test.cpp
  unit/param_parse_test.cpp
  unit/mesh_test.cpp
  unit/mesh_import_test.cpp
  unit/mesh_hostile_test.cpp
  unit/skeleton_test.cpp
  unit/uv_layout_test.cpp
  unit/uv_seams_test.cpp
  unit/mesh_fbx_test.cpp
  unit/shader_source_test.cpp
  unit/shader_include_test.cpp
  unit/cli_shaders_test.cpp
  unit/frame_export_test.cpp
  unit/export_settings_test.cpp
  unit/module_rules_test.cpp
  unit/shader_log_test.cpp
  unit/shader_diagnostics_test.cpp
  unit/cli_test.cpp
  unit/cli_options_test.cpp
  unit/readme_test.cpp
  unit/docs_commands_test.cpp
  unit/front_faces_test.cpp
  unit/screen_rect_test.cpp
  unit/view_area_test.cpp
  unit/window_fit_test.cpp
  unit/preview_scale_test.cpp
  unit/noise_test.cpp
  unit/strand_length_test.cpp
  unit/ui_test.cpp
  unit/number_field_test.cpp
  unit/groom_test.cpp
  unit/groom_document_test.cpp
  unit/preset_test.cpp
  unit/preset_paths_test.cpp
  unit/preset_hostile_test.cpp
  unit/shader_watch_test.cpp
  unit/shader_params_test.cpp
  unit/shader_documents_test.cpp
  unit/input_queue_test.cpp
  unit/shader_editor_ui_test.cpp
  unit/shader_snapshot_test.cpp
  unit/session_file_test.cpp
  unit/printable_test.cpp
  unit/preset_library_test.cpp
  unit/window_config_test.cpp
  unit/shortcuts_test.cpp
  unit/camera_test.cpp
  unit/orientation_test.cpp
  unit/param_search_test.cpp
  unit/shader_folders_test.cpp
  unit/fur_dynamics_test.cpp
)
target_link_libraries(furlab_tests PRIVATE furlab_app GTest::gtest_main PkgConfig::ASSIMP)

add_executable(furlab_gltests
  import_worker_setup.cpp
  gl/gl_environment.cpp
  gl/fur_function_gltest.cpp
  gl/render_gltest.cpp
  gl/coats_gltest.cpp
  gl/blocks_gltest.cpp
  gl/shader_build_gltest.cpp
  gl/cli_render_gltest.cpp
  gl/cli_animation_gltest.cpp
  gl/antialias_gltest.cpp
  gl/strands_gltest.cpp
  gl/look_gltest.cpp
  gl/passes_gltest.cpp
  gl/model_gltest.cpp
  gl/maps_gltest.cpp
  gl/library_gltest.cpp
  gl/lighting_gltest.cpp
  gl/scene_gltest.cpp
  gl/reload_gltest.cpp
  gl/export_gltest.cpp
  gl/bench_sweep_gltest.cpp
  gl/export_share_gltest.cpp
  gl/motion_gltest.cpp
  gl/march_gltest.cpp
  gl/comb_gltest.cpp
  gl/groom_gltest.cpp
  gl/painted_map_gltest.cpp
  gl/color_gltest.cpp
  gl/rig_gltest.cpp
  gl/skin_gltest.cpp
  gl/environment_gltest.cpp
  gl/shadow_gltest.cpp
  gl/self_shadow_gltest.cpp
)
target_link_libraries(furlab_gltests PRIVATE furlab_app GTest::gtest)

# The editor in a real window under Xvfb (installed by scripts/install-deps).
add_executable(furlab_window_tests window/editor_window_test.cpp window/editor_ux_window_test.cpp
  window/editor_help_window_test.cpp window/motion_window_test.cpp window/timeline_window_test.cpp window/model_window_test.cpp
  window/export_window_test.cpp window/hostile_window_test.cpp window/untrusted_files_window_test.cpp
  window/scene_window_test.cpp window/shader_folder_window_test.cpp
  window/maps_window_test.cpp window/coats_window_test.cpp window/property_grid_window_test.cpp
  window/groom_window_test.cpp)
target_link_libraries(furlab_window_tests PRIVATE furlab_renderer GTest::gtest_main)
# The test-only drag source that drops a file on the editor's window (X11 XDND).
find_package(X11 REQUIRED)
add_executable(furlab_xdnd_drop window/xdnd_drop.cpp)
target_link_libraries(furlab_xdnd_drop PRIVATE X11::X11)
add_dependencies(furlab_window_tests furlab furlab_xdnd_drop)
# The unit and GL tests import meshes through furlab itself, the import worker.
add_dependencies(furlab_tests furlab)
add_dependencies(furlab_gltests furlab)
target_compile_definitions(furlab_window_tests PRIVATE FURLAB_TEST_XDND_DROP="$<TARGET_FILE:furlab_xdnd_drop>")

foreach(t furlab_tests furlab_gltests furlab_window_tests)
  target_compile_definitions(${t} PRIVATE
    FURLAB_TEST_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
    FURLAB_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FURLAB_TEST_BINARY="$<TARGET_FILE:furlab>")
endforeach()

# Leaks inside Mesa's llvmpipe and LLVM are not ours to fix; the suppressions name them.
# use_registers=0: LeakSanitizer's tracer crashes (SIGSEGV, "LeakSanitizer has
# encountered a fatal error") reading the registers of llvmpipe's raster threads at
# exit after ShaderReload.AnnotatedUniformsAppear... (reproduced alone, every time);
# the threads' stacks and TLS are still scanned, so a leak is still found.
set(test_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0:use_registers=0")
gtest_discover_tests(furlab_tests PROPERTIES ENVIRONMENT "${test_env}" DISCOVERY_TIMEOUT 60)
if(FURLAB_SANITIZE)
  # Under ctest LeakSanitizer's tracer crashes now and then at exit in a process that
  # ran Mesa ("Tracer caught signal 11 ... LeakSanitizer has encountered a fatal
  # error"), after the test itself has passed: seen after three different GL tests
  # (ShaderReload.AnnotatedUniformsAppear..., Noise.InShaderMatchesTexture, and
  # CliBench.ReloadLatencyIsSplitIntoItsParts on 2026-12-16), also with
  # LP_NUM_THREADS=0 (no raster threads) and with use_registers=0. Listing the tests
  # one by one did not hold, and a crash at random blocks CI as a failure does. So the
  # GL tests run under ASan and UBSan with the leak check off; the unit tests, the
  # window tests' own processes and the CPU benchmark keep it (the editor the window
  # tests start has it off for Mesa's GLX driver: editor_session.hpp).
  # (ENVIRONMENT_MODIFICATION: a second variable in ENVIRONMENT's list is dropped by
  # gtest_discover_tests, which splits the list.)
  gtest_discover_tests(furlab_gltests PROPERTIES ENVIRONMENT "${test_env}"
    ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=set:detect_leaks=0" DISCOVERY_TIMEOUT 60)
else()
  gtest_discover_tests(furlab_gltests PROPERTIES ENVIRONMENT "${test_env}" DISCOVERY_TIMEOUT 60)
endif()
# Labelled `window`, so the whole binary runs under load with `ctest -L window`.
gtest_discover_tests(furlab_window_tests PROPERTIES ENVIRONMENT "${test_env}" LABELS window DISCOVERY_TIMEOUT 60)

# CPU benchmarks (Google Benchmark). ctest runs them once, briefly, so they keep
# building and running; their figures come from running the binary by hand.
find_package(benchmark REQUIRED)
# Generated meshes on disk (pictures, timing a 1M-triangle model by hand).
add_executable(furlab_make_mesh make_mesh.cpp)
target_include_directories(furlab_make_mesh PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(furlab_make_mesh PRIVATE glm::glm)

add_executable(furlab_cpu_bench cpu_bench.cpp)
target_link_libraries(furlab_cpu_bench PRIVATE furlab_renderer furlab_groom benchmark::benchmark)
add_test(NAME cpu_bench_runs COMMAND furlab_cpu_bench --benchmark_min_time=0.01)
# The import worker's overhead against importing in-process (tests/import_bench.cpp).
add_executable(furlab_import_bench import_bench.cpp import_worker_setup.cpp)
target_include_directories(furlab_import_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(furlab_import_bench PRIVATE furlab_renderer benchmark::benchmark)
target_compile_definitions(furlab_import_bench PRIVATE FURLAB_TEST_BINARY="$<TARGET_FILE:furlab>")
add_dependencies(furlab_import_bench furlab)
add_test(NAME import_bench_runs COMMAND furlab_import_bench --benchmark_min_time=0.01)
set_tests_properties(import_bench_runs PROPERTIES ENVIRONMENT "${test_env}")
set_tests_properties(cpu_bench_runs PROPERTIES ENVIRONMENT "${test_env}")
