// The outliner on the demo document and on imported glTF files, driven by real clicks and
// keys (QTest, offscreen). Expectations come from the files themselves (the demo's parents
// and the glTF nodes' mesh / skin as the files declare them, written out by hand here) or
// from the model's own edits applied directly to the original document.
#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QScrollBar>
#include <QTimer>
#include <QTreeWidget>
#include <QtTest>

#include <map>

#include "demo_document.h"
#include "editor/document_model.h"
#include "editor/outliner.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "model/ids.h"

using namespace kinema;
using namespace kinema::editor;

namespace {

Document demo() { return test::demoDocument(); }

// The middle of the item's name, where a user clicks (the row also spans the Has column).
QPoint centre(QTreeWidget* tree, QTreeWidgetItem* item)
{
    const QRect row = tree->visualItemRect(item);
    const QHeaderView* header = tree->header();
    const int nameEnd = header->sectionViewportPosition(Outliner::kName) + header->sectionSize(Outliner::kName);
    return {(row.left() + nameEnd) / 2, row.center().y()};
}

void click(QTreeWidget* tree, QTreeWidgetItem* item, Qt::KeyboardModifiers mods = Qt::NoModifier)
{
    QVERIFY(item);
    tree->scrollToItem(item);
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, mods, centre(tree, item));
}

ClipId clipId(const Document& doc, const std::string& name) { return doc.clips[static_cast<std::size_t>(doc.clipIndex(name))]->id; }

// Types `text` into the editor F2 opens on the current item and presses Return.
void renameWithKeys(QTreeWidget* tree, const QString& text)
{
    QTest::keyClick(tree, Qt::Key_F2);
    auto* editor = tree->findChild<QLineEdit*>();
    QVERIFY(editor);
    editor->selectAll();
    QTest::keyClicks(editor, text);
    QTest::keyClick(editor, Qt::Key_Return);
    QCoreApplication::processEvents();  // the delegate commits on Return through a queued call
}

}  // namespace

class OutlinerTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    Outliner* outliner = nullptr;
    Document original;

    QTreeWidgetItem* node(NodeId id) const { return outliner->itemFor(Outliner::NodeItem, id); }
    QTreeWidgetItem* clip(const std::string& name) const
    {
        const int index = model->document().clipIndex(name);
        return index < 0 ? nullptr
                         : outliner->itemFor(Outliner::ClipItem, model->document().clips[static_cast<std::size_t>(index)]->id);
    }

