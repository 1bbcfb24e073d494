#include "editor/export_job.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <sstream>
#include <stdexcept>

#include "graph/recipe.h"
#include "graph/validate_graph.h"
#include "io/atomic_file.h"
#include "io/export_report.h"
#include "io/three_json_export.h"
#include "io/three_recipe.h"

namespace kinema::editor {

namespace {
const BlendGraph& graphNamed(const Document& doc, const std::string& name)
{
    const int g = doc.graphIndex(name);
    if (g < 0) throw std::runtime_error("no graph named \"" + name + "\"");
    return *doc.graphs[static_cast<std::size_t>(g)];
}
}  // namespace

Document exportedDocument(const Document& doc, const ExportRequest& request, std::string* bakeReport)
{
    Document out = doc;
    out.graphs.clear();
    if (!request.graph.empty()) {
        const BakeResult baked = bakeGraph(GraphEvaluator(doc, graphNamed(doc, request.graph)), request.bake);
        out.clips = {Cow<Clip>(baked.clip)};
        if (bakeReport) {
            std::ostringstream s;
            s << "baked graph \"" << request.graph << "\" as clip \"" << baked.clip.name << "\": " << baked.clip.tracks.size()
              << " tracks of " << baked.keys << " keys; bake deviation " << baked.maxDeviation << " (units), "
              << baked.maxDeviationDegrees << " deg (add it to the export's own deviation below)\n";
            *bakeReport = s.str();
        }
        return out;
    }
    if (request.clips.empty()) return out;
    out.clips.clear();
    for (const std::string& name : request.clips) {
        const int c = doc.clipIndex(name);
        if (c < 0) throw std::runtime_error("no clip named \"" + name + "\"");
        out.clips.push_back(doc.clips[static_cast<std::size_t>(c)]);
    }
    return out;
}

ExportOutcome runExport(const Document& doc, const ExportRequest& request, const std::atomic<bool>& cancelled)
{
    if (request.output.isEmpty()) throw std::runtime_error("no output file chosen");
    const QFileInfo target(request.output);
    QDir folder = target.absoluteDir();
    if (!folder.exists()) throw std::runtime_error(request.output.toStdString() + ": the folder does not exist");
    QTemporaryDir staging(folder.filePath(QStringLiteral(".kinema-export-XXXXXX")));
    if (!staging.isValid()) throw std::runtime_error(request.output.toStdString() + ": cannot write in this folder");
    const std::string staged = QDir(staging.path()).filePath(target.fileName()).toStdString();

    ExportOutcome outcome;
    std::string bakeReport;
    try {
        if (request.format == ExportFormat::ThreeRecipe) {
            if (request.graph.empty()) throw std::runtime_error("a three.js recipe is made from a graph: choose one");
            const ThreeRecipe recipe = threeRecipe(GraphEvaluator(doc, graphNamed(doc, request.graph)));
            if (!recipe.expressible()) {
                std::string why = "graph \"" + request.graph + "\" needs baking: three.js's mixer cannot play it as it is:";
                for (const std::string& reason : recipe.bakeReasons) why += "\n  " + reason;
                throw std::runtime_error(why);
            }
            writeFileAtomically(staged, threeRecipeJson(recipe));
            outcome.report = "wrote " + request.output.toStdString() + ": " + std::to_string(recipe.actions.size()) + " actions, " +
                             std::to_string(recipe.warps.size()) + " warped crossfades\n";
        } else {
            const Document exported = exportedDocument(doc, request, &bakeReport);
            GltfExportReport report;
            if (request.format == ExportFormat::ThreeJson) {
                ThreeJsonExportOptions o;
                o.mode = request.mode == gltf::ExportMode::Step ? gltf::ExportMode::Step : gltf::ExportMode::Linear;
                o.fps = request.fps;
                report = exportThreeJson(exported, staged, o);
            } else {
                GltfExportOptions o;
                o.mode = request.mode;
                o.fps = request.fps;
                o.toleranceDegrees = request.toleranceDegrees;
                o.subdivideLevel = request.subdivideLevel;
                o.subdivideAll = request.subdivideAll;
                report = exportGltf(exported, staged, o);
            }
            outcome.report = bakeReport + exportReportText(report, request.output.toStdString());
            outcome.warnings = report.warnings;
        }
    } catch (const GraphError& e) {
        throw std::runtime_error(request.output.toStdString() + ": " + e.what());
    } catch (const std::exception& e) {
        // Messages name the staged file: say the one the user chose.
        std::string message = e.what();
        for (std::size_t at; (at = message.find(staged)) != std::string::npos;) message.replace(at, staged.size(), request.output.toStdString());
        throw std::runtime_error(message);
    }
    if (cancelled) return {};  // the staging folder goes with its files
    // Move every written file (a .gltf has its .bin) into place, replacing older ones.
    for (const QString& name : QDir(staging.path()).entryList(QDir::Files)) {
        const QString to = folder.filePath(name);
        QFile::remove(to);
        if (!QFile::rename(QDir(staging.path()).filePath(name), to))
            throw std::runtime_error(to.toStdString() + ": cannot move the export into place");
    }
    return outcome;
}

}  // namespace kinema::editor
