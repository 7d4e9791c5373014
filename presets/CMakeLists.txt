# presets: the preset format (load, validate, migrate, save atomically) and the preset
# library (the shipped and the user's folders, their listing). No GL, no ImGui.
find_package(nlohmann_json REQUIRED)
add_library(furlab_presets STATIC preset_document.cpp preset_read.cpp preset_fields.cpp preset_write.cpp preset_schema.cpp
  preset_paths.cpp preset_library.cpp)
target_compile_definitions(furlab_presets PRIVATE
  FURLAB_SOURCE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets/library"
  FURLAB_INSTALL_PRESET_DIR="${CMAKE_INSTALL_FULL_DATADIR}/furlab/presets")
target_link_libraries(furlab_presets PUBLIC furlab_params furlab_io nlohmann_json::nlohmann_json)
