#include "editor/history_panel.h"

#include <QApplication>
#include <QListWidget>
#include <QStyle>
#include <QVBoxLayout>

#include "editor/document_model.h"

namespace kinema::editor {

HistoryPanel::HistoryPanel(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("historyList"));
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setUniformItemSizes(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(list_);

    // Only a click or Enter jumps: the list's own current-row changes (as refresh() sets it,
    // or arrow keys) never do, so no guard is needed while it is refilled.
    connect(list_, &QListWidget::clicked, this, &HistoryPanel::chosen);
    connect(list_, &QListWidget::activated, this, &HistoryPanel::chosen);
    connect(&model_, &DocumentModel::historyChanged, this, &HistoryPanel::refresh);
    refresh();
}

void HistoryPanel::chosen(const QModelIndex& index)
{
    if (index.isValid()) model_.goTo(static_cast<std::size_t>(index.row()));
}

// Rows are updated in place, not rebuilt: a drag replaces its open entry on every mouse move.
void HistoryPanel::refresh()
{
    const History& h = model_.history();
    const int size = static_cast<int>(h.size());
    while (list_->count() > size) delete list_->takeItem(list_->count() - 1);
    while (list_->count() < size) list_->addItem(new QListWidgetItem);
    const int current = static_cast<int>(h.index());
    const QIcon disk = QApplication::style()->standardIcon(QStyle::SP_DialogSaveButton);
    const QBrush redo = list_->palette().brush(QPalette::Disabled, QPalette::Text);
    for (int i = 0; i < size; ++i) {
        QListWidgetItem* item = list_->item(i);
        const std::size_t entry = static_cast<std::size_t>(i);
        const bool saved = h.cleanEntry() == static_cast<long>(i);
        QString text = i == 0 ? tr("Original") : QString::fromStdString(h.label(entry));
        if (saved) text += tr(" (saved)");
        item->setText(text);
        item->setIcon(saved ? disk : QIcon());
        QFont font = list_->font();
        font.setBold(i == current);
        item->setFont(font);
        item->setForeground(i > current ? redo : list_->palette().brush(QPalette::Text));
    }
    list_->setCurrentRow(current);
    list_->scrollToItem(list_->item(current));
}

}  // namespace kinema::editor
