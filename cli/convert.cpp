// kinema-cli import and export.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/graph.h"
#include "cli/import.h"
#include "cli/progress.h"
#include "io/export_report.h"
#include "io/gltf_export.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "io/three_json_export.h"
#include "io/bvh_import.h"
#include "io/three_json_import.h"
#include "model/repair_plan.h"

namespace kinema::cli {

// cli/fix.cpp and cli/diagnose.cpp
nlohmann::json changesJson(const Document& doc, const std::vector<RepairChange>& changes);
void printChanges(const nlohmann::json& changes);
nlohmann::json findingsJson(const Document& doc, const std::vector<Finding>& findings);

namespace {
const char* kImportHelp = R"(usage: kinema-cli import IN.gltf|IN.glb|IN.json|IN.bvh -o DOC.kinema [--allow-outside-uris] [--json]

Imports every animation of a glTF file into a Kinema document, keeping the file's data
exactly; meshes, materials, skins and the rest are kept so that export writes them back.
Warnings (problems three.js plays through) go to stderr, or into the JSON with --json.
  --allow-outside-uris   read buffers and images outside the file's folder
)";

const char* kExportHelp = R"(usage: kinema-cli export IN(.kinema|.gltf|.glb) -o OUT(.glb|.gltf|.json) [--mode cubic|linear|step]
           [--fps N] [--tolerance DEG] [--clip NAME] [--format gltf|three-json] [--repair] [--json]
           [--subdivide LEVEL | --subdivide-all LEVEL]

Writes glTF that three.js plays as Kinema shows it, and reports per track the keys written
and the largest deviation from the document (units; degrees for rotations).
  --mode cubic     exact CUBICSPLINE (default); all-constant tracks as STEP, all-linear as LINEAR
  --mode linear    every track sampled at --fps (default 30) plus every key time, LINEAR
  --mode step      the key times, STEP
  --tolerance DEG  Euler -> quaternion bound in cubic mode (default 0.01)
  --clip NAME      only this clip
  --repair         run kinema-cli fix's plan first (the repairs diagnose suggests) and report
                   what it changed; without it the motion is written as the document plays
                   it, and what diagnose calls an error is a warning naming its repair
  --json           print the report as JSON
  --subdivide LEVEL      the meshes marked as subdivision cages (extras.kinema.subdivision)
                   written refined to LEVEL 1..3 with OpenSubdiv (docs/EXPORT.md)
  --subdivide-all LEVEL  every mesh refined (Loop, unless its mark says catmark)
  --format three-json  the clips as three.js AnimationClip JSON (the default for OUT.json):
                   an array for json.map((c) => THREE.AnimationClip.parse(c)), with the
                   property tracks glTF cannot carry; --mode linear (its default) or step
                   (docs/EXPORT-THREE-JSON.md)
  --graph NAME --format three-recipe   a blend graph as the three.js AnimationMixer
                   actions that play it on the exported glTF (docs/threejs-recipe.md), or
                   the reasons it needs baking (exit status 2)
)";

bool isJsonPath(const std::string& path)
{
    return endsWith(path, ".json");
}

nlohmann::json reportJson(const GltfExportReport& report)
{
    nlohmann::json tracks = nlohmann::json::array();
    for (const TrackExport& t : report.tracks)
        tracks.push_back({{"clip", t.clip}, {"node", t.node}, {"nodeName", t.nodeName}, {"property", t.property},
                          {"interpolation", t.interpolation}, {"keys", t.keys}, {"deviation", t.deviation}, {"unit", t.unit},
                          {"skipped", t.skipped}, {"notes", t.notes}});
    return {{"tracks", tracks}, {"warnings", report.warnings}, {"maxDeviation", report.maxDeviation(false)},
            {"maxDeviationDegrees", report.maxDeviation(true)}};
}

void printReport(const GltfExportReport& report, const std::string& out) { std::cout << exportReportText(report, out); }

