// The main window's files: New, Open (.kinema, .gltf, .glb, three.js .json, .bvh), Open Recent, drag and drop,
// Import Clips Into, Save, Save As, Export, the unsaved-changes prompt, autosave and
// recovery (docs/APPLICATION.md).
#include <QCloseEvent>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include "editor/background_job.h"
#include "editor/document_model.h"
#include "editor/export_dialog.h"
#include "editor/export_job.h"
#include "editor/main_window.h"
#include "editor/recovery.h"
#include "io/document_file.h"
#include "io/kinema_file.h"
#include "model/import_clips.h"

namespace kinema::editor {

namespace {
constexpr int kMaxRecent = 10;

// Import warnings and the "untitled" rule come from io/document_file.h, as in kinema-cli.
OpenedDocument load(const QString& path) { return openDocumentFile(path.toStdString()); }

bool openable(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("kinema") || suffix == QLatin1String("gltf") || suffix == QLatin1String("glb") ||
           suffix == QLatin1String("json") || suffix == QLatin1String("bvh");
}

// A non-modal window with text the user can read and copy (export reports, import warnings).
void showReport(QWidget* parent, const QString& title, const QString& text)
{
    auto* dialog = new QDialog(parent);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setObjectName(QStringLiteral("reportWindow"));
    dialog->setWindowTitle(title);
    auto* view = new QPlainTextEdit(text, dialog);
    view->setReadOnly(true);
    view->setLineWrapMode(QPlainTextEdit::NoWrap);
    view->setFont(QFont(QStringLiteral("monospace")));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    auto* layout = new QVBoxLayout(dialog);
    layout->addWidget(view);
    layout->addWidget(buttons);
    dialog->resize(900, 420);
    dialog->show();
}

QString lines(const std::vector<std::string>& items)
{
    QStringList out;
    for (const std::string& s : items) out << QString::fromStdString(s);
    return out.join(QLatin1Char('\n'));
}
}  // namespace

void MainWindow::newDocument()
{
    if (!maybeSave()) return;
    recovery_->remove();
    lastAutosave_.reset();
    origin_.clear();
    model_->reset(Document{});
    statusBar()->showMessage(tr("New document"));
}

void MainWindow::open()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), QString(),
                                                      tr("Animation files (*.kinema *.gltf *.glb *.json *.bvh);;Kinema documents (*.kinema);;glTF (*.gltf *.glb);;"
                                                         "three.js JSON (*.json);;BVH motion capture (*.bvh)"));
    if (!path.isEmpty()) openFile(path);
}

bool MainWindow::openFile(const QString& path)
{
    if (!maybeSave()) return false;
    std::optional<OpenedDocument> loaded;
    try {
        loaded = runInBackground<OpenedDocument>(this, tr("Opening %1…").arg(QFileInfo(path).fileName()),
                                         [path](const std::atomic<bool>&) { return load(path); });
    } catch (const std::exception& e) {
        showError(tr("Cannot open"), QString::fromStdString(e.what()));
        return false;
    }
    if (!loaded) {
        statusBar()->showMessage(tr("Opening %1 cancelled; the document is unchanged").arg(path));
        return false;
    }
    recovery_->remove();
    // An imported glTF is untitled: Save asks where to put its .kinema.
    origin_ = loaded->imported ? QFileInfo(path).fileName() : QString();
    model_->reset(std::move(loaded->doc), loaded->imported ? QString() : path, !loaded->imported);
    lastAutosave_.reset();
    addRecent(path);
    statusBar()->showMessage(tr("Opened %1").arg(path));
    if (!loaded->warnings.empty())
        showReport(this, tr("Import warnings"), tr("%1 opened with %2 warnings:\n\n%3").arg(path).arg(loaded->warnings.size()).arg(lines(loaded->warnings)));
    return true;
}

void MainWindow::addRecent(const QString& path)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecent) recent.removeLast();
    settings.setValue(QStringLiteral("recentFiles"), recent);
}

