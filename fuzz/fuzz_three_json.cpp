// libFuzzer: three.js JSON import: AnimationClip.toJSON objects, arrays of them and
// ObjectLoader files (track names parsed as PropertyBinding parses them, Discrete, Linear
// and Smooth tracks, the object hierarchy), then diagnose and a .kinema round trip of the
// document. ImportError is the expected refusal.
#include <cstdint>
#include <string>

#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "io/three_json_import.h"
#include "model/diagnose.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const kinema::ThreeJsonImport imported = kinema::importThreeJsonText(text, "fuzz.json");
        (void)kinema::diagnose(imported.doc);
        (void)kinema::parseKinema(kinema::toKinemaJson(imported.doc), "round-trip.kinema");
    } catch (const kinema::ImportError&) {
    }
    return 0;
}
