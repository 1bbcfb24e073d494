#pragma once
// The editor's main window: the document's clips and tracks beside the curve editor, which
// shows the clip selected in the list. The document and its history are owned here and
// passed down, never reached through a global.
#include <QMainWindow>

#include <memory>
#include <optional>
#include <string>

#include "model/edits.h"

class QAction;
class QDockWidget;
class QMenu;
class QTreeWidget;

namespace kinema {
class History;
struct Finding;
}  // namespace kinema

namespace kinema::editor {

class CurveEditor;
class DocumentModel;
class ProblemsPanel;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    // Returns false (and shows why) when the file cannot be opened; the open document is kept.
    bool openFile(const QString& path);
    const History& history() const;
    DocumentModel& model() const { return *model_; }
    CurveEditor* curveEditor() const { return curves_; }
    ProblemsPanel* problemsPanel() const { return problems_; }
    QDockWidget* problemsDock() const { return problemsDock_; }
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

private:
    void open();
    void save();
    void refresh();
    // After an edit: the key counts, Undo/Redo's state.
    void updateState();
    void updateTitle();
    void showFinding(const Finding& finding);
    // After the panel or the Rotation menu pushed an edit.
    void repaired(const QString& report);
    void buildRotationMenu(QMenu* menu);

    DocumentModel* model_ = nullptr;
    QTreeWidget* tree_ = nullptr;
    CurveEditor* curves_ = nullptr;
    ProblemsPanel* problems_ = nullptr;
    QDockWidget* problemsDock_ = nullptr;
    QAction* undo_ = nullptr;
    QAction* redo_ = nullptr;
};

}  // namespace kinema::editor
