# ui: Dear ImGui panels. No GL calls, no GLFW (see each file's header).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(furlab_ui STATIC
  edit_history.cpp
  param_panel.cpp
  property_grid.cpp
  param_menu.cpp
  param_widget.cpp
  number_field.cpp
  coat_compare.cpp
  coat_tabs.cpp
  stats_panel.cpp
  preset_panel.cpp
  shader_editor_panel.cpp
  quit_dialog.cpp
  view_area.cpp
  window_fit.cpp
  param_search.cpp
  window_keep.cpp
  restore_dialog.cpp
  shortcuts.cpp
  help_overlay.cpp
  motion_panel.cpp
  timeline.cpp
  file_browser.cpp
  export_dialog.cpp
  groom_panel.cpp
)
target_link_libraries(furlab_ui PUBLIC furlab_params furlab_live furlab_groom PkgConfig::IMGUI)
