#include "io/detail/json_depth.h"

namespace kinema::detail {

std::optional<JsonTooDeep> findJsonTooDeep(std::string_view text, std::size_t limit)
{
    std::size_t depth = 0, line = 1;
    bool inString = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n') ++line;
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > limit) return JsonTooDeep{i, line};
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::nullopt;
}

}  // namespace kinema::detail
