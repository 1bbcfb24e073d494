// kinema-cli's blend-graph commands: bake, and the --graph forms of sample and export.
#include "cli/graph.h"

#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "graph/bake.h"
#include "graph/recipe.h"
#include "graph/validate_graph.h"
#include "io/atomic_file.h"
#include "io/gltf_export.h"
#include "io/three_recipe.h"

namespace kinema::cli {

namespace {
const char* kBakeHelp = R"(usage: kinema-cli bake DOC --graph NAME -o OUT.glb|OUT.gltf [--fps N | --tolerance T]
           [--duration SECONDS] [--json]

Bakes a blend graph into one clip named after the graph and exports it as glTF with the
scene. The report gives the keys per track and the largest deviation of the baked clip
from the graph (units; degrees for rotations).
  --fps N          LINEAR keys at N per second (default 30)
  --tolerance T    cubic keys placed until every value is within T (units; quaternion
                   components for rotations)
  --duration S     bake [0, S] (default: where the graph's clips and fades end)
  --json           print the report as JSON
)";

const BlendGraph& graphNamed(const Document& doc, const std::string& name, const std::string& path)
{
    const int index = doc.graphIndex(name);
    if (index < 0) throw UsageError(path + ": no graph named \"" + name + "\"");
    return *doc.graphs[static_cast<std::size_t>(index)];
}

GraphEvaluator evaluatorFor(const Document& doc, const std::string& name, const std::string& path)
{
    try {
        return GraphEvaluator(doc, graphNamed(doc, name, path));
    } catch (const GraphError& e) {
        throw UsageError(path + ": " + e.what());
    }
}
}  // namespace

nlohmann::json sampleGraphJson(const Document& doc, const std::string& graph, const std::string& path,
                               std::vector<double> times, long count)
{
    const GraphEvaluator g = evaluatorFor(doc, graph, path);
    const double duration = g.naturalDuration();
    if (count > 0) {
        times.resize(static_cast<std::size_t>(count));
        for (long i = 0; i < count; ++i)
            times[static_cast<std::size_t>(i)] = count == 1 ? 0.0 : duration * static_cast<double>(i) / static_cast<double>(count - 1);
    }
    GraphScratch scratch;
    return sampleEntry(*doc.scene, graph, duration, times, g.animatedNodes(), [&](double t, Pose& pose) { g.evaluate(t, scratch, pose); });
}

int exportThreeRecipe(const Document& doc, const std::string& graph, const std::string& path, const std::string& out)
{
    const ThreeRecipe recipe = threeRecipe(evaluatorFor(doc, graph, path));
    if (!recipe.expressible()) {
        std::cerr << "kinema-cli export: graph \"" << graph << "\" needs baking (kinema-cli bake): three.js's mixer cannot play it as it is:\n";
        for (const std::string& reason : recipe.bakeReasons) std::cerr << "  " << reason << "\n";
        return 2;
    }
    writeFileAtomically(out, threeRecipeJson(recipe));
    std::cout << "wrote " << out << ": " << recipe.actions.size() << " actions, " << recipe.warps.size() << " warped crossfades\n";
    return 0;
}

int runBake(const std::vector<std::string>& argv)
{
    Args args(argv, {"graph", "output", "fps", "tolerance", "duration"}, {"json", "help"});
    if (args.has("help")) {
        std::cout << kBakeHelp;
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("output") || !args.has("graph"))
        throw UsageError("bake takes DOC, --graph NAME and -o OUT\n" + std::string(kBakeHelp));
    if (args.has("fps") && args.has("tolerance")) throw UsageError("bake takes --fps or --tolerance, not both");
    BakeOptions options;
    if (auto fps = args.value("fps")) options.fps = parseNumber(*fps, "fps");
    if (auto tol = args.value("tolerance")) {
        options.mode = BakeOptions::Mode::Cubic;
        options.tolerance = parseNumber(*tol, "tolerance");
    }
    if (auto d = args.value("duration")) options.duration = parseNumber(*d, "duration");
    const std::string& path = args.positional()[0];
    LoadOptions load;
    load.quiet = args.has("json");
    const Document doc = loadAnyDocument(path, load);
    const std::string graph = *args.value("graph");
    progress().step("baking graph " + graph, 0.5, 0.8);
    BakeResult baked;
    try {
        baked = bakeGraph(evaluatorFor(doc, graph, path), options);
    } catch (const GraphError& e) {
        throw UsageError(e.what());
    }
    Document single = doc;
    single.graphs.clear();
    single.clips = {Cow<Clip>(baked.clip)};
    const std::string out = *args.value("output");
    progress().step("writing " + out, 0.8, 1);
    const GltfExportReport report = exportGltf(single, out, {});
    progress().finish();
    // The export of the baked clip is exact (LINEAR and CUBICSPLINE); its own deviation
    // is added so that the figure bounds three.js's playback against the graph.
    const double units = baked.maxDeviation + report.maxDeviation(false);
    const double degrees = baked.maxDeviationDegrees + report.maxDeviation(true);
    if (args.has("json")) {
        std::cout << nlohmann::json({{"output", out}, {"graph", graph}, {"clip", baked.clip.name},
                                     {"mode", options.mode == BakeOptions::Mode::Cubic ? "cubic" : "linear"},
                                     {"duration", baked.clip.duration}, {"keys", baked.keys}, {"tracks", baked.clip.tracks.size()},
                                     {"maxDeviation", units}, {"maxDeviationDegrees", degrees}, {"warnings", report.warnings}})
                             .dump(2)
                  << "\n";
    } else {
        std::cout << "wrote " << out << ": graph \"" << graph << "\" as clip \"" << baked.clip.name << "\", " << baked.clip.tracks.size()
                  << " tracks of " << baked.keys << " keys; largest deviation " << units << " (units), " << degrees << " deg\n";
        for (const auto& w : report.warnings) std::cout << "warning: " << w << "\n";
    }
    return 0;
}

}  // namespace kinema::cli
