// libFuzzer: BVH motion capture import (HIERARCHY and MOTION parsing, channel orders, the
// Euler and quaternion tracks, resampling to a frame rate), then diagnose and a .kinema
// round trip of the document. ImportError is the expected refusal.
#include <cstdint>
#include <string>

#include "io/bvh_import.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/diagnose.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    // The input's length picks the options (a mutation that adds or drops a byte tries
    // another), so resampling, quaternion tracks and scaling are fuzzed with every text.
    kinema::BvhImportOptions options;
    if (size & 1) options.rotations = kinema::BvhRotations::Quaternion;
    if (size & 2) options.fps = 24;
    if (size & 4) options.scale = 0.01;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const kinema::BvhImport imported = kinema::importBvhText(text, "fuzz.bvh", options);
        (void)kinema::diagnose(imported.doc);
        (void)kinema::parseKinema(kinema::toKinemaJson(imported.doc), "round-trip.kinema");
    } catch (const kinema::ImportError&) {
    }
    return 0;
}
