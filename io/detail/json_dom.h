#pragma once
// parseJsonSax (io/detail/json_sax.h) building an nlohmann::json value, with nlohmann's
// own tree builder behind the virtual interface parseJsonSax takes. For the tests and the
// fuzzer, which hold the reader to nlohmann::json::parse value for value.
#include <optional>
#include <string>
#include <string_view>

#include "io/detail/json_sax.h"

namespace kinema::detail {

class JsonDom : public nlohmann::json_sax<nlohmann::json> {
public:
    explicit JsonDom(nlohmann::json& value) : dom_(value, false) {}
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
    nlohmann::detail::json_sax_dom_parser<nlohmann::json> dom_;
};

// Reads `text` into `out`; on a refusal `out` holds whatever was built so far.
inline std::optional<JsonSyntaxError> parseJsonDom(std::string_view text, nlohmann::json& out, const JsonSaxLimits& limits = {})
{
    JsonDom dom(out);
    return parseJsonSax(text, dom, limits);
}

}  // namespace kinema::detail
