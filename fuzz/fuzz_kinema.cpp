// libFuzzer: .kinema documents (JSON, migrations from versions 1 and 2, graphs, an
// imported file's source), then diagnose and a save/load round trip, which must give the
// same text again. LoadError is the expected refusal.
#include <cstdint>
#include <string>

#include "io/kinema_file.h"
#include "model/diagnose.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const kinema::Document doc = kinema::parseKinema(text, "fuzz.kinema");
        (void)kinema::diagnose(doc);
        const std::string saved = kinema::toKinemaJson(doc);
        const kinema::Document again = kinema::parseKinema(saved, "saved.kinema");
        if (kinema::toKinemaJson(again) != saved) __builtin_trap();  // a save must load back as itself
    } catch (const kinema::LoadError&) {
    }
    return 0;
}
