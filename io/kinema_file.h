#pragma once
// .kinema documents: JSON with "format": "kinema" and a version (docs/FILE_FORMAT.md).
// Older versions are migrated on load; newer ones are refused. A load error names the
// file, the JSON path of the bad field and why:
//   walk.kinema: clips[1].tracks[0].curves[2].keys[3].time: not greater than the previous key
#include <stdexcept>
#include <string>

#include "io/input_limits.h"
#include "model/document.h"

namespace kinema {

inline constexpr int kKinemaFormatVersion = 4;  // 3 added "graphs", 4 key columns

struct LoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// `source` names the input in messages (usually its path). The text is checked against
// `limits` (JSON depth, value count, size) before it is parsed.
Document parseKinema(const std::string& text, const std::string& source, const JsonLimits& limits = defaultInputLimits().json);
std::string toKinemaJson(const Document& doc);

// Files larger than limits.maxFileBytes are refused before they are read.
Document loadKinema(const std::string& path, const InputLimits& limits = defaultInputLimits());
// Atomic: on failure the file on disk is as it was. Throws IoError.
void saveKinema(const Document& doc, const std::string& path);

}  // namespace kinema
