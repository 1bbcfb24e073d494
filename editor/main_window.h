#pragma once
// The editor's main window. Until the curve-editor issue lands it opens a document and
// lists its scene, clips and tracks; the document and its history are owned here and
// passed down, never reached through a global.
#include <QMainWindow>

#include <memory>

#include "model/history.h"

class QTreeWidget;

namespace kinema::editor {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    // Returns false (and shows why) when the file cannot be opened; the open document is kept.
    bool openFile(const QString& path);
    const History& history() const { return history_; }

private:
    void open();
    void save();
    void refresh();

    History history_;
    QString path_;
    QTreeWidget* tree_ = nullptr;
};

}  // namespace kinema::editor