private slots:
    void init()
    {
        original = demo();
        model = new DocumentModel;
        model->reset(original);
        outliner = new Outliner(*model);
        outliner->resize(400, 900);
        outliner->show();
        QVERIFY(QTest::qWaitForWindowActive(outliner));
        outliner->tree()->setFocus();
    }

    void cleanup()
    {
        delete outliner;
        delete model;
    }

    void aDeepRigKeepsEveryNameWhole()
    {
        // rigged_figure.glb (Khronos sample): joints nine levels deep. In a narrow dock
        // each name's cell is still as wide as its text, and the tree scrolls sideways.
        DocumentModel rig;
        rig.reset(importGltf(std::string(KINEMA_SHARED_DIR) + "/assets/khronos-samples/rigged_figure.glb").doc);
        Outliner narrow(rig);
        narrow.resize(200, 700);
        narrow.show();
        QVERIFY(QTest::qWaitForWindowExposed(&narrow));
        QTreeWidget* tree = narrow.tree();
        const QFontMetrics metrics(tree->font());
        const QHeaderView* header = tree->header();
        const int nameEnd = header->sectionViewportPosition(Outliner::kName) + header->sectionSize(Outliner::kName);
        int checked = 0;
        for (const Node& n : rig.document().scene->nodes) {
            QTreeWidgetItem* item = narrow.itemFor(Outliner::NodeItem, n.id);
            QVERIFY(item);
            const int cell = nameEnd - tree->visualItemRect(item).left();
            QVERIFY2(cell >= metrics.horizontalAdvance(item->text(Outliner::kName)),
                     qPrintable(item->text(Outliner::kName) + QStringLiteral(" gets %1 px").arg(cell)));
            ++checked;
        }
        QCOMPARE(checked, 22);
        QVERIFY(tree->horizontalScrollBar()->maximum() > 0);

        // The demo (six levels) in a dock as wide as the main window gives it needs no
        // sideways scrolling.
        outliner->resize(210, 900);
        QCoreApplication::processEvents();
        QCOMPARE(outliner->tree()->horizontalScrollBar()->maximum(), 0);
    }

    void sceneTreeFollowsTheDemosParents()
    {
        // resources/demo.kinema: lamp_base > lower_arm > upper_arm > head > shade > bulb.
        const std::map<NodeId, std::pair<QString, NodeId>> expected = {
            {1, {"lamp_base", 0}}, {2, {"lower_arm", 1}}, {3, {"upper_arm", 2}},
            {4, {"head", 3}},      {5, {"shade", 4}},     {6, {"bulb", 5}}};
        QTreeWidgetItem* scene = outliner->section(Outliner::NodeItem);
        QCOMPARE(scene->childCount(), 1);
        for (const auto& [id, nameParent] : expected) {
            QTreeWidgetItem* item = node(id);
            QVERIFY(item);
            QCOMPARE(item->text(Outliner::kName), nameParent.first);
            QCOMPARE(item->data(0, Outliner::IdRole).toUInt(), id);
            if (nameParent.second == 0) QCOMPARE(item->parent(), scene);
            else QCOMPARE(item->parent(), node(nameParent.second));
            QCOMPARE(item->text(Outliner::kMarks), QString());  // a .kinema has no glTF source
        }
        QTreeWidgetItem* clips = outliner->section(Outliner::ClipItem);
        QCOMPARE(clips->childCount(), 3);
        QCOMPARE(clips->child(1)->text(0), QStringLiteral("look_around"));
        QCOMPARE(outliner->section(Outliner::GraphItem)->child(0)->text(0), QStringLiteral("lamp_performance"));
    }

    void clickingNodesSetsTheSelection()
    {
        QTreeWidget* tree = outliner->tree();
        click(tree, node(3));
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{3});
        click(tree, node(5), Qt::ControlModifier);
        QCOMPARE(model->selectedNodes(), (std::vector<NodeId>{3, 5}));
        QCOMPARE(model->activeNode(), NodeId(5));
        click(tree, node(2), Qt::ControlModifier);
        QCOMPARE(model->selectedNodes(), (std::vector<NodeId>{3, 5, 2}));
        click(tree, node(5), Qt::ControlModifier);  // off again
        QCOMPARE(model->selectedNodes(), (std::vector<NodeId>{3, 2}));
        click(tree, node(6));
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{6});
        // Picking a clip keeps the nodes: the clip becomes current, the nodes stay selected.
        click(tree, clip("switch_on"));
        QCOMPARE(model->currentClip(), clipId(original, "switch_on"));
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{6});
        QVERIFY(node(6)->isSelected());
        QVERIFY(!clip("nod")->isSelected());
        QVERIFY(clip("switch_on")->isSelected());
        click(tree, outliner->section(Outliner::GraphItem)->child(1));
        QCOMPARE(model->currentGraph(), original.graphs[1]->id);
        QCOMPARE(model->history().size(), std::size_t(1));  // selecting is not an edit
    }

    void theModelsSelectionSelectsItems()
    {
        model->setSelectedNodes({4, 1});
        QVERIFY(node(4)->isSelected());
        QVERIFY(node(1)->isSelected());
        for (NodeId other : {2u, 3u, 5u, 6u}) QVERIFY(!node(other)->isSelected());
        QVERIFY(clip("nod")->isSelected());  // the current clip
        model->setSelectedNodes({});
        for (NodeId id = 1; id <= 6; ++id) QVERIFY(!node(id)->isSelected());
        model->setCurrentClip(clipId(original, "look_around"));
        QVERIFY(clip("look_around")->isSelected());
        QVERIFY(!clip("nod")->isSelected());
        // And the tree reports nothing back: the selection it shows is the model's.
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{});
    }

    void newClipIsOneUndoStepWithAUniqueName()
    {
        outliner->newClipAction()->trigger();
        Clip expected;
        expected.name = "clip";
        expected.duration = 1;
        expected.fps = 30;
        Document after = addClip(original, expected);
        QCOMPARE(model->document(), after);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("New clip \"clip\""));
        QCOMPARE(model->currentClip(), model->document().clips[3]->id);
        QVERIFY(clip("clip")->isSelected());
        outliner->newClipAction()->trigger();
        expected.name = "clip_1";
        QCOMPARE(model->document(), addClip(after, expected));
        QVERIFY(model->undo());
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
        QVERIFY(!clip("clip"));
    }

    void renameWithF2RenamesTheClipAndTheGraphsThatPlayIt()
    {
        click(outliner->tree(), clip("nod"));
        renameWithKeys(outliner->tree(), QStringLiteral("bow"));
        // "nod" is played by nodes 1 and 6 of lamp_performance and node 1 of nod_look_recipe.
        Document expected = renameClip(original, 0, "bow");
        for (auto [graph, node] : {std::pair<std::size_t, GraphNodeId>{0, 1}, {0, 6}, {1, 1}}) {
            ClipNode params = std::get<ClipNode>(expected.graphs[graph]->find(node)->params);
            QCOMPARE(params.clip, std::string("nod"));
            params.clip = "bow";
            expected = setGraphNodeParams(expected, graph, node, params);
        }
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Rename clip \"nod\" to \"bow\""));
        QCOMPARE(clip("bow")->text(0), QStringLiteral("bow"));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
        QCOMPARE(clip("nod")->text(0), QStringLiteral("nod"));
    }

    void renameToATakenNameIsRefused()
    {
        click(outliner->tree(), clip("nod"));
        renameWithKeys(outliner->tree(), QStringLiteral("look_around"));
        QCOMPARE(model->document(), original);
        QCOMPARE(model->history().size(), std::size_t(1));
        QVERIFY2(outliner->status()->text().contains(QStringLiteral("exists already")),
                 qPrintable(outliner->status()->text()));
        QCOMPARE(outliner->section(Outliner::ClipItem)->child(0)->text(0), QStringLiteral("nod"));
        // An empty name too.
        QVERIFY(!outliner->renameItem(clip("nod"), QString()));
        QCOMPARE(model->document(), original);
    }

    void duplicateMakesACopyWithANewId()
    {
        click(outliner->tree(), clip("look_around"));
        outliner->duplicateAction()->trigger();
        Clip copy = *original.clips[1];
        copy.name = "look_around_copy";
        copy.id = 0;
        const Document expected = addClip(original, copy);
        QCOMPARE(model->document(), expected);
        const Clip& made = *model->document().clips[3];
        QVERIFY(made.id != original.clips[1]->id);
        QCOMPARE(made.tracks, original.clips[1]->tracks);
        QCOMPARE(model->currentClip(), made.id);
        QCOMPARE(model->history().size(), std::size_t(2));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
    }

    void deleteKeyRemovesTheClipAndSelectsANeighbour()
    {
        click(outliner->tree(), clip("look_around"));  // three tracks
        QTest::keyClick(outliner->tree(), Qt::Key_Delete);
        QCOMPARE(model->document(), removeClip(original, 1));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Delete clip \"look_around\""));
        QCOMPARE(model->currentClip(), clipId(original, "switch_on"));  // the next one
        QVERIFY(clip("switch_on")->isSelected());
        QTest::keyClick(outliner->tree(), Qt::Key_Delete);  // the last: the previous one
        QCOMPARE(model->currentClip(), clipId(original, "nod"));
        QVERIFY(model->undo());
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
        QCOMPARE(model->document().clips[1]->tracks.size(), std::size_t(3));
        QCOMPARE(outliner->section(Outliner::ClipItem)->child(1)->text(0), QStringLiteral("look_around"));
    }

    void theContextMenuActsOnTheItemUnderTheMouse()
    {
        QTreeWidget* tree = outliner->tree();
        QStringList texts;
        QList<bool> enabled;
        // Picks `choice` from the menu that opens, after noting what it offers.
        const auto pick = [&](const QString& choice) {
            QTimer::singleShot(0, [&texts, &enabled, choice] {
                auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
                if (!menu) return;
                texts.clear();
                enabled.clear();
                for (QAction* a : menu->actions()) {
                    texts << a->text();
                    enabled << a->isEnabled();
                }
                for (QAction* a : menu->actions())
                    if (a->text() == choice && a->isEnabled()) a->trigger();
                menu->close();
            });
        };
        const auto rightClick = [&](QTreeWidgetItem* item) {
            const QPoint at = centre(tree, item);
            QContextMenuEvent event(QContextMenuEvent::Mouse, at, tree->viewport()->mapToGlobal(at));
            QApplication::sendEvent(tree->viewport(), &event);
        };
        pick(QStringLiteral("Delete"));
        rightClick(clip("switch_on"));  // not the current clip: the menu makes it current first
        QCOMPARE(texts, (QStringList{QStringLiteral("New clip"), QStringLiteral("New graph"), QString(),
                                     QStringLiteral("Rename"), QStringLiteral("Duplicate"), QStringLiteral("Delete")}));
        QCOMPARE(enabled, (QList<bool>{true, true, true, true, true, true}));
        QCOMPARE(model->document(), removeClip(original, 2));
        QCOMPARE(model->currentClip(), clipId(original, "look_around"));  // the last went: the previous
        pick(QStringLiteral("Delete"));
        rightClick(node(2));  // nothing to rename, duplicate or delete on a node
        QCOMPARE(enabled, (QList<bool>{true, true, true, false, false, false}));
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{2});
        QCOMPARE(model->document(), removeClip(original, 2));
    }

    void graphsAreCreatedDuplicatedAndDeleted()
    {
        outliner->newGraphAction()->trigger();
        const BlendGraph& made = *model->document().graphs.back();
        QCOMPARE(made.name, std::string("graph"));
        QCOMPARE(made.nodes.size(), std::size_t(1));
        QVERIFY(std::holds_alternative<OutputNode>(made.nodes[0].params));
        QVERIFY(made.edges.empty());
        QCOMPARE(model->currentGraph(), made.id);
        QVERIFY(outliner->itemFor(Outliner::GraphItem, made.id)->isSelected());
        const Document withGraph = model->document();

        click(outliner->tree(), outliner->section(Outliner::GraphItem)->child(0));
        outliner->duplicateAction()->trigger();
        BlendGraph copy = *original.graphs[0];
        copy.name = "lamp_performance_copy";
        copy.id = 0;
        QCOMPARE(model->document(), addGraph(withGraph, copy));
        QTest::keyClick(outliner->tree(), Qt::Key_Delete);  // the copy, now current
        QCOMPARE(model->document(), withGraph);
        QCOMPARE(model->history().size(), std::size_t(4));
        while (model->undo()) {}
        QCOMPARE(model->document(), original);
    }

    void doubleClickRenamesAGraph()
    {
        QTreeWidget* tree = outliner->tree();
        QTreeWidgetItem* recipe = outliner->section(Outliner::GraphItem)->child(1);
        // A double-click's first click, then the double-click (QTest 6.4's mouseDClick
        // alone sends no press before it, and an item view edits only the pressed item).
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier, centre(tree, recipe));
        QTest::mouseDClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier, centre(tree, recipe));
        auto* editor = tree->findChild<QLineEdit*>();
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("recipe"));
        QTest::keyClick(editor, Qt::Key_Return);
        QCoreApplication::processEvents();
        QCOMPARE(model->document(), renameGraph(original, 1, "recipe"));
        QCOMPARE(model->history().label(1), std::string("Rename graph \"nod_look_recipe\" to \"recipe\""));
        QCOMPARE(model->currentGraph(), original.graphs[1]->id);  // the first click picked it
    }

    void renamingAGraphRefusesATakenName()
    {
        QTreeWidgetItem* first = outliner->section(Outliner::GraphItem)->child(0);
        QVERIFY(!outliner->renameItem(first, QStringLiteral("nod_look_recipe")));
        QCOMPARE(model->document(), original);
        QVERIFY(outliner->renameItem(first, QStringLiteral("performance")));
        QCOMPARE(model->document(), renameGraph(original, 0, "performance"));
    }

    void updatesKeepExpansionAndSelection()
    {
        node(3)->setExpanded(false);
        click(outliner->tree(), node(2));
        outliner->newClipAction()->trigger();
        QVERIFY(model->undo());
        QVERIFY(!node(3)->isExpanded());
        QVERIFY(node(2)->isExpanded());
        QVERIFY(node(2)->isSelected());
        QCOMPARE(model->selectedNodes(), std::vector<NodeId>{2});
    }

    void aNewNodeRebuildsTheSceneAndKeepsTheSelection()
    {
        click(outliner->tree(), node(3));
        click(outliner->tree(), node(5), Qt::ControlModifier);
        Document grown = original;
        Node lamp;
        lamp.id = 7;
        lamp.name = "glow";
        lamp.parent = 6;
        grown.scene.edit().nodes.push_back(lamp);
        model->push(grown, "add a node");
        QVERIFY(node(7));
        QCOMPARE(node(7)->parent(), node(6));
        QCOMPARE(model->selectedNodes(), (std::vector<NodeId>{3, 5}));
        QVERIFY(node(3)->isSelected() && node(5)->isSelected());
        QVERIFY(model->undo());
        QVERIFY(!node(7));
        QCOMPARE(model->selectedNodes(), (std::vector<NodeId>{3, 5}));
        QVERIFY(node(3)->isSelected() && node(5)->isSelected());
    }

    void gltfMarksShowMeshesAndSkins()
    {
        // rigged_figure.glb: node 1 "Proxy" has mesh 0 and skin 0; no other node has either.
        GltfImport imported = importGltf("/work/shared/assets/khronos-samples/rigged_figure.glb");
        model->reset(imported.doc);
        const Scene& scene = *model->document().scene;
        QCOMPARE(scene.nodes.size(), std::size_t(22));
        for (const Node& n : scene.nodes) {
            QTreeWidgetItem* item = node(n.id);
            QVERIFY(item);
            const QString expected = n.id == 2 ? QStringLiteral("mesh, skin") : QString();
            QCOMPARE(item->text(Outliner::kMarks), expected);
        }
        QCOMPARE(node(2)->text(0), QStringLiteral("Proxy"));
        QCOMPARE(node(2)->parent(), node(1));  // Z_UP's child
        // BoxAnimated.glb: nodes 2 and 3 carry meshes 0 and 1.
        imported = importGltf("/work/shared/assets/khronos-samples/BoxAnimated.glb");
        model->reset(imported.doc);
        QCOMPARE(node(3)->text(Outliner::kMarks), QStringLiteral("mesh"));
        QCOMPARE(node(4)->text(Outliner::kMarks), QStringLiteral("mesh"));
        QCOMPARE(node(1)->text(Outliner::kMarks), QString());
        QCOMPARE(node(2)->text(Outliner::kMarks), QString());
        // SimpleSkin (a .gltf with embedded buffers): node 0 has skin 0 and mesh 0.
        model->reset(importGltf("/work/shared/assets/gltf-tutorials/SimpleSkin_tutorial019.gltf").doc);
        QCOMPARE(node(1)->text(Outliner::kMarks), QStringLiteral("mesh, skin"));
        QCOMPARE(node(3)->text(Outliner::kMarks), QString());
    }
};

QTEST_MAIN(OutlinerTest)
#include "outliner_test.moc"
