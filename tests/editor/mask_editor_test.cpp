// The mask editor on the demo's lamp_performance "arm only" mask, by keyboard (Space on a
// check box, as a user toggles it) and typing in its search field, asserting on the
// document: each toggle is one undo step that sets exactly that entry
// (model/blend_graph_edits.h setGraphNodeParams applied to the original by hand).
#include <QLineEdit>
#include <QTreeWidget>
#include <QtTest>

#include "editor/document_model.h"
#include "editor/mask_editor.h"
#include "model/blend_graph_edits.h"
#include "tests/editor/demo_document.h"

using namespace kinema;
using namespace kinema::editor;

class MaskEditorTest : public QObject {
    Q_OBJECT

    DocumentModel* model = nullptr;
    MaskEditor* editor = nullptr;
    Document original;
    std::size_t graph = 0;
    GraphNodeId maskId = 0;
    MaskNode mask;

    NodeId sceneNode(const char* name) const
    {
        for (const Node& n : original.scene->nodes)
            if (n.name == name) return n.id;
        return kNoNode;
    }
    void toggle(NodeId node, int column)
    {
        QTreeWidgetItem* item = editor->itemFor(node);
        QVERIFY(item);
        editor->tree()->setFocus();
        editor->tree()->setCurrentItem(item, column);
        QTest::keyClick(editor->tree()->viewport(), Qt::Key_Space);
    }

private slots:
    void init()
    {
        model = new DocumentModel;
        model->reset(test::demoDocument());
        original = model->document();
        graph = static_cast<std::size_t>(original.graphIndex("lamp_performance"));
        for (const GraphNode& n : original.graphs[graph]->nodes)
            if (const auto* m = std::get_if<MaskNode>(&n.params)) {
                maskId = n.id;
                mask = *m;
            }
        QVERIFY(maskId != 0);
        model->setCurrentGraph(original.graphs[graph]->id);
        model->setCurrentGraphNode(maskId);
        editor = new MaskEditor(*model);
        editor->resize(400, 400);
        editor->show();
        QVERIFY(QTest::qWaitForWindowExposed(editor));
    }
    void cleanup()
    {
        delete editor;
        delete model;
    }

    void theTreeShowsTheMaskAsTheDocumentHasIt()
    {
        QCOMPARE(editor->tree()->topLevelItemCount(), 1);  // lamp_base is the one root
        for (const MaskEntry& e : mask.entries) {
            QCOMPARE(editor->itemFor(e.node)->checkState(MaskEditor::kMasked), Qt::Checked);
            QCOMPARE(editor->itemFor(e.node)->checkState(MaskEditor::kSubtree), e.subtree ? Qt::Checked : Qt::Unchecked);
        }
    }
    void checkingANodeAddsItAndUncheckingRemovesItOneStepEach()
    {
        const NodeId bulb = sceneNode("bulb");
        QVERIFY(bulb != kNoNode);
        toggle(bulb, MaskEditor::kMasked);
        MaskNode more = mask;
        more.entries.push_back({bulb, false});
        QCOMPARE(model->document(), setGraphNodeParams(original, graph, maskId, more));
        QCOMPARE(model->history().size(), std::size_t(2));
        toggle(bulb, MaskEditor::kSubtree);
        more.entries.back().subtree = true;
        QCOMPARE(model->document(), setGraphNodeParams(original, graph, maskId, more));
        QCOMPARE(model->history().size(), std::size_t(3));
        toggle(bulb, MaskEditor::kMasked);
        QCOMPARE(model->document(), setGraphNodeParams(original, graph, maskId, mask));
        QVERIFY(model->undo());
        QVERIFY(model->undo());
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
    }
    void theSearchShowsMatchesAndTheirAncestors()
    {
        QTest::keyClicks(editor->search(), QStringLiteral("BUL"));
        for (const Node& n : original.scene->nodes) {
            const bool onPath = n.name == "bulb" || n.name == "shade" || n.name == "head" || n.name == "upper_arm" ||
                                n.name == "lower_arm" || n.name == "lamp_base";
            QCOMPARE(editor->itemFor(n.id)->isHidden(), !onPath);
        }
    }
    void anotherKindOfNodeDisablesIt()
    {
        model->setCurrentGraphNode(original.graphs[graph]->nodes[0].id);  // a clip node
        QVERIFY(!editor->isEnabled());
        QCOMPARE(editor->tree()->topLevelItemCount(), 0);
    }
};

QTEST_MAIN(MaskEditorTest)
#include "mask_editor_test.moc"
