// Subdivision with OpenSubdiv (io/subdivide.h): the time to refine a glTF primitive the
// viewport and export refine, at levels 1..3 (docs/PERFORMANCE.md, "Subdivision").
//   rigged_figure's mesh (370 vertices, 256 triangles, skinned): Loop, and Catmull-Clark
//   on its triangle pairs; Blender's skinned cylinder (UVs, skinned): Catmull-Clark.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "io/document_file.h"
#include "io/render_asset.h"
#include "io/subdivide.h"

namespace {

using namespace kinema;

const RenderPrimitive& primitiveOf(const char* file)
{
    static std::map<std::string, RenderPrimitive> cache;
    auto it = cache.find(file);
    if (it == cache.end()) {
        const Document doc = openDocumentFile(std::string(KINEMA_SHARED_DIR) + "/assets/" + file).doc;
        it = cache.emplace(file, renderAsset(*doc.source, *doc.scene).meshes.at(0).primitives.at(0)).first;
    }
    return it->second;
}

void refine(benchmark::State& state, const char* file, SubdivScheme scheme)
{
    const RenderPrimitive& cage = primitiveOf(file);
    const int level = static_cast<int>(state.range(0));
    std::size_t triangles = 0;
    for (auto _ : state) {
        RenderPrimitive r = subdividePrimitive(cage, level, scheme);
        triangles = r.indices.size() / 3;
        benchmark::DoNotOptimize(r.positions.data());
    }
    state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_SubdivideRigLoop(benchmark::State& s) { refine(s, "khronos-samples/rigged_figure.glb", SubdivScheme::Loop); }
void BM_SubdivideRigCatmark(benchmark::State& s) { refine(s, "khronos-samples/rigged_figure.glb", SubdivScheme::Catmark); }
void BM_SubdivideCylinderCatmark(benchmark::State& s)
{
    refine(s, "blender-io-roundtrip/03_skinned_cylinder/03_skinned_cylinder.gltf", SubdivScheme::Catmark);
}

BENCHMARK(BM_SubdivideRigLoop)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SubdivideRigCatmark)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SubdivideCylinderCatmark)->DenseRange(1, 3)->Unit(benchmark::kMillisecond);

}  // namespace
