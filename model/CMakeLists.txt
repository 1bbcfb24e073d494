# model/: the document, curves, tracks, clips, rotation math, evaluation, edits and undo.
# GLM only: no Qt, so every model test runs without a display.
add_library(kinema_model STATIC
  blend_graph.cpp blend_graph_edits.cpp clip.cpp curve.cpp document.cpp edits.cpp evaluate.cpp history.cpp ids.cpp import_clips.cpp
  playback_build.cpp playback_sample.cpp playback_curve.cpp quat_curve.cpp rotation.cpp rotation_fit.cpp scene.cpp diagnose.cpp repair.cpp repair_convert.cpp repair_plan.cpp repair_driver.cpp
  repair_util.cpp tangents.cpp track.cpp validate.cpp worker_pool.cpp reduce.cpp detail/reduce_fit.cpp)
# World matrices of a posed scene (the viewport, docs/VIEWPORT.md).
target_sources(kinema_model PRIVATE world_transform.cpp)
target_include_directories(kinema_model PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(kinema_model PUBLIC glm::glm Threads::Threads PRIVATE kinema_warnings)
# The playback runtime: its per-channel loops unrolled and inlined (-O3).
set_source_files_properties(playback_sample.cpp PROPERTIES COMPILE_OPTIONS "-O3")
