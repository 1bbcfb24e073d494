#include "editor/outliner.h"

#include <QHeaderView>
#include <QLabel>
#include <QMimeData>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <set>

#include "editor/document_model.h"
#include "editor/scene_marks.h"

namespace kinema::editor {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QTreeWidgetItem* makeItem(Outliner::Kind kind, std::uint32_t id, const QString& text, bool editable)
{
    auto* item = new QTreeWidgetItem;
    item->setText(Outliner::kName, text);
    item->setData(0, Outliner::IdRole, id);
    item->setData(0, Outliner::KindRole, kind);
    Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (editable) flags |= Qt::ItemIsEditable;
    if (kind == Outliner::ClipItem) flags |= Qt::ItemIsDragEnabled;  // onto the Graph Editor
    item->setFlags(flags);
    return item;
}

QString nodeText(const Node& node)
{
    return node.name.empty() ? QStringLiteral("(node %1)").arg(node.id) : qs(node.name);
}

QString marksText(const NodeMarks* marks)
{
    if (!marks) return {};
    QStringList parts;
    if (marks->mesh) parts << QStringLiteral("mesh");
    if (marks->skin) parts << QStringLiteral("skin");
    if (marks->camera) parts << QStringLiteral("camera");
    return parts.join(QStringLiteral(", "));
}

// Clip items can be dragged (onto the Graph Editor) as kClipIdMime.
class ClipDragTree : public QTreeWidget {
public:
    using QTreeWidget::QTreeWidget;

protected:
    QStringList mimeTypes() const override { return {QString::fromLatin1(kClipIdMime)}; }
    QMimeData* mimeData(const QList<QTreeWidgetItem*>& items) const override
    {
        for (const QTreeWidgetItem* item : items)
            if (Outliner::kindOf(item) == Outliner::ClipItem) {
                auto* mime = new QMimeData;
                mime->setData(QString::fromLatin1(kClipIdMime), QByteArray::number(Outliner::idOf(item)));
                return mime;
            }
        return nullptr;
    }
};

// The model index of an item, for one selection-model call that sets the whole selection
// (item by item would report every half-made state to the document).
QModelIndex indexOf(const QTreeWidget* tree, QTreeWidgetItem* item)
{
    QTreeWidgetItem* parent = item->parent();
    if (!parent) return tree->model()->index(tree->indexOfTopLevelItem(item), 0);
    return tree->model()->index(parent->indexOfChild(item), 0, indexOf(tree, parent));
}

}  // namespace

Outliner::Outliner(DocumentModel& model, QWidget* parent) : QWidget(parent), model_(model)
{
    tree_ = new ClipDragTree(this);
    tree_->setDragEnabled(true);
    tree_->setDragDropMode(QAbstractItemView::DragOnly);
    tree_->setColumnCount(2);
    tree_->setHeaderLabels({tr("Name"), tr("Has")});
    // A rig's hierarchy runs ten or twenty levels deep: the names keep their full width
    // (the tree scrolls sideways, as Blender's outliner does) instead of being squeezed to
    // nothing by the indentation. Both columns fit their contents: a stretched last column
    // would keep its default 100 px and make the tree scroll where nothing is hidden.
    tree_->setIndentation(14);
    tree_->header()->setStretchLastSection(false);
    tree_->header()->setSectionResizeMode(kName, QHeaderView::ResizeToContents);
    tree_->header()->setSectionResizeMode(kMarks, QHeaderView::ResizeToContents);
    tree_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    tree_->setContextMenuPolicy(Qt::CustomContextMenu);
    const QString titles[3] = {tr("Scene"), tr("Clips"), tr("Graphs")};
    for (int i = 0; i < 3; ++i) {
        sections_[i] = makeItem(SectionItem, static_cast<std::uint32_t>(i), titles[i], false);
        sections_[i]->setFlags(Qt::ItemIsEnabled);
        tree_->addTopLevelItem(sections_[i]);
        sections_[i]->setExpanded(true);
    }
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tree_);
    layout->addWidget(status_);

    createActions();

    connect(&model_, &DocumentModel::documentReset, this, &Outliner::documentReset);
    connect(&model_, &DocumentModel::documentChanged, this, &Outliner::documentChanged);
    connect(&model_, &DocumentModel::nodeSelectionChanged, this, &Outliner::syncSelection);
    connect(&model_, &DocumentModel::currentClipChanged, this, [this](ClipId clip) { followCurrent(ClipItem, clip); });
    connect(&model_, &DocumentModel::currentGraphChanged, this, [this](GraphId graph) { followCurrent(GraphItem, graph); });
    connect(tree_, &QTreeWidget::itemSelectionChanged, this, &Outliner::treeSelectionChanged);
    connect(tree_, &QTreeWidget::itemChanged, this, &Outliner::itemChanged);
    connect(tree_, &QTreeWidget::currentItemChanged, this, &Outliner::updateActions);
    connect(tree_, &QTreeWidget::customContextMenuRequested, this, &Outliner::contextMenu);
    documentReset();
}

