// Blend graphs in a .kinema file (version 3 on): read with every check the file can
// make, written through nlohmann::json (graphs are small).
#include <set>

#include "io/detail/kinema_names.h"
#include "io/detail/kinema_reader.h"

namespace kinema::detail {

namespace {

json writeCurve(const Curve& curve)
{
    json keys = json::array();
    for (const Key& k : curve.keys)
        keys.push_back({{"time", k.time}, {"value", k.value}, {"in", k.inSlope}, {"out", k.outSlope},
                        {"interpolation", name(k.interpolation)}, {"tangent", name(k.tangentMode)}});
    return {{"keys", keys}};
}

}  // namespace

// Graphs (version 3). The reader checks types, parameter ranges, unique ids and that
// edges join existing ports; whether a graph is complete (an output, every input
// connected, clips that exist) is validateGraph's, so a graph being built can be saved.
GraphNodeParams readGraphParams(const Reader& r, const json& j, const std::string& path, const std::string& kind)
{
    const auto num = [&](const char* key, double fallback) {
        const json* v = r.optional(j, key);
        return v ? r.number(*v, Reader::join(path, key)) : fallback;
    };
    if (kind == "clip") {
        ClipNode n;
        n.clip = r.string(r.field(j, "clip", path), Reader::join(path, "clip"));
        n.start = num("start", 0);
        n.speed = num("speed", 1);
        if (auto* v = r.optional(j, "loop")) n.loop = r.choice(*v, Reader::join(path, "loop"), kLoops);
        if (auto* v = r.optional(j, "trim"); v && !v->is_null()) {
            const std::string tp = Reader::join(path, "trim");
            if (!v->is_array() || v->size() != 2) r.fail(tp, "expected [start, end]");
            n.trim = TrimRange{r.number((*v)[0], tp + "[0]"), r.number((*v)[1], tp + "[1]")};
        }
        return n;
    }
    if (kind == "crossfade") {
        CrossfadeNode n;
        if (auto* v = r.optional(j, "mode")) n.mode = r.choice(*v, Reader::join(path, "mode"), kFadeModes);
        n.weight = num("weight", 0.5);
        if (auto* v = r.optional(j, "curve")) n.curve = readCurve(r, *v, Reader::join(path, "curve"));
        n.start = num("start", 0);
        n.duration = num("duration", 1);
        if (auto* v = r.optional(j, "warp")) n.warp = r.boolean(*v, Reader::join(path, "warp"));
        return n;
    }
    if (kind == "additive") return AdditiveNode{num("weight", 1), num("referenceTime", 0)};
    if (kind == "mask") {
        MaskNode n;
        const std::string ep = Reader::join(path, "entries");
        const json& entries = r.array(r.field(j, "entries", path), ep);
        for (std::size_t i = 0; i < entries.size(); ++i) {
            const std::string p = Reader::at(ep, i);
            const json& je = r.object(entries[i], p);
            MaskEntry e;
            e.node = r.id(r.field(je, "node", p), Reader::join(p, "node"));
            if (auto* v = r.optional(je, "subtree")) e.subtree = r.boolean(*v, Reader::join(p, "subtree"));
            n.entries.push_back(e);
        }
        return n;
    }
    if (kind == "time-scale") return TimeScaleNode{num("scale", 1)};
    return OutputNode{};
}

// Comment frames (optional; files before them have none): {"id", "title", "rect": [x, y,
// width, height], "colour": "#rrggbb"}.
void readFrames(const Reader& r, const json& j, const std::string& path, const std::string& label, BlendGraph& g)
{
    const json* frames = r.optional(j, "frames");
    if (!frames) return;
    const std::string fp = Reader::join(path, "frames");
    r.array(*frames, fp);
    for (std::size_t i = 0; i < frames->size(); ++i) {
        const std::string p = Reader::at(fp, i);
        const json& jf = r.object((*frames)[i], p);
        CommentFrame f;
        f.id = r.id(r.field(jf, "id", p), Reader::join(p, "id"));
        if (f.id == 0) r.fail(Reader::join(p, "id"), label + ": frame ids start at 1");
        if (g.findFrame(f.id)) r.fail(Reader::join(p, "id"), label + ": frame id " + std::to_string(f.id) + " is used twice");
        if (auto* v = r.optional(jf, "title")) f.title = r.string(*v, Reader::join(p, "title"));
        const std::string rp = Reader::join(p, "rect");
        const json& rect = r.field(jf, "rect", p);
        if (!rect.is_array() || rect.size() != 4) r.fail(rp, "expected an array of 4 numbers (x, y, width, height)");
        f.x = r.number(rect[0], rp + "[0]");
        f.y = r.number(rect[1], rp + "[1]");
        f.width = r.number(rect[2], rp + "[2]");
        f.height = r.number(rect[3], rp + "[3]");
        if (auto* v = r.optional(jf, "colour")) {
            const std::string cp = Reader::join(p, "colour");
            const std::string c = r.string(*v, cp);
            const bool hex = c.size() == 7 && c[0] == '#' &&
                             std::all_of(c.begin() + 1, c.end(), [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)) != 0; });
            if (!hex) r.fail(cp, "expected a colour \"#rrggbb\", got \"" + c + "\"");
            f.colour = static_cast<std::uint32_t>(std::stoul(c.substr(1), nullptr, 16));
        }
        if (const auto problems = frameProblems(f); !problems.empty()) r.fail(p, label + ", frame " + std::to_string(f.id) + ": " + problems.front());
        g.frames.push_back(std::move(f));
    }
}

