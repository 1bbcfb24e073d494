// kinema-cli fix: the rotation repairs (model/repair_plan.h), written as .kinema or glTF.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "io/gltf_export.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/repair_plan.h"

namespace kinema::cli {

// cli/diagnose.cpp
nlohmann::json findingsJson(const Document& doc, const std::vector<Finding>& findings);
void printFindings(const Document& doc, const std::vector<Finding>& findings);

namespace {
const char* kFixHelp = R"(usage: kinema-cli fix IN -o OUT(.kinema|.glb|.gltf) [--only KIND,...] [--order ORDER]
           [--max-angle DEG] [--tolerance DEG] [--clip NAME] [--track N] [--mode cubic|linear|step] [--json]

Repairs what kinema-cli diagnose finds. Without --only it applies every repair the
findings suggest, in this order: degrees-to-radians, normalize, hemisphere,
flatten-constant, zero-end-tangents, densify; non-finite numbers, non-increasing times,
duplicate targets and gimbal keys are reported, not guessed at. A file with no findings
is written with its motion unchanged. Then it reports each change and what is left.
  --only LIST      finding kinds (their repair) or repairs, comma-separated: the above and
                   euler-filter, to-quaternion, to-euler, change-order, reinterpret-order
  --order ORDER    XYZ, YZX, ZXY, XZY, YXZ or ZYX: for to-euler, change-order, reinterpret-order
  --max-angle DEG  densify: largest step between keys (default 90)
  --tolerance DEG  conversions and cubic densify: error bound (default 0.01)
  --clip NAME, --track N   only that clip (and that track index in it)
  --mode MODE      for OUT.glb/.gltf: the export mode (default cubic, exact; docs/EXPORT.md)
  --json           {"changes": [...], "findingsBefore": [...], "findingsAfter": [...], "export": ...}
)";

std::vector<std::string> splitList(const std::string& text)
{
    std::vector<std::string> out;
    std::stringstream s(text);
    std::string item;
    while (std::getline(s, item, ','))
        if (!item.empty()) out.push_back(item);
    return out;
}

}  // namespace

// Shared with convert.cpp (export --repair).
nlohmann::json changesJson(const Document& doc, const std::vector<RepairChange>& changes)
{
    nlohmann::json out = nlohmann::json::array();
    for (const RepairChange& c : changes) {
        const Clip& clip = *doc.clips[c.track.clip];
        const Track& track = *clip.tracks[c.track.track];
        const bool rotation = track.kind == TrackKind::EulerRotation || track.kind == TrackKind::QuatRotation ||
                              c.operation == "to-quaternion" || c.operation == "to-euler";
        out.push_back({{"clip", clip.name}, {"node", doc.scene->indexOf(track.node)}, {"track", c.track.track},
                       {"operation", c.operation}, {"keys", c.keys}, {"keysAdded", c.keysAdded}, {"maxDeviation", c.maxDeviation},
                       {"unit", rotation ? "deg" : ""}, {"message", c.message}});
    }
    return out;
}

void printChanges(const nlohmann::json& changes)
{
    for (const auto& c : changes)
        std::cout << "  clip \"" << c["clip"].get<std::string>() << "\" track " << c["track"] << " " << c["operation"].get<std::string>() << ": "
                  << c["message"].get<std::string>() << " (motion moved up to " << c["maxDeviation"] << (c["unit"] == "deg" ? " deg" : "") << ")\n";
    if (changes.empty()) std::cout << "  nothing to change\n";
}