Outliner::Kind Outliner::kindOf(const QTreeWidgetItem* item)
{
    return static_cast<Kind>(item->data(0, KindRole).toInt());
}

std::uint32_t Outliner::idOf(const QTreeWidgetItem* item) { return item->data(0, IdRole).toUInt(); }

// An editor open on an item commits as the tree goes; by then this object's members are
// gone, so the tree must not reach them.
Outliner::~Outliner() { disconnect(tree_, nullptr, this, nullptr); }

QTreeWidgetItem* Outliner::section(Kind kind) const
{
    switch (kind) {
    case NodeItem: return sections_[0];
    case ClipItem: return sections_[1];
    case GraphItem: return sections_[2];
    case SectionItem: break;
    }
    return nullptr;
}

QTreeWidgetItem* Outliner::itemFor(Kind kind, std::uint32_t id) const
{
    if (kind == NodeItem) {
        const auto it = nodeItems_.find(id);
        return it == nodeItems_.end() ? nullptr : it->second;
    }
    QTreeWidgetItem* list = section(kind);
    if (!list) return nullptr;
    for (int i = 0; i < list->childCount(); ++i)
        if (idOf(list->child(i)) == id) return list->child(i);
    return nullptr;
}

void Outliner::documentReset()
{
    for (QTreeWidgetItem* s : sections_) qDeleteAll(s->takeChildren());
    nodeItems_.clear();
    sceneShape_.clear();
    marksSource_ = Cow<SourceAsset>();
    syncedScene_ = Cow<Scene>();
    status_->clear();
    documentChanged();
    tree_->expandAll();
}

void Outliner::documentChanged()
{
    syncScene();
    syncList(ClipItem);
    syncList(GraphItem);
    syncSelection();
    updateActions();
}

// Rebuilt only when a node was added, removed or re-parented; names and marks in place.
void Outliner::syncScene()
{
    const Document& doc = model_.document();
    // Most edits (every step of a key drag) share the scene and the source: nothing to do.
    if (doc.scene.sharesWith(syncedScene_) && doc.source.sharesWith(marksSource_)) return;
    syncedScene_ = doc.scene;
    const Scene& scene = *doc.scene;
    std::vector<std::pair<NodeId, NodeId>> shape;
    shape.reserve(scene.nodes.size());
    for (const Node& n : scene.nodes) shape.emplace_back(n.id, n.parent);
    const bool marksStale = !doc.source.sharesWith(marksSource_);
    if (shape == sceneShape_ && !marksStale) {
        for (const Node& n : scene.nodes) nodeItems_.at(n.id)->setText(kName, nodeText(n));
        return;
    }
    const auto marks = sceneMarks(doc);
    marksSource_ = doc.source;
    const auto marksOf = [&](NodeId id) {
        const auto it = marks.find(id);
        return marksText(it == marks.end() ? nullptr : &it->second);
    };
    if (shape == sceneShape_) {
        for (const Node& n : scene.nodes) {
            nodeItems_.at(n.id)->setText(kName, nodeText(n));
            nodeItems_.at(n.id)->setText(kMarks, marksOf(n.id));
        }
        return;
    }
    std::set<NodeId> collapsed;
    for (const auto& [id, item] : nodeItems_)
        if (item->childCount() > 0 && !item->isExpanded()) collapsed.insert(id);
    // Emptied first: while the old items leave, the selected nodes have no item, and
    // treeSelectionChanged keeps a node it does not show.
    nodeItems_.clear();
    qDeleteAll(sections_[0]->takeChildren());
    sceneShape_ = shape;
    // Items are filled in before they join the tree, so building reports no itemChanged.
    for (const Node& n : scene.nodes) {
        QTreeWidgetItem* item = makeItem(NodeItem, n.id, nodeText(n), false);
        item->setText(kMarks, marksOf(n.id));
        nodeItems_[n.id] = item;
    }
    const NodeLookup lookup(scene);
    for (const Node& n : scene.nodes) {
        // A parent missing or on a cycle (validate() reports both) puts the node at the top.
        bool cycle = false;
        NodeId up = n.parent;
        for (std::size_t steps = 0; up != kNoNode && !cycle; ++steps) {
            const int index = lookup.indexOf(up);
            if (index < 0) break;
            cycle = up == n.id || steps > scene.nodes.size();
            up = scene.nodes[static_cast<std::size_t>(index)].parent;
        }
        const auto parentItem = nodeItems_.find(n.parent);
        if (cycle || parentItem == nodeItems_.end()) sections_[0]->addChild(nodeItems_[n.id]);
        else parentItem->second->addChild(nodeItems_[n.id]);
    }
    for (const auto& [id, item] : nodeItems_) item->setExpanded(!collapsed.count(id));
}

