// kinema-playback-frames MODE [FRAMES]: plays FRAMES (default 100) 60 fps frames of the
// playback benchmarks' clip (bench/playback_workload.h) with one evaluation, so that
// valgrind's callgrind counts the instructions of a frame, which stay the same however
// loaded the machine is (docs/PERFORMANCE.md, "Playback runtime"). MODE:
//   naive    sampleNaive (a binary search per channel, then lerp or slerpFlat)
//   runtime  samplePlayback + applyPlayback, one context, playing forward
//   scrub    the runtime at seeded random times
//   blend    GraphEvaluator::evaluate of bench/graph_fixture.h's crossfade + additive
//            graph (1,000 nodes), as BM_GraphCrossfadeAdditive
//   single   the same evaluator on its one-clip graph, as BM_GraphSingleClip
// The counted functions (playFrames, playGraphFrames) build their clip or graph first,
// so a frame's count is the difference between runs of 100 and 0 frames, over 100:
//   valgrind --tool=callgrind --toggle-collect='kinema::bench::play*Frames*'
//       build/bin/kinema-playback-frames runtime 100      (one command line)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "bench/graph_fixture.h"
#include "bench/playback_workload.h"
#include "graph/evaluate_graph.h"
#include "model/playback.h"

namespace kinema::bench {

// Not inlined, so callgrind's --toggle-collect can name it.
[[gnu::noinline]] double playFrames(const char* mode, const PlaybackWorkload& w, int frames)
{
    Pose pose = restPose(w.scene);
    const bool naive = std::strcmp(mode, "naive") == 0;
    const bool scrub = std::strcmp(mode, "scrub") == 0;
    const NaiveClip nc = naive ? naiveClip(w.scene, w.clip) : NaiveClip{};
    const PlaybackClip playback = naive ? PlaybackClip{} : PlaybackClip(w.scene, w.clip);
    PlaybackContext context;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> random(0, w.clip.duration);
    double t = 0;
    for (int f = 0; f < frames; ++f) {
        if (naive) {
            sampleNaive(nc, t, pose);
        } else {
            samplePlayback(playback, scrub ? random(rng) : t, context);
            applyPlayback(playback, context, pose);
        }
        t += kPlaybackFrame;
        if (t > w.clip.duration) t -= w.clip.duration;
    }
    return pose.nodes[0].translation.x;
}

// The graph fixtures' frames, the evaluator built before (and counted with) them: count
// the difference between two frame counts, as for playFrames.
[[gnu::noinline]] double playGraphFrames(const Document& doc, int frames)
{
    const GraphEvaluator graph(doc, *doc.graphs[0]);
    GraphScratch scratch;
    Pose pose;
    double t = 0;
    for (int f = 0; f < frames; ++f) {
        graph.evaluate(t, scratch, pose);
        t += kPlaybackFrame;
        if (t > doc.clips[0]->duration) t -= doc.clips[0]->duration;
    }
    return pose.nodes.empty() ? 0.0 : pose.nodes[0].translation.x;
}

}  // namespace kinema::bench

int main(int argc, char** argv)
{
    using namespace kinema::bench;
    const char* mode = argc > 1 ? argv[1] : "";
    const int frames = argc > 2 ? std::atoi(argv[2]) : 100;
    const bool blend = std::strcmp(mode, "blend") == 0;
    if (blend || std::strcmp(mode, "single") == 0) {
        const kinema::Document doc = blend ? makeGraphDocument(kPlaybackNodes) : makeSingleClipGraphDocument(kPlaybackNodes);
        const double x = playGraphFrames(doc, frames);
        std::printf("%s: %d frames of %zu nodes (node 0 x = %.6f)\n", mode, frames, kPlaybackNodes, x);
        return 0;
    }
    if (std::strcmp(mode, "naive") != 0 && std::strcmp(mode, "runtime") != 0 && std::strcmp(mode, "scrub") != 0) {
        std::fprintf(stderr, "usage: kinema-playback-frames naive|runtime|scrub|blend|single [FRAMES]\n");
        return 2;
    }
    const double x = kinema::bench::playFrames(mode, kinema::bench::playbackWorkload(), frames);
    std::printf("%s: %d frames of %zu nodes (node 0 x = %.6f)\n", mode, frames, kinema::bench::kPlaybackNodes, x);
    return 0;
}
