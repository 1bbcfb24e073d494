// kinema-cli's progress bar (cli/progress.h): drawn on standard error when it is a terminal,
// never when it is a pipe or a file, never with --quiet. The real kinema-cli runs in a
// pseudo-terminal (forkpty) and with its output in a pipe. KINEMA_PROGRESS_DELAY_MS=0 makes
// the bar appear for a quick command; without it, a command shorter than a second shows none.
#include <gtest/gtest.h>

#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>
#include <vector>

#include <fstream>
#include <sstream>

#include "tests/cli/cli_run.h"

namespace kinema {
namespace {

const std::string kDemo = std::string(KINEMA_SOURCE_DIR) + "/resources/demo.kinema";

struct TerminalRun {
    std::string output;  // stdout and stderr as the terminal got them
    int status = -1;
};

// kinema-cli `args` in a new pseudo-terminal, with KINEMA_PROGRESS_DELAY_MS set to `delay`
// (empty: unset).
TerminalRun inTerminal(const std::vector<std::string>& args, const std::string& delay)
{
    int master = -1;
    const pid_t pid = forkpty(&master, nullptr, nullptr, nullptr);
    if (pid < 0) return {"forkpty failed", -1};
    if (pid == 0) {
        if (delay.empty()) ::unsetenv("KINEMA_PROGRESS_DELAY_MS");
        else ::setenv("KINEMA_PROGRESS_DELAY_MS", delay.c_str(), 1);
        std::vector<char*> argv{const_cast<char*>(KINEMA_CLI)};
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(KINEMA_CLI, argv.data());
        ::_exit(127);
    }
    TerminalRun run;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(master, buffer, sizeof buffer);
        if (n > 0) run.output.append(buffer, static_cast<std::size_t>(n));
        else if (n < 0 && errno == EINTR) continue;
        else break;  // EIO once the child has closed the terminal
    }
    ::close(master);
    int status = 0;
    ::waitpid(pid, &status, 0);
    run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

bool hasBar(const std::string& text) { return text.find("kinema-cli info: reading") != std::string::npos && text.find("%") != std::string::npos; }

TEST(ProgressCli, ATerminalSeesTheBarAndItsErasure)
{
    const TerminalRun run = inTerminal({"info", kDemo}, "0");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_TRUE(hasBar(run.output)) << run.output;
    EXPECT_NE(run.output.find("\r\033[K"), std::string::npos) << "the bar is erased before the output";
    EXPECT_NE(run.output.find("clips"), std::string::npos) << run.output;  // info's own output still comes
}

TEST(ProgressCli, QuietHidesIt)
{
    const TerminalRun run = inTerminal({"info", kDemo, "--quiet"}, "0");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_FALSE(hasBar(run.output)) << run.output;
    EXPECT_EQ(run.output.find('\r' + std::string("kinema")), std::string::npos);
}

TEST(ProgressCli, QuickWorkShowsNone)
{
    // The demo loads in milliseconds, well under the one-second delay.
    const TerminalRun run = inTerminal({"info", kDemo}, "");
    ASSERT_EQ(run.status, 0) << run.output;
    EXPECT_FALSE(hasBar(run.output)) << run.output;
}

TEST(ProgressCli, APipeSeesNone)
{
    ::setenv("KINEMA_PROGRESS_DELAY_MS", "0", 1);
    const clitest::Result r = clitest::cli("info " + kDemo);
    ::unsetenv("KINEMA_PROGRESS_DELAY_MS");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find('%'), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
}

}  // namespace
}  // namespace kinema
