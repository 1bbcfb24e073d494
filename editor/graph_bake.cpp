#include "editor/graph_bake.h"

#include <QObject>

#include "editor/background_job.h"
#include "editor/document_model.h"
#include "graph/validate_graph.h"
#include "model/edits.h"

namespace kinema::editor {

BakeOptions defaultGraphBakeOptions()
{
    BakeOptions o;
    o.mode = BakeOptions::Mode::Cubic;
    o.tolerance = 1e-4;
    return o;
}

std::string bakedClipName(const Document& doc, const std::string& graph)
{
    const std::string base = graph + " baked";
    std::string name = base;
    for (int n = 2; doc.clipIndex(name) >= 0; ++n) name = base + " " + std::to_string(n);
    return name;
}

GraphBakeOutcome bakeCurrentGraph(DocumentModel& model, QWidget* parent, BakeOptions options)
{
    GraphBakeOutcome out;
    const BlendGraph* graph = model.graph();
    if (!graph) {
        out.report = QObject::tr("Bake graph to clip: choose a graph first");
        return out;
    }
    const Document doc = model.document();
    const BlendGraph g = *graph;
    options.clipName = bakedClipName(doc, g.name);
    try {
        auto result = runInBackground<BakeResult>(parent, QObject::tr("Baking graph \"%1\"…").arg(QString::fromStdString(g.name)),
                                                  [doc, g, options](const std::atomic<bool>&) { return bakeGraph(GraphEvaluator(doc, g), options); });
        if (!result) {
            out.report = QObject::tr("Bake graph to clip cancelled: the document is unchanged");
            return out;
        }
        out.clip = result->clip.name;
        out.maxDeviation = result->maxDeviation;
        out.maxDeviationDegrees = result->maxDeviationDegrees;
        const std::size_t tracks = result->clip.tracks.size();
        model.push(addClip(model.document(), std::move(result->clip)), "Bake graph to clip");
        // The graph stays the one shown (choosing a clip would end its turn); the Outliner
        // lists the new clip, and picking it shows it.
        out.baked = true;
        out.report = QObject::tr("Baked graph \"%1\" into clip \"%2\": %3 tracks of %4 keys; plays within %5 units, %6° of the graph")
                         .arg(QString::fromStdString(g.name), QString::fromStdString(out.clip))
                         .arg(tracks)
                         .arg(result->keys)
                         .arg(out.maxDeviation, 0, 'g', 3)
                         .arg(out.maxDeviationDegrees, 0, 'g', 3);
    } catch (const std::exception& e) {
        out.report = QObject::tr("Bake graph to clip: %1").arg(QString::fromStdString(e.what()));
    }
    return out;
}

}  // namespace kinema::editor
