// libFuzzer: .gltf import (JSON, data: URIs, every accessor layout), then what Kinema does
// next with a document it opened: diagnose, and a .kinema round trip of it. Refusals
// (ImportError) are the expected outcome of most inputs; anything else escaping,
// a crash, a leak, a sanitizer report or a hang is a bug (docs/FUZZING.md).
#include <cstdint>

#ifndef FUZZ_EXTENSION
#define FUZZ_EXTENSION ".gltf"
#endif

#include "fuzz/fuzz_input.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/diagnose.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string path = kinema::fuzz::writeInput(data, size, FUZZ_EXTENSION);
    try {
        // Every other input builds its keys on the threads a file past a million keys
        // would use (io/detail/gltf_keys.h), which no input this small reaches otherwise.
        kinema::GltfImportOptions options;
        if (size % 2 == 0) options.parallelKeys = 0;
        kinema::GltfImport imported = kinema::importGltf(path, options);
        (void)kinema::diagnose(imported.doc);
        const std::string text = kinema::toKinemaJson(imported.doc);
        (void)kinema::parseKinema(text, "round-trip.kinema");
    } catch (const kinema::ImportError&) {
    }
    return 0;
}
