# live: live shader editing as a library: the folder watch (inotify), the documents
# the in-app editor shows, glslang validation, last good snapshots and the reload.
# No ImGui, no GLFW; the editor and `bench --reload` are its clients.
find_package(Threads REQUIRED)  # glslang needs Threads::Threads first (Debian 12)
find_package(glslang REQUIRED)
add_library(furlab_live STATIC
  shader_watch.cpp
  shader_documents.cpp
  shader_validate.cpp
  shader_reload.cpp
  shader_snapshot.cpp
  shader_folders.cpp
)
# Debian builds glslang without RTTI, so UBSan's vptr check (which needs its typeinfo)
# cannot be used on the file that calls it.
set_source_files_properties(shader_validate.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
target_link_libraries(furlab_live PUBLIC furlab_renderer furlab_params furlab_io
  PRIVATE glslang::glslang glslang::glslang-default-resource-limits)
