// tinygltf's implementation compiled into the fuzzers (Debian ships it as an uninstrumented
// libtinygltf.so too). Kinema loads no image pixels (gltf_import.cpp sets its own image
// loader), so stb_image is left out (TINYGLTF_NO_STB_IMAGE and friends are defined for the
// whole fuzz build in fuzz/CMakeLists.txt).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
