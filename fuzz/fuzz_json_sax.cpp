// libFuzzer, differential: the .kinema reader's JSON reader (io/detail/json_sax.h) against
// nlohmann::json::parse on the same bytes. Both accept or both refuse, and what both accept
// reads as the same value, number types included (by dump()). Anything else is a crash.
#include <cstdint>
#include <string>

#include "io/detail/json_sax.h"

namespace {

using nlohmann::json;

// nlohmann's tree builder behind the virtual interface parseJsonSax takes.
class Dom : public nlohmann::json_sax<json> {
public:
    explicit Dom(json& value) : dom_(value, false) {}
    bool null() override { return dom_.null(); }
    bool boolean(bool v) override { return dom_.boolean(v); }
    bool number_integer(number_integer_t v) override { return dom_.number_integer(v); }
    bool number_unsigned(number_unsigned_t v) override { return dom_.number_unsigned(v); }
    bool number_float(number_float_t v, const string_t& s) override { return dom_.number_float(v, s); }
    bool string(string_t& v) override { return dom_.string(v); }
    bool binary(binary_t& v) override { return dom_.binary(v); }
    bool start_object(std::size_t n) override { return dom_.start_object(n); }
    bool key(string_t& k) override { return dom_.key(k); }
    bool end_object() override { return dom_.end_object(); }
    bool start_array(std::size_t n) override { return dom_.start_array(n); }
    bool end_array() override { return dom_.end_array(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

private:
    nlohmann::detail::json_sax_dom_parser<json> dom_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    json ours;
    Dom dom(ours);
    // Depth limited as every reader limits it first (nlohmann's parse is iterative too, but
    // its dump() and destructor of a deep value are not).
    const auto error = kinema::detail::parseJsonSax(text, dom, {256, 1'000'000});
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