BlendGraph readGraph(const Reader& r, const json& j, const std::string& path, const Document& doc)
{
    r.object(j, path);
    BlendGraph g;
    if (auto* v = r.optional(j, "id")) g.id = r.id(*v, Reader::join(path, "id"));
    if (g.id != 0 && doc.graphIndexOf(g.id) >= 0) r.fail(Reader::join(path, "id"), "graph id " + std::to_string(g.id) + " is used by an earlier graph");
    g.name = r.string(r.field(j, "name", path), Reader::join(path, "name"));
    if (g.name.empty()) r.fail(Reader::join(path, "name"), "a graph needs a name");
    if (doc.graphIndex(g.name) >= 0) r.fail(Reader::join(path, "name"), "\"" + g.name + "\" is used by an earlier graph");
    const std::string label = "graph \"" + g.name + "\"";
    const std::string np = Reader::join(path, "nodes");
    const json& nodes = r.array(r.field(j, "nodes", path), np);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::string p = Reader::at(np, i);
        const json& jn = r.object(nodes[i], p);
        GraphNode n;
        n.id = r.id(r.field(jn, "id", p), Reader::join(p, "id"));
        if (n.id == 0) r.fail(Reader::join(p, "id"), label + ": node ids start at 1");
        if (g.find(n.id)) r.fail(Reader::join(p, "id"), label + ": node id " + std::to_string(n.id) + " is used twice");
        if (auto* v = r.optional(jn, "name")) n.name = r.string(*v, Reader::join(p, "name"));
        const std::string kind = r.string(r.field(jn, "kind", p), Reader::join(p, "kind"));
        if (std::find(std::begin(kNodeKinds), std::end(kNodeKinds), kind) == std::end(kNodeKinds))
            r.fail(Reader::join(p, "kind"), label + ": \"" + kind + "\" is not one of clip, crossfade, additive, mask, time-scale, output");
        n.params = readGraphParams(r, jn, p, kind);
        if (const auto problems = parameterProblems(n.params); !problems.empty())
            r.fail(p, label + ", " + describe(n) + ": " + problems.front());
        if (auto* v = r.optional(jn, "position")) {
            const std::string pp = Reader::join(p, "position");
            if (!v->is_array() || v->size() != 2) r.fail(pp, "expected an array of 2 numbers (x, y)");
            n.x = r.number((*v)[0], pp + "[0]");
            n.y = r.number((*v)[1], pp + "[1]");
        }
        g.nodes.push_back(std::move(n));
    }
    const std::string ep = Reader::join(path, "edges");
    const json& edges = r.array(r.field(j, "edges", path), ep);
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const std::string p = Reader::at(ep, i);
        const json& je = r.object(edges[i], p);
        Edge e;
        e.fromNode = r.id(r.field(je, "from", p), Reader::join(p, "from"));
        e.toNode = r.id(r.field(je, "to", p), Reader::join(p, "to"));
        const auto port = [&](const char* key) {
            const json* v = r.optional(je, key);
            if (!v) return 0;
            if (!v->is_number_unsigned() || v->get<std::uint64_t>() > 16) r.fail(Reader::join(p, key), "expected a port number");
            return static_cast<int>(v->get<std::uint64_t>());
        };
        e.fromPort = port("fromPort");
        e.toPort = port("toPort");
        const GraphNode* from = g.find(e.fromNode);
        const GraphNode* to = g.find(e.toNode);
        if (!from) r.fail(Reader::join(p, "from"), label + ": no node " + std::to_string(e.fromNode));
        if (!to) r.fail(Reader::join(p, "to"), label + ": no node " + std::to_string(e.toNode));
        if (!hasOutput(from->params) || e.fromPort != 0)
            r.fail(Reader::join(p, "fromPort"), label + ", " + describe(*from) + ": no output port " + std::to_string(e.fromPort));
        if (static_cast<std::size_t>(e.toPort) >= inputPorts(to->params).size())
            r.fail(Reader::join(p, "toPort"), label + ", " + describe(*to) + ": no input port " + std::to_string(e.toPort));
        if (g.inputEdge(e.toNode, e.toPort))
            r.fail(p, label + ", " + describe(*to) + ": input " + std::to_string(e.toPort) + " is connected twice");
        g.edges.push_back(e);
    }
    readFrames(r, j, path, label, g);
    return g;
}

