#include "editor/recovery.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

#include <algorithm>
#include <cerrno>

#include <sys/types.h>
#include <signal.h>

#include "io/atomic_file.h"

namespace kinema::editor {

namespace {
bool running(qint64 pid)
{
    // kill(pid, 0) asks whether the process exists without sending anything; EPERM means
    // it exists but belongs to another user.
    return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}
}  // namespace

Recovery::Recovery(QString folder, qint64 pid)
    : folder_(folder.isEmpty() ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery")
                               : std::move(folder)),
      pid_(pid ? pid : QCoreApplication::applicationPid())
{
}

QString Recovery::documentFile() const { return folder_ + QStringLiteral("/recovery-%1.kinema").arg(pid_); }

void Recovery::write(const std::string& text, const QString& originalPath) const
{
    QDir().mkpath(folder_);
    writeFileAtomically(documentFile().toStdString(), text);
    const QJsonObject meta{{QStringLiteral("document"), originalPath},
                           {QStringLiteral("pid"), pid_},
                           {QStringLiteral("saved"), QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs)}};
    const QString metaFile = folder_ + QStringLiteral("/recovery-%1.json").arg(pid_);
    writeFileAtomically(metaFile.toStdString(), QJsonDocument(meta).toJson().toStdString());
}

void Recovery::remove() const
{
    QFile::remove(folder_ + QStringLiteral("/recovery-%1.json").arg(pid_));
    QFile::remove(documentFile());
}

std::vector<RecoveryFile> Recovery::orphans() const
{
    std::vector<RecoveryFile> out;
    const QDir dir(folder_);
    for (const QString& name : dir.entryList({QStringLiteral("recovery-*.json")}, QDir::Files)) {
        RecoveryFile f;
        f.metaFile = dir.filePath(name);
        QFile file(f.metaFile);
        if (!file.open(QIODevice::ReadOnly) || file.size() > (1 << 20)) continue;
        const QJsonObject meta = QJsonDocument::fromJson(file.readAll()).object();
        f.pid = meta.value(QStringLiteral("pid")).toInteger();
        if (f.pid == pid_ || running(f.pid)) continue;  // ours, or another editor's that is still open
        f.documentFile = dir.filePath(QStringLiteral("recovery-%1.kinema").arg(f.pid));
        if (!QFile::exists(f.documentFile)) continue;
        f.originalPath = meta.value(QStringLiteral("document")).toString();
        f.saved = QDateTime::fromString(meta.value(QStringLiteral("saved")).toString(), Qt::ISODateWithMs);
        out.push_back(f);
    }
    std::sort(out.begin(), out.end(), [](const RecoveryFile& a, const RecoveryFile& b) { return a.saved > b.saved; });
    return out;
}

void Recovery::discard(const RecoveryFile& file)
{
    QFile::remove(file.metaFile);
    QFile::remove(file.documentFile);
}

}  // namespace kinema::editor
