#include "editor/main_window.h"

#include <QAction>
#include <QDesktopServices>
#include <QDockWidget>
#include <QGuiApplication>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUrl>

#include "editor/curve_editor.h"
#include "editor/curve_view.h"
#include "editor/document_model.h"
#include "editor/dope_sheet.h"
#include "editor/graph_view.h"
#include "editor/history_panel.h"
#include "editor/keying.h"
#include "editor/outliner.h"
#include "editor/properties_panel.h"
#include "editor/problems_panel.h"
#include "editor/reduce_dialog.h"
#include "editor/recovery.h"
#include "editor/repair_actions.h"
#include "editor/settings_dialog.h"
#include "editor/shortcuts.h"
#include "editor/three_preview.h"
#include "editor/timeline.h"
#include "editor/viewport.h"
#include "model/diagnose.h"
#include "model/repair_plan.h"
#include "model/rotation.h"

namespace kinema::editor {


MainWindow::MainWindow(QWidget* parent, const QString& recoveryFolder) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("mainWindow"));
    setAcceptDrops(true);
    model_ = new DocumentModel(this);
    recovery_ = new Recovery(recoveryFolder);
    curves_ = new CurveEditor(*model_, this);
    setCentralWidget(curves_);

    outliner_ = new Outliner(*model_, this);
    QDockWidget* outlinerDock = addDock(outliner_, tr("Outliner"), QStringLiteral("outlinerDock"), Qt::LeftDockWidgetArea);
    connect(model_, &DocumentModel::historyChanged, this, &MainWindow::updateState);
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
    graphView_ = new GraphView(*model_, this);
    QDockWidget* graphDock = addDock(graphView_, tr("Graph Editor"), QStringLiteral("graphDock"), Qt::BottomDockWidgetArea);
    // Picking a graph in the Outliner brings its editor to the front.
    connect(model_, &DocumentModel::currentGraphChanged, graphDock, [graphDock](GraphId graph) {
        if (graph != 0) graphDock->raise();
    });
    properties_ = new PropertiesPanel(*model_, this);
    properties_->setKeySource(curves_->view());
    // In a scroll area: its groups never force the window taller than the screen.
    auto* propertiesScroll = new QScrollArea(this);
    propertiesScroll->setWidget(properties_);
    propertiesScroll->setWidgetResizable(true);
    propertiesScroll->setFrameShape(QFrame::NoFrame);
    QDockWidget* propertiesDock = addDock(propertiesScroll, tr("Properties"), QStringLiteral("propertiesDock"), Qt::RightDockWidgetArea);
    history_ = new HistoryPanel(*model_, this);
    QDockWidget* historyDock = addDock(history_, tr("History"), QStringLiteral("historyDock"), Qt::RightDockWidgetArea);
    keying_ = new Keying(*model_, this);
    const auto say = [this](const QString& message) { statusBar()->showMessage(message); };
    connect(outliner_, &Outliner::edited, this, say);
    connect(properties_, &PropertiesPanel::edited, this, say);
    connect(keying_, &Keying::edited, this, say);
    connect(keying_, &Keying::reported, this, say);
    // The 3D viewport above the curve editor; its gizmo keys when Auto-key is on. The
    // offscreen platform (the widget tests) has no GL for a QOpenGLWidget: a note instead.
    QWidget* viewportPanel = nullptr;
    if (QGuiApplication::platformName() == QLatin1String("offscreen") || QGuiApplication::platformName() == QLatin1String("minimal")) {
        auto* note = new QLabel(tr("The viewport needs OpenGL, which the %1 platform has not.").arg(QGuiApplication::platformName()), this);
        note->setAlignment(Qt::AlignCenter);
        viewportPanel = note;
    } else {
        viewport_ = new Viewport(*model_, this);
        viewport_->setAutoKeyAction(keying_->autoKeyAction());
        connect(viewport_, &Viewport::edited, this, say);
        connect(viewport_, &Viewport::reported, this, say);
        // The orientation trail follows the track picked in the curve editor's channel list.
        connect(curves_, &CurveEditor::currentTrackChanged, viewport_, [this] {
            const int clip = model_->currentClipIndex(), track = curves_->currentTrack();
            viewport_->setTrailTrack(clip >= 0 && track >= 0 ? std::optional<TrackRef>(TrackRef{static_cast<std::size_t>(clip), static_cast<std::size_t>(track)})
                                                             : std::nullopt);
        });
        viewportPanel = viewport_;
    }
    QDockWidget* viewportDock = addDock(viewportPanel, tr("Viewport"), QStringLiteral("viewportDock"), Qt::TopDockWidgetArea);
    connect(graphView_, &GraphView::edited, this, say);
    connect(graphView_, &GraphView::reported, this, say);
    threePreview_ = new ThreePreview(*model_, this);
    connect(threePreview_, &ThreePreview::reported, this, say);

    // The default layout: the bottom area spans the window, with the dope sheet and the
    // Problems list as tabs above the timeline.
    setCorner(Qt::BottomLeftCorner, Qt::BottomDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
    splitDockWidget(problemsDock_, timelineDock, Qt::Vertical);
    tabifyDockWidget(problemsDock_, dopeDock);
    tabifyDockWidget(dopeDock, graphDock);
    dopeDock->raise();
    resizeDocks({dopeDock, timelineDock}, {260, 90}, Qt::Vertical);
    splitDockWidget(propertiesDock, historyDock, Qt::Vertical);
    resizeDocks({outlinerDock, propertiesDock}, {240, 320}, Qt::Horizontal);
    resizeDocks({propertiesDock, historyDock}, {600, 140}, Qt::Vertical);

    buildMenus();
    resize(1500, 950);
    resizeDocks({viewportDock}, {420}, Qt::Vertical);
    defaultLayout_ = saveState();
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());

    autosave_ = new QTimer(this);
    connect(autosave_, &QTimer::timeout, this, &MainWindow::autosaveNow);
    applySettings(EditorSettings::load());
    updateState();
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
    viewMenu_->addAction(threePreview_->action());
    viewMenu_->addSeparator();
    viewMenu_->addAction(tr("Reset &Layout"), this, &MainWindow::resetLayout);
    QMenu* animation = menuBar()->addMenu(tr("&Animation"));
    for (QAction* a : {outliner_->newClipAction(), outliner_->newGraphAction(), outliner_->duplicateAction(), outliner_->renameAction(),
                       outliner_->deleteAction()})
        animation->addAction(a);
    animation->addSeparator();
    animation->addAction(keying_->insertKeyAction());
    animation->addAction(keying_->addTrackAction());
    animation->addAction(keying_->autoKeyAction());
    animation->addSeparator();
    animation->addAction(tr("&Reduce Keys…"), this, &MainWindow::reduceKeysDialog)->setObjectName(QStringLiteral("reduceKeysAction"));
    animation->addSeparator();
    animation->addAction(graphView_->bakeAction());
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

void MainWindow::reduceKeysDialog()
{
    ReduceDialog dialog(*model_, this);
    if (dialog.exec() != QDialog::Accepted) return;
    if (const auto report = reduceKeys(*model_, dialog.options(), reduceTargets(*model_), this))
        QMessageBox::information(this, tr("Reduce Keys"), reduceSummary(*report));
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
    if (viewport_) viewport_->setNavigation(s.mayaNavigation ? Navigation::Maya : Navigation::Blender);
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
    if (index < 0) return false;
    model_->setCurrentClip(model_->document().clips[static_cast<std::size_t>(index)]->id);
    return true;
}

void MainWindow::showFinding(const Finding& finding)
{
    const Document& doc = model_->document();
    if (finding.track.clip >= doc.clips.size()) return;
    model_->setCurrentClip(doc.clips[finding.track.clip]->id);  // shows the clip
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

// Undo and Redo say what they would undo or redo.
void MainWindow::updateState()
{
    const History& history = model_->history();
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

}  // namespace kinema::editor
