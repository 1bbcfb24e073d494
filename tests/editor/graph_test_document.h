#pragma once
// What the graph editor's tests share (graph_view, graph_overlay, graph_frames,
// graph_controls, graph_watch): nodes placed on the canvas, documents of empty clips to
// wire into a graph, and the view shown on them.
#include <QtTest>

#include <initializer_list>
#include <utility>

#include "editor/document_model.h"
#include "editor/graph_view.h"
#include "model/blend_graph_edits.h"
#include "model/edits.h"

namespace kinema::editor::test {

inline GraphNode placed(GraphNodeId id, GraphNodeParams params, double x, double y)
{
    GraphNode n;
    n.id = id;
    n.params = std::move(params);
    n.x = x;
    n.y = y;
    return n;
}

inline ClipNode clipNode(const char* clip)
{
    ClipNode c;
    c.clip = clip;
    return c;
}

// A document of keyless clips with these names and durations (s), and `graph` added.
inline Document clipsAndGraph(std::initializer_list<std::pair<const char*, double>> clips, const BlendGraph& graph)
{
    Document doc;
    for (const auto& [name, duration] : clips) {
        Clip clip;
        clip.name = name;
        clip.duration = duration;
        doc = addClip(doc, clip);
    }
    return addGraph(doc, graph);
}

// The model's first graph made current and a view of it shown at `size`; the caller owns it.
inline GraphView* showGraphView(DocumentModel& model, QSize size)
{
    model.setCurrentGraph(model.document().graphs[0]->id);
    auto* view = new GraphView(model);
    view->resize(size);
    view->show();
    if (!QTest::qWaitForWindowExposed(view)) qWarning("the graph view was not exposed");
    return view;
}

// What a graph editor test's slots share: a model of `doc` and a view of its first graph,
// made in init() and deleted in cleanup(), and the document as it was before the slot.
struct GraphViewSlots {
    DocumentModel* model = nullptr;
    GraphView* view = nullptr;
    Document original;

    void open(const Document& doc, QSize size = {1100, 600})
    {
        model = new DocumentModel;
        model->reset(doc);
        view = showGraphView(*model, size);
        original = model->document();
    }
    void close()
    {
        delete view;
        delete model;
        view = nullptr;
        model = nullptr;
    }
};

}  // namespace kinema::editor::test
