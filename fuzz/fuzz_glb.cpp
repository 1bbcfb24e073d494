// libFuzzer: .glb import (the GLB container, then everything fuzz_gltf.cpp does), seeded
// from GLB files so that mutations keep the header and chunks mostly intact.
#define FUZZ_EXTENSION ".glb"
#include "fuzz/fuzz_gltf.cpp"
