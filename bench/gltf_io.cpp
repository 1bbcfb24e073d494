// glTF import and export throughput (issue 3) on the fixture of bench/gltf_fixture.h:
// 100 nodes x TRS x 10 minutes at 60 fps, LINEAR, 300 samplers of 36,001 keys (about
// 187 MB of .glb).
//
// - BM_GltfImport: importGltf of the .glb (reading the file from the page cache included).
// - BM_GltfExport: exportGltf of the document, as it is: to a folder on disk, written
//   atomically (temporary file, fsync, rename, fsync of the folder).
// - BM_GltfWriteAtomically: writeFileAtomically of the same number of bytes to the same
//   folder, which is the write part of an export.
// Bytes are the .glb's size; keys are glTF keys (bench/gltf_fixture.h). Wall time
// (UseRealTime), since waiting for the disk is part of an export, and the process's CPU
// time. One operation per
// repetition: each takes seconds.
//
// The fixture file is written once per process into a temporary folder, removed at exit.
// KINEMA_BENCH_GLTF=FILE uses that file instead (bench/gltf_side_by_side.sh gives
// three.js and this program the same file); it must be kinema-gltf-fixture's output.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "bench/gltf_fixture.h"
#include "io/atomic_file.h"
#include "io/gltf_export.h"
#include "io/gltf_import.h"

namespace kinema::bench {
namespace {

namespace fs = std::filesystem;

// A folder made for this process, removed with everything in it at exit.
class TempFolder {
public:
    explicit TempFolder(const fs::path& parent)
    {
        std::string pattern = (parent / "kinema-bench-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw IoError(pattern + ": cannot create a temporary folder");
        path_ = pattern;
    }
    ~TempFolder()
    {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

const TempFolder& diskFolder()
{
    static const TempFolder folder(fs::temp_directory_path());  // TMPDIR, else /tmp
    return folder;
}

const Document& document()
{
    static const Document doc = makeGltfBenchDocument();
    return doc;
}

const std::string& fixtureFile()
{
    static const std::string path = [] {
        if (const char* given = std::getenv("KINEMA_BENCH_GLTF"); given && *given) return std::string(given);
        const std::string made = (diskFolder().path() / "fixture.glb").string();
        writeGltfBenchFile(document(), made);
        return made;
    }();
    return path;
}

void setRates(benchmark::State& state, std::uintmax_t bytes, std::size_t keys)
{
    const auto n = static_cast<double>(state.iterations());
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
    state.counters["keys"] = benchmark::Counter(n * static_cast<double>(keys), benchmark::Counter::kIsRate);
    state.counters["file_bytes"] = static_cast<double>(bytes);
}

void BM_GltfImport(benchmark::State& state)
{
    const std::string& path = fixtureFile();
    std::optional<GltfImport> imported;
    std::size_t keys = 0;
    for (auto _ : state) {
        imported.emplace(importGltf(path));
        state.PauseTiming();  // freeing the 1.4 GB document is not part of the import
        keys = gltfKeyCount(imported->doc);
        imported.reset();
        state.ResumeTiming();
    }
    setRates(state, fs::file_size(path), keys);
}

void BM_GltfExport(benchmark::State& state)
{
    const Document& doc = document();
    const std::string path = (diskFolder().path() / "export.glb").string();
    for (auto _ : state) benchmark::DoNotOptimize(exportGltf(doc, path));
    setRates(state, fs::file_size(path), gltfKeyCount(doc));
    fs::remove(path);
}

void BM_GltfWriteAtomically(benchmark::State& state)
{
    const std::string bytes = readFile(fixtureFile());
    const std::string path = (diskFolder().path() / "write.glb").string();
    for (auto _ : state) writeFileAtomically(path, bytes);
    state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
    state.counters["file_bytes"] = static_cast<double>(bytes.size());
    fs::remove(path);
}

// CPU time is the process's (every thread): the import builds large files' keys on
// several threads (io/detail/gltf_keys.h), which the calling thread's time leaves out.
BENCHMARK(BM_GltfImport)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);
BENCHMARK(BM_GltfExport)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);
BENCHMARK(BM_GltfWriteAtomically)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace kinema::bench
