# presets: the preset format: load, validate, migrate, save atomically. No GL, no ImGui.
find_package(nlohmann_json REQUIRED)
add_library(furlab_presets STATIC preset_document.cpp preset_read.cpp preset_write.cpp preset_schema.cpp)
target_link_libraries(furlab_presets PUBLIC furlab_params furlab_io nlohmann_json::nlohmann_json)
