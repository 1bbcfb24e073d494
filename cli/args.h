#pragma once
// A small argument reader for kinema-cli subcommands: positional arguments and
// "--name value" / "--flag" options. Unknown options are errors.
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinema::cli {

// A bad argument: exit status 2 with this message.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class Args {
public:
    // `valued` options take a value, `flags` do not.
    Args(const std::vector<std::string>& argv, const std::set<std::string>& valued, const std::set<std::string>& flags);

    const std::vector<std::string>& positional() const { return positional_; }
    bool has(const std::string& option) const { return values_.count(option) > 0; }
    std::optional<std::string> value(const std::string& option) const;

private:
    std::vector<std::string> positional_;
    std::map<std::string, std::string> values_;
};

// Whether `s` ends with `suffix` (given in lower case), in any case: "Walk.KINEMA" ends with ".kinema".
bool endsWith(const std::string& s, const std::string& suffix);

double parseNumber(const std::string& text, const std::string& option);
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

}  // namespace kinema::cli
