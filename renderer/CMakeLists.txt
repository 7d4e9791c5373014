# renderer: GL only. No GLFW, no ImGui, no JSON: meshes, the shader program table,
# passes, headless EGL and PNG out.
# Animated WebP for turntables and clips (Debian libwebp-dev).
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebpmux libwebpdemux libwebp)
add_library(furlab_renderer STATIC
  mesh.cpp
  mesh_import.cpp
  mesh_formats.cpp
  model_folder_io.cpp
  mesh_wire.cpp
  mesh_worker.cpp
  mesh_worker_main.cpp
  mesh_prep.cpp
  noise.cpp
  sphere.cpp
  teapot.cpp
  teapot_patches.cpp
  teapot_uv.cpp
  teapot_frame.cpp
  teapot_data.cpp
  camera.cpp
  orientation.cpp
  egl_context.cpp
  shader_source.cpp
  shader_diagnostic.cpp
  shader_log.cpp
  shader_program.cpp
  shader_files.cpp
  render_target.cpp
  image_io.cpp
  webp_animation.cpp
  front_faces.cpp
  screen_rect.cpp
  silhouette_edges.cpp
  pass_timer.cpp
  uv_layout.cpp
  uv_seams.cpp
  coverage.cpp
  gpu_mesh.cpp
  param_uniforms.cpp
  map_textures.cpp
  fur_dynamics.cpp
  renderer.cpp
  renderer_programs.cpp
  renderer_noise.cpp
  renderer_silhouettes.cpp
  renderer_post.cpp
  renderer_maps.cpp
  renderer_march.cpp
  renderer_coats.cpp
)
target_include_directories(furlab_renderer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(furlab_renderer PUBLIC furlab_params furlab_io PkgConfig::EPOXY PkgConfig::EGL glm::glm PRIVATE PkgConfig::STB PkgConfig::WEBP PkgConfig::ASSIMP)
target_compile_definitions(furlab_renderer PRIVATE
  FURLAB_SOURCE_SHADER_DIR="${FURLAB_SOURCE_SHADER_DIR}"
  FURLAB_INSTALL_SHADER_DIR="${FURLAB_INSTALL_SHADER_DIR}")