void MainWindow::openRecent(QMenu* menu)
{
    menu->clear();
    const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
    for (const QString& path : recent) {
        QAction* a = menu->addAction(QFileInfo(path).fileName(), this, [this, path] { openFile(path); });
        a->setToolTip(path);
        a->setEnabled(QFileInfo::exists(path));
    }
    if (recent.isEmpty()) menu->addAction(tr("(none)"))->setEnabled(false);
    menu->addSeparator();
    menu->addAction(tr("Clear list"), this, [] { QSettings().remove(QStringLiteral("recentFiles")); });
}

void MainWindow::importIntoDialog()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import clips into this document"), QString(),
                                                      tr("Animation files (*.kinema *.gltf *.glb *.json *.bvh)"));
    if (!path.isEmpty()) importInto(path);
}

bool MainWindow::importInto(const QString& path)
{
    const Document current = model_->document();
    std::optional<ClipImport> result;
    try {
        result = runInBackground<ClipImport>(this, tr("Importing clips from %1…").arg(QFileInfo(path).fileName()),
                                             [path, current](const std::atomic<bool>&) { return importClips(current, load(path).doc); });
    } catch (const std::exception& e) {
        showError(tr("Cannot import"), QString::fromStdString(e.what()));
        return false;
    }
    if (!result) return false;
    model_->push(std::move(result->doc), "Import clips from " + QFileInfo(path).fileName().toStdString());
    const QString summary = tr("Imported %1 clips with %2 tracks from %3; %4 tracks left out")
                                .arg(result->clipsAdded)
                                .arg(result->tracksAdded)
                                .arg(path)
                                .arg(result->tracksLeftOut);
    statusBar()->showMessage(summary);
    if (!result->report.empty()) showReport(this, tr("Import clips"), summary + QStringLiteral("\n\n") + lines(result->report));
    return true;
}

void MainWindow::save()
{
    if (model_->path().isEmpty()) saveAs();
    else saveTo(model_->path());
}

void MainWindow::saveAs()
{
    QString suggested = model_->path();
    if (suggested.isEmpty() && !origin_.isEmpty()) suggested = QFileInfo(origin_).completeBaseName() + QStringLiteral(".kinema");
    QString path = QFileDialog::getSaveFileName(this, tr("Save document"), suggested, tr("Kinema documents (*.kinema)"));
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".kinema");
    saveTo(path);
}

bool MainWindow::saveTo(const QString& path)
{
    try {
        saveKinema(model_->document(), path.toStdString());  // atomic: temporary file, fsync, rename
    } catch (const std::exception& e) {
        showError(tr("Cannot save"), QString::fromStdString(e.what()));
        return false;
    }
    model_->markSaved(path);
    origin_.clear();
    recovery_->remove();
    lastAutosave_.reset();
    addRecent(path);
    statusBar()->showMessage(tr("Saved %1").arg(path));
    return true;
}

bool MainWindow::maybeSave()
{
    if (!model_->isModified()) return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                    tr("%1 has unsaved changes. Save them first?").arg(model_->displayName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedPrompt"));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        save();
        return !model_->isModified();  // a cancelled or failed save keeps everything
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    autosave_->stop();
    for (QThread* t : findChildren<QThread*>()) t->wait();  // an autosave in flight
    recovery_->remove();  // a clean quit leaves nothing to recover
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.first().isLocalFile() && openable(urls.first().toLocalFile())) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty()) return;
    event->acceptProposedAction();
    // Open after the drop returns, so the file manager is not held by a modal prompt.
    const QString path = urls.first().toLocalFile();
    QTimer::singleShot(0, this, [this, path] { openFile(path); });
}

