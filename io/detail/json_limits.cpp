#include "io/detail/json_limits.h"

#include <vector>

namespace kinema {

namespace {

struct Frame {
    bool array = false;
    bool expectKey = false;  // objects: the next string is a member name
    std::size_t index = 0;   // arrays: the element being read
    std::string_view key;    // objects: the member being read (raw, escapes left as they are)
};

// "a.b[2].c", from the outermost frame in; a path past a few levels is cut, since its
// beginning is what names the object ("nodes[3].extras") and the rest repeats.
std::string pathOf(const std::vector<Frame>& frames, std::size_t depth)
{
    constexpr std::size_t kShown = 8;
    std::string out;
    for (std::size_t i = 0; i < frames.size() && i < kShown; ++i) {
        const Frame& f = frames[i];
        if (f.array) {
            out += "[" + std::to_string(f.index) + "]";
        } else if (!f.expectKey || !f.key.empty()) {
            if (!out.empty()) out += ".";
            out += std::string(f.key.substr(0, 64));
        }
    }
    if (frames.size() > kShown) out += "... (" + std::to_string(depth) + " levels)";
    return out;
}

}  // namespace

std::optional<JsonLimitProblem> scanJsonLimits(std::string_view text, const JsonLimits& limits)
{
    if (text.size() > limits.maxBytes)
        return JsonLimitProblem{"", "the JSON is " + std::to_string(text.size()) + " bytes, more than the " + std::to_string(limits.maxBytes) +
                                        " Kinema reads",
                                0};
    std::vector<Frame> frames;
    frames.reserve(limits.maxDepth < 64 ? limits.maxDepth + 1 : 64);
    std::size_t values = 0;
    auto value = [&](std::size_t at) -> std::optional<JsonLimitProblem> {
        if (++values > limits.maxValues)
            return JsonLimitProblem{pathOf(frames, frames.size()),
                                    "more than " + std::to_string(limits.maxValues) + " JSON values (numbers, strings, arrays, objects) in one file",
                                    at};
        return std::nullopt;
    };
    const std::size_t n = text.size();
    for (std::size_t i = 0; i < n; ++i) {
        const char c = text[i];
        switch (c) {
        case ' ':
        case '\t':
        case '\n':
        case '\r':
        case ':': break;
        case '{':
        case '[': {
            if (auto p = value(i)) return p;
            if (frames.size() >= limits.maxDepth)
                return JsonLimitProblem{pathOf(frames, frames.size()),
                                        "JSON nested deeper than " + std::to_string(limits.maxDepth) + " levels (arrays and objects)", i};
            Frame f;
            f.array = c == '[';
            f.expectKey = c == '{';
            frames.push_back(f);
            break;
        }
        case '}':
        case ']':
            if (!frames.empty()) frames.pop_back();  // unbalanced text is the parser's to reject
            break;
        case ',':
            if (!frames.empty()) {
                Frame& f = frames.back();
                if (f.array)
                    ++f.index;
                else
                    f.expectKey = true;
            }
            break;
        case '"': {
            const std::size_t start = i + 1;
            std::size_t j = start;
            while (j < n && text[j] != '"') j += text[j] == '\\' ? 2 : 1;
            if (!frames.empty() && !frames.back().array && frames.back().expectKey) {
                frames.back().key = text.substr(start, (j < n ? j : n) - start);
                frames.back().expectKey = false;
            } else if (auto p = value(i)) {
                return p;
            }
            i = j;  // the closing quote (or the end)
            break;
        }
        default: {
            // A number or literal: one value up to the next delimiter.
            if (auto p = value(i)) return p;
            while (i + 1 < n) {
                const char d = text[i + 1];
                if (d == ',' || d == ']' || d == '}' || d == ' ' || d == '\n' || d == '\r' || d == '\t' || d == ':' || d == '"' || d == '[' ||
                    d == '{')
                    break;
                ++i;
            }
            break;
        }
        }
    }
    return std::nullopt;
}

}  // namespace kinema
