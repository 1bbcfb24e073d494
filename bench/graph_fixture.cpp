#include "bench/graph_fixture.h"

#include "bench/fixtures.h"

namespace kinema::bench {

namespace {
constexpr std::size_t kKeys = 100;
constexpr double kSpacing = 1.0 / 30;

Document clips(std::size_t nodes)
{
    Document doc;
    doc.scene = makeScene(nodes);
    const char* names[] = {"walk", "run", "wave"};
    for (std::uint64_t i = 0; i < 3; ++i) {
        Clip c = makeTrsClip(*doc.scene, kKeys, kSpacing, RotationTracks::Quaternion, 11 + i);
        c.name = names[i];
        doc.clips.emplace_back(std::move(c));
    }
    return doc;
}

GraphNode node(GraphNodeId id, GraphNodeParams p) { return {id, "", std::move(p)}; }

ClipNode clipNode(const char* name)
{
    ClipNode c;
    c.clip = name;
    return c;
}
}  // namespace

Document makeGraphDocument(std::size_t nodes)
{
    Document doc = clips(nodes);
    BlendGraph g;
    g.name = "bench";
    CrossfadeNode fade;
    fade.mode = CrossfadeMode::Timed;
    fade.start = 0;
    fade.duration = doc.clips[0]->duration;
    g.nodes = {node(1, clipNode("walk")), node(2, clipNode("run")), node(3, fade), node(4, clipNode("wave")),
               node(5, AdditiveNode{0.5, 0}), node(6, OutputNode{})};
    g.edges = {{1, 0, 3, 0}, {2, 0, 3, 1}, {3, 0, 5, 0}, {4, 0, 5, 1}, {5, 0, 6, 0}};
    doc.graphs.emplace_back(std::move(g));
    return doc;
}

Document makeSingleClipGraphDocument(std::size_t nodes)
{
    Document doc = clips(nodes);
    BlendGraph g;
    g.name = "bench";
    g.nodes = {node(1, clipNode("walk")), node(2, OutputNode{})};
    g.edges = {{1, 0, 2, 0}};
    doc.graphs.emplace_back(std::move(g));
    return doc;
}

}  // namespace kinema::bench
