// libFuzzer, differential: the .kinema reader's JSON reader (io/detail/json_sax.h) against
// nlohmann::json::parse on the same bytes. Both accept or both refuse, and what both accept
// reads as the same value, number types included (by dump()). Anything else is a crash.
#include <cstdint>
#include <string>

#include "io/detail/json_dom.h"

using nlohmann::json;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    json ours;
    // Depth limited as every reader limits it first (nlohmann's parse is iterative too, but
    // its dump() and destructor of a deep value are not).
    const auto error = kinema::detail::parseJsonDom(text, ours, {256, 1'000'000});
    const json theirs = json::parse(text, nullptr, false);
    if (error) {
        // A refusal for a limit may be good JSON to nlohmann; any other must be nlohmann's
        // too, but for a NUL byte: nlohmann takes one as the end of the text (after a
        // value, "1\0x" reads as 1), where RFC 8259 and this reader refuse it.
        const bool atNul = error->byte >= 1 && error->byte <= text.size() && text[error->byte - 1] == '\0';
        if (!error->limit && !atNul && !theirs.is_discarded()) __builtin_trap();
        return 0;
    }
    if (theirs.is_discarded()) __builtin_trap();  // we accepted what nlohmann refuses
    if (ours.dump() != theirs.dump()) __builtin_trap();
    return 0;
}