// export --format three-json: the options that apply, then the shared report with each
// track's three.js name added.
int exportThreeJsonCommand(const Args& args)
{
    ThreeJsonExportOptions options;
    if (auto mode = args.value("mode"))
        options.mode = *mode == "cubic" ? gltf::ExportMode::Cubic : *mode == "step" ? gltf::ExportMode::Step : gltf::ExportMode::Linear;
    if (args.has("tolerance")) throw UsageError("--tolerance is for --mode cubic glTF export; three-json has no cubic mode");
    if (args.has("repair")) throw UsageError("--repair is for glTF export; run kinema-cli fix first for three-json");
    if (auto fps = args.value("fps")) options.fps = parseNumber(*fps, "fps");
    if (auto clip = args.value("clip")) options.clip = *clip;
    try {
        checkOptions(options);
    } catch (const ThreeJsonExportError& e) {
        throw UsageError(e.what());
    }
    LoadOptions load;
    load.allowOutsideUris = args.has("allow-outside-uris");
    load.quiet = args.has("json");
    const Document doc = loadAnyDocument(args.positional()[0], load);
    const std::string out = *args.value("output");
    progress().step("exporting " + out, 0.5, 1);
    const ThreeJsonExportReport report = exportThreeJson(doc, out, options);
    progress().finish();
    if (args.has("json")) {
        nlohmann::json j = reportJson(report);
        j["format"] = "three-json";
        for (std::size_t i = 0; i < report.trackNames.size(); ++i) j["tracks"][i]["trackName"] = report.trackNames[i];
        std::cout << j.dump(2) << "\n";
    } else {
        printReport(report, out);
    }
    return 0;
}
}  // namespace

int runImport(const std::vector<std::string>& argv)
{
    Args args(argv, {"output", "scene", "scale", "fps", "rotations", "smooth-start", "smooth-end"}, {"json", "help", "allow-outside-uris"});
    if (args.has("help")) {
        std::cout << kImportHelp << kImportAnimationHelp;
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("output")) throw UsageError("import takes IN and -o OUT\n" + std::string(kImportHelp));
    const std::string& in = args.positional()[0];
    if (isThreeJsonPath(in) || isBvhPath(in)) return runImportAnimation(args);  // cli/import.cpp
    for (const char* option : {"scene", "scale", "fps", "rotations", "smooth-start", "smooth-end"})
        if (args.has(option)) throw UsageError(std::string("--") + option + " is for .json and .bvh input");
    if (!isGltfPath(in)) throw UsageError(in + ": import reads .gltf, .glb, three.js .json or .bvh files");
    GltfImportOptions options;
    options.allowOutsideUris = args.has("allow-outside-uris");
    progress().step("reading " + in, 0, 0.5);
    const GltfImport imported = importGltf(in, options);
    const std::string out = *args.value("output");
    progress().step("writing " + out, 0.5, 1);
    saveKinema(imported.doc, out);
    progress().finish();
    if (args.has("json")) {
        std::cout << nlohmann::json({{"output", out}, {"clips", imported.doc.clips.size()}, {"warnings", imported.warnings}}).dump(2) << "\n";
    } else {
        for (const auto& w : imported.warnings) std::cerr << "warning: " << w << "\n";
        std::cout << "wrote " << out << ": " << imported.doc.scene->nodes.size() << " nodes, " << imported.doc.clips.size() << " clips\n";
    }
    return 0;
}

