kinema_test(kinema_file_test SOURCES kinema_file_test.cpp LIBS kinema_io)
# The .kinema reader's JSON reader (io/detail/json_sax.h) against nlohmann's.
kinema_test(json_sax_test SOURCES json_sax_test.cpp LIBS kinema_io)
kinema_test(kinema_graphs_test SOURCES kinema_graphs_test.cpp LIBS kinema_io)
kinema_test(atomic_file_test SOURCES atomic_file_test.cpp LIBS kinema_io)
# Never lose work: saves killed with SIGKILL at random moments (docs/RELIABILITY.md).
kinema_test(save_kill_test SOURCES save_kill_test.cpp LIBS kinema_io)

# The validator's test files through import, with AddressSanitizer and UBSan: model/ and
# io/ are compiled again with the sanitizers into this one executable.
find_package(TinyGLTF CONFIG REQUIRED)
set(kinema_sanitize -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
set(kinema_sanitized_sources)
foreach(lib kinema_model kinema_graph kinema_io)
  get_target_property(srcs ${lib} SOURCES)
  get_target_property(dir ${lib} SOURCE_DIR)
  foreach(s ${srcs})
    if(IS_ABSOLUTE ${s})
      list(APPEND kinema_sanitized_sources ${s})  # generated (io/preview_page.cpp)
    else()
      list(APPEND kinema_sanitized_sources ${dir}/${s})
    endif()
  endforeach()
endforeach()
kinema_test(gltf_bad_input_test WHOLE SOURCES gltf_bad_input_test.cpp ${kinema_sanitized_sources}
  LIBS glm::glm nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF)
# GCC 12 reports false maybe-uninitialized warnings in std::regex under ASan.
target_compile_options(gltf_bad_input_test PRIVATE ${kinema_sanitize} -Wno-maybe-uninitialized)
target_link_options(gltf_bad_input_test PRIVATE ${kinema_sanitize})
target_link_libraries(gltf_bad_input_test PRIVATE ${KINEMA_OSD_CPU})  # io/subdivide.cpp
# io/preview_site.cpp's definition is a source property of io/'s directory only.
target_compile_definitions(gltf_bad_input_test PRIVATE
  KINEMA_DEFAULT_THREE_DIR="${PROJECT_SOURCE_DIR}/tests/conformance/node_modules/three")
kinema_test(gltf_uri_test SOURCES gltf_uri_test.cpp LIBS kinema_io)
# Export details the import-export fixed-point test found (docs/RELIABILITY.md).
kinema_test(gltf_export_test SOURCES gltf_export_test.cpp LIBS kinema_io)
# three.js JSON and BVH import (docs/IMPORT.md): hand-computed slopes and keys, bad input.
kinema_test(three_json_import_test SOURCES three_json_import_test.cpp LIBS kinema_io)
kinema_test(bvh_import_test SOURCES bvh_import_test.cpp LIBS kinema_io)
# Names that are not UTF-8 (a BVH joint's, a file's) as three.js's TextDecoder reads them.
kinema_test(utf8_test SOURCES utf8_test.cpp LIBS kinema_io)
# What the viewport draws of a glTF (io/render_asset.h).
kinema_test(render_asset_test SOURCES render_asset_test.cpp LIBS kinema_io TinyGLTF::TinyGLTF)
# Inputs made to be bad: depth, size, counts, data: URIs, GLB chunks (docs/IMPORT.md, "Limits").
kinema_test(input_limits_test SOURCES input_limits_test.cpp LIBS kinema_io)
kinema_test(numbers_test SOURCES numbers_test.cpp LIBS kinema_io)
# Inputs the fuzzers found (fuzz/regressions, docs/FUZZING.md), under the same sanitizers.
target_sources(gltf_bad_input_test PRIVATE fuzz_regression_test.cpp)
# .kinema versions 1-4: hand-written files in tests/data/kinema, format 4's key columns.
kinema_test(kinema_format_test SOURCES kinema_format_test.cpp LIBS kinema_io)
# Subdivision with OpenSubdiv (io/subdivide.h): hand-countable faces and vertices, limits.
kinema_test(subdivide_test SOURCES subdivide_test.cpp LIBS kinema_io)
kinema_test(subdivision_mark_test SOURCES subdivision_mark_test.cpp LIBS kinema_io nlohmann_json::nlohmann_json)
# The structural rules of glTF (io/detail/gltf_check.h), each against the spec's schema.
kinema_test(gltf_check_test SOURCES gltf_check_test.cpp LIBS kinema_io nlohmann_json::nlohmann_json)
# Accessors read in place (io/detail/gltf_accessor.h), against hand-written bytes; and the
# import's large-file paths (threads, BIN in place) against its plain path on every asset.
kinema_test(gltf_accessor_test SOURCES gltf_accessor_test.cpp LIBS kinema_io TinyGLTF::TinyGLTF)
kinema_test(gltf_import_paths_test WHOLE SOURCES gltf_import_paths_test.cpp LIBS kinema_io)
