#include "editor/background_job.h"

#include <QEventLoop>
#include <QProgressDialog>
#include <QThread>
#include <QTimer>

namespace kinema::editor {

bool runJob(QWidget* parent, const QString& label, std::function<void(const JobState&)> work, const std::shared_ptr<JobState>& state)
{
    // The thread holds the state and the work: after a cancel it finishes on its own and
    // deletes itself, touching nothing of the GUI's.
    QThread* thread = QThread::create([state, work = std::move(work)] {
        try {
            work(*state);
        } catch (...) {
            state->error = std::current_exception();
        }
    });
    QEventLoop loop;
    QProgressDialog progress(label, QObject::tr("Cancel"), 0, 0, parent);  // busy: the work has no steps to count
    progress.setWindowModality(Qt::WindowModal);
    progress.setObjectName(QStringLiteral("jobProgress"));
    bool finished = false;
    // Shown after 300 ms: quick work never flashes a dialog. (QProgressDialog's own
    // minimumDuration only starts counting at a setValue, which busy work never calls.)
    QTimer::singleShot(300, &progress, [&] {
        if (!finished) progress.show();
    });
    QObject::connect(thread, &QThread::finished, &loop, [&] {
        finished = true;
        loop.quit();
    });
    QObject::connect(&progress, &QProgressDialog::canceled, &loop, [&] {
        state->cancelled = true;
        loop.quit();
    });
    QObject::connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    thread->start();
    loop.exec();
    progress.reset();
    if (!finished) return false;
    if (state->error) std::rethrow_exception(state->error);
    return true;
}

}  // namespace kinema::editor
