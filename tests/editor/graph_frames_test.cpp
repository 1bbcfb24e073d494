// Comment frames in the graph editor, driven by real mouse and key events (QTest,
// offscreen). Every expected document is built with the model's own edits
// (model/blend_graph_edits.h) from the original and the drag distance in scene units.
#include <QApplication>
#include <QLineEdit>
#include <QtTest>

#include "editor/document_model.h"
#include "editor/graph_frames.h"
#include "editor/graph_items.h"
#include "editor/graph_view.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"
#include "graph_test_document.h"

using namespace kinema;
using namespace kinema::editor;
using namespace kinema::editor::test;

namespace {

// walk (1) at (10, 10) and run (2) at (10, 160) inside frame 1 "inputs" (-20, -30, 230 x 310);
// a crossfade (3) at (260, 60) outside it; an output (4).
// A Clip node is 170 x 88 (title 24, parameter 20, one port row 20, 6, live row 18).
Document makeDocument()
{
    Document doc;
    for (const char* name : {"walk", "run"}) {
        Clip clip;
        clip.name = name;
        clip.duration = 1;
        doc = addClip(doc, clip);
    }
    BlendGraph g;
    g.name = "main";
    g.nodes = {placed(1, clipNode("walk"), 10, 10), placed(2, clipNode("run"), 10, 160), placed(3, CrossfadeNode{}, 260, 60),
               placed(4, OutputNode{}, 500, 60)};
    g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 4, 0}};
    g.frames = {{1, "inputs", -20, -30, 230, 310, 0x336699}};
    return addGraph(doc, g);
}

}  // namespace

class GraphFramesTest : public QObject, GraphViewSlots {
    Q_OBJECT

    QPoint at(QPointF scenePos) const { return view->mapFromScene(scenePos); }
    double zoom() const { return view->transform().m11(); }
    void drag(QPoint from, QPoint to)
    {
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
        for (int i = 1; i <= 4; ++i) QTest::mouseMove(view->viewport(), from + (to - from) * i / 4);
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, to);
    }
    CommentFrame frame(const Document& doc, std::size_t i = 0) const { return doc.graphs[0]->frames.at(i); }

