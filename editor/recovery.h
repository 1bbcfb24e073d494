#pragma once
// Autosave and crash recovery. While a document has unsaved changes the editor writes it
// every N seconds (a setting, 60 by default) to a recovery file of its own under
// QStandardPaths::AppDataLocation/recovery, atomically like a save (temporary file, fsync,
// rename), so a crash at any moment leaves the previous autosave or the new one. A clean
// quit, a save and a discard remove it. On start, a recovery file whose editor is no longer
// running (a crash, a kill) is offered: Restore or Discard.
//
// Files: recovery-<pid>.kinema (the document) and recovery-<pid>.json ({"document": the
// path it belongs to, "pid", "saved": ISO time}). The .json is written after the .kinema,
// so a .json always describes a complete document; a .kinema without its .json (a kill
// between the two writes) is still offered, as an untitled document.
#include <QDateTime>
#include <QString>

#include <vector>

namespace kinema {
struct Document;
}

namespace kinema::editor {

struct RecoveryFile {
    QString documentFile;  // the recovery .kinema
    QString metaFile;      // its .json
    QString originalPath;  // the document's own file ("" for an untitled one)
    QDateTime saved;
    qint64 pid = 0;
};

class Recovery {
public:
    // `folder` "" means QStandardPaths::AppDataLocation + "/recovery".
    explicit Recovery(QString folder = {}, qint64 pid = 0);

    const QString& folder() const { return folder_; }
    QString documentFile() const;
    // Writes `text` (a .kinema document, toKinemaJson) and the meta file; throws IoError.
    // Safe to call from a worker thread.
    void write(const std::string& text, const QString& originalPath) const;
    // Removes this editor's recovery files, if any.
    void remove() const;
    // Recovery files of editors that are not running any more, newest first.
    std::vector<RecoveryFile> orphans() const;
    static void discard(const RecoveryFile& file);

private:
    QString folder_;
    qint64 pid_ = 0;
};

}  // namespace kinema::editor