json writeGraph(const BlendGraph& g)
{
    json nodes = json::array();
    for (const GraphNode& n : g.nodes) {
        json jn = {{"id", n.id}, {"kind", std::string(kindName(n.params))}};
        if (!n.name.empty()) jn["name"] = n.name;
        if (n.x != 0 || n.y != 0) jn["position"] = json::array({n.x, n.y});
        if (const auto* c = std::get_if<ClipNode>(&n.params)) {
            jn["clip"] = c->clip;
            jn["start"] = c->start;
            jn["speed"] = c->speed;
            jn["loop"] = name(c->loop);
            if (c->trim) jn["trim"] = json::array({c->trim->start, c->trim->end});
        } else if (const auto* f = std::get_if<CrossfadeNode>(&n.params)) {
            jn["mode"] = name(f->mode);
            jn["weight"] = f->weight;
            if (f->mode == CrossfadeMode::Curve) jn["curve"] = writeCurve(f->curve);
            jn["start"] = f->start;
            jn["duration"] = f->duration;
            jn["warp"] = f->warp;
        } else if (const auto* a = std::get_if<AdditiveNode>(&n.params)) {
            jn["weight"] = a->weight;
            jn["referenceTime"] = a->referenceTime;
        } else if (const auto* m = std::get_if<MaskNode>(&n.params)) {
            json entries = json::array();
            for (const MaskEntry& e : m->entries) entries.push_back({{"node", e.node}, {"subtree", e.subtree}});
            jn["entries"] = entries;
        } else if (const auto* t = std::get_if<TimeScaleNode>(&n.params)) {
            jn["scale"] = t->scale;
        }
        nodes.push_back(std::move(jn));
    }
    json edges = json::array();
    for (const Edge& e : g.edges)
        edges.push_back({{"from", e.fromNode}, {"fromPort", e.fromPort}, {"to", e.toNode}, {"toPort", e.toPort}});
    json out = {{"name", g.name}, {"nodes", nodes}, {"edges", edges}};
    if (!g.frames.empty()) {
        json frames = json::array();
        for (const CommentFrame& f : g.frames) {
            char colour[8];
            std::snprintf(colour, sizeof colour, "#%06x", static_cast<unsigned>(f.colour));
            frames.push_back({{"id", f.id}, {"title", f.title}, {"rect", json::array({f.x, f.y, f.width, f.height})}, {"colour", colour}});
        }
        out["frames"] = frames;
    }
    if (g.id != 0) out["id"] = g.id;
    return out;
}

}  // namespace kinema::detail
