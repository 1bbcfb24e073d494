#pragma once
// Limits checked on JSON text before any parser sees it. nlohmann::json (and tinygltf,
// which recurses on every value of `extras`) take stack and memory in proportion to what
// the text claims, so a 20,000-deep `extras` overflows the stack and a file of a billion
// tiny values takes gigabytes. scanJsonLimits walks the bytes once, iteratively, with a
// stack no deeper than the limit, and says where the first limit is crossed.
//
// Every JSON format Kinema reads calls it first (glTF, GLB's JSON chunk, .kinema, three.js
// JSON), then throws its own error type with the file name in front:
//
//   if (auto p = kinema::scanJsonLimits(text)) throw MyError(path + ": " + p->message());
//
// It does not validate JSON: text the parser will reject anyway may pass.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace kinema {

struct JsonLimits {
    std::size_t maxDepth = 256;            // nested arrays and objects
    std::size_t maxValues = 100'000'000;   // objects, arrays, strings, numbers, literals in all
    std::size_t maxBytes = std::size_t(1) << 30;
};

struct JsonLimitProblem {
    std::string where;  // JSON path of the first object past the limit: "nodes[3].extras.a[0][0]..."; "" for the whole text
    std::string what;   // "nested deeper than 256 levels"
    std::size_t byte = 0;  // offset in the text where the limit was crossed
    std::string message() const { return where.empty() ? what : where + ": " + what; }
};

// nullopt when `text` is within `limits`.
std::optional<JsonLimitProblem> scanJsonLimits(std::string_view text, const JsonLimits& limits = {});

}  // namespace kinema