int runExport(const std::vector<std::string>& argv)
{
    Args args(argv, {"output", "mode", "fps", "tolerance", "clip", "format", "graph", "subdivide", "subdivide-all"},
              {"json", "help", "allow-outside-uris", "repair"});
    if (args.has("help")) {
        std::cout << kExportHelp;
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("output")) throw UsageError("export takes IN and -o OUT\n" + std::string(kExportHelp));
    GltfExportOptions options;
    if (auto mode = args.value("mode")) {
        if (*mode == "cubic")
            options.mode = gltf::ExportMode::Cubic;
        else if (*mode == "linear")
            options.mode = gltf::ExportMode::Linear;
        else if (*mode == "step")
            options.mode = gltf::ExportMode::Step;
        else
            throw UsageError("--mode: \"" + *mode + "\" is not cubic, linear or step");
    }
    if (auto fps = args.value("fps")) options.fps = parseNumber(*fps, "fps");
    if (auto tol = args.value("tolerance")) options.toleranceDegrees = parseNumber(*tol, "tolerance");
    if (auto clip = args.value("clip")) options.clip = *clip;
    if (args.has("subdivide") && args.has("subdivide-all")) throw UsageError("--subdivide and --subdivide-all: give one");
    for (const char* option : {"subdivide", "subdivide-all"})
        if (auto level = args.value(option)) {
            if (level->size() != 1 || (*level)[0] < '0' || (*level)[0] > '3') throw UsageError("--" + std::string(option) + ": \"" + *level + "\" is not a level from 0 to 3");
            options.subdivideLevel = (*level)[0] - '0';
            options.subdivideAll = std::string(option) == "subdivide-all";
        }
    // --format three-json, or an output ending in .json: three.js AnimationClip JSON.
    if (args.value("format") == "three-recipe" || args.has("graph")) {
        if (args.value("format") != "three-recipe" || !args.has("graph"))
            throw UsageError("export of a graph is --graph NAME --format three-recipe (kinema-cli bake makes glTF of a graph)");
        LoadOptions load;
        load.allowOutsideUris = args.has("allow-outside-uris");
        return exportThreeRecipe(loadAnyDocument(args.positional()[0], load), *args.value("graph"), args.positional()[0],
                                 *args.value("output"));
    }
    if (auto format = args.value("format"); format && *format != "gltf" && *format != "three-json")
        throw UsageError("--format: \"" + *format + "\" is not gltf, three-json or three-recipe");
    if (const auto format = args.value("format"); format == "three-json" || (!format && isJsonPath(*args.value("output")))) {
        if (args.has("subdivide") || args.has("subdivide-all")) throw UsageError("--subdivide is for glTF export; three.js JSON holds clips only");
        return exportThreeJsonCommand(args);
    }
    LoadOptions load;
    load.allowOutsideUris = args.has("allow-outside-uris");
    load.quiet = args.has("json");
    Document doc = loadAnyDocument(args.positional()[0], load);
    const std::string out = *args.value("output");
    // --repair: fix's plan (model/repair_plan.h) on the clips exported, then the export.
    nlohmann::json repair = nullptr;
    if (args.has("repair")) {
        RepairPlanOptions plan;
        if (!options.clip.empty()) {
            const int c = doc.clipIndex(options.clip);
            if (c < 0) throw UsageError("--clip: no clip named \"" + options.clip + "\"");
            for (std::size_t t = 0; t < doc.clips[static_cast<std::size_t>(c)]->tracks.size(); ++t)
                plan.repair.tracks.push_back({static_cast<std::size_t>(c), t});
        }
        RepairPlanResult result = repairDocument(std::move(doc), plan);
        doc = std::move(result.doc);
        repair = {{"changes", changesJson(doc, result.changes)}, {"findingsAfter", findingsJson(doc, result.after)}};
    }
    progress().step("exporting " + out, 0.5, 1);
    const GltfExportReport report = exportGltf(doc, out, options);
    progress().finish();
    if (args.has("json")) {
        nlohmann::json j = reportJson(report);
        if (!repair.is_null()) j["repair"] = repair;
        std::cout << j.dump(2) << "\n";
    } else {
        if (!repair.is_null()) {
            std::cout << "repaired before export:\n";
            printChanges(repair["changes"]);
        }
        printReport(report, out);
    }
    return 0;
}

}  // namespace kinema::cli
