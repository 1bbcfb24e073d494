#pragma once
// The outliner: one tree with three sections, Scene (the node hierarchy, with mesh / skin
// / camera marks from an imported glTF), Clips and Graphs. Items hold ids (IdRole), never
// indexes. Selecting scene nodes sets the document's node selection and selecting a clip
// or graph makes it current; the tree follows the document back, comparing before it
// sets anything. Clips and graphs can be created, renamed (F2, double-click), duplicated
// and deleted (Delete), each one undo step. The tree is updated in place on every
// document change, so expansion and selection stay with their ids.
#include <QWidget>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "model/document.h"

class QAction;
class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace kinema::editor {

class DocumentModel;
struct NodeMarks;

// A clip item dragged out of the tree carries its ClipId (decimal) under this type; the
// Graph Editor makes a Clip node of it.
inline constexpr const char* kClipIdMime = "application/x-kinema-clip-id";

class Outliner : public QWidget {
    Q_OBJECT
public:
    enum Role { IdRole = Qt::UserRole, KindRole };
    enum Kind { SectionItem, NodeItem, ClipItem, GraphItem };
    enum Column { kName, kMarks };

    explicit Outliner(DocumentModel& model, QWidget* parent = nullptr);
    ~Outliner() override;

    QTreeWidget* tree() const { return tree_; }
    // Refusals and failures ("a clip named \"walk\" exists already").
    QLabel* status() const { return status_; }
    static Kind kindOf(const QTreeWidgetItem* item);
    static std::uint32_t idOf(const QTreeWidgetItem* item);
    QTreeWidgetItem* section(Kind kind) const;
    // The item of a node, clip or graph id, or nullptr.
    QTreeWidgetItem* itemFor(Kind kind, std::uint32_t id) const;

    // For the menus; New, Duplicate, Rename and Delete act on the tree's current item
    // (Rename and Delete have shortcuts F2 and Delete while the outliner has focus).
    QAction* newClipAction() const { return newClip_; }
    QAction* newGraphAction() const { return newGraph_; }
    QAction* renameAction() const { return rename_; }
    QAction* duplicateAction() const { return duplicate_; }
    QAction* deleteAction() const { return delete_; }

    // What the actions do, on an item given; false when refused (the reason in status()).
    bool renameItem(QTreeWidgetItem* item, const QString& name);
    bool duplicateItem(QTreeWidgetItem* item);
    bool deleteItem(QTreeWidgetItem* item);

signals:
    // An edit was pushed to the history.
    void edited(const QString& label);

private:
    void createActions();  // outliner_actions.cpp, with the edits they make
    void documentReset();
    void documentChanged();
    void syncScene();
    void syncList(Kind kind);
    void syncSelection();
    void followCurrent(Kind kind, std::uint32_t id);
    void treeSelectionChanged();
    void itemChanged(QTreeWidgetItem* item, int column);
    void contextMenu(const QPoint& pos);
    void updateActions();
    bool push(Document doc, const QString& label);
    void report(const QString& message);

    DocumentModel& model_;
    QTreeWidget* tree_ = nullptr;
    QLabel* status_ = nullptr;
    QTreeWidgetItem* sections_[3] = {};
    QAction* newClip_ = nullptr;
    QAction* newGraph_ = nullptr;
    QAction* rename_ = nullptr;
    QAction* duplicate_ = nullptr;
    QAction* delete_ = nullptr;
    // The scene section as built: each node's (id, parent), and the source its marks
    // came from, so an edit that changes neither costs no rebuild and no JSON parse.
    std::vector<std::pair<NodeId, NodeId>> sceneShape_;
    Cow<SourceAsset> marksSource_;
    Cow<Scene> syncedScene_;  // the scene the tree shows
    std::unordered_map<NodeId, QTreeWidgetItem*> nodeItems_;
};

}  // namespace kinema::editor