int runFix(const std::vector<std::string>& argv)
{
    Args args(argv, {"output", "only", "order", "max-angle", "tolerance", "clip", "track", "mode"}, {"json", "help", "allow-outside-uris"});
    if (args.has("help")) {
        std::cout << kFixHelp;
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("output")) throw UsageError("fix takes IN and -o OUT\n" + std::string(kFixHelp));
    const std::string out = *args.value("output");
    const bool gltfOut = isGltfPath(out);
    if (!gltfOut && !endsWith(out, ".kinema")) throw UsageError(out + ": fix writes .kinema, .glb or .gltf");
    RepairPlanOptions options;
    if (auto only = args.value("only")) options.only = splitList(*only);
    if (auto order = args.value("order")) {
        options.order = eulerOrderFromString(*order);
        if (!options.order) throw UsageError("--order: \"" + *order + "\" is not XYZ, YZX, ZXY, XZY, YXZ or ZYX");
    }
    if (auto a = args.value("max-angle")) options.repair.maxStepDegrees = parseNumber(*a, "max-angle");
    if (auto t = args.value("tolerance")) options.repair.toleranceDegrees = parseNumber(*t, "tolerance");
    if (!(options.repair.maxStepDegrees > 0 && options.repair.maxStepDegrees <= 180)) throw UsageError("--max-angle: must be in (0, 180]");
    if (!(options.repair.toleranceDegrees > 0)) throw UsageError("--tolerance: must be positive");
    GltfExportOptions exportOptions;
    if (auto mode = args.value("mode")) {
        if (!gltfOut) throw UsageError("--mode is for OUT.glb or OUT.gltf");
        if (*mode == "cubic") exportOptions.mode = gltf::ExportMode::Cubic;
        else if (*mode == "linear") exportOptions.mode = gltf::ExportMode::Linear;
        else if (*mode == "step") exportOptions.mode = gltf::ExportMode::Step;
        else throw UsageError("--mode: \"" + *mode + "\" is not cubic, linear or step");
    }
    LoadOptions load;
    load.allowOutsideUris = args.has("allow-outside-uris");
    load.quiet = args.has("json");
    Document doc = loadAnyDocument(args.positional()[0], load);

    if (args.has("track") && !args.has("clip")) throw UsageError("--track needs --clip");
    if (auto clip = args.value("clip")) {
        const int c = doc.clipIndex(*clip);
        if (c < 0) throw UsageError("--clip: no clip named \"" + *clip + "\"");
        const auto ci = static_cast<std::size_t>(c);
        if (auto track = args.value("track")) {
            const double t = parseNumber(*track, "track");
            if (t < 0 || t != static_cast<double>(static_cast<std::size_t>(t)) || static_cast<std::size_t>(t) >= doc.clips[ci]->tracks.size())
                throw UsageError("--track: clip \"" + *clip + "\" has no track " + *track);
            options.repair.tracks.push_back({ci, static_cast<std::size_t>(t)});
        } else {
            for (std::size_t t = 0; t < doc.clips[ci]->tracks.size(); ++t) options.repair.tracks.push_back({ci, t});
        }
    }
    progress().step("repairing", 0.5, 0.7);
    RepairPlanResult result;
    try {
        result = repairDocument(std::move(doc), options);
    } catch (const EditError& e) {
        throw UsageError(e.what());
    }

    nlohmann::json exportJson = nullptr;
    progress().step("writing " + out, 0.7, 1);
    if (gltfOut) {
        const GltfExportReport report = exportGltf(result.doc, out, exportOptions);
        exportJson = {{"maxDeviation", report.maxDeviation(false)}, {"maxDeviationDegrees", report.maxDeviation(true)}, {"warnings", report.warnings}};
    } else {
        saveKinema(result.doc, out);
    }
    progress().finish();

    const nlohmann::json changes = changesJson(result.doc, result.changes);
    if (args.has("json")) {
        std::cout << nlohmann::json({{"output", out},
                                     {"changes", changes},
                                     {"findingsBefore", findingsJson(result.doc, result.before)},
                                     {"findingsAfter", findingsJson(result.doc, result.after)},
                                     {"export", exportJson}})
                         .dump(2)
                  << "\n";
        return 0;
    }
    std::cout << "wrote " << out << "\n";
    printChanges(changes);
    if (!result.after.empty()) {
        std::cout << "left:\n";
        printFindings(result.doc, result.after);
    }
    return 0;
}

}  // namespace kinema::cli
