#pragma once
// Runs a shell command and returns its exit status, stdout and stderr (each in a file of
// its own, so tests running in parallel never share output).
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace kinema::conformance {

struct CommandResult {
    int status = -1;
    std::string out, err;
};

inline std::string shellQuote(const std::string& s)
{
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

inline CommandResult runCommand(const std::string& command)
{
    static std::atomic<int> counter{0};
    const std::string base = ::testing::TempDir() + "/cmd-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    const int raw = std::system((command + " >" + base + ".out 2>" + base + ".err").c_str());
    auto slurp = [](const std::string& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    CommandResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

inline std::string kinemaCli(const std::string& args) { return shellQuote(KINEMA_CLI) + " " + args; }
inline std::string nodeScript(const std::string& script, const std::string& args)
{
    // A script that three.js sends into an endless loop fails after 5 minutes, not at ctest's timeout.
    return "timeout -k 10 300 " + shellQuote(KINEMA_NODE) + " " + shellQuote(std::string(KINEMA_CONFORMANCE_DIR) + "/" + script) + " " + args;
}

}  // namespace kinema::conformance
