#include "tests/conformance/node_runner.h"

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace kinema::conformance {

namespace fs = std::filesystem;

namespace {

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// POSIX shell single-quoting.
std::string quoted(const std::string& text)
{
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

void requireEnvironment(const fs::path& harness, const fs::path& script)
{
    const std::string node = KINEMA_NODE;
    if (node.empty() || node.ends_with("-NOTFOUND") || !fs::exists(node))
        throw std::runtime_error(
                "Node.js is required for the three.js conformance tests but was not found (KINEMA_NODE='" + node +
                "'). Install Node 20+ and re-run cmake, or use `make test`.");
    const fs::path three = harness / "node_modules" / "three" / "package.json";
    if (!fs::exists(three))
        throw std::runtime_error("three.js is not installed: " + three.string() + " is missing. Run `npm ci` in " +
                harness.string() + " (or `make test`, which does it).");
    if (readText(three).find("\"version\": \"0.187.0\"") == std::string::npos)
        throw std::runtime_error(three.string() +
                " is not three 0.187.0 (r187), the version these tests pin. Run `npm ci` in " + harness.string() + ".");
    if (!fs::exists(script)) throw std::runtime_error("conformance script missing: " + script.string());
}

fs::path freshWorkDir()
{
    static std::atomic<int> counter{0};
    const fs::path dir = fs::temp_directory_path() /
            ("kinema-conformance-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace

nlohmann::json runThree(const std::string& script, const nlohmann::json& request)
{
    const fs::path harness = KINEMA_CONFORMANCE_DIR;
    const fs::path scriptPath = harness / script;
    requireEnvironment(harness, scriptPath);

    const fs::path dir = freshWorkDir();
    const fs::path requestFile = dir / "request.json", responseFile = dir / "response.json",
                   errFile = dir / "stderr.txt";
    std::ofstream(requestFile) << request.dump();

    const std::string command = quoted(KINEMA_NODE) + " " + quoted(scriptPath.string()) + " " +
            quoted(requestFile.string()) + " " + quoted(responseFile.string()) + " 2> " + quoted(errFile.string());
    const int status = std::system(command.c_str());
    if (status != 0 || !fs::exists(responseFile))
        throw std::runtime_error("node " + script + " failed (status " + std::to_string(status) + "; request kept in " +
                requestFile.string() + "):\n" + readText(errFile));

    nlohmann::json response;
    try {
        response = nlohmann::json::parse(readText(responseFile));
    } catch (const nlohmann::json::exception& error) {
        throw std::runtime_error(
                "node " + script + " wrote unreadable JSON to " + responseFile.string() + ": " + error.what());
    }
    fs::remove_all(dir);
    return response;
}

}  // namespace kinema::conformance
