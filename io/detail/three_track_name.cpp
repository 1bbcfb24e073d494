#include "io/detail/three_track_name.h"

#include <array>
#include <regex>

namespace kinema::detail {

namespace {
// PropertyBinding's pieces: WC = a word character (not reserved), WCOD = the same with '.'.
const std::regex& trackRe()
{
    static const std::string wc = R"([^\[\]\.:\/])";
    static const std::string wcod = R"([^\[\]:\/])";
    static const std::regex re("^((?:" + wc + "+[\\/:])*)" +  // directories (unused)
                               "(" + wcod + "+)?" +            // node
                               "(?:\\.(" + wc + "+)(?:\\[(.+)\\])?)?" +  // object[index]
                               "\\.(" + wc + "+)(?:\\[(.+)\\])?$",       // property[index]
                               std::regex::ECMAScript);
    return re;
}

constexpr std::array<std::string_view, 4> kSupportedObjectNames = {"material", "materials", "bones", "map"};
}  // namespace

std::optional<ThreeTrackName> parseThreeTrackName(std::string_view name)
{
    if (name.size() > 4096) return std::nullopt;
    const std::string text(name);
    std::smatch m;
    if (!std::regex_match(text, m, trackRe())) return std::nullopt;
    auto group = [&](std::size_t i) -> std::optional<std::string> {
        if (!m[i].matched) return std::nullopt;
        return m[i].str();
    };
    ThreeTrackName out{group(2), group(3), group(4), m[5].str(), group(6)};
    if (out.nodeName) {
        const std::size_t lastDot = out.nodeName->rfind('.');
        if (lastDot != std::string::npos) {
            const std::string object = out.nodeName->substr(lastDot + 1);
            for (std::string_view supported : kSupportedObjectNames)
                if (object == supported) {
                    out.nodeName = out.nodeName->substr(0, lastDot);
                    out.objectName = object;
                    break;
                }
        }
    }
    if (out.propertyName.empty()) return std::nullopt;
    return out;
}

}  // namespace kinema::detail
