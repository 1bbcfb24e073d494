// kinema-gltf-fixture OUT.glb: writes the glTF throughput fixture (bench/gltf_fixture.h),
// so that bench/gltf_side_by_side.sh can give three.js and kinema-bench the same file.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "bench/gltf_fixture.h"

int main(int argc, char** argv)
{
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.glb\n", argv[0]);
        return 2;
    }
    try {
        const kinema::Document doc = kinema::bench::makeGltfBenchDocument();
        kinema::bench::writeGltfBenchFile(doc, argv[1]);
        std::printf("%s: %ju bytes, %zu nodes, %zu glTF keys\n", argv[1],
                    static_cast<std::uintmax_t>(std::filesystem::file_size(argv[1])), doc.scene->nodes.size(),
                    kinema::bench::gltfKeyCount(doc));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
