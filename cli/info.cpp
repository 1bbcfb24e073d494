#include <nlohmann/json.hpp>

#include <iostream>
#include <set>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "model/evaluate.h"

namespace kinema::cli {

namespace {
const char* kInfoHelp = R"(usage: kinema-cli info FILE [--json]

Lists the document's scene nodes, its clips (name, duration, fps) and each clip's tracks:
target node (scene index and name), property, key counts and interpolations.
  --json   print it as JSON: {"file", "nodes": [...], "clips": [...], "graphs": [...]}; each node
           has its index, id, name, parent (an index or null) and rest translation,
           rotation (x, y, z, w), scale and morph weights
)";

const char* interpolationName(Interpolation i)
{
    switch (i) {
    case Interpolation::Constant: return "constant";
    case Interpolation::Linear: return "linear";
    case Interpolation::Cubic: return "cubic";
    }
    return "cubic";
}

// Interpolations a track uses, in a fixed order (the last key's is unused, so not counted).
std::vector<std::string> interpolations(const Track& track)
{
    std::set<Interpolation> used;
    if (track.kind == TrackKind::QuatRotation) {
        if (!track.rotation->keys.empty()) used.insert(track.rotation->interpolation);
    } else {
        for (const auto& curve : track.curves) {
            const auto& keys = curve->keys;
            for (std::size_t k = 0; k + 1 < keys.size(); ++k) used.insert(keys[k].interpolation);
        }
    }
    std::vector<std::string> out;
    for (Interpolation i : used) out.emplace_back(interpolationName(i));
    return out;
}

std::string propertyName(const Track& track)
{
    return track.kind == TrackKind::Property ? track.property : std::string(toString(track.kind));
}
}  // namespace

int runInfo(const std::vector<std::string>& argv)
{
    Args args(argv, {}, {"json", "help"});
    if (args.has("help")) {
        std::cout << kInfoHelp;
        return 0;
    }
    if (args.positional().size() != 1) throw UsageError("info takes one FILE\n" + std::string(kInfoHelp));
    const std::string& path = args.positional()[0];
    const Document doc = loadAnyDocument(path);
    progress().finish();  // the rest is quick; the bar goes before the output
    const Scene& scene = *doc.scene;

    nlohmann::json out;
    out["file"] = path;
    out["nodes"] = nlohmann::json::array();
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const Node& n = scene.nodes[i];
        out["nodes"].push_back({{"index", i}, {"id", n.id}, {"name", n.name},
                                {"parent", n.parent == kNoNode ? nlohmann::json(nullptr) : nlohmann::json(scene.indexOf(n.parent))},
                                // The rest pose, so another program can build the scene the clips animate.
                                {"translation", {n.translation.x, n.translation.y, n.translation.z}},
                                {"rotation", {n.rotation.x, n.rotation.y, n.rotation.z, n.rotation.w}},
                                {"scale", {n.scale.x, n.scale.y, n.scale.z}},
                                {"weights", n.weights}});
    }
    out["clips"] = nlohmann::json::array();
    for (const auto& clip : doc.clips) {
        nlohmann::json tracks = nlohmann::json::array();
        for (const auto& tp : clip->tracks) {
            const Track& t = *tp;
            const int index = scene.indexOf(t.node);
            nlohmann::json jt = {{"node", index}, {"nodeName", index >= 0 ? scene.nodes[static_cast<std::size_t>(index)].name : ""},
                                 {"property", propertyName(t)}, {"kind", std::string(toString(t.kind))},
                                 {"keys", t.keyCount()}, {"interpolations", interpolations(t)}};
            if (!t.name.empty()) jt["name"] = t.name;
            if (t.kind == TrackKind::EulerRotation) jt["order"] = std::string(toString(t.order));
            if (t.kind != TrackKind::QuatRotation) {
                nlohmann::json counts = nlohmann::json::array();
                for (const auto& c : t.curves) counts.push_back(c->keys.size());
                jt["curveKeys"] = counts;
            }
            tracks.push_back(std::move(jt));
        }
        out["clips"].push_back({{"name", clip->name}, {"duration", clip->duration}, {"fps", clip->fps}, {"tracks", tracks}});
    }
    out["graphs"] = nlohmann::json::array();
    for (const auto& g : doc.graphs) out["graphs"].push_back({{"name", g->name}, {"nodes", g->nodes.size()}, {"edges", g->edges.size()}});

    if (args.has("json")) {
        std::cout << out.dump(2) << "\n";
        return 0;
    }
    std::cout << path << ": " << scene.nodes.size() << " nodes, " << doc.clips.size() << " clips\n";
    for (const auto& n : out["nodes"]) {
        std::cout << "  node " << n["index"].get<std::size_t>() << " \"" << n["name"].get<std::string>() << "\"";
        if (!n["parent"].is_null()) std::cout << " (child of node " << n["parent"].get<int>() << ")";
        std::cout << "\n";
    }
    for (const auto& g : out["graphs"])
        std::cout << "graph \"" << g["name"].get<std::string>() << "\": " << g["nodes"].get<std::size_t>() << " nodes, "
                  << g["edges"].get<std::size_t>() << " edges\n";
    for (const auto& c : out["clips"]) {
        std::cout << "clip \"" << c["name"].get<std::string>() << "\": " << c["duration"].get<double>() << " s at "
                  << c["fps"].get<double>() << " fps, " << c["tracks"].size() << " tracks\n";
        for (const auto& t : c["tracks"]) {
            std::cout << "  node " << t["node"].get<int>() << " \"" << t["nodeName"].get<std::string>() << "\" "
                      << t["property"].get<std::string>();
            if (t.contains("order")) std::cout << " (" << t["order"].get<std::string>() << ")";
            std::cout << ": " << t["keys"].get<std::size_t>() << " keys";
            std::string sep = ", ";
            for (const auto& i : t["interpolations"]) {
                std::cout << sep << i.get<std::string>();
                sep = "/";
            }
            std::cout << "\n";
        }
    }
    return 0;
}

}  // namespace kinema::cli
