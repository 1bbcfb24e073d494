#pragma once
// runCommand for the commands that print one JSON value (kinema-cli --json, the Node
// scripts): the parsed output, or an exception naming the command (its first 400
// characters), its exit status and its standard error.
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "run_command.h"

namespace kinema::conformance {

inline nlohmann::json runJson(const std::string& command)
{
    const CommandResult r = runCommand(command);
    if (r.status != 0) throw std::runtime_error(command.substr(0, 400) + "\nexit " + std::to_string(r.status) + ": " + r.err);
    return nlohmann::json::parse(r.out);
}

}  // namespace kinema::conformance
