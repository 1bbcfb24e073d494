#pragma once
// The mask editor: the scene's node tree with a search field and two checkboxes per node,
// "Masked" (the node takes the Mask node's "masked" input) and "Subtree" (its descendants
// too), for the document's current graph node when it is a Mask node (shown in the
// Properties panel's graph-node group). Each click is one undo step "Set mask"
// (setGraphNodeParams). The search shows the nodes whose name contains the text
// (case-insensitively) and their ancestors. The tree is rebuilt from the document after
// every change, so it never holds a second copy of the mask.
#include <QWidget>

#include "model/blend_graph.h"

class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace kinema::editor {

class DocumentModel;

class MaskEditor : public QWidget {
    Q_OBJECT
public:
    enum Column { kName, kMasked, kSubtree };
    explicit MaskEditor(DocumentModel& model, QWidget* parent = nullptr);

    QLineEdit* search() const { return search_; }
    QTreeWidget* tree() const { return tree_; }
    QTreeWidgetItem* itemFor(NodeId node) const;

signals:
    void edited(const QString& label);

private:
    const MaskNode* mask() const;
    void rebuild();
    void applyFilter();
    void itemChanged(QTreeWidgetItem* item, int column);

    DocumentModel& model_;
    QLineEdit* search_ = nullptr;
    QTreeWidget* tree_ = nullptr;
};

}  // namespace kinema::editor
