#include "editor/keying.h"

#include <QAction>
#include <QWidget>

#include "editor/add_track_dialog.h"
#include "editor/document_model.h"
#include "model/edits.h"

namespace kinema::editor {

Keying::Keying(DocumentModel& model, QWidget* parent) : QObject(parent), model_(model), dialogParent_(parent)
{
    insertKey_ = new QAction(tr("Insert key"), this);
    insertKey_->setShortcut(QKeySequence(Qt::Key_I));
    insertKey_->setToolTip(tr("Key every track of the active node at the playhead, on the value it has there"));
    addTrack_ = new QAction(tr("Add track…"), this);
    addTrack_->setToolTip(tr("Add a track to the active node in the current clip, keyed at the playhead"));
    autoKey_ = new QAction(tr("Auto-key"), this);
    autoKey_->setObjectName(QStringLiteral("autoKeyAction"));
    autoKey_->setCheckable(true);
    autoKey_->setToolTip(tr("Gizmo drags in the viewport key the current clip at the playhead"));
    connect(insertKey_, &QAction::triggered, this, &Keying::insertKey);
    connect(addTrack_, &QAction::triggered, this, &Keying::openAddTrack);
    connect(&model_, &DocumentModel::nodeSelectionChanged, this, &Keying::updateActions);
    connect(&model_, &DocumentModel::currentClipChanged, this, &Keying::updateActions);
    connect(&model_, &DocumentModel::documentReset, this, &Keying::updateActions);
    updateActions();
}

void Keying::updateActions()
{
    const bool ready = model_.clip() && model_.activeNode() != kNoNode;
    insertKey_->setEnabled(ready);
    addTrack_->setEnabled(ready);
}

bool Keying::insertKey()
{
    const int clip = model_.currentClipIndex();
    if (clip < 0 || model_.activeNode() == kNoNode) return false;
    try {
        Document doc = insertKeysAt(model_.document(), static_cast<std::size_t>(clip), model_.activeNode(), model_.time());
        if (doc == model_.document()) {
            emit reported(tr("Every track of the node has a key at this time already"));
            return false;
        }
        const QString label = tr("Insert key");
        model_.push(std::move(doc), label.toStdString());
        emit edited(label);
        return true;
    } catch (const EditError& e) {
        emit reported(QString::fromStdString(e.what()));
        return false;
    }
}

bool Keying::addTrack(NewTrack spec)
{
    const int clip = model_.currentClipIndex();
    if (clip < 0 || model_.activeNode() == kNoNode) return false;
    try {
        Document doc = addTrackAt(model_.document(), static_cast<std::size_t>(clip), model_.activeNode(), spec, model_.time());
        const QString label = tr("Add %1 track").arg(QString::fromUtf8(toString(spec.kind).data(),
                                                                      static_cast<qsizetype>(toString(spec.kind).size())));
        model_.push(std::move(doc), label.toStdString());
        emit edited(label);
        return true;
    } catch (const EditError& e) {
        emit reported(QString::fromStdString(e.what()));
        return false;
    }
}

void Keying::openAddTrack()
{
    AddTrackDialog dialog(dialogParent_);
    if (dialog.exec() == QDialog::Accepted) addTrack(dialog.choice());
}

}  // namespace kinema::editor
