#pragma once
// Classifies a buffer or image URI of a glTF file before anything is read from it.
#include <string>

namespace kinema::gltf {

enum class UriKind { Data, Inside, Outside, Remote, Invalid };

struct UriCheck {
    UriKind kind = UriKind::Invalid;
    std::string path;       // percent-decoded; relative to the file's folder unless absolute
    bool absolute = false;
    std::string why;        // for Invalid
};

// data: URIs; http(s) and other schemes (Remote); relative paths that stay inside the
// file's folder (Inside); "../" escapes, absolute paths and file: URIs (Outside).
// data: URIs must be base64 and decode (their kind is Invalid otherwise, with the reason).
UriCheck checkUri(const std::string& uri);

// Why a data: URI cannot be read ("" when it can): no ";base64,", or a character or length
// that is not base64.
std::string dataUriProblem(const std::string& uri);

}  // namespace kinema::gltf
