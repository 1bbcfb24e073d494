#pragma once
// Undo history of document snapshots. Each entry is a whole Document whose unchanged
// parts are shared with its neighbours (model/cow.h), so undo restores a value and can
// never be wrong. An entry has a label, a merge key and a flag saying whether it is
// still open: a gesture (a drag) pushes with the same merge key on every mouse move and
// replaces its own open entry; commit() closes it, so the next gesture is a new entry
// even with the same key (two drags in a row are two undo steps).
#include <cstddef>
#include <string>
#include <vector>

#include "model/document.h"

namespace kinema {

struct HistoryPush {
    std::string mergeKey;  // empty: never merges
    bool commit = true;    // false keeps the entry open for the gesture's next step
};

class History {
public:
    explicit History(Document initial = {});

    const Document& current() const { return entries_[index_].doc; }

    // Records `doc` as the new current state. Discards the redo branch.
    void push(Document doc, std::string label, HistoryPush options = {});
    void push(Document doc, std::string label, std::string mergeKey, bool commit)
    {
        push(std::move(doc), std::move(label), HistoryPush{std::move(mergeKey), commit});
    }
    // Closes the open gesture entry, if any.
    void commit();

    bool canUndo() const { return index_ > 0; }
    bool canRedo() const { return index_ + 1 < entries_.size(); }
    bool undo();
    bool redo();
    // Makes entry `entry` current (undo or redo as many times as it takes); false if there is
    // no such entry or it is current already.
    bool goTo(std::size_t entry);

    // Entry 0 is the initial state; undoLabel is the label undo() would revert.
    std::size_t size() const { return entries_.size(); }
    std::size_t index() const { return index_; }
    const std::string& label(std::size_t entry) const { return entries_[entry].label; }
    std::string undoLabel() const { return canUndo() ? entries_[index_].label : std::string(); }
    std::string redoLabel() const { return canRedo() ? entries_[index_ + 1].label : std::string(); }

    // The clean marker: the entry that matches what is saved.
    void markClean() { clean_ = static_cast<long>(index_); }
    bool isClean() const { return clean_ == static_cast<long>(index_); }
    // The entry that matches the saved file, or -1 when none does any more.
    long cleanEntry() const { return clean_; }
    // Forgets the saved state (the file was deleted, or the document was never saved).
    void markDirty() { clean_ = -1; }

private:
    struct Entry {
        Document doc;
        std::string label;
        std::string mergeKey;
        bool open = false;
    };
    std::vector<Entry> entries_;
    std::size_t index_ = 0;
    long clean_ = 0;  // -1: no entry matches the saved file any more
};

}  // namespace kinema
