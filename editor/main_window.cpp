#include "editor/main_window.h"

#include <QAction>
#include <QDesktopServices>
#include <QDockWidget>
#include <QHeaderView>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QTreeWidget>
#include <QUrl>

#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/dope_sheet.h"
#include "editor/history_panel.h"
#include "editor/problems_panel.h"
#include "editor/recovery.h"
#include "editor/repair_actions.h"
#include "editor/settings_dialog.h"
#include "editor/shortcuts.h"
#include "editor/timeline.h"
#include "model/diagnose.h"
#include "model/repair_plan.h"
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

MainWindow::MainWindow(QWidget* parent, const QString& recoveryFolder) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    model_ = new DocumentModel(this);
    recovery_ = new Recovery(recoveryFolder);
    curves_ = new CurveEditor(*model_, this);
    setCentralWidget(curves_);

    tree_ = new QTreeWidget(this);
    tree_->setObjectName(QStringLiteral("clipTree"));
    tree_->setColumnCount(3);
    tree_->setHeaderLabels({tr("Clip / track"), tr("Keys"), tr("Duration")});
    tree_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    tree_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    tree_->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    addDock(tree_, tr("Clips"), QStringLiteral("clipsDock"), Qt::LeftDockWidgetArea);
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
    problemsDock_ = addDock(problems_, tr("Problems"), QStringLiteral("problemsDock"), Qt::BottomDockWidgetArea);
    connect(problems_, &ProblemsPanel::findingSelected, this, &MainWindow::showFinding);
    connect(problems_, &ProblemsPanel::edited, this, &MainWindow::repaired);
    connect(problems_, &ProblemsPanel::reported, this, [this](const QString& report) { statusBar()->showMessage(report); });

    timeline_ = new Timeline(*model_, this);
    QDockWidget* timelineDock = addDock(timeline_, tr("Timeline"), QStringLiteral("timelineDock"), Qt::BottomDockWidgetArea);
    // Space plays from anywhere in the window (a text field still types its space: line
    // edits take printable keys before shortcuts); the arrows stay the panel's, since the
    // trees and lists use them to move.
    timeline_->playAction()->setShortcutContext(Qt::WindowShortcut);
    dopeSheet_ = new DopeSheet(*model_, this);
    QDockWidget* dopeDock = addDock(dopeSheet_, tr("Dope Sheet"), QStringLiteral("dopeSheetDock"), Qt::BottomDockWidgetArea);
    history_ = new HistoryPanel(*model_, this);
    addDock(history_, tr("History"), QStringLiteral("historyDock"), Qt::RightDockWidgetArea);

    // The default layout: the bottom area spans the window, with the dope sheet and the
    // Problems list as tabs above the timeline.
    setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    splitDockWidget(problemsDock_, timelineDock, Qt::Vertical);
    tabifyDockWidget(problemsDock_, dopeDock);
    dopeDock->raise();
    resizeDocks({dopeDock, timelineDock}, {260, 90}, Qt::Vertical);

    buildMenus();
    resize(1500, 950);
    defaultLayout_ = saveState();
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());

    autosave_ = new QTimer(this);
    connect(autosave_, &QTimer::timeout, this, &MainWindow::autosaveNow);
    applySettings(EditorSettings::load());
    refresh();
}

MainWindow::~MainWindow() { delete recovery_; }

QDockWidget* MainWindow::addDock(QWidget* panel, const QString& title, const QString& name, Qt::DockWidgetArea area)
{
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);  // saveState/restoreState find docks by name
    dock->setWidget(panel);
    addDockWidget(area, dock);
    if (viewMenu_) viewMenu_->insertAction(viewMenu_->actions().value(0), dock->toggleViewAction());
    return dock;
}

