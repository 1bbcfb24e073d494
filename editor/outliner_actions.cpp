// The outliner's edits: new, rename, duplicate and delete for clips and graphs, each one
// undo step (editor/outliner_edits.h builds the documents), and the context menu.
#include "editor/outliner.h"

#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QTreeWidget>

#include <variant>

#include "editor/document_model.h"
#include "editor/outliner_edits.h"
#include "model/edits.h"

namespace kinema::editor {

namespace {
QString qs(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

void Outliner::createActions()
{
    newClip_ = new QAction(tr("New clip"), this);
    newGraph_ = new QAction(tr("New graph"), this);
    rename_ = new QAction(tr("Rename"), this);
    duplicate_ = new QAction(tr("Duplicate"), this);
    delete_ = new QAction(tr("Delete"), this);
    rename_->setShortcut(QKeySequence(Qt::Key_F2));
    delete_->setShortcut(QKeySequence(QKeySequence::Delete));
    for (QAction* a : {rename_, delete_}) {
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(a);
    }
    connect(newClip_, &QAction::triggered, this, [this] {
        try {
            Document doc = newClip(model_.document());
            const Clip& made = *doc.clips.back();
            const ClipId id = made.id;
            const QString label = tr("New clip \"%1\"").arg(qs(made.name));
            push(std::move(doc), label);
            model_.setCurrentClip(id);
        } catch (const EditError& e) {
            report(qs(e.what()));
        }
    });
    connect(newGraph_, &QAction::triggered, this, [this] {
        try {
            Document doc = newGraph(model_.document());
            const BlendGraph& made = *doc.graphs.back();
            const GraphId id = made.id;
            const QString label = tr("New graph \"%1\"").arg(qs(made.name));
            push(std::move(doc), label);
            model_.setCurrentGraph(id);
        } catch (const EditError& e) {
            report(qs(e.what()));
        }
    });
    connect(rename_, &QAction::triggered, this, [this] {
        QTreeWidgetItem* item = tree_->currentItem();
        if (item && (kindOf(item) == ClipItem || kindOf(item) == GraphItem)) tree_->editItem(item, kName);
    });
    connect(duplicate_, &QAction::triggered, this, [this] { duplicateItem(tree_->currentItem()); });
    connect(delete_, &QAction::triggered, this, [this] { deleteItem(tree_->currentItem()); });

}

bool Outliner::renameItem(QTreeWidgetItem* item, const QString& name)
{
    if (!item) return false;
    const Kind kind = kindOf(item);
    if (kind != ClipItem && kind != GraphItem) return false;
    const Document& doc = model_.document();
    const std::uint32_t id = idOf(item);
    const int index = kind == ClipItem ? doc.clipIndexOf(id) : doc.graphIndexOf(id);
    if (index < 0) return false;
    const std::size_t i = static_cast<std::size_t>(index);
    const QString old = qs(kind == ClipItem ? doc.clips[i]->name : doc.graphs[i]->name);
    if (name == old) return false;
    try {
        Document edited = kind == ClipItem ? renameClipAndUses(doc, id, name.toStdString())
                                           : renameGraphById(doc, id, name.toStdString());
        const QString what = kind == ClipItem ? tr("clip") : tr("graph");
        return push(std::move(edited), tr("Rename %1 \"%2\" to \"%3\"").arg(what, old, name));
    } catch (const EditError& e) {
        report(tr("Not renamed: %1").arg(qs(e.what())));
        item->setText(kName, old);  // the document did not change: show its name again
        return false;
    }
}

bool Outliner::duplicateItem(QTreeWidgetItem* item)
{
    if (!item) return false;
    const Kind kind = kindOf(item);
    const std::uint32_t id = idOf(item);
    try {
        if (kind == ClipItem) {
            Document doc = duplicateClip(model_.document(), id);
            const ClipId made = doc.clips.back()->id;
            push(std::move(doc), tr("Duplicate clip \"%1\"").arg(item->text(kName)));
            model_.setCurrentClip(made);
            return true;
        }
        if (kind == GraphItem) {
            Document doc = duplicateGraph(model_.document(), id);
            const GraphId made = doc.graphs.back()->id;
            push(std::move(doc), tr("Duplicate graph \"%1\"").arg(item->text(kName)));
            model_.setCurrentGraph(made);
            return true;
        }
    } catch (const EditError& e) {
        report(qs(e.what()));
    }
    return false;
}

bool Outliner::deleteItem(QTreeWidgetItem* item)
{
    if (!item) return false;
    const Kind kind = kindOf(item);
    if (kind != ClipItem && kind != GraphItem) return false;
    const Document& doc = model_.document();
    const std::uint32_t id = idOf(item);
    const QString name = item->text(kName);
    // The neighbour that becomes current when the current one goes: the next, else the previous.
    const auto neighbour = [](const auto& list, int index) -> std::uint32_t {
        const std::size_t i = static_cast<std::size_t>(index);
        if (i + 1 < list.size()) return list[i + 1]->id;
        return i > 0 ? list[i - 1]->id : 0;
    };
    try {
        if (kind == ClipItem) {
            const bool current = model_.currentClip() == id;
            const ClipId next = neighbour(doc.clips, doc.clipIndexOf(id));
            QStringList users;
            for (const auto& g : doc.graphs)
                for (const GraphNode& n : g->nodes)
                    if (const auto* play = std::get_if<ClipNode>(&n.params); play && qs(play->clip) == name) {
                        users << qs(g->name);
                        break;
                    }
            push(removeClipById(doc, id), tr("Delete clip \"%1\"").arg(name));
            if (current) model_.setCurrentClip(next);
            if (!users.isEmpty()) report(tr("Graphs still playing \"%1\": %2").arg(name, users.join(QStringLiteral(", "))));
            return true;
        }
        const bool current = model_.currentGraph() == id;
        const GraphId next = neighbour(doc.graphs, doc.graphIndexOf(id));
        push(removeGraphById(doc, id), tr("Delete graph \"%1\"").arg(name));
        if (current) model_.setCurrentGraph(next);
        return true;
    } catch (const EditError& e) {
        report(qs(e.what()));
        return false;
    }
}

void Outliner::contextMenu(const QPoint& pos)
{
    if (QTreeWidgetItem* item = tree_->itemAt(pos)) {
        if (item->isSelected()) tree_->setCurrentItem(item, 0, QItemSelectionModel::NoUpdate);
        else tree_->setCurrentItem(item);
    }
    QMenu menu(this);
    menu.addAction(newClip_);
    menu.addAction(newGraph_);
    menu.addSeparator();
    menu.addAction(rename_);
    menu.addAction(duplicate_);
    menu.addAction(delete_);
    menu.exec(tree_->viewport()->mapToGlobal(pos));
}

void Outliner::updateActions()
{
    QTreeWidgetItem* item = tree_->currentItem();
    const bool editable = item && (kindOf(item) == ClipItem || kindOf(item) == GraphItem);
    rename_->setEnabled(editable);
    duplicate_->setEnabled(editable);
    delete_->setEnabled(editable);
}

bool Outliner::push(Document doc, const QString& label)
{
    status_->clear();
    model_.push(std::move(doc), label.toStdString());
    emit edited(label);
    return true;
}

void Outliner::report(const QString& message) { status_->setText(message); }

}  // namespace kinema::editor
