#pragma once
// A strict JSON reader (RFC 8259) that feeds nlohmann::json's SAX interface, for text too
// big for nlohmann's own lexer to be quick: it copies every token into a string one char at
// a time and reads each number with strtod. This one reads a string without escapes in one
// copy and a number with std::from_chars straight from the text. It accepts and refuses
// what nlohmann::json::sax_parse does in strict mode, and hands the same events, so the
// .kinema reader (io/detail/kinema_sax.h) can use either.
//
// It is iterative (a stack of open containers, no recursion) and stops at the first value
// past JsonSaxLimits, counted as scanJsonLimits (io/detail/json_limits.h) counts them: every
// array, object, string that is not a key, number and literal. A caller that wants the
// limit's message with its JSON path runs scanJsonLimits then, on the refused text only,
// which spares every good file a pass of its own.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace kinema::detail {

struct JsonSaxLimits {
    std::size_t maxDepth = static_cast<std::size_t>(-1);   // nested arrays and objects
    std::size_t maxValues = static_cast<std::size_t>(-1);  // values in all
};

struct JsonSyntaxError {
    std::size_t byte = 0;   // one past the offending character (nlohmann's "chars read")
    bool overflow = false;  // a number beyond double's range, such as 1e999
    bool limit = false;     // a limit was crossed (the text may be good JSON)
    std::string what;       // "unexpected ','", "number overflow parsing '1e999'", ...
};

// Reads `text` (nothing but whitespace may follow the value) into `sax`. nullopt, or the
// first error. A handler that returns false stops the read with "the parse stopped".
std::optional<JsonSyntaxError> parseJsonSax(std::string_view text, nlohmann::json_sax<nlohmann::json>& sax,
                                            const JsonSaxLimits& limits = {});

}  // namespace kinema::detail
