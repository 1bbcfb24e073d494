# graph/: blend graphs (clip, crossfade, additive, mask, time-scale nodes). Filled in by the
# blend-graph issue; for now the library carries the pose-mixing primitives it builds on.
add_library(kinema_graph STATIC validate_graph.cpp evaluate_graph.cpp evaluate_fused.cpp mix_slerp.cpp mix_batch.cpp bake.cpp recipe.cpp trace.cpp branch.cpp)
target_include_directories(kinema_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_graph PUBLIC kinema_model PRIVATE kinema_warnings)
