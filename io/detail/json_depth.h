#pragma once
// A nesting pre-check for JSON text, before any parser sees it: a file of a million '['
// must be refused with a message, not walked by a recursive parser or destructor.
// Iterative (one pass, a counter), skipping strings and their escapes.
// (Another engineer is adding io/detail/json_limits for all JSON inputs; the lead will
// unify the two.)
#include <cstddef>
#include <optional>
#include <string_view>

namespace kinema::detail {

struct JsonTooDeep {
    std::size_t offset = 0;  // byte offset of the bracket that goes past the limit
    std::size_t line = 1;    // its line, counted from 1
};

// Empty when no array or object nests deeper than `limit`.
std::optional<JsonTooDeep> findJsonTooDeep(std::string_view text, std::size_t limit = 256);

}  // namespace kinema::detail
