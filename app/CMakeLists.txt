# app: the furlab executable: the editor window (GLFW) and the headless commands.
find_package(nlohmann_json REQUIRED)
add_library(furlab_cli STATIC
  cli_args.cpp
  headless.cpp
  cmd_render.cpp
  cmd_bench.cpp
  cmd_bench_reload.cpp
  cmd_params.cpp
  cmd_preset.cpp
  cmd_shaders.cpp
  dispatch.cpp
  config_dir.cpp
  editor.cpp
  shader_watch.cpp
  shader_validate.cpp
  shader_reload.cpp
  shader_documents.cpp
  input_queue.cpp
  shader_snapshot.cpp
  preview_scale.cpp
)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# glslang needs Threads::Threads defined before it is found (Debian 12's package).
find_package(Threads REQUIRED)
find_package(glslang REQUIRED)
# Debian builds glslang without RTTI, so UBSan's vptr check (which needs its typeinfo)
# cannot be used on the file that calls it.
set_source_files_properties(shader_validate.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
target_compile_definitions(furlab_cli PRIVATE
  FURLAB_SOURCE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets/library"
  FURLAB_INSTALL_PRESET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/furlab/presets")
target_link_libraries(furlab_cli PUBLIC furlab_renderer furlab_ui furlab_presets nlohmann_json::nlohmann_json PkgConfig::GLFW
  glslang::glslang glslang::glslang-default-resource-limits)

add_executable(furlab main.cpp)
target_link_libraries(furlab PRIVATE furlab_cli)
# Put the executable at build/furlab, where the Makefile and README say it is.
set_target_properties(furlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS furlab)
