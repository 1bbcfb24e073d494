#pragma once
// kinema-cli's progress bar on standard error (docs/USER-GUIDE.md "kinema-cli"):
//
//   kinema-cli import: writing big.kinema [##############----------]  58%  3.4 s
//
// Drawn only when standard error is a terminal (isatty) and --quiet was not given, and only
// once the work has lasted a second: quick commands, pipes and logs see nothing. A thread
// redraws it every 100 ms from the latest figure, so it moves even through a step that
// reports no fraction of its own; the line is erased when the work ends.
//
// Commands mark their steps (reading, exporting, writing) as parts of the whole; a step
// that knows how far it is gives its fraction through `update` or as a ProgressFn.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace kinema::cli {

using ProgressFn = std::function<void(double fraction)>;  // in [0, 1], of the current step

class ProgressBar {
public:
    ProgressBar(std::string command, bool enabled, std::FILE* out = stderr);
    ~ProgressBar();
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    // The next step, `what`, covers [from, to] of the whole work.
    void step(std::string what, double from, double to);
    // How far the current step is, in [0, 1].
    void update(double fraction);
    ProgressFn callback();
    // Erases the bar if it was drawn; no more drawing after this.
    void finish();

    bool enabled() const { return enabled_; }
    // What the bar would show now (for tests): "import: writing a.kinema [###---]  50%".
    std::string line(double seconds) const;

private:
    void run();
    void draw(double seconds);
    double elapsed() const;

    std::string command_;
    bool enabled_;
    std::FILE* out_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::string what_;
    double from_ = 0, to_ = 1, fraction_ = 0;
    bool stop_ = false;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
    std::thread thread_;
};

// Whether standard error is a terminal.
bool stderrIsTerminal();

// The bar of this run (main() starts it; a disabled bar until then), so that commands and
// the shared loader mark their steps without passing it around.
ProgressBar& progress();
void startProgress(const std::string& command, bool enabled);
void stopProgress();

}  // namespace kinema::cli
