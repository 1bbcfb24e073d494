#include "io/detail/node_names.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace kinema::gltf {

std::string sanitizeNodeName(const std::string& name)
{
    std::string out;
    for (char c : name) {
        if (c == '[' || c == ']' || c == '.' || c == ':' || c == '/') continue;
        out += std::isspace(static_cast<unsigned char>(c)) ? '_' : c;
    }
    return out;
}

namespace {
// "base_12" -> "base"; "" when the name has no _<digits> suffix.
std::string suffixBase(const std::string& name)
{
    const auto underscore = name.find_last_of('_');
    if (underscore == std::string::npos || underscore == 0 || underscore + 1 == name.size()) return {};
    for (std::size_t i = underscore + 1; i < name.size(); ++i)
        if (!std::isdigit(static_cast<unsigned char>(name[i]))) return {};
    return name.substr(0, underscore);
}
}  // namespace

UniqueNames uniqueNodeNames(const std::vector<std::string>& names, const std::vector<std::string>& others)
{
    // Names of other objects as the loader sees them; those used more than once get
    // "_1", "_2", ... from the loader, so no node may be called <such a name>_<digits>.
    std::set<std::string> taken, duplicated;
    for (const auto& o : others)
        if (!taken.insert(sanitizeNodeName(o)).second) duplicated.insert(sanitizeNodeName(o));
    auto acceptable = [&](const std::string& n) {
        return !n.empty() && !taken.count(n) && !duplicated.count(suffixBase(n));
    };
    UniqueNames out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string& original = names[i];
        std::string candidate = sanitizeNodeName(original);
        if (!acceptable(candidate)) {
            const std::string stem = candidate.empty() ? "node" : candidate;
            for (int k = 1;; ++k) {
                candidate = stem + "_" + std::to_string(k);
                if (acceptable(candidate) && std::find(names.begin() + static_cast<long>(i) + 1, names.end(), candidate) == names.end())
                    break;
            }
        }
        if (candidate != original)
            out.changes.push_back("node " + std::to_string(i) + ": \"" + original + "\" written as \"" + candidate + "\"");
        taken.insert(candidate);
        out.names.push_back(candidate);
    }
    return out;
}

}  // namespace kinema::gltf
