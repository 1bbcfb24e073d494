#include "editor/main_window.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTreeWidget>

#include "editor/curve_editor.h"
#include "editor/document_model.h"
#include "editor/problems_panel.h"
#include "editor/repair_actions.h"
#include "io/atomic_file.h"
#include "io/kinema_file.h"
#include "model/diagnose.h"
#include "model/evaluate.h"
#include "model/rotation.h"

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
    model_ = new DocumentModel(this);
    tree_ = new QTreeWidget(this);
    tree_->setColumnCount(3);
    tree_->setHeaderLabels({tr("Clip / track"), tr("Keys"), tr("Duration")});
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    curves_ = new CurveEditor(*model_, this);
    auto* splitter = new QSplitter(this);
    splitter->addWidget(tree_);
    splitter->addWidget(curves_);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({340, 1260});
    setCentralWidget(splitter);
    connect(tree_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (!item) return;
        while (item->parent()) item = item->parent();
        const int c = tree_->indexOfTopLevelItem(item);
        const Document& doc = model_->document();
        if (c >= 0 && static_cast<std::size_t>(c) < doc.clips.size()) model_->setCurrentClip(doc.clips[static_cast<std::size_t>(c)]->id);
    });
    connect(model_, &DocumentModel::documentReset, this, &MainWindow::refresh);
    connect(model_, &DocumentModel::documentChanged, this, &MainWindow::updateState);
    connect(model_, &DocumentModel::modifiedChanged, this, &MainWindow::updateTitle);

    problems_ = new ProblemsPanel(*model_, this);
    problemsDock_ = new QDockWidget(tr("Problems"), this);
    problemsDock_->setObjectName(QStringLiteral("problemsDock"));
    problemsDock_->setWidget(problems_);
    addDockWidget(Qt::BottomDockWidgetArea, problemsDock_);
    connect(problems_, &ProblemsPanel::findingSelected, this, &MainWindow::showFinding);
    connect(problems_, &ProblemsPanel::edited, this, &MainWindow::repaired);
    connect(problems_, &ProblemsPanel::reported, this, [this](const QString& report) { statusBar()->showMessage(report); });

    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* openAction = file->addAction(tr("&Open…"), this, &MainWindow::open);
    openAction->setShortcut(QKeySequence::Open);
    QAction* saveAction = file->addAction(tr("&Save"), this, &MainWindow::save);
    saveAction->setShortcut(QKeySequence::Save);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    undo_ = edit->addAction(tr("&Undo"), this, &MainWindow::undo);
    undo_->setShortcut(QKeySequence::Undo);
    redo_ = edit->addAction(tr("&Redo"), this, &MainWindow::redo);
    redo_->setShortcut(QKeySequence::Redo);
    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(problemsDock_->toggleViewAction());
    QMenu* rotation = menuBar()->addMenu(tr("&Rotation"));
    buildRotationMenu(rotation);
    problems_->setTrackMenu(rotation);
    resize(1400, 800);
    refresh();
}

