find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
set(CMAKE_AUTOMOC ON)
add_library(kinema_editor STATIC
  main_window.cpp main_window.h
  document_model.cpp document_model.h
  main_window_files.cpp
  recovery.cpp recovery.h
  background_job.cpp background_job.h
  export_job.cpp export_job.h
  export_dialog.cpp export_dialog.h
  shortcuts.cpp shortcuts.h
  settings.cpp settings.h
  settings_dialog.cpp settings_dialog.h
  view_transform.cpp view_transform.h
  view_actions.cpp view_actions.h
  channels.cpp channels.h
  selection.cpp selection.h
  curve_geometry.cpp curve_geometry.h
  curve_edits.cpp curve_edits.h
  curve_painter.cpp curve_painter.h
  curve_forms.cpp curve_forms.h
  curve_view.cpp curve_view.h
  curve_editor.cpp curve_editor.h
  graph_output_preview.cpp graph_output_preview.h sampled_curve.h
  dope_rows.cpp dope_rows.h
  dope_edits.cpp dope_edits.h
  dope_painter.cpp dope_painter.h
  dope_sheet.cpp dope_sheet_commands.cpp dope_sheet.h
  repair_actions.cpp repair_actions.h
  problems_panel.cpp problems_panel.h
  transport.cpp transport.h
  timeline_content.cpp timeline_content.h
  timeline_bar.cpp timeline_bar.h
  timeline.cpp timeline.h
  history_panel.cpp history_panel.h
  outliner_edits.cpp outliner_edits.h
  scene_marks.cpp scene_marks.h
  outliner.cpp outliner_actions.cpp outliner.h
  keying_edits.cpp keying_edits.h
  add_track_dialog.cpp add_track_dialog.h
  keying.cpp keying.h
  reduce_dialog.cpp reduce_dialog.h
  number_field.cpp number_field.h
  graph_node_properties.cpp graph_node_properties.h
  mask_editor.cpp mask_editor.h
  graph_layout.cpp graph_layout.h
  graph_items.cpp graph_items.h
  graph_overlay.cpp graph_overlay.h
  graph_bake.cpp graph_bake.h
  graph_clipboard.cpp graph_clipboard.h
  graph_minimap.cpp graph_minimap.h
  graph_view.cpp graph_view_add.cpp graph_view_edit.cpp graph_view_frames.cpp graph_view_controls.cpp graph_view.h
  graph_frames.cpp graph_frames.h
  shown_pose.cpp shown_pose.h
  properties_panel.cpp properties_panel.h)
# The 3D viewport (docs/VIEWPORT.md).
target_sources(kinema_editor PRIVATE viewport.cpp viewport_input.cpp viewport.h viewport_camera.cpp viewport_camera.h
  viewport_shaders.cpp viewport_shaders.h viewport_pose.cpp viewport_pose.h viewport_lines.cpp viewport_lines.h
  viewport_frame.cpp viewport_frame.h viewport_gpu.cpp viewport_gpu.h viewport_gizmo.cpp viewport_gizmo.h
  viewport_paths.cpp viewport_paths.h
  pose_edits.cpp pose_edits.h)
# View > Preview in three.js (docs/PREVIEW.md): io/preview_site.h's server in process.
target_sources(kinema_editor PRIVATE three_preview.cpp three_preview.h)
# The orientation trail of the selected rotation track (docs/VIEWPORT.md).
target_sources(kinema_editor PRIVATE orientation_trail.cpp orientation_trail.h)
target_link_libraries(kinema_editor PUBLIC Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets kinema_io PRIVATE nlohmann_json::nlohmann_json kinema_warnings)
# Help > User Guide opens the guide of the tree the editor was built from.
target_compile_definitions(kinema_editor PRIVATE KINEMA_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
add_executable(kinema main.cpp)
target_link_libraries(kinema PRIVATE kinema_editor kinema_warnings)
# The Properties panel's Subdivision section (docs/VIEWPORT.md, "Subdivision").
target_sources(kinema_editor PRIVATE subdivision_properties.cpp subdivision_properties.h)
