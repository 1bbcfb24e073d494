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

void DopeSheet::keyPressEvent(QKeyEvent* event)
{
    const auto mods = event->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier | Qt::AltModifier);
    const int key = event->key();
    if (mods == Qt::NoModifier) {
        switch (key) {
        case Qt::Key_Home: return frameClip();
        case Qt::Key_Delete:
        case Qt::Key_Backspace: return deleteSelection();
        case Qt::Key_A: return selectAll();
        case Qt::Key_S: return promptScale();
        default: break;
        }
    } else if (mods == Qt::AltModifier && key == Qt::Key_A) {
        return selectNone();
    } else if (mods == Qt::ControlModifier) {
        switch (key) {
        case Qt::Key_C: return copySelection();
        case Qt::Key_V: return paste();
        case Qt::Key_D: return duplicateSelection();
        default: break;
        }
    }
    QWidget::keyPressEvent(event);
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
    menu.addAction(tr("Scale about playhead…"), QKeySequence(Qt::Key_S), this, &DopeSheet::promptScale)->setEnabled(any);
    menu.addSeparator();
    menu.addAction(tr("Copy keys"), QKeySequence(Qt::CTRL | Qt::Key_C), this, &DopeSheet::copySelection)->setEnabled(any);
    menu.addAction(tr("Paste keys at playhead"), QKeySequence(Qt::CTRL | Qt::Key_V), this, &DopeSheet::paste)
        ->setEnabled(!clipboard_.empty());
    menu.addAction(tr("Duplicate keys"), QKeySequence(Qt::CTRL | Qt::Key_D), this, &DopeSheet::duplicateSelection)
        ->setEnabled(any);
    menu.addAction(tr("Delete keys"), QKeySequence(Qt::Key_Delete), this, &DopeSheet::deleteSelection)->setEnabled(any);
    menu.addSeparator();
    menu.addAction(tr("Select all"), QKeySequence(Qt::Key_A), this, &DopeSheet::selectAll);
    menu.addAction(tr("Select none"), QKeySequence(Qt::ALT | Qt::Key_A), this, &DopeSheet::selectNone);
    menu.addAction(tr("Frame clip"), QKeySequence(Qt::Key_Home), this, &DopeSheet::frameClip);
    menu.exec(event->globalPos());
}

}  // namespace kinema::editor
