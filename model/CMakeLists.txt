# model/: the document, curves, tracks, clips, rotation math, evaluation, edits and undo.
# GLM only: no Qt, so every model test runs without a display.
add_library(kinema_model STATIC
  blend_graph.cpp blend_graph_edits.cpp clip.cpp curve.cpp document.cpp edits.cpp evaluate.cpp history.cpp ids.cpp import_clips.cpp
  quat_curve.cpp rotation.cpp rotation_fit.cpp scene.cpp diagnose.cpp repair.cpp repair_convert.cpp repair_plan.cpp
  repair_util.cpp tangents.cpp track.cpp validate.cpp)
# World matrices of a posed scene (the viewport, docs/VIEWPORT.md).
target_sources(kinema_model PRIVATE world_transform.cpp)
target_include_directories(kinema_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_model PUBLIC glm::glm PRIVATE kinema_warnings)
