#include "editor/main_window.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTreeWidget>

#include "io/atomic_file.h"
#include "io/kinema_file.h"
#include "model/evaluate.h"

namespace kinema::editor {

namespace {
QString trackLabel(const Track& track, const Scene& scene)
{
    const int index = scene.indexOf(track.node);
    const QString node = index >= 0 ? QString::fromStdString(scene.nodes[static_cast<std::size_t>(index)].name)
                                    : QStringLiteral("(missing node)");
    QString what = track.kind == TrackKind::Property ? QString::fromStdString(track.property)
                                                     : QString::fromUtf8(toString(track.kind).data(),
                                                                         static_cast<qsizetype>(toString(track.kind).size()));
    if (track.kind == TrackKind::EulerRotation)
        what += QStringLiteral(" (%1)").arg(QString::fromUtf8(toString(track.order).data(), 3));
    return node + QStringLiteral(" · ") + what;
}
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(QStringLiteral("Kinema"));
    tree_ = new QTreeWidget(this);
    tree_->setColumnCount(3);
    tree_->setHeaderLabels({tr("Clip / track"), tr("Keys"), tr("Duration")});
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    setCentralWidget(tree_);

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* openAction = file->addAction(tr("&Open…"), this, &MainWindow::open);
    openAction->setShortcut(QKeySequence::Open);
    QAction* saveAction = file->addAction(tr("&Save"), this, &MainWindow::save);
    saveAction->setShortcut(QKeySequence::Save);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    resize(720, 480);
    refresh();
}

bool MainWindow::openFile(const QString& path)
{
    try {
        Document doc = loadKinema(path.toStdString());
        history_ = History(std::move(doc));
        path_ = path;
        refresh();
        statusBar()->showMessage(tr("Opened %1").arg(path));
        return true;
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Cannot open"), QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::open()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Open document"), QString(), tr("Kinema documents (*.kinema)"));
    if (!path.isEmpty()) openFile(path);
}

void MainWindow::save()
{
    QString path = path_;
    if (path.isEmpty()) path = QFileDialog::getSaveFileName(this, tr("Save document"), QString(), tr("Kinema documents (*.kinema)"));
    if (path.isEmpty()) return;
    try {
        saveKinema(history_.current(), path.toStdString());
        history_.markClean();
        path_ = path;
        statusBar()->showMessage(tr("Saved %1").arg(path));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Cannot save"), QString::fromStdString(e.what()));
    }
    refresh();
}

void MainWindow::refresh()
{
    tree_->clear();
    const Document& doc = history_.current();
    const Scene& scene = *doc.scene;
    for (const auto& clip : doc.clips) {
        auto* clipItem = new QTreeWidgetItem(tree_);
        clipItem->setText(0, QString::fromStdString(clip->name));
        std::size_t keys = 0;
        for (const auto& track : clip->tracks) {
            auto* trackItem = new QTreeWidgetItem(clipItem);
            trackItem->setText(0, trackLabel(*track, scene));
            trackItem->setText(1, QString::number(track->keyCount()));
            keys += track->keyCount();
        }
        clipItem->setText(1, QString::number(keys));
        clipItem->setText(2, tr("%1 s").arg(clip->duration));
        clipItem->setExpanded(true);
    }
    const QString name = path_.isEmpty() ? tr("untitled") : QFileInfo(path_).fileName();
    setWindowTitle(QStringLiteral("%1%2 — Kinema").arg(name, history_.isClean() ? QString() : QStringLiteral("*")));
}

}  // namespace kinema::editor
