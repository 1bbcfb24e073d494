# graph/: blend graphs (clip, crossfade, additive, mask, time-scale nodes). Filled in by the
# blend-graph issue; for now the library carries the pose-mixing primitives it builds on.
add_library(kinema_graph STATIC validate_graph.cpp evaluate_graph.cpp evaluate_fused.cpp mix_slerp.cpp mix_batch.cpp bake.cpp recipe.cpp trace.cpp branch.cpp)
target_include_directories(kinema_graph PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_graph PUBLIC kinema_model PRIVATE kinema_warnings)
# mix_batch.cpp's AVX-512 loop has fused multiply-adds at hand (AVX-512F carries them), and
# a fused multiply-add rounds once where the other widths round twice: no contraction, so
# that every width gives the same bits (tests/graph/mix_batch_test.cpp fails otherwise).
set_source_files_properties(mix_batch.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
