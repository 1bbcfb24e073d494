#pragma once
// The curve editor's preview of a blend graph's output: while a graph is current, the
// curve view shows, read only, the curves the graph evaluates to (or, while a node is
// watched, what flows out of that node: graph/branch.h), sampled by graph/'s
// GraphEvaluator over the graph's natural duration. One channel per component the graph
// animates, per scene node: translation X Y Z, rotation as the quaternion X Y Z W the
// graph mixes (slerp), scale X Y Z, morph weights, properties. The samples are cached:
// the same document value, graph and watched node give the same channels without
// evaluating again (a document value compares its shared parts by pointer first).
#include <QObject>
#include <QString>

#include <cstddef>
#include <vector>

#include "editor/channels.h"

namespace kinema::editor {

class GraphOutputPreview {
public:
    // Samples per frame of the graph's frame rate (the first clip it plays; 30 without).
    static constexpr int kSamplesPerFrame = 4;
    // At most this many samples per channel: a longer graph is sampled more sparsely.
    static constexpr std::size_t kMaxSamples = 4001;

    // The channels of graph `graph` (index in doc) watching node `watch` (0: the output).
    // A graph that does not validate has none, and title() says why.
    const std::vector<Channel>& channels(const Document& doc, std::size_t graph, GraphNodeId watch);

    // What the view says in its corner: "Graph output: main (read only)", "Watching Clip
    // \"walk\" in main (read only)", or the graph's problem.
    const QString& title() const { return title_; }
    double duration() const { return duration_; }
    double fps() const { return fps_; }
    // The sample times shared by every channel.
    const std::vector<double>& times() const { return times_; }
    // How many times the graph was sampled afresh (the cache's misses).
    std::size_t samplings() const { return samplings_; }

private:
    void sample(const Document& doc, std::size_t graph, GraphNodeId watch);

    Document doc_;
    std::size_t graph_ = 0;
    GraphNodeId watch_ = 0;
    bool valid_ = false;
    std::vector<Channel> channels_;
    std::vector<double> times_;
    QString title_;
    double duration_ = 0;
    double fps_ = 30;
    std::size_t samplings_ = 0;
};

// The time and display-value bounds of the shown sampled channels; false when there are none.
bool sampledBounds(const std::vector<Channel>& channels, const std::vector<char>& shown, double& t0, double& t1, double& v0,
                   double& v1);

}  // namespace kinema::editor
