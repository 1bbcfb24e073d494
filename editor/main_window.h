#pragma once
// The editor's main window: the curve editor in the middle and every other panel as a dock
// (layout restored from QSettings). It owns the one observable document (DocumentModel) and
// hands it to every panel, which follows it on its own. This file and main_window.cpp are
// the window and its menus; main_window_files.cpp is New, Open, Import into, Save, Export,
// the unsaved-changes prompt, autosave and recovery (docs/APPLICATION.md).
#include <QMainWindow>

#include <optional>
#include <string>

#include "model/edits.h"

class QAction;
class QDockWidget;
class QMenu;
class QTimer;

namespace kinema {
class History;
struct Finding;
}  // namespace kinema

namespace kinema::editor {

class CurveEditor;
class DocumentModel;
class DopeSheet;
class GraphView;
class HistoryPanel;
class Keying;
class Outliner;
class PropertiesPanel;
class ProblemsPanel;
class Timeline;
class ThreePreview;
class Viewport;
class Recovery;
struct RecoveryFile;
struct EditorSettings;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    // `recoveryFolder` "" means the standard one (editor/recovery.h).
    explicit MainWindow(QWidget* parent = nullptr, const QString& recoveryFolder = {});
    ~MainWindow() override;

    // Opens a .kinema, .gltf or .glb as the document (asking first about unsaved changes);
    // returns false (and shows why, naming the file and the object) when it cannot; the open
    // document is kept then.
    bool openFile(const QString& path);
    // Adds the clips of another file to this document (one undo step) and reports what was
    // left out; false when it cannot be read.
    bool importInto(const QString& path);
    // Writes the document to `path` (.kinema); false (and says why) on failure.
    bool saveTo(const QString& path);
    // Save / Discard / Cancel when there are unsaved changes; true when the caller may go on.
    bool maybeSave();
    // The Export dialog, then the export off the GUI thread and its report window.
    void exportDocument();
    // Offers the recovery files of editors that did not quit cleanly: Restore or Discard.
    // Returns true when one was restored.
    bool offerRecovery();
    // Writes the autosave now if there are unsaved changes (what the timer does), waiting
    // for it to finish.
    void autosaveNow();
    void setAutosaveSeconds(double seconds);

    const History& history() const;
    DocumentModel& model() const { return *model_; }
    CurveEditor* curveEditor() const { return curves_; }
    ProblemsPanel* problemsPanel() const { return problems_; }
    QDockWidget* problemsDock() const { return problemsDock_; }
    Timeline* timeline() const { return timeline_; }
    HistoryPanel* historyPanel() const { return history_; }
    DopeSheet* dopeSheet() const { return dopeSheet_; }
    GraphView* graphView() const { return graphView_; }
    Outliner* outliner() const { return outliner_; }
    PropertiesPanel* propertiesPanel() const { return properties_; }
    Keying* keying() const { return keying_; }
    // View > Preview in three.js (editor/three_preview.h).
    ThreePreview* threePreview() const { return threePreview_; }
    // Null on a platform without OpenGL (offscreen): the dock holds a note then.
    Viewport* viewport() const { return viewport_; }
    const Recovery& recovery() const { return *recovery_; }
    // The current clip's index, or -1.
    int currentClip() const;
    // What the Rotation menu acts on: the track selected in the curve editor's channel list,
    // else the selected finding's track.
    std::optional<TrackRef> rotationTarget() const;
    // Runs repair `operation` (model/repair_plan.h; `order` "XYZ".. for those that need one)
    // on the rotation target as one undo step labelled `label`; false (and the status bar
    // says why) when there is no target or nothing changed.
    bool applyToTrack(const std::string& operation, const std::string& order, const std::string& label);
    // Shows clip `name` in the curve editor; false if there is none.
    bool selectClip(const QString& name);
    void undo();
    void redo();
    void resetLayout();
    // Settings that take effect at once: autosave, Euler units, curve navigation.
    void applySettings(const EditorSettings& settings);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildMenus();
    void editSettings();
    void reduceKeysDialog();
    QDockWidget* addDock(QWidget* panel, const QString& title, const QString& name, Qt::DockWidgetArea area);
    void newDocument();
    void open();
    void openRecent(QMenu* menu);
    void importIntoDialog();
    void save();
    void saveAs();
    void addRecent(const QString& path);
    // Undo/Redo's texts and the title.
    void updateState();
    void updateTitle();
    void showFinding(const Finding& finding);
    // After the panel or the Rotation menu pushed an edit.
    void repaired(const QString& report);
    void buildRotationMenu(QMenu* menu);
    void showError(const QString& title, const QString& message);

    DocumentModel* model_ = nullptr;
    Outliner* outliner_ = nullptr;
    PropertiesPanel* properties_ = nullptr;
    Keying* keying_ = nullptr;
    CurveEditor* curves_ = nullptr;
    ProblemsPanel* problems_ = nullptr;
    QDockWidget* problemsDock_ = nullptr;
    Timeline* timeline_ = nullptr;
    HistoryPanel* history_ = nullptr;
    DopeSheet* dopeSheet_ = nullptr;
    GraphView* graphView_ = nullptr;
    Viewport* viewport_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    ThreePreview* threePreview_ = nullptr;
    QAction* undo_ = nullptr;
    QAction* redo_ = nullptr;
    QByteArray defaultLayout_;
    QString origin_;  // an imported file's name, for the title while it is untitled
    Recovery* recovery_ = nullptr;
    QTimer* autosave_ = nullptr;
    bool autosaving_ = false;
    std::optional<Document> lastAutosave_;  // what the recovery file holds
};

}  // namespace kinema::editor
