# libFuzzer targets for Kinema's readers (docs/FUZZING.md). A project of its own, apart from
# the main build and `make test`: `make fuzz` configures it with clang-14, which is the only
# compiler here with -fsanitize=fuzzer.
#
#   CC=clang-14 CXX=clang++-14 cmake -S fuzz -B build-fuzz -G Ninja
#   cmake --build build-fuzz && build-fuzz/fuzz_gltf corpus/gltf -max_total_time=60
#
# Every target compiles the project's own sources (model/, graph/, io/) and tinygltf's
# implementation with the fuzzer's coverage instrumentation and AddressSanitizer + UBSan:
# a fuzzer linked against the uninstrumented kinema_io or libtinygltf.so would see
# almost none of the code it runs.
cmake_minimum_required(VERSION 3.22)
project(kinema_fuzz CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (CXX=clang++-14): libFuzzer is clang's")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# -O1 with line tables: the usual libFuzzer build (fast enough to run, quick to compile, and
# stack traces with file:line).
set(CMAKE_BUILD_TYPE Fuzz)
set(CMAKE_CXX_FLAGS_FUZZ "-O1 -gline-tables-only")
find_program(KINEMA_CCACHE ccache)
if(KINEMA_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${KINEMA_CCACHE})
endif()

get_filename_component(KINEMA_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
find_package(glm CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)

# What the readers run: every source of model/, graph/ and io/ (new importers included).
file(GLOB kinema_sources CONFIGURE_DEPENDS
  ${KINEMA_ROOT}/model/*.cpp ${KINEMA_ROOT}/graph/*.cpp ${KINEMA_ROOT}/io/*.cpp ${KINEMA_ROOT}/io/detail/*.cpp)
# The three.js preview's server and site read no file a user brings (and the site needs
# the main build's generated page): not fuzzed here.
list(FILTER kinema_sources EXCLUDE REGEX "/io/(http_server|preview_site)\\.cpp$")
find_library(KINEMA_OSD_CPU osdCPU REQUIRED)  # io/subdivide.cpp (export --subdivide)

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_library(kinema_fuzz_code STATIC ${kinema_sources} tinygltf_impl.cpp)
target_include_directories(kinema_fuzz_code PUBLIC ${KINEMA_ROOT})
target_link_libraries(kinema_fuzz_code PUBLIC glm::glm nlohmann_json::nlohmann_json ${KINEMA_OSD_CPU})
# The same in every file that includes tiny_gltf.h, or the TinyGLTF class differs between
# them (its image callbacks' defaults); only those, so the rest keep their objects.
set(tinygltf_users tinygltf_impl.cpp)
foreach(source ${kinema_sources})
  file(STRINGS ${source} includes_tinygltf REGEX "#include <tiny_gltf.h>")
  if(includes_tinygltf)
    list(APPEND tinygltf_users ${source})
  endif()
endforeach()
set_source_files_properties(${tinygltf_users} PROPERTIES
  COMPILE_DEFINITIONS "TINYGLTF_NO_STB_IMAGE;TINYGLTF_NO_STB_IMAGE_WRITE;TINYGLTF_NO_EXTERNAL_IMAGE")
# The library is instrumented for coverage and sanitizers but has no main: fuzzer-no-link.
target_compile_options(kinema_fuzz_code PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
  -fno-omit-frame-pointer)

foreach(target gltf glb kinema bvh three_json json_sax)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE kinema_fuzz_code)
  target_compile_options(fuzz_${target} PRIVATE ${fuzz_flags})
  target_link_options(fuzz_${target} PRIVATE ${fuzz_flags})
endforeach()
