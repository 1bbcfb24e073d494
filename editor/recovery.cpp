#include "editor/recovery.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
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
    // The documents are what matter: an editor killed between writing its first .kinema
    // and the .json beside it leaves a document without meta, and that work is offered too
    // (as untitled, dated by the file's time).
    std::vector<RecoveryFile> out;
    const QDir dir(folder_);
    const QString prefix = QStringLiteral("recovery-");
    const QString suffix = QStringLiteral(".kinema");
    for (const QString& name : dir.entryList({QStringLiteral("recovery-*.kinema")}, QDir::Files)) {
        bool number = false;
        const qint64 pid = name.mid(prefix.size(), name.size() - prefix.size() - suffix.size()).toLongLong(&number);
        if (!number || pid == pid_ || running(pid)) continue;  // ours, or another editor's that is still open
        RecoveryFile f;
        f.pid = pid;
        f.documentFile = dir.filePath(name);
        f.metaFile = dir.filePath(QStringLiteral("recovery-%1.json").arg(pid));
        f.saved = QFileInfo(f.documentFile).lastModified().toUTC();
        QFile file(f.metaFile);
        if (file.open(QIODevice::ReadOnly) && file.size() <= (1 << 20)) {
            const QJsonObject meta = QJsonDocument::fromJson(file.readAll()).object();
            if (meta.value(QStringLiteral("pid")).toInteger() == pid) {
                f.originalPath = meta.value(QStringLiteral("document")).toString();
                const QDateTime saved = QDateTime::fromString(meta.value(QStringLiteral("saved")).toString(), Qt::ISODateWithMs);
                if (saved.isValid()) f.saved = std::max(f.saved, saved);
            }
        }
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