bool MainWindow::openFile(const QString& path)
{
    try {
        Document doc = loadKinema(path.toStdString());
        model_->reset(std::move(doc), path);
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
    QString path = model_->path();
    if (path.isEmpty()) path = QFileDialog::getSaveFileName(this, tr("Save document"), QString(), tr("Kinema documents (*.kinema)"));
    if (path.isEmpty()) return;
    try {
        saveKinema(model_->document(), path.toStdString());
        model_->markSaved(path);
        statusBar()->showMessage(tr("Saved %1").arg(path));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Cannot save"), QString::fromStdString(e.what()));
    }
}

const History& MainWindow::history() const { return model_->history(); }

int MainWindow::currentClip() const { return model_->currentClipIndex(); }

bool MainWindow::selectClip(const QString& name)
{
    const int index = model_->document().clipIndex(name.toStdString());
    if (index < 0 || index >= tree_->topLevelItemCount()) return false;
    tree_->setCurrentItem(tree_->topLevelItem(index));
    return true;
}

void MainWindow::showFinding(const Finding& finding)
{
    if (finding.track.clip >= static_cast<std::size_t>(tree_->topLevelItemCount())) return;
    QTreeWidgetItem* clipItem = tree_->topLevelItem(static_cast<int>(finding.track.clip));
    const auto track = static_cast<int>(finding.track.track);
    tree_->setCurrentItem(track < clipItem->childCount() ? clipItem->child(track) : clipItem);  // shows the clip
    curves_->showTrack(finding.track.track, finding.times);
}

void MainWindow::repaired(const QString& report)
{
    statusBar()->showMessage(QString(report).replace(QLatin1Char('\n'), QStringLiteral("; ")));
}

std::optional<TrackRef> MainWindow::rotationTarget() const
{
    if (const int clip = model_->currentClipIndex(); clip >= 0) {
        const int track = curves_->currentTrack();
        if (track >= 0) return TrackRef{static_cast<std::size_t>(clip), static_cast<std::size_t>(track)};
    }
    if (const auto i = problems_->currentFinding()) return problems_->findings()[*i].track;
    return std::nullopt;
}

bool MainWindow::applyToTrack(const std::string& operation, const std::string& order, const std::string& label)
{
    const std::optional<TrackRef> target = rotationTarget();
    if (!target) {
        statusBar()->showMessage(tr("%1: select a track in the channel list or a finding first").arg(QString::fromStdString(label)));
        return false;
    }
    try {
        const AppliedRepair r = applyOperation(*model_, operation, *target, eulerOrderFromString(order), label);
        if (r.changed) repaired(r.report);
        else statusBar()->showMessage(r.report);
        return r.changed;
    } catch (const EditError& e) {
        statusBar()->showMessage(QStringLiteral("%1: %2").arg(QString::fromStdString(label), QString::fromStdString(e.what())));
        return false;
    }
}

void MainWindow::buildRotationMenu(QMenu* menu)
{
    menu->setToolTipsVisible(true);
    auto add = [this](QMenu* m, const QString& text, std::string op, std::string order, std::string label) {
        QAction* a = m->addAction(text, this, [this, op, order, label] { applyToTrack(op, order, label); });
        a->setObjectName(QString::fromStdString(op + (order.empty() ? std::string() : "-" + order)));
        return a;
    };
    add(menu, tr("Convert Euler → &quaternion"), "to-quaternion", "", "Convert to quaternion")
        ->setToolTip(tr("The selected Euler track becomes a CUBICSPLINE quaternion track (within 0.01°)"));
    struct Sub {
        QString title;
        std::string op, label;
    };
    for (const Sub& sub : {Sub{tr("Convert quaternion → &Euler"), "to-euler", "Convert to Euler"},
                           Sub{tr("&Change Euler order (keep motion)"), "change-order", "Change Euler order"},
                           Sub{tr("&Reinterpret Euler order (keep numbers)"), "reinterpret-order", "Reinterpret Euler order"}}) {
        QMenu* orders = menu->addMenu(sub.title);
        for (EulerOrder order : kAllEulerOrders) {
            const std::string name(toString(order));
            add(orders, QString::fromStdString(name), sub.op, name, sub.label + " " + name);
        }
    }
    menu->addSeparator();
    add(menu, tr("&Degrees → radians"), "degrees-to-radians", "", "Degrees to radians")
        ->setToolTip(tr("Values and slopes of the selected Euler track times π/180"));
    add(menu, tr("Euler &filter"), "euler-filter", "", "Euler filter")
        ->setToolTip(tr("Each key brought to the equivalent angles nearest the previous key"));
}

void MainWindow::undo() { model_->undo(); }

void MainWindow::redo() { model_->redo(); }

void MainWindow::updateState()
{
    const Document& doc = model_->document();
    const History& history = model_->history();
    for (int c = 0; c < tree_->topLevelItemCount() && static_cast<std::size_t>(c) < doc.clips.size(); ++c) {
        QTreeWidgetItem* clipItem = tree_->topLevelItem(c);
        const Clip& clip = *doc.clips[static_cast<std::size_t>(c)];
        std::size_t keys = 0;
        for (int t = 0; t < clipItem->childCount() && static_cast<std::size_t>(t) < clip.tracks.size(); ++t) {
            const Track& track = *clip.tracks[static_cast<std::size_t>(t)];
            const std::size_t n = track.keyCount();
            clipItem->child(t)->setText(0, trackLabel(track, *doc.scene));  // a conversion changes the kind
            clipItem->child(t)->setText(1, QString::number(n));
            keys += n;
        }
        clipItem->setText(1, QString::number(keys));
    }
    undo_->setEnabled(history.canUndo());
    redo_->setEnabled(history.canRedo());
    undo_->setText(history.canUndo() ? tr("&Undo %1").arg(QString::fromStdString(history.undoLabel())) : tr("&Undo"));
    redo_->setText(history.canRedo() ? tr("&Redo %1").arg(QString::fromStdString(history.redoLabel())) : tr("&Redo"));
    updateTitle();
}

void MainWindow::updateTitle()
{
    setWindowTitle(QStringLiteral("%1%2 — Kinema").arg(model_->displayName(), model_->isModified() ? QStringLiteral("*") : QString()));
}

void MainWindow::refresh()
{
    tree_->clear();
    const Document& doc = model_->document();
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
    if (const int c = model_->currentClipIndex(); c >= 0 && c < tree_->topLevelItemCount())
        tree_->setCurrentItem(tree_->topLevelItem(c));
    updateState();
}

}  // namespace kinema::editor