private slots:
    void init() { open(makeDocument()); }
    void cleanup() { close(); }

    void draggingAFrameMovesTheNodesInsideItAsOneStep()
    {
        QVERIFY(view->frameItem(1));
        const QPoint from = at(view->frameTitlePos(1));
        drag(from, from + QPoint(60, 40));
        const double dx = 60 / zoom(), dy = 40 / zoom();
        CommentFrame moved = frame(original);
        moved.x += dx;
        moved.y += dy;
        // walk and run are inside; the crossfade (x 260..430) is not and stays.
        const Document expected = setGraphFrame(moveGraphNodes(original, 0, {{1, 10 + dx, 10 + dy}, {2, 10 + dx, 160 + dy}}), 0, moved);
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Move graph nodes"));
        QCOMPARE(view->selectedFrames(), (std::set<CommentFrameId>{1}));
        QVERIFY(model->undo());
        QCOMPARE(model->document(), original);
    }
    void aNodeDraggedOutOfTheFrameNoLongerMovesWithIt()
    {
        const QPoint node = at(QPointF(95, 22));  // walk's title bar
        drag(node, node + at(QPointF(400, 0)) - at(QPointF(0, 0)));
        const Document out = model->document();
        QCOMPARE(out.graphs[0]->find(1)->x, 410.0);
        const QPoint from = at(view->frameTitlePos(1));
        drag(from, from + QPoint(0, 50));
        QCOMPARE(model->document().graphs[0]->find(1)->y, out.graphs[0]->find(1)->y);  // left behind
        QCOMPARE(model->document().graphs[0]->find(2)->y, 160 + 50 / zoom());
        QCOMPARE(model->history().size(), std::size_t(3));
    }
    void theGripResizesTheFrameAsOneStep()
    {
        const QPoint from = at(view->frameGripPos(1));
        drag(from, from + QPoint(40, 20));
        CommentFrame sized = frame(original);
        sized.width += 40 / zoom();
        sized.height += 20 / zoom();
        QCOMPARE(model->document(), setGraphFrame(original, 0, sized));
        QCOMPARE(model->history().size(), std::size_t(2));
        // Never below the minimum size.
        const QPoint grip = at(view->frameGripPos(1));
        drag(grip, grip - QPoint(600, 600));
        QCOMPARE(frame(model->document()).width, frame_geometry::kMinWidth);
        QCOMPARE(frame(model->document()).height, frame_geometry::kMinHeight);
        QCOMPARE(model->history().size(), std::size_t(3));
    }
    void doubleClickingTheTitleRenamesIt()
    {
        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, at(view->frameTitlePos(1)));
        QLineEdit* editor = view->frameTitleEditor();
        QVERIFY(editor);
        QCOMPARE(editor->text(), QString("inputs"));
        editor->selectAll();
        QTest::keyClicks(editor, "Legs");
        QTest::keyClick(editor, Qt::Key_Return);
        CommentFrame renamed = frame(original);
        renamed.title = "Legs";
        QCOMPARE(model->document(), setGraphFrame(original, 0, renamed));
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(model->history().label(1), std::string("Rename comment frame"));
    }
    void cAddsAFrameAroundTheSelectedNodes()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->nodePos(3)));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier, at(view->nodePos(4)));
        QTest::keyClick(view, Qt::Key_C);
        // Crossfade (260, 60, 170 x 108: two port rows) and output (500, 60, 170 x 88): their
        // union 260..670 x 60..168, 30 around and the title bar (26) above.
        CommentFrame expected{0, "Comment", 230, 4, 470, 194, CommentFrame{}.colour};
        QCOMPARE(model->document(), addGraphFrame(original, 0, expected));
        QCOMPARE(view->selectedFrames(), (std::set<CommentFrameId>{2}));
        QTest::keyClick(view, Qt::Key_Delete);  // the nodes are selected too: all three go
        Document gone = removeGraphNode(removeGraphNode(addGraphFrame(original, 0, expected), 0, 3), 0, 4);
        QCOMPARE(model->document(), removeGraphFrame(gone, 0, 2));
    }
    void copyPasteOfAFrameTakesItsNodesWithNewIds()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->frameTitlePos(1)));
        QCOMPARE(view->selectedFrames(), (std::set<CommentFrameId>{1}));
        QTest::keyClick(view, Qt::Key_C, Qt::ControlModifier);
        const QPoint cursor(700, 420);
        QTest::mouseMove(view->viewport(), cursor);
        QTest::keyClick(view, Qt::Key_V, Qt::ControlModifier);
        // The piece's top-left (the frame's corner, -20, -30) goes to the cursor.
        const QPointF p = view->mapToScene(cursor);
        const double dx = p.x() + 20, dy = p.y() + 30;
        Document expected = addGraphNode(original, 0, placed(0, clipNode("walk"), 10 + dx, 10 + dy));
        expected = addGraphNode(expected, 0, placed(0, clipNode("run"), 10 + dx, 160 + dy));
        expected = addGraphFrame(expected, 0, {0, "inputs", p.x(), p.y(), 230, 310, 0x336699});
        QCOMPARE(model->document(), expected);
        QCOMPARE(model->history().size(), std::size_t(2));
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{5, 6}));
        QCOMPARE(view->selectedFrames(), (std::set<CommentFrameId>{2}));
    }
    void deletingAFrameKeepsItsNodes()
    {
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(view->frameTitlePos(1)));
        QTest::keyClick(view, Qt::Key_Delete);
        QCOMPARE(model->document(), removeGraphFrame(original, 0, 1));
        QCOMPARE(model->history().label(1), std::string("Delete comment frames"));
    }
    void aBoxStartedInsideAFrameSelectsNodesNotTheFrame()
    {
        drag(at(QPointF(-10, 120)), at(QPointF(200, 260)));  // inside the frame, below its title
        QCOMPARE(view->selectedNodes(), (std::set<GraphNodeId>{2}));
        QCOMPARE(view->selectedFrames(), (std::set<CommentFrameId>{}));
        QCOMPARE(model->document(), original);
    }
};

QTEST_MAIN(GraphFramesTest)
#include "graph_frames_test.moc"
