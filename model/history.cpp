#include "model/history.h"

namespace kinema {

History::History(Document initial) { entries_.push_back({std::move(initial), std::string(), std::string(), false}); }

void History::push(Document doc, std::string label, HistoryPush options)
{
    if (canRedo()) {
        entries_.erase(entries_.begin() + static_cast<long>(index_) + 1, entries_.end());
        if (clean_ > static_cast<long>(index_)) clean_ = -1;
    }
    Entry& top = entries_[index_];
    if (index_ > 0 && top.open && !options.mergeKey.empty() && top.mergeKey == options.mergeKey) {
        top.doc = std::move(doc);
        top.label = std::move(label);
        top.open = !options.commit;
        if (clean_ == static_cast<long>(index_)) clean_ = -1;  // the saved state is gone
        return;
    }
    top.open = false;
    entries_.push_back({std::move(doc), std::move(label), std::move(options.mergeKey), !options.commit});
    ++index_;
}

void History::commit() { entries_[index_].open = false; }

bool History::undo()
{
    if (!canUndo()) return false;
    entries_[index_].open = false;
    --index_;
    return true;
}

bool History::redo()
{
    if (!canRedo()) return false;
    entries_[index_].open = false;
    ++index_;
    return true;
}

bool History::goTo(std::size_t entry)
{
    if (entry >= entries_.size() || entry == index_) return false;
    entries_[index_].open = false;
    index_ = entry;
    return true;
}

}  // namespace kinema
