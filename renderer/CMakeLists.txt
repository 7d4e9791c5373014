# renderer: GL only. No GLFW, no ImGui, no JSON: the shader program table, GPU
# meshes, passes, headless EGL and PNG out. The CPU side of meshes is geometry/'s.
# Animated WebP for turntables and clips (Debian libwebp-dev).
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebpmux libwebpdemux libwebp)
add_library(furlab_renderer STATIC
  camera.cpp
  egl_context.cpp
  shader_source.cpp
  shader_diagnostic.cpp
  shader_log.cpp
  shader_program.cpp
  shader_files.cpp
  render_target.cpp
  webp_animation.cpp
  screen_rect.cpp
  pass_timer.cpp
  uv_layout.cpp
  gpu_mesh.cpp
  block_layout.cpp
  uniform_blocks.cpp
  map_textures.cpp
  renderer.cpp
  renderer_programs.cpp
  renderer_noise.cpp
  renderer_silhouettes.cpp
  renderer_post.cpp
  renderer_maps.cpp
  renderer_environment.cpp
  renderer_shadow.cpp
  renderer_opacity.cpp
  renderer_ground.cpp
  renderer_skin.cpp
  renderer_march.cpp
  renderer_coats.cpp
)
target_include_directories(furlab_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(furlab_renderer PUBLIC furlab_assets furlab_geometry furlab_params furlab_io PkgConfig::EPOXY PkgConfig::EGL glm::glm
  PRIVATE PkgConfig::WEBP)
target_compile_definitions(furlab_renderer PRIVATE
  FURLAB_SOURCE_SHADER_DIR="${FURLAB_SOURCE_SHADER_DIR}"
  FURLAB_INSTALL_SHADER_DIR="${FURLAB_INSTALL_SHADER_DIR}")
