find_package(Qt6 REQUIRED COMPONENTS Widgets)
set(CMAKE_AUTOMOC ON)
add_library(kinema_editor STATIC
  main_window.cpp main_window.h
  document_model.cpp document_model.h
  view_transform.cpp view_transform.h
  channels.cpp channels.h
  selection.cpp selection.h
  curve_geometry.cpp curve_geometry.h
  curve_edits.cpp curve_edits.h
  curve_painter.cpp curve_painter.h
  curve_view.cpp curve_view.h
  curve_editor.cpp curve_editor.h
  repair_actions.cpp repair_actions.h
  problems_panel.cpp problems_panel.h
  outliner_edits.cpp outliner_edits.h
  scene_marks.cpp scene_marks.h
  outliner.cpp outliner_actions.cpp outliner.h
  keying_edits.cpp keying_edits.h
  add_track_dialog.cpp add_track_dialog.h
  keying.cpp keying.h
  number_field.cpp number_field.h
  properties_panel.cpp properties_panel.h)
target_link_libraries(kinema_editor PUBLIC Qt6::Widgets kinema_io PRIVATE nlohmann_json::nlohmann_json kinema_warnings)
add_executable(kinema main.cpp)
target_link_libraries(kinema PRIVATE kinema_editor kinema_warnings)
