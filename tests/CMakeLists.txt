find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find third-party assets (../shared/assets, read at test time) and the
# conformance harness with its node_modules (installed by `make test` through npm ci).
set(KINEMA_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared folder with assets/")
set(KINEMA_CONFORMANCE_DIR "${PROJECT_SOURCE_DIR}/tests/conformance")
find_program(KINEMA_NODE node)

# kinema_test(NAME SOURCES a.cpp b.cpp LIBS lib...): one GoogleTest executable per unit,
# registered with ctest test by test.
# WHOLE: one ctest entry for the whole executable (for suites of many tiny cases, where a
# process per case would cost more than the cases).
function(kinema_test name)
  cmake_parse_arguments(T "WHOLE" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main kinema_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    KINEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KINEMA_SHARED_DIR="${KINEMA_SHARED_DIR}"
    KINEMA_CONFORMANCE_DIR="${KINEMA_CONFORMANCE_DIR}"
    KINEMA_NODE="${KINEMA_NODE}"
    KINEMA_CLI="$<TARGET_FILE:kinema-cli>")
  if(T_WHOLE)
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endfunction()

set(KINEMA_TEST_DIRS "model;graph;io;cli;conformance;editor" CACHE STRING "Test folders to build")
foreach(dir ${KINEMA_TEST_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
