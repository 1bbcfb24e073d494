#include "editor/graph_output_preview.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <set>
#include <string>
#include <tuple>

#include "editor/graph_items.h"
#include "graph/branch.h"
#include "graph/evaluate_graph.h"

namespace kinema::editor {

namespace {

// What one channel reads from the graph's pose. Kinds in the list's order.
enum Kind { kTranslation, kRotation, kScale, kWeights, kProperty };
struct Component {
    int node = 0;  // scene index
    int kind = kTranslation;
    std::size_t component = 0;
    std::string property;
    auto key() const { return std::tie(node, kind, component, property); }
    bool operator<(const Component& o) const { return key() < o.key(); }
};

double valueOf(const Pose& pose, const Component& c)
{
    const NodePose& n = pose.nodes[static_cast<std::size_t>(c.node)];
    switch (c.kind) {
    case kTranslation: return n.translation[static_cast<int>(c.component)];
    case kScale: return n.scale[static_cast<int>(c.component)];
    case kRotation: {
        const Quat& q = n.rotation;
        return c.component == 0 ? q.x : c.component == 1 ? q.y : c.component == 2 ? q.z : q.w;
    }
    case kWeights: return c.component < n.weights.size() ? n.weights[c.component] : 0.0;
    default:
        for (const auto& [name, value] : n.properties)
            if (name == c.property) return value;
        return 0;
    }
}

// Every component some path of the evaluator animates (the tracks of its clips, less what
// a mask leaves out), in scene order.
std::set<Component> animatedComponents(const GraphEvaluator& eval, const Document& doc)
{
    std::set<Component> out;
    for (const GraphPath& p : eval.paths()) {
        for (const Cow<Track>& track : doc.clips[p.clip]->tracks) {
            const int n = doc.scene->indexOf(track->node);
            if (n < 0 || (!p.mask.empty() && !p.mask[static_cast<std::size_t>(n)])) continue;
            switch (track->kind) {
            case TrackKind::Translation:
            case TrackKind::Scale:
                for (std::size_t c = 0; c < 3; ++c) out.insert({n, track->kind == TrackKind::Translation ? kTranslation : kScale, c, {}});
                break;
            case TrackKind::EulerRotation:
            case TrackKind::QuatRotation:
                for (std::size_t c = 0; c < 4; ++c) out.insert({n, kRotation, c, {}});
                break;
            case TrackKind::Weights:
                for (std::size_t c = 0; c < track->curves.size(); ++c) out.insert({n, kWeights, c, {}});
                break;
            case TrackKind::Property: out.insert({n, kProperty, 0, track->property}); break;
            }
        }
    }
    return out;
}

Channel channelFor(const Document& doc, const Component& c)
{
    static const char* const tracks[] = {"translation", "rotation (quaternion)", "scale", "weights"};
    static const char* const xyzw[] = {"X", "Y", "Z", "W"};
    Channel ch;
    const Node& node = doc.scene->nodes[static_cast<std::size_t>(c.node)];
    ch.node = node.id;
    ch.nodeName = QString::fromStdString(node.name);
    ch.ref = {0, static_cast<std::size_t>(c.kind), c.component};  // the list groups rows by ref.track
    // What keepToggles follows across re-samples: clip 0 and a track id per node and kind.
    ch.track = static_cast<TrackId>((c.node + 1) * 8 + c.kind);
    if (c.kind == kProperty) {
        ch.trackName = QString::fromStdString(c.property);
        ch.colour = paletteColour(c.component);
    } else {
        ch.trackName = QString::fromLatin1(tracks[c.kind]);
        ch.componentName = c.kind == kWeights ? QStringLiteral("[%1]").arg(c.component) : QString::fromLatin1(xyzw[c.component]);
        ch.colour = c.kind == kWeights ? paletteColour(c.component) : axisColour(c.component);
    }
    return ch;
}

QString nodeTitle(const BlendGraph& g, GraphNodeId id)
{
    const GraphNode* n = g.find(id);
    if (!n) return QStringLiteral("node %1").arg(id);
    QString name = QString::fromStdString(n->name);
    if (name.isEmpty())
        if (const auto* clip = std::get_if<ClipNode>(&n->params)) name = QString::fromStdString(clip->clip);
    return name.isEmpty() ? kindTitle(n->params) : QStringLiteral("%1 \"%2\"").arg(kindTitle(n->params), name);
}

}  // namespace

const std::vector<Channel>& GraphOutputPreview::channels(const Document& doc, std::size_t graph, GraphNodeId watch)
{
    // Document == compares the shared parts by pointer first: cheap when nothing changed.
    if (!valid_ || graph != graph_ || watch != watch_ || !(doc == doc_)) sample(doc, graph, watch);
    return channels_;
}

void GraphOutputPreview::sample(const Document& doc, std::size_t graph, GraphNodeId watch)
{
    doc_ = doc;
    graph_ = graph;
    watch_ = watch;
    valid_ = true;
    ++samplings_;
    channels_.clear();
    times_.clear();
    duration_ = 0;
    fps_ = 30;
    if (graph >= doc.graphs.size()) {
        title_.clear();
        return;
    }
    const BlendGraph& g = *doc.graphs[graph];
    const QString graphName = QString::fromStdString(g.name);
    const QString what = watch != 0 ? QObject::tr("Watching %1 in %2").arg(nodeTitle(g, watch), graphName) : QObject::tr("Graph output: %1").arg(graphName);
    try {
        const GraphEvaluator eval(doc, watch != 0 ? branchGraph(g, watch) : g);
        if (!eval.paths().empty()) fps_ = doc.clips[eval.paths().front().clip]->fps;
        if (!(fps_ > 0) || !std::isfinite(fps_)) fps_ = 30;
        duration_ = eval.naturalDuration();
        // Per frame and kSamplesPerFrame between, as divisions so frame times are exact;
        // the duration itself last.
        const double rate = fps_ * kSamplesPerFrame;
        const double wanted = std::floor(duration_ * rate) + 1;
        if (wanted <= static_cast<double>(kMaxSamples)) {
            for (std::size_t i = 0; static_cast<double>(i) < wanted; ++i) times_.push_back(static_cast<double>(i) / rate);
        } else {
            for (std::size_t i = 0; i + 1 < kMaxSamples; ++i)
                times_.push_back(duration_ * static_cast<double>(i) / static_cast<double>(kMaxSamples - 1));
        }
        if (times_.empty() || times_.back() < duration_) times_.push_back(duration_);
        const std::set<Component> components = animatedComponents(eval, doc);
        std::vector<std::shared_ptr<SampledCurve>> curves;
        for (const Component& c : components) {
            channels_.push_back(channelFor(doc, c));
            auto curve = std::make_shared<SampledCurve>();
            curve->times = times_;
            curve->values.reserve(times_.size());
            curves.push_back(curve);
            channels_.back().sampled = curve;
        }
        GraphScratch scratch;
        Pose pose;
        for (double t : times_) {
            eval.evaluate(t, scratch, pose);
            std::size_t i = 0;
            for (const Component& c : components) curves[i++]->values.push_back(valueOf(pose, c));
        }
        title_ = QObject::tr("%1 (read only)").arg(what);
    } catch (const std::exception& e) {
        channels_.clear();
        times_.clear();
        title_ = QObject::tr("%1: %2").arg(what, QString::fromUtf8(e.what()));
    }
}

bool sampledBounds(const std::vector<Channel>& channels, const std::vector<char>& shown, double& t0, double& t1, double& v0,
                   double& v1)
{
    bool any = false;
    for (std::size_t c = 0; c < channels.size(); ++c) {
        const Channel& ch = channels[c];
        if (!shown[c] || !ch.sampled || ch.sampled->times.empty()) continue;
        const auto [lo, hi] = std::minmax_element(ch.sampled->values.begin(), ch.sampled->values.end());
        const double a = ch.toDisplay(*lo), b = ch.toDisplay(*hi);
        if (!any) {
            t0 = ch.sampled->times.front();
            t1 = ch.sampled->times.back();
            v0 = std::min(a, b);
            v1 = std::max(a, b);
            any = true;
            continue;
        }
        t0 = std::min(t0, ch.sampled->times.front());
        t1 = std::max(t1, ch.sampled->times.back());
        v0 = std::min({v0, a, b});
        v1 = std::max({v1, a, b});
    }
    return any;
}

}  // namespace kinema::editor
