# params: the field table (FurParams and its fields), parsing values from text, and
# the parameters a shader declares. No GL, no JSON, no UI.
add_library(furlab_params STATIC
  fur_params.cpp
  field_names.cpp
  coats.cpp
  variants.cpp
  setting_text.cpp
  look_revision.cpp
  strand_grid.cpp
  number_format.cpp
  param_parse.cpp
  shader_params.cpp
  color_space.cpp
)
target_include_directories(furlab_params PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(furlab_params PUBLIC glm::glm)
