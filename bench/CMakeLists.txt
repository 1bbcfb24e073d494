# kinema-bench: Google Benchmark programs for model/, one file per idea. The figures and
# the command that produced them are in docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)

add_executable(kinema-bench
  alloc_counter.cpp
  fixtures.cpp
  curve_sampling.cpp
  pose_evaluation.cpp
  bind_clip.cpp
  edit_undo.cpp)
target_link_libraries(kinema-bench PRIVATE kinema_model benchmark::benchmark benchmark::benchmark_main
  kinema_warnings)
target_include_directories(kinema-bench PRIVATE ${PROJECT_SOURCE_DIR})
