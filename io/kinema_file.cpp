// .kinema files on disk: read with the input limits, saved atomically. The text itself is
// read in io/kinema_read.cpp and written in io/kinema_write.cpp.
#include "io/kinema_file.h"

#include <algorithm>

#include "io/atomic_file.h"

namespace kinema {

Document loadKinema(const std::string& path, const InputLimits& limits)
{
    std::string text;
    try {
        text = readInputFile(path, limits.maxFileBytes);
    } catch (const IoError& e) {
        throw LoadError(e.what());
    }
    JsonLimits jsonLimits = limits.json;
    jsonLimits.maxBytes = std::min(jsonLimits.maxBytes, limits.maxFileBytes);
    return parseKinema(text, path, jsonLimits);
}

void saveKinema(const Document& doc, const std::string& path) { writeFileAtomically(path, toKinemaJson(doc)); }

}  // namespace kinema
