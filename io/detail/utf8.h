#pragma once
// Text that must be UTF-8 before it goes into a document: .kinema is JSON, and a name with
// bytes that are not UTF-8 (a Latin-1 joint name in a BVH file, a file name) cannot be
// saved (nlohmann::json refuses to write it). Ill-formed bytes become U+FFFD, one per
// maximal subpart, as the WHATWG TextDecoder that three.js's FileLoader reads text with
// does, so the names agree with the ones three.js gives.
#include <string>
#include <string_view>

namespace kinema::detail {

// `text` with every ill-formed UTF-8 sequence replaced by U+FFFD; `changed` says whether
// any was.
std::string validUtf8(std::string_view text, bool* changed = nullptr);

}  // namespace kinema::detail
