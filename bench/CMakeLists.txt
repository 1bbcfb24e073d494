# kinema-bench: Google Benchmark programs for model/ and io/, one file per idea. The
# figures and the command that produced them are in docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)

# The synthetic data, shared by kinema-bench and kinema-gltf-fixture.
add_library(kinema_bench_fixtures STATIC fixtures.cpp gltf_fixture.cpp graph_fixture.cpp playback_workload.cpp)
target_link_libraries(kinema_bench_fixtures PUBLIC kinema_model kinema_io PRIVATE kinema_warnings)
target_include_directories(kinema_bench_fixtures PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(kinema-bench
  alloc_counter.cpp
  curve_sampling.cpp
  pose_evaluation.cpp
  bind_clip.cpp
  edit_undo.cpp
  gltf_io.cpp
  graph_bench.cpp
  playback.cpp)
target_link_libraries(kinema-bench PRIVATE kinema_bench_fixtures kinema_model kinema_graph kinema_io
  benchmark::benchmark benchmark::benchmark_main kinema_warnings)

# Subdivision (io/subdivide.h) of shared/assets meshes at levels 1..3.
target_sources(kinema-bench PRIVATE subdivide.cpp)
target_compile_definitions(kinema-bench PRIVATE KINEMA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# Writes the glTF throughput fixture for bench/gltf_side_by_side.sh (three.js parses it).
add_executable(kinema-gltf-fixture make_gltf_fixture.cpp)
target_link_libraries(kinema-gltf-fixture PRIVATE kinema_bench_fixtures kinema_warnings)

# The curve editor's paint and drag paths on a QImage offscreen (docs/PERFORMANCE.md).
# Its own executable: it needs Qt and a QGuiApplication before the benchmarks run, which
# kinema-bench's benchmark_main cannot give.
if(TARGET kinema_editor)
  add_executable(kinema-editor-bench curve_editor_bench.cpp graph_editor_bench.cpp viewport_pose_bench.cpp)
  target_link_libraries(kinema-editor-bench PRIVATE kinema_bench_fixtures kinema_editor
    benchmark::benchmark kinema_warnings)
  # The viewport's frame; needs a GL (xvfb-run, QT_QPA_PLATFORM=xcb): docs/PERFORMANCE.md.
  find_package(Qt6 REQUIRED COMPONENTS Test)
  add_executable(kinema-viewport-bench viewport_bench.cpp)
  target_link_libraries(kinema-viewport-bench PRIVATE kinema_bench_fixtures kinema_editor Qt6::Test benchmark::benchmark kinema_warnings)
  target_compile_definitions(kinema-viewport-bench PRIVATE KINEMA_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()
# Writes the blend-graph benchmark's clips for bench/graph_side_by_side.sh (three.js's mixer).
add_executable(kinema-graph-fixture make_graph_fixture.cpp)
target_link_libraries(kinema-graph-fixture PRIVATE kinema_bench_fixtures kinema_warnings)
# A fixed number of playback frames (naive, runtime, scrub, or the blend graphs), for callgrind's instruction
# counts of a frame (docs/PERFORMANCE.md, "Playback runtime").
add_executable(kinema-playback-frames playback_frames.cpp)
target_link_libraries(kinema-playback-frames PRIVATE kinema_bench_fixtures kinema_model kinema_graph kinema_warnings)
