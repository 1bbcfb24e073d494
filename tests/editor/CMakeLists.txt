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
    graph_layout graph_view)
  kinema_editor_test(${unit}_test)
endforeach()
# The Export dialog lists what diagnose calls an error in the clips chosen (docs/EXPORT.md).
kinema_editor_test(export_dialog_test)
