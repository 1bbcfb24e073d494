// The import's two paths for large files (GltfImportOptions): keys built on several
// threads (parallelKeys), and a GLB's BIN chunk read where the file's bytes are instead of
// tinygltf's copy (binInPlaceBytes, io/detail/gltf_bin_aside.h). Whatever the path, the
// document, the warnings and the refusals must be those of the plain path (one thread,
// tinygltf's copy), which the conformance tests hold to three.js: every glTF file of
// ../shared/assets is imported both ways and compared. Thresholds of 0 make even a 2-key
// file take the threaded path, which the default keeps for files of a million keys (the
// BIN in place is the default for every GLB).
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/gltf_import.h"

namespace kinema {
namespace {

namespace fs = std::filesystem;

struct Outcome {
    GltfImport imported;
    std::string refusal;
};

Outcome importWith(const std::string& path, std::size_t threshold)
{
    GltfImportOptions options;
    options.parallelKeys = threshold;
    options.binInPlaceBytes = threshold;
    Outcome out;
    try {
        out.imported = importGltf(path, options);
    } catch (const ImportError& e) {
        out.refusal = e.what();
    }
    return out;
}

TEST(GltfImportPaths, LargeFilePathsGiveThePlainPathsDocument)
{
    std::size_t files = 0, withTracks = 0, glbs = 0;
    for (const auto& entry : fs::recursive_directory_iterator(KINEMA_SHARED_DIR "/assets")) {
        if (!entry.is_regular_file() || !isGltfPath(entry.path().string())) continue;
        const std::string path = entry.path().string();
        const Outcome one = importWith(path, std::numeric_limits<std::size_t>::max());
        const Outcome many = importWith(path, 0);
        if (path.ends_with(".glb") && one.refusal.empty()) ++glbs;
        ++files;
        EXPECT_EQ(one.refusal, many.refusal) << path;
        EXPECT_EQ(one.imported.warnings, many.imported.warnings) << path;
        EXPECT_TRUE(one.imported.doc == many.imported.doc) << path;
        for (const auto& clip : one.imported.doc.clips)
            if (!clip->tracks.empty()) {
                ++withTracks;
                break;
            }
    }
    // 292 glTF files in the assets of 2026-12-17, 33 of them imported with tracks (the
    // rest are the validator's bad files and still scenes): a test that compared nothing
    // would fail here.
    EXPECT_GT(files, 200u);
    EXPECT_GT(withTracks, 20u);
    EXPECT_GT(glbs, 10u);
}

}  // namespace
}  // namespace kinema
