# io/: .kinema documents and glTF import/export.
find_package(TinyGLTF CONFIG REQUIRED)
add_library(kinema_io STATIC
  atomic_file.cpp kinema_file.cpp kinema_read.cpp kinema_graph_file.cpp kinema_write.cpp gltf_import.cpp gltf_export.cpp export_report.cpp document_file.cpp
  detail/base64.cpp detail/glb.cpp detail/gltf_check.cpp detail/gltf_checker.cpp detail/gltf_check_rules.cpp detail/gltf_check_data.cpp detail/gltf_accessor.cpp detail/prefault.cpp detail/gltf_keys.cpp detail/gltf_bin_aside.cpp detail/gltf_uri.cpp detail/gltf_rewrite.cpp
  detail/node_names.cpp detail/sampler_build.cpp)
target_include_directories(kinema_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_io PUBLIC kinema_graph kinema_model
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json kinema_warnings)
# three.js AnimationClip JSON export (docs/EXPORT-THREE-JSON.md).
target_sources(kinema_io PRIVATE three_json_export.cpp)
# Blend-graph recipe for three.js's AnimationMixer (docs/threejs-recipe.md).
target_sources(kinema_io PRIVATE three_recipe.cpp)
# three.js JSON import (AnimationClip JSON, ObjectLoader files) and BVH import (docs/IMPORT.md).
target_sources(kinema_io PRIVATE three_json_import.cpp bvh_import.cpp
  detail/matrix_decompose.cpp detail/three_track_name.cpp detail/three_cubic.cpp detail/three_bind.cpp
  detail/three_clip.cpp detail/three_object.cpp detail/bvh_parse.cpp detail/utf8.cpp)
# What the viewport draws of an imported glTF (docs/VIEWPORT.md).
target_sources(kinema_io PRIVATE render_asset.cpp)
# Limits checked before any parser sees an input (docs/IMPORT.md, "Limits").
target_sources(kinema_io PRIVATE input_limits.cpp detail/json_limits.cpp)
# Export warnings from diagnose (docs/EXPORT.md, "Warnings").
target_sources(kinema_io PRIVATE export_findings.cpp)
# The three.js preview (docs/PREVIEW.md): an HTTP server and what it serves. The page's
# files are built in; editing them re-runs CMake.
set(preview_page ${PROJECT_SOURCE_DIR}/resources/preview/index.html ${PROJECT_SOURCE_DIR}/resources/preview/preview.js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preview_page})
file(READ ${PROJECT_SOURCE_DIR}/resources/preview/index.html KINEMA_PREVIEW_HTML)
file(READ ${PROJECT_SOURCE_DIR}/resources/preview/preview.js KINEMA_PREVIEW_JS)
configure_file(preview_page.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/preview_page.cpp @ONLY)
target_sources(kinema_io PRIVATE http_server.cpp preview_site.cpp ${CMAKE_CURRENT_BINARY_DIR}/preview_page.cpp)
set_source_files_properties(preview_site.cpp PROPERTIES COMPILE_DEFINITIONS
  KINEMA_DEFAULT_THREE_DIR="${PROJECT_SOURCE_DIR}/tests/conformance/node_modules/three")
# The .kinema reader's SAX parse (io/detail/kinema_sax.h).
target_sources(kinema_io PRIVATE detail/kinema_sax.cpp detail/json_sax.cpp)
# Subdivision surfaces with OpenSubdiv Far (docs/VIEWPORT.md, "Subdivision"). Found by
# name: Debian's OpenSubdivConfig.cmake also names static libraries the package lacks.
find_library(KINEMA_OSD_CPU osdCPU REQUIRED)
find_path(KINEMA_OSD_INCLUDE opensubdiv/far/primvarRefiner.h REQUIRED)
target_sources(kinema_io PRIVATE subdivide.cpp subdivision_mark.cpp detail/osd_refine.cpp detail/gltf_subdivide.cpp)
target_include_directories(kinema_io SYSTEM PRIVATE ${KINEMA_OSD_INCLUDE})
target_link_libraries(kinema_io PRIVATE ${KINEMA_OSD_CPU})
