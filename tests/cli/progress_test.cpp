// cli/progress.h's ProgressBar itself, drawing into a temporary file instead of a terminal.
// KINEMA_PROGRESS_DELAY_MS=0 lets the redraw thread start at once, which is the case that
// raced in CI: the thread woke before main() had named a step and drew a bar with no label.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "cli/progress.h"

namespace kinema::cli {
namespace {

std::string contents(std::FILE* file)
{
    std::fflush(file);
    std::rewind(file);
    std::string text;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
    return text;
}

// The bars drawn: the text between each '\r' and the erase-to-end "\033[K" after it.
std::vector<std::string> barsIn(const std::string& text)
{
    std::vector<std::string> bars;
    for (std::size_t at = text.find('\r'); at != std::string::npos; at = text.find('\r', at + 1)) {
        const std::size_t end = text.find("\033[K", at);
        if (end == std::string::npos) break;
        if (end > at + 1) bars.push_back(text.substr(at + 1, end - at - 1));
    }
    return bars;
}

struct NoDelay {
    NoDelay() { ::setenv("KINEMA_PROGRESS_DELAY_MS", "0", 1); }
    ~NoDelay() { ::unsetenv("KINEMA_PROGRESS_DELAY_MS"); }
};

TEST(ProgressBar, DrawsNothingUntilTheFirstStepIsNamed)
{
    const NoDelay noDelay;
    std::FILE* file = std::tmpfile();
    ASSERT_NE(file, nullptr);
    {
        ProgressBar bar("kinema-cli info", true, file);
        // Three redraw periods pass with no step: a bar then would have an empty label.
        std::this_thread::sleep_for(std::chrono::milliseconds(350));
        bar.step("reading demo.kinema", 0, 0.5);
        bar.finish();
    }
    const std::string text = contents(file);
    std::fclose(file);
    const std::vector<std::string> bars = barsIn(text);
    ASSERT_FALSE(bars.empty()) << "work past the delay shows its bar at least once: " << text;
    for (const std::string& b : bars)
        EXPECT_EQ(b.rfind("kinema-cli info: reading demo.kinema [", 0), 0u) << "a bar drawn without its step: " << b;
    EXPECT_EQ(text.substr(text.size() - 4), "\r\033[K") << "the bar is erased at the end";
}

TEST(ProgressBar, ABarWithNoStepEverNamedIsNeverDrawn)
{
    const NoDelay noDelay;
    std::FILE* file = std::tmpfile();
    ASSERT_NE(file, nullptr);
    {
        ProgressBar bar("kinema-cli info", true, file);
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    EXPECT_EQ(contents(file), "");
    std::fclose(file);
}

TEST(ProgressBar, TheLineShowsTheStepsShareOfTheWhole)
{
    // Hand calculation: the step covers [0.5, 1] and is half done, so the whole is 0.75:
    // floor(0.75 * 24) = 18 of the bar's 24 cells are filled, and it reads 75%.
    ProgressBar bar("kinema-cli import", false);
    bar.step("writing big.kinema", 0.5, 1);
    bar.update(0.5);
    EXPECT_EQ(bar.line(3.44), "kinema-cli import: writing big.kinema [" + std::string(18, '#') + std::string(6, '-') +
                                  "]  75%  3.4 s");
    bar.update(7);  // clamped to the step's end
    EXPECT_EQ(bar.line(0), "kinema-cli import: writing big.kinema [" + std::string(24, '#') + "] 100%  0.0 s");
}

}  // namespace
}  // namespace kinema::cli
