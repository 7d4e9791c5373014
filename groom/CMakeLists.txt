# groom: the grooming brushes on the look's maps, GL-free: where each texel lies on the
# model, the brushes as functions on the maps, and strokes as data (a strokes file).
add_library(furlab_groom STATIC
  texel_surface.cpp
  brush.cpp
  strokes.cpp
  fill.cpp
  groom_files.cpp
  groom_document.cpp
)
find_package(nlohmann_json REQUIRED)
target_link_libraries(furlab_groom PUBLIC furlab_geometry furlab_assets furlab_params PRIVATE nlohmann_json::nlohmann_json)
