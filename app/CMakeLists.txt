# app: the furlab executable. cli/ is the command line (main, dispatch, the option
# parser, the headless commands); editor/ is the Editor window, the only GLFW code.
find_package(nlohmann_json REQUIRED)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
add_library(furlab_app STATIC
  cli/cli_args.cpp
  cli/headless.cpp
  cli/cmd_render.cpp
  cli/frame_export.cpp
  cli/cmd_bench.cpp
  cli/cmd_bench_reload.cpp
  cli/bench_sweep.cpp
  cli/cmd_params.cpp
  cli/cmd_preset.cpp
  cli/cmd_shaders.cpp
  cli/cmd_model.cpp
  cli/cmd_groom.cpp
  cli/dispatch.cpp
  editor/config_dir.cpp
  editor/editor.cpp
  editor/editor_groom.cpp
  editor/editor_groom_maps.cpp
  editor/editor_command.cpp
  editor/editor_input.cpp
  editor/editor_light.cpp
  editor/editor_motion.cpp
  editor/editor_timeline.cpp
  editor/editor_coats.cpp
  editor/editor_model.cpp
  editor/map_browser.cpp
  editor/editor_export.cpp
  editor/export_settings.cpp
  editor/editor_layout.cpp
  editor/editor_presets.cpp
  editor/editor_preset_list.cpp
  editor/editor_preview.cpp
  editor/editor_shaders.cpp
  editor/editor_session.cpp
  editor/editor_window.cpp
  editor/window_config.cpp
  editor/session_file.cpp
  editor/input_queue.cpp
  editor/preview_scale.cpp
)
target_link_libraries(furlab_app PUBLIC furlab_renderer furlab_live furlab_ui furlab_presets furlab_groom
  nlohmann_json::nlohmann_json PkgConfig::GLFW)

add_executable(furlab cli/main.cpp)
target_link_libraries(furlab PRIVATE furlab_app)
# Put the executable at build/furlab, where the Makefile and README say it is.
set_target_properties(furlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS furlab)
