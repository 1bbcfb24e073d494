#pragma once
// Long operations (import, export, bake, Fix all) run off the GUI thread while a progress
// dialog with Cancel shows. The work gets copies of immutable document values (model/cow.h
// shares them safely between threads) and returns a value; the GUI thread takes the value
// only when the work finished and was not cancelled, so a cancel or an error leaves the
// document as it was. Cancel cannot stop a running import or export part-way: the work runs
// on and its result is dropped (an export writes its files only if not cancelled by then).
#include <QString>

#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

class QWidget;

namespace kinema::editor {

struct JobState {
    std::atomic<bool> cancelled{false};
    std::exception_ptr error;
};

// Runs `work` on a worker thread with a modal progress dialog titled `label` (shown after
// 300 ms). Returns false if the user cancelled; rethrows what the work threw.
bool runJob(QWidget* parent, const QString& label, std::function<void(const JobState&)> work,
            const std::shared_ptr<JobState>& state);

template <class T>
std::optional<T> runInBackground(QWidget* parent, const QString& label, std::function<T(const std::atomic<bool>& cancelled)> work)
{
    auto state = std::make_shared<JobState>();
    auto result = std::make_shared<std::optional<T>>();
    if (!runJob(parent, label, [work = std::move(work), result](const JobState& s) { *result = work(s.cancelled); }, state))
        return std::nullopt;
    return std::move(*result);
}

}  // namespace kinema::editor
