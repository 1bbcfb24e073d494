#include "model/validate.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace kinema {

namespace {
std::string keyWhere(const std::string& where, std::size_t k) { return where + ", key " + std::to_string(k); }

template <class K>
void checkTimes(const std::vector<K>& keys, const std::string& where, std::vector<Problem>& out)
{
    for (std::size_t k = 0; k < keys.size(); ++k) {
        if (!std::isfinite(keys[k].time))
            out.push_back({keyWhere(where, k), "time is not a finite number"});
        else if (k > 0 && std::isfinite(keys[k - 1].time) && !(keys[k].time > keys[k - 1].time))
            out.push_back({keyWhere(where, k), "time not greater than the previous key"});
    }
}

bool finite(const Quat& q) { return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w); }
bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

const char* componentName(TrackKind kind, std::size_t i)
{
    static const char* xyz[] = {"x", "y", "z"};
    if (kind != TrackKind::Weights && kind != TrackKind::Property && i < 3) return xyz[i];
    return nullptr;
}
}  // namespace

std::string describe(const Track& track, const Scene& scene)
{
    const int index = scene.indexOf(track.node);
    const std::string node = index < 0 ? "node id " + std::to_string(track.node)
                                       : "\"" + scene.nodes[static_cast<std::size_t>(index)].name + "\"";
    const std::string what = track.kind == TrackKind::Property ? track.property : std::string(toString(track.kind));
    return what + " of " + node;
}

std::vector<Problem> validate(const Curve& curve, const std::string& where)
{
    std::vector<Problem> out;
    checkTimes(curve.keys, where, out);
    for (std::size_t k = 0; k < curve.keys.size(); ++k) {
        const Key& key = curve.keys[k];
        if (!std::isfinite(key.value)) out.push_back({keyWhere(where, k), "value is not a finite number"});
        if (!std::isfinite(key.inSlope) || !std::isfinite(key.outSlope))
            out.push_back({keyWhere(where, k), "slope is not a finite number"});
    }
    return out;
}

std::vector<Problem> validate(const QuatCurve& curve, const std::string& where)
{
    std::vector<Problem> out;
    checkTimes(curve.keys, where, out);
    for (std::size_t k = 0; k < curve.keys.size(); ++k) {
        const QuatKey& key = curve.keys[k];
        if (!finite(key.value))
            out.push_back({keyWhere(where, k), "value is not finite"});
        else if (norm(key.value) == 0)
            out.push_back({keyWhere(where, k), "value is a zero quaternion"});
        else if (std::abs(norm(key.value) - 1) > 1e-3)
            out.push_back({keyWhere(where, k), "value is not a unit quaternion (length " +
                                                   std::to_string(norm(key.value)) + ")"});
        if (!finite(key.inTangent) || !finite(key.outTangent))
            out.push_back({keyWhere(where, k), "tangent is not finite"});
    }
    return out;
}

std::vector<Problem> validate(const Track& track, const Scene& scene, const std::string& where)
{
    std::vector<Problem> out;
    if (scene.indexOf(track.node) < 0)
        out.push_back({where, "targets node id " + std::to_string(track.node) + ", which is not in the scene"});
    const auto required = requiredCurveCount(track.kind);
    if (required && track.curves.size() != *required)
        out.push_back({where, "has " + std::to_string(track.curves.size()) + " curves; a " +
                                  std::string(toString(track.kind)) + " track needs " + std::to_string(*required)});
    if (track.kind == TrackKind::Weights && track.curves.empty())
        out.push_back({where, "a weights track needs a curve per morph target"});
    if (track.kind == TrackKind::Property && (track.property.size() < 2 || track.property[0] != '.'))
        out.push_back({where, "property path \"" + track.property + "\" is not a three.js path like \".material.opacity\""});
    if (track.kind != TrackKind::QuatRotation && !track.rotation->keys.empty())
        out.push_back({where, "has quaternion keys but is not a quaternion rotation track"});
    for (std::size_t c = 0; c < track.curves.size(); ++c) {
        const char* name = componentName(track.kind, c);
        const std::string cw = where + ", curve " + (name ? std::string(name) : std::to_string(c));
        auto problems = validate(*track.curves[c], cw);
        out.insert(out.end(), problems.begin(), problems.end());
    }
    auto problems = validate(*track.rotation, where);
    out.insert(out.end(), problems.begin(), problems.end());
    return out;
}

