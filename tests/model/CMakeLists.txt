# Unit tests for model/, one executable per unit (tests/CMakeLists.txt defines kinema_test).
foreach(unit cow cow_vector curve tangents quat_curve rotation scene track clip evaluate edits history validate repair repair_driver diagnose
    blend_graph_edits ids import_clips playback playback_curve worker_pool reduce)
  kinema_test(${unit}_test SOURCES ${unit}_test.cpp LIBS kinema_model)
endforeach()

# Counts heap bytes with a replacement operator new (bench/alloc_counter.cpp), so it is an
# executable of its own: what a history entry costs (docs/PERFORMANCE.md "History entry cost").
kinema_test(history_memory_test SOURCES history_memory_test.cpp ${PROJECT_SOURCE_DIR}/bench/alloc_counter.cpp LIBS kinema_model)
# Random documents and edits for the property tests (random_edits.h).
target_sources(history_test PRIVATE random_edits.cpp)
# Never lose work: random edits, undo, redo and goTo at scale (docs/RELIABILITY.md).
kinema_test(edit_property_test SOURCES edit_property_test.cpp random_edits.cpp LIBS kinema_model)
