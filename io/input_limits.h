#pragma once
// How much of an input Kinema reads before refusing it: file size, JSON nesting and value
// counts, accessor elements that no buffer holds (docs/IMPORT.md, "Limits"). Nothing an
// input merely claims is allocated or recursed on before it is checked against these.
#include <cstddef>
#include <string>

#include "io/detail/json_limits.h"

namespace kinema {

struct InputLimits {
    std::size_t maxFileBytes = std::size_t(1) << 30;  // any one file read: .kinema, .gltf, .glb, .bin
    JsonLimits json;                                  // its maxBytes follows maxFileBytes
    // Accessors without a bufferView (all zeros, or sparse over zeros) hold no bytes to
    // bound them; their element count is capped here instead.
    std::size_t maxUnbackedElements = std::size_t(1) << 24;
};

// The defaults, with the environment's overrides: KINEMA_MAX_FILE_MB (whole megabytes) and
// KINEMA_MAX_JSON_DEPTH. An override that is not a positive whole number is ignored.
InputLimits defaultInputLimits();

// The file's bytes; throws IoError naming the file when it cannot be read or is larger than
// `maxBytes` (checked with stat before anything is read).
std::string readInputFile(const std::string& path, std::size_t maxBytes);

// "PATH: the file is 3.00 MB, more than the 2.00 MB Kinema reads; set KINEMA_MAX_FILE_MB ..."
std::string fileTooLargeMessage(const std::string& path, std::size_t bytes, std::size_t maxBytes);

}  // namespace kinema
