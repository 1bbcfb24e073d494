// io/detail/utf8.h against the WHATWG TextDecoder (what three.js's FileLoader reads text
// with): the expected bytes below are Node 18's `new TextDecoder().decode(bytes)` of the
// same input, written out as UTF-8.
#include "io/detail/utf8.h"

#include <gtest/gtest.h>

namespace kinema::detail {
namespace {

std::string hex(const std::string& s)
{
    static const char* const digits = "0123456789abcdef";
    std::string out;
    for (unsigned char c : s) out += {digits[c >> 4], digits[c & 15]};
    return out;
}

TEST(Utf8, IllFormedSequencesBecomeOneReplacementPerMaximalSubpart)
{
    // Unicode's own example (chapter 3, "U+FFFD substitution of maximal subparts"), then a
    // surrogate (ED A0 80), beyond U+10FFFF (F4 90), an overlong (E0 9F, C0 AF), a valid
    // 4-byte emoji and a truncated lead at the end.
    const std::string in = "\x61\xF1\x80\x80\xE1\x80\xC2\x62\x80\x63\x80\xBF\x64\xED\xA0\x80\x65\xF4\x90\x66\xE0\x9F\x67\xC0\xAF\x68"
                           "\xF0\x9F\x98\x80\xE5";
    bool changed = false;
    EXPECT_EQ(hex(validUtf8(in, &changed)),
              "61efbfbdefbfbdefbfbd62efbfbd63efbfbdefbfbd64efbfbdefbfbdefbfbd65efbfbdefbfbd66efbfbdefbfbd67efbfbdefbfbd68f09f9880efbfbd");
    EXPECT_TRUE(changed);
}

TEST(Utf8, ValidTextIsKeptByteForByte)
{
    const std::string in = "Hüfte \xE2\x86\x92 \xF0\x9F\x98\x80 plain";
    bool changed = true;
    EXPECT_EQ(validUtf8(in, &changed), in);
    EXPECT_FALSE(changed);
    EXPECT_EQ(validUtf8(""), "");
}

}  // namespace
}  // namespace kinema::detail
