# io/: .kinema documents and glTF import/export.
find_package(TinyGLTF CONFIG REQUIRED)
add_library(kinema_io STATIC
  atomic_file.cpp kinema_file.cpp gltf_import.cpp gltf_export.cpp export_report.cpp document_file.cpp
  detail/base64.cpp detail/glb.cpp detail/gltf_check.cpp detail/gltf_checker.cpp detail/gltf_check_rules.cpp detail/gltf_check_data.cpp detail/gltf_accessor.cpp detail/gltf_uri.cpp detail/gltf_rewrite.cpp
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
  detail/three_clip.cpp detail/three_object.cpp detail/bvh_parse.cpp)
# What the viewport draws of an imported glTF (docs/VIEWPORT.md).
target_sources(kinema_io PRIVATE render_asset.cpp)
# Limits checked before any parser sees an input (docs/IMPORT.md, "Limits").
target_sources(kinema_io PRIVATE input_limits.cpp detail/json_limits.cpp)
# Export warnings from diagnose (docs/EXPORT.md, "Warnings").
target_sources(kinema_io PRIVATE export_findings.cpp)
