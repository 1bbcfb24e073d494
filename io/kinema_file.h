#pragma once
// .kinema documents: JSON with "format": "kinema" and a version (docs/FILE_FORMAT.md).
// Older versions are migrated on load; newer ones are refused. A load error names the
// file, the JSON path of the bad field and why:
//   walk.kinema: clips[1].tracks[0].curves[2].keys[3].time: not greater than the previous key
#include <stdexcept>
#include <string>

#include "model/document.h"

namespace kinema {

inline constexpr int kKinemaFormatVersion = 3;  // 3 added "graphs"

struct LoadError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// `source` names the input in messages (usually its path).
Document parseKinema(const std::string& text, const std::string& source);
std::string toKinemaJson(const Document& doc);

Document loadKinema(const std::string& path);
// Atomic: on failure the file on disk is as it was. Throws IoError.
void saveKinema(const Document& doc, const std::string& path);

}  // namespace kinema
