// The dope sheet's commands (dope_sheet.h): the edits on the selection, the keys that
// run them and the context menu. The gestures are in dope_sheet.cpp.
#include "editor/dope_sheet.h"

#include <QContextMenuEvent>
#include <QInputDialog>
#include <QKeyEvent>
#include <QMenu>

#include <algorithm>

#include "editor/document_model.h"

namespace kinema::editor {

void DopeSheet::push(Document next, const QString& label, const char* mergeKey)
{
    model_.push(std::move(next), label.toStdString(),
                HistoryPush{mergeKey ? std::string(mergeKey) : std::string(), mergeKey == nullptr});
    emit edited();
}

// One undo step, then the selection is where the edit put the keys. An edit that changes
// nothing (nothing selected, a factor of 1) makes no undo entry.
void DopeSheet::applyEdit(MarkEdit edit, const QString& label)
{
    if (!(edit.doc == doc())) push(std::move(edit.doc), label);
    setSelection(existingMarks(doc(), clip_, edit.marks));
}

void DopeSheet::scaleSelection(double factor)
{
    if (selection_.empty()) return;
    try {
        applyEdit(scaleMarks(doc(), clip_, selection_, model_.time(), factor), tr("Scale keys"));
    } catch (const EditError&) {
        return;  // a factor of 0 or not a number: nothing changes
    }
}

void DopeSheet::promptScale()
{
    if (selection_.empty()) return;
    bool ok = false;
    const double factor = QInputDialog::getDouble(this, tr("Scale keys"), tr("Scale the selected keys about the playhead by:"),
                                                  1.0, -1000, 1000, 3, &ok);
    if (ok) scaleSelection(factor);
}

void DopeSheet::deleteSelection()
{
    if (selection_.empty() || !currentClip()) return;
    push(deleteMarks(doc(), clip_, selection_), tr("Delete keys"));
    setSelection({});
}

void DopeSheet::copySelection()
{
    if (!currentClip() || selection_.empty()) return;
    clipboard_ = copyMarks(doc(), clip_, selection_);
}

void DopeSheet::paste()
{
    if (clipboard_.empty() || !currentClip()) return;
    applyEdit(pasteMarks(doc(), clip_, clipboard_, model_.time()), tr("Paste keys"));
}

void DopeSheet::duplicateSelection()
{
    if (selection_.empty() || !currentClip()) return;
    applyEdit(duplicateMarks(doc(), clip_, selection_, 1 / fps()), tr("Duplicate keys"));
}

void DopeSheet::buildActions()
{
    using K = QKeySequence;
    scale_ = actions_.add(tr("Scale about playhead…"), {K(Qt::Key_S)}, [this] { promptScale(); });
    copy_ = actions_.add(tr("Copy keys"), {K(Qt::CTRL | Qt::Key_C)}, [this] { copySelection(); });
    paste_ = actions_.add(tr("Paste keys at playhead"), {K(Qt::CTRL | Qt::Key_V)}, [this] { paste(); });
    duplicate_ = actions_.add(tr("Duplicate keys"), {K(Qt::CTRL | Qt::Key_D)}, [this] { duplicateSelection(); });
    remove_ = actions_.add(tr("Delete keys"), {K(Qt::Key_Delete), K(Qt::Key_Backspace)}, [this] { deleteSelection(); });
    selectAll_ = actions_.add(tr("Select all"), {K(Qt::Key_A)}, [this] { selectAll(); });
    selectNone_ = actions_.add(tr("Select none"), {K(Qt::ALT | Qt::Key_A)}, [this] { selectNone(); });
    frame_ = actions_.add(tr("Frame clip"), {K(Qt::Key_Home)}, [this] { frameClip(); });
}

void DopeSheet::keyPressEvent(QKeyEvent* event)
{
    if (!actions_.triggerShortcut(event)) QWidget::keyPressEvent(event);
}

void DopeSheet::contextMenuEvent(QContextMenuEvent* event)
{
    // A right click on a mark that is not selected selects it first (Blender, Maya), so the
    // menu acts on what is under the mouse.
    const Hit hit = event->reason() == QContextMenuEvent::Mouse ? hitTest(event->pos()) : Hit{};
    if (hit.time) {
        const auto marks = marksAt(rows_[static_cast<std::size_t>(hit.row)], *hit.time);
        if (!std::all_of(marks.begin(), marks.end(), [&](const KeyMark& m) { return selection_.count(m) > 0; }))
            select(marks, Qt::NoModifier);
    }
    QMenu menu(this);
    const bool any = !selection_.empty();
    menu.addAction(scale_);
    menu.addSeparator();
    for (QAction* a : {copy_, paste_, duplicate_, remove_}) menu.addAction(a);
    menu.addSeparator();
    for (QAction* a : {selectAll_, selectNone_, frame_}) menu.addAction(a);
    for (QAction* a : {scale_, copy_, duplicate_, remove_}) a->setEnabled(any);
    paste_->setEnabled(!clipboard_.empty());
    menu.exec(event->globalPos());
    // Enabled again for the keys: each command checks what it needs itself.
    for (QAction* a : {scale_, copy_, paste_, duplicate_, remove_}) a->setEnabled(true);
}

}  // namespace kinema::editor