// Clips or graphs in document order, reusing each id's item.
void Outliner::syncList(Kind kind)
{
    const Document& doc = model_.document();
    std::vector<std::pair<std::uint32_t, QString>> wanted;
    if (kind == ClipItem)
        for (const auto& c : doc.clips) wanted.emplace_back(c->id, qs(c->name));
    else
        for (const auto& g : doc.graphs) wanted.emplace_back(g->id, qs(g->name));
    QTreeWidgetItem* list = section(kind);
    for (int i = 0; i < static_cast<int>(wanted.size()); ++i) {
        const auto& [id, name] = wanted[static_cast<std::size_t>(i)];
        int found = -1;
        for (int j = i; j < list->childCount() && found < 0; ++j)
            if (idOf(list->child(j)) == id) found = j;
        if (found < 0) list->insertChild(i, makeItem(kind, id, name, true));
        else if (found != i) list->insertChild(i, list->takeChild(found));
        QTreeWidgetItem* item = list->child(i);
        if (item->text(kName) != name) item->setText(kName, name);
    }
    while (list->childCount() > static_cast<int>(wanted.size())) delete list->takeChild(list->childCount() - 1);
}

// The tree shows the document's selection: its nodes, its current clip and graph.
void Outliner::syncSelection()
{
    std::set<QTreeWidgetItem*> wanted;
    for (NodeId n : model_.selectedNodes())
        if (QTreeWidgetItem* item = itemFor(NodeItem, n)) wanted.insert(item);
    if (QTreeWidgetItem* item = itemFor(ClipItem, model_.currentClip())) wanted.insert(item);
    if (QTreeWidgetItem* item = itemFor(GraphItem, model_.currentGraph())) wanted.insert(item);
    const QList<QTreeWidgetItem*> shown = tree_->selectedItems();
    if (std::set<QTreeWidgetItem*>(shown.begin(), shown.end()) == wanted) return;
    QItemSelection selection;
    for (QTreeWidgetItem* item : wanted) {
        const QModelIndex index = indexOf(tree_, item);
        selection.select(index, index);
    }
    tree_->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

// A clip or graph that became current (a new one, a duplicate, the neighbour of a deleted
// one) also becomes the tree's current item when that was a clip or graph or nothing, so
// F2 and Delete act on what the views show.
void Outliner::followCurrent(Kind kind, std::uint32_t id)
{
    QTreeWidgetItem* item = itemFor(kind, id);
    QTreeWidgetItem* current = tree_->currentItem();
    if (item && item != current && (!current || kindOf(current) == ClipItem || kindOf(current) == GraphItem))
        tree_->setCurrentItem(item, 0, QItemSelectionModel::NoUpdate);
    syncSelection();
}

// The current item says what the user picked: a clip or graph becomes current, anything
// else sets the node selection. Either way the tree then shows the document's state.
void Outliner::treeSelectionChanged()
{
    QTreeWidgetItem* current = tree_->currentItem();
    const Kind kind = current ? kindOf(current) : SectionItem;
    if (kind == ClipItem && current->isSelected()) {
        model_.setCurrentClip(idOf(current));
    } else if (kind == GraphItem && current->isSelected()) {
        model_.setCurrentGraph(idOf(current));
    } else {
        std::set<NodeId> picked;
        for (QTreeWidgetItem* item : tree_->selectedItems())
            if (kindOf(item) == NodeItem) picked.insert(idOf(item));
        // Selection order: the nodes kept in the order they were chosen, then the new
        // ones, the current item last (it becomes the active node). A selected node the
        // tree has no item for is not the tree's to drop.
        std::vector<NodeId> order;
        for (NodeId n : model_.selectedNodes())
            if (picked.erase(n) || !itemFor(NodeItem, n)) order.push_back(n);
        const NodeId active = kind == NodeItem && current->isSelected() ? idOf(current) : kNoNode;
        for (NodeId n : picked)
            if (n != active) order.push_back(n);
        if (active != kNoNode) {
            std::erase(order, active);
            order.push_back(active);
        }
        model_.setSelectedNodes(std::move(order));
    }
    syncSelection();
}

void Outliner::itemChanged(QTreeWidgetItem* item, int column)
{
    if (column != kName) return;
    const Kind kind = kindOf(item);
    const Document& doc = model_.document();
    QString name;
    if (kind == ClipItem) {
        const int i = doc.clipIndexOf(idOf(item));
        if (i >= 0) name = qs(doc.clips[static_cast<std::size_t>(i)]->name);
    } else if (kind == GraphItem) {
        const int i = doc.graphIndexOf(idOf(item));
        if (i >= 0) name = qs(doc.graphs[static_cast<std::size_t>(i)]->name);
    } else {
        return;
    }
    if (item->text(kName) != name) renameItem(item, item->text(kName));
}

}  // namespace kinema::editor