std::vector<Problem> validate(const Clip& clip, const Scene& scene)
{
    std::vector<Problem> out;
    const std::string where = "clip \"" + clip.name + "\"";
    if (clip.name.empty()) out.push_back({where, "has no name"});
    if (!std::isfinite(clip.duration) || clip.duration < 0)
        out.push_back({where, "duration is not a finite number >= 0"});
    if (!std::isfinite(clip.fps) || clip.fps <= 0) out.push_back({where, "fps is not a positive number"});
    for (std::size_t t = 0; t < clip.tracks.size(); ++t) {
        const Track& track = *clip.tracks[t];
        auto problems =
            validate(track, scene, where + ", track " + std::to_string(t) + " (" + describe(track, scene) + ")");
        out.insert(out.end(), problems.begin(), problems.end());
    }
    return out;
}

std::vector<Problem> validate(const Scene& scene)
{
    std::vector<Problem> out;
    std::set<NodeId> ids;
    const NodeLookup lookup(scene);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        const Node& node = scene.nodes[i];
        const std::string where = "node " + std::to_string(i) + " (\"" + node.name + "\")";
        if (node.id == kNoNode) out.push_back({where, "has id 0"});
        if (!ids.insert(node.id).second) out.push_back({where, "id " + std::to_string(node.id) + " is used twice"});
        if (node.parent != kNoNode && lookup.indexOf(node.parent) < 0)
            out.push_back({where, "parent id " + std::to_string(node.parent) + " is not in the scene"});
        const bool weights = std::all_of(node.weights.begin(), node.weights.end(), [](double x) { return std::isfinite(x); });
        if (!finite(node.translation) || !finite(node.rotation) || !finite(node.scale) || !weights)
            out.push_back({where, "rest pose is not finite"});
    }
    // Walk each parent chain once: 0 unvisited, 1 on the current walk, 2 known to reach a
    // root. Meeting a node of the current walk is a cycle. (Linear in the node count; the
    // walk per node with linear look-ups took cubic time on deep hierarchies.)
    std::vector<unsigned char> state(scene.nodes.size(), 0);
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        std::vector<std::size_t> walk;
        int at = static_cast<int>(i);
        while (at >= 0 && state[static_cast<std::size_t>(at)] == 0) {
            state[static_cast<std::size_t>(at)] = 1;
            walk.push_back(static_cast<std::size_t>(at));
            const NodeId parent = scene.nodes[static_cast<std::size_t>(at)].parent;
            at = parent == kNoNode ? -1 : lookup.indexOf(parent);
        }
        const bool cycle = at >= 0 && state[static_cast<std::size_t>(at)] == 1;
        for (std::size_t w : walk) state[w] = 2;
        if (cycle) {
            out.push_back({"node " + std::to_string(at) + " (\"" + scene.nodes[static_cast<std::size_t>(at)].name + "\")", "is its own ancestor"});
            break;
        }
    }
    return out;
}

std::vector<Problem> validate(const Document& doc)
{
    std::vector<Problem> out = validate(*doc.scene);
    std::set<std::string> names;
    for (const auto& clip : doc.clips) {
        if (!names.insert(clip->name).second) out.push_back({"clip \"" + clip->name + "\"", "name is used twice"});
        auto problems = validate(*clip, *doc.scene);
        out.insert(out.end(), problems.begin(), problems.end());
    }
    return out;
}

}  // namespace kinema
