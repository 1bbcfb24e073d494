#include "io/detail/utf8.h"

namespace kinema::detail {

std::string validUtf8(std::string_view text, bool* changed)
{
    static constexpr std::string_view kReplacement = "\xEF\xBF\xBD";
    std::string out;
    out.reserve(text.size());
    bool replaced = false;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            out += static_cast<char>(c);
            ++i;
            continue;
        }
        // Unicode 15, table 3-7 (well-formed byte sequences): the lead byte decides how many
        // continuation bytes follow and the range of the first.
        int need = 0;
        unsigned lo = 0x80, hi = 0xBF;
        if (c >= 0xC2 && c <= 0xDF) need = 1;
        else if (c == 0xE0) need = 2, lo = 0xA0;
        else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) need = 2;
        else if (c == 0xED) need = 2, hi = 0x9F;
        else if (c == 0xF0) need = 3, lo = 0x90;
        else if (c >= 0xF1 && c <= 0xF3) need = 3;
        else if (c == 0xF4) need = 3, hi = 0x8F;
        std::size_t j = i + 1;
        bool ok = need > 0;
        for (int k = 0; ok && k < need; ++k, ++j) {
            const auto b = j < text.size() ? static_cast<unsigned char>(text[j]) : 0u;
            if (j >= text.size() || b < lo || b > hi) ok = false;
            lo = 0x80;
            hi = 0xBF;
            if (!ok) break;
        }
        if (ok) {
            out.append(text.substr(i, j - i));
        } else {
            out += kReplacement;  // the lead and the continuation bytes that fit: one U+FFFD
            replaced = true;
        }
        i = j;
    }
    if (changed) *changed = replaced;
    return out;
}

}  // namespace kinema::detail
