#pragma once
// Running the real kinema-cli from a test: its exit status, stdout and stderr (through the
// conformance tests' runCommand, which gives every run files of its own).
#include <string>

#include <gtest/gtest.h>

#include "tests/conformance/run_command.h"

namespace kinema::clitest {

using Result = conformance::CommandResult;

inline std::string slurp(const std::string& path)
{
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// "<TempDir>/<prefix>-<test name>-<pid>-<name>": ctest runs tests in parallel.
inline std::string temp(const std::string& prefix, const std::string& name)
{
    return ::testing::TempDir() + "/" + prefix + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" +
           std::to_string(::getpid()) + "-" + name;
}

// kinema-cli with `args` (already shell-quoted where needed).
inline Result cli(const std::string& args) { return conformance::runCommand(std::string(KINEMA_CLI) + " " + args); }

}  // namespace kinema::clitest
