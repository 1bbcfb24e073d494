#include "cli/args.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace kinema::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& valued, const std::set<std::string>& flags)
{
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (a.size() > 2 && a.rfind("--", 0) == 0) {
            std::string key = a.substr(2), val;
            const auto eq = key.find('=');
            if (eq != std::string::npos) {
                val = key.substr(eq + 1);
                key = key.substr(0, eq);
            }
            if (valued.count(key)) {
                if (eq == std::string::npos) {
                    if (i + 1 >= argv.size()) throw UsageError("--" + key + " needs a value");
                    val = argv[++i];
                }
                values_[key] = val;
            } else if (flags.count(key) && eq == std::string::npos) {
                values_[key] = "";
            } else {
                throw UsageError("unknown option --" + key);
            }
        } else if (a.size() > 1 && a[0] == '-' && a != "-" && !std::isdigit(static_cast<unsigned char>(a[1]))) {
            if (a == "-o" && valued.count("output")) {
                if (i + 1 >= argv.size()) throw UsageError("-o needs a value");
                values_["output"] = argv[++i];
            } else {
                throw UsageError("unknown option " + a);
            }
        } else {
            positional_.push_back(a);
        }
    }
}

std::optional<std::string> Args::value(const std::string& option) const
{
    auto it = values_.find(option);
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

bool endsWith(const std::string& s, const std::string& suffix)
{
    return s.size() >= suffix.size() && std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
               return std::tolower(static_cast<unsigned char>(b)) == a;
           });
}

double parseNumber(const std::string& text, const std::string& option)
{
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
        throw UsageError("--" + option + ": \"" + text + "\" is not a number");
    return v;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option)
{
    std::vector<double> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto comma = text.find(',', start);
        const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        out.push_back(parseNumber(item, option));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

}  // namespace kinema::cli
