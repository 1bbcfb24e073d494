# Conformance against three.js r187 itself: each test generates inputs in C++, runs a Node
# script from this folder (node_modules installed by `make test` through npm ci) and
# compares Kinema's numbers with three.js's. Node or node_modules missing is a failure.
add_library(kinema_conformance_support STATIC node_runner.cpp gltf_channels.cpp)
target_include_directories(kinema_conformance_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(kinema_conformance_support PUBLIC nlohmann_json::nlohmann_json kinema_model PRIVATE kinema_warnings)
target_compile_definitions(kinema_conformance_support PRIVATE
  KINEMA_CONFORMANCE_DIR="${KINEMA_CONFORMANCE_DIR}"
  KINEMA_NODE="${KINEMA_NODE}")

set(conformance_libs kinema_conformance_support kinema_model kinema_graph nlohmann_json::nlohmann_json)
kinema_test(conformance_rotation_test SOURCES rotation_test.cpp LIBS ${conformance_libs})
kinema_test(conformance_slerp_test SOURCES slerp_test.cpp LIBS ${conformance_libs})
kinema_test(conformance_gltf_interpolant_test SOURCES gltf_interpolant_test.cpp LIBS ${conformance_libs})
kinema_test(conformance_mixer_blend_test SOURCES mixer_blend_test.cpp LIBS ${conformance_libs})

# Real files and exports: kinema-cli against three.js's GLTFLoader + AnimationMixer and the
# Khronos validator.
add_library(kinema_sample_compare STATIC sample_compare.cpp)
target_link_libraries(kinema_sample_compare PUBLIC nlohmann_json::nlohmann_json PRIVATE kinema_warnings)
kinema_test(conformance_gltf_playback_test SOURCES gltf_playback_test.cpp LIBS kinema_sample_compare)
add_dependencies(conformance_gltf_playback_test kinema-cli)
kinema_test(conformance_generated_export_test SOURCES generated_export_test.cpp LIBS kinema_sample_compare kinema_io kinema_model)
add_dependencies(conformance_generated_export_test kinema-cli)
kinema_test(conformance_export_cases_test SOURCES export_cases_test.cpp LIBS kinema_sample_compare)
add_dependencies(conformance_export_cases_test kinema-cli)
kinema_test(conformance_accessor_layout_test SOURCES accessor_layout_test.cpp LIBS kinema_sample_compare)
add_dependencies(conformance_accessor_layout_test kinema-cli)
# three.js AnimationClip JSON export: AnimationClip.parse + AnimationMixer against Kinema.
kinema_test(conformance_three_json_test SOURCES three_json_test.cpp LIBS kinema_sample_compare kinema_io kinema_model nlohmann_json::nlohmann_json)
add_dependencies(conformance_three_json_test kinema-cli)
# Rotation repair: three.js plays what kinema-cli fix wrote as intended (docs/ROTATION-REPAIR.md).
kinema_test(conformance_repair_test SOURCES repair_test.cpp LIBS kinema_sample_compare kinema_io kinema_model nlohmann_json::nlohmann_json)
add_dependencies(conformance_repair_test kinema-cli)
# Blend graphs: the three.js recipe played by AnimationMixer on Kinema's glTF export, and
# a baked graph's export sampled by three.js, against GraphEvaluator.
kinema_test(conformance_graph_recipe_test SOURCES graph_recipe_test.cpp LIBS ${conformance_libs} kinema_io)
kinema_test(conformance_graph_bake_test SOURCES graph_bake_test.cpp LIBS kinema_sample_compare)
add_dependencies(conformance_graph_bake_test kinema-cli)
# three.js JSON import: clips and an ObjectLoader scene written by three.js, imported by
# kinema-cli, against AnimationMixer playback of the same JSON (docs/IMPORT.md).
kinema_test(conformance_three_json_import_test SOURCES three_json_import_test.cpp LIBS kinema_sample_compare kinema_io kinema_model nlohmann_json::nlohmann_json)
add_dependencies(conformance_three_json_import_test kinema-cli)
# BVH import: generated files in every rotation order against three.js's BVHLoader + AnimationMixer.
kinema_test(conformance_bvh_import_test SOURCES bvh_import_test.cpp LIBS kinema_sample_compare nlohmann_json::nlohmann_json)
add_dependencies(conformance_bvh_import_test kinema-cli)
# Keyframe reduction: three.js plays what kinema-cli reduce wrote within the tolerance.
kinema_test(conformance_reduce_test SOURCES reduce_test.cpp LIBS kinema_sample_compare kinema_io kinema_model nlohmann_json::nlohmann_json)
add_dependencies(conformance_reduce_test kinema-cli)
# Keyframe reduction against glTF-Transform's resample(), as three.js plays both (issue 13).
kinema_test(conformance_reduce_vs_resample_test SOURCES reduce_vs_resample_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(conformance_reduce_vs_resample_test kinema-cli)
# Cubic export is exact: no hemisphere negation of CUBICSPLINE keys (docs/EXPORT.md).
kinema_test(conformance_cubic_exact_test SOURCES cubic_exact_test.cpp LIBS kinema_sample_compare kinema_io kinema_model nlohmann_json::nlohmann_json)
add_dependencies(conformance_cubic_exact_test kinema-cli)
# The three.js preview (docs/PREVIEW.md): kinema-cli preview's page in Debian's chromium,
# headless through playwright-core, against kinema-cli sample. Skipped (exit 77) only when
# /usr/bin/chromium is missing; `make deps` installs it.
add_test(NAME conformance_preview_browser_test
  COMMAND ${KINEMA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/preview_browser.mjs --cli $<TARGET_FILE:kinema-cli>
    --source ${PROJECT_SOURCE_DIR} --shared ${KINEMA_SHARED_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(conformance_preview_browser_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
# Subdivided export: validator, three.js's mesh counts against the split rules, playback
# unchanged (docs/EXPORT.md, "Subdivided export").
kinema_test(conformance_subdivide_export_test SOURCES subdivide_export_test.cpp LIBS kinema_sample_compare)
add_dependencies(conformance_subdivide_export_test kinema-cli)
# Import, export, import is a fixed point for every asset in ../shared/assets, and three.js
# plays both exports the same (docs/RELIABILITY.md).
kinema_test(conformance_fixed_point_test SOURCES fixed_point_test.cpp LIBS kinema_conformance_support kinema_io kinema_model nlohmann_json::nlohmann_json)
