cmake_minimum_required(VERSION 3.25)
project(Kinema VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(KINEMA_WERROR "Treat warnings as errors (CI turns this on)" OFF)
option(KINEMA_BUILD_EDITOR "Build the Qt editor" ON)
option(KINEMA_BUILD_BENCH "Build kinema-bench" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings apply to our own targets only, through this interface library.
add_library(kinema_warnings INTERFACE)
target_compile_options(kinema_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)
if(KINEMA_WERROR)
  target_compile_options(kinema_warnings INTERFACE -Werror)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(model)
add_subdirectory(graph)
add_subdirectory(io)
add_subdirectory(cli)
if(KINEMA_BUILD_EDITOR)
  add_subdirectory(editor)
endif()

enable_testing()
add_subdirectory(tests)
if(KINEMA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
