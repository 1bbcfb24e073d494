#pragma once
// Keying: "Insert key" (I) and "Add track…" on the document's active node in its current
// clip at its current time (editor/document_model.h), each one undo step. The values
// are the model's evaluation (editor/keying_edits.h). Not a panel: the actions go in the
// main window's menus (a window shortcut, so I works wherever the focus is in it).
#include <QObject>
#include <QString>

#include "editor/keying_edits.h"

class QAction;
class QWidget;

namespace kinema::editor {

class DocumentModel;

class Keying : public QObject {
    Q_OBJECT
public:
    // `parent` owns this and is the Add track dialog's parent.
    explicit Keying(DocumentModel& model, QWidget* parent = nullptr);

    QAction* insertKeyAction() const { return insertKey_; }
    QAction* addTrackAction() const { return addTrack_; }
    // Checkable, off by default: a gizmo drag in the viewport keys the current clip at the
    // playhead instead of changing the rest transform (editor/viewport.h).
    QAction* autoKeyAction() const { return autoKey_; }

    // What the actions do; false when refused or there is nothing to key (reported()).
    bool insertKey();
    // The dialog's part of Add track: adds the chosen track.
    bool addTrack(NewTrack spec);

signals:
    void edited(const QString& label);
    // Why nothing was done ("the node has no track in clip \"nod\": add one first").
    void reported(const QString& message);

private:
    void updateActions();
    void openAddTrack();

    DocumentModel& model_;
    QWidget* dialogParent_ = nullptr;
    QAction* insertKey_ = nullptr;
    QAction* addTrack_ = nullptr;
    QAction* autoKey_ = nullptr;
};

}  // namespace kinema::editor
