# Unit tests for model/, one executable per unit (tests/CMakeLists.txt defines kinema_test).
foreach(unit cow curve tangents quat_curve rotation scene track clip evaluate edits history validate repair repair_driver diagnose
    blend_graph_edits ids import_clips playback worker_pool reduce)
  kinema_test(${unit}_test SOURCES ${unit}_test.cpp LIBS kinema_model)
endforeach()
