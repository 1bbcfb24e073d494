// kinema-cli reduce: keyframe reduction (model/reduce.h), written as .kinema or glTF.
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <numbers>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "io/gltf_export.h"
#include "io/gltf_import.h"
#include "io/kinema_file.h"
#include "model/ids.h"
#include "model/reduce.h"

namespace kinema::cli {

namespace {
const char* kReduceHelp = R"(usage: kinema-cli reduce IN -o OUT(.kinema|.glb|.gltf) [--position-tolerance 1e-4]
           [--rotation-tolerance-deg 0.01] [--scale-tolerance 1e-4] [--weight-tolerance 1e-4]
           [--mode cubic|linear] [--clip NAME] [--json]

Fits the fewest keys that keep every track within the tolerance of its motion, measured
at every key and at 7 points inside each interval between keys (docs/REDUCE.md): cubic
Hermite keys (--mode cubic, the default) or lines (--mode linear). Rotations are
measured as the angle between quaternions, positions and scales as distances. Channels
that stay within the tolerance of one value become one key; steps and kinks that no fit
holds are kept exactly. OUT.glb/.gltf are written with the exact cubic export.
  --clip NAME   only that clip
  --json        {"output", "keysBefore", "keysAfter", "tracks": [{clip, node, track, kind,
                keysBefore, keysAfter, largestError, tolerance, unit}], "export": ...}
)";

double positive(const Args& args, const char* name, double fallback)
{
    const auto v = args.value(name);
    if (!v) return fallback;
    const double x = parseNumber(*v, name);
    if (!(x > 0) || !std::isfinite(x)) throw UsageError(std::string("--") + name + ": must be a positive number");
    return x;
}
}  // namespace

int runReduce(const std::vector<std::string>& argv)
{
    Args args(argv, {"output", "position-tolerance", "rotation-tolerance-deg", "scale-tolerance", "weight-tolerance", "mode", "clip"},
              {"json", "help", "allow-outside-uris"});
    if (args.has("help")) {
        std::cout << kReduceHelp;
        return 0;
    }
    if (args.positional().size() != 1 || !args.has("output")) throw UsageError("reduce takes IN and -o OUT\n" + std::string(kReduceHelp));
    const std::string out = *args.value("output");
    const bool gltfOut = isGltfPath(out);
    if (!gltfOut && !endsWith(out, ".kinema")) throw UsageError(out + ": reduce writes .kinema, .glb or .gltf");
    ReduceOptions options;
    options.positionTolerance = positive(args, "position-tolerance", options.positionTolerance);
    options.rotationToleranceDeg = positive(args, "rotation-tolerance-deg", options.rotationToleranceDeg);
    options.scaleTolerance = positive(args, "scale-tolerance", options.scaleTolerance);
    options.scalarTolerance = positive(args, "weight-tolerance", options.scalarTolerance);
    if (auto mode = args.value("mode")) {
        if (*mode == "cubic") options.mode = ReduceOptions::Mode::Cubic;
        else if (*mode == "linear") options.mode = ReduceOptions::Mode::Linear;
        else throw UsageError("--mode: \"" + *mode + "\" is not cubic or linear");
    }
    LoadOptions load;
    load.allowOutsideUris = args.has("allow-outside-uris");
    load.quiet = args.has("json");
    Document doc = loadAnyDocument(args.positional()[0], load);
    assignMissingIds(doc);
    if (auto clip = args.value("clip"); clip && doc.clipIndex(*clip) < 0) throw UsageError("--clip: no clip named \"" + *clip + "\"");

    progress().step("reducing", 0.5, 0.8);
    nlohmann::json tracks = nlohmann::json::array();
    std::size_t before = 0, after = 0;
    for (std::size_t c = 0; c < doc.clips.size(); ++c) {
        const Clip& clip = *doc.clips[c];
        if (auto only = args.value("clip"); only && clip.name != *only) continue;
        ReduceReport report;
        doc = reduceClipTracks(doc, clip.id, {}, options, report);
        before += report.keysBefore;
        after += report.keysAfter;
        for (const TrackReduction& r : report.tracks) {
            const Clip& edited = *doc.clips[c];
            const Track& track = *edited.tracks[static_cast<std::size_t>(edited.trackIndex(r.track))];
            const bool rotation = track.kind == TrackKind::EulerRotation || track.kind == TrackKind::QuatRotation;
            const double scale = rotation ? 180 / std::numbers::pi : 1.0;
            tracks.push_back({{"clip", edited.name}, {"node", doc.scene->indexOf(track.node)}, {"track", edited.trackIndex(r.track)},
                              {"kind", std::string(toString(track.kind))}, {"keysBefore", r.keysBefore}, {"keysAfter", r.keysAfter},
                              {"largestError", r.largestError * scale}, {"tolerance", r.tolerance * scale}, {"unit", rotation ? "deg" : ""}});
        }
    }
    nlohmann::json exportJson = nullptr;
    progress().step("writing " + out, 0.8, 1);
    if (gltfOut) {
        const GltfExportReport report = exportGltf(doc, out, {});
        exportJson = {{"maxDeviation", report.maxDeviation(false)}, {"maxDeviationDegrees", report.maxDeviation(true)}, {"warnings", report.warnings}};
    } else {
        saveKinema(doc, out);
    }
    progress().finish();
    if (args.has("json")) {
        std::cout << nlohmann::json({{"output", out}, {"keysBefore", before}, {"keysAfter", after}, {"tracks", tracks}, {"export", exportJson}}).dump(2)
                  << "\n";
        return 0;
    }
    std::cout << "wrote " << out << ": " << before << " key times before, " << after << " after\n";
    for (const auto& t : tracks)
        std::cout << "  clip \"" << t["clip"].get<std::string>() << "\" track " << t["track"] << " (" << t["kind"].get<std::string>() << "): "
                  << t["keysBefore"] << " -> " << t["keysAfter"] << " keys, largest error " << t["largestError"]
                  << (t["unit"] == "deg" ? " deg" : "") << " (tolerance " << t["tolerance"] << ")\n";
    return 0;
}

}  // namespace kinema::cli
