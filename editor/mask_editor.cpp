#include "editor/mask_editor.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <map>

#include "editor/document_model.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
constexpr int kIdRole = Qt::UserRole + 1;
}

MaskEditor::MaskEditor(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    search_ = new QLineEdit(this);
    search_->setPlaceholderText(tr("Search scene nodes…"));
    search_->setClearButtonEnabled(true);
    tree_ = new QTreeWidget(this);
    tree_->setColumnCount(3);
    tree_->setHeaderLabels({tr("Node"), tr("Masked"), tr("Subtree")});
    tree_->header()->setSectionResizeMode(kName, QHeaderView::Stretch);
    tree_->header()->setStretchLastSection(false);
    tree_->setMinimumHeight(140);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(search_);
    layout->addWidget(tree_);
    connect(search_, &QLineEdit::textChanged, this, &MaskEditor::applyFilter);
    connect(tree_, &QTreeWidget::itemChanged, this, &MaskEditor::itemChanged);
    connect(&model_, &DocumentModel::documentChanged, this, &MaskEditor::rebuild);
    connect(&model_, &DocumentModel::documentReset, this, &MaskEditor::rebuild);
    connect(&model_, &DocumentModel::currentGraphChanged, this, &MaskEditor::rebuild);
    connect(&model_, &DocumentModel::currentGraphNodeChanged, this, &MaskEditor::rebuild);
    rebuild();
}

const MaskNode* MaskEditor::mask() const
{
    const BlendGraph* g = model_.graph();
    const GraphNode* n = g ? g->find(model_.currentGraphNode()) : nullptr;
    return n ? std::get_if<MaskNode>(&n->params) : nullptr;
}

QTreeWidgetItem* MaskEditor::itemFor(NodeId node) const
{
    for (QTreeWidgetItemIterator it(tree_); *it; ++it)
        if ((*it)->data(kName, kIdRole).toUInt() == node) return *it;
    return nullptr;
}

void MaskEditor::rebuild()
{
    tree_->clear();
    const MaskNode* m = mask();
    setEnabled(m != nullptr);
    if (!m) return;
    // Items are made and checked before they join the tree: no itemChanged for them.
    const Scene& scene = *model_.document().scene;
    std::map<NodeId, QTreeWidgetItem*> items;
    for (const Node& n : scene.nodes) {
        auto* item = new QTreeWidgetItem;
        item->setText(kName, n.name.empty() ? tr("(node %1)").arg(n.id) : QString::fromStdString(n.name));
        item->setData(kName, kIdRole, n.id);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
        const auto e = std::find_if(m->entries.begin(), m->entries.end(), [&](const MaskEntry& x) { return x.node == n.id; });
        item->setCheckState(kMasked, e != m->entries.end() ? Qt::Checked : Qt::Unchecked);
        item->setCheckState(kSubtree, e != m->entries.end() && e->subtree ? Qt::Checked : Qt::Unchecked);
        items[n.id] = item;
    }
    std::vector<QTreeWidgetItem*> roots;
    for (const Node& n : scene.nodes) {
        const auto parent = items.find(n.parent);
        if (parent != items.end()) parent->second->addChild(items[n.id]);
        else roots.push_back(items[n.id]);
    }
    for (QTreeWidgetItem* r : roots) tree_->addTopLevelItem(r);
    tree_->expandAll();
    applyFilter();
}

void MaskEditor::applyFilter()
{
    const QString text = search_->text().trimmed();
    // Post-order: a node shows if it matches or a descendant shows.
    const auto visit = [&](auto& self, QTreeWidgetItem* item) -> bool {
        bool shown = text.isEmpty() || item->text(kName).contains(text, Qt::CaseInsensitive);
        for (int i = 0; i < item->childCount(); ++i) shown = self(self, item->child(i)) || shown;
        item->setHidden(!shown);
        return shown;
    };
    for (int i = 0; i < tree_->topLevelItemCount(); ++i) visit(visit, tree_->topLevelItem(i));
}

void MaskEditor::itemChanged(QTreeWidgetItem* item, int column)
{
    const MaskNode* m = mask();
    const int graph = model_.currentGraphIndex();
    if (!m || graph < 0 || (column != kMasked && column != kSubtree)) return;
    const NodeId id = item->data(kName, kIdRole).toUInt();
    MaskNode next = *m;
    auto e = std::find_if(next.entries.begin(), next.entries.end(), [&](const MaskEntry& x) { return x.node == id; });
    const bool on = item->checkState(column) == Qt::Checked;
    if (column == kMasked && !on && e != next.entries.end()) next.entries.erase(e);
    else if (column == kMasked && on && e == next.entries.end()) next.entries.push_back({id, false});
    else if (column == kSubtree && e != next.entries.end()) e->subtree = on;
    else if (column == kSubtree && on) next.entries.push_back({id, true});  // subtree implies the node
    if (next == *m) return;  // the tree already shows the document
    try {
        model_.push(setGraphNodeParams(model_.document(), static_cast<std::size_t>(graph), model_.currentGraphNode(), next), "Set mask");
        emit edited(tr("Set mask"));
    } catch (const EditError& err) {
        emit edited(QString::fromStdString(err.what()));
        rebuild();
    }
}

}  // namespace kinema::editor