void MainWindow::buildMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newDocument);
    file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::open);
    QMenu* recent = file->addMenu(tr("Open &Recent"));
    recent->setObjectName(QStringLiteral("recentMenu"));
    connect(recent, &QMenu::aboutToShow, this, [this, recent] { openRecent(recent); });
    file->addAction(tr("&Import Clips Into…"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I), this, &MainWindow::importIntoDialog);
    file->addSeparator();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addAction(tr("&Export…"), QKeySequence(Qt::CTRL | Qt::Key_E), this, &MainWindow::exportDocument)->setObjectName(QStringLiteral("exportAction"));
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    undo_ = edit->addAction(tr("&Undo"), QKeySequence::Undo, this, &MainWindow::undo);
    redo_ = edit->addAction(tr("&Redo"), QKeySequence::Redo, this, &MainWindow::redo);
    edit->addSeparator();
    edit->addAction(tr("&Settings…"), QKeySequence::Preferences, this, &MainWindow::editSettings)->setObjectName(QStringLiteral("settingsAction"));
    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : findChildren<QDockWidget*>()) viewMenu_->addAction(dock->toggleViewAction());
    viewMenu_->addSeparator();
    viewMenu_->addAction(tr("Reset &Layout"), this, &MainWindow::resetLayout);
    QMenu* playback = menuBar()->addMenu(tr("&Playback"));
    for (QAction* a : {timeline_->playAction(), timeline_->loopAction(), timeline_->goToStartAction(), timeline_->goToEndAction(),
                       timeline_->stepBackAction(), timeline_->stepForwardAction()})
        playback->addAction(a);
    QMenu* rotation = menuBar()->addMenu(tr("&Rotation"));
    buildRotationMenu(rotation);
    problems_->setTrackMenu(rotation);
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&User Guide"), this, [] {
        QDesktopServices::openUrl(QUrl::fromLocalFile(QStringLiteral(KINEMA_DOCS_DIR "/USER-GUIDE.md")));
    });
    help->addAction(tr("&Keyboard Shortcuts"), this, [this] { showShortcuts(this); });
    help->addAction(tr("&About Kinema"), this, [this] {
        QMessageBox::about(this, tr("About Kinema"),
                           tr("<b>Kinema</b><p>An animation editor for clips that must play in three.js exactly as they "
                              "were authored: curves, rotation repair, blend graphs and glTF export checked against three.js.</p>"));
    });
}

void MainWindow::editSettings()
{
    SettingsDialog dialog(EditorSettings::load(), this);
    if (dialog.exec() != QDialog::Accepted) return;
    const EditorSettings s = dialog.settings();
    s.save();
    applySettings(s);
}

void MainWindow::applySettings(const EditorSettings& s)
{
    setAutosaveSeconds(s.autosaveSeconds);
    curves_->view()->setEulerInDegrees(s.eulerInDegrees);
    curves_->view()->setNavigation(s.mayaNavigation ? Navigation::Maya : Navigation::Blender);
}

void MainWindow::resetLayout()
{
    restoreState(defaultLayout_);
    for (QDockWidget* dock : findChildren<QDockWidget*>()) dock->show();
}

void MainWindow::showError(const QString& title, const QString& message) { QMessageBox::warning(this, title, message); }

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

// The entries come from model/repair_plan.h's operation table: one list of repairs for the
// plan, the CLI and this menu.
void MainWindow::buildRotationMenu(QMenu* menu)
{
    menu->setToolTipsVisible(true);
    auto add = [this](QMenu* m, const QString& text, std::string op, std::string order, std::string label) {
        QAction* a = m->addAction(text, this, [this, op, order, label] { applyToTrack(op, order, label); });
        a->setObjectName(QString::fromStdString(op + (order.empty() ? std::string() : "-" + order)));
        return a;
    };
    for (const RepairOperation& op : repairOperationTable()) {
        if (!op.inRotationMenu) continue;
        const QString text = QString::fromStdString(op.label);
        if (!op.needsOrder) {
            add(menu, text, op.name, "", op.label)->setToolTip(QString::fromStdString(op.help));
            continue;
        }
        QMenu* orders = menu->addMenu(text);
        orders->setToolTipsVisible(true);
        for (EulerOrder order : kAllEulerOrders) {
            const std::string name(toString(order));
            add(orders, QString::fromStdString(name), op.name, name, op.label + " " + name)->setToolTip(QString::fromStdString(op.help));
        }
    }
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
    QString name = model_->displayName();
    if (model_->path().isEmpty() && !origin_.isEmpty()) name = tr("%1 (imported)").arg(origin_);
    setWindowTitle(QStringLiteral("%1%2 — Kinema").arg(name, model_->isModified() ? QStringLiteral("*") : QString()));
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
