#pragma once
// The editor's main window: the document's clips and tracks beside the curve editor, which
// shows the clip selected in the list. The document and its history are owned here and
// passed down, never reached through a global.
#include <QMainWindow>

#include <memory>

#include "model/history.h"

class QAction;
class QTreeWidget;

namespace kinema::editor {

class CurveEditor;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    // Returns false (and shows why) when the file cannot be opened; the open document is kept.
    bool openFile(const QString& path);
    const History& history() const { return history_; }
    CurveEditor* curveEditor() const { return curves_; }
    // Shows clip `name` in the curve editor; false if there is none.
    bool selectClip(const QString& name);
    void undo();
    void redo();

private:
    void open();
    void save();
    void refresh();
    // After an edit: the title's dirty mark, the key counts, Undo/Redo's state.
    void updateState();
    void showClip(int clip);

    History history_;
    QString path_;
    QTreeWidget* tree_ = nullptr;
    CurveEditor* curves_ = nullptr;
    QAction* undo_ = nullptr;
    QAction* redo_ = nullptr;
    int clip_ = -1;
};

}  // namespace kinema::editor
