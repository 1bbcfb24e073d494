#pragma once
// The History panel: one row per undo entry, by label (entry 0 is "Original"), the current
// entry selected and bold, entries past it (the redo branch) greyed, and the entry that
// matches the saved file marked with a disk icon and " (saved)". Clicking a row (or Enter
// on it) makes that entry current. It follows the document model's historyChanged.
#include <QWidget>

class QListWidget;
class QModelIndex;

namespace kinema::editor {

class DocumentModel;

class HistoryPanel : public QWidget {
    Q_OBJECT
public:
    explicit HistoryPanel(DocumentModel& model, QWidget* parent = nullptr);

    QListWidget* list() const { return list_; }

private:
    void refresh();
    void chosen(const QModelIndex& index);

    DocumentModel& model_;
    QListWidget* list_ = nullptr;
};

}  // namespace kinema::editor