void MainWindow::exportDocument()
{
    QString suggested = model_->path();
    if (suggested.isEmpty()) suggested = origin_.isEmpty() ? QDir::home().filePath(QStringLiteral("untitled.glb")) : origin_;
    ExportDialog dialog(model_->document(), QFileInfo(suggested).dir().filePath(QFileInfo(suggested).completeBaseName() + QStringLiteral(".glb")), this);
    if (dialog.exec() != QDialog::Accepted) return;
    const ExportRequest request = dialog.request();
    const Document doc = model_->document();
    std::optional<ExportOutcome> outcome;
    try {
        outcome = runInBackground<ExportOutcome>(this, tr("Exporting %1…").arg(QFileInfo(request.output).fileName()),
                                                 [doc, request](const std::atomic<bool>& cancelled) { return runExport(doc, request, cancelled); });
    } catch (const std::exception& e) {
        showError(tr("Export failed"), QString::fromStdString(e.what()));
        return;
    }
    if (!outcome) {
        statusBar()->showMessage(tr("Export cancelled: nothing was written"));
        return;
    }
    statusBar()->showMessage(tr("Exported %1").arg(request.output));
    showReport(this, tr("Export report"), QString::fromStdString(outcome->report));
}

void MainWindow::setAutosaveSeconds(double seconds)
{
    if (seconds > 0) autosave_->start(static_cast<int>(seconds * 1000));
    else autosave_->stop();
}

void MainWindow::autosaveNow()
{
    if (!model_->isModified() || autosaving_) return;
    if (lastAutosave_ && *lastAutosave_ == model_->document()) return;  // written already (shared parts compare by pointer)
    // The document is an immutable value whose parts are shared: the copy costs pointers,
    // and writing it off the GUI thread never sees a half-made edit.
    const Document doc = model_->document();
    const QString original = model_->path();
    const Recovery recovery = *recovery_;
    autosaving_ = true;
    lastAutosave_ = doc;
    QThread* thread = QThread::create([doc, original, recovery] {
        try {
            recovery.write(toKinemaJson(doc), original);
        } catch (const std::exception&) {
            // A full disk must not stop the editor; the next autosave tries again.
        }
    });
    thread->setParent(this);
    connect(thread, &QThread::finished, this, [this, thread] {
        autosaving_ = false;
        thread->deleteLater();
        if (!model_->isModified()) recovery_->remove();  // saved while it was writing
    });
    thread->start();
}

bool MainWindow::offerRecovery()
{
    const std::vector<RecoveryFile> files = recovery_->orphans();
    if (files.empty()) return false;
    const RecoveryFile& f = files.front();
    const QString name = f.originalPath.isEmpty() ? tr("an untitled document") : f.originalPath;
    QMessageBox box(QMessageBox::Question, tr("Recover unsaved work"),
                    tr("Kinema did not quit cleanly. The autosave of %1 from %2 can be restored.")
                        .arg(name, QLocale().toString(f.saved.toLocalTime(), QLocale::ShortFormat)),
                    QMessageBox::NoButton, this);
    box.setObjectName(QStringLiteral("recoveryPrompt"));
    QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
    restore->setObjectName(QStringLiteral("restore"));
    box.addButton(tr("Discard"), QMessageBox::DestructiveRole)->setObjectName(QStringLiteral("discard"));
    box.setDefaultButton(restore);
    box.exec();
    if (box.clickedButton() != restore) {
        Recovery::discard(f);
        return false;
    }
    try {
        Document doc = loadKinema(f.documentFile.toStdString());
        // Restored work is unsaved: Save writes it to its own file, not the recovery file.
        model_->reset(std::move(doc), f.originalPath, false);
        origin_.clear();
        lastAutosave_.reset();
    } catch (const std::exception& e) {
        showError(tr("Cannot restore"), QString::fromStdString(e.what()));
        return false;
    }
    Recovery::discard(f);
    autosaveNow();  // it is ours now
    statusBar()->showMessage(tr("Restored the autosave of %1").arg(name));
    return true;
}

}  // namespace kinema::editor
