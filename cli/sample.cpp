#include <nlohmann/json.hpp>

#include <iostream>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/graph.h"
#include "cli/progress.h"
#include "model/evaluate.h"
#include "model/playback.h"

namespace kinema::cli {

namespace {
const char* kSampleHelp = R"(usage: kinema-cli sample FILE [--clip NAME] (--times T1,T2,... | --n N) --json

Samples clips with Kinema's playback runtime (model/playback.h) and prints, for every node a clip animates,
its full local TRS at each time (rotation always as a quaternion x, y, z, w):
  {"clips": [{"name", "duration", "times": [...], "nodes": [{"index", "name",
    "translation": [[x,y,z],...], "rotation": [[x,y,z,w],...], "scale": [[x,y,z],...],
    "weights": [[...],...]}]}]}
"index" is the node's index in the scene (for a glTF file, its glTF node index).
  --clip NAME    only this clip (default: every clip)
  --graph NAME   this blend graph instead, as one entry named after it (its duration:
                 where its clips and fades end)
  --times LIST   comma-separated times in seconds
  --n N          N times evenly spaced over [0, duration], both ends included
  --json         JSON output (the only format)
)";

// Through the playback runtime, as the viewport and the blend graph play a clip: times in
// any order (a step back or a jump reseeks), each pose the rest pose with the clip applied.
nlohmann::json sampleClip(const Scene& scene, const Clip& clip, const std::vector<double>& times)
{
    const PlaybackClip playback(scene, clip);
    PlaybackContext context;
    const Pose rest = restPose(scene);
    return sampleEntry(scene, clip.name, clip.duration, times, animatedNodes(scene, clip), [&](double t, Pose& pose) {
        pose = rest;
        samplePlayback(playback, t, context);
        applyPlayback(playback, context, pose);
    });
}
}  // namespace

int runSample(const std::vector<std::string>& argv)
{
    Args args(argv, {"clip", "graph", "times", "n"}, {"json", "help"});
    if (args.has("help")) {
        std::cout << kSampleHelp;
        return 0;
    }
    if (args.positional().size() != 1) throw UsageError("sample takes one FILE\n" + std::string(kSampleHelp));
    if (args.has("times") == args.has("n")) throw UsageError("sample needs exactly one of --times and --n");
    if (!args.has("json")) throw UsageError("sample prints JSON only: pass --json");
    std::vector<double> fixedTimes;
    long count = 0;
    if (auto times = args.value("times")) fixedTimes = parseNumberList(*times, "times");
    if (auto n = args.value("n")) {
        const double v = parseNumber(*n, "n");
        if (v < 1 || v != static_cast<double>(static_cast<long>(v)) || v > 10'000'000)
            throw UsageError("--n: \"" + *n + "\" is not a whole number from 1 to 10000000");
        count = static_cast<long>(v);
    }
    const std::string& path = args.positional()[0];
    const Document doc = loadAnyDocument(path);
    progress().finish();  // the rest is quick; the bar goes before the output
    if (auto graph = args.value("graph")) {
        if (args.has("clip")) throw UsageError("sample takes --clip or --graph, not both");
        const nlohmann::json entry = sampleGraphJson(doc, *graph, path, fixedTimes, count);
        std::cout << nlohmann::json({{"clips", nlohmann::json::array({entry})}}).dump() << "\n";
        return 0;
    }
    std::vector<const Clip*> clips;
    if (auto name = args.value("clip")) {
        const int index = doc.clipIndex(*name);
        if (index < 0) throw UsageError(path + ": no clip named \"" + *name + "\"");
        clips.push_back(&*doc.clips[static_cast<std::size_t>(index)]);
    } else {
        for (const auto& clip : doc.clips) clips.push_back(&*clip);
    }
    nlohmann::json out = {{"clips", nlohmann::json::array()}};
    for (const Clip* clip : clips) {
        std::vector<double> times = fixedTimes;
        if (count > 0) {
            times.resize(static_cast<std::size_t>(count));
            for (long i = 0; i < count; ++i)
                times[static_cast<std::size_t>(i)] = count == 1 ? 0.0 : clip->duration * static_cast<double>(i) / static_cast<double>(count - 1);
        }
        out["clips"].push_back(sampleClip(*doc.scene, *clip, times));
    }
    std::cout << out.dump() << "\n";
    return 0;
}

nlohmann::json sampleEntry(const Scene& scene, const std::string& name, double duration, const std::vector<double>& times,
                           const std::vector<int>& nodes, const std::function<void(double, Pose&)>& poseAt)
{
    std::vector<nlohmann::json> t(nodes.size()), r(nodes.size()), s(nodes.size()), w(nodes.size());
    Pose pose;
    for (double time : times) {
        poseAt(time, pose);
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            const NodePose& p = pose.nodes[static_cast<std::size_t>(nodes[i])];
            t[i].push_back({p.translation.x, p.translation.y, p.translation.z});
            r[i].push_back({p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w});
            s[i].push_back({p.scale.x, p.scale.y, p.scale.z});
            w[i].push_back(p.weights);
        }
    }
    nlohmann::json jnodes = nlohmann::json::array();
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const Node& node = scene.nodes[static_cast<std::size_t>(nodes[i])];
        nlohmann::json jn = {{"index", nodes[i]}, {"name", node.name}, {"translation", t[i]}, {"rotation", r[i]}, {"scale", s[i]}};
        // A pose starts from the rest pose, so a node with rest weights has them in every sample.
        if (!w[i].empty() && !w[i][0].empty()) jn["weights"] = w[i];
        jnodes.push_back(std::move(jn));
    }
    return {{"name", name}, {"duration", duration}, {"times", times}, {"nodes", jnodes}};
}

}  // namespace kinema::cli
