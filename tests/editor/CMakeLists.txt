# Qt Test, offscreen: widget tests need no display (GL views will need xvfb-run).
if(NOT TARGET kinema_editor)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test)
set(CMAKE_AUTOMOC ON)
# kinema_editor_test(NAME): one Qt Test executable per unit, offscreen.
function(kinema_editor_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kinema_editor Qt6::Test kinema_warnings)
  target_compile_definitions(${name} PRIVATE KINEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINEMA_SHARED_DIR="${KINEMA_SHARED_DIR}"
    KINEMA_CONFORMANCE_DIR="${KINEMA_CONFORMANCE_DIR}" KINEMA_NODE="${KINEMA_NODE}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

foreach(unit main_window view_transform channels curve_geometry curve_edits curve_view curve_editor problems_panel application
    transport timeline_content timeline history_panel dope_rows dope_edits dope_sheet end_to_end outliner keying properties_panel
    graph_layout graph_view reduce_dialog graph_overlay graph_editor_bake mask_editor graph_frames graph_controls graph_watch
    graph_output_preview graph_paint curve_forms dope_painter viewport_pose)
  kinema_editor_test(${unit}_test)
endforeach()

# The 3D viewport needs a real GL: xvfb-run with the xcb platform and Mesa's llvmpipe
# (QOpenGLWidget crashes offscreen). Its skinning reference reads the glTF with tinygltf.
find_program(KINEMA_XVFB_RUN xvfb-run)
if(KINEMA_XVFB_RUN)
  find_package(TinyGLTF CONFIG REQUIRED)
  add_executable(viewport_test viewport_test.cpp)
  target_link_libraries(viewport_test PRIVATE kinema_editor Qt6::Test TinyGLTF::TinyGLTF kinema_warnings)
  target_compile_definitions(viewport_test PRIVATE KINEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" KINEMA_SHARED_DIR="${KINEMA_SHARED_DIR}")
  add_test(NAME viewport_test COMMAND ${KINEMA_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:viewport_test>)
  set_tests_properties(viewport_test PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
  # Subdivision: the Properties section's mark, the viewport's refined and GPU-skinned mesh.
  add_executable(subdivision_test subdivision_test.cpp)
  target_link_libraries(subdivision_test PRIVATE kinema_editor Qt6::Test kinema_warnings)
  target_compile_definitions(subdivision_test PRIVATE KINEMA_SHARED_DIR="${KINEMA_SHARED_DIR}")
  add_test(NAME subdivision_test COMMAND ${KINEMA_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:subdivision_test>)
  set_tests_properties(subdivision_test PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
else()
  message(WARNING "xvfb-run not found: viewport_test is not built (make deps installs xvfb)")
endif()
# The Export dialog lists what diagnose calls an error in the clips chosen (docs/EXPORT.md).
kinema_editor_test(export_dialog_test)
# View > Preview in three.js serves the page over a real socket (docs/PREVIEW.md).
kinema_editor_test(three_preview_test)
# The viewport's orientation trail, its data without GL (docs/VIEWPORT.md).
kinema_editor_test(orientation_trail_test)
