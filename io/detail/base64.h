#pragma once
// RFC 4648 base64, for binary buffers inside JSON (.kinema sources, glTF data: URIs).
#include <optional>
#include <string>
#include <string_view>

namespace kinema {

std::string base64Encode(std::string_view bytes);
// nullopt when `text` is not base64 (padding optional, no whitespace).
std::optional<std::string> base64Decode(std::string_view text);

}  // namespace kinema
