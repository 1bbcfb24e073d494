#include "cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace kinema::cli {

namespace {
// Nothing for work shorter than this. KINEMA_PROGRESS_DELAY_MS changes it, for the test that
// runs a quick command in a pseudo-terminal (tests/cli/progress_cli_test.cpp).
std::chrono::milliseconds delay()
{
    if (const char* ms = std::getenv("KINEMA_PROGRESS_DELAY_MS")) return std::chrono::milliseconds(std::atol(ms));
    return std::chrono::seconds(1);
}
constexpr auto kRedraw = std::chrono::milliseconds(100);
constexpr int kWidth = 24;

std::unique_ptr<ProgressBar>& current()
{
    static std::unique_ptr<ProgressBar> bar;
    return bar;
}
}  // namespace

ProgressBar::ProgressBar(std::string command, bool enabled, std::FILE* out)
    : command_(std::move(command)), enabled_(enabled), out_(out), start_(std::chrono::steady_clock::now())
{
    if (enabled_) thread_ = std::thread([this] { run(); });
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::step(std::string what, double from, double to)
{
    const std::lock_guard lock(mutex_);
    what_ = std::move(what);
    from_ = from;
    to_ = to;
    fraction_ = 0;
}

void ProgressBar::update(double fraction)
{
    const std::lock_guard lock(mutex_);
    fraction_ = std::clamp(fraction, 0.0, 1.0);
}

ProgressFn ProgressBar::callback()
{
    return [this](double fraction) { update(fraction); };
}

std::string ProgressBar::line(double seconds) const
{
    const std::lock_guard lock(mutex_);
    const double whole = std::clamp(from_ + (to_ - from_) * fraction_, 0.0, 1.0);
    const int filled = static_cast<int>(std::floor(whole * kWidth));
    std::string text = command_ + ": " + what_ + " [" + std::string(static_cast<std::size_t>(filled), '#') +
                       std::string(static_cast<std::size_t>(kWidth - filled), '-') + "] ";
    char figures[48];
    std::snprintf(figures, sizeof figures, "%3d%%  %.1f s", static_cast<int>(std::floor(whole * 100)), seconds);
    return text + figures;
}

double ProgressBar::elapsed() const
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::draw(double seconds)
{
    // \r: back to the start of the line; \033[K: erase what a longer line left.
    const std::string text = "\r" + line(seconds) + "\033[K";
    std::fputs(text.c_str(), out_);
    std::fflush(out_);
    drawn_ = true;
}

void ProgressBar::run()
{
    std::unique_lock lock(mutex_);
    if (wake_.wait_for(lock, delay(), [this] { return stop_; })) return;
    while (!stop_) {
        // A bar with no step named yet says nothing: it waits for the command's first step
        // (with KINEMA_PROGRESS_DELAY_MS=0 the thread can wake before main() names one).
        if (!what_.empty()) {
            lock.unlock();
            draw(elapsed());
            lock.lock();
        }
        wake_.wait_for(lock, kRedraw, [this] { return stop_; });
    }
}

void ProgressBar::finish()
{
    bool named = false;  // a bar with no step named yet is not drawn (run())
    {
        const std::lock_guard lock(mutex_);
        if (stop_) return;
        stop_ = true;
        named = !what_.empty();
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
    // Work that outlasted the delay shows its bar at least once, even if it ended between
    // two redraws.
    if (enabled_ && named && !drawn_ && elapsed() >= std::chrono::duration<double>(delay()).count()) draw(elapsed());
    if (drawn_) {
        std::fputs("\r\033[K", out_);
        std::fflush(out_);
    }
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressBar& progress()
{
    if (!current()) current() = std::make_unique<ProgressBar>("kinema-cli", false);
    return *current();
}

void startProgress(const std::string& command, bool enabled)
{
    current() = std::make_unique<ProgressBar>("kinema-cli " + command, enabled);
}

void stopProgress()
{
    if (current()) current()->finish();
}

}  // namespace kinema::cli
