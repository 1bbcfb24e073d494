#include "io/detail/json_sax.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace kinema::detail {

namespace {

using nlohmann::json;
using Sax = nlohmann::json_sax<json>;

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

int hexValue(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// The length (2 to 4) of the well-formed UTF-8 sequence that starts with the byte p[0] >=
// 0x80, or 0: RFC 3629's table, so no overlong forms, no surrogates, nothing past U+10FFFF.
std::size_t utf8Length(const unsigned char* p, const unsigned char* end)
{
    const auto cont = [&](std::size_t i, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
        return p + i < end && p[i] >= lo && p[i] <= hi;
    };
    const unsigned char c = p[0];
    if (c >= 0xC2 && c <= 0xDF) return cont(1) ? 2 : 0;
    if (c == 0xE0) return cont(1, 0xA0) && cont(2) ? 3 : 0;
    if (c == 0xED) return cont(1, 0x80, 0x9F) && cont(2) ? 3 : 0;
    if (c >= 0xE1 && c <= 0xEF) return cont(1) && cont(2) ? 3 : 0;
    if (c == 0xF0) return cont(1, 0x90) && cont(2) && cont(3) ? 4 : 0;
    if (c >= 0xF1 && c <= 0xF3) return cont(1) && cont(2) && cont(3) ? 4 : 0;
    if (c == 0xF4) return cont(1, 0x80, 0x8F) && cont(2) && cont(3) ? 4 : 0;
    return 0;
}

void appendUtf8(std::string& out, std::uint32_t cp)
{
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

// Thrown inside the reader only, caught by parseJsonSax.
struct Stop {
    JsonSyntaxError error;
};

class Reader {
public:
    Reader(std::string_view text, Sax& sax, const JsonSaxLimits& limits)
        : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), sax_(sax), limits_(limits)
    {
    }

    void run()
    {
        // A UTF-8 byte order mark before the text is skipped, as nlohmann skips it (Windows
        // editors write one).
        if (end_ - p_ >= 3 && std::string_view(p_, 3) == "\xEF\xBB\xBF") p_ += 3;
        enum class In : char { Array, Object };
        std::vector<In> open;
        for (;;) {
            // A value is expected here.
            skipSpace();
            if (p_ == end_) fail("unexpected end of input; expected a value");
            if (++values_ > limits_.maxValues) fail("more than " + std::to_string(limits_.maxValues) + " values", false, true);
            bool closed = false;  // the value is complete (a scalar or an empty container)
            switch (*p_) {
            case '{':
                if (open.size() >= limits_.maxDepth) fail("nested deeper than " + std::to_string(limits_.maxDepth) + " levels", false, true);
                ++p_;
                check(sax_.start_object(static_cast<std::size_t>(-1)));
                skipSpace();
                if (p_ < end_ && *p_ == '}') {
                    ++p_;
                    check(sax_.end_object());
                    closed = true;
                } else {
                    open.push_back(In::Object);
                    key();
                }
                break;
            case '[':
                if (open.size() >= limits_.maxDepth) fail("nested deeper than " + std::to_string(limits_.maxDepth) + " levels", false, true);
                ++p_;
                check(sax_.start_array(static_cast<std::size_t>(-1)));
                skipSpace();
                if (p_ < end_ && *p_ == ']') {
                    ++p_;
                    check(sax_.end_array());
                    closed = true;
                } else {
                    open.push_back(In::Array);
                }
                break;
            case '"':
                string(text_);
                check(sax_.string(text_));
                closed = true;
                break;
            case 't':
                literal("true");
                check(sax_.boolean(true));
                closed = true;
                break;
            case 'f':
                literal("false");
                check(sax_.boolean(false));
                closed = true;
                break;
            case 'n':
                literal("null");
                check(sax_.null());
                closed = true;
                break;
            default:
                number();
                closed = true;
            }
            if (!closed) continue;
            // After a complete value: a separator, the end of containers, or the end of the text.
            for (;;) {
                skipSpace();
                if (open.empty()) {
                    if (p_ != end_) fail(unexpected("expected end of input"));
                    return;
                }
                if (p_ == end_) fail("unexpected end of input");
                const char c = *p_++;
                if (c == ',') {
                    if (open.back() == In::Object) key();
                    break;
                }
                if (open.back() == In::Array && c == ']') {
                    check(sax_.end_array());
                } else if (open.back() == In::Object && c == '}') {
                    check(sax_.end_object());
                } else {
                    --p_;
                    fail(unexpected(open.back() == In::Array ? "expected ',' or ']'" : "expected ',' or '}'"));
                }
                open.pop_back();
            }
        }
    }

private:
    [[noreturn]] void fail(std::string what, bool overflow = false, bool limit = false) const
    {
        throw Stop{JsonSyntaxError{static_cast<std::size_t>(p_ - begin_) + 1, overflow, limit, std::move(what)}};
    }
    std::string unexpected(const char* expected) const
    {
        const unsigned char c = static_cast<unsigned char>(*p_);
        std::string shown = c >= 0x20 && c < 0x7F ? std::string("'") + static_cast<char>(c) + "'" : "byte " + std::to_string(c);
        return "unexpected " + shown + "; " + expected;
    }
    void check(bool handlerWentOn) const
    {
        if (!handlerWentOn) fail("the parse stopped");
    }
    void skipSpace()
    {
        while (p_ < end_ && isSpace(*p_)) ++p_;
    }

    // An object's key and its ':', with p_ on the key's opening quote after whitespace.
    void key()
    {
        skipSpace();
        if (p_ == end_) fail("unexpected end of input; expected a key");
        if (*p_ != '"') fail(unexpected("expected a key in quotes"));
        string(text_);
        check(sax_.key(text_));
        skipSpace();
        if (p_ == end_) fail("unexpected end of input; expected ':'");
        if (*p_ != ':') fail(unexpected("expected ':'"));
        ++p_;
    }

    void literal(std::string_view word)
    {
        if (static_cast<std::size_t>(end_ - p_) < word.size() || std::string_view(p_, word.size()) != word)
            fail("invalid literal; expected '" + std::string(word) + "'");
        p_ += word.size();
    }

    void number()
    {
        const char* start = p_;
        if (p_ < end_ && *p_ == '-') ++p_;
        if (p_ == end_ || !isDigit(*p_)) fail(p_ == start ? unexpected("expected a value") : "invalid number: a digit must follow '-'");
        if (*p_ == '0') {
            ++p_;
        } else {
            while (p_ < end_ && isDigit(*p_)) ++p_;
        }
        bool whole = true;
        if (p_ < end_ && *p_ == '.') {
            ++p_;
            if (p_ == end_ || !isDigit(*p_)) fail("invalid number: a digit must follow '.'");
            while (p_ < end_ && isDigit(*p_)) ++p_;
            whole = false;
        }
        if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
            ++p_;
            if (p_ < end_ && (*p_ == '+' || *p_ == '-')) ++p_;
            if (p_ == end_ || !isDigit(*p_)) fail("invalid number: a digit must follow the exponent");
            while (p_ < end_ && isDigit(*p_)) ++p_;
            whole = false;
        }
        // As nlohmann: whole numbers are signed when negative, unsigned otherwise, and a whole
        // number beyond 64 bits is read as a double.
        if (whole) {
            if (*start == '-') {
                std::int64_t v = 0;
                const auto r = std::from_chars(start, p_, v);
                if (r.ec == std::errc{} && r.ptr == p_) return check(sax_.number_integer(v));
            } else {
                std::uint64_t v = 0;
                const auto r = std::from_chars(start, p_, v);
                if (r.ec == std::errc{} && r.ptr == p_) return check(sax_.number_unsigned(v));
            }
        }
        double v = 0;
        const auto r = std::from_chars(start, p_, v);
        if (r.ec == std::errc::result_out_of_range) {
            // from_chars leaves `v` alone past double's range; strtod gives the infinity or the
            // denormal (or zero) that nlohmann reads, which decide between error and value.
            const std::string token(start, p_);
            v = std::strtod(token.c_str(), nullptr);
        }
        if (!std::isfinite(v)) fail("number overflow parsing '" + std::string(start, p_) + "'", true);
        check(sax_.number_float(v, noToken_));
    }

    // A string with p_ on its opening quote; leaves p_ past the closing one.
    void string(std::string& out)
    {
        const char* run = ++p_;
        // Most strings have no escapes and no bytes past ASCII: one copy.
        while (p_ < end_) {
            const unsigned char c = static_cast<unsigned char>(*p_);
            if (c == '"' || c == '\\' || c < 0x20 || c >= 0x80) break;
            ++p_;
        }
        out.assign(run, p_);
        for (;;) {
            if (p_ == end_) fail("unexpected end of input inside a string");
            const unsigned char c = static_cast<unsigned char>(*p_);
            if (c == '"') {
                ++p_;
                return;
            }
            if (c < 0x20) fail("invalid string: control character " + std::to_string(c) + " must be escaped");
            if (c == '\\') {
                escape(out);
            } else if (c >= 0x80) {
                const auto* u = reinterpret_cast<const unsigned char*>(p_);
                const std::size_t n = utf8Length(u, reinterpret_cast<const unsigned char*>(end_));
                if (n == 0) fail("invalid string: ill-formed UTF-8");
                out.append(p_, n);
                p_ += n;
            } else {
                run = p_;
                while (p_ < end_) {
                    const unsigned char d = static_cast<unsigned char>(*p_);
                    if (d == '"' || d == '\\' || d < 0x20 || d >= 0x80) break;
                    ++p_;
                }
                out.append(run, p_);
            }
        }
    }

    void escape(std::string& out)
    {
        ++p_;  // the backslash
        if (p_ == end_) fail("unexpected end of input inside a string");
        const char c = *p_++;
        switch (c) {
        case '"': out += '"'; return;
        case '\\': out += '\\'; return;
        case '/': out += '/'; return;
        case 'b': out += '\b'; return;
        case 'f': out += '\f'; return;
        case 'n': out += '\n'; return;
        case 'r': out += '\r'; return;
        case 't': out += '\t'; return;
        case 'u': break;
        default:
            --p_;
            fail("invalid string: unknown escape");
        }
        std::uint32_t cp = hex4();
        if (cp >= 0xDC00 && cp <= 0xDFFF) fail("invalid string: a low surrogate without a high one before it");
        if (cp >= 0xD800 && cp <= 0xDBFF) {
            if (end_ - p_ < 2 || p_[0] != '\\' || p_[1] != 'u') fail("invalid string: a high surrogate must be followed by a low one");
            p_ += 2;
            const std::uint32_t low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("invalid string: a high surrogate must be followed by a low one");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
        }
        appendUtf8(out, cp);
    }

    std::uint32_t hex4()
    {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) {
            const int h = p_ < end_ ? hexValue(*p_) : -1;
            if (h < 0) fail("invalid string: '\\u' must be followed by 4 hex digits");
            v = v << 4 | static_cast<std::uint32_t>(h);
            ++p_;
        }
        return v;
    }

    const char* begin_;
    const char* p_;
    const char* end_;
    Sax& sax_;
    const JsonSaxLimits& limits_;
    std::size_t values_ = 0;
    std::string text_;     // the string or key being read (the handler may move from it)
    std::string noToken_;  // number_float's token: Kinema's handlers never read it
};

}  // namespace

std::optional<JsonSyntaxError> parseJsonSax(std::string_view text, Sax& sax, const JsonSaxLimits& limits)
{
    try {
        Reader(text, sax, limits).run();
    } catch (Stop& stop) {
        return std::move(stop.error);
    }
    return std::nullopt;
}

}  // namespace kinema::detail
