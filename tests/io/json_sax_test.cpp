// io/detail/json_sax.h against nlohmann::json::parse, the reader it stands in for: every
// text one accepts the other accepts with the same value (types included, by dump()), and
// every text one refuses the other refuses. Hand cases for each rule of RFC 8259, then
// every prefix and every one-byte change of a small document with all of JSON's parts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/detail/json_dom.h"

namespace kinema::detail {
namespace {

using nlohmann::json;

struct Read {
    bool ok = false;
    std::string dump;
    std::optional<JsonSyntaxError> error;
};

Read ours(const std::string& text)
{
    json value;
    Read r;
    r.error = parseJsonDom(text, value);
    r.ok = !r.error;
    if (r.ok) r.dump = value.dump();
    return r;
}

Read theirs(const std::string& text)
{
    Read r;
    const json value = json::parse(text, nullptr, false);
    r.ok = !value.is_discarded();
    if (r.ok) r.dump = value.dump();
    return r;
}

void expectSame(const std::string& text)
{
    const Read a = ours(text), b = theirs(text);
    ASSERT_EQ(a.ok, b.ok) << "text: " << json(json::string_t(text.begin(), text.end())).dump(-1, ' ', true)
                          << (a.error ? "\nours: " + a.error->what : std::string("\nours accepted it"));
    if (a.ok) {
        EXPECT_EQ(a.dump, b.dump) << text;
    }
}

TEST(JsonSax, AcceptsAndRefusesAsNlohmannDoes)
{
    const std::vector<std::string> texts = {
        // values
        "0", "-0", "1", "-1", "12.5", "-0.0", "1e5", "1E+5", "1e-5", "2.5E-3", "1e-400", "4.9e-324", "1.7976931348623157e308",
        "18446744073709551615", "18446744073709551616", "-9223372036854775808", "-9223372036854775809",
        "123456789012345678901234567890", "0.1", "3.141592653589793238462643383279", "true", "false", "null",
        "\"\"", "\"abc\"", "\"\\\"\\\\\\/\\b\\f\\n\\r\\t\"", "\"\\u0041\\u00e9\\u20ac\"", "\"\\ud83d\\ude00\"", "\"\\u0000\"",
        "\"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"", "[]", "{}", "[[]]", "[1,2,3]", "{\"a\":1,\"b\":[true,null]}",
        " \t\r\n[ 1 , { \"k\" : \"v\" } ] \n", "{\"a\":1,\"a\":2}",
        // numbers refused
        "01", "-01", "1.", ".5", "+1", "1e", "1e+", "-", "--1", "1.e5", "0x10", "1e999", "-1e999", "Infinity", "NaN",
        // structure refused
        "", " ", "[", "]", "{", "}", "[1,]", "[,1]", "[1 2]", "{\"a\" 1}", "{\"a\":}", "{,}", "{\"a\":1,}", "{1:2}",
        "{'a':1}", "[1]]", "[1]x", "1 2", "{\"a\":1}}", "[\"a\"\"b\"]",
        // literals refused
        "tru", "nul", "fals", "True", "nulll", "[truefalse]",
        // strings refused
        "\"abc", "\"a\nb\"", "\"\t\"", "\"\\x\"", "\"\\u12\"", "\"\\u12g4\"", "\"\\ud83d\"", "\"\\ude00\"", "\"\\ud83d\\u0041\"",
        "\"\xc0\x80\"", "\"\xed\xa0\x80\"", "\"\xf5\x80\x80\x80\"", "\"\xf4\x90\x80\x80\"", "\"\xe0\x80\xaf\"", "\"\x80\"",
        "\"\xc3\"", "\"\xe2\x82\"", "\"\xff\"",
        // a UTF-8 byte order mark is skipped at the start only (fuzz_json_sax's second find:
        // a validator test file begins with one)
        "\xEF\xBB\xBF{\"a\":1}", "\xEF\xBB\xBF", "\xEF\xBB", " \xEF\xBB\xBF" "1", "[\xEF\xBB\xBF" "1]",
    };
    for (const std::string& text : texts) expectSame(text);
}

TEST(JsonSax, EveryPrefixAndEveryOneByteChangeOfADocument)
{
    const std::string doc =
        "{\"format\": \"kinema\", \"version\": 4, \"name\": \"caf\xc3\xa9 \\u00e9\\ud83d\\ude00\\n\",\n"
        " \"clips\": [{\"time\": [0, 0.5, 1e-3, -2.5E+2, 18446744073709551616], \"value\": [-0, 1, 2.25],\n"
        "   \"on\": true, \"off\": false, \"none\": null, \"empty\": [], \"nothing\": {}}]}";
    ASSERT_TRUE(theirs(doc).ok);
    std::size_t accepted = 0;
    for (std::size_t n = 0; n <= doc.size(); ++n) expectSame(doc.substr(0, n));
    const std::string replacements = std::string("\"\\,:{}[]0-.eE \x80\xff") + '\0';
    for (std::size_t i = 0; i < doc.size(); ++i) {
        for (char c : replacements) {
            std::string changed = doc;
            changed[i] = c;
            expectSame(changed);
            if (::testing::Test::HasFatalFailure()) return;
            accepted += theirs(changed).ok;
        }
    }
    // The changes are not all refusals (a digit for a digit, a space for a space, ...).
    EXPECT_GT(accepted, 100u);
}

TEST(JsonSax, ANulByteIsAnErrorWhereNlohmannEndsTheText)
{
    // fuzz_json_sax's first find: nlohmann reads "55\0..." as 55, having taken the NUL for
    // the end of the input. RFC 8259 allows no NUL outside a string (and none unescaped
    // inside one), so this reader refuses it, at the NUL.
    const std::string text("55\0garbage", 10);
    EXPECT_TRUE(theirs(text).ok);
    const Read r = ours(text);
    ASSERT_FALSE(r.ok);
    EXPECT_EQ(r.error->byte, 3u);
    EXPECT_FALSE(ours(std::string("[1,\0]", 5)).ok);
    EXPECT_FALSE(ours(std::string("\"a\0b\"", 5)).ok);
}

// Inputs fuzz_json_sax found (fuzz/regressions/json_sax): each read as its fuzzer reads it.
TEST(JsonSax, TheFuzzersFindsReadAsTheFuzzerWants)
{
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(KINEMA_SOURCE_DIR) / "fuzz" / "regressions" / "json_sax";
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(folder)) {
        std::ifstream in(e.path(), std::ios::binary);
        const std::string text(std::istreambuf_iterator<char>(in), {});
        SCOPED_TRACE(e.path().string());
        const Read a = ours(text), b = theirs(text);
        if (a.ok) {
            EXPECT_TRUE(b.ok);
            EXPECT_EQ(a.dump, b.dump);
        } else if (b.ok) {
            ASSERT_LE(a.error->byte, text.size());
            EXPECT_EQ(text[a.error->byte - 1], '\0') << "refused what nlohmann reads, not at a NUL: " << a.error->what;
        }
        ++n;
    }
    EXPECT_GE(n, 1u);
}

TEST(JsonSax, PositionsAndOverflow)
{
    // One past the offending character, as nlohmann counts: "{\"a\": 1," is 8 characters
    // and the second ',' is the 9th.
    json value;
    const auto error = parseJsonDom("{\"a\": 1,,}", value);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->byte, 9u);
    EXPECT_FALSE(error->overflow);

    json other;
    const auto overflow = parseJsonDom("[1, 1e999]", other);
    ASSERT_TRUE(overflow);
    EXPECT_TRUE(overflow->overflow);
    EXPECT_EQ(overflow->what, "number overflow parsing '1e999'");
}

}  // namespace
}  // namespace kinema::detail
