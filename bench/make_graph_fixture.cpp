// kinema-graph-fixture OUT.glb [NODES]: the blend-graph benchmark's three clips
// (bench/graph_fixture.h) as glTF, for three.js's side of bench/graph_side_by_side.sh.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/graph_fixture.h"
#include "io/gltf_export.h"

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: kinema-graph-fixture OUT.glb [NODES]\n");
        return 2;
    }
    const std::size_t nodes = argc > 2 ? static_cast<std::size_t>(std::strtoul(argv[2], nullptr, 10)) : 1000;
    const kinema::GltfExportReport report = kinema::exportGltf(kinema::bench::makeGraphDocument(nodes), argv[1]);
    std::printf("wrote %s: %zu tracks\n", argv[1], report.tracks.size());
    return 0;
}
